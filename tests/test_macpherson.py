"""Tests of the nonlinear Macpherson strut quarter-car (Sohn et al. 2004, eqs (1)–(4), Table 1).

References used here are independent of the module's code path: the paper's printed numbers
(eqs (3)–(4) and H below eq (21)), the paper's symbolic expressions for B1, B2, D1, D2, closed
forms of the Lagrangian linearisation written out below, strut geometry from point coordinates
(``numpy.hypot``), energy conservation, and python-control / scipy eigen-analysis.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

from suspension_env.plants import macpherson as mp
from suspension_env.plants.discretize import rk4_step, step_linear, zoh

P = mp.MacphersonParams()


# ----------------------------------------------------------------------------- independent helpers


def _strut_length_coords(p: mp.MacphersonParams, theta: np.ndarray) -> np.ndarray:
    """|AB| from coordinates: A at angle alpha, B on the arm at angle theta - theta0 (Fig. 1)."""
    a = p.l_A * np.array([math.cos(p.alpha), math.sin(p.alpha)])
    phi = np.asarray(theta) - p.theta0
    return np.hypot(a[0] - p.l_B * np.cos(phi), a[1] - p.l_B * np.sin(phi))


def _lever_arm_fd(p: mp.MacphersonParams, theta: float, h: float = 1e-6) -> float:
    """-dL/dtheta by central differences of the coordinate geometry."""
    dl = _strut_length_coords(p, theta + h) - _strut_length_coords(p, theta - h)
    return float(-dl / (2 * h))


def _strut_rate_fd(
    p: mp.MacphersonParams, theta: np.ndarray, theta_dot: np.ndarray, h: float = 1e-7
) -> np.ndarray:
    """dL/dt along theta(t) = theta + theta_dot t, by central differences in time (coordinates)."""
    later = _strut_length_coords(p, theta + theta_dot * h)
    earlier = _strut_length_coords(p, theta - theta_dot * h)
    return (later - earlier) / (2 * h)


def _energy(p: mp.MacphersonParams, x: np.ndarray) -> np.ndarray:
    """Lagrangian energy T + V of eqs (1)–(2) at z_r = 0, from the coordinate geometry."""
    phi = x[:, 2] - p.theta0
    kin = (0.5 * (p.m_s + p.m_u) * x[:, 1] ** 2
           + p.m_u * p.l_C * np.cos(phi) * x[:, 1] * x[:, 3]
           + 0.5 * p.m_u * p.l_C**2 * x[:, 3] ** 2)
    tyre = x[:, 0] + p.l_C * (np.sin(phi) - math.sin(-p.theta0))
    spring = _strut_length_coords(p, x[:, 2]) - _strut_length_coords(p, 0.0)
    return kin + 0.5 * p.k_t * tyre**2 + 0.5 * p.k_s * spring**2


def _closed_form_matrices(p: mp.MacphersonParams) -> dict[str, float]:
    """Linearisation of eqs (1)–(2) at x = 0 written out by hand: M q̈ + K q = F_u f_s + F_r z_r."""
    c, s = math.cos(-p.theta0), math.sin(-p.theta0)
    g = _lever_arm_fd(p, 0.0)
    k_rot = p.k_s * g**2  # rotational stiffness of the strut spring about O, N·m/rad
    det = p.m_u * p.l_C**2 * (p.m_s + p.m_u * s**2)
    return {
        # The paper's symbolic expressions of eqs (3)–(4):
        "B1_2": p.l_B * c / (p.m_s * p.l_C + p.m_u * p.l_C * s**2),
        "B1_4": -(p.m_s + p.m_u) * p.l_B / (p.m_s * p.m_u * p.l_C**2 + p.m_u**2 * p.l_C**2 * s**2),
        "B2_2": p.k_t * p.l_C * s**2 / (p.m_s * p.l_C + p.m_u * p.l_C * s**2),
        "B2_4": p.m_s * p.k_t * p.l_C * c
        / (p.m_s * p.m_u * p.l_C**2 + p.m_u**2 * p.l_C**2 * s**2),
        # a21 = -B2_2, a41 = -B2_4; a23, a43 from M⁻¹K with K_θθ = k_t l_C² c² + k_s g²:
        "a23": -c * (p.k_t * p.l_C**2 * s**2 - k_rot) / (p.l_C * (p.m_s + p.m_u * s**2)),
        "a43": -(p.m_s * p.k_t * p.l_C**2 * c**2 + (p.m_s + p.m_u) * k_rot) / det,
        "g": g,
        "k_rot": k_rot,
    }


def _k_rot_from_a23(p: mp.MacphersonParams, a23: float) -> float:
    c, s = math.cos(-p.theta0), math.sin(-p.theta0)
    return a23 * p.l_C * (p.m_s + p.m_u * s**2) / c + p.k_t * p.l_C**2 * s**2


def _k_rot_from_a43(p: mp.MacphersonParams, a43: float) -> float:
    c, s = math.cos(-p.theta0), math.sin(-p.theta0)
    det = p.m_u * p.l_C**2 * (p.m_s + p.m_u * s**2)
    return (-a43 * det - p.m_s * p.k_t * p.l_C**2 * c**2) / (p.m_s + p.m_u)


def _rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


# ----------------------------------------------------------------------------- linearisation


def test_linearisation_reproduces_published_b_d_a21_a41() -> None:
    """Acceptance: B1, B2, D1, D2, a21, a41 of eqs (3)–(4) within 2 %."""
    sys = mp.linear_model(P)
    assert list(sys.input_labels) == ["u", "z_r"]
    assert set(mp.OUTPUT_NAMES) <= set(sys.output_labels)
    A, B, C, D = sys.A, sys.B, sys.C, sys.D
    acc = list(sys.output_labels).index("acc")
    pairs = {
        "B1[2]": (B[1, 0], mp.PUBLISHED_B1[1]),
        "B1[4]": (B[3, 0], mp.PUBLISHED_B1[3]),
        "B2[2]": (B[1, 1], mp.PUBLISHED_B2[1]),
        "B2[4]": (B[3, 1], mp.PUBLISHED_B2[3]),
        "D1": (D[acc, 0], mp.PUBLISHED_D1),
        "D2": (D[acc, 1], mp.PUBLISHED_D2),
        "a21": (A[1, 0], mp.PUBLISHED_A_M[1, 0]),
        "a41": (A[3, 0], mp.PUBLISHED_A_M[3, 0]),
    }
    for name, (derived, published) in pairs.items():
        assert _rel(derived, published) < 0.02, (name, derived, published)
    # The comfort output row is the z_s_ddot row of A (C_m = [a21 0 a23 0]).
    np.testing.assert_allclose(C[acc], A[1], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(D[acc], B[1], rtol=1e-9, atol=1e-12)
    B1 = mp.published_linear_model().B[:, 0]
    np.testing.assert_array_equal(B1, mp.PUBLISHED_B1)


@pytest.mark.parametrize(
    "overrides",
    [{}, {"theta0": math.radians(-6.0), "m_u": 50.0, "l_C": 0.42},
     {"alpha": math.radians(60.0), "k_s": 30000.0, "l_B": 0.25}],
)
def test_linearisation_matches_closed_form(overrides: dict[str, float]) -> None:
    """Central differences agree with the hand linearisation and the paper's symbolic B1, B2."""
    p = mp.MacphersonParams(**overrides)
    sys = mp.linear_model(p)
    ref = _closed_form_matrices(p)
    A, B = sys.A, sys.B
    np.testing.assert_allclose(
        [B[1, 0], B[3, 0], B[1, 1], B[3, 1], A[1, 0], A[3, 0], A[1, 2], A[3, 2]],
        [ref["B1_2"], ref["B1_4"], ref["B2_2"], ref["B2_4"], -ref["B2_2"], -ref["B2_4"],
         ref["a23"], ref["a43"]],
        rtol=1e-6,
    )
    np.testing.assert_allclose(A[:, [1, 3]][[1, 3]], 0.0, atol=1e-6)  # no damping at f_s = 0
    out = {name: i for i, name in enumerate(sys.output_labels)}
    g, c = ref["g"], math.cos(-p.theta0)
    # Stroke and strut velocity are positive in extension; bump (theta > 0) shortens the strut.
    np.testing.assert_allclose(sys.C[out["stroke"]], [0, 0, -g, 0], atol=1e-7)
    np.testing.assert_allclose(sys.C[out["strut_vel"]], [0, 0, 0, -g], atol=1e-7)
    np.testing.assert_allclose(sys.C[out["tire_defl"]], [1, 0, p.l_C * c, 0], atol=1e-7)
    np.testing.assert_allclose(sys.D[out["tire_defl"]], [0, -1], atol=1e-9)


