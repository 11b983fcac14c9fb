"""The simulation shared by every environment, single and batched.

One :class:`SuspensionCore` advances ``N`` environments together; the single Gymnasium env is
the core with ``N = 1`` and the vector env the core with ``N`` rows, so both run the same code on
the same numbers (docs/architecture.md, "One control step"):

road (drawn per episode from the episode's Generator) → actuator (the action becomes a feasible
force; passivity, bounds, lag, delay) → ``control_dt / physics_dt`` plant substeps, each with the
device force at the current stroke rate plus the end-stop force → sensors → reward components →
``info``.

What differs between plants lives in a :class:`PlantDefinition` (``envs/definitions.py``).
Everything exogenous to an episode — the scenario, the road and every sensor-noise sample — is
drawn at reset from that episode's Generator, so an environment inside a batch keeps exactly the
random stream it would have alone.
"""

from __future__ import annotations

import dataclasses
import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from suspension_env import metrics
from suspension_env._validation import (
    check_choice,
    check_nonnegative,
    check_positive,
    check_range,
)
from suspension_env.devices import ActuatorOutput, Device
from suspension_env.envs import extras, kernel
from suspension_env.envs.batched_plant import BatchedPlant
from suspension_env.roads import (
    ISO8608_BAND_CPM,
    PROFILE_SAMPLES_PER_WAVELENGTH,
    ROAD_CLASSES,
    RoadProfile,
    correlated_pair,
    iso8608,
    kmh_to_mps,
    max_speed_mps,
    one_minus_cos_bump,
    paved_unpaved_paved_profile,
    profile_dx_m,
    sine_sweep_bump,
    wheel_layout,
)

if TYPE_CHECKING:
    import control

Array = np.ndarray

EVENTS = ("bump", "sine_sweep", "paved_unpaved")
ROADS = ("random", *ROAD_CLASSES, *EVENTS)  # the accepted values of ``road``
OBSERVATION_MODES = ("sensors", "state")
REWARD_COMPONENTS = ("comfort", "stroke", "tire", "effort", "endstop")
DEFAULT_REWARD_WEIGHTS = {"comfort": 1.0, "stroke": 0.1, "tire": 0.1, "effort": 0.0,
                          "endstop": 10.0}
#: Bound of one step's comfort penalty: |acc| beyond 5 × the road's scale counts as 5 ×. An
#: end-stop impact (tens of m/s² for one step) would otherwise outweigh a whole episode of ride,
#: and the ``endstop`` component prices contacts instead.
COMFORT_CAP = 25.0
#: Substep counts must be whole: control_dt / physics_dt within this relative tolerance.
_RATIO_TOL = 1e-9
#: No suspension state (m, m/s, rad, rad/s) reaches this: beyond it (or NaN) the simulation
#: has diverged, and the step raises before any observation or reward shows it.
STATE_LIMIT = 1e6


@dataclass(frozen=True)
class EnvConfig:
    """The validated keyword arguments common to every environment (see the env docstrings)."""

    road: str
    speed_kmh: tuple[float, float]
    duration_s: float
    control_dt: float
    physics_dt: float
    observation: str
    sensor_noise: float
    actuator_lag_s: float
    actuator_delay_s: float
    action_mode: str
    reward_weights: Mapping[str, float]
    comfort_weighting: str | None
    params: Any
    randomize: Mapping[str, float]
    paved_unpaved_classes: tuple[str, str]
    #: The ISO 8608 classes ``road="random"`` draws from (the definition's by default).
    road_classes: tuple[str, ...]
    #: Append the episode's normalised context to the observation (:mod:`~.extras`).
    context_in_obs: bool = False
    #: The preview cars' look-ahead sensor (:mod:`~.extras`): distances ahead of each wheel
    #: (m; empty: no preview), noise σ (m), latency (s).
    preview_m: tuple[float, ...] = ()
    preview_noise_m: float = 0.0
    preview_delay_s: float = 0.0

    @property
    def substeps(self) -> int:
        """Physics substeps per control step."""
        return round(self.control_dt / self.physics_dt)

    @property
    def n_steps(self) -> int:
        """Control steps per episode."""
        return round(self.duration_s / self.control_dt)


def make_config(definition: type[PlantDefinition], **kwargs: Any) -> EnvConfig:
    """Validate the env keyword arguments against ``definition``'s defaults and ranges.

    Unknown keywords raise ``TypeError``; bad values raise ``ValueError`` naming the argument.
    """
    defaults = definition.defaults()
    unknown = sorted(set(kwargs) - set(defaults))
    if unknown:
        raise TypeError(f"unknown keyword argument(s) {unknown}; accepted: {sorted(defaults)}")
    v = {**defaults, **kwargs}

    road = v["road"]
    check_choice("road", road, ROADS)

    speed = v["speed_kmh"]
    if isinstance(speed, tuple | list):
        if len(speed) != 2:
            raise ValueError(f"speed_kmh must be a number or a (low, high) pair, got {speed!r}")
        check_positive("speed_kmh low", speed[0])
        check_positive("speed_kmh high", speed[1])
        low, high = float(speed[0]), float(speed[1])
        if low > high:
            raise ValueError(f"speed_kmh must be (low, high) with low <= high, got {speed!r}")
    else:
        check_positive("speed_kmh", speed)
        low = high = float(speed)

    check_positive("duration_s", v["duration_s"])
    check_positive("control_dt", v["control_dt"])
    check_positive("physics_dt", v["physics_dt"])
    ratio = v["control_dt"] / v["physics_dt"]
    if ratio < 1 - _RATIO_TOL or abs(ratio - round(ratio)) > _RATIO_TOL * ratio:
        raise ValueError(f"control_dt must be a whole multiple (>= 1) of physics_dt, got "
                         f"control_dt={v['control_dt']!r}, physics_dt={v['physics_dt']!r}")
    if v["duration_s"] < v["control_dt"]:
        raise ValueError(f"duration_s must be >= control_dt, got {v['duration_s']!r}")
    _check_speed("speed_kmh", high, v["physics_dt"], speed)
    check_choice("observation", v["observation"], OBSERVATION_MODES)
    check_nonnegative("sensor_noise", v["sensor_noise"])
    check_nonnegative("actuator_lag_s", v["actuator_lag_s"])
    _check_delay(v["actuator_delay_s"], v["control_dt"], v["duration_s"])
    check_choice("action_mode", v["action_mode"], definition.action_modes)
    check_choice("comfort_weighting", v["comfort_weighting"], (None, "Wk", "Wd"))

    weights = _check_mapping("reward_weights", v["reward_weights"], REWARD_COMPONENTS,
                             "weights >= 0")
    for name, w in weights.items():
        check_nonnegative(f"reward_weights[{name!r}]", w)
    weights = {**DEFAULT_REWARD_WEIGHTS, **{k: float(w) for k, w in weights.items()}}

    params = v["params"]
    if params is None:
        params = definition.params_type()
    elif not isinstance(params, definition.params_type):
        raise ValueError(f"params must be a {definition.params_type.__name__}, got "
                         f"{type(params).__name__}")
    randomize = _check_randomize(v["randomize"], params)
    classes = v["paved_unpaved_classes"]
    if not (isinstance(classes, tuple | list) and len(classes) == 2
            and all(c in ROAD_CLASSES for c in classes)):
        raise ValueError("paved_unpaved_classes must be a (paved, unpaved) pair of ISO 8608 "
                         f"classes among {list(ROAD_CLASSES)}, got {classes!r}")
    road_classes = v["road_classes"]
    if road_classes is None:
        road_classes = definition.random_road_classes
    if not (isinstance(road_classes, tuple | list) and road_classes
            and all(c in ROAD_CLASSES for c in road_classes)):
        raise ValueError(f"road_classes must be a non-empty list of ISO 8608 classes among "
                         f"{list(ROAD_CLASSES)} (or None: the env's own), got {road_classes!r}")
    preview = extras.check_preview(v) if "preview_m" in defaults else {}
    return EnvConfig(
        road=road, speed_kmh=(low, high), duration_s=float(v["duration_s"]),
        control_dt=float(v["control_dt"]), physics_dt=float(v["physics_dt"]),
        observation=v["observation"], sensor_noise=float(v["sensor_noise"]),
        actuator_lag_s=float(v["actuator_lag_s"]), actuator_delay_s=float(v["actuator_delay_s"]),
        action_mode=v["action_mode"], reward_weights=weights,
        comfort_weighting=v["comfort_weighting"], params=params, randomize=randomize,
        paved_unpaved_classes=(str(classes[0]), str(classes[1])),
        road_classes=tuple(str(c) for c in road_classes),
        context_in_obs=extras.check_context_flag(v["context_in_obs"]), **preview)


