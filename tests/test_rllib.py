"""RLlib trains on the batched env: the RLlib example of docs/integrations.md, run with RLlib.

``ray[rllib]`` pins gymnasium 1.2.2, so it is not in the ``dev`` extra; ``.ci/run`` runs the
whole suite a second time in a venv with the ``rllib`` extra, where this test runs.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("ray.rllib", reason="needs the rllib extra (.ci/run's second venv)")

PAGE = Path(__file__).resolve().parents[1] / "docs" / "integrations.md"


def test_the_docs_rllib_example_trains_on_the_vector_env():
    from suspension_env.envs import QuarterCarVectorEnv

    (block,) = [b for b in re.findall(r"```python\n(.*?)```", PAGE.read_text("utf-8"), re.S)
                if "ray.rllib" in b]
    namespace: dict = {}
    exec(compile(block, str(PAGE), "exec"), namespace)
    algo, result = namespace["algo"], namespace["result"]
    try:
        # RLlib vectorised nothing itself: its runner steps the env's own batched core.
        assert isinstance(algo.env_runner.env.unwrapped, QuarterCarVectorEnv)
        assert algo.env_runner.env.unwrapped.num_envs == 4
        stats = result["env_runners"]
        assert stats["num_env_steps_sampled_lifetime"] >= 800
        assert np.isfinite(stats["episode_return_mean"])  # 2 s episodes ended and scored
    finally:
        import ray

        algo.stop()
        ray.shutdown()  # the local Ray RLlib started
