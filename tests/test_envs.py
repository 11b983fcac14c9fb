"""The registered environments: Gymnasium/SB3 conformance, determinism, vector = single, physics."""

from __future__ import annotations

import control
import gymnasium as gym
import numpy as np
import pytest
import scipy.signal
from gymnasium.utils.env_checker import check_env

import suspension_env
from suspension_env import metrics
from suspension_env.plants import quarter_car, tractor
from suspension_env.plants.discretize import zoh

ENV_IDS = [spec.id for spec in gym.registry.values() if spec.id.startswith("suspension/")]
SEMI_ACTIVE_IDS = ["suspension/TractorCabin-v0", "suspension/Macpherson-v0",
                   "suspension/QuarterCarSemiActive-v0", "suspension/FullCarSemiActive-v0"]
SHORT = {"duration_s": 0.5}  # 50 control steps


def _rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    trace = [(obs, info)]
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        trace.append((obs, reward, terminated, truncated, info))
        if terminated or truncated:
            break
    return trace


def _assert_same(a, b):
    """Equal bit for bit, recursing through tuples, lists and dicts."""
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _assert_same(a[k], b[k])
    elif isinstance(a, tuple | list):
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            _assert_same(x, y)
    else:
        assert np.array_equal(np.asarray(a), np.asarray(b)), (a, b)


def test_every_environment_of_the_mission_is_registered():
    assert sorted(ENV_IDS) == sorted(suspension_env.ENV_IDS)
    assert len(ENV_IDS) == 8
    for env_id in ENV_IDS:
        spec = gym.spec(env_id)
        assert spec.max_episode_steps is None and spec.vector_entry_point is not None
        assert gym.make(env_id).unwrapped.env_id == env_id
        vec = gym.make_vec(env_id, num_envs=2, vectorization_mode="vector_entry_point")
        assert vec.env_id == env_id


# The checkers report most problems as warnings: any warning fails these tests.
@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("observation", ["sensors", "state"])
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_gymnasium_env_checker_passes_without_a_warning(env_id, observation):
    env = gym.make(env_id, observation=observation, **SHORT)
    check_env(env.unwrapped, skip_render_check=True)


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("observation", ["sensors", "state"])
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_stable_baselines3_env_checker_passes_without_a_warning(env_id, observation):
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    sb3_check_env(gym.make(env_id, observation=observation, **SHORT), warn=True)


@pytest.mark.filterwarnings("error")
def test_the_checkers_warnings_are_errors_here():
    """The strict checker tests can fail: an infinite observation bound, which the env checker
    only warns about, raises under their filter."""
    env = gym.make("suspension/QuarterCar-v0", **SHORT).unwrapped
    env.observation_space = gym.spaces.Box(-np.inf, np.inf, env.observation_space.shape,
                                           dtype=np.float32)
    with pytest.raises(UserWarning, match="infinity"):
        check_env(env, skip_render_check=True)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_same_seed_same_episode_different_seed_different_road(env_id):
    n_actions = gym.make(env_id).action_space.shape[0]
    actions = np.random.default_rng(0).uniform(-1, 1, (60, n_actions))
    first = _rollout(gym.make(env_id, **SHORT), 11, actions)
    second = _rollout(gym.make(env_id, **SHORT), 11, actions)
    _assert_same(first, second)
    other = _rollout(gym.make(env_id, **SHORT), 12, actions)
    roads = np.array([step[4]["road"] for step in first[1:]])
    other_roads = np.array([step[4]["road"] for step in other[1:]])
    assert not np.array_equal(roads, other_roads)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_vector_env_equals_single_envs_across_an_autoreset(env_id):
    n, seed, steps = 4, 5, 80  # episodes of 50 steps: every row autoresets once
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **SHORT)
    singles = [gym.make(env_id, **SHORT) for _ in range(n)]
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1.2, 1.2, (steps, *vec.action_space.shape))
    v_obs, _ = vec.reset(seed=seed)
    s_obs = [env.reset(seed=seed + i)[0] for i, env in enumerate(singles)]
    done = np.zeros(n, dtype=bool)
    for a in actions:
        np.testing.assert_array_equal(v_obs, np.stack(s_obs))
        v_obs, v_rew, v_term, v_trunc, v_info = vec.step(a)
        for i, env in enumerate(singles):
            if done[i]:  # next-step autoreset: the vector env reset this row and ignored a[i]
                s_obs[i], _ = env.reset()
                assert v_rew[i] == 0.0 and not v_trunc[i] and not v_info["_acc"][i]
                continue
            s_obs[i], rew, term, trunc, info = env.step(a[i])
            assert v_rew[i] == rew and v_term[i] == term and v_trunc[i] == trunc
            assert v_info["acc"][i] == info["acc"]
            np.testing.assert_array_equal(v_info["force"][i], info["force"])
            if trunc:
                assert v_info["_metrics"][i]
                for key, value in info["metrics"].items():
                    assert v_info["metrics"][key][i] == value
        done = v_trunc | v_term
    # After the autoreset (no seed given), each row still draws what its single env draws.
    np.testing.assert_array_equal(v_obs, np.stack(s_obs))