def test_a23_a43_published_vs_derived(record_property: pytest.RecordProperty) -> None:
    """Record published and derived a23, a43 side by side; assert what is true of each.

    With one rotational strut-spring stiffness K about O, a23 and a43 are both fixed by K. The
    derived pair implies the same K = k_s (dL/dθ)² from the geometry; the printed pair implies
    two very different K, so it cannot come from eqs (1)–(2) with Table 1.
    """
    sys = mp.linear_model(P)
    derived = {"a23": sys.A[1, 2], "a43": sys.A[3, 2]}
    published = {"a23": mp.PUBLISHED_A_M[1, 2], "a43": mp.PUBLISHED_A_M[3, 2]}
    for key in derived:
        record_property(f"{key}_published", published[key])
        record_property(f"{key}_derived", derived[key])
    print(f"a23: published {published['a23']:.4g}, derived {derived['a23']:.4g}; "
          f"a43: published {published['a43']:.5g}, derived {derived['a43']:.5g}")

    k_geom = P.k_s * _lever_arm_fd(P, 0.0) ** 2
    assert _rel(_k_rot_from_a23(P, derived["a23"]), k_geom) < 1e-6
    assert _rel(_k_rot_from_a43(P, derived["a43"]), k_geom) < 1e-6
    k23, k43 = _k_rot_from_a23(P, published["a23"]), _k_rot_from_a43(P, published["a43"])
    record_property("K_rot_geometry", k_geom)
    record_property("K_rot_from_published_a23", k23)
    record_property("K_rot_from_published_a43", k43)
    assert k23 / k43 > 10.0  # ≈ 3.6e3 vs ≈ 19 N·m/rad: mutually inconsistent
    assert _rel(derived["a23"], published["a23"]) > 0.3
    assert _rel(derived["a43"], published["a43"]) > 0.05


