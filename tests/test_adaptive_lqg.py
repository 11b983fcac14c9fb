"""Tests of ``baselines.adaptive_lqg`` (Sohn et al. 2004's road-adaptive LQG) against independent
references.

References: Table 2 of Sohn et al. 2004 (BS 6841 W_b), python-control feedback interconnections and
frequency responses, scipy's ``freqz``, a simulated ARMA process with known parameters, ISO 8608
roads of known roughness, and the printed eq (21) (for its right-half-plane zero).

Closed-loop status on Sohn et al. 2004's 30 s run at 60 km/h (report seed 20 000, ρ = 1e-3; RMS over
the physics-rate record; asserted below on classes D/E, the env default): on D/E the passive
damper gives RMS 2.37 m/s², skyhook 1.97, the adaptive LQG 2.13 on today's fixed-grid roads
(on the previous release's roads, where the figures that follow were measured: 1.98 and 2.08,
its frozen class-C design 2.15
on D/E, 1.89 against 1.82 on C/E: adaptation pays) — both controllers beat passive, but skyhook
stays 4–5 % ahead of the adaptive LQG on RMS (on C/E the LQG is level on ISO 2631 a_w: 1.352
against 1.358). On road seeds 0–4 the adaptive LQG does not beat passive on average (2.74
against 2.51; skyhook 2.49) (compression end-stops: Table 3's CVD is weak in compression; see
the module docstring of ``baselines.adaptive_lqg``). On E/F every controller reaches the
±0.09 m end-stops and neither beats passive (5.29 / 8.48 / 12.0 today).
"""

from __future__ import annotations

import math

import control
import gymnasium as gym
import numpy as np
import pytest
import scipy.signal
from conftest import sohn2004_run_env

import baselines
import suspension_env  # noqa: F401 - registers the envs
from baselines import adaptive_lqg as alqg
from baselines import road_estimation
from suspension_env.plants import macpherson
from suspension_env.roads.iso8608 import ROAD_CLASSES, iso8608

DT = 0.01  # s, the env's control_dt
SPEED = 60.0 / 3.6  # m/s, Sohn et al. 2004 Sect. 5


@pytest.fixture(scope="module")
def lin() -> control.StateSpace:
    return macpherson.linear_model()


# ----------------------------------------------------------------------------- BS 6841
def test_bs6841_filter_follows_table2_within_1_5_db() -> None:
    f = np.array([0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 8.0, 12.0, 16.0])
    mag = np.abs(alqg.bs6841_filter()(2j * np.pi * f))
    err_db = 20 * np.log10(mag / alqg.bs6841_wb_magnitude(f))
    assert np.all(np.abs(err_db) < 1.5), err_db
    # Table 2 itself: 0.4 at 1 Hz, f/5 at 3 Hz, 1 at 10 Hz, 16/f at 32 Hz
    np.testing.assert_allclose(alqg.bs6841_wb_magnitude([1.0, 3.0, 10.0, 32.0]),
                               [0.4, 0.6, 1.0, 0.5])


# ----------------------------------------------------------------------------- eq (21)–(22)
def _grs_by_feedback(lin: control.StateSpace) -> control.StateSpace:
    """Road → acceleration with u = −c_p · strut_vel, by python-control's feedback()."""
    i_vel = lin.output_labels.index("strut_vel")
    k = np.zeros((2, 4))
    k[0, i_vel] = road_estimation.PASSIVE_DAMPING_N_S_M  # u = r_u − c_p · strut_vel
    gain = control.ss(np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((2, 0)), k)
    closed = control.feedback(lin, gain, sign=-1)
    return closed[lin.output_labels.index("acc"), 1]


def test_grs_matches_python_control_feedback(lin: control.StateSpace) -> None:
    ours = road_estimation.road_rate_transfer(lin)
    ref = _grs_by_feedback(lin)
    w = 2 * np.pi * np.array([0.3, 1.0, 3.0, 10.0, 30.0])
    np.testing.assert_allclose(ours(1j * w).ravel(), ref(1j * w).ravel(), rtol=1e-8)
    # the kinematic double zero at s = 0: z̈_s = s² z_r at low frequency
    np.testing.assert_allclose(abs(ours(1j * 1e-3)) / 1e-6, 1.0, rtol=1e-2)


def test_printed_eq21_has_a_right_half_plane_zero() -> None:
    """The paper's inverse (22) of the printed (21) would be unstable: a misprint, documented."""
    zeros = np.roots(macpherson.PUBLISHED_G_RS_NUM)
    assert np.any(zeros.real > 0)


