"""A trained run on disk, ours or rl-baselines3-zoo's: read, checked, and loaded as a policy.

``suspension-bench train`` writes a run folder (``config.yml``, ``model.zip``,
``normalization.npz``; :mod:`agents.training`); an rl-baselines3-zoo run (``python -m
rl_zoo3.train --algo ppo --env suspension/QuarterCar-v0 --gym-packages suspension_env -conf
agents/hyperparams/ppo.yml``) is the folder ``<logs>/<algo>/<env name>_<n>/`` (the env name is
the id with ``/`` replaced by ``-``) holding the final model ``<env name>.zip`` and, in its
subfolder ``<env name>/``, ``config.yml`` (the hyperparameters), ``args.yml`` (the command
line: algorithm, env id, seed, env arguments) and ``vecnormalize.pkl`` (the normalisation
statistics, a pickle). :func:`read_run` reads either, :func:`check_run` checks that its files
belong together, and :meth:`TrainedAgent.load` makes it a policy with SB3's ``predict`` on the
env's own observations, for the evaluation, the leaderboard and the guard.
:mod:`agents.zoo` writes a run in zoo's layout.

Security: a model zip and ``vecnormalize.pkl`` hold pickled Python objects; loading them can
run arbitrary code. Read only run folders you trust.
"""

from __future__ import annotations

import json
import pickle
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.running_mean_std import RunningMeanStd
from stable_baselines3.common.vec_env import VecNormalize

#: ``suspension-bench train``'s files in a run folder.
CONFIG, MODEL, NORMALIZATION = "config.yml", "model.zip", "normalization.npz"

ALGOS = ("ppo", "sac")
HISTORY_WRAPPER = "suspension_env.wrappers.ObservationHistory"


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
    env id whose observation (with a residual run's base action, times the history) and
    action sizes are the model's, and
    normalisation statistics of the model's observation size, finite. It unpickles nothing
    but zoo's ``vecnormalize.pkl``, as loading the run would (see the module's security
    note)."""
    import gymnasium as gym

    import suspension_env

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
            # a residual run's agent also observes its base controller's action
            acts = env.action_space.shape or (0,)
            extra = acts[0] if run.config["hyperparams"].get("residual") is not None else 0
            expected = (((gym.spaces.flatdim(env.observation_space) + extra) * n_frames,),
                        env.action_space.shape)
    except (TypeError, ValueError) as error:
        raise refuse(f"its env or env_kwargs are refused: {error}") from None
    if (observed, acted) != expected:
        raise refuse(f"the model observes {observed} and acts {acted}, but {run.env_id} with "
                     f"the config's env_kwargs and a {n_frames}-frame history observes "
                     f"{expected[0]} and acts {expected[1]}: the config and the model are "
                     "not from one run")
    if run.normalization is not None:
        mean, var = _normalization_statistics(run, run.normalization, refuse)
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
            data: Any = None if bad else json.loads(archive.read("data"))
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


def _normalization_statistics(run: RunFolder, path: Path, refuse: Any
                              ) -> tuple[np.ndarray, np.ndarray]:
    """The observation mean and variance of the run's normalisation file ``path``."""
    try:
        if run.layout == "suspension-bench":
            stats = ObservationNormalization.load(path)
            return np.asarray(stats.mean), np.asarray(stats.var)
        norm = load_zoo_normalization(path)
        return np.asarray(norm.obs_rms.mean), np.asarray(norm.obs_rms.var)
    except Exception as error:  # a damaged file fails anywhere in numpy's or pickle's reader
        raise refuse(f"{path.name} cannot be read ({type(error).__name__}: {error})") from None


def load_zoo_normalization(path: Path) -> Any:
    """zoo's ``vecnormalize.pkl``: an unpickled ``VecNormalize`` without its env (see the
    module's security note)."""
    with open(path, "rb") as f:
        return pickle.load(f)


def algorithm_class(algo: str) -> type[PPO] | type[SAC]:
    """The stable-baselines3 class of ``algo`` (one of :data:`ALGOS`)."""
    algorithms: dict[str, type[PPO] | type[SAC]] = {"ppo": PPO, "sac": SAC}
    return algorithms[algo]


def history_length(hp: dict[str, Any]) -> int:
    """The observation history a hyperparameter entry asks for: ``n_frames`` of its
    ``env_wrapper`` :class:`suspension_env.wrappers.ObservationHistory`, 1 without a wrapper.

    ``ValueError`` for any other wrapper (a trained agent is scored on the env's own
    observations, and only a history can be rebuilt from them) and for zoo's ``frame_stack``
    (zoo stacks after ``VecNormalize``, this project before it: one YAML, two pipelines)."""
    if "frame_stack" in hp:
        raise ValueError("frame_stack is not supported: rl-zoo3 stacks after VecNormalize (and "
                         "SAC then fails there); use env_wrapper: [{" + HISTORY_WRAPPER
                         + ": {n_frames: N}}]")
    wrappers = hp.get("env_wrapper")
    if wrappers is None:
        return 1
    wrappers = wrappers if isinstance(wrappers, list) else [wrappers]
    if len(wrappers) == 1:
        name, kwargs = ((wrappers[0], {}) if isinstance(wrappers[0], str)
                        else next(iter(wrappers[0].items())))
        kwargs = dict(kwargs or {})
        if name == HISTORY_WRAPPER and set(kwargs) == {"n_frames"}:
            return int(kwargs["n_frames"])
    raise ValueError(f"env_wrapper must be one {HISTORY_WRAPPER} with n_frames, got "
                     f"{wrappers!r}")


