"""Classic reference controllers against closed forms, hand-made states and the env's physics."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import suspension_env  # noqa: F401 - registers the environments
from baselines import classic, tuning
from baselines.classic import (
    AccelerationDrivenDamper,
    ConstantDamper,
    Groundhook,
    Hybrid,
    Passive,
    Skyhook,
    SkyhookOnOff,
)
from suspension_env.devices import CVD, PASSENGER_CAR_C_MAX, PASSENGER_CAR_C_MIN
from suspension_env.plants import full_car

QC = "suspension/QuarterCarSemiActive-v0"
SHORT = {"duration_s": 2.0}  # 200 control steps


def _vec(env_id, n, **kwargs):
    return gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kwargs)


def _rollout(envs, controller, seeds, options=None):
    """Run one episode per row; returns the last info and per-step (force, stroke rate,
    passivity violation) arrays."""
    obs, _ = envs.reset(seed=list(seeds), options=options)
    start = np.ones(len(seeds), dtype=bool)
    forces, rates, violations = [], [], []
    while True:
        action, _ = controller.predict(obs, episode_start=start)
        start[:] = False
        obs, _, _, truncated, info = envs.step(action)
        forces.append(info["force"])
        rates.append(info["stroke_rate"])
        violations.append(info["infeasible_command"])
        if truncated.all():
            return info, np.array(forces), np.array(rates), np.array(violations)


def _coefficient_of(action, c_min=PASSENGER_CAR_C_MIN, c_max=PASSENGER_CAR_C_MAX):
    """The env's documented damping map ``c = c_min (c_max / c_min)^((a + 1) / 2)``."""
    return c_min * (c_max / c_min) ** ((np.asarray(action, dtype=float) + 1.0) / 2.0)


def _quarter_car_states(rng, n=400):
    """Random quarter-car states ``[z_s, z_u, ż_s, ż_u]`` with the previous action appended."""
    x = np.column_stack([rng.normal(0, 0.02, n), rng.normal(0, 0.01, n),
                         rng.normal(0, 0.3, n), rng.normal(0, 0.6, n), np.zeros(n)])
    return x.astype(np.float32).astype(float)


# ------------------------------------------------------------------------ constant damper
def test_constant_damper_is_the_env_at_that_coefficient():
    kwargs = {"duration_s": 1.0}
    a = gym.make(QC, **kwargs)
    b = gym.make(QC, **kwargs)
    ctrl = ConstantDamper(a, coefficient=2000.0)
    obs_a, _ = a.reset(seed=3)
    obs_b, _ = b.reset(seed=3)
    # predict() returns float32 actions (SB3's convention, baselines/base.py): the same action.
    fixed = b.unwrapped.action_for_coefficient(np.array([2000.0])).astype(np.float32)
    for _ in range(100):
        action, _ = ctrl.predict(obs_a)
        obs_a, r_a, _, trunc_a, info_a = a.step(action)
        obs_b, r_b, _, trunc_b, info_b = b.step(fixed)
        np.testing.assert_array_equal(obs_a, obs_b)
        assert r_a == r_b and trunc_a == trunc_b
        np.testing.assert_array_equal(info_a["force"], info_b["force"])
    assert info_a["metrics"] == info_b["metrics"]
    # The coefficient applied is 2000 N·s/m: f = −c v at the observation instant.
    np.testing.assert_allclose(info_a["force"], -2000.0 * info_a["stroke_rate"], rtol=1e-6)


def test_constant_cvd_hardness_is_the_env_at_that_hardness():
    env = gym.make("suspension/Macpherson-v0", duration_s=0.1)
    ctrl = ConstantDamper(env, hardness=0.25)
    obs, _ = env.reset(seed=0)
    action, _ = ctrl.predict(obs)
    np.testing.assert_allclose(action, [2 * 0.25 - 1])  # h = (a + 1) / 2, env docstring
    with pytest.raises(ValueError, match="hardness"):
        ConstantDamper(env, coefficient=2000.0)
    with pytest.raises(ValueError, match="coefficient must lie"):
        ConstantDamper(gym.make(QC), coefficient=100.0)


