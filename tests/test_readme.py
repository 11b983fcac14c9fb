"""The README's Python example runs as written."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_examples_run():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert blocks
    for block in blocks:
        if "ray.rllib" in block:  # tests/test_rllib.py runs it where RLlib is installed
            continue
        namespace: dict = {}
        exec(compile(block, str(README), "exec"), namespace)
        if "ref" in namespace:  # the reference hardware ran the whole 10 s episode
            assert namespace["ref"]["steps"] == 1000
        if "frame" in namespace:  # the README's picture is the frame the example draws today
            import matplotlib.pyplot as plt
            import numpy as np

            shown = plt.imread(README.parent / "docs" / "side_view.png")[..., :3]
            assert np.abs(namespace["frame"] / 255.0 - shown).mean() < 0.01
