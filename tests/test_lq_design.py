"""Jeong et al. 2022 LQR / LQ-SOF designs against python-control, closed forms and Table 3.

References used here, none of them the design code's own output: Table 1–3 of Jeong et al. 2022
(typed in below), the quarter-car equations (1)–(2) written out by hand, ``control.lqr``, a Van Loan
/ doubling quadrature of the LQ cost integral (instead of the Lyapunov solver), Nelder–Mead from
scipy (instead of CMA-ES), and the structure equations (28), (37), (43), (52).
"""

from __future__ import annotations

import math

import control
import gymnasium as gym
import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import minimize

import suspension_env  # noqa: F401 - registers the environments
from baselines import lq_design as lq
from baselines.lq_controllers import LQ_CONTROLLERS, LQRq, LQSOFq1, LQSOFq3
from suspension_env.plants import full_car, quarter_car

# Jeong et al. 2022 Table 1 (quarter car) and Table 2 (maximum allowable values).
M_Q, M_U, K_S, B_S, K_T = 1950.0 / 4, 62.0, 35_000.0, 3_500.0, 391_961.0
ETA = {"acc": 1.0, "stroke": 0.2, "z_u": 0.2, "force": 3000.0}
# Jeong et al. 2022 Table 3.
K_Q_TABLE3 = np.array([-28929.0, 31605.0, -1533.4, 3019.5])
K_SOF3_TABLE3 = np.array([31336.0, 2991.7])
K_SOF5_TABLE3 = np.array([32007.0, 3037.0])


def _quarter_car_by_hand() -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """A, B of eqs (1)–(4) and Q, N, R of eq (5) with Bryson's rule (6), written out."""
    A = np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                  [-K_S / M_Q, K_S / M_Q, -B_S / M_Q, B_S / M_Q],
                  [K_S / M_U, -(K_S + K_T) / M_U, B_S / M_U, -B_S / M_U]])
    B = np.array([[0.0], [0.0], [1 / M_Q], [-1 / M_U]])
    r1, r2, r3, r4 = (1 / ETA[k] ** 2 for k in ("acc", "stroke", "z_u", "force"))
    a3, b3 = A[2], B[2, 0]  # z̈_s = a3 x + b3 u
    s = np.array([1.0, -1.0, 0.0, 0.0])
    zu = np.array([0.0, 1.0, 0.0, 0.0])
    Q = r1 * np.outer(a3, a3) + r2 * np.outer(s, s) + r3 * np.outer(zu, zu)
    N = (r1 * b3 * a3).reshape(4, 1)
    R = np.array([[r1 * b3**2 + r4]])
    return A, B, Q, N, R


def _cost_by_quadrature(A: np.ndarray, B: np.ndarray, F: np.ndarray, Q, N, R) -> float:
    """½ Σ_i ∫₀^∞ x_iᵀ (Q + N F + Fᵀ Nᵀ + Fᵀ R F) x_i dt, x_i(0) = e_i, by Van Loan's
    exponential on [0, 0.01 s] and doubling P(2T) = P(T) + Φ(T)ᵀ P(T) Φ(T) to 164 s."""
    Acl = A + B @ F
    Qcl = Q + N @ F + F.T @ N.T + F.T @ R @ F
    n = Acl.shape[0]
    T = 0.01
    E = scipy.linalg.expm(np.block([[-Acl.T, Qcl], [np.zeros((n, n)), Acl]]) * T)
    Phi = E[n:, n:]
    P = Phi.T @ E[:n, n:]
    for _ in range(14):
        P = P + Phi.T @ P @ Phi
        Phi = Phi @ Phi
    return 0.5 * float(np.trace(P))


# ---------------------------------------------------------------------- weights, cost
def test_bryson_weights_are_eq_6_of_table_2():
    rho = lq.bryson_weights()
    assert rho["rho1"] == pytest.approx(1.0)
    assert rho["rho2"] == pytest.approx(25.0) and rho["rho3"] == pytest.approx(25.0)
    assert rho["rho4"] == pytest.approx(1.0 / 9.0e6)
    for k in ("rho5", "rho6", "rho8", "rho10"):  # 10 deg/s², 10 deg/s in rad
        assert rho[k] == pytest.approx((180.0 / (10.0 * math.pi)) ** 2)
    for k in ("rho7", "rho9"):  # 3 deg in rad
        assert rho[k] == pytest.approx((180.0 / (3.0 * math.pi)) ** 2)
    with pytest.raises(ValueError):
        lq.BrysonLimits(acc=0.0)


