"""Fixtures shared by several test files: simulations too expensive to run twice a session."""

from __future__ import annotations

from typing import Any

import pytest


@pytest.fixture(scope="session")
def seed001_reference_de() -> dict[str, Any]:
    """The passive damper's episode over seed 001's full 30 s run on classes D/E, report seed
    (``reference_episode()``: ``acc`` at every physics substep and ``metrics``).

    The Macpherson strut is integrated substep by substep (RK4), so this one episode costs
    6–18 s; test_reproduce (its end-stop contacts) and test_adaptive_lqg (its RMS) share it.
    """
    from baselines import reproduce

    env = reproduce._macpherson_env(reproduce.FULL, ("D", "E"))
    env.reset(seed=reproduce.REPORT_SEED)
    episode = env.unwrapped.reference_episode()
    episode["acc"].flags.writeable = False  # shared: no test may alter another's input
    return episode
