"""The compiled control step (numba): the device, the physics substeps, the reward, the sensors.

``SuspensionCore.step`` calls four functions, each looping over the ``N`` rows:
:func:`device_step` (the action → the device setting held over the step), :func:`advance` (the
substeps), :func:`score_step` (the reward's components, the cost, the episode counters) and
:func:`read_sensors` (the next observation's readings).

:func:`advance` takes the state of ``N`` rows at a control instant, the device setting each row
holds over the step and the episode's road, and runs the ``S`` physics substeps of the step:

* the road under each wheel at each substep instant ``t_k = k·dt``: the linear interpolation of
  its track's profile (stored once per episode on the fixed grid of
  :func:`~suspension_env.roads.profile_dx_m`) at the wheel's position ``x = v·t_k − lag``, the
  rear wheels ``L_wb`` behind the front ones (Ahn et al. 2023, eq (33)); a velocity-input plant (the
  tractor, Ahn et al. 2023 eq (37)) holds the forward difference ``(z(t_{k+1}) − z(t_k)) / dt`` over
  ``[t_k, t_{k+1})``, so its zero-order hold integrates exactly to the interpolated height;
* the device force at the stroke rate extrapolated to the substep midpoint (``1.5 v_j −
  0.5 v_{j−1}``; the force law of the held setting: a damping coefficient ``f = −c v``
  (Ahn et al. 2023 eq 30), an active force, or the CVD hardness between the Table 3 curves of
  Sohn et al. 2004), plus the end-stop spring at the midpoint stroke where it leaves the travel;
* the plant over the substep: the exact zero-order hold ``x⁺ = [A_d B_d] [x; f; r]`` of the
  linear plants, or one RK4 step of the Macpherson strut (Sohn et al. 2004 eqs 1–2, as corrected in
  :mod:`suspension_env.plants.macpherson`);
* the outputs at the end of the substep (the device force at that instant's rate, the end-stop
  force at its stroke), and from them everything scored at the physics rate: the ISO 2631-1
  ride metrics (:func:`~suspension_env.metrics.ride_sample`), the reward's weighted comfort
  acceleration, the squared strokes, tyre load ratios and forces, the largest stroke, the
  substeps at which a device injected power, the end-stop contacts.

Each row is computed on its own, in the same order of operations whatever ``N``, so one env
equals the same env inside a vector env bit for bit by construction. The plain NumPy substep
loop this kernel replaced, the NumPy devices and sensors, are kept as the test oracle
(``tests/substep_oracle.py``), and the kernel equals it to round-off on every env, in and out of
end-stop contact.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from suspension_env.devices.cvd import TABLE3, TABLE3_SLOPE, V_PIECE_COMP, V_PIECE_EXT
from suspension_env.metrics import ride_sample, sos_sample
from suspension_env.plants.macpherson import (
    derivative_row,
    kinematics_row,
    rk4_row,
    tire_deflection_row,
)

Array = np.ndarray

#: Plant kinds: the linear ZOH plants, the nonlinear strut.
LINEAR, STRUT = 0, 1
#: Device force laws (``Device.force_law``): ``f = −setting · v``, ``f = setting``, the CVD.
VISCOUS, CONSTANT, CVD = 0, 1, 2
FORCE_LAW_CODES = {"viscous": VISCOUS, "constant": CONSTANT, "nonlinear": CVD}
#: The reward's comfort acceleration: unweighted, Wk (the ride metrics' filter), or Wd.
COMFORT_RAW, COMFORT_WK, COMFORT_WD = 0, 1, 2
#: Rows of a strut's output vector (the linear plants' are their signal rows).
STRUT_OUTPUTS = {"acc": slice(0, 1), "stroke": slice(1, 2), "stroke_rate": slice(2, 3),
                 "tire_defl": slice(3, 4)}


# ------------------------------------------------------------------------------- the device
@njit(cache=True, inline="always")
def _horner(coef: Array, x: float) -> float:
    value = coef[-1]
    for k in range(coef.shape[0] - 2, -1, -1):
        value = value * x + coef[k]
    return value


@njit(cache=True, inline="always")
def cvd_curves(v: float, fit_low: float, fit_high: float) -> tuple[float, float]:
    """Hard and soft CVD force (N, sprung side) at stroke rate ``v``: Sohn et al. 2004 Table 3,
    extended along the end tangents beyond ``[fit_low, fit_high]``
    (:func:`~suspension_env.devices.cvd.cvd_curves`)."""
    xc = min(max(v, fit_low), fit_high)
    piece = (xc >= V_PIECE_COMP) + (xc > 0.0) + (xc > V_PIECE_EXT)
    hard = _horner(TABLE3[piece, 0], xc) + _horner(TABLE3_SLOPE[piece, 0], xc) * (v - xc)
    soft = _horner(TABLE3[piece, 1], xc) + _horner(TABLE3_SLOPE[piece, 1], xc) * (v - xc)
    return -hard, -soft


@njit(cache=True, inline="always")
def device_force(law: int, setting: float, v: float, cvd_fit: Array) -> float:
    """Force (N) of a held ``setting`` at stroke rate ``v`` (m/s) under the force ``law``."""
    if law == VISCOUS:
        return -setting * v
    if law == CONSTANT:
        return setting
    hard, soft = cvd_curves(v, cvd_fit[0], cvd_fit[1])
    force = (1.0 - setting) * soft + setting * hard  # convex: stays between the curves
    return min(max(force, min(hard, soft)), max(hard, soft))


@njit(cache=True, inline="always")
def endstop_force(stroke: float, limit_m: float, stiffness_n_m: float) -> float:
    """The end-stop spring ``−k (s − clip(s, −limit, limit))`` (N), 0 inside the travel."""
    return -stiffness_n_m * (max(stroke - limit_m, 0.0) + min(stroke + limit_m, 0.0))


# --------------------------------------------------------------------------------- the road
@njit(cache=True)
def wheel_height(profile: Array, i: int, track: int, x0: float, dx: float, speed: float,
                 lag: float, k: int, dt: float) -> float:
    """Road height (m) under a wheel ``lag`` m behind the front axle at ``t = k·dt``: row
    ``i``'s ``track`` (samples at ``x0 + n·dx``) linearly interpolated at ``x = v·t − lag``;
    constant beyond the grid's ends."""
    s = (speed * (k * dt) - lag - x0) / dx
    last = profile.shape[2] - 1
    s = min(max(s, 0.0), float(last))
    n = min(int(s), last - 1)  # floor, as s >= 0
    frac = s - n
    return profile[i, track, n] * (1.0 - frac) + profile[i, track, n + 1] * frac


