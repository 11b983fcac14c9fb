"""Ahn et al. 2023's LQG on TractorCabin-v0 against Appendix A, scipy/python-control and the env.

References: Appendix A's printed Q2 and Q3 (Ahn et al. 2023), scipy's Riccati solvers (eqs 43, 49),
python-control's ZOH discretisation and continuous ``lqe`` (eq 43), numerical quadrature,
the ISO 8608 road generator, and the rubber mount simulated by the env (Tables 4–6, eq 52).
"""

from __future__ import annotations

import control
import gymnasium as gym
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.signal

import suspension_env  # noqa: F401 - registers the envs
from baselines.lqg_tractor import (
    DEFAULT_WEIGHTS,
    ROAD_FILTER_ORDER,
    TABLE3_SENSOR_NOISE,
    LQRWeights,
    TractorLQG,
    TractorLQR,
    design_lqr,
    design_observer,
    discretize_with_noise,
    lqr_cost_matrices,
    road_velocity_filter,
    road_velocity_intensity,
)
from baselines.lqg_tractor_studies import TABLE3_SIGNALS, observer_accuracy
from suspension_env.devices import tractor_rear_damper
from suspension_env.plants.tractor import OUTPUTS, TractorParams, linear_model
from suspension_env.roads.iso8608 import ISO8608_BAND_CPM, iso8608
from suspension_env.sensors import LVDT_NOISE_STD_M

ENV_ID = "suspension/TractorCabin-v0"
SPEED_KMH = 5.0  # Ahn et al. 2023 Sect. 2.1.3, "the standard speed for rotary work"
V_MPS = SPEED_KMH / 3.6
DT = 0.01  # s, the env's control period

# Appendix A (Ahn et al. 2023), printed to 4 significant digits or 2 decimals.
Q2_PRINTED = {(3, 3): 1.0, (3, 6): 0.0658, (3, 7): -1.0658, (6, 6): 0.0043, (6, 7): -0.0701,
              (7, 7): 1.1358}
Q3_PRINTED = {(0, 0): 16_960_919.04, (0, 1): 83_984.66, (0, 2): 33_066.71, (0, 6): -15_437.84,
              (0, 7): -17_628.81, (1, 1): 415.86, (1, 2): 163.73, (2, 2): 64.46, (6, 6): 14.05,
              (6, 7): 16.04, (7, 7): 18.32}


@pytest.fixture(scope="module")
def model():
    return linear_model()


# ------------------------------------------------------------------------------------------- LQR
def test_state_weights_reproduce_appendix_a(model):
    Q, _, _ = lqr_cost_matrices(model, LQRWeights(q9=1.0, q10=0.0))
    for (i, j), printed in Q2_PRINTED.items():
        assert Q[i, j] == pytest.approx(printed, abs=6e-4) and Q[j, i] == Q[i, j]
    Q, R, N = lqr_cost_matrices(model, LQRWeights(q10=1.0))
    for (i, j), printed in Q3_PRINTED.items():
        assert Q[i, j] == pytest.approx(printed, rel=1e-3)
    m_c = TractorParams().m_c
    # eq (36): D_acc = 1/m_c for the rear-mount force, so N = C_accᵀ/m_c and R = 1/m_c².
    assert R[0, 0] == pytest.approx(1.0 / m_c**2, rel=1e-12)
    assert np.allclose(N[:, 0], np.asarray(model.C)[OUTPUTS.index("acc")] / m_c, rtol=1e-12)


def test_cost_integrand_is_the_weighted_sum_of_squares(model):
    rng = np.random.default_rng(0)
    w = LQRWeights(q=tuple(rng.uniform(0, 10, 8)), q9=3.0, q10=2.0, r=0.5)
    Q, R, N = lqr_cost_matrices(model, w)
    C, D = np.asarray(model.C), np.asarray(model.D)
    for _ in range(5):
        x, u = rng.normal(size=8), rng.normal(size=1)
        acc = C[OUTPUTS.index("acc")] @ x + D[OUTPUTS.index("acc"), 0] * u[0]  # eq (34)
        v_rel = C[OUTPUTS.index("rel_vel_rear")] @ x
        expected = np.dot(w.q, x**2) + w.q9 * v_rel**2 + w.q10 * acc**2 + w.r * u[0] ** 2
        assert x @ Q @ x + 2 * x @ N @ u + u @ R @ u == pytest.approx(expected, rel=1e-9)


def test_lqr_gain_solves_eqs_48_49_with_scipy(model):
    A, B = np.asarray(model.A), np.asarray(model.B)[:, :1]
    Q, R, N = lqr_cost_matrices(model, DEFAULT_WEIGHTS)
    P = scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)
    G_ref = np.linalg.solve(R, B.T @ P + N.T)  # eq (48), with N for the printed S of eq (49)
    G, _, poles = design_lqr(model, DEFAULT_WEIGHTS)
    assert np.allclose(G, G_ref, rtol=1e-6, atol=1e-9 * np.abs(G_ref).max())
    assert np.all(np.linalg.eigvals(A - B @ G).real < 0) and np.all(poles.real < 0)