@pytest.mark.parametrize("env_id", SEMI_ACTIVE_IDS)
@pytest.mark.parametrize("action_mode", ["damping", "force"])
def test_semi_active_devices_never_inject_power_under_random_actions(env_id, action_mode):
    vec = gym.make_vec(env_id, num_envs=64, vectorization_mode="vector_entry_point",
                       action_mode=action_mode, duration_s=2.0, road="D")
    vec.reset(seed=3)
    rng = np.random.default_rng(4)
    for _ in range(200):
        _, reward, _, _, info = vec.step(rng.uniform(-1.5, 1.5, vec.action_space.shape))
        power = info["force"] * info["stroke_rate"]
        assert np.all(power <= 1e-9)
        if "Macpherson" not in env_id:  # the applied coefficient explains the applied force
            damper = vec.unwrapped.definition.damper
            assert np.all((info["setting"] >= damper.c_min) & (info["setting"] <= damper.c_max))
            np.testing.assert_allclose(info["force"], -info["setting"] * info["stroke_rate"],
                                       rtol=1e-9, atol=1e-9)
        if action_mode == "damping":
            assert not np.any(info["infeasible_command"])
        assert np.all(np.isfinite(reward))


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_long_random_rollout_stays_finite_and_bounded(env_id):
    """10⁵ random steps per env (100 envs × 1000 steps) without NaN or growth."""
    vec = gym.make_vec(env_id, num_envs=100, vectorization_mode="vector_entry_point",
                       road="E", duration_s=10.0)
    vec.reset(seed=0)
    rng = np.random.default_rng(9)
    max_stroke = 0.0
    for _ in range(1000):
        obs, reward, _, _, info = vec.step(rng.uniform(-1, 1, vec.action_space.shape))
        assert np.all(np.isfinite(obs)) and np.all(np.isfinite(reward))
        max_stroke = max(max_stroke, float(np.abs(info["stroke"]).max()))
    # The end-stops hold the travel: random actions on class E press the bump stops
    # (measured 1.4-2.2 × the travel: their rubber's compression), nothing grows further.
    assert max_stroke < 2.5 * vec.unwrapped.definition.travel_limit_m


