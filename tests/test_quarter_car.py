"""Quarter car (Jeong et al. 2022, eqs 1–4) against closed forms, python-control and Table 3."""

from __future__ import annotations

import dataclasses

import control
import numpy as np
import pytest

from suspension_env.plants.quarter_car import (
    INPUTS,
    OUTPUTS,
    STATES,
    QuarterCarParams,
    linear_model,
    state_matrices,
    static_tire_load,
    stroke_rate,
    stroke_rate_row,
)

P = QuarterCarParams()


def _row(sys: control.StateSpace, name: str) -> tuple[np.ndarray, np.ndarray]:
    i = OUTPUTS.index(name)
    return sys.C[i], sys.D[i]


def test_defaults_are_table_1():
    assert (P.m_q, P.m_u, P.k_s, P.b_s, P.k_t) == (1950.0 / 4, 62.0, 35_000.0, 3_500.0, 391_961.0)
    sys = linear_model()
    assert list(sys.state_labels) == list(STATES) == ["z_s", "z_u", "z_s_dot", "z_u_dot"]
    assert list(sys.input_labels) == list(INPUTS) == ["u", "z_r"]
    assert {"acc", "stroke", "tire_defl", "stroke_rate"} <= set(sys.output_labels)


def test_undamped_modes_match_the_two_dof_characteristic_equation():
    p = dataclasses.replace(P, b_s=0.0)
    # det(K − ω² M) = 0: m_q m_u ω⁴ − (m_q (k_s + k_t) + m_u k_s) ω² + k_s k_t = 0.
    a, b, c = p.m_q * p.m_u, -(p.m_q * (p.k_s + p.k_t) + p.m_u * p.k_s), p.k_s * p.k_t
    disc = np.sqrt(b * b - 4 * a * c)
    omega_expected = np.sqrt(np.array([(-b - disc) / (2 * a), (-b + disc) / (2 * a)]))
    eig = np.linalg.eigvals(linear_model(p).A)
    assert np.allclose(eig.real, 0.0, atol=1e-8)
    omega = np.sort(np.abs(eig.imag))[::2]
    assert omega == pytest.approx(omega_expected, rel=1e-10)
    # Body bounce ≈ 1.3 Hz and wheel hop ≈ 13 Hz: the familiar passenger-car values.
    assert 1.0 < omega[0] / (2 * np.pi) < 1.5 and 12.0 < omega[1] / (2 * np.pi) < 14.0


def test_characteristic_polynomial_with_damping():
    p = P
    # det(M s² + C s + K) / (m_q m_u), expanded by hand.
    expected = np.array([
        p.m_q * p.m_u,
        p.b_s * (p.m_q + p.m_u),
        p.m_q * (p.k_s + p.k_t) + p.m_u * p.k_s,
        p.b_s * p.k_t,
        p.k_s * p.k_t,
    ]) / (p.m_q * p.m_u)
    assert np.poly(linear_model(p).A) == pytest.approx(expected, rel=1e-9)


def test_passive_model_is_stable():
    assert np.all(np.linalg.eigvals(linear_model().A).real < 0)


@pytest.mark.parametrize("freq_hz", [0.3, 1.3, 4.0, 8.0, 13.0, 30.0])
def test_frequency_response_matches_closed_form_transfer_functions(freq_hz):
    p, s = P, 2j * np.pi * freq_hz
    c = p.k_s + p.b_s * s
    det = (p.m_q * s**2 + c) * (p.m_u * s**2 + c + p.k_t) - c**2
    # Road input: Z_s = c k_t / Δ, Z_u = (m_q s² + c) k_t / Δ (per metre of road).
    zs_r, zu_r = c * p.k_t / det, (p.m_q * s**2 + c) * p.k_t / det
    # Actuator: Z_s = (m_u s² + k_t) / Δ, Z_u = −m_q s² / Δ (per newton).
    zs_u, zu_u = (p.m_u * s**2 + p.k_t) / det, -p.m_q * s**2 / det
    expected = {
        "acc": (s**2 * zs_u, s**2 * zs_r),
        "stroke": (zs_u - zu_u, zs_r - zu_r),
        "tire_defl": (zu_u, zu_r - 1.0),
        "stroke_rate": (s * (zs_u - zu_u), s * (zs_r - zu_r)),
        "z_s": (zs_u, zs_r),
        "vel_s": (s * zs_u, s * zs_r),
        "z_u": (zu_u, zu_r),
        "vel_u": (s * zu_u, s * zu_r),
    }
    response = linear_model(p)(s)  # (outputs, inputs)
    for name, (from_u, from_r) in expected.items():
        i = OUTPUTS.index(name)
        assert response[i, 0] == pytest.approx(from_u, rel=1e-9), name
        assert response[i, 1] == pytest.approx(from_r, rel=1e-9), name


