"""rl-baselines3-zoo's run layout, read and written, so runs go both ways between the two.

A zoo run (``python -m rl_zoo3.train --algo ppo --env suspension/QuarterCar-v0 --gym-packages
suspension_env -conf agents/hyperparams/ppo.yml``) is the folder ``<logs>/<algo>/<env name>_<n>/``
(the env name is the id with ``/`` replaced by ``-``) holding the final model ``<env name>.zip``
and, in its subfolder ``<env name>/``, ``config.yml`` (the hyperparameters), ``args.yml`` (the
command line: algorithm, env id, seed, env arguments) and ``vecnormalize.pkl`` (the
normalisation statistics, a pickle). :func:`read_run` reads such a folder (or one of
``suspension-bench train``) for :meth:`agents.training.TrainedAgent.load` and the leaderboard;
:func:`export_run` writes a ``suspension-bench train`` run in zoo's layout for
``python -m rl_zoo3.enjoy``.

Security: a model zip and ``vecnormalize.pkl`` hold pickled Python objects; loading them can
run arbitrary code. Read only run folders you trust.
"""

from __future__ import annotations

import pickle
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from suspension_env.results_io import (
    OutputError,
    check_writable,
    claim_folder,
    write_text_atomic,
)

#: ``suspension-bench train``'s files in a run folder.
CONFIG, MODEL, NORMALIZATION = "config.yml", "model.zip", "normalization.npz"


class _ZooLoader(yaml.SafeLoader):
    """A safe YAML loader that also reads the ``OrderedDict`` zoo's config files are dumped as,
    and nothing else a safe loader would refuse."""


def _ordered_dict(loader: yaml.SafeLoader, node: yaml.Node) -> dict[str, Any]:
    (pairs,) = loader.construct_sequence(node, deep=True)
    return dict(pairs)


_ZooLoader.add_constructor("tag:yaml.org,2002:python/object/apply:collections.OrderedDict",
                           _ordered_dict)


def zoo_env_name(env_id: str) -> str:
    """zoo's folder name for an env id (``huggingface_sb3.EnvironmentName``)."""
    return env_id.replace("/", "-")


@dataclass(frozen=True)
class RunFolder:
    """A trained run on disk, in either layout.

    ``config`` has at least ``algo``, ``env_id``, ``seed`` and ``hyperparams`` (with the run's
    ``env_kwargs``); ``normalization`` is ``normalization.npz`` (data) or zoo's
    ``vecnormalize.pkl`` (a pickle), ``None`` without observation normalisation."""

    path: Path
    layout: str  # "suspension-bench" or "rl-zoo3"
    config: dict[str, Any]
    model: Path
    normalization: Path | None

    @property
    def env_id(self) -> str:
        return str(self.config["env_id"])

    @property
    def env_kwargs(self) -> dict[str, Any]:
        return dict(self.config["hyperparams"].get("env_kwargs") or {})


def read_run(path: Path | str) -> RunFolder:
    """The run folder ``path``: ``suspension-bench train``'s (``config.yml``, ``model.zip``)
    or rl-baselines3-zoo's (see the module doc); ``FileNotFoundError`` for anything else."""
    path = Path(path)
    if (path / CONFIG).is_file():
        config = yaml.safe_load((path / CONFIG).read_text(encoding="utf-8"))
        normalization = path / NORMALIZATION if config["hyperparams"].get("normalize") else None
        return _checked(RunFolder(path, "suspension-bench", config, path / MODEL, normalization))
    params = [p.parent for p in sorted(path.glob("*/args.yml")) if (p.parent / CONFIG).is_file()]
    if len(params) == 1:
        args = _read_zoo_yaml(params[0] / "args.yml")
        hp = _read_zoo_yaml(params[0] / CONFIG)
        hp["env_kwargs"] = args.get("env_kwargs") or hp.get("env_kwargs") or {}  # zoo's order
        config = {"algo": args["algo"], "env_id": args["env"], "seed": args["seed"],
                  "hyperparams": hp, "layout": "rl-zoo3"}
        normalization = params[0] / "vecnormalize.pkl" if hp.get("normalize") else None
        return _checked(RunFolder(path, "rl-zoo3", config, path / f"{params[0].name}.zip",
                                  normalization))
    raise FileNotFoundError(f"{path} is not a run folder: neither suspension-bench train's "
                            f"({CONFIG}, {MODEL}) nor rl-baselines3-zoo's (<env name>/args.yml, "
                            "<env name>/config.yml, <env name>.zip)")


def _read_zoo_yaml(path: Path) -> dict[str, Any]:
    return yaml.load(path.read_text(encoding="utf-8"), Loader=_ZooLoader)  # a safe loader


def _checked(run: RunFolder) -> RunFolder:
    missing = [p for p in (run.model, run.normalization) if p is not None and not p.is_file()]
    if missing:
        raise FileNotFoundError(f"run folder {run.path} lacks {', '.join(map(str, missing))}")
    return run


def load_zoo_normalization(path: Path) -> Any:
    """zoo's ``vecnormalize.pkl``: an unpickled ``VecNormalize`` without its env (see the
    module's security note)."""
    with open(path, "rb") as f:
        return pickle.load(f)


def export_run(run_dir: Path | str, logs: Path | str) -> Path:
    """Write the ``suspension-bench train`` run ``run_dir`` as a zoo run under the zoo log folder
    ``logs``: ``<logs>/<algo>/<env name>_<n>/`` with the next free ``n``, which
    ``python -m rl_zoo3.enjoy --algo <algo> --env <env id> --gym-packages suspension_env -f
    <logs> --exp-id <n>`` runs. Returns that folder."""
    import numpy as np
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from agents.training import ObservationNormalization, history_length
    from suspension_env.wrappers import ObservationHistory

    run = read_run(run_dir)
    if run.layout != "suspension-bench":
        raise ValueError(f"{run.path} is already a zoo run")
    hp, name = run.config["hyperparams"], zoo_env_name(run.env_id)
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
            norm.obs_rms.mean, norm.obs_rms.var = np.array(stats.mean), np.array(stats.var)
            norm.save(params / "vecnormalize.pkl")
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