# -------------------------------------------------------------------------------------- observer
def test_road_velocity_intensity_matches_the_iso8608_generator():
    """Variance of ż_r = v dz/dx over the band is 2W · v (n_high − n_low) (flat PSD)."""
    dx = 0.01  # m; the finite difference loses < 0.2 % of variance at 2.83 cycle/m
    z = iso8608("B", 3000.0, dx, np.random.default_rng(3))
    velocity = np.diff(z) / dx * V_MPS
    low, high = ISO8608_BAND_CPM
    expected = 2.0 * road_velocity_intensity("B", V_MPS) * V_MPS * (high - low)
    assert np.var(velocity) == pytest.approx(expected, rel=0.02)


def test_band_limited_road_model_is_butterworth_with_the_roads_variance():
    """The filter's road velocity: scipy's Butterworth response, and the variance of the env's
    band-limited road (closed form above) to within the filter's noise bandwidth (+0.65 %)."""
    f = road_velocity_filter(V_MPS)
    corner = 2.0 * np.pi * ISO8608_BAND_CPM[1] * V_MPS
    num, den = scipy.signal.butter(ROAD_FILTER_ORDER, corner, analog=True)
    w = np.logspace(-1, 3, 60)
    _, h = scipy.signal.freqs(num, den, w)
    assert np.allclose(f(1j * w).ravel(), h, rtol=1e-9, atol=1e-12)
    W = road_velocity_intensity("B", V_MPS)
    A, B, C = np.asarray(f.A), np.asarray(f.B), np.asarray(f.C)
    X = scipy.linalg.solve_continuous_lyapunov(A, -W * B @ B.T)
    low, high = ISO8608_BAND_CPM
    assert (C @ X @ C.T).item() == pytest.approx(2.0 * W * V_MPS * (high - low), rel=0.012)


def test_discretisation_against_python_control_and_quadrature(model):
    A, B = np.asarray(model.A), np.asarray(model.B)
    W = road_velocity_intensity("A", V_MPS) * np.eye(2)
    Ad, Bd, Qd = discretize_with_noise(A, B[:, :1], B[:, 1:3], W, DT)
    ref = control.sample_system(control.ss(A, B[:, :1], np.eye(8), 0), DT, method="zoh")
    assert np.allclose(Ad, ref.A, atol=1e-12) and np.allclose(Bd, ref.B, rtol=1e-9, atol=1e-18)
    Lr = B[:, 1:3]

    def integrand(t):
        e = scipy.linalg.expm(A * t)
        return e @ Lr @ W @ Lr.T @ e.T

    Q_ref, _ = scipy.integrate.quad_vec(integrand, 0.0, DT, epsabs=0, epsrel=1e-10)
    assert np.allclose(Qd, Q_ref, rtol=1e-6, atol=1e-9 * np.abs(Q_ref).max())


def test_kalman_filter_solves_the_dare_and_tends_to_eq_43(model):
    obs = design_observer(model, DT, "A", V_MPS, 1e-4)
    P_ref = scipy.linalg.solve_discrete_are(obs.Ad.T, obs.C.T, obs.Qd, np.array([[obs.Rd]]))
    assert np.allclose(obs.P, P_ref, rtol=1e-6, atol=1e-9 * np.abs(P_ref).max())
    assert np.allclose(obs.L, obs.Ad @ obs.M, atol=1e-12)  # predictor = A_d × filter gain
    assert np.all(np.abs(np.linalg.eigvals(obs.Ad - obs.L @ obs.C)) < 1)
    # Continuous limit: eq (43) with V_n = R_d·dt (discrete samples of variance σ² every dt).
    A, B = np.asarray(model.A), np.asarray(model.B)
    fine = design_observer(model, 1e-3, "A", V_MPS, 1e-4, road_model="white",
                           force_error_std_n=0.0)
    _, Y, _ = control.lqe(A, B[:, 1:3], fine.C, fine.W * np.eye(2),
                          np.array([[fine.Rd * 1e-3]]))
    assert np.allclose(np.sqrt(np.diag(fine.P)), np.sqrt(np.diag(Y)), rtol=0.05)