def test_bad_arguments_raise_clear_errors():
    with pytest.raises(TypeError, match="unknown keyword argument"):
        gym.make("suspension/TractorCabin-v0", speed=5.0)
    with pytest.raises(ValueError, match="road must be one of"):
        gym.make("suspension/TractorCabin-v0", road="Z")
    with pytest.raises(ValueError, match="speed_kmh must be a finite number > 0"):
        gym.make("suspension/QuarterCar-v0", speed_kmh=0.0)
    with pytest.raises(ValueError, match="speed_kmh low must be a finite number > 0"):
        gym.make("suspension/QuarterCar-v0", speed_kmh=("fast", 90.0))
    with pytest.raises(ValueError, match=r"speed_kmh must be \(low, high\) with low <= high"):
        gym.make("suspension/QuarterCar-v0", speed_kmh=(90.0, 30.0))
    with pytest.raises(ValueError, match="control_dt must be a whole multiple"):
        gym.make("suspension/QuarterCar-v0", control_dt=0.01, physics_dt=0.003)
    with pytest.raises(ValueError, match="action_mode must be one of"):
        gym.make("suspension/QuarterCar-v0", action_mode="damping")
    with pytest.raises(ValueError, match="reward_weights keys"):
        gym.make("suspension/FullCar-v0", reward_weights={"speed": 1.0})
    with pytest.raises(ValueError, match="params must be a TractorParams"):
        gym.make("suspension/TractorCabin-v0", params=quarter_car.QuarterCarParams())
    with pytest.raises(ValueError, match="observation must be one of"):
        gym.make("suspension/Macpherson-v0", observation="pixels")


def test_bad_actions_raise_and_out_of_range_actions_are_clipped():
    env = gym.make("suspension/FullCarSemiActive-v0", **SHORT).unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must have shape"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="action must be finite"):
        env.step(np.array([0.0, np.nan, 0.0, 0.0]))
    clipped = gym.make("suspension/FullCarSemiActive-v0", **SHORT).unwrapped
    clipped.reset(seed=0)
    _, r_big, *_ = env.step(np.full(4, 7.0))
    _, r_one, *_ = clipped.step(np.ones(4))
    assert r_big == r_one


def test_reward_is_the_sum_of_its_named_components():
    env = gym.make("suspension/TractorCabin-v0", reward_weights={"effort": 0.5}, road="C",
                   speed_kmh=6.5, **SHORT)
    env.reset(seed=2)
    _, reward, _, _, info = env.step(np.array([0.3], dtype=np.float32))
    assert set(info["rewards"]) == {"comfort", "stroke", "tire", "effort", "endstop"}
    assert reward == pytest.approx(sum(info["rewards"].values()), rel=1e-12)
    # Both penalise the whole hold: the mean over the step's ten physics substeps.
    acc = info["acc_substeps"]
    assert acc.shape == (10,) and acc[-1] == info["acc"]
    assert info["rewards"]["comfort"] == pytest.approx(-np.mean((acc / 0.62) ** 2), rel=1e-12)
    assert info["rewards"]["effort"] < 0.0


def test_comfort_scale_follows_the_road_and_the_penalty_is_capped():
    # ISO 8608: RMS road velocity doubles per class and grows as sqrt(speed), so the comfort
    # scale on class E at 10 km/h is 0.62 m/s² × 4 × sqrt(10 / 6.5).
    scale = 0.62 * 4.0 * np.sqrt(10.0 / 6.5)
    env = gym.make("suspension/TractorCabin-v0", road="E", speed_kmh=10.0)
    env.reset(seed=1)
    contacts = 0
    for _ in range(1000):  # the softest damper reaches the end-stops on this road
        _, _, _, _, info = env.step(np.array([-1.0], dtype=np.float32))
        expected = -np.mean(np.minimum((info["acc_substeps"] / scale) ** 2, 25.0))
        assert info["rewards"]["comfort"] == pytest.approx(expected, rel=1e-12)
        assert info["rewards"]["endstop"] == -10.0 * float(info["endstop"])
        contacts += bool(info["endstop"])
    assert contacts > 0 and info["metrics"]["peak_acc"] > 5 * scale


