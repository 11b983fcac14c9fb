"""Gymnasium front ends over :class:`~suspension_env.envs.core.SuspensionCore`.

:class:`SuspensionEnv` is the core with one row, :class:`SuspensionVectorEnv` the core with
``num_envs`` rows (Gymnasium's next-step autoreset), so they compute the same numbers.
"""

from __future__ import annotations

import dataclasses
import functools
import os
from collections.abc import Mapping
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from suspension_env.envs.config import make_config
from suspension_env.envs.core import SuspensionCore
from suspension_env.envs.plant_definition import PlantDefinition
from suspension_env.envs.spec import ControllerSpec, build_spec
from suspension_env.envs.stability import check_substep_stability

Array = np.ndarray

#: The constrained-MDP part of every env's docstring (appended by the env classes).
COST_SECTION = """
    ## Cost (constrained MDP)
    Every step's ``info["cost"]`` (float ≥ 0) is the number of end-stop contact events the step
    started (a contact lasting several steps costs once), so an episode's Σ cost equals its
    ``info["metrics"]["endstop_contacts"]``; ``info["costs"]`` names its parts
    (``{"endstop": …}``). The vector envs report them per row (a restarting row's step costs
    0). This is the convention Safety-Gymnasium, OmniSafe and FSRL read;
    :class:`~suspension_env.wrappers.CostTuple` returns their six-tuple ``(obs, reward, cost,
    terminated, truncated, info)``. The leaderboard holds every controller to the constraint
    (admissible: no more contacts than the end-stop reference on the same scenarios); the
    reward's ``endstop`` term keeps its weight, which a constrained learner sets to 0
    (``reward_weights={"endstop": 0}``).
"""