def test_constant_road_lifts_the_car_rigidly():
    m, r = state_matrices(), 0.037
    x = np.linalg.solve(m["A"], -m["L"][:, 0] * r)
    assert x == pytest.approx([r, r, 0.0, 0.0], abs=1e-12)
    y = m["C"] @ x + m["D_r"][:, 0] * r
    for name in ("acc", "stroke", "tire_defl", "stroke_rate"):
        assert y[OUTPUTS.index(name)] == pytest.approx(0.0, abs=1e-12)


def test_constant_actuator_force_extends_the_spring_only():
    # Statics: the actuator force is internal, so the tyre carries nothing extra and the
    # suspension spring balances it, stroke = u / k_s (eq 1 with f = 0).
    m, u = state_matrices(), 1200.0
    x = np.linalg.solve(m["A"], -m["B"][:, 0] * u)
    assert x == pytest.approx([u / P.k_s, 0.0, 0.0, 0.0], abs=1e-12)
    y = m["C"] @ x + m["D_u"][:, 0] * u
    assert y[OUTPUTS.index("stroke")] == pytest.approx(u / P.k_s, rel=1e-12)
    assert y[OUTPUTS.index("acc")] == pytest.approx(0.0, abs=1e-9)


def test_actuator_sign_matches_eq_31():
    # Eq (30)-(31): u = q1 (z_s − z_u) + q2 (ż_s − ż_u) with q1 = k_s, q2 = b_s cancels the
    # suspension force, so the sprung mass feels no acceleration whatever the road does.
    sys = linear_model()
    V = np.array([P.k_s, -P.k_s, P.b_s, -P.b_s])
    c_acc, d_acc = _row(sys, "acc")
    assert c_acc + d_acc[0] * V == pytest.approx(np.zeros(4), abs=1e-10)


def test_lqr_with_table_2_weights_is_close_to_table_3():
    """Bryson weights of Table 2 (η1 = 1 m/s², η2 = η3 = 0.2 m, η4 = 3000 N) in eq (5).

    The paper's K_q = [−28929.0, 31605.0, −1533.4, 3019.5]. Our model gives k1, k2, k4 within
    0.2 %, 1.4 % and 2.9 %; k3 (sprung velocity) comes out at −1188 (22 % smaller): Table 1 does not
    pin the paper's model down exactly (no single parameter change reproduces all four gains).
    The check still fixes the sign convention of ``u`` and the state order of eq (3).
    """
    m = state_matrices()
    A, B = m["A"], m["B"]
    c_acc, d_acc = A[2:3], B[2:3]
    rho = [1.0 / eta**2 for eta in (1.0, 0.2, 0.2, 3000.0)]
    stroke, z_u = np.array([[1.0, -1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0, 0.0]])
    Q = rho[0] * c_acc.T @ c_acc + rho[1] * stroke.T @ stroke + rho[2] * z_u.T @ z_u
    N = rho[0] * c_acc.T @ d_acc
    R = rho[0] * d_acc.T @ d_acc + rho[3]
    K, _, _ = control.lqr(A, B, Q, R, N)
    published = np.array([-28929.0, 31605.0, -1533.4, 3019.5])
    assert K[0, 0] == pytest.approx(published[0], rel=0.01)
    assert K[0, 1] == pytest.approx(published[1], rel=0.02)
    assert K[0, 3] == pytest.approx(published[3], rel=0.04)
    assert np.sign(K[0, 2]) == np.sign(published[2])


def test_stroke_rate_helpers():
    sys = linear_model()
    # d/dt (z_s − z_u) = C_stroke A x: the stroke rate row is the stroke's derivative.
    c_stroke, _ = _row(sys, "stroke")
    assert c_stroke @ sys.A == pytest.approx(stroke_rate_row())
    assert _row(sys, "stroke_rate")[0] == pytest.approx(stroke_rate_row())
    x = np.random.default_rng(2).normal(size=(5, 4))
    assert stroke_rate(x) == pytest.approx(x[:, 2] - x[:, 3])
    assert stroke_rate(x[0]).shape == ()
    with pytest.raises(ValueError, match="x must have 4 states"):
        stroke_rate(np.zeros((3, 5)))


def test_static_tire_load():
    assert static_tire_load() == pytest.approx((487.5 + 62.0) * 9.80665)


@pytest.mark.parametrize(
    ("field", "value"),
    [("m_q", 0.0), ("m_u", -1.0), ("k_s", float("nan")), ("b_s", -10.0), ("k_t", float("inf"))],
)
def test_bad_parameters_raise_value_error_naming_the_field(field, value):
    with pytest.raises(ValueError, match=rf"QuarterCarParams\.{field}"):
        QuarterCarParams(**{field: value})


def test_zero_damping_allowed_unknown_field_and_wrong_type_rejected():
    assert QuarterCarParams(b_s=0.0).b_s == 0.0
    with pytest.raises(TypeError):
        QuarterCarParams(c_s=1.0)  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="QuarterCarParams"):
        linear_model({"m_q": 400.0})  # type: ignore[arg-type]