def test_mid_range_hardware_scores_about_minus_one_per_step_on_every_class():
    vec = gym.make_vec("suspension/TractorCabin-v0", num_envs=2,
                       vectorization_mode="vector_entry_point", road="random")
    per_class = []
    for road, speed in (("A", 5.0), ("C", 6.5), ("E", 10.0)):
        vec.reset(seed=[3, 4], options={"road": road, "speed_kmh": speed})
        comfort = [vec.step(np.zeros((2, 1)))[4]["rewards"]["comfort"] for _ in range(1000)]
        per_class.append(-np.mean(comfort))
    # Unscaled, class E's mean square would be 4⁴ = 256 × class A's (a factor 4 per class); the
    # scale brings the three within a factor 2.5 (measured 0.89, 0.92, 1.96), their geometric
    # mean within 20 % of 1 (measured 1.17).
    assert max(per_class) / min(per_class) < 2.5, per_class
    assert np.exp(np.mean(np.log(per_class))) == pytest.approx(1.0, rel=0.2), per_class


def test_env_exposes_its_linear_model_and_parameters():
    env = gym.make("suspension/TractorCabin-v0").unwrapped
    assert isinstance(env.linear_model, control.StateSpace)
    assert env.linear_model.input_labels == ["u", "zr_dot_front", "zr_dot_rear"]
    assert env.params == tractor.TractorParams()
    mac = gym.make("suspension/Macpherson-v0").unwrapped
    assert mac.linear_model.nstates == 4


def _constant_damper_episode(env_id, c, road, speed_kmh):
    """acc from the env at constant coefficient c, and the road input it used."""
    env = gym.make(env_id, road=road, speed_kmh=speed_kmh, sensor_noise=0.0).unwrapped
    env.reset(seed=21)
    damper = env.definition.damper
    a = 2 * np.log(c / damper.c_min) / np.log(damper.c_max / damper.c_min) - 1
    acc = []
    for _ in range(env.config.n_steps):
        _, _, _, _, info = env.step(np.array([a], dtype=np.float32))
        acc.append(info["acc"])
        assert not info["endstop"]
    return np.array(acc), env.core.ep.road_inputs(0, np.arange(env.config.n_steps * 10)), env


@pytest.mark.parametrize(("env_id", "road", "speed"), [
    ("suspension/TractorCabin-v0", "B", 5.0),
    ("suspension/QuarterCarSemiActive-v0", "B", 50.0),
])
def test_constant_damper_episode_matches_forced_response_of_the_declared_model(env_id, road, speed):
    c = 2000.0
    acc, road_input, env = _constant_damper_episode(env_id, c, road, speed)
    sys = env.linear_model
    y_names = sys.output_labels
    v_row = sys.C[y_names.index("rel_vel_rear" if "Tractor" in env_id else "stroke_rate")]
    # Close the loop u = −c · v_rel on the declared model (the damper is its only force input).
    B_u = sys.B[:, :1]
    closed = control.ss(sys.A - c * B_u @ v_row[None], sys.B[:, 1:],
                        sys.C - c * sys.D[:, :1] @ v_row[None], sys.D[:, 1:])
    # Start from the static equilibrium on the initial road height, as the env does.
    x0 = -np.linalg.solve(closed.A, closed.B @ road_input[0]) if "Car" in env_id else 0.0
    # The env reports acc at the end of each control step: physics samples 10, 20, …
    u = np.vstack([road_input, road_input[-1:]])
    response = control.forced_response(control.c2d(closed, 1e-3, "zoh"), U=u.T, X0=x0)
    reference = response.outputs[y_names.index("acc")][10::10]
    rms = np.sqrt(np.mean(reference**2))
    assert np.sqrt(np.mean((acc - reference) ** 2)) < 0.02 * rms


