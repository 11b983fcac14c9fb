"""The end-stop guard (baselines.guard): silent inside the margin, the device's strongest
opposing force beyond it (checked against the env's own action maps and constructed
observations), fewer contacts on a road that puts the unguarded law on the stops, single env =
vector env, and the tuning rule."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
import scipy.optimize

import baselines
import suspension_env  # noqa: F401 - registers the environments
from baselines import guard_tuning
from baselines.classic import Skyhook
from baselines.guard import GUARDED, TUNED_BY_SHIFT, GuardedPolicy, GuardSetting, guarded
from baselines.lq_controllers import LQSOFq2
from baselines.lqg_tractor import TractorLQG
from suspension_env.evaluation import evaluate
from suspension_env.plants import macpherson
from suspension_env.rollout import rollout

TRACTOR = "suspension/TractorCabin-v0"
MACPHERSON = "suspension/Macpherson-v0"
QC = "suspension/QuarterCar-v0"
QCSA = "suspension/QuarterCarSemiActive-v0"
LIGHT = {"horizon_s": 0.02, "margin": 0.9}


def _env(env_id, **kwargs):
    return gym.make(env_id, **kwargs)


def test_leaderboard_offers_the_guarded_variants():
    from agents.leaderboard import baseline_entries

    expected = {
        TRACTOR: {"skyhook+guard (state)", "lqg+guard"},
        MACPHERSON: {"skyhook+guard", "adaptive_lqg+guard"},
        QCSA: {"skyhook+guard"}, "suspension/FullCarSemiActive-v0": {"skyhook+guard"},
        QC: {"LQSOFq2+guard"}, "suspension/FullCar-v0": {"LQRf3+guard (state)"},
        "suspension/QuarterCarPreview-v0": {"preview_lqr+guard (state)"},
        "suspension/FullCarPreview-v0": {"LQRf3+guard (state)", "preview_lqr+guard (state)"}}
    for env_id, names in expected.items():
        offered = {e.name for e in baseline_entries(env_id, names=list(GUARDED))}
        rough = {n.replace("+guard", "+guard-rough") for n in names}
        assert offered == names | rough, env_id
    with pytest.raises(ValueError, match="tuned_on"):
        guarded(Skyhook, "rain")


@pytest.mark.parametrize(("env_id", "name", "kwargs"), [
    (QCSA, "skyhook", {}), (TRACTOR, "lqg", {}),
    (MACPHERSON, "adaptive_lqg", {"action_mode": "force"}),
    (MACPHERSON, "skyhook", {"action_mode": "force"})])
def test_inactive_inside_the_margin_gives_the_controllers_actions(env_id, name, kwargs):
    """On a class A road the predicted stroke stays far inside the travel: every action is the
    wrapped controller's own, bit for bit (the observer-fed variants included)."""
    speed = {MACPHERSON: 60.0, TRACTOR: 5.0}.get(env_id, 30.0)
    env = _env(env_id, road="A", speed_kmh=speed, duration_s=1.0, **kwargs)
    guarded = baselines.make(f"{name}+guard", env, **LIGHT)
    plain = baselines.make(name, env)
    obs, _ = env.reset(seed=3)
    start, done = True, False
    while not done:
        a, _ = guarded.predict(obs, episode_start=start)
        b, _ = plain.predict(obs, episode_start=start)
        np.testing.assert_array_equal(a, b)
        obs, _, terminated, truncated, _ = env.step(a)
        start, done = False, terminated or truncated
    assert guarded.guard_steps.sum() == 0
    env.close()


def _observation(spec, **values):
    """An observation of ``spec`` with the named entries set and every other entry 0."""
    obs = np.zeros(len(spec.observation_names))
    for name, value in values.items():
        obs[spec.observation_names.index(name)] = value
    return obs


def _guarded_of(inner, env, **kwargs):
    return baselines.make(f"{inner.name}+guard", env, **LIGHT, **kwargs)