@njit(cache=True)
def wheel_heights(profile: Array, x0: Array, dx: float, speed: Array, wheel_track: Array,
                  wheel_lag: Array, rows: Array, k: Array, dt: float, out: Array) -> None:
    """``out[r, b]``: the height (m) under wheel ``b`` of row ``rows[r]`` at ``k[r]·dt``
    (:func:`wheel_height`), the same numbers the kernel reads."""
    for r in range(rows.shape[0]):
        i = rows[r]
        for b in range(wheel_track.shape[0]):
            out[r, b] = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i],
                                     wheel_lag[b], k[r], dt)


# ------------------------------------------------------------------------------- the kernel
@njit(cache=True)
def advance(  # noqa: C901 - one loop over rows × substeps; its branches are the plant kinds
    # the rows' state, advanced in place
    x: Array, v_prev: Array, stroke: Array, rate: Array, t: Array,
    # the step's inputs: held settings; the episode road: profiles (N, n_tracks, L) at
    # x0 + n·dx, each row's x0 and speed, each wheel's track and lag, the road input's kind;
    # the heights under the wheels at the control instant the step ends on (N, W), written
    setting: Array, profile: Array, x0: Array, dx: float, speed: Array, wheel_track: Array,
    wheel_lag: Array, velocity_input: bool, road_now: Array,
    # the plant: kind, per-row matrices or strut constants (index ``which[i]``)
    kind: int, which: Array, step_m: Array, kin_m: Array, out_m: Array, strut_c: Array,
    acc_row: int, tire_row: int,
    # the device and the end-stops
    law: int, cvd_fit: Array, dt: float, limit: float, k_stop: Array, substeps: int,
    # the ride metrics' state (metrics.RunningRideMetrics), advanced in place
    wk_sos: Array, wk_z: Array, ring: Array, count: Array, ride_sums: Array, ride_max: Array,
    window_sum: Array,
    # the reward's comfort weighting: mode, Wd filter, scale per row, cap; each row's tyre
    # ratios (1/m, N × W; the end-stop rates k_stop are per row too, N/m)
    comfort_mode: int, wd_sos: Array, wd_z: Array, comfort_scale: Array, comfort_cap: float,
    tire_ratio: Array, passivity_tol_w: float,
    # outputs: outputs at the control instant, the physics-rate acceleration, contact, the
    # step's sums [comfort, stroke², tyre ratio², force²], the device force at the instant;
    # episode counters advanced in place
    y_last: Array, acc_out: Array, contact: Array, sums: Array, force_last: Array,
    max_stroke: Array, passivity_violations: Array,
) -> bool:
    """Advance every row one control step (module docstring); ``False`` if a state left
    ±1e6 or became NaN (the caller names the row)."""
    n_rows, n = x.shape
    k = v_prev.shape[1]
    w = wheel_track.shape[0]
    half_dt = 0.5 * dt
    finite = True
    force = np.empty(k)
    x_new = np.empty(n)
    work = np.empty((5, 4))
    strut_y = np.empty(4)
    # Heights under the wheels at t_k, t_{k+1} and (velocity input) t_{k+2}; the road input
    # over the substep [t_k, t_{k+1}) and over the next one (the outputs at t_{k+1} read it).
    z_a = np.empty(w)
    z_b = np.empty(w)
    z_c = np.empty(w)
    road0 = np.empty(w)
    road1 = np.empty(w)
    for i in range(n_rows):
        m = which[i]
        k0 = t[i] * substeps
        for b in range(w):
            z_a[b] = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i],
                                  wheel_lag[b], k0, dt)
            z_b[b] = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i],
                                  wheel_lag[b], k0 + 1, dt)
            if velocity_input:
                z_c[b] = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i],
                                      wheel_lag[b], k0 + 2, dt)
        peak = 0.0
        acc_sq = 0.0
        stroke_sq = 0.0
        tire_sq = 0.0
        force_sq = 0.0
        for j in range(substeps):
            for b in range(w):
                if velocity_input:
                    road0[b] = (z_b[b] - z_a[b]) / dt
                    road1[b] = (z_c[b] - z_b[b]) / dt
                else:
                    road0[b] = z_a[b]
                    road1[b] = z_b[b]
            # The force held over the substep, at its midpoint (second order, as the ZOH).
            for a in range(k):
                mid = stroke[i, a] + half_dt * rate[i, a]
                peak = max(peak, abs(mid))
                force[a] = device_force(law, setting[i, a], 1.5 * rate[i, a] - 0.5 * v_prev[i, a],
                                        cvd_fit)
                if abs(mid) > limit:
                    force[a] += endstop_force(mid, limit, k_stop[i])
                v_prev[i, a] = rate[i, a]
            if kind == LINEAR:
                for p in range(n):
                    x_new[p] = _output(step_m, m, p, x, i, force, road0)
                for p in range(n):
                    x[i, p] = x_new[p]
                for a in range(2 * k):
                    total = 0.0
                    for q in range(n):
                        total += kin_m[m, a, q] * x[i, q]
                    for b in range(w):
                        total += kin_m[m, a, n + b] * road1[b]
                    if a < k:
                        stroke[i, a] = total
                    else:
                        rate[i, a - k] = total
            else:
                rk4_row(strut_c[m], x[i], force[0], road0[0], dt, work)
                s, v = kinematics_row(strut_c[m], x[i])
                stroke[i, 0] = s
                rate[i, 0] = v
            # The outputs at the end of the substep: device force at this rate, end-stop.
            injected = False
            for a in range(k):
                f_dev = device_force(law, setting[i, a], rate[i, a], cvd_fit)
                force_last[i, a] = f_dev
                force_sq += f_dev * f_dev
                if -(f_dev * rate[i, a]) < -passivity_tol_w:
                    injected = True
                s = stroke[i, a]
                stroke_sq += s * s
                max_stroke[i] = max(max_stroke[i], abs(s))
                force[a] = f_dev
                if abs(s) > limit:
                    force[a] += endstop_force(s, limit, k_stop[i])
            if injected:
                passivity_violations[i] += 1
            if kind == LINEAR:
                if j == substeps - 1:
                    rows_needed = out_m.shape[1]
                    for p in range(rows_needed):
                        y_last[i, p] = _output(out_m, m, p, x, i, force, road1)
                    acc = y_last[i, acc_row]
                    for b in range(w):
                        d_tire = y_last[i, tire_row + b] * tire_ratio[i, b]
                        tire_sq += d_tire * d_tire
                else:
                    acc = _output(out_m, m, acc_row, x, i, force, road1)
                    for b in range(w):
                        d_tire = _output(out_m, m, tire_row + b, x, i, force,
                                         road1) * tire_ratio[i, b]
                        tire_sq += d_tire * d_tire
            else:
                derivative_row(strut_c[m], x[i], force[0], road1[0], strut_y)
                acc = strut_y[1]
                c = strut_c[m]
                tire = tire_deflection_row(c, x[i], road1[0])
                d_tire = tire * tire_ratio[i, 0]
                tire_sq += d_tire * d_tire
                if j == substeps - 1:
                    y_last[i, 0] = acc
                    y_last[i, 1] = stroke[i, 0]
                    y_last[i, 2] = rate[i, 0]
                    y_last[i, 3] = tire
            acc_out[i, j] = acc
            acc_wk = ride_sample(i, acc, wk_sos, wk_z, ring, count, ride_sums, ride_max,
                                 window_sum)
            if comfort_mode == COMFORT_RAW:
                comfort = acc
            elif comfort_mode == COMFORT_WK:
                comfort = acc_wk
            else:
                comfort = sos_sample(wd_sos, wd_z, i, acc)
            scaled = comfort / comfort_scale[i]
            acc_sq += min(scaled * scaled, comfort_cap)
            # On to the next substep: t_{k+1} becomes t_k.
            if j < substeps - 1:
                kn = k0 + j + (3 if velocity_input else 2)
                for b in range(w):
                    z_a[b] = z_b[b]
                    z_new = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i],
                                         wheel_lag[b], kn, dt)
                    if velocity_input:
                        z_b[b] = z_c[b]
                        z_c[b] = z_new
                    else:
                        z_b[b] = z_new
        for b in range(w):
            road_now[i, b] = z_b[b]  # t_{k0+S}: the last substep's t_{k+1}
        contact[i] = peak > limit
        sums[i, 0] = acc_sq
        sums[i, 1] = stroke_sq
        sums[i, 2] = tire_sq
        sums[i, 3] = force_sq
        for p in range(n):
            if not abs(x[i, p]) <= 1e6:
                finite = False
        t[i] += 1
    return finite