def test_quarter_car_weights_match_eq_5_written_out():
    _, _, Q, N, R = _quarter_car_by_hand()
    w = lq.quarter_car_weights()
    np.testing.assert_allclose(w.Q, Q, rtol=1e-12)
    np.testing.assert_allclose(w.N, N, rtol=1e-12)
    np.testing.assert_allclose(w.R, R, rtol=1e-12)


def test_full_car_weights_reproduce_the_integrands_of_eqs_18_20_21():
    sys = full_car.linear_model()
    rho = lq.bryson_weights()
    rng = np.random.default_rng(3)
    x, u = rng.standard_normal(14), rng.standard_normal(4) * 1000.0
    y = dict(zip(sys.output_labels, sys.C @ x + sys.D[:, :4] @ u, strict=True))
    c = full_car.CORNERS
    base = (rho["rho2"] * sum(y[f"stroke_{k}"] ** 2 for k in c)
            + rho["rho3"] * sum(x[3 + i] ** 2 for i in range(4)) + rho["rho4"] * u @ u)
    expected = {
        "fq": base + rho["rho1"] * sum(y[f"acc_{k}"] ** 2 for k in c),
        "fr": base + rho["rho1"] * y["acc"] ** 2 + rho["rho7"] * y["roll"] ** 2
        + rho["rho9"] * y["pitch"] ** 2,
    }
    expected["f1"] = (expected["fr"] + rho["rho5"] * y["roll_acc"] ** 2
                      + rho["rho6"] * y["pitch_acc"] ** 2 + rho["rho8"] * y["roll_rate"] ** 2
                      + rho["rho10"] * y["pitch_rate"] ** 2)
    for objective, value in expected.items():
        w = lq.full_car_weights(objective)
        got = x @ w.Q @ x + 2 * x @ w.N @ u + u @ w.R @ u
        assert got == pytest.approx(value, rel=1e-10), objective


def test_lq_cost_equals_a_quadrature_of_the_integral_and_is_inf_when_unstable():
    A, B, Q, N, R = _quarter_car_by_hand()
    w = lq.LQWeights(Q, N, R)
    for F in (np.zeros((1, 4)), np.array([[30000.0, -30000.0, 2800.0, -2800.0]])):
        assert lq.lq_cost(A, B, F, w) == pytest.approx(_cost_by_quadrature(A, B, F, Q, N, R),
                                                       rel=1e-6)
    # q1 = 40 000 N/m > k_s makes the net suspension spring negative: unstable.
    assert lq.lq_cost(A, B, np.array([[40000.0, -40000.0, 0.0, 0.0]]), w) == math.inf


# --------------------------------------------------------------------------- LQRq
def test_lqrq_equals_control_lqr_and_lies_near_table_3():
    A, B, Q, N, R = _quarter_car_by_hand()
    K_ref, S_ref, _ = control.lqr(A, B, Q, R, N)
    d = lq.lqr_quarter()
    np.testing.assert_allclose(d.gain, K_ref, rtol=1e-6)
    np.testing.assert_allclose(d.F, -K_ref, rtol=1e-6)
    # The optimal cost is ½ x0ᵀ S x0 averaged over identity-covariance starts: ½ trace(S).
    assert d.cost == pytest.approx(0.5 * np.trace(S_ref), rel=1e-9)
    assert np.all(np.abs(d.gain.ravel() / K_Q_TABLE3 - 1.0) < 0.25)  # the tolerance
    assert np.max(d.poles().real) < 0
    # No other gain does better on eq (5), the published one included.
    assert lq.published_cost("LQRq") > d.cost