def test_published_transfer_function_21_vs_published_matrices() -> None:
    """Eq (21) follows from the printed matrices in its s³ coefficient (45.7 = B1[4]·614) only.

    With the exact B1[4] the closed-loop A' = A_m + B1 H has s³ coefficient 45.72, as printed;
    its constant term det(A_m) = 2.947e5 differs from the printed 317 359 (7.7 %), and the printed
    s² coefficient 509 765 is two orders of magnitude off (5106 from A_m).
    """
    B1 = mp.linear_model(P).B[:, 0]
    poly = np.poly(mp.PUBLISHED_A_M + np.outer(B1, mp.PUBLISHED_H))
    assert _rel(poly[1], mp.PUBLISHED_G_RS_DEN[1]) < 0.005
    assert _rel(poly[4], mp.PUBLISHED_G_RS_DEN[4]) > 0.05
    assert mp.PUBLISHED_G_RS_DEN[2] / poly[2] > 50.0


# ----------------------------------------------------------------------------- geometry


def test_strut_geometry_against_coordinates() -> None:
    theta = np.linspace(-0.3, 0.3, 13)
    np.testing.assert_allclose(mp.strut_length(P, theta), _strut_length_coords(P, theta),
                               rtol=1e-12)
    lever = [_lever_arm_fd(P, t) for t in theta]
    np.testing.assert_allclose(mp.strut_lever_arm(P, theta), lever, rtol=1e-7)
    theta_dot = np.linspace(-2.0, 2.0, 13)
    # Strut velocity is dL/dt (positive in extension), checked against the coordinate geometry.
    np.testing.assert_allclose(mp.strut_velocity(P, theta, theta_dot),
                               _strut_rate_fd(P, theta, theta_dot), rtol=1e-6, atol=1e-9)
    L0 = _strut_length_coords(P, 0.0)
    np.testing.assert_allclose(mp.strut_extension(P, theta), _strut_length_coords(P, theta) - L0,
                               atol=1e-14)
    # Bump (theta > 0, theta_dot > 0) shortens the strut: negative stroke and strut velocity, and
    # the spring, loaded in compression, pushes body and arm apart (positive force).
    bump = theta > 0
    assert np.all(mp.strut_extension(P, theta[bump]) < 0)
    assert np.all(mp.strut_velocity(P, theta, np.abs(theta_dot) + 0.1) < 0)
    assert np.all(mp.spring_force(P, theta[bump]) > 0)
    assert np.all(mp.spring_force(P, theta[theta < 0]) < 0)


