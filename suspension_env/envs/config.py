"""An env's configuration: the keyword arguments of ``gym.make`` validated against its plant
definition (:func:`make_config` → :class:`EnvConfig`), and the per-episode randomisation of the
plant parameters (``randomize``: :func:`draw_params`).

Every argument is checked with the accepted range in its message, and unknown arguments are
refused by name; ``EnvConfig`` is frozen, so an env's configuration cannot change after
``make``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from suspension_env.envs import extras
from suspension_env.roads import (
    ISO8608_BAND_CPM,
    ROAD_CLASSES,
    max_speed_mps,
)
from suspension_env.validation import (
    check_choice,
    check_nonnegative,
    check_positive,
    check_range,
)

if TYPE_CHECKING:
    from suspension_env.envs.plant_definition import PlantDefinition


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
    low, high = _speed_range(speed)
    check_positive("duration_s", v["duration_s"])
    check_positive("control_dt", v["control_dt"])
    check_positive("physics_dt", v["physics_dt"])
    ratio = v["control_dt"] / v["physics_dt"]
    if ratio < 1 - _RATIO_TOL or abs(ratio - round(ratio)) > _RATIO_TOL * ratio:
        raise ValueError(f"control_dt must be a whole multiple (>= 1) of physics_dt, got "
                         f"control_dt={v['control_dt']!r}, physics_dt={v['physics_dt']!r}")
    if v["duration_s"] < v["control_dt"]:
        raise ValueError(f"duration_s must be >= control_dt, got {v['duration_s']!r}")
    check_speed("speed_kmh", high, v["physics_dt"], speed)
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
    if not (_classes(classes) and len(classes) == 2):
        raise ValueError("paved_unpaved_classes must be a (paved, unpaved) pair of ISO 8608 "
                         f"classes among {list(ROAD_CLASSES)}, got {classes!r}")
    road_classes = v["road_classes"]
    if road_classes is None:
        road_classes = definition.random_road_classes
    if not _classes(road_classes):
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


def _speed_range(speed: Any) -> tuple[float, float]:
    """``speed_kmh`` (one speed or a ``(low, high)`` range) as ``(low, high)``, checked."""
    if not isinstance(speed, tuple | list):
        check_positive("speed_kmh", speed)
        return float(speed), float(speed)
    if len(speed) != 2:
        raise ValueError(f"speed_kmh must be a number or a (low, high) pair, got {speed!r}")
    check_positive("speed_kmh low", speed[0])
    check_positive("speed_kmh high", speed[1])
    if speed[0] > speed[1]:
        raise ValueError(f"speed_kmh must be (low, high) with low <= high, got {speed!r}")
    return float(speed[0]), float(speed[1])


def _classes(value: Any) -> bool:
    """Whether ``value`` is a non-empty list or tuple of ISO 8608 classes."""
    return isinstance(value, tuple | list) and bool(value) and all(
        c in ROAD_CLASSES for c in value)


def check_speed(name: str, speed_kmh: float, physics_dt: float, given: Any) -> None:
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