# ------------------------------------------------------------------------- LQSOFq*
def test_sof_state_feedback_solves_the_algebraic_loop_of_eq_26():
    C_s, D_s = lq.quarter_sof_output("LQSOFq1")
    K = np.array([[-380.9, -234.0]])
    V = lq.sof_state_feedback(K, C_s, D_s)
    x = np.random.default_rng(0).standard_normal(4)
    u = V @ x
    np.testing.assert_allclose(u, K @ (C_s @ x + D_s @ u), rtol=1e-12)
    # Eq (23): the first output is z̈_s with the feed-through 1 / m_q.
    assert D_s[0, 0] == pytest.approx(1 / M_Q)
    with pytest.raises(ValueError, match="singular"):
        lq.sof_state_feedback(np.array([[M_Q, 0.0]]), C_s, D_s)


def test_lqsofq3_reproduces_table_3_and_beats_the_published_cost():
    d = lq.design_quarter_sof("LQSOFq3")
    assert np.all(np.abs(d.free / K_SOF3_TABLE3 - 1.0) < 0.05)
    assert d.cost <= lq.published_cost("LQSOFq3")
    # The published gains' cost by the hand-written model and quadrature (not lq_cost); the
    # minimum itself is checked by Nelder-Mead below.
    A, B, Q, N, R = _quarter_car_by_hand()
    C3 = np.array([[1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -1.0]])
    published = _cost_by_quadrature(A, B, K_SOF3_TABLE3.reshape(1, 2) @ C3, Q, N, R)
    assert lq.published_cost("LQSOFq3") == pytest.approx(published, rel=1e-6)
    # V_q3 = [q1, −q1, q2, −q2], eq (42).
    q1, q2 = d.free
    np.testing.assert_allclose(d.F, [[q1, -q1, q2, -q2]], rtol=1e-12)
    assert np.max(d.poles().real) < 0


def test_lqsofq3_is_a_minimum_found_also_by_nelder_mead():
    A, B, Q, N, R = _quarter_car_by_hand()
    C3 = np.array([[1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -1.0]])

    def cost(q: np.ndarray) -> float:
        F = np.asarray(q).reshape(1, 2) @ C3
        if np.max(np.linalg.eigvals(A + B @ F).real) >= 0:
            return math.inf
        return _cost_by_quadrature(A, B, F, Q, N, R)

    ref = minimize(cost, K_SOF3_TABLE3, method="Nelder-Mead",
                   options={"xatol": 1e-2, "fatol": 1e-9, "maxiter": 2000})
    d = lq.design_quarter_sof("LQSOFq3")
    np.testing.assert_allclose(d.free, ref.x, rtol=1e-4)
    assert d.cost == pytest.approx(ref.fun, rel=1e-6)


def test_the_three_quarter_car_sof_designs_reach_the_same_state_feedback():
    # z̈_s = (−k_s stroke − b_s stroke_rate + u) / m_q (eqs 1–2): once the algebraic loop is
    # solved (eq 27), y_q1, y_q2 and y_q3 span the same feedbacks V = [a, −a, b, −b].
    d = {name: lq.design_quarter_sof(name) for name in lq.QUARTER_SOF}
    for name in ("LQSOFq1", "LQSOFq2"):
        np.testing.assert_allclose(d[name].F, d["LQSOFq3"].F, rtol=1e-3)
        assert d[name].cost == pytest.approx(d["LQSOFq3"].cost, rel=1e-7)
        # The published K_SOF1 / K_SOF2 are stable but not minima of eq (29).
        assert d["LQSOFq3"].cost < lq.published_cost(name) < math.inf
    # LQSOFq1 closed form: rate gain of V = −k_a b_s / (m_q − k_a) = q2 of LQSOFq3.
    k_a = d["LQSOFq1"].free[0]
    assert -k_a * B_S / (M_Q - k_a) == pytest.approx(d["LQSOFq3"].free[1], rel=1e-4)