def test_tuned_constant_is_reproducible_and_its_bookkeeping_right():
    kwargs = {"duration_s": 1.0}
    first = ConstantDamper.tune(QC, seeds=(0, 1, 2), **kwargs)
    tuning._TUNING_CACHE.clear()
    second = ConstantDamper.tune(QC, seeds=(0, 1, 2), **kwargs)
    assert first == second and first is not second
    # The rule: lowest mean a_w among the settings without end-stop contacts.
    clean = [i for i, n in enumerate(first.endstop_contacts) if n == 0]
    assert clean and first.best == first.grid[min(clean, key=lambda i: first.mean_a_w[i])]
    assert first.grid[0] == pytest.approx(PASSENGER_CAR_C_MIN)
    assert first.grid[-1] == pytest.approx(PASSENGER_CAR_C_MAX)
    # The batched search scored each grid point as a single env does on each seed.
    i = len(first.grid) // 2
    env = gym.make(QC, **kwargs)
    scores = []
    for seed in (0, 1, 2):
        env.reset(seed=seed)
        action = env.unwrapped.action_for_coefficient(np.array([first.grid[i]]))
        while True:
            *_, truncated, info = env.step(action)
            if truncated:
                scores.append(info["metrics"]["a_w"])
                break
    assert first.mean_a_w[i] == pytest.approx(np.mean(scores), rel=1e-12)
    # The constructor without a setting uses the tuned one (cached per configuration).
    ctrl = ConstantDamper(gym.make(QC, **kwargs), seeds=(0, 1, 2))
    assert ctrl.setting == first.best
    with pytest.raises(ValueError, match="training seeds"):
        ConstantDamper.tune(QC, seeds=(10_000,), **kwargs)


# -------------------------------------------------------------------- hand-made states
def test_skyhook_on_off_switches_on_the_sign_of_vs_times_vrel():
    rng = np.random.default_rng(1)
    obs = _quarter_car_states(rng)
    v_s, v_rel = obs[:, 2], obs[:, 2] - obs[:, 3]  # Jeong et al. 2022 eq (24): ż_s − ż_u
    on = v_s * v_rel > 0
    assert 50 < on.sum() < 350
    ctrl = SkyhookOnOff(gym.make(QC, observation="state"))
    action, _ = ctrl.predict(obs)
    np.testing.assert_array_equal(action[:, 0], np.where(on, 1.0, -1.0))
    c = _coefficient_of(action[:, 0])
    np.testing.assert_allclose(c, np.where(on, PASSENGER_CAR_C_MAX, PASSENGER_CAR_C_MIN))
    # Force mode: the force of that coefficient, f = −c v_rel (3000 N per unit action).
    ctrl = SkyhookOnOff(gym.make(QC, observation="state", action_mode="force"))
    action, _ = ctrl.predict(obs)
    expected = -np.where(on, PASSENGER_CAR_C_MAX, PASSENGER_CAR_C_MIN) * v_rel / 3000.0
    np.testing.assert_allclose(action[:, 0], np.clip(expected, -1, 1), rtol=1e-6, atol=1e-7)


def test_full_car_skyhook_on_off_uses_each_corner_velocity():
    rng = np.random.default_rng(2)
    n = 300
    x = rng.normal(0, 0.2, (n, 14))
    obs = np.hstack([x, np.zeros((n, 4))])
    # Corner body velocity ż_si = ż_ui + (ż_si − ż_ui): Jeong et al. 2022 eq (38) stroke rates.
    v_rel = x @ full_car.stroke_rate_matrix().T
    v_s = v_rel + x[:, 10:14]
    ctrl = SkyhookOnOff(gym.make("suspension/FullCarSemiActive-v0", observation="state"))
    action, _ = ctrl.predict(obs)
    np.testing.assert_array_equal(action, np.where(v_s * v_rel > 0, 1.0, -1.0))


