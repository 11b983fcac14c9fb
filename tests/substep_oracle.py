"""The test oracle of the compiled step: the control step in NumPy, substep by substep.

:func:`oracle_advance` does what :func:`suspension_env.envs.kernel.advance` does for a
:class:`~suspension_env.envs.core.SuspensionCore` (the substep loop the kernel replaced), from
the plant's own NumPy methods (``BatchedPlant.step``, ``kinematics``, ``signals``) and the
device's ``force_at``, the road read from the episode's profiles by NumPy
(:func:`oracle_road`); :func:`oracle_command` and :func:`oracle_read_sensors` do what
``kernel.device_step`` and ``kernel.read_sensors`` do, by the device objects and the action
maps (``PlantDefinition.command``) and the sensor objects (``sensor_observation``).
:func:`use_oracle` runs a core on all three. The ride metrics and the comfort filters are fed
through their classes (``RunningRideMetrics.update``, ``ISOWeightingFilter.filter``;
tests/test_metrics.py checks those against the whole-record functions).
"""

from __future__ import annotations

import functools

import numpy as np

from suspension_env import metrics
from suspension_env.envs.config import COMFORT_CAP
from suspension_env.envs.core import SuspensionCore
from suspension_env.envs.plant_definition import endstop_force
from suspension_env.roads import interpolate_profile


def oracle_road(core: SuspensionCore) -> tuple[np.ndarray, np.ndarray]:
    """The plant's road input over the step's substeps and the one after, (N, S + 1, W), and the
    heights at the step's end, (N, W): each wheel's track interpolated by NumPy
    (:func:`~suspension_env.roads.interpolate_profile`) at ``x = v·t_k − lag``, the velocity
    input the forward difference of those heights over each substep."""
    c, ep = core.config, core.ep
    lay, S, dt = ep.layout, c.substeps, c.physics_dt
    wheels = np.arange(lay.wheel_track.size)
    road, now = [], []
    for i in range(core.num_envs):
        t = (ep.t[i] * S + np.arange(S + 2)) * dt  # t_k … t_{k+S+1}
        x = ep.speed_mps[i] * t[None] - lay.wheel_lag_m[:, None]  # (W, S + 2)
        z = interpolate_profile(ep.profile_x0_m[i], lay.dx_m, ep.profile[i], x)
        z = z[lay.wheel_track, wheels].T  # each wheel on its own track: (S + 2, W)
        road.append(np.diff(z, axis=0) / dt if lay.velocity_input else z[: S + 1])
        now.append(z[S])
    return np.stack(road), np.stack(now)


def use_oracle(core: SuspensionCore) -> None:
    """Run ``core``'s steps on the NumPy oracle instead of the compiled step."""
    core._command = functools.partial(oracle_command, core)
    core._advance = functools.partial(oracle_advance, core)
    core._read_sensors = functools.partial(oracle_read_sensors, core)


def oracle_command(core: SuspensionCore, action: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The device's step by the action map and the device object (NumPy)."""
    d = core.definition
    if core.hardware == "controlled":
        out, force_cmd = d.command(core.device, action, core._rate)
    else:
        out, force_cmd = d.reference_command(core.device, core._rate)
    return out.setting, np.asarray(force_cmd, dtype=float), out.passivity_violation


def oracle_read_sensors(core: SuspensionCore, sig: dict, mask: np.ndarray) -> np.ndarray:
    """The readings by the definition's ``sensor_observation`` on its sensor objects."""
    noise = core.ep.noise[np.arange(core.num_envs), core.ep.t]
    return core.definition.sensor_observation(core.sensors, sig, noise, mask)


def oracle_advance(core: SuspensionCore, setting: np.ndarray) -> bool:
    """One control step's substeps for every row of ``core``, the device's held setting
    (``setting``) already applied to ``core.device``; results written where the kernel writes
    them. ``False`` if a state left ±1e6."""
    c, d, ep, plant = core.config, core.definition, core.ep, core.plant
    n_rows, S = core.num_envs, c.substeps
    road, core._road_now[...] = oracle_road(core)
    limit, k_stop, half_dt = d.travel_limit_m, core._k_stop[:, None], 0.5 * c.physics_dt
    x, v_prev, stroke, rate = core.x, core._v_prev, core._stroke, core._rate
    peak = np.zeros_like(stroke)
    acc, tire, strokes, forces, rates = [], [], [], [], []
    for j in range(S):
        mid = stroke + half_dt * rate
        peak = np.maximum(peak, np.abs(mid))
        force = core.device.force_at(1.5 * rate - 0.5 * v_prev) + endstop_force(mid, limit,
                                                                                  k_stop)
        v_prev = rate
        x = plant.step(x, force, road[:, j])
        stroke, rate = plant.kinematics(x, road[:, j + 1])
        f_dev = core.device.force_at(rate)
        sig = plant.signals(x, f_dev + endstop_force(stroke, limit, k_stop), road[:, j + 1])
        acc.append(sig["acc"])
        tire.append(sig["tire_defl"])
        strokes.append(stroke)
        rates.append(rate)
        forces.append(f_dev)
    core.x[...], core._v_prev[...], core._stroke[...], core._rate[...] = x, v_prev, stroke, rate
    for name, rows in core._plant_arrays["slices"].items():
        core._y[:, rows] = sig[name].reshape(n_rows, -1)
    core._force[...] = forces[-1]
    acc = np.stack(acc, axis=1)
    strokes, rates, forces = (np.stack(a, axis=1) for a in (strokes, rates, forces))
    core._acc[...] = acc
    acc_wk = core.ride.update(acc)
    comfort = {None: acc, "Wk": acc_wk}.get(c.comfort_weighting)
    if comfort is None:
        comfort = core._comfort_filter.filter(acc)
    core._sums[:, 0] = np.minimum((comfort / core._comfort_scale[:, None]) ** 2,
                                  COMFORT_CAP).sum(axis=1)
    core._sums[:, 1] = (strokes ** 2).sum(axis=(1, 2))
    core._sums[:, 2] = ((np.stack(tire, axis=1) * core._tire_ratio[:, None]) ** 2).sum(axis=(1, 2))
    core._sums[:, 3] = (forces ** 2).sum(axis=(1, 2))
    core._contact[...] = np.any(peak > limit, axis=1)
    ep.max_stroke[...] = np.maximum(ep.max_stroke, np.abs(strokes).max(axis=(1, 2)))
    ep.passivity_violations += np.any(
        metrics.power(forces, rates) < -metrics.PASSIVITY_TOL_W, axis=2).sum(axis=1)
    ep.t += 1
    return bool(np.abs(x).max() <= 1e6)
