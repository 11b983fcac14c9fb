"""A seventh env needs nothing but its own module: registration, suites, baselines, leaderboard.

A temporary module (written under ``tmp_path``, imported from ``sys.path``) declares a trivial
variant of the semi-active quarter car — a spring 20 % softer and its own suite — and registers
it through the public route, :func:`suspension_env.register_env`. Everything that iterates over
the registered ids must then offer it, from its declaration and its controller spec alone.
"""

from __future__ import annotations

import importlib
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env import evaluation

NEW_ID = "test/SoftQuarterCarSemiActive-v0"
REPO = Path(__file__).resolve().parents[1]

MODULE = textwrap.dedent(f'''
    """A quarter car with a spring 20 % softer than Jeong et al. 2022's, semi-active damper."""

    import dataclasses

    from suspension_env.envs.definitions import QuarterCarSemiActiveDefinition
    from suspension_env.envs.quarter_car import (
        QuarterCarSemiActiveEnv,
        QuarterCarSemiActiveVectorEnv,
    )
    from suspension_env.plants.quarter_car import QuarterCarParams
    from suspension_env.registration import EnvDeclaration, ScenarioGrid

    SOFT = dataclasses.replace(QuarterCarParams(), k_s=0.8 * QuarterCarParams().k_s)


    class SoftDefinition(QuarterCarSemiActiveDefinition):
        env_id = "{NEW_ID}"


    class SoftEnv(QuarterCarSemiActiveEnv):
        definition_type = SoftDefinition


    class SoftVectorEnv(QuarterCarSemiActiveVectorEnv):
        definition_type = SoftDefinition


    ENV_SPECS = (
        EnvDeclaration(
            id="{NEW_ID}",
            entry_point=f"{{__name__}}:SoftEnv",
            vector_entry_point=f"{{__name__}}:SoftVectorEnv",
            suites=(ScenarioGrid(("B", "C"), (50.0,), seeds_per_cell=2),
                    ScenarioGrid(("bump",), (25.0,), seed_offset=100, duration_s=4.0)),
            kwargs={{"params": SOFT}}),
    )
''')


def _tree_state() -> str:
    """Every tracked file's content hash and every untracked file outside ``tmp_path``."""
    out = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=REPO,
                         capture_output=True, text=True, check=True).stdout
    diff = subprocess.run(["git", "diff", "HEAD"], cwd=REPO, capture_output=True, text=True,
                          check=True).stdout
    return out + diff


@pytest.fixture()
def soft_env(tmp_path, monkeypatch):
    """The variant's module in ``tmp_path``, registered publicly; removed again afterwards."""
    before = _tree_state()
    (tmp_path / "soft_quarter_car.py").write_text(MODULE)
    monkeypatch.syspath_prepend(str(tmp_path))
    module = importlib.import_module("soft_quarter_car")
    (declaration,) = module.ENV_SPECS
    suspension_env.register_env(declaration)
    try:
        yield module
    finally:
        suspension_env.unregister_env(NEW_ID)
        sys.modules.pop("soft_quarter_car", None)
        assert _tree_state() == before  # nothing outside the temporary module was edited


