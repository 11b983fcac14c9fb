"""Tractor half-car (Ahn et al. 2023) against Appendix A and an independent assembly of eqs
(7)–(10)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from suspension_env.plants.tractor import OUTPUTS, TractorParams, linear_model

# Appendix A, Q3 = q10 · C_accᵀ C_acc: the diagonal and some printed off-diagonal entries.
Q3_DIAGONAL = {0: 16_960_919.04, 1: 415.86, 2: 64.46, 6: 14.05, 7: 18.32}
Q3_OFF_DIAGONAL = {(0, 1): 83_984.66, (0, 2): 33_066.71, (0, 6): -15_437.84, (0, 7): -17_628.81,
                   (1, 2): 163.73, (6, 7): 16.04}


@pytest.mark.parametrize("rear_mount", ["semi_active", "rubber"])
def test_every_eigenvalue_is_stable(rear_mount):
    eigenvalues = np.linalg.eigvals(linear_model(rear_mount=rear_mount).A)
    assert np.all(eigenvalues.real < 0)


def test_cabin_acceleration_row_reproduces_appendix_q3():
    c_acc = linear_model().C[OUTPUTS.index("acc")]
    q3 = np.outer(c_acc, c_acc)
    for i, published in Q3_DIAGONAL.items():
        assert q3[i, i] == pytest.approx(published, rel=1e-3)
    for (i, j), published in Q3_OFF_DIAGONAL.items():
        assert q3[i, j] == pytest.approx(published, rel=1e-3)
    assert np.allclose(q3[3:6, :], 0) and np.allclose(q3[:, 3:6], 0)


def test_rear_relative_velocity_matches_appendix_q2():
    row = linear_model().C[OUTPUTS.index("rel_vel_rear")]
    expected = np.array([0, 0, 0, 1, 0, 0, 0.0658, -1.0658])
    assert np.allclose(row, expected, rtol=1e-3, atol=5e-5)


def _newton_euler_response(p: TractorParams, rear_mount: str, omega: float) -> np.ndarray:
    """Road-displacement → [z̈_c, θ̈_c] frequency response built directly from eqs (7)–(10).

    Generalised coordinates q = [z_c, θ_c, z_b, θ_b]; each mount/tyre is a spring-damper between two
    points written out by hand, so this shares no code or matrix algebra with eqs (23)–(27).
    """
    k_r, c_r = (p.k_sr, 0.0) if rear_mount == "semi_active" else (p.k_rr, p.c_rr)
    # Point displacement = a · q: front/rear mount (cabin minus body), front/rear tyre.
    a_mf = np.array([1, -p.L_cf, -1, p.L_bf])
    a_mr = np.array([1, p.L_cr, -1, -p.L_br])
    a_tf = np.array([0, 0, 1, -p.L_tf])
    a_tr = np.array([0, 0, 1, p.L_tr])
    K = p.k_sf * np.outer(a_mf, a_mf) + k_r * np.outer(a_mr, a_mr) \
        + p.k_tf * np.outer(a_tf, a_tf) + p.k_tr * np.outer(a_tr, a_tr)
    C = p.c_sf * np.outer(a_mf, a_mf) + c_r * np.outer(a_mr, a_mr) \
        + p.c_tf * np.outer(a_tf, a_tf) + p.c_tr * np.outer(a_tr, a_tr)
    M = np.diag([p.m_c, p.I_c, p.m_b, p.I_b])
    # Road displacement under the front / rear tyre enters through the tyre spring-dampers.
    F = np.column_stack([(p.k_tf + 1j * omega * p.c_tf) * a_tf,
                         (p.k_tr + 1j * omega * p.c_tr) * a_tr])
    q = np.linalg.solve(-omega**2 * M + 1j * omega * C + K, F)
    return -omega**2 * q[:2]  # accelerations of z_c, θ_c per unit road displacement


@pytest.mark.parametrize("rear_mount", ["semi_active", "rubber"])
def test_state_space_matches_independent_newton_euler_model(rear_mount):
    p = TractorParams()
    sys = linear_model(p, rear_mount=rear_mount)
    road = [sys.input_labels.index("zr_dot_front"), sys.input_labels.index("zr_dot_rear")]
    rows = [OUTPUTS.index("acc"), OUTPUTS.index("pitch_acc")]
    for omega in (2.0, 7.0, 20.0, 60.0, 150.0):
        response = sys(1j * omega)[np.ix_(rows, road)] * (1j * omega)  # velocity → displacement
        assert np.allclose(response, _newton_euler_response(p, rear_mount, omega), rtol=1e-9)


def test_rear_force_input_acts_on_cabin_heave_and_pitch():
    p = TractorParams()
    sys = linear_model(p)
    u = sys.input_labels.index("u")
    assert sys.D[OUTPUTS.index("acc"), u] == pytest.approx(1 / p.m_c)  # eq (36)
    assert sys.D[OUTPUTS.index("pitch_acc"), u] == pytest.approx(p.L_cr / p.I_c)


def test_wheelbase_is_sum_of_axle_distances():
    assert TractorParams().wheelbase == pytest.approx(1.508 + 1.244)


@pytest.mark.parametrize("field", ["m_c", "I_b", "k_tf", "L_cr"])
def test_non_physical_parameter_is_rejected_by_name(field):
    with pytest.raises(ValueError, match=f"TractorParams.{field}"):
        dataclasses.replace(TractorParams(), **{field: -1.0})


def test_unknown_rear_mount_is_rejected():
    with pytest.raises(ValueError, match="rear_mount"):
        linear_model(rear_mount="air_spring")


def test_semi_active_model_closed_with_the_rubber_damper_is_the_rubber_model():
    """Eq (27) with k_sr = k_rr and u = −c_rr · ẋ2 (eq 30) must be eq (28)."""
    p = dataclasses.replace(TractorParams(), k_sr=TractorParams().k_rr)
    semi = linear_model(p, rear_mount="semi_active")
    rubber = linear_model(p, rear_mount="rubber")
    b_u = semi.B[:, [0]]
    rel_vel = semi.C[[OUTPUTS.index("rel_vel_rear")]]
    closed_A = semi.A - p.c_rr * b_u @ rel_vel
    assert np.allclose(closed_A, rubber.A, rtol=1e-12, atol=1e-9)
    assert np.allclose(semi.B[:, 1:], rubber.B)


def test_static_tire_loads_balance_weight_and_moment():
    from suspension_env.constants import STANDARD_GRAVITY_M_S2
    from suspension_env.plants.tractor import static_tire_loads

    p = TractorParams()
    front, rear = static_tire_loads(p)
    assert front + rear == pytest.approx((p.m_b + p.m_c) * STANDARD_GRAVITY_M_S2)
    # Moments about the body CG: the cabin weight acts 0.758 m behind it (Table 2 geometry).
    cabin_x = -(p.L_br - p.L_cr)
    moment = front * p.L_tf - rear * p.L_tr - p.m_c * STANDARD_GRAVITY_M_S2 * cabin_x
    assert moment == pytest.approx(0.0, abs=1e-6)
