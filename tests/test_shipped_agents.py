"""The trained agents shipped under agents/trained/: complete, small, loadable, deterministic."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

import pinned_figures
import pytest
import yaml

import suspension_env
from agents import leaderboard, seeds, training
from agents.residual import load_policy
from baselines.frozen_figures import differences
from suspension_env import evaluation

RUNS = pinned_figures.shipped_runs()


#: The preview cars (issue 23, docs/preview.md) ship what that round's budget trained: one
#: constrained PPO run on the quarter car.
PREVIEW_SHIPPED = {("ppo", "QuarterCarPreview-v0", "seed0")}
PREVIEW_IDS = ("suspension/QuarterCarPreview-v0", "suspension/FullCarPreview-v0")


#: The envs with a residual PPO (agents/residual.py, docs/training.md): every env but the full
#: active car, where PPO and SAC already beat every classical law; on QuarterCar-v0 it corrects
#: the passive car, the one classical controller within the end-stop bar on rougher roads.
RESIDUAL_IDS = tuple(i for i in suspension_env.ENV_IDS if i != "suspension/FullCar-v0")


#: A second residual PPO, in a group folder (agents/seeds.py): on Macpherson-v0 the on-off
#: skyhook reading the state, the one classical law there that keeps to the end-stop bar on
#: the rougher roads (docs/generalisation.md); on the tractor and FullCarSemiActive-v0 the
#: correction of LQG and skyhook trained and scored through the end-stop guard
#: (agents/shield.py).
GROUPED_SHIPPED = {("ppo-residual", env, group, f"seed{seed}") for seed in range(3)
                   for env, group in (("Macpherson-v0", "skyhook_on_off"),
                                      ("TractorCabin-v0", "shield"),
                                      ("FullCarSemiActive-v0", "shield"))}


def test_a_ppo_a_sac_and_a_residual_agent_ship_for_every_env():
    shipped = {run.relative_to(seeds.TRAINED_DIR).parts for run in RUNS}
    expected = {(algo, env_id.split("/")[1], f"seed{seed}") for algo in ("ppo", "sac")
                for env_id in suspension_env.ENV_IDS if env_id not in PREVIEW_IDS
                for seed in range(3)}
    residual = {("ppo-residual", env_id.split("/")[1], f"seed{seed}")
                for env_id in RESIDUAL_IDS for seed in range(3)}
    # three training seeds each (docs/training.md); the preview cars: PREVIEW_SHIPPED
    assert shipped == expected | PREVIEW_SHIPPED | residual | GROUPED_SHIPPED


def test_the_shipped_folder_is_under_10_mb():
    size = sum(f.stat().st_size for f in seeds.TRAINED_DIR.rglob("*") if f.is_file())
    assert size < 10 * 2**20


@pytest.mark.parametrize("run", RUNS, ids=pinned_figures.run_key)
def test_shipped_agent_records_its_command_and_evaluates_to_its_pinned_figures(
        run: Path, shipped_agents_smoke):
    """Loaded and evaluated once a session (conftest.py), each run gives the smoke-suite
    figures pinned in tests/data/shipped_agents_smoke.json, to the bit: loading and evaluating
    are deterministic across sessions, not only within one."""
    config = yaml.safe_load((run / "config.yml").read_text())
    env_id = config["env_id"]
    assert config["command"].startswith(f"suspension-bench train {config['algo']} {env_id}")
    assert run.relative_to(seeds.TRAINED_DIR).parts[1] == env_id.split("/")[1]
    pinned = json.loads(pinned_figures.path("shipped_agents_smoke").read_text())
    key = pinned_figures.run_key(run)
    moved = differences(pinned[key], shipped_agents_smoke[key], rel=pinned_figures.REL)
    assert not moved, pinned_figures.report("shipped_agents_smoke", moved)


#: One run per algorithm, on the fastest env to train, is retrained in CI (.ci/run): PPO's
#: 600k steps and the two test-suite evaluations took 7-15 min on this 2-core machine beside
#: other work (about 4 min alone); every shipped run at once would not fit CI's 90 minutes.
#: PPO's runs were trained on today's roads with the YAML's command (issue 21; this check
#: passed in 7 min 19 s). SAC's shipped runs were not retrained: their check waits for them.
NOT_RETRAINED: dict[str, str] = {
    "sac": "SAC's shipped runs predate the YAML's training distribution and cost_limit: their "
           "command trains another run until they are retrained"}
RETRAINED = [pytest.param(run, id=pinned_figures.run_key(run),
                          marks=pytest.mark.skip(reason=NOT_RETRAINED[algo])
                          if algo in NOT_RETRAINED else ())
             for algo in training.ALGOS
             for run in [seeds.TRAINED_DIR / algo / "QuarterCar-v0" / "seed0"]] + [
    # the quickest residual run (200k steps; this check passed in 1 min 29 s here)
    pytest.param(seeds.TRAINED_DIR / "ppo-residual" / "QuarterCarSemiActive-v0" / "seed0",
                 id="ppo-residual/QuarterCarSemiActive-v0/seed0")]


@pytest.mark.slow
@pytest.mark.parametrize("run", RETRAINED)
def test_retraining_a_shipped_run_with_its_command_reproduces_its_test_a_w(run: Path, tmp_path):
    """The run's recorded command, run again, gives a policy within 1 % of the shipped one's
    test-suite a_w (minutes per run: slow)."""
    from agents import cli

    config = yaml.safe_load((run / "config.yml").read_text())
    argv = [*shlex.split(config["command"])[1:], "--out", str(tmp_path), "--no-progress"]
    cli.main(argv)
    # the run folder's name: seed<S>, with the digest of --params where they were given
    (again,) = (tmp_path / config["algo"] / run.parts[-2]).iterdir()
    kwargs = leaderboard.scoring_env_kwargs(config["hyperparams"].get("env_kwargs"))
    shipped, retrained = (evaluation.evaluate(
        None, config["env_id"], "test", env_kwargs=kwargs,
        make_policy=lambda env, r=r: load_policy(r, env)).aggregate["a_w"] for r in (run, again))
    assert retrained == pytest.approx(shipped, rel=0.01)
