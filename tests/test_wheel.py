"""The wheel a researcher installs: what it contains, and that it works outside the repository.

Slow (a build and a fresh virtual environment, a few minutes): ``.ci/run`` runs it.
"""

from __future__ import annotations

import json
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(*argv: str | Path, cwd: Path) -> str:
    done = subprocess.run([str(a) for a in argv], cwd=cwd, capture_output=True, text=True,
                          timeout=1500)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout


@pytest.mark.slow
def test_wheel_contents_and_a_leaderboard_from_a_fresh_venv(tmp_path):
    _run(sys.executable, "-m", "build", "--wheel", "--outdir", tmp_path / "dist", ROOT,
         cwd=tmp_path)
    (wheel,) = (tmp_path / "dist").glob("suspension_env-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for required in ("suspension_env/py.typed", "agents/hyperparams/ppo.yml",
                     "agents/hyperparams/sac.yml",
                     "agents/trained/ppo/QuarterCar-v0/seed0/model.zip",
                     "agents/trained/sac/FullCar-v0/seed2/normalization.npz",
                     "agents/trained/sac/QuarterCar-v0/seed2/guard.yml",
                     "agents/trained/sac/QuarterCar-v0/seed2/guard-rough.yml",
                     # a second agent of a kind, in its group folder (agents/seeds.py)
                     "agents/trained/ppo-residual/Macpherson-v0/skyhook_on_off/seed1/"
                     "model.zip",
                     "agents/trained/ppo-residual/TractorCabin-v0/shield/seed2/guard.yml"):
        assert required in names, required
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    assert sum(n.startswith("agents/trained/") and n.endswith("/model.zip")
               for n in names) >= 36

    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    python = env_dir / "bin" / "python"
    _run(python, "-m", "pip", "install", "-q", f"{wheel}[rl]", cwd=tmp_path)
    out = tmp_path / "board"
    _run(env_dir / "bin" / "suspension-bench", "leaderboard", "--env",
         "suspension/QuarterCar-v0", "--suite", "smoke", "--out", out, "--json",
         tmp_path / "rows.json", cwd=tmp_path)  # outside the repository
    rows = json.loads((tmp_path / "rows.json").read_text())
    agents = sorted(r["controller"].split()[0] for r in rows if r["kind"] == "agent")
    # Each shipped agent's row (PPO, SAC, the residual PPO on the passive car) and its guarded
    # rows (the guards tuned beside the run, guard.yml and guard-rough.yml).
    assert agents == ["PPO", "PPO+guard", "PPO+guard-rough", "SAC", "SAC+guard",
                      "SAC+guard-rough", "passive+PPO", "passive+PPO+guard",
                      "passive+PPO+guard-rough"] and all(
        r["seeds"] == 3 for r in rows if r["kind"] == "agent")
    assert "passive" in {r["controller"] for r in rows}
    assert (out / "leaderboard.md").is_file()