def test_paper_spring_term_with_corrected_sign() -> None:
    """Eq (2)'s spring term with ``b_l - d_l/√(c_l - d_l cos)`` is ``-k_s s dL/dθ`` (s = L - L(0)).

    Also: with the printed ``+`` the spring would exert ``-k_s b_l sin α'`` at θ = 0.
    """
    a_l, b_l = P.l_A**2 + P.l_B**2, 2 * P.l_A * P.l_B
    c_l = a_l**2 - a_l * b_l * math.cos(P.alpha_prime)
    d_l = a_l * b_l - b_l**2 * math.cos(P.alpha_prime)
    theta = np.linspace(-0.2, 0.2, 9)
    cosv = np.cos(P.alpha_prime - theta)
    paper_corrected = -0.5 * P.k_s * np.sin(P.alpha_prime - theta) * (
        b_l - d_l / np.sqrt(c_l - d_l * cosv))
    np.testing.assert_allclose(mp.spring_force(P, theta) * mp.strut_lever_arm(P, theta),
                               paper_corrected, rtol=1e-9, atol=1e-9)
    printed_at_zero = -0.5 * P.k_s * math.sin(P.alpha_prime) * (b_l + d_l / math.sqrt(c_l - d_l
                                                                 * math.cos(P.alpha_prime)))
    assert abs(printed_at_zero) > 5000.0  # N·m: no equilibrium at theta = 0 with the printed sign


def test_strut_velocity_gain_vs_published_h(record_property: pytest.RecordProperty) -> None:
    """H = [0 0 0 614] is f_s = -c_p ∂(strut_vel)/∂θ̇ θ̇ with c_p = 2000 N·s/m.

    The paper's passive damper is ``f_s = c_p Δl̇`` with its compression rate ``Δl̇ = -L̇``; here
    ``strut_vel = L̇`` is positive in extension, so ``H = -c_p C_strut_vel`` and the published H
    implies ``∂(strut_vel)/∂θ̇ ≈ -0.307 m/rad``. Table 1's geometry gives -0.332 m/rad (+8 % in
    magnitude); the printed value is matched within 10 % only.
    """
    sys = mp.linear_model(P)
    row = sys.C[list(sys.output_labels).index("strut_vel")]
    gain = row[3]
    published = -mp.PUBLISHED_H[3] / P.c_passive
    record_property("dstrutvel_dthetadot_derived", gain)
    record_property("dstrutvel_dthetadot_published", published)
    assert published == pytest.approx(-0.307)
    assert gain < 0  # bump (theta_dot > 0) shortens the strut
    assert _rel(gain, published) < 0.10
    assert gain == pytest.approx(-_lever_arm_fd(P, 0.0), rel=1e-7)
    # Partial wrt theta at equilibrium is zero (theta_dot = 0), as in the published H.
    assert abs(row[2]) < 1e-9
    # -c_p times the row is the linearised passive_force and has the published H's signs.
    h = -P.c_passive * row
    assert np.all(np.sign(h) == np.sign(mp.PUBLISHED_H))
    eps = 1e-4
    x = np.array([[0.0, 0.0, 0.0, eps], [0.0, 0.0, 0.0, -eps]])
    dfs = (mp.passive_force(P, x)[0] - mp.passive_force(P, x)[1]) / (2 * eps)
    assert dfs == pytest.approx(h[3], rel=1e-6)


# ----------------------------------------------------------------------------- nonlinear plant


@pytest.mark.parametrize(("force", "road"), [(0.0, 0.0), (0.0, 0.02), (300.0, 0.0),
                                             (-800.0, -0.01)])
def test_equilibrium_is_fixed_point(force: float, road: float) -> None:
    x_e = mp.equilibrium(P, force=force, road=road)
    xdot = mp.dynamics(P, x_e[None], np.array([force]), np.array([road]))
    np.testing.assert_allclose(xdot, 0.0, atol=1e-8)
    # And it is isolated and restoring: a small perturbation accelerates back.
    x = x_e[None] + np.array([[0.0, 0.0, 1e-3, 0.0]])
    assert mp.dynamics(P, x, np.array([force]), np.array([road]))[0, 3] < 0
    if force == 0.0 and road == 0.0:
        np.testing.assert_array_equal(x_e, 0.0)