def test_road_inverse_recovers_band_limited_road(lin: control.StateSpace) -> None:
    """inverse(z) · G_rs(jω) = HP(jω) · LP(jω) · e^{-jω dt/2} up to 3 Hz (the ZOH of a filter fed
    with samples delays by half a sample; eq (22)'s road is read at f0 = n0 V = 1.67 Hz)."""
    inv = road_estimation.road_inverse_filter(lin, DT)
    assert np.all(np.abs(inv.poles()) < 1.0)
    grs = _grs_by_feedback(lin)
    wh = 2 * math.pi * road_estimation.ROAD_HIGHPASS_HZ
    wl = 2 * math.pi * road_estimation.ROAD_LOWPASS_HZ
    for f in (0.5, 1.0, 1.67, 3.0):
        s = 2j * math.pi * f
        target = s**2 / (s + wh) ** 2 * wl / (s + wl) * np.exp(-s * DT / 2)
        got = inv(np.exp(s * DT))[0, 0] * grs(s)
        assert abs(got / target - 1.0) < 0.06, (f, got, target)


def test_road_inverse_removes_the_force_path(lin: control.StateSpace) -> None:
    """A force beyond the passive loop (input v) must not appear in the road estimate."""
    inv = road_estimation.road_inverse_filter(lin, DT)
    A_p, B1, _, C_p, D, _ = road_estimation.passive_loop(lin)
    w_force = control.ss(A_p, B1[:, None], C_p[None], [[D[0]]])  # W'(s), independent
    for f in (1.0, 3.0):
        s = 2j * math.pi * f
        resp = inv(np.exp(s * DT))
        leak = resp[0, 0] * w_force(s) + resp[0, 1]
        assert abs(leak) < 0.1 * abs(resp[0, 1]), (f, leak)


# ----------------------------------------------------------------------------- ELS
def test_els_identifies_a_known_arma_model() -> None:
    """Eqs (18)–(24) with λ = 1 on z(t) = −a1 z(t−1) − a2 z(t−2) + ε(t) + b1 ε(t−1) + b2 ε(t−2)."""
    theta_true = np.array([-1.5, 0.7, 0.5, 0.2])
    rng = np.random.default_rng(0)
    eps = rng.standard_normal(6000)
    z = scipy.signal.lfilter([1.0, *theta_true[2:]], [1.0, *theta_true[:2]], eps)
    els = road_estimation.ExtendedLeastSquares(2, forgetting=1.0)
    for value in z:
        theta, _ = els.update(np.array([value, value]))
    np.testing.assert_allclose(theta[0], theta_true, atol=0.05)
    np.testing.assert_array_equal(theta[0], theta[1])
    assert els.sigma2[0] == 0.0  # λ = 1: σ̂² of a short window is exactly 0


def test_els_forgetting_tracks_a_parameter_change() -> None:
    """λ = 0.9 (the paper's) follows a jump of the AR coefficient within ~100 samples."""
    rng = np.random.default_rng(1)
    eps = rng.standard_normal(1200)
    z = np.concatenate([scipy.signal.lfilter([1.0], [1.0, -0.9], eps[:600]),
                        scipy.signal.lfilter([1.0], [1.0, 0.5], eps[600:])])
    els = road_estimation.ExtendedLeastSquares(1)
    a1 = []
    for value in z:
        theta, _ = els.update(np.array([value]))
        a1.append(theta[0, 0])
    a1 = np.array(a1)
    assert np.median(a1[300:600]) == pytest.approx(-0.9, abs=0.25)
    assert np.median(a1[800:]) == pytest.approx(0.5, abs=0.25)


def test_els_validates_and_resets() -> None:
    with pytest.raises(ValueError, match="forgetting"):
        road_estimation.ExtendedLeastSquares(1, forgetting=0.0)
    with pytest.raises(ValueError, match="p0"):
        road_estimation.ExtendedLeastSquares(1, p0=-1.0)
    els = road_estimation.ExtendedLeastSquares(2)
    for v in (0.1, -0.2, 0.3, 0.05):
        els.update(np.array([v, 2 * v]))
    els.reset(np.array([True, False]))
    assert np.all(els.theta[0] == 0) and np.any(els.theta[1] != 0)
    np.testing.assert_array_equal(els.P[0], np.eye(4) * road_estimation.ELS_P0)


def test_arma_psd_matches_scipy_freqz() -> None:
    theta = np.array([[-1.2, 0.5, 0.3, -0.1]])
    f = 3.0
    _, h = scipy.signal.freqz([1.0, 0.3, -0.1], [1.0, -1.2, 0.5], worN=[2 * np.pi * f * DT])
    expected = 2 * 0.7 * DT * abs(h[0]) ** 2
    psd = road_estimation.arma_psd(theta, np.array([0.7]), f, DT)[0]
    assert psd == pytest.approx(expected, rel=1e-12)