def test_continuous_skyhook_force_is_minus_c_sky_vs_where_feasible():
    rng = np.random.default_rng(3)
    obs = _quarter_car_states(rng)
    v_s, v_rel = obs[:, 2], obs[:, 2] - obs[:, 3]
    c_sky = 2500.0
    ctrl = Skyhook(gym.make(QC, observation="state"), c_sky=c_sky)
    action, _ = ctrl.predict(obs)
    force = -_coefficient_of(action[:, 0].astype(float)) * v_rel
    c_req = c_sky * v_s / v_rel
    feasible = (c_req >= PASSENGER_CAR_C_MIN) & (c_req <= PASSENGER_CAR_C_MAX)
    assert feasible.sum() > 50
    # float32 actions: the coefficient is exact to ~1e-6 relative.
    np.testing.assert_allclose(force[feasible], -c_sky * v_s[feasible], rtol=1e-5)
    np.testing.assert_allclose(_coefficient_of(action[c_req < PASSENGER_CAR_C_MIN, 0]),
                               PASSENGER_CAR_C_MIN, rtol=1e-5)  # includes v_s v_rel < 0
    np.testing.assert_allclose(_coefficient_of(action[c_req > PASSENGER_CAR_C_MAX, 0]),
                               PASSENGER_CAR_C_MAX, rtol=1e-5)
    # Force mode asks for −c_sky v_s itself.
    ctrl = Skyhook(gym.make(QC, observation="state", action_mode="force"), c_sky=c_sky)
    action, _ = ctrl.predict(obs)
    np.testing.assert_allclose(action[:, 0], np.clip(-c_sky * v_s / 3000.0, -1, 1), rtol=1e-6,
                               atol=1e-7)


def test_macpherson_skyhook_hardness_gives_the_skyhook_force_between_the_curves():
    env = gym.make("suspension/Macpherson-v0", observation="state")
    rng = np.random.default_rng(4)
    n = 400
    x = np.column_stack([rng.normal(0, 0.01, n), rng.normal(0, 0.2, n),
                         rng.normal(0, 0.02, n), rng.normal(0, 1.0, n), np.zeros(n)])
    c_sky = 3000.0
    action, _ = Skyhook(env, c_sky=c_sky).predict(x)
    h = (action[:, 0].astype(float) + 1.0) / 2.0
    p = env.unwrapped.params
    # Strut velocity from the geometry of eq (2): L̇ = −l_A l_B sin(α' − θ) / L θ̇.
    length = np.sqrt(p.l_A**2 + p.l_B**2 - 2 * p.l_A * p.l_B * np.cos(p.alpha_prime - x[:, 2]))
    v_rel = -p.l_A * p.l_B * np.sin(p.alpha_prime - x[:, 2]) / length * x[:, 3]
    cvd = CVD(num_envs=n)
    force = cvd.step_hardness(h[:, None], v_rel[:, None]).force[:, 0]
    hard = CVD(num_envs=n, h_initial=1.0).force_at(v_rel[:, None])[:, 0]
    soft = CVD(num_envs=n, h_initial=0.0).force_at(v_rel[:, None])[:, 0]
    target = -c_sky * x[:, 1]
    inside = (target >= np.minimum(hard, soft)) & (target <= np.maximum(hard, soft))
    assert inside.sum() > 30
    np.testing.assert_allclose(force[inside], target[inside], rtol=1e-4, atol=1e-3)
    np.testing.assert_array_equal(h[x[:, 1] * v_rel < 0], 0.0)  # would inject: softest