@njit(cache=True, inline="always")
def _output(out_m: Array, m: int, p: int, x: Array, i: int, force: Array, road: Array
            ) -> float:
    """Row ``p`` of matrix set ``m`` of ``out_m`` applied to ``[x_i; f; r]``: an output
    ``[C D_u D_r] · [x; f; r]``, or (with the step matrices) the next state's ``p``-th entry;
    indices, not views, so no array is created per product."""
    n, k, w = x.shape[1], force.shape[0], road.shape[0]
    total = 0.0
    for q in range(n):
        total += out_m[m, p, q] * x[i, q]
    for a in range(k):
        total += out_m[m, p, n + a] * force[a]
    for b in range(w):
        total += out_m[m, p, n + k + b] * road[b]
    return total


# ------------------------------------------------------------------- the device, per step
#: Device kinds of :func:`device_step`: a variable-coefficient damper (Ahn et al. 2023 eqs 29–31),
#: the CVD (Sohn et al. 2004 Table 3, eq 55), an active force actuator.
DAMPER, CVD_DEVICE, ACTIVE = 0, 1, 2
#: Action modes: a device setting, a desired force.
DAMPING_MODE, FORCE_MODE = 0, 1


@njit(cache=True)
def device_step(action: Array, v: Array, kind: int, mode: int, hold: bool, passive: bool,
                low: float, high: float, v_eps: float, force_scale: float, f_max: float,
                span_eps: float, cvd_fit: Array, alpha: float, delay_steps: int,
                target: Array, setting: Array, lag_y: Array, delay_buffer: Array, head: Array,
                force_cmd: Array, violation: Array) -> None:
    """One control step of the device of every row, in place: the action (N, k) in [-1, 1]
    (or the reference's passive setting) → command → target setting (the device's rule) →
    transport delay and first-order lag → the setting held over the step; with the commanded
    force and the passivity-violation flags. The arithmetic of :mod:`suspension_env.action_maps`
    and :mod:`suspension_env.devices` (``CoefficientMap``/``HardnessMap``/``ForceMap.apply``,
    ``SettingDevice.step_*``, ``ActiveActuator.step``, ``ActuatorDynamics.step``), which stay
    the NumPy reference the tests compare with."""
    n_rows, k = action.shape
    h = head[0]
    for i in range(n_rows):
        for a in range(k):
            vi = v[i, a]
            flag = False
            setting_force = False  # the commanded force is the held setting's force
            f_cmd = 0.0
            if kind == ACTIVE:
                f_des = 0.0 if passive else action[i, a] * force_scale
                cmd = min(max(f_des, -f_max), f_max)
                f_cmd = f_des
                setting_force = passive
            elif passive:  # the softest setting (step_passive)
                cmd = low
                flag = kind == DAMPER and (-cmd * vi) * vi > 0
                setting_force = True
            elif kind == DAMPER and mode == DAMPING_MODE:  # the log map, then step_setting
                c = low * (high / low) ** ((action[i, a] + 1.0) / 2.0)
                flag = (-c * vi) * vi > 0
                cmd = min(max(c, low), high)
                f_cmd = -c * vi
            elif kind == DAMPER:  # eq (31): semi_active_coefficient
                f = action[i, a] * force_scale
                flag = f * vi > 0
                if flag or abs(vi) <= v_eps:
                    cmd = target[i, a] if hold else low
                else:
                    cmd = min(max(-f / vi, low), high)
                f_cmd = f
            elif mode == DAMPING_MODE:  # CVD hardness (a + 1) / 2
                cmd = min(max((action[i, a] + 1.0) / 2.0, 0.0), 1.0)
                setting_force = True
            else:  # CVD, eq (55): project onto the curves, then the hardness of that force
                f = action[i, a] * force_scale
                hard, soft = cvd_curves(vi, cvd_fit[0], cvd_fit[1])
                flag = f * vi > 0
                f_proj = min(max(f, min(hard, soft)), max(hard, soft))
                span = hard - soft
                hh = (f_proj - soft) / span if abs(span) > span_eps else target[i, a]
                cmd = min(max(hh, 0.0), 1.0)
                f_cmd = f
            target[i, a] = cmd
            if delay_steps > 0:
                delayed = delay_buffer[h, i, a]
                delay_buffer[h, i, a] = cmd
            else:
                delayed = cmd
            y = delayed + alpha * (lag_y[i, a] - delayed)  # exactly cmd when y == cmd
            lag_y[i, a] = y
            held = min(max(y, -f_max), f_max) if kind == ACTIVE else min(max(y, low), high)
            setting[i, a] = held
            if setting_force:
                law = CONSTANT if kind == ACTIVE else (VISCOUS if kind == DAMPER else CVD)
                f_cmd = device_force(law, held, vi, cvd_fit)
            force_cmd[i, a] = f_cmd
            violation[i, a] = flag
    if delay_steps > 0:
        head[0] = (h + 1) % delay_steps


