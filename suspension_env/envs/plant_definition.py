"""What differs between plants: the :class:`PlantDefinition` an env is built on (its plant,
device, reference hardware, sensors, road and reward scales), and the episode's road it draws.

One subclass per registered env, in ``envs/definitions.py`` (or in a module of your own,
``docs/architecture.md``, "How to add a plant or an env"); :class:`~suspension_env.envs.core.
SuspensionCore` runs any of them.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from suspension_env.devices import ActuatorOutput, Device
from suspension_env.envs.batched_plant import BatchedPlant
from suspension_env.roads import (
    PROFILE_SAMPLES_PER_WAVELENGTH,
    ROAD_CLASSES,
    RoadProfile,
    correlated_pair,
    iso8608,
    kmh_to_mps,
    one_minus_cos_bump,
    paved_unpaved_paved_profile,
    profile_dx_m,
    sine_sweep_bump,
)
from suspension_env.validation import (
    check_choice,
    check_positive,
)

if TYPE_CHECKING:
    import control

from suspension_env.envs.config import ROADS, EnvConfig, check_speed
from suspension_env.envs.extras import PreviewSensor

Array = np.ndarray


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
    acc_ref_m_s2: float
    acc_ref_speed_kmh: float = 60.0
    force_ref_n: float
    n_actuators_: int
    n_noise: int
    sensor_names: tuple[str, ...]
    sensor_recipe: tuple[tuple[str, str, str, int, int], ...]
    #: Each actuator's stroke (m, + extension) among the linear model's outputs, in actuator
    #: order (``ControllerSpec.stroke_outputs``: the end-stop guard's and the observers' strokes).
    stroke_outputs: tuple[str, ...]
    #: Each actuator's absolute ``"sprung"`` and ``"unsprung"`` vertical velocity (m/s) from
    #: the linear model, as a sum of terms ``(coefficient, kind, names)``: kind ``"state"`` (the
    #: named states), ``"output"`` (the named outputs' rows, no feedthrough) or ``"rate"`` (the
    #: rate ``C A`` of the named position outputs); one name per actuator
    #: (``ControllerSpec.velocity_signals``, read by :func:`baselines.observers.velocity_rows`;
    #: the stroke rate is the rate of :attr:`stroke_outputs`).
    velocity_signals: Mapping[str, tuple[tuple[float, str, tuple[str, ...]], ...]]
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

    def preview_sensor(self) -> PreviewSensor | None:
        """The look-ahead sensor of a preview car (``None``: no preview)."""
        return None

    @property
    @abstractmethod
    def wheelbase_m(self) -> float | None:
        """Front-to-rear axle distance (m), or ``None`` for a single axle."""

    @property
    @abstractmethod
    def endstop_stiffness_n_m(self) -> float:
        """End-stop spring rate (N/m)."""

    @property
    @abstractmethod
    def force_scale_n(self) -> float:
        """N per unit action in the ``"force"`` action mode."""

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
            check_speed("options['speed_kmh']", speed, self.config.physics_dt, speed)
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
            x = -behind + dx * np.arange(profile_samples(length, dx))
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


def profile_samples(length_m: float, dx_m: float) -> int:
    """Samples of a road ``length_m`` long at ``dx_m`` (as :func:`~suspension_env.roads.iso8608`
    counts them)."""
    return math.floor(length_m / dx_m + 1e-9) + 1


def endstop_force(stroke: Array, limit_m: float, stiffness_n_m: float) -> Array:
    """Stiff bump/rebound stop: ``−k (s − clip(s, −limit, limit))`` (N), zero inside the travel."""
    return -stiffness_n_m * (np.maximum(stroke - limit_m, 0.0) + np.minimum(stroke + limit_m, 0.0))
