"""Actuators: passivity (Ahn et al. 2023 eqs 29–31), CVD bounds (Sohn et al. 2004 eq 55, Table 3),
lag/delay, saturation. References are closed forms, Table 3 evaluated by hand, a scalar
re-implementation of eq (31), and the 2-DOF cabin eigenproblem for the tractor range."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from suspension_env.devices import (
    CVD,
    PASSENGER_CAR_C_MAX,
    PASSENGER_CAR_C_MIN,
    TRACTOR_REAR_C_CRIT,
    TRACTOR_REAR_C_MAX,
    TRACTOR_REAR_C_MIN,
    TRACTOR_REAR_M_EFF,
    ActiveActuator,
    ActuatorDynamics,
    CVDParams,
    SemiActiveDamper,
    SemiActiveDamperParams,
    cvd_force_bounds,
    cvd_paper_curves,
    cvd_project,
    passenger_car_damper,
    semi_active_coefficient,
    tractor_rear_damper,
)

DT = 0.005  # s
SHAPE = (3, 2)
finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
# Physically sized velocities (m/s) mixed with exact zeros and tiny values near the dead band.
velocity = st.one_of(
    st.floats(-5.0, 5.0), st.just(0.0), st.floats(-1e-5, 1e-5), finite
)
timing = st.sampled_from([(0.0, 0.0), (0.02, 0.0), (0.0, 0.015), (0.013, 0.01), (1e-4, 0.005)])


# ---------------------------------------------------------------------------------------------
# Semi-active damper
# ---------------------------------------------------------------------------------------------


@settings(max_examples=150, deadline=None)
@given(
    commands=hnp.arrays(np.float64, (12, *SHAPE), elements=finite),
    velocities=hnp.arrays(np.float64, (12, *SHAPE), elements=velocity),
    use_force=hnp.arrays(np.bool_, (12,)),
    rule=st.sampled_from(["hold", "clip"]),
    lag_delay=timing,
    c_min=st.sampled_from([0.0, 50.0, TRACTOR_REAR_C_MIN]),
)
def test_semi_active_never_injects_power(commands, velocities, use_force, rule, lag_delay, c_min):
    params = SemiActiveDamperParams(c_min=c_min, c_max=TRACTOR_REAR_C_MAX, rule=rule)
    lag_s, delay_s = lag_delay
    damper = SemiActiveDamper(params, num_envs=3, n_actuators=2, lag_s=lag_s, delay_s=delay_s,
                              dt_s=DT)
    for cmd, v, force_mode in zip(commands, velocities, use_force, strict=True):
        out = (damper.step_force(cmd, v) if force_mode else damper.step_coefficient(cmd, v))
        with np.errstate(over="ignore", invalid="ignore"):
            power_in = out.force * v
        assert np.all(power_in <= 0.0)  # eq (29): P = −f v >= 0
        assert np.all((out.setting >= c_min) & (out.setting <= TRACTOR_REAR_C_MAX))
        assert not np.any(np.isnan(out.force))
        if force_mode:
            with np.errstate(over="ignore", invalid="ignore"):
                np.testing.assert_array_equal(out.passivity_violation, cmd * v > 0)


def _eq31_scalar(f_des, v, c_pre, c_min, c_max, rule, v_eps):
    """Plain scalar reading of Ahn et al. 2023 eq (31) with a coefficient range (second
    implementation)."""
    if f_des * v > 0 or abs(v) <= v_eps:  # P < 0, or no coefficient defined
        return c_pre if rule == "hold" else c_min
    return min(max(-f_des / v, c_min), c_max)


@pytest.mark.parametrize("rule", ["hold", "clip"])
def test_batched_eq31_matches_scalar_reference(rule):
    rng = np.random.default_rng(31)
    params = SemiActiveDamperParams(c_min=200.0, c_max=4000.0, rule=rule)
    damper = SemiActiveDamper(params, num_envs=5, n_actuators=3, c_initial=1000.0)
    c_pre = np.full((5, 3), 1000.0)
    for _ in range(40):
        f_des = rng.normal(0.0, 800.0, (5, 3))
        v = rng.normal(0.0, 0.3, (5, 3))
        v[0, 0] = 0.0
        out = damper.step_force(f_des, v)
        expected = np.array([[_eq31_scalar(f_des[i, j], v[i, j], c_pre[i, j], 200.0, 4000.0, rule,
                                           params.v_eps) for j in range(3)] for i in range(5)])
        np.testing.assert_allclose(out.setting, expected, rtol=0, atol=1e-12)
        np.testing.assert_allclose(out.force, -expected * v, rtol=0, atol=1e-12)
        c_pre = expected


def test_eq31_hold_keeps_previous_coefficient_and_clip_falls_to_cmin():
    results = {}
    for rule in ("hold", "clip"):
        damper = SemiActiveDamper(SemiActiveDamperParams(100.0, 5000.0, rule=rule))
        first = damper.step_force(-200.0, 0.2)  # dissipative: c = 200 / 0.2 = 1000 N·s/m
        assert first.setting[0, 0] == pytest.approx(1000.0)
        assert first.force[0, 0] == pytest.approx(-200.0)
        assert not first.passivity_violation[0, 0]
        second = damper.step_force(50.0, 0.2)  # f·v > 0: would inject power
        third = damper.step_force(80.0, 0.2)  # again infeasible
        assert second.passivity_violation[0, 0] and third.passivity_violation[0, 0]
        results[rule] = (second, third)
    hold2, hold3 = results["hold"]
    assert hold2.setting[0, 0] == pytest.approx(1000.0)
    assert hold3.setting[0, 0] == pytest.approx(1000.0)
    assert hold2.force[0, 0] == pytest.approx(-1000.0 * 0.2)  # −c_pre v_rel
    clip2, _ = results["clip"]
    assert clip2.setting[0, 0] == 100.0
    assert clip2.force[0, 0] == pytest.approx(-100.0 * 0.2)


def test_semi_active_range_saturation_and_coefficient_mode():
    damper = SemiActiveDamper(SemiActiveDamperParams(100.0, 5000.0, rule="clip"), n_actuators=3)
    out = damper.step_force([-1e5, -10.0, -500.0], 0.1)  # wants 1e6, 100, 5000 N·s/m
    np.testing.assert_allclose(out.setting, [[5000.0, 100.0, 5000.0]])
    np.testing.assert_array_equal(out.saturated, [[True, False, False]])
    out = damper.step_coefficient([-300.0, 50.0, 9000.0], [0.2, -0.2, 0.0])
    np.testing.assert_allclose(out.setting, [[100.0, 100.0, 5000.0]])
    np.testing.assert_allclose(out.force, [[-20.0, 20.0, 0.0]])
    np.testing.assert_array_equal(out.passivity_violation, [[True, False, False]])
    np.testing.assert_array_equal(out.saturated, [[False, True, True]])


def test_zero_velocity_gives_zero_force_without_warnings():
    for rule, expected_c in (("hold", 700.0), ("clip", 100.0)):
        damper = SemiActiveDamper(SemiActiveDamperParams(100.0, 5000.0, rule=rule), c_initial=700.0)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            out = damper.step_force(1234.0, 0.0)
            semi_active_coefficient(1e300, 1e-300, 700.0, damper.params)
        assert out.force[0, 0] == 0.0
        assert out.setting[0, 0] == expected_c
        assert not out.passivity_violation[0, 0]


def test_coefficient_lag_gives_exponential_force_at_the_sample_instants():
    tau, c_min, c_max, v = 0.04, 100.0, 5000.0, 0.3
    damper = SemiActiveDamper(SemiActiveDamperParams(c_min, c_max), lag_s=tau, dt_s=DT,
                              c_initial=c_min)
    for k in range(30):
        out = damper.step_coefficient(c_max, v)
        c_exact = c_min + (c_max - c_min) * (1.0 - math.exp(-(k + 1) * DT / tau))
        assert out.setting[0, 0] == pytest.approx(c_exact, rel=1e-12)
        assert out.force[0, 0] == pytest.approx(-c_exact * v, rel=1e-12)


def test_batched_damper_equals_independent_single_dampers_and_masked_reset():
    rng = np.random.default_rng(7)
    params = tractor_rear_damper()
    batch = SemiActiveDamper(params, num_envs=4, lag_s=0.02, delay_s=0.01, dt_s=DT)
    singles = [SemiActiveDamper(params, lag_s=0.02, delay_s=0.01, dt_s=DT) for _ in range(4)]
    for k in range(25):
        f, v = rng.normal(0, 500, (4, 1)), rng.normal(0, 0.2, (4, 1))
        if k == 12:
            batch.reset(3000.0, mask=np.array([False, True, False, False]))
            singles[1].reset(3000.0)
        out = batch.step_force(f, v)
        for i, single in enumerate(singles):
            ref = single.step_force(f[i], v[i])
            assert out.force[i, 0] == ref.force[0, 0]  # bit for bit
            assert out.setting[i, 0] == ref.setting[0, 0]


# ---------------------------------------------------------------------------------------------
# Tractor and passenger-car ranges
# ---------------------------------------------------------------------------------------------

# Ahn et al. 2023 Table 2
M_C, I_C, L_CF, L_CR, K_SR, K_SF, C_SF = 275.0, 91.4, 0.799, 0.667, 5608.0, 1_132_550.0, 2208.0


def _cabin_on_fixed_body_eigenvalues(c_rear: float) -> np.ndarray:
    """Eigenvalues of the cabin (heave z_c, pitch θ_c, Ahn et al. 2023 eqs (1)–(2), (7)–(8)) on a
    rigid body, with the front rubber mount and a rear damper c_rear, sorted by magnitude."""
    t_f, t_r = np.array([1.0, -L_CF]), np.array([1.0, L_CR])
    m_inv = np.linalg.inv(np.diag([M_C, I_C]))
    k = K_SF * np.outer(t_f, t_f) + K_SR * np.outer(t_r, t_r)
    c = C_SF * np.outer(t_f, t_f) + c_rear * np.outer(t_r, t_r)
    a = np.block([[np.zeros((2, 2)), np.eye(2)], [-m_inv @ k, -m_inv @ c]])
    ev = np.linalg.eigvals(a)
    return ev[np.argsort(np.abs(ev))]


def test_tractor_rear_effective_mass_matches_two_dof_cabin_eigenproblem():
    omega_undamped = np.abs(_cabin_on_fixed_body_eigenvalues(0.0)[0])  # with c_sf: ≈ undamped
    t_f, t_r = np.array([1.0, -L_CF]), np.array([1.0, L_CR])
    k = K_SF * np.outer(t_f, t_f) + K_SR * np.outer(t_r, t_r)
    w2 = np.sort(np.linalg.eigvals(np.linalg.inv(np.diag([M_C, I_C])) @ k).real)
    assert TRACTOR_REAR_M_EFF == pytest.approx(K_SR / w2[0], rel=1e-3)
    assert omega_undamped / (2 * np.pi) == pytest.approx(1.069, abs=2e-3)
    assert TRACTOR_REAR_C_CRIT == pytest.approx(2 * math.sqrt(K_SR * K_SR / w2[0]), rel=1e-3)


def test_tractor_rear_range_spans_under_and_over_critical_damping():
    params = tractor_rear_damper()
    assert params.rule == "hold"
    assert (params.c_min, params.c_max) == (TRACTOR_REAR_C_MIN, TRACTOR_REAR_C_MAX)
    soft = _cabin_on_fixed_body_eigenvalues(params.c_min)[0]
    zeta_soft = -soft.real / abs(soft)
    assert soft.imag != 0 and zeta_soft == pytest.approx(0.1, abs=0.005)  # lightly damped
    hard = _cabin_on_fixed_body_eigenvalues(params.c_max)[:1]
    assert hard[0].imag == 0  # the rear-mount mode is overdamped (real eigenvalue)
    assert params.c_min < 1278.0 < params.c_max  # c_rr of Table 2 inside the range


def test_passenger_car_range_brackets_the_seeds_passive_dampers():
    params = passenger_car_damper()
    assert params.rule == "clip"
    assert (params.c_min, params.c_max) == (PASSENGER_CAR_C_MIN, PASSENGER_CAR_C_MAX)
    for passive in (3500.0, 2000.0):  # Jeong et al. 2022 Table 1 b_s; Sohn et al. 2004 c_p
        assert params.c_min < passive < params.c_max
    c_crit = 2 * math.sqrt(35_000.0 * 1950.0 / 4)  # Jeong et al. 2022 Table 1 quarter car
    assert 0.03 < params.c_min / c_crit < 0.1 and 0.7 < params.c_max / c_crit < 1.0


# ---------------------------------------------------------------------------------------------
# CVD (Sohn et al. 2004 eq 55, Table 3)
# ---------------------------------------------------------------------------------------------


def _table3_scalar(x: float) -> tuple[float, float]:
    """Table 3 of Sohn et al. 2004 as printed (paper sign), scalar, used as the independent
    reference."""
    if x > 0.25:
        return 440 + 1650 * x + 420 * x**2, 95 + 405 * x + 402 * x**2
    if x > 0:
        return (8500 * x - 36500 * x**2 + 66450 * x**3,
                37 + 1504 * x - 7284 * x**2 + 17164 * x**3)
    if x >= -0.1:
        return 6700 * x + 78000 * x**2 + 340000 * x**3, 530 * x
    return 410 * x - 190, 370 * x - 16


def _table3_extended(x: float) -> tuple[float, float]:
    """Table 3 within ±1.4 m/s, tangent lines of its outer pieces beyond (the documented choice)."""
    if x > 1.4:
        h, s = _table3_scalar(1.4)
        return h + (1650 + 840 * 1.4) * (x - 1.4), s + (405 + 804 * 1.4) * (x - 1.4)
    if x < -1.4:
        h, s = _table3_scalar(-1.4)
        return h + 410 * (x + 1.4), s + 370 * (x + 1.4)
    return _table3_scalar(x)


@pytest.mark.parametrize(
    ("dl_dot", "hard", "soft"),
    [(0.5, 1370.0, 398.0), (0.1, 551.45, 131.724), (-0.05, -182.5, -26.5), (-1.0, -600.0, -386.0)],
)
def test_cvd_curves_match_table3_by_hand(dl_dot, hard, soft):
    h, s = cvd_paper_curves(dl_dot)
    assert (float(h), float(s)) == (pytest.approx(hard), pytest.approx(soft))
    lo, hi = cvd_force_bounds(dl_dot)
    assert float(lo) == pytest.approx(-max(hard, soft))
    assert float(hi) == pytest.approx(-min(hard, soft))


def test_cvd_curves_match_scalar_table_and_extend_linearly():
    rng = np.random.default_rng(55)
    x = np.concatenate([rng.uniform(-1.4, 1.4, 500), [-1.4, -0.1, 0.0, 0.25, 1.4]])
    hard, soft = cvd_paper_curves(x)
    ref = np.array([_table3_scalar(float(xi)) for xi in x])
    np.testing.assert_allclose(hard, ref[:, 0], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(soft, ref[:, 1], rtol=1e-12, atol=1e-9)
    # Beyond ±1.4 m/s: tangent lines of the outer pieces.
    hard_out, soft_out = cvd_paper_curves(np.array([2.0, -2.0]))
    np.testing.assert_allclose(hard_out, [_table3_extended(2.0)[0], _table3_extended(-2.0)[0]])
    np.testing.assert_allclose(soft_out, [_table3_extended(2.0)[1], _table3_extended(-2.0)[1]])
    # The tangent really is the derivative of the outer polynomial at the edge.
    eps = 1e-6
    for edge, step in ((1.4, 0.5), (-1.4, -0.5)):
        slope = (np.array(_table3_scalar(edge + eps)) - _table3_scalar(edge - eps)) / (2 * eps)
        h2, s2 = cvd_paper_curves(np.array([edge + step]))
        np.testing.assert_allclose([h2[0], s2[0]], np.array(_table3_scalar(edge)) + step * slope,
                                   rtol=1e-8)
    # A wider fit range uses the polynomial itself.
    h, s = cvd_paper_curves(2.0, CVDParams(v_fit_high=2.5))
    assert (float(h), float(s)) == (pytest.approx(_table3_scalar(2.0)[0]),
                                    pytest.approx(_table3_scalar(2.0)[1]))


def test_table3_fit_is_continuous_and_passive():
    for boundary in (-0.1, 0.25):
        below, above = cvd_paper_curves(np.array([boundary - 1e-9, boundary + 1e-9]))
        assert abs(below[0] - below[1]) < 5.0 and abs(above[0] - above[1]) < 5.0  # N
    v = np.linspace(-3.0, 3.0, 6001)
    lo, hi = cvd_force_bounds(v)
    assert np.all(lo <= hi)
    assert np.all(lo * v <= 0) and np.all(hi * v <= 0)


@settings(max_examples=150, deadline=None)
@given(
    commands=hnp.arrays(np.float64, (10, *SHAPE), elements=finite),
    velocities=hnp.arrays(np.float64, (10, *SHAPE), elements=st.one_of(
        st.floats(-3.0, 3.0), st.just(0.0), st.floats(-1e-5, 1e-5))),
    use_force=hnp.arrays(np.bool_, (10,)),
    lag_delay=timing,
)
def test_cvd_force_always_between_its_curves(commands, velocities, use_force, lag_delay):
    lag_s, delay_s = lag_delay
    cvd = CVD(num_envs=3, n_actuators=2, lag_s=lag_s, delay_s=delay_s, dt_s=DT, h_initial=0.5)
    for cmd, v, force_mode in zip(commands, velocities, use_force, strict=True):
        out = cvd.step_force(cmd, v) if force_mode else cvd.step_hardness(cmd, v)
        ref = np.array([_table3_extended(float(x)) for x in v.ravel()]).reshape(*v.shape, 2)
        lo, hi = -ref.max(axis=-1), -ref.min(axis=-1)  # module sign f = −F_paper
        tol = 1e-9 * (1 + np.abs(ref).max(axis=-1))
        assert np.all(out.force >= lo - tol) and np.all(out.force <= hi + tol)
        assert np.all(out.force * v <= 0)
        assert np.all((out.setting >= 0) & (out.setting <= 1))


def test_cvd_eq55_projection_and_tracking():
    v = np.array([0.5, 0.5, 0.5, -0.05, -0.05])
    f_des = np.array([-800.0, -5000.0, 300.0, 100.0, 1000.0])  # inside, too hard, injecting, ...
    f, violation, saturated = cvd_project(f_des, v)
    np.testing.assert_allclose(f, [-800.0, -1370.0, -398.0, 100.0, 182.5])
    np.testing.assert_array_equal(violation, [False, False, True, False, False])
    np.testing.assert_array_equal(saturated, [False, True, False, False, True])
    cvd = CVD(n_actuators=5)
    out = cvd.step_force(f_des, v)
    np.testing.assert_allclose(out.force[0], f, atol=1e-9)
    # Hardness of a force in the band: (f − f_soft) / (f_hard − f_soft).
    assert out.setting[0, 0] == pytest.approx((-800.0 + 398.0) / (-1370.0 + 398.0))
    # At v_rel = 0 the curves coincide: zero force, the previous hardness is kept.
    out0 = cvd.step_force(np.full(5, 500.0), np.zeros(5))
    np.testing.assert_array_equal(out0.force, 0.0)
    np.testing.assert_allclose(out0.setting, out.setting)


# ---------------------------------------------------------------------------------------------
# Lag, delay, active actuator
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("tau", [0.003, 0.05, 1.0])
def test_lag_step_response_is_exact_at_the_sample_instants(tau):
    dyn = ActuatorDynamics(lag_s=tau, dt_s=0.01, shape=(2, 3))
    t = 0.01 * np.arange(1, 101)
    y = np.array([dyn.step(np.ones((2, 3)))[1, 2] for _ in t])
    np.testing.assert_allclose(y, 1.0 - np.exp(-t / tau), rtol=1e-12, atol=1e-15)


def test_delay_shifts_the_step_response_by_whole_steps():
    tau, dt = 0.02, 0.01
    lag_only = ActuatorDynamics(lag_s=tau, dt_s=dt, shape=(1, 1))
    both = ActuatorDynamics(lag_s=tau, delay_s=0.03, dt_s=dt, shape=(1, 1))
    assert both.delay_steps == 3 and both.effective_delay_s == pytest.approx(0.03)
    y_lag = np.array([lag_only.step(1.0)[0, 0] for _ in range(40)])
    y_both = np.array([both.step(1.0)[0, 0] for _ in range(40)])
    np.testing.assert_array_equal(y_both[:3], 0.0)
    np.testing.assert_allclose(y_both[3:], y_lag[:-3], rtol=0, atol=1e-15)
    # Pure delay of an arbitrary signal, and rounding to the nearest step (0.024 s → 2 steps).
    pure = ActuatorDynamics(delay_s=0.024, dt_s=dt, shape=(1, 2), initial=-1.0)
    assert pure.delay_steps == 2
    u = np.random.default_rng(3).normal(size=(20, 1, 2))
    out = np.array([pure.step(uk) for uk in u])
    np.testing.assert_array_equal(out[:2], -1.0)
    np.testing.assert_array_equal(out[2:], u[:-2])


def test_dynamics_off_is_the_identity():
    dyn = ActuatorDynamics(shape=(2, 2))
    u = np.array([[1.5, -2.0], [3.0, 0.0]])
    np.testing.assert_array_equal(dyn.step(u), u)


def test_active_actuator_saturates_and_may_inject_power():
    act = ActiveActuator(1000.0, n_actuators=5)
    out = act.step([-5000.0, -1000.0, 0.0, 999.0, 1e6])
    np.testing.assert_array_equal(out.force, [[-1000.0, -1000.0, 0.0, 999.0, 1000.0]])
    np.testing.assert_array_equal(out.saturated, [[True, False, False, False, True]])
    assert not out.passivity_violation.any()
    ideal = ActiveActuator(None, num_envs=2)
    np.testing.assert_array_equal(ideal.step([[1e7], [-3.0]]).force, [[1e7], [-3.0]])


@settings(max_examples=50, deadline=None)
@given(commands=hnp.arrays(np.float64, (15, 2, 2), elements=finite), lag_delay=timing)
def test_active_actuator_with_dynamics_stays_within_limit(commands, lag_delay):
    act = ActiveActuator(2500.0, num_envs=2, n_actuators=2, lag_s=lag_delay[0],
                         delay_s=lag_delay[1], dt_s=DT)
    for cmd in commands:
        assert np.all(np.abs(act.step(cmd).force) <= 2500.0)


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: SemiActiveDamperParams(c_min=5000.0, c_max=100.0), r"c_min must be <= c_max"),
        (lambda: SemiActiveDamperParams(c_min=-1.0, c_max=100.0), r"c_min must be .* >= 0"),
        (lambda: SemiActiveDamperParams(100.0, 500.0, rule="skyhook"), r"rule must be one of"),
        (lambda: tractor_rear_damper(rule="off"), r"rule must be one of"),
        (lambda: ActuatorDynamics(lag_s=-0.01, dt_s=0.01), r"lag_s must be .* >= 0"),
        (lambda: ActuatorDynamics(delay_s=math.nan, dt_s=0.01), r"delay_s must be"),
        (lambda: ActuatorDynamics(lag_s=0.01), r"dt_s must be"),
        (lambda: ActuatorDynamics(lag_s=0.01, dt_s=0.0), r"dt_s must be .* > 0"),
        (lambda: SemiActiveDamper(tractor_rear_damper(), c_initial=1e6), r"c_initial must lie"),
        (lambda: SemiActiveDamper(tractor_rear_damper(), num_envs=0), r"num_envs must be"),
        (lambda: CVDParams(v_fit_high=0.1), r"v_fit_high must lie in \[0.25, 10"),
        (lambda: CVD(h_initial=1.5), r"h_initial must lie in \[0.0, 1.0\]"),
        (lambda: ActiveActuator(-10.0), r"f_max must be .* > 0"),
    ],
)
def test_bad_configuration_raises_naming_the_parameter(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_commands_raise_naming_the_parameter():
    damper = SemiActiveDamper(tractor_rear_damper(), n_actuators=2)
    with pytest.raises(ValueError, match=r"f_des must be finite"):
        damper.step_force([np.nan, 0.0], 0.1)
    with pytest.raises(ValueError, match=r"v_rel must be finite"):
        damper.step_force(0.0, [0.1, np.inf])
    with pytest.raises(ValueError, match=r"c_cmd must be finite"):
        damper.step_coefficient(np.nan, 0.1)
    with pytest.raises(ValueError, match=r"f_des must be broadcastable to \(1, 2\)"):
        damper.step_force(np.zeros(3), 0.1)
    with pytest.raises(ValueError, match=r"mask must be a boolean array"):
        damper.reset(mask=[1])
    with pytest.raises(ValueError, match=r"h_cmd must be finite"):
        CVD().step_hardness(np.nan, 0.1)
    with pytest.raises(ValueError, match=r"f_des must be finite"):
        ActiveActuator(10.0).step(np.nan)
    with pytest.raises(TypeError):
        SemiActiveDamper(tractor_rear_damper(), lag=0.1)  # unknown keyword


@settings(max_examples=100, deadline=None)
@given(
    command=hnp.arrays(np.float64, SHAPE, elements=finite),
    v_step=hnp.arrays(np.float64, SHAPE, elements=st.floats(-3.0, 3.0)),
    v_sub=hnp.arrays(np.float64, SHAPE, elements=st.floats(-3.0, 3.0)),
)
def test_force_at_a_substep_velocity_stays_passive_and_within_the_device(command, v_step, v_sub):
    """Within a control step the envs hold the setting and evaluate the force at each substep."""
    damper = SemiActiveDamper(tractor_rear_damper(), num_envs=3, n_actuators=2)
    out = damper.step_force(command, v_step)
    assert np.array_equal(damper.force_at(v_step), out.force)
    assert np.all(damper.force_at(v_sub) * v_sub <= 0)
    assert np.allclose(damper.force_at(v_sub), -out.setting * v_sub, rtol=0, atol=0)

    cvd = CVD(num_envs=3, n_actuators=2)
    out = cvd.step_force(command, v_step)
    assert np.array_equal(cvd.force_at(v_step), out.force)
    lo, hi = cvd_force_bounds(v_sub)
    assert np.all((cvd.force_at(v_sub) >= lo) & (cvd.force_at(v_sub) <= hi))

    active = ActiveActuator(1000.0, num_envs=3, n_actuators=2)
    out = active.step(command)
    assert np.array_equal(active.force_at(v_sub), out.force)
