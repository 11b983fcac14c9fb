"""The simulation shared by every environment, single and batched.

One :class:`SuspensionCore` advances ``N`` environments together; the single Gymnasium env is
the core with ``N = 1`` and the vector env the core with ``N`` rows, so both run the same code on
the same numbers (docs/architecture.md, "One control step"):

road (drawn per episode from the episode's Generator) → actuator (the action becomes a feasible
force; passivity, bounds, lag, delay) → ``control_dt / physics_dt`` plant substeps, each with the
device force at the current stroke rate plus the end-stop force → sensors → reward components →
``info``.

What differs between plants lives in a :class:`~suspension_env.envs.plant_definition.
PlantDefinition` (``envs/definitions.py``); the env's validated arguments in an
:class:`~suspension_env.envs.config.EnvConfig`.
Everything exogenous to an episode — the scenario, the road and every sensor-noise sample — is
drawn at reset from that episode's Generator, so an environment inside a batch keeps exactly the
random stream it would have alone.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from suspension_env import metrics
from suspension_env.envs import extras, kernel
from suspension_env.envs.config import (
    COMFORT_CAP,
    REWARD_COMPONENTS,
    STATE_LIMIT,
    context_fields,
    draw_params,
)
from suspension_env.envs.plant_definition import (
    EpisodeRoad,
    PlantDefinition,
    endstop_force,
    profile_samples,
)
from suspension_env.roads import wheel_layout

Array = np.ndarray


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
        n_x = profile_samples(d.road_length_m(c.speed_kmh[1]), layout.dx_m)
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
        noisy = self.preview is not None and self.preview.noise_m > 0.0
        self._preview_noise = zeros((num_envs, T + 1, self.preview.n_entries if noisy else 0))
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
                self._context[i] = extras.context_vector(
                    context_fields(c.params), c.params, ep.params[i], scenario.speed_kmh,
                    scenario.road, c.speed_kmh)
        return self.start_rows(rows)

    def _episode_params(self, drawn: Any, option: Any) -> Any:
        """``options["params"]`` over ``drawn`` (the nominal parameters or their ``randomize``
        draw), checked by the parameter dataclass and by :attr:`check_definition` (the envs'
        substep-stability check), as ``params=`` is at make."""
        params = (option if isinstance(option, self.definition.params_type)
                  else extras.episode_params(drawn, option))
        if self.check_definition is not None:
            self.check_definition(type(self.definition)(dataclasses.replace(
                self.config, params=params, randomize={})))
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