def test_roughness_of_iso_roads_orders_classes() -> None:
    """ELS (λ = 0.9) on ISO 8608 roads of known G_d(n0): one class apart ≈ a factor 4."""
    rng = np.random.default_rng(2)
    t = np.arange(0.0, 20.0, DT)
    estimates = {}
    for cls in ("E", "F"):
        dx = 0.05
        z = iso8608(cls, SPEED * t[-1] + 1.0, dx, rng)
        road = np.interp(SPEED * t, dx * np.arange(z.size), z)
        els = road_estimation.ExtendedLeastSquares(1)
        g = []
        for value in road:
            theta, _ = els.update(np.array([value]))
            g.append(road_estimation.arma_roughness(theta, els.sigma2, SPEED, DT, 1.0)[0])
        g = np.asarray(g[100:])
        g = g[np.isfinite(g) & (g > 0)]
        estimates[cls] = math.exp(np.mean(np.log(g)))
    # One class apart is a factor 4 in G_d(n0) (measured 3.6); ±25 % keeps the ratios of no
    # class step (1) and of two (16) far outside.
    ratio = estimates["F"] / estimates["E"]
    assert 3.0 < ratio < 5.0, estimates
    # Absolute level: biased low by the short (λ = 0.9) memory (measured 0.35 and 0.31 of the
    # class mean), inside the limits of the next smoother class: 1/8 to 1/2 of the true mean.
    for cls, g in estimates.items():
        assert 0.125 < g / ROAD_CLASSES[cls].mean_m3 < 0.5, estimates


# ----------------------------------------------------------------------------- design
@pytest.mark.parametrize("cls", ["B", "E"])
def test_design_is_stable_and_beats_passive_in_the_design_model(lin, cls) -> None:
    gd = ROAD_CLASSES[cls].mean_m3
    d = alqg.design_lqg(lin, DT, gd, SPEED, travel_m=0.09)
    assert np.all(np.abs(d.closed_loop_poles) < 1.0)
    assert np.all(np.abs(np.linalg.eigvals(d.A - np.outer(d.A @ d.M, d.C))) < 1.0)
    # the passive loop is v = 0 (K = 0); the LQG lowers its cost, here measured by a Lyapunov
    # equation of the design model (independent of dlqr)
    m = alqg._augmented(lin, gd, SPEED)
    n = m["A"].shape[0]
    _, _, Qd = alqg.discretize_shaping_filter(
        control.ss(m["A"], m["G"][:, None], np.eye(n), np.zeros((n, 1))), DT)

    def cost(K: np.ndarray) -> float:
        Acl = d.A - np.outer(d.B, K)
        X = control.dlyap(Acl, Qd)
        cz = m["c_z"] - m["d_z"] * K
        cs = m["c_s"] / 0.09
        rv = alqg.RHO_M_S2_PER_N * K
        return float(cz @ X @ cz + d.stroke_weight * cs @ X @ cs + rv @ X @ rv)

    assert cost(d.K) < cost(np.zeros(n))
    if d.stroke_weight > 0:  # the roughness-dependent stroke bound is met
        assert d.rms_stroke_m <= 0.09 / alqg.STROKE_SIGMAS + 1e-12


def test_stroke_weight_grows_with_roughness(lin) -> None:
    weights = [alqg.design_lqg(lin, DT, ROAD_CLASSES[c].mean_m3, SPEED,
                               travel_m=0.09).stroke_weight for c in ("A", "D", "F")]
    assert weights[0] <= weights[1] <= weights[2] and weights[2] > 0


# ----------------------------------------------------------------------------- controller
def _env(**kw):
    base = {"action_mode": "force", "duration_s": 6.0, "max_episode_steps": 600}
    return gym.make("suspension/Macpherson-v0", **{**base, **kw})


def test_controller_rejects_wrong_env_and_arguments() -> None:
    with pytest.raises(ValueError, match="action_mode"):
        alqg.AdaptiveLQG(gym.make("suspension/Macpherson-v0"))
    with pytest.raises(ValueError, match="observation='state'"):
        alqg.AdaptiveLQG(_env(observation="state"))
    with pytest.raises(ValueError, match="does not apply to suspension/TractorCabin-v0"):
        alqg.AdaptiveLQG(gym.make("suspension/TractorCabin-v0", action_mode="force"))
    assert "adaptive_lqg" in baselines.available("suspension/Macpherson-v0")
    assert "adaptive_lqg" not in baselines.available("suspension/Macpherson-v0", "state")
    with pytest.raises(TypeError):
        alqg.AdaptiveLQG(_env(), gain=3.0)  # type: ignore[call-arg]
    with pytest.raises(ValueError, match="rho"):
        alqg.AdaptiveLQG(_env(), rho=-1.0)