def available_memory_bytes() -> int:
    """Memory this machine can still give a process (bytes): Linux's ``MemAvailable``, else
    the physical memory."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def check_memory(core: SuspensionCore) -> None:
    """``ValueError`` naming ``num_envs`` when the core's episode buffers (the road's tracks,
    the observation noise, …; their size is known when they are allocated, before reset fills
    them) exceed :func:`available_memory_bytes`."""
    need = core.ep.buffers_nbytes()
    available = available_memory_bytes()
    if need > available:
        per_env = need / core.num_envs
        raise ValueError(
            f"num_envs={core.num_envs} needs about {need / 1e9:.3g} GB of episode buffers "
            f"({per_env / 1e6:.3g} MB per env for duration_s={core.config.duration_s:g} s at "
            f"physics_dt={core.config.physics_dt:g} s), more than the {available / 1e9:.3g} GB "
            f"available: at most {int(available // per_env)} envs fit (or shorten duration_s)")


def _check_action(action: Any, shape: tuple[int, ...]) -> Array:
    """A finite action of ``shape``, clipped to [-1, 1]; otherwise ``ValueError``."""
    a = np.asarray(action, dtype=float)
    if a.shape != shape:
        raise ValueError(f"action must have shape {shape}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"action must be finite (values in [-1, 1]), got {action!r}")
    return np.clip(a, -1.0, 1.0)


class _Common:
    """Spaces, the linear model and the parameters, shared by the single and the vector env."""

    definition_type: ClassVar[type[PlantDefinition]]

    def _setup(self, num_envs: int, kwargs: dict[str, Any]) -> None:
        config = make_config(self.definition_type, **kwargs)
        self.definition = self.definition_type(config)
        check_substep_stability(self.definition)
        try:  # the episode buffers are allocated untouched: reset would fill them
            self.core = SuspensionCore(self.definition, num_envs)
        except MemoryError:
            raise ValueError(f"num_envs={num_envs}: the episode buffers of duration_s="
                             f"{config.duration_s:g} s do not fit in memory") from None
        check_memory(self.core)
        self.core.check_definition = check_substep_stability
        self.config = config
        k = self.core.n_actuators
        obs_dim = len(self.observation_names)
        self.single_action_space = gym.spaces.Box(-1.0, 1.0, (k,), dtype=np.float32)
        # Physical signals have no hard bound: the largest float32, as Gymnasium's CartPole
        # bounds its velocities (an infinite bound is a warning of Gymnasium's env checker).
        high = np.finfo(np.float32).max
        self.single_observation_space = gym.spaces.Box(-high, high, (obs_dim,),
                                                       dtype=np.float32)

    @property
    def env_id(self) -> str:
        """The registered id, e.g. ``"suspension/TractorCabin-v0"``."""
        return self.definition.env_id

    @property
    def params(self) -> Any:
        """The nominal plant parameters (a frozen dataclass); see also ``episode_params``."""
        return self.config.params

    @property
    def linear_model(self) -> Any:
        """Continuous ``control.StateSpace`` of the controlled plant (Macpherson: linearised)."""
        return self.definition.linear_model()

    @property
    def control_dt(self) -> float:
        """Control period (s)."""
        return self.config.control_dt

    @property
    def physics_dt(self) -> float:
        """Physics substep (s): the sampling period of ``info["acc_substeps"]`` and of the
        acceleration record every metric is computed from."""
        return self.config.physics_dt

    @property
    def action_map(self) -> Any:
        """The device's action map for this env's ``action_mode``: a frozen
        :class:`~suspension_env.action_maps.CoefficientMap`, ``HardnessMap`` or ``ForceMap``,
        the arithmetic the env applies to an action and a controller inverts."""
        return self.definition.action_map

    def action_for_force(self, force_n: Any) -> Array:
        """The action (unclipped) asking for ``force_n`` (N per actuator); force mode only."""
        if self.config.action_mode != "force":
            raise ValueError(f"action_for_force needs action_mode='force', this env has "
                             f"{self.config.action_mode!r}")
        return self.action_map.force_action(np.asarray(force_n, dtype=float))

    def action_for_coefficient(self, c_n_s_m: Any) -> Array:
        """The action (unclipped) setting damping ``c_n_s_m`` (N·s/m) on a semi-active damper."""
        if self.config.action_mode != "damping" or not hasattr(self.definition,
                                                                "action_for_coefficient"):
            raise ValueError("action_for_coefficient needs a semi-active damper env with "
                             "action_mode='damping'")
        return self.definition.action_for_coefficient(c_n_s_m)

    @property
    def reference_names(self) -> dict[str, str]:
        """The env's two references, in words: ``"comfort"``, the reference hardware of
        ``reference_metrics()`` (reductions are against it), and ``"endstop"``, the end-stop
        reference of ``endstop_reference_metrics()`` (the admissibility bar)."""
        d = self.definition
        return {"comfort": d.reference_name,
                "endstop": d.endstop_reference_name or d.reference_name}

    @property
    def observation_names(self) -> tuple[str, ...]:
        """Name (with unit) of each observation entry."""
        head = (self.core.plant.state_names if self.config.observation == "state"
                else self.definition.sensor_names)
        return (*head, *self.core.extra_names,
                *(f"previous_action_{i}" for i in range(self.core.n_actuators)))

    def _reference_episodes(self) -> tuple[Array, list[dict[str, float]]]:
        """The reference hardware's episode on every row's current road, speed and sensor
        noise, from the same initial state (``reference_metrics()``): the comfort acceleration
        at every physics substep (N, T·S) and each row's metrics."""
        ref = SuspensionCore(self.definition, self.core.num_envs, hardware="reference")
        return self._hardware_episodes(ref, self.definition.neutral_action())

    def _endstop_reference_episodes(self) -> list[dict[str, float]]:
        """Each row's metrics under the end-stop reference (``endstop_reference_metrics()``):
        the reference hardware, or the env's device held at the definition's
        ``endstop_reference_setting`` (``"damping"`` mode, no lag or delay)."""
        d = self.definition
        if d.endstop_reference_setting is None:
            return self._reference_episodes()[1]
        held = type(d)(dataclasses.replace(self.config, action_mode="damping",
                                           actuator_lag_s=0.0, actuator_delay_s=0.0))
        core = SuspensionCore(held, self.core.num_envs)
        action = np.broadcast_to(held.action_map.action_for_setting(
            d.endstop_reference_setting), (core.n_actuators,))
        return self._hardware_episodes(core, action)[1]

    def _hardware_episodes(self, hardware: SuspensionCore, action: Array
                           ) -> tuple[Array, list[dict[str, float]]]:
        """``hardware`` (a core with as many rows as this env's, so a row's numbers are those
        it has alone) driven by the constant ``action`` over every row's current road, sensor
        noise and (randomised) vehicle from the same initial state: the comfort acceleration at
        every physics substep (N, T·S) and each row's metrics."""
        core = self.core
        if any(scenario is None for scenario in core.ep.scenarios):
            raise RuntimeError("call reset() before reference_metrics()")
        n = core.num_envs
        for name in ("profile", "profile_x0_m", "speed_mps", "noise"):  # the same road, noise
            setattr(hardware.ep, name, getattr(core.ep, name).copy())
        hardware.ep._at_steps = None
        hardware.ep.scenarios = list(core.ep.scenarios)
        hardware.ep.params = list(core.ep.params)
        for row, params in enumerate(core.ep.params):  # the same (randomised, or set by
            if params is not self.config.params:  # options["params"]) vehicle
                hardware.set_vehicle(row, params, own_car=bool(core.own_car[row]))
        hardware.start_rows(np.ones(n, dtype=bool))
        actions = np.tile(action, (n, 1))
        acc = [hardware.step(actions)[3]["acc_substeps"] for _ in range(core.horizon)]
        return np.concatenate(acc, axis=1), [hardware.episode_metrics(row) for row in range(n)]

    @functools.cached_property
    def controller_spec(self) -> ControllerSpec:
        """What a controller may know about this env, frozen (:mod:`~suspension_env.envs.spec`):
        plant, device, names, action mode and map, periods, noise, linear model, bounds."""
        return build_spec(self.definition, self.config, tuple(self.core.plant.state_names),
                          self.observation_names, self.core.n_actuators)