@pytest.mark.parametrize("mode", ["damping", "force"])
def test_outward_beyond_the_margin_commands_the_hardest_damper(mode):
    env = _env(QCSA, action_mode=mode)
    spec = env.unwrapped.controller_spec
    travel = spec.travel_limit_m
    g = _guarded_of(Skyhook, env)
    # stroke + rate × 20 ms = 0.0955 m > 0.9 × 0.1 m, moving outward (extension)
    obs = _observation(spec, stroke_m=0.0935, stroke_rate_m_s=0.1)
    action, _ = g.predict(obs, episode_start=True)
    m = spec.action_map
    hardest = (m.two_state_action(True, 0.1) if mode == "damping"
               else m.force_action(-m.force_scale_n))
    assert action[0] == pytest.approx(float(np.clip(hardest, -1, 1)))
    assert (action[0] == 1.0) if mode == "damping" else (action[0] == -1.0)
    assert g.guard_steps.sum() == 1
    # the same prediction in compression: the opposite force in force mode
    obs = _observation(spec, stroke_m=-0.0935, stroke_rate_m_s=-0.1)
    action, _ = g.predict(obs, episode_start=True)
    assert action[0] == 1.0
    # moving inward beyond the margin, or outward inside it: the controller's own action
    plain = Skyhook(env)
    for stroke, rate in ((0.099, -0.01), (0.5 * 0.9 * travel, 0.1)):
        obs = _observation(spec, stroke_m=stroke, stroke_rate_m_s=rate)
        np.testing.assert_array_equal(g.predict(obs, episode_start=True)[0],
                                      plain.predict(obs, episode_start=True)[0])
    env.close()


def test_active_car_gets_the_stiff_spring_damper_within_the_force_limit():
    env = _env(QC)
    spec = env.unwrapped.controller_spec
    g = _guarded_of(LQSOFq2, env)
    f_max, travel = spec.action_map.force_scale_n, spec.travel_limit_m
    for stroke, rate in ((0.09, 0.2), (-0.092, -0.1), (0.095, 2.0)):
        obs = _observation(spec, stroke_m=stroke, stroke_rate_m_s=rate)
        action, _ = g.predict(obs, episode_start=True)
        predicted = stroke + 0.02 * rate
        force = float(np.clip(-f_max * predicted / travel, -f_max, f_max))
        assert action[0] == pytest.approx(force / 3000.0, rel=1e-6)  # 3 kN actuator
        assert -math.copysign(1.0, rate) * action[0] >= 0.9 - 1e-6  # ≥ margin × f_max, opposing
    env.close()


def test_tractor_lqg_guard_reads_the_lvdt_and_commands_c_max():
    env = _env(TRACTOR)
    spec = env.unwrapped.controller_spec
    g = _guarded_of(TractorLQG, env)
    obs = _observation(spec, rear_deflection_m=-0.046, rear_deflection_rate_m_s=-0.1)
    action, _ = g.predict(obs, episode_start=True)
    assert action[0] == pytest.approx(float(spec.action_map.action_for_setting(spec.damper.c_max)))
    # the LQG's observer predicts with the force of the action sent, c_max at its rate estimate
    lqg = g.inner
    np.testing.assert_allclose(lqg._u_prev, -spec.damper.c_max * lqg._v_hat, rtol=1e-12)
    np.testing.assert_allclose(lqg._c_pre, spec.damper.c_max, rtol=1e-12)
    env.close()


def test_defaults_are_the_tuned_settings_of_every_variant():
    for env_id, variants in guard_tuning.VARIANTS.items():
        for variant in variants:
            cls = GUARDED[variant]
            assert cls.applies_to(env_id) or cls.applies_to(env_id, "state")
            setting = TUNED_BY_SHIFT[cls.tuned_on][(cls.inner_type.name, env_id)]
            env = _env(env_id, **guard_tuning.configuration(env_id, cls), duration_s=0.05)
            assert baselines.make(variant, env).setting == setting
            env.close()