def _check_speed(name: str, speed_kmh: float, physics_dt: float, given: Any) -> None:
    """``ValueError`` unless ``speed_kmh`` is at most the fastest speed whose ISO 8608 road the
    physics step resolves in time (:func:`~suspension_env.roads.max_speed_mps`,
    ``v · physics_dt ≤ 1 / (2 n_high)``): faster, the band's shortest waves (0.353 m) pass a
    wheel in less than two physics steps and the held road input aliases them. The road's own
    grid is fixed in space (:func:`~suspension_env.roads.profile_dx_m`) and sets no limit."""
    limit = max_speed_mps(physics_dt) * 3.6
    if speed_kmh > limit:
        raise ValueError(f"{name} must lie in (0, {limit:.6g}] km/h at physics_dt={physics_dt:g}"
                         f" s (the road's ISO 8608 band, up to {ISO8608_BAND_CPM[1]:g} cycles/m,"
                         f" resolved at the physics step), got {given!r}")


def _check_delay(delay_s: Any, control_dt: float, duration_s: float) -> None:
    """``ValueError`` unless ``delay_s`` is a whole number of control steps, shorter than the
    episode: the device takes one command per control step and holds its setting over it, so
    a delay is exact only in whole steps (never rounded in silence)."""
    check_nonnegative("actuator_delay_s", delay_s)
    steps = delay_s / control_dt
    if abs(steps - round(steps)) > _RATIO_TOL * max(steps, 1.0):
        raise ValueError(f"actuator_delay_s must be a whole number of control steps (control_dt"
                         f"={control_dt:g} s: 0, {control_dt:g}, {2 * control_dt:g}, … s), got "
                         f"{delay_s!r}")
    if delay_s >= duration_s:
        raise ValueError(f"actuator_delay_s must be < duration_s={duration_s:g} s (the "
                         f"actuator would never act), got {delay_s!r}")


def _check_mapping(name: str, value: Any, keys: Iterable[str], values: str) -> Mapping:
    """``value`` if it is a mapping whose keys are among ``keys``; else ``ValueError``."""
    keys = list(keys)
    if not isinstance(value, Mapping):
        raise ValueError(f"{name} must be a mapping of {keys} to {values}, got {value!r}")
    bad = sorted(set(value) - set(keys))
    if bad:
        raise ValueError(f"{name} keys must be among {keys}, got {bad}")
    return value


#: Domain randomisation categories and the parameter fields (by prefix) each one scales.
RANDOMIZE_PREFIXES = {"mass": ("m_", "I_"), "stiffness": ("k_",), "damping": ("c_", "b_")}
#: Fields that describe reference hardware, not the vehicle: never randomised.
_NOT_RANDOMIZED = ("c_passive",)
#: Largest relative half-range: beyond ±50 % a "vehicle" is another vehicle.
MAX_RANDOMIZE = 0.5


def randomized_fields(params: Any, category: str) -> tuple[str, ...]:
    """Fields of ``params`` scaled by the randomisation ``category``."""
    return tuple(f.name for f in dataclasses.fields(params)
                 if f.name.startswith(RANDOMIZE_PREFIXES[category])
                 and f.name not in _NOT_RANDOMIZED)


def context_fields(params: Any) -> tuple[str, ...]:
    """The parameter fields of the episode's context (``context_in_obs``): every field some
    randomisation category scales, in the dataclass's order."""
    chosen = {name for cat in RANDOMIZE_PREFIXES for name in randomized_fields(params, cat)}
    return tuple(f.name for f in dataclasses.fields(params) if f.name in chosen)


def _check_randomize(randomize: Any, params: Any) -> dict[str, float]:
    if randomize is None:
        return {}
    _check_mapping("randomize", randomize, RANDOMIZE_PREFIXES,
                   f"relative half-ranges in [0, {MAX_RANDOMIZE}] (or None)")
    out = {}
    for category, half_range in randomize.items():
        check_range(f"randomize[{category!r}]", half_range, 0.0, MAX_RANDOMIZE)
        if not randomized_fields(params, category):
            raise ValueError(f"randomize[{category!r}]: {type(params).__name__} has no "
                             f"{category} parameters")
        out[category] = float(half_range)
    return out


def draw_params(params: Any, randomize: Mapping[str, float], rng: np.random.Generator) -> Any:
    """``params`` with each randomised field scaled by a factor drawn from U(1 − r, 1 + r)."""
    changes = {}
    for category in sorted(randomize):
        r = randomize[category]
        for name in randomized_fields(params, category):
            changes[name] = getattr(params, name) * float(rng.uniform(1.0 - r, 1.0 + r))
    return dataclasses.replace(params, **changes)


@dataclass(frozen=True)
class EpisodeRoad:
    """One episode's road: a class letter or an event, at a constant speed."""

    road: str
    speed_kmh: float


