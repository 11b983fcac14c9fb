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

import json
import pickle
import shutil
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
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


class RunFolderError(ValueError):
    """A run folder that cannot be loaded; the message names the folder and what is wrong."""


def read_run(path: Path | str) -> RunFolder:
    """The run folder ``path``: ``suspension-bench train``'s (``config.yml``, ``model.zip``)
    or rl-baselines3-zoo's (see the module doc); ``FileNotFoundError`` for anything else,
    :class:`RunFolderError` for a config that is not a mapping with the keys a run needs."""
    path = Path(path)
    if (path / CONFIG).is_file():
        config = _read_mapping(path, path / CONFIG, yaml.SafeLoader,
                               ("algo", "env_id", "seed", "hyperparams"))
        if not isinstance(config["hyperparams"], dict):
            raise RunFolderError(f"run folder {path}: {CONFIG}'s hyperparams must be a mapping")
        normalization = path / NORMALIZATION if config["hyperparams"].get("normalize") else None
        return _checked(RunFolder(path, "suspension-bench", config, path / MODEL, normalization))
    params = [p.parent for p in sorted(path.glob("*/args.yml")) if (p.parent / CONFIG).is_file()]
    if len(params) == 1:
        args = _read_mapping(path, params[0] / "args.yml", _ZooLoader, ("algo", "env", "seed"))
        hp = _read_mapping(path, params[0] / CONFIG, _ZooLoader, ())
        hp["env_kwargs"] = args.get("env_kwargs") or hp.get("env_kwargs") or {}  # zoo's order
        config = {"algo": args["algo"], "env_id": args["env"], "seed": args["seed"],
                  "hyperparams": hp, "layout": "rl-zoo3"}
        normalization = params[0] / "vecnormalize.pkl" if hp.get("normalize") else None
        return _checked(RunFolder(path, "rl-zoo3", config, path / f"{params[0].name}.zip",
                                  normalization))
    raise FileNotFoundError(f"{path} is not a run folder: neither suspension-bench train's "
                            f"({CONFIG}, {MODEL}) nor rl-baselines3-zoo's (<env name>/args.yml, "
                            "<env name>/config.yml, <env name>.zip)")


def _read_mapping(run: Path, path: Path, loader: type, keys: tuple[str, ...]) -> dict[str, Any]:
    """The YAML mapping in ``path`` (a safe ``loader``) holding ``keys``, else
    :class:`RunFolderError` naming the run folder ``run``."""
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=loader)  # a safe loader
    except (yaml.YAMLError, UnicodeDecodeError) as error:
        raise RunFolderError(f"run folder {run}: {path.name} is not valid YAML "
                             f"({str(error).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise RunFolderError(f"run folder {run}: {path.name} must be a mapping, got "
                             f"{type(data).__name__}")
    missing = [k for k in keys if k not in data]
    if missing:
        raise RunFolderError(f"run folder {run}: {path.name} lacks {', '.join(missing)}")
    return data


def _checked(run: RunFolder) -> RunFolder:
    missing = [p for p in (run.model, run.normalization) if p is not None and not p.is_file()]
    if missing:
        raise FileNotFoundError(f"run folder {run.path} lacks {', '.join(map(str, missing))}")
    return run


def check_run(run: RunFolder) -> None:
    """:class:`RunFolderError` naming the folder unless its files belong together: a readable
    stable-baselines3 zip (every member passes its CRC check), an algorithm and a registered
    env id whose observation (times the history) and action sizes are the model's, and
    normalisation statistics of the model's observation size, finite. It unpickles nothing
    but zoo's ``vecnormalize.pkl``, as loading the run would (see the module's security
    note)."""
    import gymnasium as gym

    import suspension_env
    from agents.training import ALGOS, history_length

    def refuse(what: str) -> RunFolderError:
        return RunFolderError(f"run folder {run.path}: {what}")

    if run.config["algo"] not in ALGOS:
        raise refuse(f"algo must be one of {ALGOS}, got {run.config['algo']!r}")
    if run.env_id not in suspension_env.ENV_IDS:
        raise refuse(f"env_id {run.env_id!r} is not a registered env (one of "
                     f"{', '.join(suspension_env.ENV_IDS)})")
    observed, acted = _model_spaces(run.model, refuse)
    try:
        n_frames = history_length(run.config["hyperparams"])
        with gym.make(run.env_id, **run.env_kwargs) as env:
            expected = (env.observation_space.shape[0] * n_frames,), env.action_space.shape
    except (TypeError, ValueError) as error:
        raise refuse(f"its env or env_kwargs are refused: {error}") from None
    if (observed, acted) != expected:
        raise refuse(f"the model observes {observed} and acts {acted}, but {run.env_id} with "
                     f"the config's env_kwargs and a {n_frames}-frame history observes "
                     f"{expected[0]} and acts {expected[1]}: the config and the model are "
                     "not from one run")
    if run.normalization is not None:
        mean, var = _normalization_statistics(run, refuse)
        if mean.shape != observed or var.shape != observed:
            raise refuse(f"{run.normalization.name} holds statistics of shape {mean.shape}, "
                         f"the model observes {observed}")
        if not (np.all(np.isfinite(mean)) and np.all(np.isfinite(var)) and np.all(var >= 0)):
            raise refuse(f"{run.normalization.name} holds non-finite or negative statistics")


def _model_spaces(model: Path, refuse: Any) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """The observation and action shapes an SB3 zip records (its ``data`` JSON)."""
    try:
        with zipfile.ZipFile(model) as archive:
            bad = archive.testzip()
            data = None if bad else json.loads(archive.read("data"))
    except (zipfile.BadZipFile, OSError, KeyError, ValueError, EOFError) as error:
        raise refuse(f"{model.name} is not a readable stable-baselines3 model "
                     f"({type(error).__name__}: {error})") from None
    if bad:
        raise refuse(f"{model.name} is corrupted: its member {bad!r} fails the CRC check")
    try:
        return (tuple(data["observation_space"]["_shape"]),
                tuple(data["action_space"]["_shape"]))
    except (KeyError, TypeError):
        raise refuse(f"{model.name} records no observation or action space") from None


def _normalization_statistics(run: RunFolder, refuse: Any) -> tuple[np.ndarray, np.ndarray]:
    """The observation mean and variance of the run's normalisation file."""
    try:
        if run.layout == "suspension-bench":
            from agents.training import ObservationNormalization

            stats = ObservationNormalization.load(run.normalization)
            return np.asarray(stats.mean), np.asarray(stats.var)
        norm = load_zoo_normalization(run.normalization)
        return np.asarray(norm.obs_rms.mean), np.asarray(norm.obs_rms.var)
    except Exception as error:  # a damaged file fails anywhere in numpy's or pickle's reader
        raise refuse(f"{run.normalization.name} cannot be read ({type(error).__name__}: "
                     f"{error})") from None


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


def zoo_hyperparams(algo: str) -> dict[str, dict[str, Any]]:
    """``agents/hyperparams/<algo>.yml`` as rl-baselines3-zoo can read it: every entry without
    the constrained runs' keys (``cost_limit``, ``lagrangian``), which zoo would pass to the
    algorithm's constructor. zoo then trains the same pipeline on the same distribution, but
    without the Lagrangian: it has none."""
    from agents.constrained import COST_LIMIT, LAGRANGIAN
    from agents.training import ALGOS, HYPERPARAMS_DIR
    from suspension_env._validation import check_choice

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