# ------------------------------------------------------------------ the sensors, per step
#: Sensor output kinds of :func:`read_sensors`: additive white noise (accelerometer, gyro),
#: an LVDT's noisy stroke, its low-pass-filtered derivative.
WHITE, LVDT_POSITION, LVDT_RATE = 0, 1, 2


@njit(cache=True)
def read_sensors(y: Array, noise: Array, t: Array, columns: Array, coefs: Array,
                 lvdt_rows: Array, lvdt_coefs: Array, gain: float, pole: float,
                 y_prev: Array, rate: Array, primed: Array, mask: Array, out: Array) -> None:
    """The sensor readings of every row from its outputs ``y`` (N, outputs) at the control
    instant and that instant's standard normals ``noise[i, t[i]]`` (:mod:`suspension_env.sensors`:
    ``Accelerometer``/``Gyroscope.measure``, ``LVDT.measure``). ``columns`` (R, 3): each
    reading's kind, index (an output row, or an LVDT channel) and noise column; ``lvdt_rows``
    (C, 2): each LVDT channel's output row and noise column. Only the rows in ``mask`` advance
    the LVDT filters (a reset's first observation)."""
    n_rows = y.shape[0]
    n_lvdt = lvdt_rows.shape[0]
    measured = np.empty(max(n_lvdt, 1))
    rates = np.empty(max(n_lvdt, 1))
    for i in range(n_rows):
        step = t[i]
        for c in range(n_lvdt):
            value = y[i, lvdt_rows[c, 0]] + lvdt_coefs[c] * noise[i, step, lvdt_rows[c, 1]]
            before = value if not primed[i] else y_prev[i, c]
            rates[c] = pole * rate[i, c] + gain * (value - before)
            measured[c] = value
            if mask[i]:
                y_prev[i, c] = value
                rate[i, c] = rates[c]
        if mask[i] and n_lvdt > 0:
            primed[i] = True
        for r in range(columns.shape[0]):
            kind, index = columns[r, 0], columns[r, 1]
            if kind == WHITE:
                out[i, r] = y[i, index] + coefs[r] * noise[i, step, columns[r, 2]]
            elif kind == LVDT_POSITION:
                out[i, r] = measured[index]
            else:
                out[i, r] = rates[index]


