"""7-DOF full car (Jeong et al. 2022, eqs 8–17) against an independent Lagrangian assembly,
closed-form modes of a symmetric car, exact quarter-car decompositions and python-control."""

from __future__ import annotations

import dataclasses

import control
import gymnasium as gym
import numpy as np
import pytest
import scipy.linalg

import suspension_env  # noqa: F401  (registers the envs)
from suspension_env.plants import quarter_car
from suspension_env.plants.full_car import (
    ACTUATOR_INPUTS,
    CORNERS,
    OUTPUTS,
    ROAD_INPUTS,
    STATES,
    FullCarParams,
    corner_geometry,
    linear_model,
    state_matrices,
    static_tire_loads,
    stroke_rate_matrix,
    stroke_rates,
)

P = FullCarParams()


def _corners(p: FullCarParams) -> list[tuple[float, float]]:
    """(x forward, y left) of each wheel relative to the CG, corners fl, fr, rl, rr (Fig. 2)."""
    return [(p.l_f, p.t_f), (p.l_f, -p.t_f), (-p.l_r, p.t_r), (-p.l_r, -p.t_r)]


def _lift(p: FullCarParams, q: np.ndarray, i: int) -> float:
    """Body displacement above wheel i for q = [z_c, φ, θ, …]: roll lifts the left (y > 0),
    pitch lifts the rear (x < 0) — small-angle rigid-body kinematics written out here."""
    x, y = _corners(p)[i]
    return q[0] + y * q[1] - x * q[2]


def _lagrangian_model(p: FullCarParams) -> tuple[np.ndarray, ...]:
    """M, C, K, F_u, F_r from scalar energy expressions, by polarisation of quadratic forms.

    Shares no matrices with the module: T, V and the Rayleigh function are written per spring.
    """
    m_u, k_s, b_s, k_t = p.m_u, p.k_s, p.b_s, p.k_t

    def stroke(q: np.ndarray, i: int) -> float:
        return _lift(p, q, i) - q[3 + i]

    def kinetic(qd: np.ndarray) -> float:
        return 0.5 * (p.m_s * qd[0] ** 2 + p.I_x * qd[1] ** 2 + p.I_y * qd[2] ** 2
                      + sum(m_u[i] * qd[3 + i] ** 2 for i in range(4)))

    def potential(q: np.ndarray, zr: np.ndarray) -> float:
        return 0.5 * sum(k_s[i] * stroke(q, i) ** 2 + k_t[i] * (q[3 + i] - zr[i]) ** 2
                         for i in range(4))

    def rayleigh(qd: np.ndarray) -> float:
        return 0.5 * sum(b_s[i] * stroke(qd, i) ** 2 for i in range(4))

    def hessian(f) -> np.ndarray:
        e = np.eye(7)
        return np.array([[f(e[a] + e[b]) - f(e[a]) - f(e[b]) for b in range(7)] for a in range(7)])

    zero_road = np.zeros(4)
    M = hessian(kinetic)
    K = hessian(lambda q: potential(q, zero_road))
    C = hessian(rayleigh)
    # Generalised force of unit actuator force i: virtual work u_i δ(stroke_i).
    F_u = np.array([[stroke(np.eye(7)[a], i) for i in range(4)] for a in range(7)])
    # Road: the generalised force −∂V/∂q at q = 0 for a unit road under wheel i is minus the
    # cross term of the quadratic form, V(e_a, e_i) − V(e_a, 0) − V(0, e_i).
    e7, e4 = np.eye(7), np.eye(4)
    F_r = np.array([[-(potential(e7[a], e4[i]) - potential(e7[a], zero_road)
                       - potential(np.zeros(7), e4[i])) for i in range(4)] for a in range(7)])
    return M, C, K, F_u, F_r


def _first_order(M, C, K, F_u, F_r):
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((7, 7)), np.eye(7)], [-Minv @ K, -Minv @ C]])
    return A, np.vstack([np.zeros((7, 4)), Minv @ F_u]), np.vstack([np.zeros((7, 4)), Minv @ F_r])