def test_tractor_reference_is_the_rubber_mount_on_the_same_road():
    env = gym.make("suspension/TractorCabin-v0", road="C", speed_kmh=5.0).unwrapped
    env.reset(seed=4)
    ref = env.reference_metrics()
    sys = tractor.linear_model(env.params, rear_mount="rubber")
    Ad, Bd = zoh(sys.A, sys.B, 1e-3)
    road = env.core.ep.road_inputs(0, np.arange(env.config.n_steps * 10 + 1))
    _, y, _ = scipy.signal.dlsim((Ad, Bd, sys.C, sys.D, 1e-3), road)
    acc = y[1:, tractor.OUTPUTS.index("acc")]  # every physics step after t = 0
    assert ref["rms_acc"] == pytest.approx(np.sqrt(np.mean(acc**2)), rel=1e-6)
    assert ref["a_w"] == pytest.approx(metrics.weighted_rms(acc, 1000.0, "Wk"), rel=1e-6)
    assert ref["endstop_contacts"] == 0 and ref["rms_force"] == 0.0


def test_last_step_reports_episode_metrics():
    env = gym.make("suspension/QuarterCar-v0", **SHORT)
    env.reset(seed=0)
    accs = []
    for _ in range(50):
        _, _, _, truncated, info = env.step(np.zeros(1, dtype=np.float32))
        accs.append(info["acc_substeps"])
    assert truncated
    record = np.concatenate(accs)  # 50 steps × 10 substeps at 1 kHz
    m = info["metrics"]
    assert m["rms_acc"] == pytest.approx(np.sqrt(np.mean(np.square(record))), rel=1e-12)
    assert m["peak_acc"] == pytest.approx(np.abs(record).max(), rel=1e-12)
    assert m["a_w"] == pytest.approx(metrics.weighted_rms(record, 1000.0, "Wk"), rel=1e-12)
    assert m["vdv"] == pytest.approx(metrics.vdv(record, 1000.0, "Wk"), rel=1e-12)
    assert m["steps"] == 50
    with pytest.raises(RuntimeError, match="reset"):
        env.unwrapped.step(np.zeros(1))


def test_reset_options_override_the_scenario():
    env = gym.make("suspension/TractorCabin-v0")
    _, info = env.reset(seed=0, options={"road": "bump", "speed_kmh": 4.0})
    assert info == {"road_profile": "bump", "speed_kmh": 4.0}
    with pytest.raises(ValueError, match="reset options"):
        env.reset(options={"weather": "rain"})


@pytest.mark.parametrize("env_id", ["suspension/QuarterCar-v0", "suspension/Macpherson-v0"])
def test_domain_randomisation_is_seeded_bounded_and_batched_exactly(env_id):
    kwargs = {"randomize": {"mass": 0.2, "stiffness": 0.1}, "duration_s": 0.3}
    singles = [gym.make(env_id, **kwargs).unwrapped for _ in range(3)]
    vec = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point", **kwargs)
    v_obs, _ = vec.reset(seed=40)
    s_obs = [env.reset(seed=40 + i)[0] for i, env in enumerate(singles)]
    np.testing.assert_array_equal(v_obs, np.stack(s_obs))
    nominal = singles[0].params
    drawn = [env.episode_params for env in singles]
    assert drawn[0] != drawn[1]
    for p in drawn:
        assert 0.8 <= p.m_u / nominal.m_u <= 1.2 and 0.9 <= p.k_t / nominal.k_t <= 1.1
    again = gym.make(env_id, **kwargs).unwrapped
    again.reset(seed=40)
    assert again.episode_params == drawn[0]
    actions = np.random.default_rng(2).uniform(-1, 1, (30, 3, 1))
    for a in actions:
        v_obs, v_rew, *_ = vec.step(a)
        for i, env in enumerate(singles):
            obs, rew, *_ = env.step(a[i])
            np.testing.assert_array_equal(v_obs[i], obs)
            assert v_rew[i] == rew


def test_randomize_rejects_unknown_categories_and_large_ranges():
    with pytest.raises(ValueError, match="randomize keys must be among"):
        gym.make("suspension/TractorCabin-v0", randomize={"colour": 0.1})
    with pytest.raises(ValueError, match=r"randomize\['mass'\] must lie in \[0.0, 0.5\]"):
        gym.make("suspension/TractorCabin-v0", randomize={"mass": 0.9})
    with pytest.raises(ValueError, match="has no damping parameters"):
        gym.make("suspension/Macpherson-v0", randomize={"damping": 0.1})