def test_filter_error_dynamics_are_stable_for_every_damper_coefficient(model):
    """With the force error in Q_d the estimation error e_{k+1} = (A_d − B_d c C_v)(I − M C) e_k
    decays for every coefficient of the mount; without it a quiet LVDT makes it grow at c_max."""
    damper = tractor_rear_damper()
    noise_m = TABLE3_SENSOR_NOISE * LVDT_NOISE_STD_M

    def radius(obs, c):
        n = obs.Ad.shape[0]
        c_v = np.zeros(n)
        c_v[:8] = np.asarray(model.C)[OUTPUTS.index("rel_vel_rear")]
        error = (obs.Ad - c * np.outer(obs.Bd[:, 0], c_v)) @ (np.eye(n) - obs.M @ obs.C)
        return max(abs(np.linalg.eigvals(error)))

    obs = design_observer(model, DT, "C", V_MPS, noise_m)
    for c in np.geomspace(damper.c_min, damper.c_max, 9):
        assert radius(obs, c) < 1.0, c
    bare = design_observer(model, DT, "C", V_MPS, noise_m, force_error_std_n=0.0)
    assert radius(bare, damper.c_max) > 1.0


# --------------------------------------------------------------------------------- API and shape
def _vec(n, **kwargs):
    return gym.make_vec(ENV_ID, num_envs=n, vectorization_mode="vector_entry_point",
                        speed_kmh=SPEED_KMH, **kwargs)


def test_controller_arguments_are_validated():
    env = gym.make(ENV_ID, action_mode="force")
    with pytest.raises(TypeError):
        TractorLQG(env, gain=3.0)
    with pytest.raises(ValueError, match="observer_input"):
        TractorLQG(env, observer_input="true")
    with pytest.raises(ValueError, match=r"road_model must be one of \['band_limited', 'white'\]"):
        TractorLQG(env, road_model="pink")
    with pytest.raises(ValueError, match="observation='state'"):
        TractorLQR(env)
    with pytest.raises(ValueError, match="does not apply"):
        TractorLQG(gym.make(ENV_ID, action_mode="force", observation="state"))
    with pytest.raises(ValueError, match="q2"):
        LQRWeights(q=(0, -1, 0, 0, 0, 0, 0, 0))
    with pytest.raises(ValueError):
        TractorLQG(gym.make(ENV_ID, action_mode="force"), speed_kmh=0.0)
    with pytest.raises(ValueError, match="does not apply"):
        TractorLQG(gym.make("suspension/Macpherson-v0", action_mode="force"))
    assert TractorLQG.applies_to(ENV_ID, "sensors", "force")
    assert not TractorLQG.applies_to(ENV_ID, "state", "force")
    assert TractorLQR.applies_to(ENV_ID, "state", "force")


@pytest.mark.parametrize("action_mode", ["force", "damping"])
def test_batched_controller_equals_single(action_mode):
    seed, n, steps = 7, 3, 150
    venv = _vec(n, road="B", action_mode=action_mode)
    batched = TractorLQG(venv)
    obs, _ = venv.reset(seed=seed)
    start = np.ones(n, dtype=bool)
    actions = []
    for _ in range(steps):
        a, _ = batched.predict(obs, episode_start=start)
        start = None
        actions.append(a)
        obs, *_ = venv.step(a)
    env = gym.make(ENV_ID, road="B", speed_kmh=SPEED_KMH, action_mode=action_mode)
    single = TractorLQG(env)
    obs, _ = env.reset(seed=seed + 1)
    for k in range(steps):
        a, _ = single.predict(obs, episode_start=np.array([k == 0]))
        assert np.allclose(a, actions[k][1], rtol=1e-5, atol=1e-6)
        obs, *_ = env.step(a)


# ------------------------------------------------------------------- closed loop (Tables 3–6)
N_SEEDS = 4
DURATION_S = 10.0


def _rubber_rms(road, seed):
    out = []
    for i in range(N_SEEDS):
        env = gym.make(ENV_ID, road=road, speed_kmh=SPEED_KMH, duration_s=DURATION_S)
        env.reset(seed=seed + i)
        out.append(env.unwrapped.reference_metrics()["rms_acc"])
    return np.array(out)


@pytest.fixture(scope="module")
def rubber_rms():
    """:func:`_rubber_rms` computed once per (road, seed) in this module: road A on seeds
    500… is the reference of both the LQG and the LQR test."""
    cache = {}

    def get(road, seed):
        if (road, seed) not in cache:
            cache[road, seed] = _rubber_rms(road, seed)
            cache[road, seed].flags.writeable = False  # shared between tests
        return cache[road, seed]

    return get