def _asymmetric_params(seed: int = 7) -> FullCarParams:
    """Every field perturbed differently, so a swapped corner or axle index cannot hide."""
    rng = np.random.default_rng(seed)
    values = {f.name: getattr(P, f.name) * rng.uniform(0.7, 1.3) for f in dataclasses.fields(P)}
    return FullCarParams(**values)


def _symmetric_params() -> FullCarParams:
    """l_f = l_r, t_f = t_r, four identical undamped corners: heave, roll, pitch, warp decouple."""
    return dataclasses.replace(
        P, l_f=1.33, l_r=1.33, k_s3=P.k_s1, k_s4=P.k_s1, b_s1=0.0, b_s2=0.0, b_s3=0.0, b_s4=0.0)


def _freqs(p: FullCarParams) -> np.ndarray:
    return np.sort(np.abs(np.linalg.eigvals(linear_model(p).A).imag))[::2]


def test_names_order_and_defaults():
    sys = linear_model()
    assert sys.nstates == 14 and list(sys.state_labels) == list(STATES)
    assert STATES[:3] == ("z_c", "phi", "theta") and STATES[7:10] == ("z_c_dot", "phi_dot",
                                                                       "theta_dot")
    assert list(sys.input_labels) == [*ACTUATOR_INPUTS, *ROAD_INPUTS]
    assert ACTUATOR_INPUTS == ("u_fl", "u_fr", "u_rl", "u_rr")
    required = {"acc", "roll", "pitch", "roll_acc", "pitch_acc", "roll_rate", "pitch_rate"}
    for c in CORNERS:
        required |= {f"stroke_{c}", f"stroke_rate_{c}", f"tire_defl_{c}", f"acc_{c}"}
    assert required <= set(sys.output_labels)
    assert (P.m_s, P.I_x, P.I_y, P.l_f, P.l_r, P.t_f, P.t_r) == (
        1950.0, 703.7, 2358.0, 1.172, 1.488, 0.785, 0.785)
    assert list(P.k_s) == [35_000.0, 35_000.0, 45_000.0, 45_000.0]
    assert P.wheelbase == pytest.approx(2.66)