def test_energy_conserved_without_damper() -> None:
    """Lagrangian energy T + V is conserved for f_s = 0, z_r = 0 at large amplitude."""
    f = mp.make_dynamics(P)
    x = np.array([[0.05, 0.0, 0.15, 1.0], [-0.03, 0.5, -0.1, 0.0]])
    u = np.zeros((2, 2))
    e0 = _energy(P, x)
    for _ in range(2000):  # 0.4 s at 0.2 ms
        x = rk4_step(f, x, u, 2e-4)
    np.testing.assert_allclose(_energy(P, x), e0, rtol=1e-5)


def test_damper_power_sign_convention() -> None:
    """Force positive pushing apart, strut velocity positive in extension: power in = f_s·L̇.

    The damper enters eq (2) as the torque ``-l_B f_s`` (module notes), so the energy rate is
    ``dE/dt = -l_B f_s θ̇``; its sign is that of ``f_s · strut_vel = -g f_s θ̇`` (g > 0). The passive
    damper ``f_s = -c_p · strut_vel`` therefore satisfies ``f_s · strut_vel ≤ 0`` and dissipates.
    """
    rng = np.random.default_rng(7)
    x = rng.normal(scale=[0.02, 0.3, 0.1, 2.0], size=(64, 4))
    force = rng.normal(scale=800.0, size=64)
    xdot = mp.dynamics(P, x, force, 0.0)
    h = 1e-6
    grad = np.stack([(_energy(P, x + h * e) - _energy(P, x - h * e)) / (2 * h)
                     for e in np.eye(4)], axis=1)
    e_rate = np.sum(grad * xdot, axis=1)
    np.testing.assert_allclose(e_rate, -P.l_B * force * x[:, 3], rtol=1e-5, atol=1e-6)
    v_rel = mp.outputs(P, x, force, 0.0)["strut_vel"]
    np.testing.assert_array_equal(np.sign(e_rate), np.sign(force * v_rel))

    f_passive = mp.passive_force(P, x)
    np.testing.assert_allclose(f_passive, -P.c_passive * v_rel, rtol=1e-12)
    assert np.all(f_passive * v_rel <= 0)
    e_rate_passive = np.sum(grad * mp.dynamics(P, x, f_passive, 0.0), axis=1)
    assert np.all(e_rate_passive <= 1e-9)


def test_batched_equals_row_by_row() -> None:
    rng = np.random.default_rng(1)
    x = rng.normal(scale=[0.02, 0.2, 0.05, 1.0], size=(7, 4))
    force = rng.normal(scale=500.0, size=7)
    road = rng.normal(scale=0.01, size=7)
    batch = mp.dynamics(P, x, force, road)
    rows = np.concatenate([mp.dynamics(P, x[i : i + 1], force[i], road[i]) for i in range(7)])
    np.testing.assert_allclose(batch, rows, rtol=0, atol=0)
    y = mp.outputs(P, x, force, road)
    np.testing.assert_array_equal(y["acc"], batch[:, 1])
    np.testing.assert_array_equal(mp.output_array(P, x, force, road)[:, 3], y["tire_defl"])