@pytest.mark.parametrize("road", ["A", "B", "C"])
def test_lqg_reduces_rms_cabin_acceleration_by_35_percent(road, rubber_rms):
    """Tables 4–6 (41–47 % published): ≥ 35 % below the rubber mount on every seed, 5 km/h."""
    seed = 500
    rubber = rubber_rms(road, seed)
    for action_mode in ("force", "damping"):
        venv = _vec(N_SEEDS, road=road, duration_s=DURATION_S, action_mode=action_mode)
        ctrl = TractorLQG(venv)
        obs, _ = venv.reset(seed=seed)
        start, violations = np.ones(N_SEEDS, dtype=bool), np.zeros(N_SEEDS, dtype=int)
        for _ in range(round(DURATION_S / DT)):
            a, _ = ctrl.predict(obs, episode_start=start)
            start = None
            obs, _, _, _, info = venv.step(a)
            # The applied force is passive whatever the command (eq 31 inside the env).
            assert np.all(info["force"][:, 0] * info["stroke_rate"][:, 0] <= 1e-12)
            violations += info["infeasible_command"]
        rms = info["metrics"]["rms_acc"]
        reduction = 100.0 * (rubber - rms) / rubber  # eq (52)
        assert np.all(reduction >= 35.0), (action_mode, reduction)
        assert np.array_equal(info["metrics"]["infeasible_commands"], violations)
        assert np.all(info["metrics"]["passivity_violations"] == 0)
        if action_mode == "damping":  # eq (31) applied by the controller: nothing to project
            assert np.all(violations == 0)
        else:  # the env counts the active commands it replaced by the held coefficient
            assert np.all(violations > 0)


def test_full_state_lqr_reduces_rms_cabin_acceleration(rubber_rms):
    seed = 500
    rubber = rubber_rms("A", seed)
    venv = _vec(N_SEEDS, road="A", duration_s=DURATION_S, action_mode="force",
                observation="state")
    ctrl = TractorLQR(venv)
    obs, _ = venv.reset(seed=seed)
    for _ in range(round(DURATION_S / DT)):
        obs, _, _, _, info = venv.step(ctrl.predict(obs)[0])
    assert np.all(100.0 * (rubber - info["metrics"]["rms_acc"]) / rubber >= 35.0)


def _accuracy(noise, road_model="band_limited", mode="damping", seeds=(0, 1)):
    return [observer_accuracy("A", s, duration_s=20.0, action_mode=mode, sensor_noise=noise,
                              road_model=road_model) for s in seeds]


@pytest.fixture(scope="module")
def table3_accuracy():
    """Table 3's setting: class A, 5 km/h, 20 s, seeds 0 and 1, LVDT noise calibrated."""
    return _accuracy(TABLE3_SENSOR_NOISE)


@pytest.fixture(scope="module")
def default_lvdt_accuracy():
    """The same at the env's default LVDT noise (0.1 mm, 14 × Table 3's)."""
    return _accuracy(1.0)


def test_the_lvdt_noise_sets_the_accuracy_of_the_measured_deflection(table3_accuracy,
                                                                     default_lvdt_accuracy):
    """TABLE3_SENSOR_NOISE was calibrated to give Table 3's 99.26 % (so asserting that figure
    here would test the calibration against itself; the figure is pinned with the reproduction,
    tests/data/reproduce_quick.json, ahn2023/table3/rear_deflection). What the calibration
    relies on: the measured deflection's accuracy falls as the LVDT noise grows."""
    for calibrated, coarse in zip(table3_accuracy, default_lvdt_accuracy, strict=True):
        assert set(calibrated) == set(TABLE3_SIGNALS)
        assert coarse["rear_deflection"] < calibrated["rear_deflection"] < 100.0


def test_observer_cabin_accuracy_on_table3_setting(table3_accuracy):
    """Acceptance: ≥ 60 % for the cabin vertical acceleration (Table 3: 79.87 %)."""
    for acc in table3_accuracy:
        assert acc["rear_relative_velocity"] >= 90.0  # Table 3: 99.54 %
        assert acc["cabin_vertical_velocity"] >= 60.0  # Table 3: 83.31 %
        assert acc["cabin_vertical_acceleration"] >= 70.0  # Table 3: 79.87 %; acceptance 60 %


def test_band_limited_road_model_beats_eq_37_white_road(default_lvdt_accuracy):
    """At the env's default LVDT noise (0.1 mm) the ISO band in the road model pays."""
    white, band = _accuracy(1.0, "white"), default_lvdt_accuracy
    for w, b in zip(white, band, strict=True):
        assert b["rear_deflection"] >= 90.0 and w["rear_deflection"] >= 90.0
        assert b["cabin_vertical_acceleration"] > w["cabin_vertical_acceleration"] + 5.0
        assert b["cabin_vertical_acceleration"] >= 60.0


def test_force_mode_observer_tracks_the_measured_deflection():
    """Force mode: the env applies eq (31) at the true stroke rate, so the observer's force is
    a guess (module docstring); the measured deflection is still estimated to ≥ 90 %."""
    for acc in _accuracy(1.0, mode="force"):
        assert acc["rear_deflection"] >= 90.0