def test_hybrid_blends_gated_skyhook_and_groundhook():
    rng = np.random.default_rng(5)
    obs = _quarter_car_states(rng)
    env = gym.make(QC, observation="state", action_mode="force")
    c = 2000.0
    sky, _ = Skyhook(env, c_sky=c).predict(obs)
    gnd, _ = Groundhook(env, c_gnd=c).predict(obs)
    np.testing.assert_array_equal(Hybrid(env, c_hyb=c, alpha=1.0).predict(obs)[0],
                                  np.where(obs[:, 2:3] * (obs[:, 2:3] - obs[:, 3:4]) > 0, sky, 0))
    v_u, v_rel = obs[:, 3:4], obs[:, 2:3] - obs[:, 3:4]
    np.testing.assert_array_equal(Hybrid(env, c_hyb=c, alpha=0.0).predict(obs)[0],
                                  np.where(v_u * v_rel < 0, gnd, 0))
    np.testing.assert_allclose(gnd, np.clip(c * v_u / 3000.0, -1, 1), rtol=1e-6, atol=1e-7)
    half, _ = Hybrid(env, c_hyb=c, alpha=0.5).predict(obs)
    assert np.all(half * v_rel <= 0)  # each gated part dissipates, so does the blend


# ------------------------------------------------------------------- observers vs physics
@pytest.mark.parametrize("env_id", classic.SEMI_ACTIVE_IDS)
def test_state_observer_stroke_rate_is_the_dampers(env_id):
    envs = _vec(env_id, 2, observation="state", duration_s=0.3)
    observer = classic.StateObserver(envs)
    obs, _ = envs.reset(seed=[7, 8], options={"road": "D"})
    for _ in range(30):
        obs, *_, info = envs.step(np.zeros((2, envs.single_action_space.shape[0])))
        # The env records the damper's stroke rate at the observation instant.
        np.testing.assert_allclose(observer(obs.astype(float))["v_rel"], info["stroke_rate"],
                                   rtol=1e-5, atol=1e-7)


def test_full_car_corner_velocity_rows_integrate_to_corner_accelerations():
    env = gym.make("suspension/FullCarSemiActive-v0", observation="state")
    rows = classic.velocity_rows(env)
    model = env.unwrapped.linear_model
    labels = list(model.output_labels)
    idx = [labels.index(f"acc_{c}") for c in full_car.CORNERS]
    # d/dt (corner velocity) = corner acceleration output, state and force parts (eq 13).
    np.testing.assert_allclose(rows.acc_x, np.asarray(model.C)[idx], atol=1e-9)
    np.testing.assert_allclose(rows.acc_u, np.asarray(model.D)[idx, :4], atol=1e-12)


@pytest.mark.parametrize("mode", ["damping", "force"])
def test_add_state_acceleration_is_the_envs(mode):
    envs = _vec(QC, 3, observation="state", action_mode=mode, duration_s=0.5)
    ctrl = AccelerationDrivenDamper(envs)
    obs, _ = envs.reset(seed=[1, 2, 3], options={"road": "C"})
    start = np.ones(3, dtype=bool)
    for _ in range(50):
        action, _ = ctrl.predict(obs, episode_start=start)
        start[:] = False
        # The coefficient the controller chose for this step: ADD keeps it as internal state
        # and has no public accessor (info['setting'] is the device's, after eq 31).
        c_next = ctrl._c.copy()
        obs, *_, info = envs.step(action)
        o = obs.astype(float)
        v_rel = ctrl.observer(o)["v_rel"]
        acc = ctrl.observer.acceleration(o, -c_next * v_rel)[:, 0]
        np.testing.assert_allclose(acc, info["acc"], rtol=1e-4, atol=1e-5)


def test_leaky_integrator_matches_its_closed_form():
    dt, f_c = 0.01, classic.LEAKY_INTEGRATOR_CORNER_HZ
    pole, gain = classic.leaky_integrator_coefficients(f_c, dt)
    f = 1.3  # Hz, a body mode
    t = np.arange(3000) * dt
    a = np.sin(2 * np.pi * f * t)
    v = np.zeros_like(a)
    for k in range(1, len(a)):
        v[k] = pole * v[k - 1] + gain * (a[k] + a[k - 1])
    # Steady state of 1/(s + ω_c) at ω (Tustin frequency warping ≪ 1 % at 1.3 Hz, dt = 0.01 s).
    w, wc = 2 * np.pi * f, 2 * np.pi * f_c
    h = 1.0 / (1j * w + wc)
    expected = np.abs(h) * np.sin(w * t + np.angle(h))
    np.testing.assert_allclose(v[-500:], expected[-500:], atol=0.005 * np.abs(h))