class PlantDefinition(ABC):
    """Everything plant-specific an environment needs; one subclass per registered env.

    Class attributes
    ----------------
    env_id : the registered id of the env built on this definition.
    params_type : the parameter dataclass accepted by ``params``.
    action_modes : accepted ``action_mode`` values (the first is the default).
    random_road_classes : classes drawn when ``road="random"`` (the ``road_classes`` default).
    n_tracks, wheelbase : road tracks (1 or 2) and whether the rear axle sees the front track.
    travel_limit_m : suspension travel (± m) beyond which the end-stop acts.
    endstop_stiffness_n_m : end-stop spring rate (N/m).
    acc_ref_m_s2, force_ref_n : reward scales (see the env docstrings); ``acc_ref_m_s2`` was
        measured on class C at ``acc_ref_speed_kmh``.
    force_scale_n : N per unit action in the ``"force"`` action mode.
    n_noise, sensor_names : standard normals drawn per observation; names of the sensor readings.
    sensor_recipe : each reading, in observation order: ``(sensor, output, signal, index,
        noise column)`` with ``sensor`` a key of :meth:`make_sensors`, ``output`` ``"value"``
        (accelerometer, gyroscope), ``"position"`` or ``"rate"`` (an LVDT channel ``index``),
        read from ``signal[index]`` at the control instant (the compiled step's recipe; it reads
        what :meth:`sensor_observation` reads).
    """

    env_id: str
    params_type: type
    action_modes: tuple[str, ...]
    random_road_classes: tuple[str, ...]
    default_speed_kmh: float | tuple[float, float]
    default_duration_s: float = 10.0
    n_tracks: int = 1
    travel_limit_m: float
    endstop_stiffness_n_m: float
    acc_ref_m_s2: float
    acc_ref_speed_kmh: float = 60.0
    force_ref_n: float
    force_scale_n: float
    n_noise: int
    sensor_names: tuple[str, ...]
    sensor_recipe: tuple[tuple[str, str, str, int, int], ...]
    #: The reference hardware, in words (``reference_metrics()``; comfort reductions are
    #: against it).
    reference_name: str = "the reference hardware"
    #: The end-stop reference, the admissibility bar of the leaderboard: the reference hardware
    #: (``None``), or, where the env's device cannot reproduce its force, that device held at
    #: this ``"damping"``-mode setting (``endstop_reference_metrics()``).
    endstop_reference_setting: float | None = None
    endstop_reference_name: str | None = None  # ``None``: ``reference_name``
    #: The speed benchmark's targets for this env (``python -m suspension_env.benchmark``):
    #: single-env step time / CartPole-v1's at the default configuration and at one substep.
    benchmark_max_ratios: tuple[float, float] = (3.0, 2.0)
    #: Samples per shortest ISO 8608 wave on the road's grid (``road_dx_m``).
    road_samples_per_wavelength: int = PROFILE_SAMPLES_PER_WAVELENGTH

    def __init__(self, config: EnvConfig) -> None:
        self.config = config
        self.params = config.params

    # ----------------------------------------------------------------- construction hooks
    @classmethod
    def defaults(cls) -> dict[str, Any]:
        """Default keyword arguments of the env."""
        return {
            "road": "random", "speed_kmh": cls.default_speed_kmh,
            "duration_s": cls.default_duration_s, "control_dt": 0.01, "physics_dt": 0.001,
            "observation": "sensors", "sensor_noise": 1.0, "actuator_lag_s": 0.0,
            "actuator_delay_s": 0.0, "action_mode": cls.action_modes[0],
            "reward_weights": {}, "comfort_weighting": None, "params": None,
            "randomize": None, "paved_unpaved_classes": ("E", "F"), "road_classes": None,
            "context_in_obs": False,
        }

    def preview_sensor(self) -> extras.PreviewSensor | None:
        """The look-ahead sensor of a preview car (``None``: no preview)."""
        return None

    @property
    @abstractmethod
    def wheelbase_m(self) -> float | None:
        """Front-to-rear axle distance (m), or ``None`` for a single axle."""

    @abstractmethod
    def make_plant(self, hardware: str, params: Any = None) -> BatchedPlant:
        """The controlled (``"controlled"``) or the reference (``"reference"``) plant, with the
        config's parameters or ``params``."""

    @abstractmethod
    def make_device(self, hardware: str, num_envs: int) -> Device:
        """The actuator: the controllable device, or the reference's fixed hardware."""

    @property
    @abstractmethod
    def action_map(self) -> Any:
        """The controllable device's action map for the config's ``action_mode``
        (:mod:`suspension_env.action_maps`)."""

    def command(self, device: Device, action: Array, v_rel: Array) -> tuple[ActuatorOutput, Array]:
        """Apply a scaled action (N, n_actuators) in [-1, 1]: ``(device output, force_cmd)``."""
        return self.action_map.apply(device, action, v_rel)

    def reference_command(self, device: Device, v_rel: Array) -> tuple[ActuatorOutput, Array]:
        """The reference hardware's fixed setting: a constant damper, or no force at all."""
        out = device.step_passive(v_rel)
        return out, out.force

    @abstractmethod
    def neutral_action(self) -> Array:
        """The action of the mid-range constant damper (or ``u = 0``): (n_actuators,)."""

    @abstractmethod
    def make_sensors(self, num_envs: int) -> dict[str, Any]:
        """Batched sensor objects for the ``"sensors"`` observation."""

    @abstractmethod
    def sensor_observation(self, sensors: dict[str, Any], sig: dict[str, Array],
                           noise: Array, mask: Array | None) -> Array:
        """Sensor readings (N, n_readings) from the signals, consuming ``noise`` (N, n_noise);
        only the rows in ``mask`` (all if ``None``) advance the sensors' filter states."""

    @abstractmethod
    def linear_model(self) -> control.StateSpace:
        """Continuous linear model of the controlled plant."""

    @abstractmethod
    def static_tire_loads(self) -> Array:
        """Static load per wheel (N), the reference of the dynamic tyre load ratio."""

    @abstractmethod
    def tire_stiffness(self) -> Array:
        """Tyre stiffness per wheel (N/m): dynamic tyre load = stiffness × deflection."""

    def mount_deflections(self, x: Array, sig: dict[str, Array]) -> tuple[Array, Array]:
        """For the side view (:mod:`~suspension_env.envs.rendering`): the deflection (m) of
        the mount above each wheel, (N, W), and which of them hold the controlled device, (W,);
        by default the actuated strokes, one actuator per wheel."""
        return sig["stroke"], np.ones(sig["stroke"].shape[1], dtype=bool)

    # ----------------------------------------------------------------- scenario and road
    def draw_scenario(self, rng: np.random.Generator, options: Mapping[str, Any]) -> EpisodeRoad:
        """The episode's road and speed: the config's, or drawn, or overridden by ``options``."""
        unknown = sorted(set(options) - {"road", "speed_kmh", "params"})
        if unknown:
            raise ValueError(f"reset options must be among ['params', 'road', 'speed_kmh'], got "
                             f"{unknown}")
        road = options.get("road", self.config.road)
        check_choice("options['road']", road, ROADS)
        if road == "random":
            classes = self.config.road_classes
            road = classes[int(rng.integers(len(classes)))]
        if "speed_kmh" in options:
            speed = options["speed_kmh"]
            check_positive("options['speed_kmh']", speed)
            _check_speed("options['speed_kmh']", speed, self.config.physics_dt, speed)
        else:
            low, high = self.config.speed_kmh
            speed = low if low == high else float(rng.uniform(low, high))
        return EpisodeRoad(road, float(speed))

    def comfort_scale(self, scenario: EpisodeRoad) -> float:
        """The episode's comfort scale (m/s²): ``acc_ref_m_s2`` moved to the episode's road.

        On an ISO 8608 class the road velocity is white with intensity ∝ G_d(n0)·v, so a linear
        ride's RMS acceleration scales as ``2^(class − C) · √(v / v_ref)``: every episode then
        scores about −1 per step for the mid-range hardware, whatever its road, and the return
        measures the ride relative to its road (as the reduction ratio does) rather than the
        road's roughness. Events keep ``acc_ref_m_s2``.
        """
        if scenario.road not in ROAD_CLASSES:
            return self.acc_ref_m_s2
        classes = list(ROAD_CLASSES)
        octaves = classes.index(scenario.road) - classes.index("C")
        return self.acc_ref_m_s2 * 2.0**octaves * math.sqrt(
            scenario.speed_kmh / self.acc_ref_speed_kmh)

    @property
    def road_dx_m(self) -> float:
        """Step (m) of the road's spatial grid: ``road_samples_per_wavelength`` samples per
        shortest wave of the ISO 8608 band (:func:`~suspension_env.roads.profile_dx_m`)."""
        return profile_dx_m(samples_per_wavelength=self.road_samples_per_wavelength)

    def road_length_m(self, speed_kmh: float) -> float:
        """Road (m) an episode at ``speed_kmh`` covers: from the rear axle at ``t = 0`` to the
        front axle two control steps after the end (the spare step a batch may take, and the
        velocity input's look-ahead of one physics step), plus one sample."""
        c = self.config
        return ((self.wheelbase_m or 0.0) + kmh_to_mps(speed_kmh) * (c.n_steps + 2)
                * c.control_dt + self.road_dx_m)

    def make_road(self, scenario: EpisodeRoad, rng: np.random.Generator) -> RoadProfile:
        """The episode's tracks (one, or the full car's left and right) on the fixed grid
        ``−L_wb + n · dx``, ``dx = road_dx_m`` (set by the ISO 8608 band, never by the speed or
        ``physics_dt``): the kernel interpolates them at each wheel and substep."""
        c = self.config
        speed = kmh_to_mps(scenario.speed_kmh)
        duration = c.n_steps * c.control_dt
        behind = self.wheelbase_m or 0.0
        dx = self.road_dx_m
        length = self.road_length_m(scenario.speed_kmh)
        if scenario.road in ROAD_CLASSES:
            # Ahn et al. 2023 eq (32): independent left and right tracks (the left one drawn first).
            z = iso8608(scenario.road, length, dx, rng, size=self.n_tracks)
            if self.n_tracks == 2:
                z = correlated_pair(z[0], z[1], 0.0)
            return RoadProfile(-behind, dx, z, speed)
        if scenario.road in ("bump", "sine_sweep"):
            # The closed-form events sampled on the same grid (the same on every track,
            # Jeong et al. 2022: "the bump is evenly applied to the left and right wheels").
            profile = one_minus_cos_bump if scenario.road == "bump" else sine_sweep_bump
            x = -behind + dx * np.arange(_profile_samples(length, dx))
            return RoadProfile(-behind, dx, np.repeat(profile(x)[None], self.n_tracks, axis=0),
                               speed)
        # Sohn et al. 2004's paved → unpaved → paved run, in three equal thirds of the episode; the
        # last paved part runs on over the whole grid (the front axle's lead and the spare steps).
        paved, unpaved = c.paved_unpaved_classes
        last = (length - dx) / speed - 2 * duration / 3
        _, z = paved_unpaved_paved_profile(rng, speed, (duration / 3, duration / 3, last),
                                           start_m=-behind, paved_class=paved,
                                           unpaved_class=unpaved, dx_m=dx)
        return RoadProfile(-behind, dx, np.repeat(z[None], self.n_tracks, axis=0), speed)