def first_row_info(info: Mapping[str, Any]) -> dict[str, Any]:
    """``row_infos(info, 1)[0]`` for a one-row core, without the per-key list building: the
    single env's step calls it every step."""
    out: dict[str, Any] = {}
    for key, value in info.items():
        if type(value) is dict:  # the core's own info: plain dicts (no ABC check per key)
            out[key] = {name: float(v[0]) for name, v in value.items()}
        elif value.ndim == 1:
            out[key] = value[0].item()
        else:
            out[key] = value[0].copy()
    return out


def row_infos(info: Mapping[str, Any], n: int) -> list[dict[str, Any]]:
    """Split the core's batched step info into each row's single-env info: Python scalars
    where a signal has one value per row, arrays (copies) otherwise, dicts of floats."""
    columns: dict[str, list[Any]] = {}
    for key, value in info.items():
        if isinstance(value, Mapping):
            per_row = zip(*(np.asarray(v, dtype=float).tolist() for v in value.values()),
                          strict=True)
            columns[key] = [dict(zip(value, entries, strict=True)) for entries in per_row]
            continue
        v = np.asarray(value)
        columns[key] = v.tolist() if v.ndim == 1 else list(v.copy())
    rows = [dict(zip(columns, entries, strict=True)) for entries in zip(*columns.values(),
                                                                         strict=True)]
    if len(rows) != n:
        raise ValueError(f"info holds {len(rows)} rows, expected n = {n}")
    return rows


