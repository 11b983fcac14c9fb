"""rl-baselines3-zoo's side of a run: a ``suspension-bench train`` run written in zoo's layout
(:func:`export_run`, for ``python -m rl_zoo3.enjoy``) and the YAML zoo reads
(:func:`zoo_hyperparams`). Reading a zoo run, and loading it as a policy, is
:mod:`agents.run_folder`'s (:func:`~agents.run_folder.read_run`).

Security: a model zip and ``vecnormalize.pkl`` hold pickled Python objects; loading them can
run arbitrary code. Export only run folders you trust.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from agents.residual import RESIDUAL
from agents.run_folder import (
    CONFIG,
    ObservationNormalization,
    history_length,
    read_run,
    zoo_env_name,
)
from agents.shield import SHIELD
from suspension_env.results_io import (
    OutputError,
    check_writable,
    claim_folder,
    write_text_atomic,
)


def export_run(run_dir: Path | str, logs: Path | str) -> Path:
    """Write the ``suspension-bench train`` run ``run_dir`` as a zoo run under the zoo log folder
    ``logs``: ``<logs>/<algo>/<env name>_<n>/`` with the next free ``n``, which
    ``python -m rl_zoo3.enjoy --algo <algo> --env <env id> --gym-packages suspension_env -f
    <logs> --exp-id <n>`` runs. Returns that folder."""
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from suspension_env.wrappers import ObservationHistory

    run = read_run(run_dir)
    if run.layout != "suspension-bench":
        raise ValueError(f"{run.path} is already a zoo run")
    hp, name = run.config["hyperparams"], zoo_env_name(run.env_id)
    if hp.get(RESIDUAL) is not None:
        raise ValueError(f"{run.path} is a residual run (on {hp[RESIDUAL]['controller']}): "
                         "rl-baselines3-zoo cannot run its base controller")
    if hp.get(SHIELD) is not None:
        raise ValueError(f"{run.path} is a shielded run: rl-baselines3-zoo cannot run its "
                         "end-stop guard")
    algo_dir = check_writable(logs, "--out", folder=True) / run.config["algo"]
    args = {"algo": run.config["algo"], "env": run.env_id, "seed": run.config["seed"],
            "env_kwargs": run.env_kwargs or None, "gym_packages": ["suspension_env"]}

    def write(folder: Path) -> list[Path]:
        params = folder / name
        params.mkdir()
        shutil.copyfile(run.model, folder / f"{name}.zip")
        written = [folder / f"{name}.zip",
                   write_text_atomic(params / CONFIG, yaml.safe_dump(hp, sort_keys=True)),
                   write_text_atomic(params / "args.yml", yaml.safe_dump(args, sort_keys=True))]
        if run.normalization is not None:
            import gymnasium as gym

            import suspension_env  # noqa: F401  (registers the ids)

            n_frames = history_length(hp)
            venv = DummyVecEnv([lambda: ObservationHistory(gym.make(run.env_id,
                                                                    **run.env_kwargs),
                                                           n_frames)])
            stats = ObservationNormalization.load(run.normalization)
            norm = VecNormalize(venv, training=False, norm_reward=False,
                                clip_obs=stats.clip_obs, epsilon=stats.epsilon,
                                gamma=hp.get("gamma", 0.99))
            rms = norm.obs_rms
            assert isinstance(rms, RunningMeanStd)  # a Box observation (every env's)
            rms.mean, rms.var = np.array(stats.mean), np.array(stats.var)
            norm.save(str(params / "vecnormalize.pkl"))
            venv.close()
            written.append(params / "vecnormalize.pkl")
        return written

    taken = [int(p.name.rpartition("_")[2]) for p in algo_dir.glob(f"{name}_*")
             if p.name.rpartition("_")[2].isdigit()]
    first = max(taken, default=0) + 1
    for n in range(first, first + 100):  # the next free n: a concurrent export may take one
        final = algo_dir / f"{name}_{n}"
        try:
            out = claim_folder(final, exclusive=True)
        except OutputError as error:
            refused = error
            continue
        with out:
            out.write(write)
        return final
    raise refused


def zoo_hyperparams(algo: str) -> dict[str, dict[str, Any]]:
    """``agents/hyperparams/<algo>.yml`` as rl-baselines3-zoo can read it: every entry without
    the constrained runs' keys (``cost_limit``, ``lagrangian``), which zoo would pass to the
    algorithm's constructor. zoo then trains the same pipeline on the same distribution, but
    without the Lagrangian: it has none."""
    from agents.constrained import COST_LIMIT, LAGRANGIAN
    from agents.run_folder import ALGOS
    from agents.training import HYPERPARAMS_DIR
    from suspension_env.validation import check_choice

    check_choice("algo", algo, ALGOS)
    table = yaml.safe_load((HYPERPARAMS_DIR / f"{algo}.yml").read_text(encoding="utf-8"))
    return {env: {k: v for k, v in entry.items() if k not in (COST_LIMIT, LAGRANGIAN)}
            for env, entry in table.items()}


def main(argv: list[str] | None = None) -> None:
    """``python -m agents.zoo ALGO FILE``: write :func:`zoo_hyperparams` to ``FILE``, for
    rl-baselines3-zoo's ``-conf``."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m agents.zoo", description=(
        "Write the project's hyperparameters for ALGO without the constrained runs' keys, as "
        "rl-baselines3-zoo's -conf file."))
    parser.add_argument("algo", choices=("ppo", "sac"))
    parser.add_argument("file", type=Path)
    args = parser.parse_args(argv)
    path = write_text_atomic(args.file, yaml.safe_dump(zoo_hyperparams(args.algo),
                                                       sort_keys=False))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