def test_rk4_nonlinear_matches_zoh_linear_for_1mm_road() -> None:
    """Acceptance: passive plant (c_p = 2000 N·s/m), 1 mm road, RK4 at 1 ms vs ZOH linear model.

    Batch of three roads: a 1 mm step, a 1 mm two-tone sine (1.2 Hz body, 11 Hz wheel hop) and a
    seeded random road (white noise, 1 mm RMS, held per step). RMS acc error < 2 % of RMS acc.
    """
    dt, n_steps = 1e-3, 3000
    t = np.arange(n_steps) * dt
    rng = np.random.default_rng(2024)
    roads = np.stack([
        np.full(n_steps, 1e-3),
        0.5e-3 * (np.sin(2 * np.pi * 1.2 * t) + np.sin(2 * np.pi * 11.0 * t)),
        1e-3 * rng.standard_normal(n_steps),
    ])
    n_roads = roads.shape[0]

    sys = mp.linear_model(P)
    out = list(sys.output_labels)
    h = -P.c_passive * sys.C[out.index("strut_vel")]  # f_s = -c_p L̇ ≈ H x
    A_cl = sys.A + np.outer(sys.B[:, 0], h)
    c_acc = sys.C[out.index("acc")] + sys.D[out.index("acc"), 0] * h
    d_acc = sys.D[out.index("acc"), 1]
    Ad, Bd = zoh(A_cl, sys.B[:, 1:], dt)

    def f_passive(x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return mp.dynamics(P, x, mp.passive_force(P, x), u[:, 1])

    x_nl = np.zeros((n_roads, 4))
    x_lin = np.zeros((n_roads, 4))
    acc_nl = np.empty((n_roads, n_steps))
    acc_lin = np.empty((n_roads, n_steps))
    for k in range(n_steps):
        z_r = roads[:, k]
        acc_nl[:, k] = mp.outputs(P, x_nl, mp.passive_force(P, x_nl), z_r)["acc"]
        acc_lin[:, k] = x_lin @ c_acc + d_acc * z_r
        u = np.stack([np.zeros(n_roads), z_r], axis=1)
        x_nl = rk4_step(f_passive, x_nl, u, dt)
        x_lin = step_linear(Ad, Bd, x_lin, z_r[:, None])

    rms_err = np.sqrt(np.mean((acc_nl - acc_lin) ** 2, axis=1))
    rms_acc = np.sqrt(np.mean(acc_lin**2, axis=1))
    assert np.all(rms_acc > 1e-3)
    print(f"RMS acc error / RMS acc (step, sines, random): {rms_err / rms_acc}")
    assert np.all(rms_err / rms_acc < 0.02), rms_err / rms_acc


def test_linear_model_stability() -> None:
    """Open loop (f_s = 0) is undamped: poles on the imaginary axis at the generalised eigen-
    frequencies of (K, M). The passive damper (ours or the published H) makes it stable."""
    sys = mp.linear_model(P)
    poles = np.linalg.eigvals(sys.A)
    assert np.max(np.abs(poles.real)) < 1e-6
    c, s = math.cos(-P.theta0), math.sin(-P.theta0)
    M = np.array([[P.m_s + P.m_u, P.m_u * P.l_C * c], [P.m_u * P.l_C * c, P.m_u * P.l_C**2]])
    k_rot = P.k_s * _lever_arm_fd(P, 0.0) ** 2
    K = P.k_t * np.array([[1.0, P.l_C * c], [P.l_C * c, P.l_C**2 * c**2]])
    K[1, 1] += k_rot
    omega = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True))
    np.testing.assert_allclose(np.sort(np.abs(poles.imag))[::2], omega, rtol=1e-6)
    assert s > 0

    out = list(sys.output_labels)
    h = -P.c_passive * sys.C[out.index("strut_vel")]
    assert np.all(np.linalg.eigvals(sys.A + np.outer(sys.B[:, 0], h)).real < 0)
    pub = mp.published_linear_model()
    assert np.all(np.linalg.eigvals(pub.A + np.outer(pub.B[:, 0], mp.PUBLISHED_H)).real < 0)


# ----------------------------------------------------------------------------- validation


@pytest.mark.parametrize(
    ("field", "value"),
    [("m_s", -453.0), ("m_u", 0.0), ("k_t", float("nan")), ("l_B", -0.1), ("k_s", float("inf")),
     ("c_passive", -1.0), ("alpha", 3.5), ("alpha", 0.0), ("theta0", 1.7),
     ("theta0", float("nan"))],
)
def test_bad_parameters_raise(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=field):
        mp.MacphersonParams(**{field: value})


def test_bad_inputs_raise() -> None:
    with pytest.raises(ValueError, match="alpha"):
        mp.MacphersonParams(alpha=math.radians(1.0), theta0=math.radians(-2.0))
    with pytest.raises(TypeError):
        mp.MacphersonParams(mass=1.0)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="shape"):
        mp.dynamics(P, np.zeros(4), 0.0, 0.0)
    with pytest.raises(ValueError, match="force"):
        mp.equilibrium(P, force=1e7)
    with pytest.raises(ValueError, match="road"):
        mp.equilibrium(P, road=float("nan"))
    assert mp.MacphersonParams(c_passive=0.0).c_passive == 0.0