def test_macpherson_state_guard_uses_the_strut_geometry_and_the_hard_curve():
    """The strut extension the env's end-stop sees (nonlinear geometry): rebound 0.085 m at
    extension rate 0.2 m/s predicts 0.089 m > 0.9 × 0.09 m: hardness 1 (the hard curve)."""
    env = _env(MACPHERSON, observation="state")
    spec = env.unwrapped.controller_spec
    p = spec.params
    theta = scipy.optimize.brentq(lambda t: macpherson.strut_extension(p, t) - 0.085, -0.5, 0.0)
    theta_dot = -0.2 / float(macpherson.strut_lever_arm(p, theta))
    obs = _observation(spec, theta=theta, theta_dot=theta_dot)
    assert float(macpherson.strut_velocity(p, theta, theta_dot)) == pytest.approx(0.2)
    g = _guarded_of(Skyhook, env)
    action, _ = g.predict(obs, episode_start=True)
    assert action[0] == pytest.approx(float(spec.action_map.action_for_setting(1.0)))
    env.close()


def test_guard_removes_the_contacts_of_a_rough_road():
    """Skyhook on the tractor's class E at 10 km/h hits the mount's stops; guarded, fewer."""
    kwargs = {"road": "E", "speed_kmh": 10.0, "duration_s": 4.0, "observation": "state"}
    contacts = {}
    for name in ("skyhook", "skyhook+guard"):
        run = rollout(TRACTOR, make_policy=lambda env, n=name: baselines.make(n, env),
                      num_envs=2, env_kwargs=kwargs, seed=[0, 1])
        contacts[name] = run.info["metrics"]["endstop_contacts"].sum()
    assert contacts["skyhook"] >= 3
    assert contacts["skyhook+guard"] < contacts["skyhook"]


@pytest.mark.parametrize(("key", "value"), [
    ("horizon_s", 0.0), ("horizon_s", -0.01), ("horizon_s", 0.5), ("horizon_s", math.nan),
    ("horizon_s", "fast"), ("horizon_s", True), ("horizon_s", []), ("margin", 0.0),
    ("margin", 1.2), ("margin", math.inf), ("margin", [[0.9]])])
def test_bad_horizon_or_margin_is_rejected_naming_the_parameter(key, value):
    env = _env(QCSA)
    with pytest.raises(ValueError, match=rf"{key} must be .* in \("):
        baselines.make("skyhook+guard", env, **{key: value})
    with pytest.raises(ValueError, match=key):
        GuardSetting(**{**LIGHT, key: value})
    with pytest.raises(TypeError, match="unknown keyword"):
        baselines.make("skyhook+guard", env, horizon=0.02)
    env.close()


def test_one_value_per_row_must_match_the_batch():
    envs = gym.make_vec(QCSA, num_envs=3, vectorization_mode="vector_entry_point")
    g = baselines.make("skyhook+guard", envs, horizon_s=[0.01, 0.02], margin=0.9)
    obs, _ = envs.reset(seed=0)
    with pytest.raises(ValueError, match="horizon_s has 2 values"):
        g.predict(obs, episode_start=np.ones(3, dtype=bool))
    envs.close()


def test_single_and_vector_env_give_the_same_actions():
    """Rows of a vector env and single envs of the same seeds: the same observations (which
    carry the previous action) at every step, while the guard acts."""
    kwargs = {"road": "E", "speed_kmh": 10.0, "duration_s": 3.0, "observation": "state"}
    seeds = [0, 1]
    policies = []

    def build(env):
        policies.append(baselines.make("skyhook+guard", env))
        return policies[-1]

    vec = rollout(TRACTOR, make_policy=build, num_envs=2, env_kwargs=kwargs, seed=seeds,
                  record=("observation",))
    assert policies[0].guard_steps.sum() > 0
    for row, seed in enumerate(seeds):
        single = rollout(TRACTOR, make_policy=build, env_kwargs=kwargs, seed=seed,
                         record=("observation",))
        np.testing.assert_array_equal(vec.records["observation"][:, row],
                                      single.records["observation"])


def test_suite_rollout_scores_as_evaluate():
    """The tuning's batched runner gives evaluate's figures (smoke suite, one grid point)."""
    def make(env, n):
        return baselines.make("skyhook+guard", env, horizon_s=np.full(n, 0.05),
                              margin=np.full(n, 0.6))

    kwargs = guard_tuning.configuration(QCSA, baselines.REGISTRY["skyhook+guard"])
    ours = guard_tuning.suite_rollout(QCSA, "smoke", kwargs, 2, make)
    theirs = evaluate(None, QCSA, "smoke", env_kwargs=kwargs, make_policy=lambda env: (
        baselines.make("skyhook+guard", env, horizon_s=0.05, margin=0.6))).aggregate
    np.testing.assert_array_equal(ours["a_w"], theirs["a_w"])
    np.testing.assert_array_equal(ours["contacts"], theirs["endstop_contacts"])


