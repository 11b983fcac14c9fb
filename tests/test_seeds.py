"""Several training seeds: the shipped run is chosen on validation, the spread is rliable's IQM."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats

from agents import cli, leaderboard, seeds
from agents.training import TrainedAgent
from suspension_env import evaluation


def _write_curve(run, a_w, contacts):
    run.mkdir(parents=True)
    np.savez(run / "evaluations.npz", timesteps=np.arange(len(a_w), dtype=float),
             a_w=np.array(a_w, dtype=float), endstop_contacts=np.array(contacts, dtype=float),
             rms_acc=np.array(a_w, dtype=float))


def test_iqm_is_the_interquartile_mean_and_its_interval_is_reproducible():
    scores = np.random.default_rng(3).lognormal(size=(3, 9))
    state = np.random.get_state()  # noqa: NPY002 - the function must leave it as it was
    iqm, low, high = seeds.iqm_with_ci(scores)
    after = np.random.get_state()  # noqa: NPY002
    assert all(np.array_equal(a, b) for a, b in zip(state[1:3], after[1:3], strict=True))
    # The IQM: the mean of the middle half of the pooled runs × scenarios (25 % trimmed each
    # side), independently computed by SciPy.
    assert iqm == pytest.approx(scipy.stats.trim_mean(scores.ravel(), 0.25), rel=1e-12)
    assert low < iqm < high
    assert seeds.iqm_with_ci(scores) == (iqm, low, high)
    # One run: nothing to resample, the interval is the point.
    one = seeds.iqm_with_ci(scores[:1])
    assert one[0] == pytest.approx(scipy.stats.trim_mean(scores[0], 0.25)) and one[1:] == (
        one[0], one[0])
    with pytest.raises(ValueError, match="scores must be a finite"):
        seeds.iqm_with_ci(np.array([1.0, np.nan]))


@pytest.mark.parametrize("shape", [(3, 45), (2, 7), (1, 4)])
def test_iqm_and_interval_are_rliables_numbers(shape):
    # The vectorised bootstrap against rliable itself, called as the leaderboard called it
    # before: the same resamples from the same seed, the same trimmed means and percentiles.
    from rliable import library, metrics

    scores = np.random.default_rng(sum(shape)).lognormal(size=shape)
    state = np.random.get_state()  # noqa: NPY002 - rliable resamples with the global one
    try:
        np.random.seed(seeds.BOOTSTRAP_SEED)  # noqa: NPY002
        point, interval = library.get_interval_estimates(
            {"agent": scores}, lambda x: np.array([metrics.aggregate_iqm(x)]),
            reps=seeds.BOOTSTRAP_REPS, confidence_interval_size=seeds.CONFIDENCE)
    finally:
        np.random.set_state(state)  # noqa: NPY002
    expected = (point["agent"][0], *interval["agent"][:, 0])
    assert seeds.iqm_with_ci(scores) == pytest.approx(expected, rel=1e-12, abs=0)


def test_shipped_run_is_best_on_validation_admissible_first(tmp_path, monkeypatch):
    # The kept point of a run is its best in the leaderboard's order; a softer but
    # inadmissible run loses to an admissible one.
    soft = tmp_path / "seed0"
    _write_curve(soft, [0.9, 0.5, 0.7], [0, 3, 0])  # kept: 0.7 (0.5 touched the stops 3x)
    fair = tmp_path / "seed1"
    _write_curve(fair, [0.8, 0.65], [1, 1])
    assert seeds.validation_key(soft, 1) == (False, 0.7)
    assert seeds.validation_key(soft, 5) == (False, 0.5)
    monkeypatch.setattr(evaluation, "reference_metrics",
                        lambda env_id, suite, kwargs: [{"endstop_reference_contacts": 1}])
    assert seeds.shipped_run("suspension/QuarterCar-v0", [soft, fair]) == fair
    monkeypatch.setattr(evaluation, "reference_metrics",
                        lambda env_id, suite, kwargs: [{"endstop_reference_contacts": 0}])
    assert seeds.shipped_run("suspension/QuarterCar-v0", [soft, fair]) == soft
    with pytest.raises(ValueError, match="runs must name"):
        seeds.shipped_run("suspension/QuarterCar-v0", [])


def test_an_agents_seeds_enter_the_leaderboard_as_one_row_with_their_spread(tmp_path,
                                                                            monkeypatch):
    env_id = "suspension/QuarterCar-v0"
    for seed in (4, 5):
        cli.main(["train", "ppo", env_id, "--timesteps", "64", "--n-envs", "1", "--seed",
                  str(seed), "--out", str(tmp_path), "--no-progress", "--evaluations", "1",
                  "--selection-suite", "smoke"])
    monkeypatch.setattr(seeds, "TRAINED_DIR", tmp_path)
    runs = sorted((tmp_path / "ppo" / "QuarterCar-v0").iterdir())
    shipped = seeds.shipped_run(env_id, runs)
    [entry] = leaderboard.agent_entries(env_id)
    assert entry.name == f"PPO ({shipped.name} of 2)" and entry.runs[0] == shipped
    [row] = [r for r in leaderboard.run([env_id], "smoke", names=["passive"], progress=False)
             if r["kind"] == "agent"]
    # Each seed's figures are its own evaluation on the suite, the shipped run's first.
    results = [evaluation.evaluate(TrainedAgent.load(run), env_id, "smoke")
               for run in entry.runs]
    assert row["seeds"] == 2 and row["seed_runs"] == [run.name for run in entry.runs]
    assert row["seed_a_w"] == [r.aggregate["a_w"] for r in results]
    assert row["a_w"] == results[0].aggregate["a_w"]
    ratios = np.stack([seeds.a_w_ratios(r) for r in results])
    assert (row["iqm_a_w_ratio"], row["iqm_a_w_ratio_low"], row["iqm_a_w_ratio_high"]) == (
        seeds.iqm_with_ci(ratios))
    assert "ppo" in leaderboard.seeds_markdown([row]).lower()