class SuspensionEnv(_Common, gym.Env):
    """Base of the single environments; see the subclasses for the user documentation.

    An episode is ``duration_s`` long: the env truncates itself after ``config.n_steps =
    round(duration_s / control_dt)`` steps (nothing registers a ``max_episode_steps``).
    ``info["metrics"]`` holds the episode's ride metrics so far at every step (the running sums
    of :class:`~suspension_env.envs.core.SuspensionCore`, about 10 µs a step), so the step that
    ends the episode carries its metrics whether the env truncated it or a ``TimeLimit`` did.

    ``render_mode="rgb_array"`` makes :meth:`render` return the side view of
    :mod:`~suspension_env.envs.rendering` as an (H, W, 3) uint8 array; ``"human"`` shows it in
    a Matplotlib window after every step (an interactive backend is needed). Frames come at the
    control rate, ``metadata["render_fps"] = 1 / control_dt``.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["human", "rgb_array"]}

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode must be None, 'human' or 'rgb_array', got "
                             f"{render_mode!r}")
        self._setup(1, kwargs)
        self.action_space = self.single_action_space
        self.observation_space = self.single_observation_space
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.config.control_dt)}
        self._view = None
        if render_mode is not None:
            from suspension_env.envs.rendering import SideView

            self._view = SideView(self.env_id, self.definition.travel_limit_m,
                                  self.config.physics_dt, render_mode)
        self._last_output: tuple[Array, Array, bool] | None = None  # force, setting, end-stop

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[Array, dict[str, Any]]:
        super().reset(seed=seed)
        obs = self.core.reset_rows(np.ones(1, dtype=bool), [self.np_random], [options or {}])
        self._last_output = None
        if self._view is not None:
            self._view.reset()
            if self.render_mode == "human":
                self.render()
        return obs[0].astype(np.float32), self._reset_info(0)

    def _reset_info(self, row: int) -> dict[str, Any]:
        scenario = self.core.ep.scenarios[row]
        return {"road_profile": scenario.road, "speed_kmh": scenario.speed_kmh}

    @property
    def episode_params(self) -> Any:
        """The current episode's parameters: ``params``, or their draw when ``randomize`` is set."""
        return self.core.ep.params[0]

    @property
    def plant_state(self) -> Array:
        """A copy of the true plant state now, ``controller_spec.state_names`` order (the
        oracle's view, e.g. to score an observer's estimate against)."""
        return self.core.x[0].copy()

    def step(self, action: Any) -> tuple[Array, float, bool, bool, dict[str, Any]]:
        if self.core.ep.scenarios[0] is None or self.core.ep.t[0] >= self.core.horizon:
            raise RuntimeError("the episode has ended or not started: call reset() first")
        a = _check_action(action, self.action_space.shape)
        obs, reward, truncated, info = self.core.step(a[None])
        out = first_row_info(info)
        # The episode so far, at every step: Gymnasium's TimeLimit (gym.make(...,
        # max_episode_steps=m)) truncates after this method returns, without telling the env,
        # so the metrics must already be here on whichever step ends the episode.
        out["metrics"] = self.core.episode_metrics(0)
        if self._view is not None:
            self._view.record(out["acc_substeps"])
            self._last_output = (info["force"][0], info["setting"][0], bool(out["endstop"]))
            if self.render_mode == "human":
                self.render()
        return obs[0].astype(np.float32), float(reward[0]), False, bool(truncated[0]), out

    def render(self) -> Array | None:
        """The side view now (``"rgb_array"``), or ``None`` after drawing it (``"human"``);
        without a ``render_mode``, a warning and ``None``, as Gymnasium's envs do."""
        if self._view is None:
            gym.logger.warn("render() called without a render_mode: make the env with "
                            "render_mode='rgb_array' or 'human'")
            return None
        if self.core.ep.scenarios[0] is None:
            raise RuntimeError("call reset() before render()")
        from suspension_env.envs.rendering import corners_now

        corners, endstop = corners_now(self.core, self._last_output)
        return self._view.draw(corners, int(self.core.ep.t[0]) * self.config.control_dt,
                               endstop)

    def close(self) -> None:
        if self._view is not None:
            self._view.close()
        super().close()

    def reference_metrics(self) -> dict[str, float]:
        """Ride metrics of the env's reference hardware over the current episode's road.

        The reference (tractor → rubber rear mount; Macpherson → passive damper c_p; cars →
        passive, u = 0; in words: ``reference_names["comfort"]``) is simulated on the same
        road, speed and sensor noise from the same initial state, so a reduction ratio is always
        "same road, same seed". The end-stop constraint has its own reference,
        :meth:`endstop_reference_metrics` (``reference_names["endstop"]``), the same hardware
        except on Macpherson-v0.
        """
        return self.reference_episode()["metrics"]

    def reference_episode(self) -> dict[str, Any]:
        """The reference hardware's whole episode on the current road (see
        :meth:`reference_metrics`): the comfort acceleration ``acc`` at every physics substep
        (T·S,), sampled at ``1 / physics_dt``, and the episode's ``metrics``."""
        acc, row_metrics = self._reference_episodes()
        return {"acc": acc[0], "metrics": row_metrics[0]}

    def endstop_reference_metrics(self) -> dict[str, float]:
        """Ride metrics of the env's end-stop reference over the current episode's road: the
        bar of the leaderboard's constraint (admissible: no more end-stop contacts than it).

        It is the reference hardware (:meth:`reference_metrics`), except where the env's
        device cannot reproduce that hardware's force (``endstop_reference_setting`` of the
        env's definition; Macpherson-v0: the CVD of Table 3 gives 386–600 N at −1 m/s where the
        passive damper gives 2000 N): there it is the device held at that setting, without lag
        or delay (Macpherson-v0: the hardest curve, h = 1), on the same road and seed.
        """
        return self._endstop_reference_episodes()[0]


