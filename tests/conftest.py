"""Fixtures shared by several test files: simulations too expensive to run twice a session."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import pinned_figures
import pytest


def sohn2004_run_env(classes: tuple[str, str]) -> gym.Env:
    """Sohn et al. 2004's Sect. 5 run as ``reproduce`` drives it: 30 s paved → unpaved → paved at
    60 km/h on ISO classes ``classes``, the CVD commanded in force."""
    return gym.make("suspension/Macpherson-v0", road="paved_unpaved", speed_kmh=60.0,
                    duration_s=30.0, action_mode="force", paved_unpaved_classes=classes)


@pytest.fixture(scope="session")
def sohn2004_reference_de() -> dict[str, Any]:
    """The passive damper's episode over Sohn et al. 2004's full 30 s run on classes D/E, report
    seed (``reference_episode()``: ``acc`` at every physics substep and ``metrics``).

    The Macpherson strut is integrated substep by substep (RK4), so this one episode costs
    6–18 s; test_reproduce (its end-stop contacts) and test_adaptive_lqg (its RMS) share it.
    """
    from baselines import reproduce

    env = sohn2004_run_env(("D", "E"))
    env.reset(seed=reproduce.REPORT_SEED)
    episode = env.unwrapped.reference_episode()
    episode["acc"].flags.writeable = False  # shared: no test may alter another's input
    return episode


@pytest.fixture(scope="session")
def reproduce_quick_report(tmp_path_factory) -> tuple[Path, dict[str, Any], str]:
    """``suspension-bench reproduce --quick`` run once a session: its output folder, its flat
    JSON and what it printed (test_reproduce reads the files, test_frozen_figures the pin)."""
    out = tmp_path_factory.mktemp("reproduction")
    data, printed = pinned_figures.reproduce_quick(out)
    return out, data, printed


@pytest.fixture(scope="session")
def smoke_leaderboard() -> list[dict[str, Any]]:
    """The smoke-suite leaderboard rows of every baseline on every env, once a session."""
    return pinned_figures.leaderboard_rows("smoke", agents=False)


@pytest.fixture(scope="session")
def shipped_agents_smoke() -> dict[str, dict[str, Any]]:
    """Every shipped run evaluated once a session on its env's smoke suite, by run name
    (``<algo>/<env>/<seed>``)."""
    return pinned_figures.shipped_agents_smoke()
