"""The compiled physics of one control step: every substep of every row in one numba kernel.

:func:`advance` takes the state of ``N`` rows at a control instant, the device setting each row
holds over the step and the episode's road, and runs the ``S`` physics substeps of the step
(``SuspensionCore.step`` hands it over once the device has turned the action into a setting):

* the road under each wheel at each substep instant ``t_k = k·dt``: the linear interpolation of
  its track's profile (stored once per episode on the fixed grid of
  :func:`~suspension_env.roads.profile_dx_m`) at the wheel's position ``x = v·t_k − lag``, the
  rear wheels ``L_wb`` behind the front ones (seed 000, eq (33)); a velocity-input plant (the
  tractor, seed 000 eq (37)) holds the forward difference ``(z(t_{k+1}) − z(t_k)) / dt`` over
  ``[t_k, t_{k+1})``, so its zero-order hold integrates exactly to the interpolated height;
* the device force at the stroke rate extrapolated to the substep midpoint (``1.5 v_j −
  0.5 v_{j−1}``; the force law of the held setting: a damping coefficient ``f = −c v``
  (seed 000 eq 30), an active force, or the CVD hardness between the Table 3 curves of
  seed 001), plus the end-stop spring at the midpoint stroke where it leaves the travel;
* the plant over the substep: the exact zero-order hold ``x⁺ = [A_d B_d] [x; f; r]`` of the
  linear plants, or one RK4 step of the Macpherson strut (seed 001 eqs 1–2, as corrected in
  :mod:`suspension_env.plants.macpherson`);
* the outputs at the end of the substep (the device force at that instant's rate, the end-stop
  force at its stroke), and from them everything scored at the physics rate: the ISO 2631-1
  ride metrics (:func:`~suspension_env.metrics.ride_sample`), the reward's weighted comfort
  acceleration, the squared strokes, tyre load ratios and forces, the largest stroke, the
  substeps at which a device injected power, the end-stop contacts.

Each row is computed on its own, in the same order of operations whatever ``N``, so one env
equals the same env inside a vector env bit for bit by construction. The plain NumPy substep
loop this kernel replaced is kept as the test oracle (``tests/substep_oracle.py``), and the
kernel equals it to round-off on every env, in and out of end-stop contact.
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
@njit(cache=True)
def _horner(coef: Array, x: float) -> float:
    value = coef[-1]
    for k in range(coef.shape[0] - 2, -1, -1):
        value = value * x + coef[k]
    return value


@njit(cache=True)
def cvd_curves(v: float, fit_low: float, fit_high: float) -> tuple[float, float]:
    """Hard and soft CVD force (N, sprung side) at stroke rate ``v``: seed 001 Table 3,
    extended along the end tangents beyond ``[fit_low, fit_high]``
    (:func:`~suspension_env.devices.cvd.cvd_curves`)."""
    xc = min(max(v, fit_low), fit_high)
    piece = (xc >= V_PIECE_COMP) + (xc > 0.0) + (xc > V_PIECE_EXT)
    hard = _horner(TABLE3[piece, 0], xc) + _horner(TABLE3_SLOPE[piece, 0], xc) * (v - xc)
    soft = _horner(TABLE3[piece, 1], xc) + _horner(TABLE3_SLOPE[piece, 1], xc) * (v - xc)
    return -hard, -soft


@njit(cache=True)
def device_force(law: int, setting: float, v: float, cvd_fit: Array) -> float:
    """Force (N) of a held ``setting`` at stroke rate ``v`` (m/s) under the force ``law``."""
    if law == VISCOUS:
        return -setting * v
    if law == CONSTANT:
        return setting
    hard, soft = cvd_curves(v, cvd_fit[0], cvd_fit[1])
    force = (1.0 - setting) * soft + setting * hard  # convex: stays between the curves
    return min(max(force, min(hard, soft)), max(hard, soft))


@njit(cache=True)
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
def advance(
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
    law: int, cvd_fit: Array, dt: float, limit: float, k_stop: float, substeps: int,
    # the ride metrics' state (metrics.RunningRideMetrics), advanced in place
    wk_sos: Array, wk_z: Array, ring: Array, count: Array, ride_sums: Array, ride_max: Array,
    window_sum: Array,
    # the reward's comfort weighting: mode, Wd filter, scale per row, cap; tyre ratios (1/m)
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
                    force[a] += endstop_force(mid, limit, k_stop)
                v_prev[i, a] = rate[i, a]
            if kind == LINEAR:
                for p in range(n):
                    total = 0.0
                    for q in range(n):
                        total += step_m[m, p, q] * x[i, q]
                    for a in range(k):
                        total += step_m[m, p, n + a] * force[a]
                    for b in range(w):
                        total += step_m[m, p, n + k + b] * road0[b]
                    x_new[p] = total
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
                    force[a] += endstop_force(s, limit, k_stop)
            if injected:
                passivity_violations[i] += 1
            if kind == LINEAR:
                if j == substeps - 1:
                    rows_needed = out_m.shape[1]
                    for p in range(rows_needed):
                        y_last[i, p] = _output(out_m[m, p], x[i], force, road1, n, k, w)
                    acc = y_last[i, acc_row]
                    for b in range(w):
                        d_tire = y_last[i, tire_row + b] * tire_ratio[b]
                        tire_sq += d_tire * d_tire
                else:
                    acc = _output(out_m[m, acc_row], x[i], force, road1, n, k, w)
                    for b in range(w):
                        d_tire = _output(out_m[m, tire_row + b], x[i], force, road1,
                                         n, k, w) * tire_ratio[b]
                        tire_sq += d_tire * d_tire
            else:
                derivative_row(strut_c[m], x[i], force[0], road1[0], strut_y)
                acc = strut_y[1]
                c = strut_c[m]
                tire = tire_deflection_row(c, x[i], road1[0])
                d_tire = tire * tire_ratio[0]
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


@njit(cache=True)
def _output(row: Array, x: Array, force: Array, road: Array, n: int, k: int, w: int) -> float:
    """One output ``[C D_u D_r] · [x; f; r]``."""
    total = 0.0
    for q in range(n):
        total += row[q] * x[q]
    for a in range(k):
        total += row[n + a] * force[a]
    for b in range(w):
        total += row[n + k + b] * road[b]
    return total