def _profile_samples(length_m: float, dx_m: float) -> int:
    """Samples of a road ``length_m`` long at ``dx_m`` (as :func:`~suspension_env.roads.iso8608`
    counts them)."""
    return math.floor(length_m / dx_m + 1e-9) + 1


def endstop_force(stroke: Array, limit_m: float, stiffness_n_m: float) -> Array:
    """Stiff bump/rebound stop: ``−k (s − clip(s, −limit, limit))`` (N), zero inside the travel."""
    return -stiffness_n_m * (np.maximum(stroke - limit_m, 0.0) + np.minimum(stroke + limit_m, 0.0))


@dataclass(frozen=True)
class RoadLayout:
    """Where each wheel reads the road: its track and lag behind the front axle (m), the grid
    step ``dx_m`` (m), the physics step (s), the substeps per control step, and whether the
    plant's road input is the velocity (the tractor) or the height."""

    wheel_track: Array
    wheel_lag_m: Array
    dx_m: float
    physics_dt: float
    substeps: int
    velocity_input: bool


@dataclass
class _Episode:
    """Per-row episode data, preallocated for the batch.

    The road is held as each row's tracks on a fixed spatial grid (small: the full car's two
    tracks are 34 KB a row, the quarter car's one 57 KB at 90 km/h) and read by interpolation
    at each wheel and substep, the same way by the kernel and by :meth:`wheel_heights`;
    ``road_disp_at_steps`` is derived from them.
    Every metric is over the physics-rate record (the end of every substep), never one sample
    per control step (a held force's intersample motion would alias into Wk's 4–8 Hz band); the
    record itself is not kept: the comfort acceleration feeds the core's
    :class:`~suspension_env.metrics.RunningRideMetrics`, the other signals running sums and
    maxima here.
    """

    # The road: each row's tracks on the grid x0 + n·dx (float32: 7 significant digits, under
    # 1 nm on a centimetre road; the kernel interpolates in float64), where the front axle is at
    # ``x = v·t`` and each wheel ``lag`` behind it (RoadLayout).
    profile: Array  # (N, n_tracks, L) road height (m)
    profile_x0_m: Array  # (N,) position of the first sample (m)
    speed_mps: Array  # (N,) the row's speed (m/s)
    layout: RoadLayout
    # T is the episode's control steps plus one spare.
    noise: Array  # (N, T + 1, n_noise) standard normals, one row per observation
    #: (N, 3) over substeps and actuators (wheels): Σ stroke² (m²), Σ (dynamic tyre load /
    #: static load)², Σ device force² (N²)
    sum_sq: Array
    max_stroke: Array  # (N,) max |stroke| (m)
    passivity_violations: Array  # (N,) substeps at which some device injected power
    t: Array  # (N,) control step index
    contacts: Array  # (N,) end-stop contact events
    in_contact: Array  # (N,) bool
    infeasible: Array  # (N,) steps whose command would have injected power (replaced)
    scenarios: list[EpisodeRoad | None] = field(default_factory=list)
    params: list[Any] = field(default_factory=list)  # each row's (randomised) parameters

    _at_steps: Array | None = None  # road_disp_at_steps, once asked for

    def wheel_heights(self, rows: Array, k: Array) -> Array:
        """Road height (m) under each wheel of ``rows[r]`` at the physics instant ``k[r]·dt``
        (``rows`` and ``k`` broadcast against each other, then flattened): (R, W), interpolated
        as in the kernel (:func:`kernel.wheel_heights`)."""
        lay = self.layout
        rows, k = (np.ascontiguousarray(a, dtype=np.int64).ravel()
                   for a in np.broadcast_arrays(rows, k))
        out = np.empty((rows.size, lay.wheel_track.size))
        kernel.wheel_heights(self.profile, self.profile_x0_m, lay.dx_m, self.speed_mps,
                             lay.wheel_track, lay.wheel_lag_m, rows, k, lay.physics_dt, out)
        return out

    def road_inputs(self, rows: Array, k: Array) -> Array:
        """The plant's road input over the substep ``[t_k, t_{k+1})`` of ``rows[r]`` (k[r]):
        the height at ``t_k`` (m), or for a velocity-input plant the forward difference
        ``(z(t_{k+1}) − z(t_k)) / dt`` (m/s), whose hold integrates to the height."""
        z = self.wheel_heights(rows, k)
        if not self.layout.velocity_input:
            return z
        return (self.wheel_heights(rows, np.asarray(k) + 1) - z) / self.layout.physics_dt

    def road_at_steps(self, row: int, steps: Array) -> Array:
        """Road height (m) under each wheel of ``row`` at the control instants ``steps``:
        (len(steps), W)."""
        steps = np.asarray(steps, dtype=np.int64)
        return self.wheel_heights(np.full(steps.size, row), steps * self.layout.substeps)

    @property
    def road_disp_at_steps(self) -> Array:
        """(N, T + 1, W) the road height (m) at every control instant of every row, computed
        from the profiles on first use and kept until the next reset."""
        if self._at_steps is None:
            n, steps = self.profile.shape[0], self.noise.shape[1]
            rows = np.repeat(np.arange(n), steps)
            k = np.tile(np.arange(steps), n) * self.layout.substeps
            self._at_steps = self.wheel_heights(rows, k).reshape(n, steps, -1)
        return self._at_steps

    def buffers_nbytes(self) -> int:
        """Bytes held by the episode's arrays (the road's profiles, noise, counters)."""
        return sum(v.nbytes for v in vars(self).values() if isinstance(v, np.ndarray))

    def clear_sums(self, rows: Array) -> None:
        """Zero the running sums and counters of ``rows`` (a new episode)."""
        for name in ("sum_sq", "max_stroke",
                     "passivity_violations", "t", "contacts", "infeasible"):
            getattr(self, name)[rows] = 0
        self.in_contact[rows] = False