# ------------------------------------------------------------------ the reward, per step
@njit(cache=True)
def score_step(sums: Array, contact: Array, violation: Array, weights: Array,
               scales: Array, contacts: Array, in_contact: Array, infeasible: Array,
               episode_sums: Array, rewards: Array, reward: Array, cost: Array,
               infeasible_now: Array) -> None:
    """The step's reward components (weighted, (N, 5) in ``REWARD_COMPONENTS`` order:
    comfort, stroke, tire, effort, endstop), their sum, the constraint's cost (the end-stop
    contacts the step started) and the episode counters, from the kernel's step sums
    ``[comfort, stroke², tyre ratio², force²]`` divided by ``scales`` (the means' divisors)."""
    for i in range(sums.shape[0]):
        parts = (-sums[i, 0] / scales[0], -sums[i, 1] / scales[1], -sums[i, 2] / scales[2],
                 -sums[i, 3] / scales[3], -1.0 if contact[i] else 0.0)
        total = 0.0
        for j in range(5):
            weighted = parts[j] * weights[j]
            rewards[i, j] = weighted
            total += weighted
        reward[i] = total
        started = contact[i] and not in_contact[i]
        cost[i] = 1.0 if started else 0.0
        contacts[i] += started
        in_contact[i] = contact[i]
        flag = False
        for a in range(violation.shape[1]):
            flag = flag or violation[i, a]
        infeasible_now[i] = flag
        infeasible[i] += flag
        for j in range(3):
            episode_sums[i, j] += sums[i, j + 1]
