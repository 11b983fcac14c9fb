"""Shipping a trained run under ``agents/trained/`` (:data:`agents.seeds.TRAINED_DIR`).

A shipped run is the run folder ``suspension-bench train`` wrote, with one change that keeps
the folder of every shipped agent small: the optimiser states in ``model.zip`` (Adam's two
moment estimates per weight, about two thirds of a PPO zip) are replaced by those of a fresh
optimiser with the same settings. The policy's weights, and so every action and every figure
of the run, are unchanged; ``PPO.load`` / ``SAC.load`` (and rl-baselines3-zoo) still read the
zip; only training *continued* from it restarts Adam's moments, as a new optimiser would.

``python -m agents.shipping KIND RUN_DIR ... [--group NAME]`` copies each run to
``agents/trained/KIND/<env>/[NAME/]seed<S>`` (:data:`agents.seeds.AGENT_KINDS`; a group folder
for a second agent of one kind on an env, :data:`agents.seeds.TRAINED_DIR`),
``--slim-shipped`` slims the runs already shipped in place.
"""

from __future__ import annotations

import argparse
import io
import shutil
import sys
import zipfile
from collections.abc import Sequence
from pathlib import Path

import torch

from agents.run_folder import RunFolderError, check_run, read_run
from agents.seeds import AGENT_KINDS, TRAINED_DIR, run_folders
from suspension_env.results_io import write_file_atomic, write_folder_atomic
from suspension_env.validation import check_choice


def _fresh_optimizer_state(data: bytes) -> bytes:
    """A saved optimiser ``state_dict`` with its per-weight state dropped (its settings,
    ``param_groups``, kept): what a new optimiser of those settings saves."""
    state = torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)
    out = io.BytesIO()
    torch.save({"state": {}, "param_groups": state["param_groups"]}, out)
    return out.getvalue()


def slim_model(path: Path) -> Path:
    """Rewrite the SB3 zip ``path`` with fresh optimiser states (module doc), atomically;
    every other member byte for byte."""
    with zipfile.ZipFile(path) as source:
        members = [(info, source.read(info)) for info in source.infolist()]

    def write(tmp: str) -> None:
        with zipfile.ZipFile(tmp, "w") as target:
            for info, data in members:
                slim = info.filename.endswith("optimizer.pth")
                target.writestr(info, _fresh_optimizer_state(data) if slim else data)

    return write_file_atomic(path, write, ".zip")


def ship(run_dir: Path, kind: str, trained_dir: Path = TRAINED_DIR,
         force: bool = False, group: str | None = None) -> Path:
    """Copy the finished run ``run_dir`` to ``trained_dir/kind/<env>/[group/]seed<S>`` with a
    slim model (module doc); returns that folder. ``RunFolderError`` for a run that is not
    one."""
    check_choice("kind", kind, AGENT_KINDS)
    if group is not None and (not group or group.startswith(("seed", ".")) or "/" in group):
        raise ValueError(f"group must be a folder name (no '/') not starting with 'seed' or "
                         f"'.', got {group!r}")
    run = read_run(run_dir)
    check_run(run)
    if run.layout != "suspension-bench":
        raise RunFolderError(f"run folder {run.path}: only suspension-bench runs ship")
    final = Path(trained_dir, kind, run.env_id.split("/")[1], *([group] if group else ()),
                 f"seed{run.config['seed']}")

    def fill(folder: Path) -> list[Path]:
        for item in sorted(Path(run.path).iterdir()):
            if item.is_file() and not item.name.startswith("."):
                shutil.copy2(item, folder / item.name)
        slim_model(folder / "model.zip")
        return sorted(folder.iterdir())

    write_folder_atomic(final, fill, force=force, exclusive=True)
    return final


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m agents.shipping", description=(
        "Ship finished runs under agents/trained/KIND/<env>/[GROUP/]seed<S>, their optimiser "
        "states reset (the policies unchanged), or slim the runs already shipped."))
    parser.add_argument("kind", nargs="?", choices=AGENT_KINDS)
    parser.add_argument("runs", nargs="*", type=Path)
    parser.add_argument("--force", action="store_true", help="replace a shipped run")
    parser.add_argument("--group", help="a group folder for a second agent of KIND on the "
                        "env (e.g. the base of a second residual PPO)")
    parser.add_argument("--slim-shipped", action="store_true",
                        help="reset the optimiser states of every run already shipped")
    args = parser.parse_args(argv)
    if args.slim_shipped:
        for model in (run / "model.zip" for run in run_folders()):
            before = model.stat().st_size
            slim_model(model)
            print(f"{model.parent}: {before} -> {model.stat().st_size} bytes", flush=True)
    elif args.kind is None or not args.runs:
        parser.error("give KIND and at least one RUN_DIR, or --slim-shipped")
    for run in args.runs:
        final = ship(run, args.kind, force=args.force, group=args.group)
        print(f"shipped {run} as {final}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