@pytest.mark.parametrize("env_id", [QC, "suspension/FullCarSemiActive-v0",
                                    "suspension/Macpherson-v0"])
def test_sensor_body_velocity_tracks_the_true_one(env_id):
    """The leaky integrator (and gyro geometry) against the true velocity of the same run."""
    kwargs = {"duration_s": 3.0, "action_mode": "force"}
    sensed = _vec(env_id, 2, **kwargs)
    truth = _vec(env_id, 2, observation="state", **kwargs)
    observer = classic.SensorObserver(sensed)
    observer.allocate(2)
    state_observer = classic.StateObserver(truth)
    opts = {"road": "C", "speed_kmh": 60.0}
    obs_s, _ = sensed.reset(seed=[5, 6], options=opts)
    obs_t, _ = truth.reset(seed=[5, 6], options=opts)
    est, true = [], []
    zero = np.zeros((2, sensed.single_action_space.shape[0]))
    for _ in range(300):
        est.append(observer(obs_s.astype(float))["v_s"])
        true.append(state_observer(obs_t.astype(float))["v_s"])
        obs_s, *_ = sensed.step(zero)
        obs_t, *_ = truth.step(zero)
    est, true = np.array(est[100:]), np.array(true[100:])
    err = np.sqrt(np.mean((est - true) ** 2)) / np.sqrt(np.mean(true**2))
    # Measured 0.12–0.27: the 0.2 Hz leak removes the slow road-following part on purpose.
    assert err < 0.35
    assert np.corrcoef(est.ravel(), true.ravel())[0, 1] > 0.95


# --------------------------------------------------------------- passivity and performance
def _semi_active_cases():
    for env_id in classic.SEMI_ACTIVE_IDS:
        for observation in ("state", "sensors"):
            for name in classic.applicable(env_id, observation, "damping"):
                yield env_id, observation, name


@pytest.mark.parametrize(("env_id", "observation", "name"), list(_semi_active_cases()))
def test_damping_mode_is_passive_with_no_violations(env_id, observation, name):
    envs = _vec(env_id, 2, observation=observation, action_mode="damping", duration_s=1.0)
    cls = classic.CONTROLLERS[name]
    ctrl = (cls(envs, hardness=0.3) if env_id == classic.MACPHERSON else
            cls(envs, coefficient=1500.0)) if cls is ConstantDamper else cls(envs)
    info, forces, rates, violations = _rollout(envs, ctrl, [21, 22])
    assert not violations.any()
    assert info["metrics"]["passivity_violations"].sum() == 0
    assert info["metrics"]["infeasible_commands"].sum() == 0
    assert np.all(forces * rates <= 0.0)  # f · v_rel ≤ 0 at every step, every damper


def test_skyhook_beats_the_passive_reference_on_class_c():
    """Quarter car, class C at the env's medium speed 60 km/h, state observation."""
    seeds = [10_000, 10_001, 10_002, 10_003]
    opts = {"road": "C", "speed_kmh": 60.0}
    envs = _vec(QC, len(seeds), observation="state")
    info, *_ = _rollout(envs, Skyhook(envs), seeds, opts)
    sky_rms, sky_aw = info["metrics"]["rms_acc"], info["metrics"]["a_w"]
    ref = []
    for seed in seeds:
        env = gym.make(QC)
        env.reset(seed=seed, options=opts)
        ref.append(env.unwrapped.reference_metrics())  # passive b_s = 3500 N·s/m, same road
    ref_rms = np.array([r["rms_acc"] for r in ref])
    ref_aw = np.array([r["a_w"] for r in ref])
    # Measured (seeds 10000–10009): 1.28 vs 1.65 m/s² RMS, a_w 0.96 vs 1.43 m/s².
    assert np.all(sky_rms < 0.9 * ref_rms)
    assert np.all(sky_aw < 0.8 * ref_aw)