def test_cma_es_is_deterministic_and_leaves_the_global_random_state_alone():
    # cma's default sampler is the legacy global np.random; ours must not touch it.
    def cost(k: np.ndarray) -> float:
        return lq.quarter_sof_cost("LQSOFq2", k)

    np.random.seed(123)  # noqa: NPY002
    before = np.random.get_state()[1].copy()  # noqa: NPY002
    scale = np.array([M_Q, B_S])  # N/(m/s²) and N·s/m: the passive hardware's scales
    a = lq.cma_minimize(cost, scale, seed=7)
    np.testing.assert_array_equal(np.random.get_state()[1], before)  # noqa: NPY002
    b = lq.cma_minimize(cost, scale, seed=7)
    np.testing.assert_array_equal(a.x, b.x)
    assert a.evaluations == b.evaluations > 0
    assert a.cost == cost(a.x) < cost(np.zeros(2))  # better than the passive start
    with pytest.raises(ValueError):
        lq.cma_minimize(lambda x: math.inf, np.ones(2))  # unstable start
    design = lq.design_quarter_sof("LQSOFq2")
    with pytest.raises(ValueError):
        design.F[0, 0] = 0.0  # cached designs are read-only


def test_the_design_cache_keys_on_the_resolved_arguments():
    """Defaults given or left out, positionally or by keyword: one CMA-ES run, one design."""
    first = lq.design_quarter_sof("LQSOFq3")
    assert lq.design_quarter_sof("LQSOFq3", quarter_car.QuarterCarParams(),
                                 lq.BrysonLimits(), 1) is first
    assert lq.design_quarter_sof(name="LQSOFq3", seed=1, limits=None) is first
    assert lq.design("LQSOFq3") is first
    assert lq.design_full_sof("LQSOFfq4") is lq.design_full_sof(
        "LQSOFfq4", full_car.FullCarParams(), None, 1)


# ------------------------------------------------------------------------ full car
def test_lqrfq_is_lqrq_at_every_corner_eq_37():
    d = lq.lqr_per_corner()
    k = lq.lqr_quarter().gain.ravel()
    p = full_car.FullCarParams()
    rng = np.random.default_rng(1)
    x = rng.standard_normal(14)
    z_c, phi, theta, zc_d, phi_d, theta_d = x[0], x[1], x[2], x[7], x[8], x[9]
    arm = [(p.t_f, -p.l_f), (-p.t_f, -p.l_f), (p.t_r, p.l_r), (-p.t_r, p.l_r)]  # eq (12)
    for i, (track, lever) in enumerate(arm):
        z_s = z_c + track * phi + lever * theta
        v_s = zc_d + track * phi_d + lever * theta_d
        u_i = -(k[0] * z_s + k[1] * x[3 + i] + k[2] * v_s + k[3] * x[10 + i])  # eq (33)
        assert (d.F @ x)[i] == pytest.approx(u_i, rel=1e-10)
    assert np.max(d.poles().real) < 0


@pytest.mark.parametrize("name", ["LQRf1", "LQRf2", "LQRf3"])
def test_full_car_lqr_equals_control_lqr(name):
    sys = full_car.linear_model()
    A, B = sys.A, sys.B[:, :4]
    d = lq.lqr_full(name)
    w = lq.full_car_weights(lq.FULL_LQR_OBJECTIVE[name])
    K_ref, S_ref, _ = control.lqr(A, B, w.Q, w.R, w.N)
    np.testing.assert_allclose(d.gain, K_ref, rtol=1e-6, atol=1e-6 * np.abs(K_ref).max())
    assert d.cost == pytest.approx(0.5 * np.trace(S_ref), rel=1e-8)
    assert np.max(d.poles().real) < 0


def test_full_car_structures_of_eqs_43_and_52():
    q1, q2 = 31336.0, 2991.7
    x = np.random.default_rng(2).standard_normal(14)
    F4 = lq.full_sof_state_feedback("LQSOFfq4", [q1, q2])
    strokes, rates = full_car.stroke_matrix() @ x, full_car.stroke_rate_matrix() @ x
    np.testing.assert_allclose(F4 @ x, q1 * strokes + q2 * rates, rtol=1e-12)  # eq (44)
    h = [633.2, 1121.5, -1229.3, 21112.0, 2075.0]
    F6 = lq.full_sof_state_feedback("LQSOFfq6", h)
    roll = np.array([-1, 1, -1, 1]) * h[0] * x[8]
    pitch = np.array([h[1], h[1], h[2], h[2]]) * x[9]
    np.testing.assert_allclose(F6 @ x, roll + pitch + h[3] * strokes + h[4] * rates, rtol=1e-12)