def test_iso_weighted_comfort_reward_is_the_wk_weighted_acceleration():
    env = gym.make("suspension/QuarterCarSemiActive-v0", comfort_weighting="Wk", road="C",
                   speed_kmh=60.0, **SHORT)
    env.reset(seed=8)
    acc, comfort = [], []
    for _ in range(50):
        _, _, _, _, info = env.step(np.zeros(1, dtype=np.float32))
        acc.append(info["acc_substeps"])
        comfort.append(info["rewards"]["comfort"])
    # Wk at the physics rate over the whole record, then the mean square of each hold.
    weighted = metrics.frequency_weighted(np.concatenate(acc), 1000.0, "Wk").reshape(50, 10)
    np.testing.assert_allclose(comfort, -np.mean((weighted / 1.34) ** 2, axis=1), rtol=1e-9)


def test_paved_unpaved_classes_set_the_roughness_of_sohn2004s_run():
    rms = {}
    for classes in (("D", "E"), ("E", "F")):
        env = gym.make("suspension/Macpherson-v0", road="paved_unpaved", duration_s=3.0,
                       max_episode_steps=300, paved_unpaved_classes=classes)
        env.reset(seed=5)  # the same unit-roughness realisation, scaled one class apart
        # The Macpherson strut's road input is the displacement at every physics step.
        rms[classes] = np.std(np.diff(env.unwrapped.core.ep.road_inputs(0, np.arange(3000))[:, 0]))
    # ISO 8608: one class is a factor 2 in profile amplitude.
    assert rms[("E", "F")] / rms[("D", "E")] == pytest.approx(2.0, rel=1e-6)
    with pytest.raises(ValueError, match="paved_unpaved_classes must be"):
        gym.make("suspension/Macpherson-v0", paved_unpaved_classes=("E", "Z"))


def test_vector_reset_options_may_give_each_row_its_own_road_and_speed():
    vec = gym.make_vec("suspension/QuarterCar-v0", num_envs=2,
                       vectorization_mode="vector_entry_point")
    _, info = vec.reset(seed=[1, 2], options={"road": ["A", "bump"], "speed_kmh": 40.0})
    assert list(info["road_profile"]) == ["A", "bump"]
    assert list(info["speed_kmh"]) == [40.0, 40.0]
    with pytest.raises(ValueError, match=r"options\['road'\] must be one value or a list of 2"):
        vec.reset(seed=0, options={"road": ["A", "B", "C"]})


def test_import_leaves_the_heavy_scientific_modules_for_when_they_are_needed():
    # python-control (and through it SciPy's signal and stats modules and Matplotlib) took
    # ~5 s of `import suspension_env`; they load where a linear model is built or a whole
    # record filtered, so registering the envs needs only NumPy and Gymnasium.
    import subprocess
    import sys

    heavy = ["control", "scipy.signal", "scipy.stats", "scipy.optimize", "matplotlib", "torch"]
    code = (f"import sys, suspension_env; print([m for m in {heavy!r} if m in sys.modules])")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True).stdout.strip()
    assert loaded == "[]"


def test_road_classes_set_the_classes_a_random_road_draws():
    env = gym.make("suspension/QuarterCar-v0", road_classes=["E"], duration_s=0.1)
    drawn = set()
    for seed in range(8):
        _, info = env.reset(seed=seed)
        drawn.add(info["road_profile"])
    assert drawn == {"E"}
    default = gym.make("suspension/QuarterCar-v0").unwrapped.config.road_classes
    assert default == ("A", "B", "C", "D")  # the definition's own
    with pytest.raises(ValueError, match="road_classes must be"):
        gym.make("suspension/QuarterCar-v0", road_classes=["Z"])
    with pytest.raises(ValueError, match="road_classes must be"):
        gym.make("suspension/QuarterCar-v0", road_classes=[])