# ------------------------------------------------------------------------- applicability
def test_applicability_and_refusals():
    assert not Skyhook.applies_to("suspension/TractorCabin-v0", "sensors")
    assert Skyhook.applies_to("suspension/TractorCabin-v0", "state")
    assert not Groundhook.applies_to("suspension/TractorCabin-v0", "state")
    assert Skyhook.applies_to("suspension/Macpherson-v0", "sensors", "force")
    assert not Skyhook.applies_to("suspension/Macpherson-v0", "sensors", "damping")
    assert not AccelerationDrivenDamper.applies_to("suspension/Macpherson-v0", "state")
    assert Passive.applies_to("suspension/QuarterCar-v0", "sensors")
    assert not Passive.applies_to(QC, "sensors")
    assert set(classic.applicable("suspension/FullCar-v0")) == {"passive"}
    with pytest.raises(ValueError, match="does not apply"):
        Skyhook(gym.make("suspension/TractorCabin-v0"))
    with pytest.raises(ValueError, match="does not apply"):
        Skyhook(gym.make("suspension/Macpherson-v0"))  # sensors + damping: no strut velocity
    with pytest.raises(ValueError, match="c_sky"):
        Skyhook(gym.make(QC), c_sky=-1.0)
    with pytest.raises(TypeError):
        Skyhook(gym.make(QC), gain=1.0)
    sky = classic.conventional_skyhook(gym.make("suspension/Macpherson-v0", action_mode="force"))
    assert sky.c_sky == 6700.0 and math.isfinite(sky.c_sky)
    with pytest.raises(ValueError, match="force"):
        classic.conventional_skyhook(gym.make("suspension/Macpherson-v0"))


def test_passive_is_zero_force():
    env = gym.make("suspension/FullCar-v0")
    obs, _ = env.reset(seed=0)
    action, state = Passive(env).predict(obs)
    np.testing.assert_array_equal(action, np.zeros(4))
    assert state is None


def test_baselines_declare_their_own_tuning(monkeypatch):
    """The leaderboard asks every baseline for its tuned arguments (``tuned_kwargs``), by no
    name: the constant damper's tuned setting, nothing for the others, and whatever a baseline
    declares reaches the controller it builds."""
    import baselines
    from agents import leaderboard

    assert all(cls.tuned_kwargs(QC) == {} for name, cls in baselines.REGISTRY.items()
               if name != "constant")
    fake = tuning.TuningResult(QC, "coefficient_n_s_m", (900.0, 1500.0), (0,), (1.0, 0.9),
                               (0, 0), 1500.0)
    monkeypatch.setattr(ConstantDamper, "tune", classmethod(lambda cls, env_id: fake))
    assert ConstantDamper.tuned_kwargs(QC) == {"coefficient": 1500.0}
    cvd = tuning.TuningResult("suspension/Macpherson-v0", "hardness", (0.0, 1.0), (0,),
                              (1.0, 0.9), (0, 0), 0.25)
    monkeypatch.setattr(ConstantDamper, "tune", classmethod(lambda cls, env_id: cvd))
    assert ConstantDamper.tuned_kwargs("suspension/Macpherson-v0") == {"hardness": 0.25}
    monkeypatch.setattr(Skyhook, "tuned_kwargs", classmethod(lambda cls, env_id: {"c_sky": 1234.0}))
    (entry,) = leaderboard.baseline_entries(QC, ["skyhook"])
    assert entry.make_policy(gym.make(QC, **entry.env_kwargs)).c_sky == 1234.0


def test_tuning_refuses_evaluation_seeds():
    from suspension_env import evaluation

    with pytest.raises(ValueError, match=r"in \[0, 10000\)"):
        ConstantDamper.tune(QC, seeds=(3, 10_000))
    with pytest.raises(ValueError, match="non-empty"):
        tuning.check_tuning_seeds(())
    assert tuning.EVALUATION_SEED_START == 10_000 == evaluation.TEST_SEED_START
