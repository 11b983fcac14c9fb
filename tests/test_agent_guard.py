"""The end-stop guard as a trained agent's safety layer (agents.guarded): tuned on validation
only and kept beside the run, ranked as its own ``<ALGO>+guard`` row with the seeds' spread,
and scored as GuardedPolicy around the agent scores."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import yaml

from agents import guarded, leaderboard, seeds
from agents.training import TrainedAgent
from baselines.guard import GuardedPolicy, GuardSetting
from suspension_env.evaluation import evaluate

QC = "suspension/QuarterCar-v0"
SETTING = GuardSetting(horizon_s=0.02, margin=0.8)


@pytest.fixture
def trained(tmp_path, monkeypatch):
    """A copy of the shipped PPO runs of QuarterCar-v0 as the only shipped agent."""
    source = seeds.TRAINED_DIR / "ppo" / "QuarterCar-v0"
    target = tmp_path / "ppo" / "QuarterCar-v0"
    for run in sorted(source.glob("seed*")):
        shutil.copytree(run, target / run.name, ignore=shutil.ignore_patterns(
            *guarded.GUARD_FILES.values()))
    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path)
    return target


def test_a_guarded_row_per_agent_only_where_its_run_holds_a_tuned_guard(trained):
    (plain,) = leaderboard.agent_entries(QC)
    guarded.write_setting(plain.runs[0], [], SETTING)  # the shipped seed's guard
    entries = leaderboard.agent_entries(QC)
    assert [e.name for e in entries] == [plain.name, plain.name.replace("PPO", "PPO+guard")]
    row = entries[1]
    assert (row.kind, row.runs, row.env_kwargs) == ("agent", plain.runs, plain.env_kwargs)
    assert [e.name for e in leaderboard.agent_entries(QC, guarded=False)] == [plain.name]


def test_the_guarded_row_scores_as_guarded_policy_around_the_agent(trained):
    run = leaderboard.agent_entries(QC)[0].runs[0]
    guarded.write_setting(run, [], SETTING)
    entry = leaderboard.agent_entries(QC)[1]
    ours = evaluate(None, QC, "smoke", env_kwargs=entry.env_kwargs,
                    make_policy=entry.make_policy)
    theirs = evaluate(None, QC, "smoke", env_kwargs=entry.env_kwargs, make_policy=lambda env: (
        GuardedPolicy(TrainedAgent.load(run), env, horizon_s=SETTING.horizon_s,
                      margin=SETTING.margin)))
    assert ours.aggregate == theirs.aggregate
    # every seed runs with the shipped run's guard in the spread
    other = entry.runs[1]
    spread = leaderboard.seed_spread(QC, "smoke", entry, ours)
    assert spread["seeds"] == 3
    assert spread["seed_a_w"][1] == evaluate(None, QC, "smoke", make_policy=lambda env: (
        GuardedPolicy(TrainedAgent.load(other), env, horizon_s=SETTING.horizon_s,
                      margin=SETTING.margin))).aggregate["a_w"]


def test_tuning_runs_the_grid_on_validation_only_and_writes_what_it_chose(trained):
    run = sorted(trained.glob("seed*"))[0]
    rows, setting, _ = guarded.tune(run, suite="smoke", horizons_s=(0.01, 0.05),
                                    margins=(0.6,))
    assert [(r.horizon_s, r.margin) for r in rows] == [(None, None), (0.01, 0.6), (0.05, 0.6)]
    alone = evaluate(TrainedAgent.load(run), QC, "smoke").aggregate
    assert rows[0].mean_a_w == pytest.approx(alone["a_w"], rel=1e-12)
    assert rows[0].endstop_contacts == alone["endstop_contacts"]
    assert (setting.horizon_s, setting.margin) in [(r.horizon_s, r.margin) for r in rows[1:]]
    guarded.write_setting(run, rows, setting, suite="smoke")
    data = yaml.safe_load((run / guarded.GUARD_FILE).read_text())
    assert (data["tuned_on"], len(data["grid"])) == ("smoke", 3)
    assert guarded.read_setting(run) == setting
    with pytest.raises(ValueError, match="validation"):
        guarded.tune(run, suite="test")


def test_the_rough_guard_is_tuned_on_rougher_roads_and_ranked_as_its_own_row(trained):
    """``tuned_on="rougher_road"``: the grid runs on the suite one road class rougher (its
    unguarded row is the agent evaluated there, the reference's contacts counted there too),
    goes to guard-rough.yml and gives a ``+guard-rough`` row beside the ``+guard`` one."""
    from suspension_env.evaluation import reference_metrics
    from suspension_env.shifts import shifted

    run = leaderboard.agent_entries(QC)[0].runs[0]
    rows, setting, reference = guarded.tune(run, suite="smoke", tuned_on="rougher_road",
                                            horizons_s=(0.05,), margins=(0.6,))
    rough, extra = shifted(QC, "smoke", "rougher_road")
    alone = evaluate(TrainedAgent.load(run), QC, rough, env_kwargs=extra).aggregate
    assert rows[0].mean_a_w == pytest.approx(alone["a_w"], rel=1e-12)
    assert rows[0].mean_a_w > evaluate(TrainedAgent.load(run), QC, "smoke").aggregate["a_w"]
    assert reference == sum(m["endstop_reference_contacts"]
                            for m in reference_metrics(QC, rough, extra))
    guarded.write_setting(run, rows, setting, suite="smoke", tuned_on="rougher_road")
    assert (run / "guard-rough.yml").is_file() and not (run / guarded.GUARD_FILE).is_file()
    assert guarded.read_setting(run, "rougher_road") == setting
    assert guarded.read_setting(run) is None
    names = [e.name for e in leaderboard.agent_entries(QC)]
    assert names == [names[0], names[0].replace("PPO", "PPO+guard-rough")]
    guarded.write_setting(run, [], SETTING)
    assert [e.name.split(" ")[0] for e in leaderboard.agent_entries(QC)] == [
        "PPO", "PPO+guard", "PPO+guard-rough"]


def test_a_damaged_guard_file_is_refused_naming_it(trained):
    run = sorted(trained.glob("seed*"))[0]
    (run / guarded.GUARD_FILE).write_text("horizon_s: 3\nmargin: 0.9\n")
    with pytest.raises(ValueError, match=guarded.GUARD_FILE):
        guarded.read_setting(run)
    assert guarded.read_setting(run.parent / "nowhere") is None


def test_the_guard_applies_where_the_agent_observes_a_stroke():
    assert guarded.guard_applies(QC, {})
    assert guarded.guard_applies("suspension/TractorCabin-v0", {})
    # Macpherson-v0: one accelerometer, and the frozen filter needs forces the damping-mode
    # agent does not command
    assert not guarded.guard_applies("suspension/Macpherson-v0", {})


def test_guarded_policy_counts_the_steps_it_took_over():
    import gymnasium as gym

    env = gym.make("suspension/QuarterCarSemiActive-v0", road="E", speed_kmh=120.0)

    class Soft:
        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            return -np.ones(1, dtype=np.float32), state

    policy = GuardedPolicy(Soft(), env, horizon_s=0.05, margin=0.5)
    obs, _ = env.reset(seed=0)
    for _ in range(300):
        action, _ = policy.predict(obs)
        obs, *_ = env.step(action)
    assert policy.guard_steps.sum() > 0


def test_the_guarded_row_ships_the_seed_best_guarded_on_validation(trained):
    """The guard can make admissible a seed whose own best policy was not: the guarded row
    ships the best guarded seed, whichever seed the unguarded row ships."""
    from baselines.guard_tuning import TuningRow

    (plain,) = leaderboard.agent_entries(QC)
    shipped, other = plain.runs[0], plain.runs[1]
    for run, (a_w, ok) in ((shipped, (0.70, False)), (other, (0.72, True))):
        guarded.write_setting(run, [TuningRow("PPO+guard", None, None, 0.6, 3, 0.0, False),
                                    TuningRow("PPO+guard", SETTING.horizon_s, SETTING.margin,
                                              a_w, 0 if ok else 2, 0.01, ok)], SETTING)
    assert guarded.shipped_guarded_run(plain.runs) == other
    row = leaderboard.agent_entries(QC)[1]
    assert row.name == f"PPO+guard ({other.name} of 3)" and row.runs[0] == other
    assert guarded.validation_key(other) == (False, 0.72)