def test_controller_runs_and_sees_the_rougher_surface() -> None:
    """6 s paved → unpaved → paved (2 s each) on classes E → F (set explicitly: the env's
    default is D/E): finite actions, Ĝ_d higher on the unpaved part, and a batch of two equal
    rows equals the single row."""
    env = _env(paved_unpaved_classes=("E", "F"))
    ctrl = alqg.AdaptiveLQG(env)
    twin = alqg.AdaptiveLQG(env)
    obs, _ = env.reset(seed=3, options={"road": "paved_unpaved", "speed_kmh": 60.0})
    log_gd, start = [], True
    for _ in range(600):
        action, _ = ctrl.predict(obs, episode_start=start)
        pair, _ = twin.predict(np.stack([obs, obs]), episode_start=np.array([start, start]))
        np.testing.assert_array_equal(pair[0], action)
        np.testing.assert_array_equal(pair[1], action)
        start = False
        assert action.shape == (1,) and np.all(np.isfinite(action))
        assert np.all(np.abs(action) <= 1.0)
        obs, _, _, truncated, info = env.step(action)
        log_gd.append(math.log(ctrl.roughness_estimate_m3[0]))
    assert truncated and "metrics" in info
    log_gd = np.asarray(log_gd)
    paved, unpaved = log_gd[100:200].mean(), log_gd[300:400].mean()
    # measured 1.7 (seed 3) against the true factor 4 (E → F): the end-stops and the CVD make
    # the plant leave the linear model the inversion (22) assumes
    assert unpaved > paved + math.log(1.5), (math.exp(paved), math.exp(unpaved))


# ----------------------------------------------------------------------------- Sohn et al. 2004's
# run
@pytest.fixture(scope="module")
def run_de(sohn2004_reference_de) -> dict[str, float]:
    """RMS body acceleration (m/s²) over Sohn et al. 2004's 30 s run on classes D/E (report seed);
    the passive record is the session's (conftest.py), shared with test_reproduce."""
    from baselines import reproduce
    from baselines.classic import conventional_skyhook
    from suspension_env import metrics
    from suspension_env.rollout import rollout

    def acc(policy) -> np.ndarray:
        run = rollout(sohn2004_run_env(("D", "E")), make_policy=policy, seed=reproduce.REPORT_SEED,
                      record=("acc_substeps",))
        return run.records["acc_substeps"].reshape(-1)

    return {"passive": metrics.rms(sohn2004_reference_de["acc"]),
            "skyhook": metrics.rms(acc(conventional_skyhook)),
            "adaptive_lqg": metrics.rms(acc(alqg.AdaptiveLQG))}


def test_skyhook_and_adaptive_lqg_beat_passive_on_the_run(run_de) -> None:
    assert run_de["passive"] > run_de["skyhook"]
    assert run_de["passive"] > run_de["adaptive_lqg"]


@pytest.mark.xfail(strict=True, reason="the clipped linear law trails skyhook on the CVD by "
                   "4–6 % even without end-stops and with the true state: adaptive 2.13 vs "
                   "skyhook 1.97 m/s² on D/E (adaptive_lqg module docstring)")
def test_adaptive_lqg_beats_skyhook_on_the_run(run_de) -> None:
    assert run_de["skyhook"] > run_de["adaptive_lqg"]


@pytest.mark.parametrize("road", ["A", "B", "C"])
def test_adaptive_lqg_beats_skyhook_on_iso_roads_within_travel(road) -> None:
    """Sohn et al. 2004's claim where the env's strut stays inside its travel (ISO A–C, 60 km/h, 10
    s): the BS 6841-weighted LQG beats the conventional skyhook on ISO 2631 a_w (measured on seed 3
    over the physics-rate record: 7.2 / 4.6 / 1.2 % on A / B / C; RMS within −5…+3 %)."""
    from baselines.classic import conventional_skyhook

    a_w = {}
    for name, policy in (("skyhook", conventional_skyhook), ("adaptive_lqg", alqg.AdaptiveLQG)):
        env = gym.make("suspension/Macpherson-v0", road=road, speed_kmh=60.0, action_mode="force")
        obs, _ = env.reset(seed=3)
        controller = policy(env)
        for _ in range(env.unwrapped.core.horizon):
            obs, _, _, _, info = env.step(controller.predict(obs)[0])
        assert info["metrics"]["endstop_contacts"] == 0
        a_w[name] = info["metrics"]["a_w"]
    assert a_w["adaptive_lqg"] < a_w["skyhook"], a_w
