"""What a controller may know about the env it drives: one frozen, typed description.

A controller (a :mod:`baselines` law, an observer, a tuning run) is built from an env. Everything
it needs to know about that env — which plant and device it is, the state, observation and action
names, the action mode and its :mod:`~suspension_env.action_maps` map, the control and physics
periods, the sensor noise scale, the linear model, the device bounds, the travel limit and force
scale, the plant parameters, the road and speed it draws — is in :class:`ControllerSpec`, read
with ``env.unwrapped.controller_spec`` or :func:`suspension_env.controller_spec` (any single or
vector env, wrapped or not). Nothing else of the env's internals is part of the controller
interface; the true plant state, which oracle and diagnostic controllers compare with, is
``observation="state"`` or ``env.unwrapped.plant_state``.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import gymnasium as gym

from suspension_env import registration
from suspension_env.devices import CVDParams, SemiActiveDamperParams

#: The built-in values of :attr:`ControllerSpec.plant`, each a ``suspension_env.plants`` module
#: (a plant of your own names itself).
PLANTS = ("tractor", "macpherson", "quarter_car", "full_car")
#: Values of :attr:`ControllerSpec.device`: Ahn et al. 2023's semi-active damper (eqs 29–31),
#: Sohn et al. 2004's continuously variable damper (Table 3, eq 55), or an active force within
#: ±f_max.
DEVICES = ("semi_active", "cvd", "active")


@dataclass(frozen=True)
class ControllerSpec:
    """The env as a controller sees it (SI units; names as the env reports them).

    Identity: ``env_id``, ``plant`` (its definition's name: one of :data:`PLANTS` built in),
    ``device`` (one of :data:`DEVICES`), ``n_actuators``.

    Signals: ``state_names`` (the plant state, the head of an ``observation="state"``
    observation), ``observation_names`` (every observation entry, with unit, the previous actions
    last), ``observation`` (``"sensors"`` or ``"state"``), ``sensor_noise`` (the noise scale,
    1 = the datasheet values of :mod:`suspension_env.sensors`).

    Commands: ``action_modes`` (every mode the env accepts), ``action_mode`` (``"damping"`` or
    ``"force"``, the one it was made with) and ``action_map`` (the frozen map the
    env applies to an action: :class:`~suspension_env.action_maps.CoefficientMap`,
    ``HardnessMap`` or ``ForceMap``), ``force_scale_n`` (N per unit action in force mode),
    ``damper`` (the coefficient range and passivity rule of a semi-active damper, Ahn et al. 2023
    eqs 29–31; ``None`` otherwise), ``cvd`` (Sohn et al. 2004's Table 3 curves; ``None`` otherwise),
    ``actuator_lag_s`` and ``actuator_delay_s``.

    Timing: ``control_dt`` and ``physics_dt`` (s), ``duration_s`` and ``n_steps`` (control steps of
    an episode).

    Plant: ``params`` (the nominal parameter dataclass), ``randomize`` (the domain randomisation,
    category → relative half-range), ``linear_model`` (continuous ``control.StateSpace`` with named
    states, inputs and outputs; the Macpherson strut linearised), ``travel_limit_m`` (± stroke
    beyond which the end-stop acts), ``stroke_outputs`` (each actuator's stroke among the
    model's outputs) and ``velocity_signals`` (how each actuator's sprung and unsprung velocity
    follow from the model; :func:`baselines.observers.velocity_rows`), both declared by the
    plant definition.

    Scenario: ``road`` and ``speed_kmh`` (low, high), what ``reset`` draws;
    ``reward_weights`` and ``comfort_weighting`` as configured.

    Preview (the preview cars, :mod:`~suspension_env.envs.preview`): ``preview_m`` (distances
    ahead of each wheel, m; empty without a look-ahead sensor), ``preview_noise_m`` (σ, m),
    ``preview_delay_s`` (latency, s); ``context_in_obs`` (the observation ends with the
    episode's context before the previous actions, :mod:`~suspension_env.envs.extras`).
    """

    env_id: str
    plant: str
    device: str
    n_actuators: int
    state_names: tuple[str, ...]
    observation_names: tuple[str, ...]
    observation: str
    sensor_noise: float
    action_modes: tuple[str, ...]
    action_mode: str
    action_map: Any
    force_scale_n: float
    damper: SemiActiveDamperParams | None
    cvd: CVDParams | None
    actuator_lag_s: float
    actuator_delay_s: float
    control_dt: float
    physics_dt: float
    duration_s: float
    n_steps: int
    params: Any
    randomize: Mapping[str, float]
    linear_model: Any
    travel_limit_m: float
    stroke_outputs: tuple[str, ...]
    velocity_signals: Mapping[str, tuple[tuple[float, str, tuple[str, ...]], ...]]
    road: str
    speed_kmh: tuple[float, float]
    reward_weights: Mapping[str, float]
    comfort_weighting: str | None
    preview_m: tuple[float, ...] = ()
    preview_noise_m: float = 0.0
    preview_delay_s: float = 0.0
    context_in_obs: bool = False

    # Pickled as plain data (an env that holds its spec stays picklable): the read-only
    # mappings as dicts, the linear model as its matrices and labels (python-control's
    # StateSpace holds a local function).
    def __getstate__(self) -> dict[str, Any]:
        state = {k: dict(v) if isinstance(v, MappingProxyType) else v
                 for k, v in self.__dict__.items()}
        m = self.linear_model
        state["linear_model"] = {
            "A": m.A, "B": m.B, "C": m.C, "D": m.D, "dt": m.dt, "name": m.name,
            "states": list(m.state_labels), "inputs": list(m.input_labels),
            "outputs": list(m.output_labels)}
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        import control

        for k, v in state.items():
            if k in _MAPPINGS:
                v = MappingProxyType(v)
            elif k == "linear_model":
                v = control.ss(v["A"], v["B"], v["C"], v["D"], v["dt"], name=v["name"],
                               states=v["states"], inputs=v["inputs"], outputs=v["outputs"])
            object.__setattr__(self, k, v)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """Keyword arguments that make an env of the same physics, road, sensing and timing
        (``observation`` and ``action_mode`` left out: the caller chooses them), e.g. to tune a
        controller on training roads of this env's configuration."""
        preview = {"preview_m": self.preview_m, "preview_noise_m": self.preview_noise_m,
                   "preview_delay_s": self.preview_delay_s} if self.preview_m else {}
        return {**preview, "road": self.road, "speed_kmh": self.speed_kmh,
                "duration_s": self.duration_s,
                "control_dt": self.control_dt, "physics_dt": self.physics_dt,
                "sensor_noise": self.sensor_noise, "actuator_lag_s": self.actuator_lag_s,
                "actuator_delay_s": self.actuator_delay_s,
                "reward_weights": dict(self.reward_weights),
                "comfort_weighting": self.comfort_weighting, "params": self.params,
                "randomize": dict(self.randomize) or None}


#: The fields held as read-only mappings.
_MAPPINGS = ("randomize", "reward_weights", "velocity_signals")


def build_spec(definition: Any, config: Any, state_names: tuple[str, ...],
               observation_names: tuple[str, ...], n_actuators: int) -> ControllerSpec:
    """The :class:`ControllerSpec` of an env built on ``definition`` with ``config``."""
    return ControllerSpec(
        env_id=definition.env_id, plant=definition.plant_name, device=definition.device_kind,
        n_actuators=int(n_actuators), state_names=tuple(state_names),
        observation_names=tuple(observation_names), observation=config.observation,
        sensor_noise=float(config.sensor_noise),
        action_modes=tuple(definition.action_modes), action_mode=config.action_mode,
        action_map=definition.action_map, force_scale_n=float(definition.force_scale_n),
        damper=getattr(definition, "damper", None), cvd=getattr(definition, "cvd", None),
        actuator_lag_s=config.actuator_lag_s, actuator_delay_s=config.actuator_delay_s,
        control_dt=config.control_dt, physics_dt=config.physics_dt,
        duration_s=config.duration_s, n_steps=config.n_steps, params=config.params,
        randomize=MappingProxyType(dict(config.randomize)),
        linear_model=definition.linear_model(), travel_limit_m=float(definition.travel_limit_m),
        stroke_outputs=tuple(definition.stroke_outputs),
        velocity_signals=MappingProxyType(dict(definition.velocity_signals)),
        road=config.road, speed_kmh=tuple(config.speed_kmh),
        reward_weights=MappingProxyType(dict(config.reward_weights)),
        comfort_weighting=config.comfort_weighting, preview_m=tuple(config.preview_m),
        preview_noise_m=config.preview_noise_m, preview_delay_s=config.preview_delay_s,
        context_in_obs=config.context_in_obs)


@functools.cache
def _default_spec(env_id: str, observation: str, action_mode: str | None,
                  registry_version: int) -> ControllerSpec | None:
    kwargs = {"observation": observation}
    try:
        with gym.make(env_id, **kwargs) as env:
            spec = getattr(env.unwrapped, "controller_spec", None)
        if not isinstance(spec, ControllerSpec) or action_mode in (None, spec.action_mode):
            return spec if isinstance(spec, ControllerSpec) else None
        if action_mode not in spec.action_modes:
            return None
        with gym.make(env_id, action_mode=action_mode, **kwargs) as env:
            return env.unwrapped.controller_spec
    except (gym.error.Error, ValueError, TypeError):
        return None


def default_spec(env_id: str, observation: str = "sensors",
                 action_mode: str | None = None) -> ControllerSpec | None:
    """The :class:`ControllerSpec` of ``gym.make(env_id, observation=…, action_mode=…)`` with
    every other argument at its default (``action_mode=None``: the env's default mode), or
    ``None`` when there is no such env (an unknown id, observation or action mode). Cached per
    state of the registry (:mod:`suspension_env.registration`): what decides which controllers
    apply to an id, without the caller making an env."""
    return _default_spec(env_id, observation, action_mode, registration.version())


__all__ = ["DEVICES", "PLANTS", "ControllerSpec", "build_spec", "default_spec"]