@pytest.mark.parametrize("params", [P, _asymmetric_params()], ids=["table1", "asymmetric"])
def test_matrices_equal_an_independent_lagrangian_assembly(params):
    A_ref, B_ref, L_ref = _first_order(*_lagrangian_model(params))
    m = state_matrices(params)
    np.testing.assert_allclose(m["A"], A_ref, rtol=1e-10, atol=1e-8)
    np.testing.assert_allclose(m["B"], B_ref, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(m["L"], L_ref, rtol=1e-10, atol=1e-8)


def test_corner_geometry_matches_rigid_body_kinematics():
    p = _asymmetric_params(3)
    Gt = corner_geometry(p)
    q = np.random.default_rng(0).normal(size=7)
    assert Gt @ q[:3] == pytest.approx([_lift(p, q, i) for i in range(4)])
    # Eq (11): the same matrix transposed maps forces to [force, roll moment, pitch moment].
    f = np.array([1.0, 2.0, 3.0, 4.0])
    x, y = np.array(_corners(p)).T
    assert Gt.T @ f == pytest.approx([f.sum(), (y * f).sum(), -(x * f).sum()])


def test_symmetric_undamped_car_has_the_closed_form_heave_roll_pitch_and_warp_modes():
    p = _symmetric_params()
    half_base, t, k_s, k_t, m_u = p.l_f, p.t_f, p.k_s1, p.k_t1, p.m_u1

    def two_dof(m_body: float) -> list[float]:
        # Body mass per corner on k_s over m_u on k_t: the quarter-car characteristic equation.
        a, b, c = m_body * m_u, -(m_body * (k_s + k_t) + m_u * k_s), k_s * k_t
        d = np.sqrt(b * b - 4 * a * c)
        return [np.sqrt((-b - d) / (2 * a)), np.sqrt((-b + d) / (2 * a))]

    expected = [
        *two_dof(p.m_s / 4),  # heave: all corners in phase
        *two_dof(p.I_x / (4 * t**2)),  # roll: left against right
        *two_dof(p.I_y / (4 * half_base**2)),  # pitch: front against rear
        np.sqrt((k_s + k_t) / m_u),  # warp: diagonal wheels; the body cannot follow
    ]
    eig = np.linalg.eigvals(linear_model(p).A)
    assert np.allclose(eig.real, 0.0, atol=1e-7)
    assert _freqs(p) == pytest.approx(np.sort(expected), rel=1e-9)


@pytest.mark.parametrize("params", [P, _asymmetric_params()], ids=["table1", "asymmetric"])
def test_undamped_frequencies_equal_the_generalised_eigenproblem(params):
    undamped = dataclasses.replace(params, b_s1=0.0, b_s2=0.0, b_s3=0.0, b_s4=0.0)
    M, _, K, _, _ = _lagrangian_model(undamped)
    expected = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    assert _freqs(undamped) == pytest.approx(np.sort(expected), rel=1e-9)


def test_table1_body_and_wheel_modes_are_plausible():
    f_hz = _freqs(dataclasses.replace(P, b_s1=0.0, b_s2=0.0, b_s3=0.0, b_s4=0.0)) / (2 * np.pi)
    assert np.all((f_hz[:3] > 0.8) & (f_hz[:3] < 2.5))  # heave, pitch, roll: 1–2 Hz
    assert np.all((f_hz[3:] > 12.0) & (f_hz[3:] < 15.0))  # four wheel-hop modes ≈ 13 Hz


def test_passive_model_is_stable():
    assert np.all(np.linalg.eigvals(linear_model().A).real < 0)
    assert np.all(np.linalg.eigvals(linear_model(_asymmetric_params()).A).real < 0)


def _static_response(p: FullCarParams, u: np.ndarray, zr: np.ndarray) -> tuple[np.ndarray, ...]:
    m = state_matrices(p)
    x = np.linalg.solve(m["A"], -(m["B"] @ u + m["L"] @ zr))
    return x, m["C"] @ x + m["D_u"] @ u + m["D_r"] @ zr


def _out(y: np.ndarray, prefix: str) -> np.ndarray:
    return np.array([y[OUTPUTS.index(f"{prefix}_{c}")] for c in CORNERS])


def test_constant_road_lifts_the_car_rigidly():
    r = 0.05
    x, y = _static_response(P, np.zeros(4), np.full(4, r))
    assert x == pytest.approx([r, 0, 0, r, r, r, r, *np.zeros(7)], abs=1e-12)
    for prefix in ("stroke", "stroke_rate", "tire_defl", "acc"):
        assert _out(y, prefix) == pytest.approx(np.zeros(4), abs=1e-12)


def test_planar_road_tilts_the_car_rigidly():
    # Road heights on a plane through the four contact patches (z_c0, φ0, θ0): the body takes
    # that attitude and no spring or tyre deflects.
    p = _asymmetric_params(11)
    p0 = np.array([0.02, 0.01, -0.015, 0, 0, 0, 0])
    zr = np.array([_lift(p, p0, i) for i in range(4)])
    x, y = _static_response(p, np.zeros(4), zr)
    assert x[:3] == pytest.approx(p0[:3], abs=1e-12)
    assert x[3:7] == pytest.approx(zr, abs=1e-12)
    assert _out(y, "stroke") == pytest.approx(np.zeros(4), abs=1e-12)
    assert _out(y, "tire_defl") == pytest.approx(np.zeros(4), abs=1e-12)


def test_warp_road_twists_the_suspensions():
    # A diagonal (warp) road is not a rigid-body attitude, so the springs must take it up.
    _, y = _static_response(P, np.zeros(4), 0.01 * np.array([1.0, -1.0, -1.0, 1.0]))
    assert np.abs(_out(y, "stroke")).min() > 1e-4


def test_equal_actuator_forces_extend_each_spring_by_u_over_k():
    # u/k_s is planar (fl − fr − rl + rr = 0), so the suspension forces vanish: tyres unloaded,
    # every spring stretched by u / k_si (eq 8 with f_i = 0).
    u = 800.0
    _, y = _static_response(P, np.full(4, u), np.zeros(4))
    assert _out(y, "stroke") == pytest.approx(u / P.k_s, rel=1e-10)
    assert _out(y, "tire_defl") == pytest.approx(np.zeros(4), abs=1e-12)
    assert y[OUTPUTS.index("acc")] == pytest.approx(0.0, abs=1e-9)


def _frequency_response(sys: control.StateSpace, freqs_hz: np.ndarray) -> np.ndarray:
    return np.array([sys(2j * np.pi * f) for f in freqs_hz])  # (F, outputs, inputs)


FREQS_HZ = np.array([0.2, 0.8, 1.3, 2.5, 5.0, 9.0, 13.0, 25.0])


def test_symmetric_car_in_heave_is_exactly_a_quarter_car_with_a_quarter_of_the_mass():
    p = dataclasses.replace(_symmetric_params(), b_s1=3500.0, b_s2=3500.0, b_s3=3500.0,
                            b_s4=3500.0)
    q = quarter_car.QuarterCarParams(m_q=p.m_s / 4, m_u=p.m_u1, k_s=p.k_s1, b_s=p.b_s1,
                                     k_t=p.k_t1)
    full = _frequency_response(linear_model(p), FREQS_HZ)
    road = full[:, :, 4:].sum(axis=2)  # the same road under all four wheels
    force = full[:, :, :4].sum(axis=2)  # the same force at all four actuators
    quarter = _frequency_response(quarter_car.linear_model(q), FREQS_HZ)
    qi = {n: i for i, n in enumerate(quarter_car.OUTPUTS)}
    pairs = [("acc", "acc"), ("stroke_fl", "stroke"), ("tire_defl_rr", "tire_defl"),
             ("stroke_rate_rl", "stroke_rate"), ("acc_fr", "acc")]
    for full_name, q_name in pairs:
        i = OUTPUTS.index(full_name)
        assert road[:, i] == pytest.approx(quarter[:, qi[q_name], 1], rel=1e-9)
        assert force[:, i] == pytest.approx(quarter[:, qi[q_name], 0], rel=1e-9)
    for name in ("roll", "pitch", "roll_acc", "pitch_acc"):
        assert np.abs(road[:, OUTPUTS.index(name)]).max() < 1e-12


def test_front_axle_is_an_exact_quarter_car_when_pitch_inertia_is_m_lf_lr():
    # With I_y = m_s l_f l_r the body is dynamically two point masses on the axles
    # (m_s l_r / L at the front): a left/right-symmetric front input cannot reach the rear.
    p = dataclasses.replace(P, I_y=P.m_s * P.l_f * P.l_r)
    q = quarter_car.QuarterCarParams(m_q=p.m_s * p.l_r / p.wheelbase / 2, m_u=p.m_u1,
                                     k_s=p.k_s1, b_s=p.b_s1, k_t=p.k_t1)
    full = _frequency_response(linear_model(p), FREQS_HZ)
    front_road = full[:, :, 4] + full[:, :, 5]
    quarter = _frequency_response(quarter_car.linear_model(q), FREQS_HZ)
    qi = {n: i for i, n in enumerate(quarter_car.OUTPUTS)}
    for c in ("fl", "fr"):
        for prefix, q_name in [("stroke", "stroke"), ("tire_defl", "tire_defl"), ("acc", "acc")]:
            got = front_road[:, OUTPUTS.index(f"{prefix}_{c}")]
            assert got == pytest.approx(quarter[:, qi[q_name], 1], rel=1e-9)
    for name in ("stroke_rl", "stroke_rr", "acc_rl", "tire_defl_rr", "roll"):
        assert np.abs(front_road[:, OUTPUTS.index(name)]).max() < 1e-10


def test_output_rows_are_the_derivatives_and_corner_kinematics():
    p = _asymmetric_params(5)
    sys = linear_model(p)
    rng = np.random.default_rng(1)
    x, w = rng.normal(size=14), rng.normal(size=8)
    xdot = sys.A @ x + sys.B @ w
    y = sys.C @ x + sys.D @ w
    yd = sys.C @ xdot  # derivative of the position-type outputs (no feed-through there)
    o = OUTPUTS.index
    assert y[o("acc")] == pytest.approx(yd[o("heave_vel")])
    assert y[o("roll_acc")] == pytest.approx(yd[o("roll_rate")])
    assert y[o("pitch_acc")] == pytest.approx(yd[o("pitch_rate")])
    assert yd[o("roll")] == pytest.approx(y[o("roll_rate")])
    for i, c in enumerate(CORNERS):
        assert yd[o(f"stroke_{c}")] == pytest.approx(y[o(f"stroke_rate_{c}")])
        body_acc = np.array([y[o("acc")], y[o("roll_acc")], y[o("pitch_acc")], 0, 0, 0, 0])
        assert y[o(f"acc_{c}")] == pytest.approx(_lift(p, body_acc, i))
        assert y[o(f"tire_defl_{c}")] == pytest.approx(x[3 + i] - w[4 + i])


def test_stroke_rates_batch():
    p = _asymmetric_params(2)
    x = np.random.default_rng(4).normal(size=(6, 14))
    expected = np.array([[_lift(p, row[7:], i) - row[10 + i] for i in range(4)] for row in x])
    assert stroke_rates(x, p) == pytest.approx(expected)
    assert stroke_rate_matrix(p).shape == (4, 14)
    with pytest.raises(ValueError, match="x must have 14 states"):
        stroke_rates(np.zeros((2, 4)))


def test_static_tire_loads_balance_the_weight():
    loads = static_tire_loads()
    g = 9.80665
    assert loads.sum() == pytest.approx((P.m_s + P.m_u.sum()) * g)
    body = loads - P.m_u * g
    assert body[:2].sum() * P.l_f == pytest.approx(body[2:].sum() * P.l_r)  # moments about CG
    assert body[0] == pytest.approx(body[1])


@pytest.mark.parametrize(
    ("field", "value"),
    [("m_s", 0.0), ("I_x", -1.0), ("l_r", float("nan")), ("t_f", 0.0), ("k_s3", -5.0),
     ("b_s2", -1.0), ("k_t4", float("inf")), ("m_u1", 0.0)],
)
def test_bad_parameters_raise_value_error_naming_the_field(field, value):
    with pytest.raises(ValueError, match=rf"FullCarParams\.{field}"):
        FullCarParams(**{field: value})


def test_unknown_field_and_wrong_type_rejected():
    with pytest.raises(TypeError):
        FullCarParams(k_s=1.0)  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="FullCarParams"):
        linear_model(quarter_car.QuarterCarParams())  # type: ignore[arg-type]


def test_passivity_violations_count_substeps_once_whatever_the_number_of_actuators():
    """``passivity_violations`` = physics substeps at which at least one of the four
    actuators injected power (f · v_rel > 0), counted here from the public per-step record
    with one substep per control step (``control_dt = physics_dt``), so each step's ``force``
    and ``stroke_rate`` are those of its only substep."""
    env = gym.make("suspension/FullCar-v0", duration_s=0.5, control_dt=0.001)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    forces, rates, truncated = [], [], False
    while not truncated:
        *_, truncated, info = env.step(rng.uniform(-1, 1, 4))
        forces.append(info["force"])
        rates.append(info["stroke_rate"])
    injecting = np.array(forces) * np.array(rates) > 1e-9  # (T, 4): per actuator and substep
    count = info["metrics"]["passivity_violations"]
    assert 0 < count == int(injecting.any(axis=1).sum()) <= 500  # 500 steps, one substep each
    assert count < int(injecting.sum())  # not per actuator