def test_lqsofq_fq4_fq5_designs():
    fq4 = lq.design_full_sof("LQSOFfq4")
    np.testing.assert_array_equal(fq4.free, lq.design_quarter_sof("LQSOFq3").free)
    fq5 = lq.design_full_sof("LQSOFfq5")
    # Within 10 % of Table 3's K_SOF5 (measured: +6.0 %, −8.7 %), and no worse on eq (47).
    assert np.all(np.abs(fq5.free / K_SOF5_TABLE3 - 1.0) < 0.10)
    assert fq5.cost <= lq.published_cost("LQSOFfq5")
    assert fq5.cost <= fq4.cost  # fq4 is a feasible point of the fq5 problem
    # LQRf2 is the unconstrained optimum of eq (20): no SOF beats it.
    assert lq.lqr_full("LQRf2").cost < fq5.cost
    for d in (fq4, fq5):
        assert np.max(d.poles().real) < 0


@pytest.mark.slow
def test_lqsof_fr5_fq6_fr6_designs():
    fq5, fr5 = lq.design_full_sof("LQSOFfq5"), lq.design_full_sof("LQSOFfr5")
    fq6, fr6 = lq.design_full_sof("LQSOFfq6"), lq.design_full_sof("LQSOFfr6")
    # fq6 / fr6 contain fq5 / fr5 (h1 = h2 = h3 = 0): never worse.
    assert fq6.cost <= fq5.cost and fr6.cost <= fr5.cost
    assert fq6.cost <= lq.published_cost("LQSOFfq6")
    assert lq.lqr_full("LQRf3").cost < fr6.cost  # eq (21)'s unconstrained optimum
    # fr5 is a minimum of its eq (21) problem: Nelder-Mead from it does not improve.
    ref = minimize(lambda q: lq.full_sof_cost("LQSOFfr5", q), fr5.free, method="Nelder-Mead",
                   options={"xatol": 1e-3, "fatol": 1e-10})
    assert fr5.cost <= ref.fun * (1 + 1e-8)
    for d in (fr5, fq6, fr6):
        assert np.max(d.poles().real) < 0


def test_table3_comparison_rows():
    from baselines.reproduce import table3_comparison

    rows = table3_comparison(("LQRq", "LQSOFq3"))
    assert [r["name"] for r in rows] == ["LQRq", "LQSOFq3"]
    np.testing.assert_array_equal(rows[0]["published"], K_Q_TABLE3)
    np.testing.assert_array_equal(rows[1]["published"], K_SOF3_TABLE3)
    np.testing.assert_allclose(rows[1]["rel_diff"], rows[1]["ours"] / K_SOF3_TABLE3 - 1)
    assert rows[1]["our_cost"] <= rows[1]["published_cost"]
    table = lq.table3_published()
    table["LQRq"][0] = 0.0  # a copy
    assert lq.table3_published()["LQRq"][0] == K_Q_TABLE3[0]


# --------------------------------------------------------------------- controllers
def _episode(env: gym.Env, controller, seed: int = 0) -> dict[str, float]:
    obs, _ = env.reset(seed=seed, options={"road": "bump", "speed_kmh": 30.0})
    while True:
        action = controller.predict(obs)[0] if controller else np.zeros(env.action_space.shape)
        obs, _, _, truncated, info = env.step(action)
        if truncated:
            return info["metrics"]


def test_lqrq_in_the_env_reduces_rms_body_acceleration_on_a_bump():
    env = gym.make("suspension/QuarterCar-v0", observation="state", duration_s=3.0)
    controlled = _episode(env, LQRq(env))
    passive = env.unwrapped.reference_metrics()  # u = 0 on the same road
    assert passive == pytest.approx(_episode(env, None))
    assert controlled["rms_acc"] < 0.5 * passive["rms_acc"]


def test_lqsofq3_on_sensors_reduces_rms_body_acceleration_on_a_bump():
    env = gym.make("suspension/QuarterCar-v0", duration_s=3.0)
    controlled = _episode(env, LQSOFq3(env))
    assert controlled["rms_acc"] < 0.5 * env.unwrapped.reference_metrics()["rms_acc"]