class SuspensionCore:
    """``N`` environments of one definition, advanced together (see the module docstring)."""

    def __init__(self, definition: PlantDefinition, num_envs: int,
                 hardware: str = "controlled") -> None:
        self.definition = d = definition
        self.config = c = definition.config
        self.num_envs = num_envs
        self.hardware = hardware
        #: Control steps after which an episode is truncated: ``duration_s / control_dt`` (the
        #: vector env shortens it to its ``max_episode_steps``).
        self.horizon = c.n_steps
        self.plant = d.make_plant(hardware)
        self.device = d.make_device(hardware, num_envs)
        self.sensors = d.make_sensors(num_envs)
        k, w = self.plant.n_actuators, self.plant.n_wheels
        self.n_actuators = k
        T, S = c.n_steps, c.substeps
        self.x = np.zeros((num_envs, len(self.plant.state_names)))
        self._v_prev = np.zeros((num_envs, k))  # stroke rate at the previous substep (m/s)
        self.prev_action = np.tile(d.neutral_action(), (num_envs, 1))
        # One spare control step: a finished row of a batch may be stepped once more (its result
        # is discarded by the next-step autoreset), so every index stays in range.
        T += 1
        zeros = np.zeros
        track, lag = wheel_layout(d.n_tracks, d.wheelbase_m)
        if track.size != w:
            raise RuntimeError(f"{d.env_id}: {w} wheels but {track.size} on the road layout")
        layout = RoadLayout(track, lag, d.road_dx_m, c.physics_dt, S,
                            self.plant.road_input == "velocity")
        # Sized for the config's top speed (a faster reset option grows it).
        n_x = _profile_samples(d.road_length_m(c.speed_kmh[1]), layout.dx_m)
        self.ep = _Episode(
            profile=zeros((num_envs, d.n_tracks, n_x), dtype=np.float32),
            profile_x0_m=zeros(num_envs), speed_mps=zeros(num_envs), layout=layout,
            noise=zeros((num_envs, T + 1, d.n_noise)),
            sum_sq=zeros((num_envs, 3)), max_stroke=zeros(num_envs),
            passivity_violations=zeros(num_envs, dtype=int), t=zeros(num_envs, dtype=int),
            contacts=zeros(num_envs, dtype=int), in_contact=zeros(num_envs, dtype=bool),
            infeasible=zeros(num_envs, dtype=int), scenarios=[None] * num_envs,
            params=[c.params] * num_envs)
        self._tire_k = d.tire_stiffness()
        self._static_load = d.static_tire_loads()
        self._comfort_scale = np.full(num_envs, d.acc_ref_m_s2)  # m/s², per row's road
        # 1/m: deflection → load ratio; N/m: the end-stop rate; per row (options["params"]
        # gives a row the normalisations of its own car, set_vehicle)
        self._tire_ratio = np.tile(self._tire_k / self._static_load, (num_envs, 1))
        self._k_stop = np.full(num_envs, float(d.endstop_stiffness_n_m))
        self.own_car = np.zeros(num_envs, dtype=bool)  # set by options["params"]
        #: Checks a definition with an episode's parameters (``ValueError`` if they cannot be
        #: simulated); the Gymnasium envs set the substep-stability check of make.
        self.check_definition: Callable[[PlantDefinition], None] | None = None
        self.ride = metrics.RunningRideMetrics(1.0 / c.physics_dt, num_envs, "Wk")
        # The reward's weighting runs at the physics rate, over the same substeps as the metrics
        # (Wk: the ride metrics' own filter).
        self._comfort_filter = metrics.ISOWeightingFilter(
            "Wd" if c.comfort_weighting == "Wd" else "Wk", 1.0 / c.physics_dt, num_envs)
        self._comfort_mode = {None: kernel.COMFORT_RAW, "Wk": kernel.COMFORT_WK,
                              "Wd": kernel.COMFORT_WD}[c.comfort_weighting]
        # The compiled step's plant (one set of matrices, or of strut constants; a randomised
        # row gets its own set, ``set_vehicle``) and its outputs, preallocated.
        self._plant_arrays = self.plant.kernel_arrays()
        self._which = np.zeros(num_envs, dtype=np.int64)  # each row's set
        self._per_row = False
        self._law = kernel.FORCE_LAW_CODES[self.device.force_law]
        cvd = getattr(self.device, "params", None)
        self._cvd_fit = np.array([getattr(cvd, "v_fit_low", 0.0), getattr(cvd, "v_fit_high", 0.0)])
        self._stroke = np.zeros((num_envs, k))  # at the control instant (m)
        self._rate = np.zeros((num_envs, k))  # its rate (m/s)
        self._y = np.zeros((num_envs, self._plant_arrays["n_outputs"]))
        self._acc = np.zeros((num_envs, S))
        self._contact = np.zeros(num_envs, dtype=bool)
        self._sums = np.zeros((num_envs, 4))
        self._force = np.zeros((num_envs, k))
        self._road_now = np.zeros((num_envs, w))  # road height at the control instant (m)
        self._force_cmd = np.zeros((num_envs, k))
        # The reward: weights and the divisors of the means of its components
        # (score_step), and the step's outputs.
        d_w = c.reward_weights
        self._reward_weights = np.array([d_w[name] for name in REWARD_COMPONENTS])
        self._reward_scales = np.array([S, S * k * d.travel_limit_m ** 2, S * w,
                                        S * k * d.force_ref_n ** 2], dtype=float)
        self._rewards = np.zeros((num_envs, len(REWARD_COMPONENTS)))
        self._reward = np.zeros(num_envs)
        self._cost = np.zeros(num_envs)
        self._infeasible = np.zeros(num_envs, dtype=bool)
        self._violation = np.zeros((num_envs, k), dtype=bool)
        self._device_kernel = self._device_constants()
        self._sensor_kernel = self._sensor_constants()
        self._readings = np.zeros((num_envs, len(self._sensor_kernel[0])))
        self._all_rows = np.ones(num_envs, dtype=bool)
        # The observation's extras (envs/extras.py): the preview sensor with its noise (one
        # row per control instant, the spare ones included), the episode's context.
        self.preview = d.preview_sensor()
        n_preview = 0 if self.preview is None or self.preview.noise_m == 0.0 else (
            self.preview.n_entries)
        self._preview_noise = zeros((num_envs, T + 1, n_preview))
        self._context = zeros((num_envs, len(extras.context_names(context_fields(c.params)))
                               if c.context_in_obs else 0))

    def _device_constants(self) -> tuple[Any, ...]:
        """What :func:`~suspension_env.envs.kernel.device_step` reads of the device (its
        kind, rule, range, scale and dynamics), its state arrays aside."""
        from suspension_env.action_maps import CVD_SPAN_EPS
        from suspension_env.devices import CVD, ActiveActuator, SemiActiveDamper

        dev, c = self.device, self.config
        mode = kernel.FORCE_MODE if c.action_mode == "force" else kernel.DAMPING_MODE
        passive = self.hardware != "controlled"
        scale = float(self.definition.action_map.force_scale_n) if not passive else 1.0
        if isinstance(dev, SemiActiveDamper):
            p = dev.params
            kind, hold, low, high = kernel.DAMPER, p.rule == "hold", p.c_min, p.c_max
            v_eps = p.v_eps
        elif isinstance(dev, CVD):
            kind, hold, low, high, v_eps = kernel.CVD_DEVICE, False, 0.0, 1.0, 0.0
        elif isinstance(dev, ActiveActuator):
            kind, hold, low, high, v_eps = kernel.ACTIVE, False, 0.0, 0.0, 0.0
        else:
            raise TypeError(f"no compiled step for the device {type(dev).__name__}")
        f_max = math.inf if getattr(dev, "f_max", None) is None else float(dev.f_max)
        return (kind, mode, hold, passive, float(low), float(high), float(v_eps), scale, f_max,
                CVD_SPAN_EPS, self._cvd_fit, dev.dynamics.alpha, dev.dynamics.delay_steps)

    def _sensor_constants(self) -> tuple[Array, ...]:
        """The definition's ``sensor_recipe`` as the arrays
        :func:`~suspension_env.envs.kernel.read_sensors` reads: each reading's kind, index and
        noise column, its noise scale; each LVDT channel's output row and noise column, its
        noise scale; the LVDT's derivative gain and pole."""
        d, slices = self.definition, self._plant_arrays["slices"]
        kinds = {"value": kernel.WHITE, "position": kernel.LVDT_POSITION,
                 "rate": kernel.LVDT_RATE}
        columns, coefs, channels = [], [], {}
        for sensor, output, signal, index, noise in d.sensor_recipe:
            row = slices[signal].start + index
            unit = self.sensors[sensor]
            if output == "value":
                columns.append((kinds[output], row, noise))
                coefs.append(unit.noise_scale * unit.noise_std)
            else:
                channels.setdefault(index, (row, noise, unit.noise_scale * unit.noise_std_m))
                columns.append((kinds[output], index, noise))
                coefs.append(0.0)
        lvdt = self.sensors.get("lvdt")
        order = sorted(channels)
        if order != list(range(len(order))):
            raise ValueError(f"{d.env_id}: sensor_recipe's LVDT channels must be 0 … n − 1, got "
                             f"{order}")
        rows = np.array([channels[c][:2] for c in order], dtype=np.int64).reshape(-1, 2)
        return (np.array(columns, dtype=np.int64), np.array(coefs),
                rows, np.array([channels[c][2] for c in order]),
                float(lvdt.gain_per_s) if lvdt else 0.0, float(lvdt.pole) if lvdt else 0.0)

    # ------------------------------------------------------------------------------ reset
    def reset_rows(self, rows: Array, rngs: list[np.random.Generator],
                   options: Sequence[Mapping[str, Any]]) -> Array:
        """Start new episodes in ``rows`` (bool mask), drawing from each row's Generator;
        ``options[i]`` are row ``i``'s reset options.

        Returns the first observations of all rows (N, obs_dim).
        """
        d, c, ep = self.definition, self.config, self.ep
        ep._at_steps = None
        for i in np.flatnonzero(rows):
            scenario = d.draw_scenario(rngs[i], options[i])
            road = d.make_road(scenario, rngs[i])
            n_x = road.tracks_m.shape[1]
            if n_x > ep.profile.shape[2]:  # a reset option faster than the config's speeds
                grown = np.zeros((*ep.profile.shape[:2], n_x), dtype=ep.profile.dtype)
                grown[:, :, : ep.profile.shape[2]] = ep.profile
                grown[:, :, ep.profile.shape[2] :] = ep.profile[:, :, -1:]
                ep.profile = grown
            ep.profile[i, :, :n_x] = road.tracks_m
            ep.profile[i, :, n_x:] = ep.profile[i, :, n_x - 1 : n_x]  # held beyond the road
            ep.profile_x0_m[i] = road.x0_m
            ep.speed_mps[i] = road.speed_mps
            ep.noise[i, : c.n_steps + 1] = rngs[i].standard_normal((c.n_steps + 1, d.n_noise))
            ep.noise[i, c.n_steps + 1 :] = 0.0
            ep.scenarios[i] = scenario
            self._comfort_scale[i] = d.comfort_scale(scenario)
            params = draw_params(c.params, c.randomize, rngs[i]) if c.randomize else c.params
            own_car = options[i].get("params") is not None
            if own_car:  # this episode's own vehicle, over the draw
                params = self._episode_params(params, options[i]["params"])
            if params is not ep.params[i] or c.randomize:
                self.set_vehicle(i, params, own_car=own_car)
            if self.preview is not None:  # drawn last: the other draws keep their stream
                noise = self.preview.draw_noise(rngs[i], c.n_steps + 2)
                if noise is not None:
                    self._preview_noise[i] = noise
            if c.context_in_obs:
                self._context[i] = extras.context_vector(context_fields(c.params), c.params,
                                                         ep.params[i],
                                                         scenario.speed_kmh, scenario.road,
                                                         c.speed_kmh)
        return self.start_rows(rows)

    def _episode_params(self, drawn: Any, option: Any) -> Any:
        """The parameters of ``options["params"]`` over ``drawn`` (the nominal ones or their
        ``randomize`` draw), checked by the parameter dataclass and for the stability of the
        substep integration (:attr:`check_definition`, the envs' :func:`~suspension_env.envs.
        stability.check_substep_stability`), as ``params=`` at make."""
        if isinstance(option, self.definition.params_type):
            params = option
        else:
            params = extras.episode_params(drawn, option)
        trial = type(self.definition)(dataclasses.replace(self.config, params=params,
                                                          randomize={}))
        if self.check_definition is not None:
            self.check_definition(trial)
        return params

    def set_vehicle(self, row: int, params: Any, own_car: bool = False) -> None:
        """Give ``row`` its own vehicle ``params``: its own plant matrices (or strut
        constants) from now on. With ``own_car`` (``options["params"]``) also the tyre-load
        ratio's static loads and the end-stop rate of the car built with ``params``, as
        ``params=`` at make would; without (``randomize``'s draws) the nominal car's."""
        self.ep.params[row] = params
        self.own_car[row] = own_car
        d = self.definition
        car = type(d)(dataclasses.replace(self.config, params=params)) if own_car else d
        self._tire_ratio[row] = car.tire_stiffness() / car.static_tire_loads()
        self._k_stop[row] = car.endstop_stiffness_n_m
        plant = self.definition.make_plant(self.hardware, params)
        self.plant.set_row(row, plant, self.num_envs)
        arrays = self._plant_arrays
        if not self._per_row:  # the first randomised row: one set per row (set 0 nominal)
            for name in ("step_m", "kin_m", "out_m", "strut_c"):
                arrays[name] = np.repeat(arrays[name], self.num_envs + 1, axis=0)
            self._which = np.arange(1, self.num_envs + 1)
            self._per_row = True
        own = plant.kernel_arrays()
        for name in ("step_m", "kin_m", "out_m", "strut_c"):
            arrays[name][row + 1] = own[name][0]

    def start_rows(self, rows: Array) -> Array:
        """Put ``rows`` at the start of the episode data they hold: equilibrium, fresh device,
        sensors and counters. Returns the first observations of all rows (N, obs_dim)."""
        d, ep = self.definition, self.ep
        road = self._road_at(0 * ep.t)
        self._road_now[rows] = ep.wheel_heights(np.flatnonzero(rows), 0)
        self.x[rows] = self.plant.initial_state(self._road_now[rows])
        stroke, rate = self.plant.kinematics(self.x, road)
        self._stroke[rows], self._rate[rows] = stroke[rows], rate[rows]
        self._v_prev[rows] = rate[rows]
        self.prev_action[rows] = d.neutral_action()
        ep.clear_sums(rows)
        self.device.reset(mask=rows)
        for sensor in self.sensors.values():
            sensor.reset(mask=rows)
        self.ride.reset(mask=rows)
        self._comfort_filter.reset(mask=rows)
        # The first observation: the equilibrium, read by the sensors at t = 0.
        sig = self._signals_at(self.x, road)
        return self._observe(sig, ep.noise[np.arange(self.num_envs), 0], mask=rows)

    # ------------------------------------------------------------------------------- step
    def step(self, action: Array) -> tuple[Array, Array, Array, dict[str, Any]]:
        """Advance every row one control step; ``action`` (N, k) already in [-1, 1].

        Returns ``(obs, reward, truncated, info)``; ``info`` holds arrays over the rows.
        """
        ep = self.ep
        setting, force_cmd, violation = self._command(action)
        if not self._advance(setting):
            self._diverged()
        sig = self.signals_now()
        kernel.score_step(self._sums, self._contact, violation, self._reward_weights,
                          self._reward_scales, ep.contacts, ep.in_contact, ep.infeasible,
                          ep.sum_sq, self._rewards, self._reward, self._cost, self._infeasible)
        components = self._rewards.T.copy()
        rewards = dict(zip(REWARD_COMPONENTS, components, strict=True))
        cost, infeasible, contact = self._cost.copy(), self._infeasible.copy(), self._contact.copy()
        self.prev_action = action.copy()
        obs = self._observation(self._read_sensors(sig, self._all_rows))
        truncated = ep.t >= self.horizon
        info = {
            "acc": sig["acc"], "acc_substeps": self._acc.copy(), "stroke": sig["stroke"],
            "stroke_rate": sig["stroke_rate"], "tire_defl": sig["tire_defl"],
            "force": sig["device_force"], "force_cmd": force_cmd.copy(),
            "setting": setting.copy(), "road": self._road_now.copy(),
            "infeasible_command": infeasible, "endstop": contact, "rewards": rewards,
            "cost": cost, "costs": {"endstop": cost},
        }
        return obs, self._reward.copy(), truncated, info

    def _command(self, action: Array) -> tuple[Array, Array, Array]:
        """The device's step for ``action`` (N, k) in [-1, 1] (the reference hardware: its
        passive setting), compiled (:func:`~suspension_env.envs.kernel.device_step`) on the
        device object's own state arrays: the held setting, the commanded force and the
        passivity-violation flags (N, k)."""
        dev = self.device
        setting = dev._force if self._device_kernel[0] == kernel.ACTIVE else dev._setting
        target = getattr(dev, "_target", setting)
        kernel.device_step(np.ascontiguousarray(action, dtype=float), self._rate,
                           *self._device_kernel, target, setting, dev.dynamics._y,
                           dev.dynamics._buffer, dev.dynamics._head, self._force_cmd,
                           self._violation)
        return setting, self._force_cmd, self._violation

    def _read_sensors(self, sig: dict[str, Array], mask: Array) -> Array:
        """The sensor readings (N, readings) at the control instant the last step ended on
        (:func:`~suspension_env.envs.kernel.read_sensors`, the definition's
        ``sensor_recipe``); only the rows in ``mask`` advance the LVDT filters."""
        columns, coefs, lvdt_rows, lvdt_coefs, gain, pole = self._sensor_kernel
        lvdt = self.sensors.get("lvdt")
        n = self.num_envs
        state = ((lvdt._y_prev.reshape(n, -1), lvdt._rate.reshape(n, -1), lvdt._primed)
                 if lvdt is not None else (np.zeros((n, 1)), np.zeros((n, 1)),
                                           np.zeros(n, dtype=bool)))
        kernel.read_sensors(self._y, self.ep.noise, self.ep.t, columns, coefs, lvdt_rows,
                            lvdt_coefs, gain, pole, *state, mask, self._readings)
        return self._readings

    def _observation(self, readings: Array | None) -> Array:
        """The observation: the readings (or the true state), the preview cars' speed and
        preview, the context (``context_in_obs``) and the previous action."""
        head = self.x if self.config.observation == "state" else readings
        if self.preview is None and not self.config.context_in_obs:
            return np.hstack([head, self.prev_action])
        parts = [head]
        if self.preview is not None:
            parts.append(self.preview.read(self.ep, self._preview_noise))
        if self.config.context_in_obs:
            parts.append(self._context)
        return np.hstack([*parts, self.prev_action])

    @property
    def extra_names(self) -> tuple[str, ...]:
        """Names of the observation entries between the readings and the previous actions:
        the preview (speed, heights) and the context."""
        names: tuple[str, ...] = () if self.preview is None else self.preview.names
        if self.config.context_in_obs:
            names = (*names, *extras.context_names(context_fields(self.config.params)))
        return names

    def _advance(self, setting: Array) -> bool:
        """The step's physics substeps, every row, with the device ``setting`` held
        (:func:`~suspension_env.envs.kernel.advance`): the state, the outputs at the control
        instant, the physics-rate acceleration, the contacts, the step's sums and the episode
        counters, in place; ``False`` if the simulation diverged."""
        c, d, ep, p = self.config, self.definition, self.ep, self._plant_arrays
        ride, comfort = self.ride, self._comfort_filter
        return kernel.advance(
            self.x, self._v_prev, self._stroke, self._rate, ep.t,
            np.ascontiguousarray(setting, dtype=float), ep.profile, ep.profile_x0_m,
            ep.layout.dx_m, ep.speed_mps, ep.layout.wheel_track, ep.layout.wheel_lag_m,
            ep.layout.velocity_input, self._road_now,
            p["kind"], self._which, p["step_m"], p["kin_m"], p["out_m"], p["strut_c"],
            p["acc_row"], p["tire_row"],
            self._law, self._cvd_fit, c.physics_dt, d.travel_limit_m, self._k_stop,
            c.substeps,
            ride.filter.sos, ride.filter.z, ride.ring, ride.count, ride.sums, ride.maxes,
            ride.window_sum,
            self._comfort_mode, comfort.sos, comfort.z, self._comfort_scale, COMFORT_CAP,
            self._tire_ratio, metrics.PASSIVITY_TOL_W,
            self._y, self._acc, self._contact, self._sums, self._force,
            ep.max_stroke, ep.passivity_violations)

    def signals_now(self) -> dict[str, Array]:
        """The signals at the control instant the last step ended on (copies)."""
        sig = {name: (self._y[:, s.start] if name == "acc" else self._y[:, s])
               for name, s in self._plant_arrays["slices"].items()}
        sig = {name: value.copy() for name, value in sig.items()}
        sig["device_force"] = self._force.copy()
        return sig

    def _diverged(self) -> None:
        """Raise ``FloatingPointError`` naming the row, step and state that left
        :data:`STATE_LIMIT` (checked after every step: one reduction over the state)."""
        bad = ~(np.abs(self.x) <= STATE_LIMIT)
        row, state = (int(i) for i in np.argwhere(bad)[0])
        c = self.config
        raise FloatingPointError(
            f"{self.definition.env_id}: the simulation diverged in step {int(self.ep.t[row])}"
            f" (row {row}, {self.hardware} hardware): state {self.plant.state_names[state]!r} = "
            f"{float(self.x[row, state]):.6g}, beyond any vehicle's ±{STATE_LIMIT:g} (m, m/s, "
            f"rad). The substep integration was checked stable at make for the nominal parameters "
            f"(envs/stability.py), so the cause lies outside that check: a randomised draw "
            f"(randomize={dict(c.randomize)}), the nonlinear strut far from its equilibrium, "
            f"or non-finite inputs; a smaller physics_dt (now {c.physics_dt:g} s) or milder "
            f"parameters avoid it.")

    # --------------------------------------------------------------------------- helpers
    def _road_at(self, step: Array) -> Array:
        """Plant road input of every row over the first substep of control step ``step``."""
        return self.ep.road_inputs(np.arange(self.num_envs), step * self.config.substeps)

    def _signals_at(self, x: Array, road_input: Array) -> dict[str, Array]:
        """Signals at an instant, including the device and end-stop force there."""
        stroke, v_rel = self.plant.kinematics(x, road_input)
        device_force = self.device.force_at(v_rel)
        f_end = endstop_force(stroke, self.definition.travel_limit_m, self._k_stop[:, None])
        sig = self.plant.signals(x, device_force + f_end, road_input)
        sig["device_force"] = device_force
        return sig

    def _observe(self, sig: dict[str, Array], noise: Array, mask: Array | None = None) -> Array:
        """The first observation at a reset: the readings by the definition's sensor objects
        (which share their state arrays with :meth:`_read_sensors`), assembled as a step's."""
        readings = (None if self.config.observation == "state"
                    else self.definition.sensor_observation(self.sensors, sig, noise, mask))
        return self._observation(readings)

    def episode_metrics(self, row: int) -> dict[str, float]:
        """Ride metrics of the finished (or current) episode of ``row``, all over the
        physics-rate record (every substep, ``fs = 1 / physics_dt``).

        Comfort (``rms_acc``, ``peak_acc``, ISO 2631-1 ``a_w``, ``vdv``, ``mtvv``,
        ``crest_factor``) comes from the acceleration at every substep, with Wk applied at the
        physics rate; strokes, tyre loads and forces are RMS and maxima over the same instants.
        """
        ep, c = self.ep, self.config
        n = int(ep.t[row])
        m = n * c.substeps  # physics-rate samples
        k, w = self.n_actuators, self.plant.n_wheels
        return {
            **self.ride.values(row),
            "rms_stroke": math.sqrt(ep.sum_sq[row, 0] / (m * k)),
            "max_stroke": float(ep.max_stroke[row]),
            "rms_dynamic_tire_load_ratio": math.sqrt(ep.sum_sq[row, 1] / (m * w)),
            "rms_force": math.sqrt(ep.sum_sq[row, 2] / (m * k)),
            "endstop_contacts": int(ep.contacts[row]),
            # Some actuator's own power f · v_rel > 0 (Ahn et al. 2023 eq 29), counted in substeps
            # (a substep once, however many actuators inject): never, for semi-active hardware;
            # commands the device had to replace are counted apart, in control steps.
            "passivity_violations": int(ep.passivity_violations[row]),
            "infeasible_commands": int(ep.infeasible[row]),
            "steps": n,
        }