@dataclass(frozen=True)
class ObservationNormalization:
    """``VecNormalize``'s frozen observation statistics, kept as data (``normalization.npz``)
    rather than a pickle, so loading them runs no code."""

    mean: np.ndarray
    var: np.ndarray
    clip_obs: float
    epsilon: float

    @classmethod
    def from_vecnormalize(cls, norm: VecNormalize) -> ObservationNormalization:
        rms = norm.obs_rms
        if not isinstance(rms, RunningMeanStd):  # a Dict observation space: not these envs'
            raise ValueError("VecNormalize of a Box observation expected, got per-key statistics")
        return cls(np.array(rms.mean), np.array(rms.var), float(norm.clip_obs),
                   float(norm.epsilon))

    def save(self, path: Path | str) -> None:
        with open(path, "wb") as f:
            np.savez(f, mean=self.mean, var=self.var, clip_obs=self.clip_obs,
                     epsilon=self.epsilon)

    @classmethod
    def load(cls, path: Path) -> ObservationNormalization:
        with np.load(path, allow_pickle=False) as data:
            return cls(data["mean"], data["var"], float(data["clip_obs"]),
                       float(data["epsilon"]))

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """``x`` normalised as ``VecNormalize.normalize_obs`` does, in float32."""
        return np.clip((x - self.mean) / np.sqrt(self.var + self.epsilon), -self.clip_obs,
                       self.clip_obs).astype(np.float32)


class TrainedAgent:
    """A trained run as a policy on the env's raw observations (SB3 ``predict`` signature).

    Re-applies what training wrapped around the env: the observation history (per row,
    cleared where ``episode_start`` is true, as ``VecFrameStack`` does) and the frozen
    ``VecNormalize`` observation statistics.

    Security: an SB3 ``model.zip`` holds pickled Python objects, and loading it can run
    arbitrary code. Load only run folders you trust (the project's own under
    ``agents/trained/``, or your own).
    """

    def __init__(self, model: Any, n_stack: int = 1,
                 normalization: ObservationNormalization | None = None,
                 config: dict[str, Any] | None = None) -> None:
        self.model, self.n_stack, self.config = model, n_stack, config or {}
        self.normalization = normalization
        self._stack: np.ndarray | None = None
        model.policy.set_training_mode(False)  # once: nothing of the policy trains here

    @classmethod
    def load(cls, run_dir: Path | str) -> TrainedAgent:
        """The policy of a run folder: one written by :func:`train`, or an rl-baselines3-zoo
        run (``<logs>/<algo>/<env name>_<n>/``, its final model; :func:`read_run`),
        checked first (:func:`check_run`: ``RunFolderError`` naming the folder).
        See the class's security note: a zoo run's ``vecnormalize.pkl`` is a pickle too."""
        run = read_run(run_dir)
        check_run(run)  # the files belong together, before the model is unpickled
        hp = run.config["hyperparams"]
        try:
            model = algorithm_class(run.config["algo"]).load(run.model, device="cpu")
        except Exception as error:  # whatever SB3's or torch's reader raises
            raise RunFolderError(f"run folder {run.path}: {run.model.name} cannot be loaded "
                                 f"({type(error).__name__}: {error})") from error
        normalization = None
        if run.normalization is not None:
            if run.layout == "suspension-bench":
                normalization = ObservationNormalization.load(run.normalization)
            else:
                norm = load_zoo_normalization(run.normalization)
                if norm.norm_obs:
                    normalization = ObservationNormalization.from_vecnormalize(norm)
        return cls(model, history_length(hp), normalization, run.config)

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        n, d = batch.shape
        if self._stack is None or self._stack.shape[0] != n:
            self._stack = np.zeros((n, self.n_stack * d), dtype=np.float32)
        if episode_start is not None:
            starts = np.broadcast_to(np.asarray(episode_start, dtype=bool).reshape(-1), (n,))
            self._stack[starts] = 0.0
        self._stack = np.roll(self._stack, -d, axis=1)
        self._stack[:, -d:] = batch
        x = self._stack if self.normalization is None else self.normalization(self._stack)
        action = self._act(x, deterministic)
        return (action[0] if single else action), state

    def _act(self, x: np.ndarray, deterministic: bool) -> np.ndarray:
        """``model.predict(x)`` for a batch of (float32) observations, the same arithmetic
        without its per-call set-up (switching every module to eval mode, the observation
        checks): about 1 ms a call, most of an agent's time in a leaderboard run. SB3's own
        ``predict`` calls ``_predict`` and post-processes its Box actions so."""
        policy = self.model.policy
        with torch.no_grad():
            action = policy._predict(torch.as_tensor(x, device=policy.device),
                                     deterministic=deterministic)
        action = action.cpu().numpy().reshape((-1, *policy.action_space.shape))
        if policy.squash_output:
            return policy.unscale_action(action)
        return np.clip(action, policy.action_space.low, policy.action_space.high)