def test_sof_on_sensors_applies_eq_27_with_the_measured_acceleration():
    env = gym.make("suspension/QuarterCar-v0", duration_s=1.0)
    ctrl = LQSOFq1(env)
    m = quarter_car.state_matrices()
    rng = np.random.default_rng(5)
    x = rng.standard_normal((3, 4)) * [0.01, 0.01, 0.1, 0.1]
    prev = rng.uniform(-1, 1, (3, 1))  # the force held over the last step: prev × 3000 N
    acc = x @ m["C"][0] + (prev * 3000.0).ravel() / M_Q  # what the accelerometer sees
    obs = np.column_stack([acc, x[:, 0] - x[:, 1], x[:, 2] - x[:, 3], prev])
    expected = x @ ctrl.design.F.T / 3000.0  # u = V_q1 x (eq 27), as an action
    np.testing.assert_allclose(ctrl.act(obs), expected, rtol=1e-9)


def test_controllers_check_env_and_arguments():
    assert set(LQ_CONTROLLERS) == {"LQRq", "LQSOFq1", "LQSOFq2", "LQSOFq3", "LQRfq", "LQRf1",
                                   "LQRf2", "LQRf3", "LQSOFfq4", "LQSOFfq5", "LQSOFfr5",
                                   "LQSOFfq6", "LQSOFfr6"}
    with pytest.raises(ValueError, match="observation='state'"):
        LQRq(gym.make("suspension/QuarterCar-v0"))
    with pytest.raises(ValueError, match="QuarterCar-v0"):
        LQRq(gym.make("suspension/FullCar-v0", observation="state"))
    with pytest.raises(ValueError, match="QuarterCar-v0"):
        LQSOFq3(gym.make("suspension/QuarterCarSemiActive-v0", action_mode="force"))
    with pytest.raises(ValueError, match="seed"):
        LQSOFq3(gym.make("suspension/QuarterCar-v0"), seed=-1)
    with pytest.raises(TypeError):
        LQSOFq3(gym.make("suspension/QuarterCar-v0"), gain=1.0)


def test_full_car_sof_on_sensors_matches_state_mode_noise_free():
    # LQSOFfq4 reads strokes and (filtered) rates on "sensors", V x on "state"; without noise
    # the two runs differ only by the 20 Hz rate filter.
    kwargs = {"duration_s": 2.0, "sensor_noise": 0.0}
    runs = {}
    for mode in ("sensors", "state"):
        env = gym.make("suspension/FullCar-v0", observation=mode, **kwargs)
        runs[mode] = _episode(env, LQ_CONTROLLERS["LQSOFfq4"](env))
        passive = env.unwrapped.reference_metrics()
    assert runs["sensors"]["rms_acc"] == pytest.approx(runs["state"]["rms_acc"], rel=0.15)
    assert runs["state"]["rms_acc"] < 0.7 * passive["rms_acc"]


@pytest.mark.parametrize("name", ["LQSOFq1", "LQSOFq2"])
def test_corner_sof_reads_each_corners_own_acceleration(name):
    """u = V x solves u_i = K_SOF [acc_i, s_i or ṡ_i] with the full car's corner outputs (which
    feel every force), and the closed loop is stable."""
    from suspension_env.plants import full_car

    V = lq.corner_sof_state_feedback(name)
    K = lq.design(name, lq.quarter_car_of()).gain.reshape(2)
    m = full_car.state_matrices()
    x = np.random.default_rng(0).standard_normal(14)
    u = V @ x
    y = m["C"] @ x + m["D_u"] @ u
    second = "stroke" if name == "LQSOFq1" else "stroke_rate"
    for i, c in enumerate(full_car.CORNERS):
        acc = y[full_car.OUTPUTS.index(f"acc_{c}")]
        other = y[full_car.OUTPUTS.index(f"{second}_{c}")]
        assert u[i] == pytest.approx(K[0] * acc + K[1] * other, rel=1e-9)
    assert np.all(np.linalg.eigvals(m["A"] + m["B"] @ V).real < 0)