class SuspensionVectorEnv(_Common, VectorEnv):
    """Batched NumPy version of a :class:`SuspensionEnv`; sub-env ``i`` is seeded ``seed + i``.

    Episodes last ``duration_s``, or ``max_episode_steps`` control steps if that is shorter
    (the vector env applies it itself; ``gymnasium.make_vec`` passes it on). The rows that end
    in a step carry their episode's ``info["metrics"]`` (masked by ``info["_metrics"]``), equal
    to the single env's on that step; the single env also reports them on the other steps.
    """

    metadata: ClassVar[dict[str, Any]] = {"autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, render_mode: str | None = None,
                 max_episode_steps: int | None = None, **kwargs: Any) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        if max_episode_steps is not None and (
                isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int)
                or max_episode_steps < 1):
            raise ValueError(f"max_episode_steps must be an integer >= 1 or None, got "
                             f"{max_episode_steps!r}")
        if render_mode is not None:
            raise ValueError(f"render_mode must be None (no rendering), got {render_mode!r}")
        self.num_envs = num_envs
        self._setup(num_envs, kwargs)
        self.core.horizon = min(self.config.n_steps, max_episode_steps or self.config.n_steps)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self._rngs = [seeding.np_random(None)[0] for _ in range(num_envs)]
        self._needs_reset = np.zeros(num_envs, dtype=bool)

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[Array, dict[str, Any]]:
        if seed is None:
            seeds: list[int | None] = [None] * self.num_envs
        elif isinstance(seed, int):
            seeds = [seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must be an int or a list of {self.num_envs}, got {seed!r}")
        for i, s in enumerate(seeds):
            if s is not None or seed is None:
                self._rngs[i] = seeding.np_random(s)[0]
        rows = np.ones(self.num_envs, dtype=bool)
        obs = self.core.reset_rows(rows, self._rngs, self._row_options(options or {}))
        self._needs_reset[:] = False
        return obs.astype(np.float32), self._reset_info(rows)

    def _row_options(self, options: Mapping[str, Any]) -> list[dict[str, Any]]:
        """Each row's reset options: a list or array value holds one entry per row."""
        out: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for key, value in options.items():
            if isinstance(value, list | tuple | np.ndarray):
                if len(value) != self.num_envs:
                    raise ValueError(f"options[{key!r}] must be one value or a list of "
                                     f"{self.num_envs} (one per env), got {len(value)}")
                for row, entry in zip(out, value, strict=True):
                    row[key] = entry.item() if isinstance(entry, np.generic) else entry
            else:
                for row in out:
                    row[key] = value
        return out

    def reference_metrics(self) -> list[dict[str, float]]:
        """Each row's :meth:`SuspensionEnv.reference_metrics` over its current episode's road:
        the reference hardware simulated for all rows at once, equal to the single env's."""
        return self._reference_episodes()[1]

    def endstop_reference_metrics(self) -> list[dict[str, float]]:
        """Each row's :meth:`SuspensionEnv.endstop_reference_metrics`, all rows at once."""
        return self._endstop_reference_episodes()

    @property
    def plant_state(self) -> Array:
        """A copy of every row's true plant state now, (num_envs, n_states)."""
        return self.core.x.copy()

    def _reset_info(self, rows: Array) -> dict[str, Any]:
        scenarios = self.core.ep.scenarios
        return {"road_profile": np.array([s.road for s in scenarios], dtype=object),
                "_road_profile": rows.copy(),
                "speed_kmh": np.array([s.speed_kmh for s in scenarios]),
                "_speed_kmh": rows.copy()}

    def step(self, actions: Any) -> tuple[Array, Array, Array, Array, dict[str, Any]]:
        if self.core.ep.scenarios[0] is None:
            raise RuntimeError("call reset() before step()")
        a = _check_action(actions, self.action_space.shape)
        # Rows that ended last step restart now and ignore their action (next-step autoreset):
        # the core steps them once more into its spare step, then they are reset.
        resetting = self._needs_reset.copy()
        obs, reward, truncated, info = self.core.step(a)
        if resetting.any():
            obs_reset = self.core.reset_rows(resetting, self._rngs, [{}] * self.num_envs)
            obs[resetting] = obs_reset[resetting]
            reward[resetting] = 0.0
            truncated[resetting] = False
            # The restarting rows' spare step belongs to no episode: it costs nothing.
            info["cost"][resetting] = 0.0
        info = self._mask_info(info, ~resetting)
        if truncated.any():
            info["metrics"] = {}
            for i in np.flatnonzero(truncated):
                for key, value in self.core.episode_metrics(i).items():
                    info["metrics"].setdefault(key, np.zeros(self.num_envs))[i] = value
            info["_metrics"] = truncated.copy()
        self._needs_reset = truncated.copy()
        terminated = np.zeros(self.num_envs, dtype=bool)
        return obs.astype(np.float32), reward, terminated, truncated, info

    # ----------------------------------------------------------- row-level access (adapters)
    # For adapters with another autoreset rule (SB3's same-step autoreset, agents/vec_env.py):
    # the rows advanced and restarted directly, with no autoreset of their own.
    def reset_rows(self, rows: Array, rngs: list[np.random.Generator],
                   options: list[dict[str, Any]]) -> Array:
        """Start the episodes of ``rows`` (bool mask), row ``i`` drawing from ``rngs[i]`` with
        reset options ``options[i]``; returns every row's observation (float64)."""
        return self.core.reset_rows(rows, rngs, options)

    def step_rows(self, actions: Array) -> tuple[Array, Array, Array, dict[str, Any]]:
        """Advance every row one control step with ``actions`` (already checked and clipped),
        without autoreset: ``(obs, reward, truncated, info)``, the batched step info."""
        return self.core.step(actions)

    def row_scenario(self, row: int) -> Any:
        """Row ``row``'s current road and speed (``.road``, ``.speed_kmh``), ``None`` before
        its first reset."""
        return self.core.ep.scenarios[row]

    def episode_metrics(self, row: int) -> dict[str, float]:
        """Ride metrics of row ``row``'s episode so far (``info["metrics"]`` at its end)."""
        return self.core.episode_metrics(row)

    @staticmethod
    def _mask_info(info: dict[str, Any], valid: Array) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in info.items():
            out[key] = value
            out[f"_{key}"] = valid.copy()
        return out