def test_a_seventh_env_is_its_own_module(soft_env):
    import agents.leaderboard
    import baselines

    assert NEW_ID in suspension_env.ENV_IDS
    assert suspension_env.ENV_IDS[:6] == tuple(
        d.id for m in ("tractor_cabin", "macpherson_strut", "quarter_car", "full_car")
        for d in importlib.import_module(f"suspension_env.envs.{m}").ENV_SPECS)

    # gym.make steps it, with the declared default parameters (the softer spring).
    env = gym.make(NEW_ID, duration_s=0.1)
    obs, _ = env.reset(seed=0)
    obs, reward, *_ = env.step(env.action_space.sample())
    assert np.all(np.isfinite(obs)) and np.isfinite(reward)
    spec = suspension_env.controller_spec(env)
    assert spec.env_id == NEW_ID and spec.params.k_s == pytest.approx(0.8 * 35_000.0)
    vec = gym.make_vec(NEW_ID, num_envs=2, vectorization_mode="vector_entry_point",
                       duration_s=0.1)
    vec.reset(seed=0)
    vec.step(np.zeros((2, 1)))

    # Its suites are the declared blocks (seeds from the suite starts, as every env's).
    test = evaluation.get_suite(NEW_ID, "test")
    assert [(s.road, s.speed_kmh, s.seed, s.duration_s) for s in test.scenarios] == [
        ("B", 50.0, 10_000, 10.0), ("B", 50.0, 10_001, 10.0), ("C", 50.0, 10_002, 10.0),
        ("C", 50.0, 10_003, 10.0), ("bump", 25.0, 10_100, 4.0)]
    assert evaluation.get_suite(NEW_ID, "validation").scenarios[0].seed == 50_000
    smoke = evaluation.get_suite(NEW_ID, "smoke")
    assert [(s.road, s.speed_kmh, s.seed, s.duration_s) for s in smoke.scenarios] == [
        ("C", 50.0, 90_000, 2.0)]

    # The baselines that apply follow from its spec: the semi-active quarter car's family,
    # not the active car's passive or LQ designs, nor another paper's tuned controllers.
    shipped = "suspension/QuarterCarSemiActive-v0"
    for observation in ("sensors", "state"):
        for mode in (None, "damping", "force"):
            assert baselines.available(NEW_ID, observation, mode) == baselines.available(
                shipped, observation, mode)
    offered = baselines.available(NEW_ID)
    assert {"constant", "skyhook", "skyhook_on_off", "groundhook", "hybrid"} <= set(offered)
    assert "passive" not in offered and not any(n.startswith("LQ") for n in offered)

    rows = agents.leaderboard.run([NEW_ID], "smoke", progress=False)
    assert {r["controller"] for r in rows} == set(offered) | {
        f"{n} (state)" for n in baselines.available(NEW_ID, "state") if n not in offered}
    assert all(r["env_id"] == NEW_ID and r["suite"] == "smoke" and r["scenarios"] == 1
               for r in rows)
    assert all(r["kind"] == "baseline" for r in rows)  # no trained agent of this env
    assert sorted(r["rank"] for r in rows if r["admissible"]) == list(
        range(1, sum(r["admissible"] for r in rows) + 1))
    json.dumps(rows)


def test_the_registration_is_removed_again(soft_env):
    suspension_env.unregister_env(NEW_ID)
    try:
        assert NEW_ID not in suspension_env.ENV_IDS and NEW_ID not in gym.registry
        with pytest.raises(ValueError, match="env_id must be one of"):
            evaluation.get_suite(NEW_ID, "smoke")
    finally:
        suspension_env.register_env(soft_env.ENV_SPECS[0])  # the fixture removes it


def test_declarations_are_checked_with_the_accepted_values():
    from suspension_env import EnvDeclaration, ScenarioGrid

    with pytest.raises(ValueError, match="registered already"):
        suspension_env.register_env(EnvDeclaration(
            id="suspension/QuarterCar-v0", entry_point="x:Y", suites=()))
    with pytest.raises(ValueError, match=r"ScenarioGrid\.roads must be a non-empty tuple"):
        ScenarioGrid((), (40.0,))
    with pytest.raises(ValueError, match="seeds_per_cell must be an integer >= 1"):
        ScenarioGrid(("A",), (40.0,), seeds_per_cell=0)
    with pytest.raises(ValueError, match="'module:Class'"):
        EnvDeclaration(id="test/X-v0", entry_point="no_colon")
    with pytest.raises(ValueError, match="namespaced id"):
        EnvDeclaration(id="X-v0", entry_point="x:Y")


def test_an_env_without_suites_is_refused_by_name():
    decl = suspension_env.EnvDeclaration(
        id="test/NoSuites-v0", entry_point="suspension_env.envs.quarter_car:QuarterCarEnv")
    suspension_env.register_env(decl)
    try:
        with pytest.raises(ValueError, match=r"test/NoSuites-v0.*declares no evaluation suites"):
            evaluation.get_suite("test/NoSuites-v0", "test")
    finally:
        suspension_env.unregister_env("test/NoSuites-v0")
    with pytest.raises(ValueError, match="env_id must be one of"):
        evaluation.get_suite("suspension/Unknown-v0")
