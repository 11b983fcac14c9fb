"""Context per episode (``reset(options={"params": ...})``, ``context_in_obs``), the preview cars
and ``preview_lqr`` (issue 23).

Independent references: the env built with ``params=`` for an episode's parameters; the road
height the wheel meets ``d / v`` later (``info["road"]``, the kernel's own interpolation at the
wheel) for the preview; the feedback car's episode on the same seed; SciPy's discrete Riccati
solver for the feedback gain; the continuous LQRq as ``dt → 0``.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import baselines
import suspension_env  # noqa: F401  (registers the envs)
from baselines import lq_design, preview_lqr
from suspension_env import evaluation
from suspension_env.plants.full_car import FullCarParams
from suspension_env.plants.quarter_car import QuarterCarParams

QC, QCP, FCP = ("suspension/QuarterCar-v0", "suspension/QuarterCarPreview-v0",
                "suspension/FullCarPreview-v0")
SCENARIO = {"road": "C", "speed_kmh": 36.0}  # 10 m/s: 0.1 m per control step


def _episode(env, actions, seed=3, options=None):
    obs, _ = env.reset(seed=seed, options={**SCENARIO, **(options or {})})
    trace = [obs]
    for a in actions:
        obs, reward, _, _, info = env.step(a)
        trace.append((obs, reward, info["road"], info["metrics"]))
    return trace


# ------------------------------------------------------------------------------- context
@pytest.mark.parametrize("env_id, params, change", [
    (QC, QuarterCarParams, {"m_q": 520.0, "k_s": 31_000.0}),
    ("suspension/FullCarSemiActive-v0", FullCarParams, {"m_s": 2100.0, "k_s3": 40_000.0}),
])
def test_an_episodes_params_equal_the_env_made_with_them(env_id, params, change):
    actions = np.random.default_rng(0).uniform(-1, 1, (150, gym.make(env_id).action_space.shape[0]))
    set_once = gym.make(env_id, duration_s=1.5)
    made = gym.make(env_id, duration_s=1.5, params=params(**change))
    a = _episode(set_once, actions, options={"params": change})
    b = _episode(made, actions)
    assert set_once.unwrapped.episode_params == made.unwrapped.params
    # A row with its own car multiplies its own matrices (einsum), the made env its shared ones
    # (BLAS): equal to rounding, not bit for bit.
    close = {"rel": 1e-10, "abs": 1e-12}
    np.testing.assert_allclose(a[0], b[0], rtol=1e-6, atol=1e-9)
    for (obs, r, _, m), (obs2, r2, _, m2) in zip(a[1:], b[1:], strict=True):
        np.testing.assert_allclose(obs, obs2, rtol=1e-6, atol=1e-9)  # float32 observations
        assert r == pytest.approx(r2, **close)
        assert m == pytest.approx(m2, **close)
    assert m["a_w"] != pytest.approx(_episode(gym.make(env_id, duration_s=1.5),
                                              actions)[-1][3]["a_w"], rel=1e-3)
    assert set_once.unwrapped.reference_metrics() == pytest.approx(
        made.unwrapped.reference_metrics(), **close)
    # The next episode without the option is the nominal car's again.
    nominal = gym.make(env_id, duration_s=1.5)
    c, d = _episode(set_once, actions[:20]), _episode(nominal, actions[:20])
    assert c[-1][3] == pytest.approx(d[-1][3], **close)


def test_episode_params_are_checked_like_params():
    env = gym.make(QC)
    with pytest.raises(ValueError, match=r"unknown QuarterCarParams fields \['m_s'\]"):
        env.reset(options={"params": {"m_s": 500.0}})
    with pytest.raises(ValueError, match=r"QuarterCarParams\.k_t must be a finite number > 0"):
        env.reset(options={"params": {"k_t": -1.0}})
    with pytest.raises(ValueError, match="mapping of QuarterCarParams field names"):
        env.reset(options={"params": 3})
    with pytest.raises(ValueError, match="substep integration diverge"):
        gym.make("suspension/QuarterCarSemiActive-v0").reset(options={"params": {"m_u": 2.0}})
    with pytest.raises(ValueError, match=r"reset options must be among \['params'"):
        env.reset(options={"param": {}})


def test_vector_env_options_params_per_row_or_broadcast_equal_single_envs():
    rows = [{"m_q": 450.0}, {"k_t": 300_000.0}]
    vec = gym.make_vec(QC, num_envs=2, vectorization_mode="vector_entry_point", duration_s=0.3)
    obs, _ = vec.reset(seed=7, options={"params": rows, **SCENARIO})
    single = [gym.make(QC, duration_s=0.3) for _ in rows]
    first = [env.reset(seed=7 + i, options={"params": p, **SCENARIO})[0]
             for i, (env, p) in enumerate(zip(single, rows, strict=True))]
    np.testing.assert_array_equal(obs, np.stack(first))
    for _ in range(30):
        step = vec.step(np.full((2, 1), 0.3))
        for i, env in enumerate(single):
            s = env.step(np.full(1, 0.3))
            np.testing.assert_array_equal(step[0][i], s[0])
            assert step[1][i] == s[1]
    vec.reset(seed=7, options={"params": {"m_q": 450.0}})  # one mapping: every row
    assert [p.m_q for p in vec.unwrapped.core.ep.params] == [450.0, 450.0]


def test_context_in_obs_extends_the_space_with_the_normalised_context():
    plain = gym.make(QC)
    env = gym.make(QC, context_in_obs=True, speed_kmh=(30.0, 90.0), randomize={"mass": 0.2})
    names = env.unwrapped.observation_names
    assert env.observation_space.shape[0] == plain.observation_space.shape[0] + 8
    assert names[3:11] == ("context_m_q_rel", "context_m_u_rel", "context_k_s_rel",
                           "context_b_s_rel", "context_k_t_rel", "context_speed_rel",
                           "context_road_class_octaves", "context_road_event")
    assert names[-1] == "previous_action_0"
    obs, _ = env.reset(seed=5, options={"road": "D", "speed_kmh": 45.0,
                                        "params": {"k_s": 42_000.0}})
    p, nominal = env.unwrapped.episode_params, QuarterCarParams()
    expected = [p.m_q / nominal.m_q - 1, p.m_u / nominal.m_u - 1, 0.2, 0.0, 0.0,
                45.0 / 60.0 - 1, 1.0, 0.0]
    np.testing.assert_allclose(obs[3:11], expected, rtol=1e-6, atol=1e-7)
    assert abs(obs[3]) <= 0.2 and obs[3] != 0.0  # randomize keeps drawing the others
    obs, _ = env.reset(seed=5, options={"road": "bump", "speed_kmh": 30.0})
    assert obs[9:11].tolist() == [0.0, 1.0]
    step_obs = env.step(np.zeros(1))[0]
    np.testing.assert_array_equal(step_obs[3:11], obs[3:11])  # held over the episode
    with pytest.raises(ValueError, match="context_in_obs must be True or False"):
        gym.make(QC, context_in_obs=1)


# ------------------------------------------------------------------------------- preview
@pytest.mark.parametrize("env_id, delay", [(QCP, 0.0), (QCP, 0.05), (FCP, 0.0), (FCP, 0.03)])
def test_preview_is_the_road_the_wheel_meets_d_over_v_later(env_id, delay):
    env = gym.make(env_id, observation="state", duration_s=1.0, preview_delay_s=delay)
    spec = env.unwrapped.controller_spec
    names = spec.observation_names
    n = spec.n_actuators
    trace = _episode(env, np.zeros((100, n)))
    col = names.index("speed_m_s")
    assert trace[0][col] == pytest.approx(10.0)
    distances = spec.preview_m
    wheels = trace[1][2].size
    preview = np.array([t[0][col + 1: col + 1 + wheels * len(distances)] for t in trace[1:]])
    preview = preview.reshape(len(preview), wheels, len(distances))
    road = np.array([t[2] for t in trace[1:]])  # the road under each wheel, step by step
    lag = round(delay / 0.01)
    for j, d in enumerate(distances):
        ahead = round(d / 0.1) - lag  # steps until the wheel meets the point read now
        got = preview[max(0, -ahead): len(road) - max(ahead, 0), :, j]
        want = road[max(ahead, 0): len(road) + min(ahead, 0)]
        np.testing.assert_allclose(got, want, atol=2e-9)


def test_preview_car_drives_the_feedback_cars_road_and_noise():
    actions = np.random.default_rng(1).uniform(-1, 1, (200, 1))
    a = _episode(gym.make(QCP, duration_s=2.0, preview_noise_m=0.01), actions)
    b = _episode(gym.make(QC, duration_s=2.0), actions)
    np.testing.assert_array_equal(a[0][:3], b[0][:3])
    for (obs, r, road, m), (obs2, r2, road2, m2) in zip(a[1:], b[1:], strict=True):
        np.testing.assert_array_equal(obs[:3], obs2[:3])
        np.testing.assert_array_equal(road, road2)
        assert r == r2 and m == m2


def test_preview_noise_is_seeded_and_scaled():
    def preview(noise, seed):
        env = gym.make(QCP, observation="state", duration_s=0.2, preview_noise_m=noise)
        obs, _ = env.reset(seed=seed, options=SCENARIO)
        return np.array([obs[5:11], *(env.step(np.zeros(1))[0][5:11] for _ in range(20))],
                        dtype=float)
    clean, noisy, again, other = (preview(0.0, 1), preview(0.004, 1), preview(0.004, 1),
                                  preview(0.004, 2))
    np.testing.assert_array_equal(noisy, again)
    assert not np.array_equal(noisy, other)
    assert np.std(noisy - clean) == pytest.approx(0.004, rel=0.25)


def test_preview_arguments_are_validated():
    for kwargs, match in [({"preview_m": ()}, "preview_m must be"),
                          ({"preview_m": (1.0, 0.5)}, "strictly increasing"),
                          ({"preview_m": (0.5, 40.0)}, r"entries must lie in \[0.0, 30.0\]"),
                          ({"preview_noise_m": -0.1}, r"preview_noise_m must lie in \[0.0, 0.1\]"),
                          ({"preview_delay_s": 2.0}, r"preview_delay_s must lie in \[0.0, 1.0\]")]:
        with pytest.raises(ValueError, match=match):
            gym.make(QCP, **kwargs)
    with pytest.raises(TypeError, match="unknown keyword"):
        gym.make(QC, preview_m=(1.0,))


# --------------------------------------------------------------------------- preview_lqr
def test_preview_lqr_feedback_is_the_discrete_lqrq_whatever_the_preview():
    p, dt = QuarterCarParams(), 0.01
    scipy_gain = preview_lqr.discrete_lqrq(p, dt)
    for horizon in (0, 1, 25):
        design = preview_lqr.preview_design(p, dt, horizon)
        np.testing.assert_allclose(design.K_x, scipy_gain, rtol=1e-9)
        assert design.horizon == horizon
    # A longer chain appends gains: the first ones do not depend on the horizon.
    np.testing.assert_allclose(preview_lqr.preview_design(p, dt, 50).K_w[:, :25],
                               preview_lqr.preview_design(p, dt, 25).K_w, rtol=1e-6,
                               atol=1e-6 * np.abs(preview_lqr.preview_design(p, dt, 25).K_w).max())
    # Sampled faster, the discrete LQRq tends to Jeong et al. 2022's continuous LQRq (eq 7).
    continuous = lq_design.lqr_quarter(p).gain
    gaps = [np.abs(preview_lqr.discrete_lqrq(p, h) - continuous).max() / np.abs(continuous).max()
            for h in (1e-3, 1e-4)]
    assert gaps[1] < 0.2 * gaps[0] and gaps[1] < 0.05


def test_preview_lqr_applies_to_the_preview_cars_on_the_state_only():
    assert "preview_lqr" in baselines.available(QCP, "state")
    assert "preview_lqr" in baselines.available(FCP, "state")
    assert "preview_lqr" not in baselines.available(QCP, "sensors")
    assert "preview_lqr" not in baselines.available(QC, "state")


def test_preview_lqr_beats_lqrq_on_the_same_roads_of_the_test_suite():
    def score(env_id, name):
        result = evaluation.evaluate(None, env_id, "test", env_kwargs={"observation": "state"},
                                     make_policy=lambda env: baselines.make(name, env))
        return result.aggregate
    lqrq, preview = score(QC, "LQRq"), score(QCP, "preview_lqr")
    assert preview["endstop_contacts"] == 0 == lqrq["endstop_contacts"]
    assert preview["a_w"] <= 0.8 * lqrq["a_w"]
    # LQRq drives the preview car exactly as the feedback car: the same roads.
    assert score(QCP, "LQRq") == lqrq