def test_the_rough_variant_is_tuned_on_the_suite_one_road_class_rougher():
    """``skyhook+guard-rough``: its grid's unguarded row is skyhook on the smoke suite one ISO
    8608 class rougher, its bar the reference's contacts there, and its rows admissible by
    that bar; the nominal variant's rows are on the suite itself."""
    from suspension_env.evaluation import reference_metrics
    from suspension_env.shifts import shifted

    kwargs = guard_tuning.configuration(QCSA, baselines.REGISTRY["skyhook"])
    rough, extra = shifted(QCSA, "smoke", "rougher_road")
    figures = {}
    for variant, suite, env_kwargs in (("skyhook+guard", "smoke", {}),
                                       ("skyhook+guard-rough", rough, extra)):
        rows, _, reference = guard_tuning.tune(QCSA, variant, suite="smoke",
                                               horizons_s=(0.05,), margins=(0.6,))
        alone = evaluate(None, QCSA, suite, env_kwargs={**kwargs, **env_kwargs},
                         make_policy=lambda env: baselines.make("skyhook", env)).aggregate
        assert rows[0].mean_a_w == pytest.approx(alone["a_w"], rel=1e-12)
        assert reference == sum(m["endstop_reference_contacts"]
                                for m in reference_metrics(QCSA, suite, env_kwargs))
        assert all(r.admissible == (r.endstop_contacts <= reference) for r in rows)
        figures[variant] = rows[0].mean_a_w
    assert figures["skyhook+guard-rough"] > figures["skyhook+guard"]


def test_tuning_rule_prefers_admissible_then_comfort_then_the_lighter_guard():
    def row(h, m, a_w, contacts, ok):
        return guard_tuning.TuningRow("x", h, m, a_w, contacts, 0.0, ok)

    rows = [row(None, None, 0.5, 9, False), row(0.01, 0.9, 0.55, 3, False),
            row(0.05, 0.6, 0.70, 0, True), row(0.03, 0.7, 0.62, 1, True),
            row(0.02, 0.8, 0.62, 1, True)]
    assert guard_tuning.choose(rows) == GuardSetting(0.02, 0.8)
    # a_w closer than the leaderboard's precision: the lighter guard (larger margin)
    rows = [row(0.01, 0.7, 0.6201, 0, True), row(0.01, 0.9, 0.6204, 0, True)]
    assert guard_tuning.choose(rows) == GuardSetting(0.01, 0.9)
    rows = [row(0.01, 0.9, 0.55, 3, False), row(0.05, 0.6, 0.70, 2, False)]
    assert guard_tuning.choose(rows) == GuardSetting(0.05, 0.6)
    with pytest.raises(ValueError, match="test"):
        guard_tuning.tune(QCSA, "skyhook+guard", suite="test")


def test_any_predict_policy_runs_with_the_guard_as_the_registered_variant_does():
    """GuardedPolicy around a plain skyhook (any object with SB3's predict) sends what the
    registered skyhook+guard sends, step for step, on a road where the guard acts."""
    kwargs = {"road": "E", "speed_kmh": 10.0, "duration_s": 3.0, "observation": "state"}
    runs = []
    for build in (lambda env: GuardedPolicy(Skyhook(env), env, **LIGHT),
                  lambda env: baselines.make("skyhook+guard", env, **LIGHT)):
        runs.append(rollout(TRACTOR, make_policy=build, num_envs=2, env_kwargs=kwargs,
                            seed=[0, 1], record=("observation",)))
    np.testing.assert_array_equal(runs[0].records["observation"], runs[1].records["observation"])
    assert runs[0].info["metrics"]["endstop_contacts"].sum() == 0
    with pytest.raises(TypeError, match="predict"):
        GuardedPolicy(object(), _env(QCSA))
