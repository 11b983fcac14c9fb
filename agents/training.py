"""PPO/SAC training with stable-baselines3, zoo-style hyperparameters, and loading trained runs.

``train`` builds the vector env with :func:`agents.vec_env.make_sb3_vec_env` (the env's batched
NumPy vector env as an SB3 ``VecEnv``: the episodes of ``make_vec_env`` for the same seed, in one
batched step) + ``VecFrameStack`` for the observation history (the vector form of the YAML's
``env_wrapper``, :class:`suspension_env.wrappers.ObservationHistory`), + ``VecNormalize`` where
the YAML says; it scores the policy during training on the env's frozen validation suite (the
benchmark's own metrics, by an SB3 callback) and keeps the best, and writes a run folder:
``model.zip``, ``normalization.npz`` (the observation statistics, as data), ``config.yml``
(every setting, the package version, the seed), ``evaluations.npz`` and ``evaluations.png``.
With a ``cost_limit`` (the YAML key, ``--cost-limit``) the run is a PID-Lagrangian constrained
PPO/SAC (:mod:`agents.constrained`) and also writes ``constraint.npz``, the multiplier's history.
:meth:`agents.run_folder.TrainedAgent.load` (also importable from here) loads such a folder as
a policy with SB3's ``predict`` on the env's own (unstacked, unnormalised) observations, single
or batched, so it enters the evaluation and the leaderboard like any baseline.
"""

from __future__ import annotations

import hashlib
import inspect
import shlex
import sys
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.vec_env import VecEnv, VecFrameStack, VecNormalize

import suspension_env
from agents.constrained import COST_LIMIT, LAGRANGIAN, Lagrangian, LagrangianSettings
from agents.ranking import is_admissible, scoring_env_kwargs
from agents.residual import RESIDUAL, ResidualSettings, ResidualVecEnv, run_policy
from agents.run_folder import (
    ALGOS,
    ObservationNormalization,
    TrainedAgent,
    algorithm_class,
    history_length,
)
from agents.shield import SHIELD, ShieldSettings, ShieldVecEnv
from agents.vec_env import make_sb3_vec_env
from suspension_env.evaluation import evaluate
from suspension_env.results_io import (
    claim_folder,
    save_figure_atomic,
    write_file_atomic,
    write_text_atomic,
)
from suspension_env.validation import check_choice

HYPERPARAMS_DIR = Path(__file__).resolve().parent / "hyperparams"
#: Keys of a hyperparameter entry that configure the run, not the algorithm's constructor.
_RUN_KEYS = ("n_timesteps", "policy", "n_envs", "normalize", "env_wrapper", "env_kwargs",
             COST_LIMIT, LAGRANGIAN, RESIDUAL, SHIELD)
#: The one env wrapper a trained agent can rebuild around the env's own observations.
#: How a constrained run uses its multiplier, written into its config.
CONSTRAINT_METHOD = ("PID-Lagrangian (Stooke, Achiam & Abbeel, ICML 2020): reward "
                     "(r - lambda*cost) / (1 + lambda) on the env's raw reward, before "
                     "VecNormalize; lambda updated from the mean episode sum of info['cost'] "
                     "of the episodes finished since its last update")


def load_hyperparams(algo: str, env_id: str) -> dict[str, Any]:
    """The YAML entry of ``env_id`` in ``agents/hyperparams/<algo>.yml``."""
    check_choice("algo", algo, ALGOS)
    table = yaml.safe_load((HYPERPARAMS_DIR / f"{algo}.yml").read_text(encoding="utf-8"))
    check_choice("env_id", env_id, list(table))
    return dict(table[env_id])


def _vec_env(env_id: str, n_envs: int, seed: int, hp: dict[str, Any],
             lagrangian: Lagrangian | None = None) -> VecEnv:
    """The training env: ``n_envs`` rows of the batched env (row ``i`` seeded ``seed + i``),
    with its episode costs measured by ``lagrangian`` (innermost, so the penalty enters
    before ``VecNormalize``: :mod:`agents.constrained`), wrapped as the YAML says; a shielded
    run's guard (:mod:`agents.shield`) sits under everything, on the env's own actions."""
    venv: VecEnv = make_sb3_vec_env(env_id, n_envs, seed, hp.get("env_kwargs"))
    shield = ShieldSettings.from_hyperparams(hp)
    if shield is not None:
        venv = ShieldVecEnv(venv, shield)
    residual = ResidualSettings.from_hyperparams(hp)
    if residual is not None:
        venv = ResidualVecEnv(venv, residual)
    if lagrangian is not None:
        venv = lagrangian.wrap(venv)
    return wrap_for_training(venv, hp)


def wrap_for_training(venv: VecEnv, hp: dict[str, Any]) -> VecEnv:
    """``venv`` with the YAML's observation history and normalisation (``VecNormalize``), as
    :func:`train` uses it. The history is ``VecFrameStack``, the vector form of the YAML's
    per-env :class:`~suspension_env.wrappers.ObservationHistory` (same observations), so
    rl-baselines3-zoo builds the same pipeline from the same YAML."""
    n_frames = history_length(hp)
    if n_frames > 1:
        venv = VecFrameStack(venv, n_stack=n_frames)
    if hp.get("normalize"):
        venv = VecNormalize(venv, gamma=hp.get("gamma", 0.99))
    return venv


def parse_overrides(pairs: Sequence[str], algo: str, hp: dict[str, Any]) -> dict[str, Any]:
    """rl-baselines3-zoo's ``-params`` as ``KEY:VALUE`` strings: each value read as YAML
    (``0.001``, ``[64, 64]``, ``{net_arch: [32, 32]}``), each key a hyperparameter of the YAML
    entry ``hp`` or an argument of the algorithm's constructor; else ``ValueError``."""
    valid = set(hp) | set(_RUN_KEYS) | set(inspect.signature(algorithm_class(algo)).parameters)
    valid -= {"self", "env", "seed", "device", "verbose", "tensorboard_log"}
    out = {}
    for pair in pairs:
        key, sep, value = pair.partition(":")
        if not sep or not key:
            raise ValueError(f"params must be KEY:VALUE pairs, got {pair!r}")
        if key not in valid:
            raise ValueError(f"params: unknown hyperparameter {key!r} for {algo}; valid: "
                             f"{', '.join(sorted(valid))}")
        out[key] = yaml.safe_load(value)
    return out


def run_name(seed: int, overrides: dict[str, Any]) -> str:
    """A run folder's name: ``seed<S>``, and a digest of the overrides when there are some,
    so two configurations of one seed never share a folder."""
    if not overrides:
        return f"seed{seed}"
    text = yaml.safe_dump(overrides, sort_keys=True)
    return f"seed{seed}-{hashlib.sha256(text.encode()).hexdigest()[:8]}"


def plan_run(algo: str, env_id: str, seed: int, out: Path, params: Sequence[str] = (),
             force: bool = False, cost_limit: float | None = None,
             lagrangian: Mapping[str, float] | None = None,
             ) -> tuple[dict[str, Any], dict[str, Any], Path]:
    """What :func:`train` will run, checked before any work: the YAML entry with the
    ``params`` overrides applied, the overrides, and the run folder ``out/<algo>/<env>/<run
    name>``. ``cost_limit`` and ``lagrangian`` (PID gains, merged into the YAML's) are the
    overrides ``cost_limit`` and ``lagrangian`` (:class:`agents.constrained.LagrangianSettings`).
    ``ValueError`` for a bad algorithm, env, override or constraint; ``FileExistsError`` when
    the folder holds a finished run and ``force`` is not set."""
    hp = load_hyperparams(algo, env_id)
    overrides = parse_overrides(params, algo, hp)
    for key, value in ((COST_LIMIT, cost_limit), (LAGRANGIAN, lagrangian)):
        if value is not None and key in overrides:
            raise ValueError(f"{key} is given twice: as an argument and in params")
    if cost_limit is not None:
        overrides[COST_LIMIT] = cost_limit
    if lagrangian:
        overrides[LAGRANGIAN] = {**(hp.get(LAGRANGIAN) or {}), **lagrangian}
    final = Path(out) / algo / env_id.split("/")[1] / run_name(seed, overrides)
    if final.exists() and not force:
        raise FileExistsError(f"{final} holds a finished run: pass --force (force=True) to "
                              "replace it")
    hp = {**hp, **overrides}
    residual = ResidualSettings.from_hyperparams(hp)
    if residual is not None:  # the env as the base controller drives it
        hp["env_kwargs"] = residual_env_kwargs(env_id, residual, hp.get("env_kwargs"))
    ShieldSettings.from_hyperparams(hp)  # the guard, if any, is a valid one
    history_length(hp)  # the pipeline is one this project can score
    LagrangianSettings.from_hyperparams(hp)  # the constraint, if any, is a valid one
    return hp, overrides, final


def residual_env_kwargs(env_id: str, residual: ResidualSettings,
                        env_kwargs: Mapping[str, Any] | None) -> dict[str, Any]:
    """``env_kwargs`` with the observation and action mode the residual's base controller
    drives ``env_id`` in; ``ValueError`` where they set another."""
    kwargs = dict(env_kwargs or {})
    for key, value in residual.env_kwargs(env_id).items():
        if kwargs.setdefault(key, value) != value:
            raise ValueError(f"env_kwargs {key}={kwargs[key]!r}: the residual's base "
                             f"{residual.controller} drives {env_id} with {key}={value!r}")
    return kwargs


def check_counts(counts: Mapping[str, int | None]) -> None:
    """``ValueError`` naming the first count (by the name given) that is set but below 1."""
    for name, value in counts.items():
        if value is not None and value < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {value}")


def train(algo: str, env_id: str, *, timesteps: int | None = None, seed: int = 0,
          n_envs: int | None = None, out: Path = Path("runs"), progress_bar: bool = True,
          evaluations: int = 10, suite: str = "validation", torch_threads: int = 1,
          params: Sequence[str] = (), tensorboard_log: Path | None = None, verbose: int = 1,
          callbacks: Sequence[BaseCallback] = (), force: bool = False,
          report: Callable[[int, Mapping[str, float]], None] | None = None,
          cost_limit: float | None = None,
          lagrangian: Mapping[str, float] | None = None) -> Path:
    """Train ``algo`` on ``env_id``; return the run folder ``out/<algo>/<env>/<run_name>``.

    ``evaluations`` times during training the current policy runs the env's frozen ``suite``
    (validation seeds, never the test suite) through :func:`suspension_env.evaluation.evaluate`;
    the run keeps the policy that scored best there in the leaderboard's own order — admissible
    first (no more end-stop contacts than the reference hardware on the same scenarios), then
    lowest ISO 2631 a_w — as ``model.zip`` with its normalisation
    statistics, and the whole curve in ``evaluations.npz``.

    The run folder's name is claimed for the whole run (an exclusive lock,
    :func:`~suspension_env.results_io.claim_folder`): a second run of that name is refused at
    once (``OutputError``), and what a killed run of that name left is removed. The run is
    written into a hidden ``.<name>.partial-<pid>`` folder beside its final place and renamed
    when it ends, so a folder named ``<run_name>`` always holds one finished run; a finished
    run is replaced only with ``force`` (else ``FileExistsError`` before training), and a
    failed or interrupted one leaves nothing behind.

    ``params`` overrides the YAML's hyperparameters (:func:`parse_overrides`; the run folder's
    name then carries their digest, :func:`run_name`). ``tensorboard_log`` is SB3's TensorBoard
    folder; ``verbose`` 0 is silent, 1 prints each validation score, 2 adds SB3's own logs;
    ``callbacks`` are SB3 callbacks run beside the validation scoring; ``report(timesteps,
    score)`` is called after each scoring with the suite's aggregate metrics (a sweep reports
    them to its tuner, :mod:`agents.sweep`). ``torch_threads`` bounds
    PyTorch's intra-op threads (default 1: the 64-unit MLPs run no faster on more, and seeds
    trained side by side then do not compete for the cores).

    ``cost_limit`` (or the YAML's ``cost_limit``) constrains the expected episode sum of
    ``info["cost"]`` with a PID-Lagrangian multiplier (Stooke et al., ICML 2020;
    :mod:`agents.constrained`), its gains ``lagrangian`` (``kp``, ``ki``, ``kd``,
    ``lambda_init``, ``lambda_max``, :class:`~agents.constrained.LagrangianSettings`). The
    resolved settings go into ``config.yml`` (``constraint``), λ and the training episode cost
    into ``evaluations.npz`` (at each scoring), ``constraint.npz`` (at each update of λ) and
    TensorBoard (``constraint/lambda``, ``constraint/episode_cost``). Without a limit the run
    is the unconstrained one, unchanged.

    A ``residual`` hyperparameter (``params=["residual:{controller: skyhook, scale: 0.5}"]``)
    trains a residual agent: the policy's action is a correction added to that registered
    controller's, on the env as the controller drives it (:mod:`agents.residual`).
    """
    hp, overrides, final = plan_run(algo, env_id, seed, out, params, force, cost_limit,
                                    lagrangian)
    constraint = LagrangianSettings.from_hyperparams(hp)
    timesteps = int(hp["n_timesteps"] if timesteps is None else timesteps)
    n_envs = int(hp["n_envs"] if n_envs is None else n_envs)
    check_counts({"timesteps": timesteps, "n_envs": n_envs, "evaluations": evaluations,
                  "torch_threads": torch_threads})
    check_choice("suite", suite, ("validation", "smoke"))
    check_choice("verbose", verbose, (0, 1, 2))
    with claim_folder(final, force=force, exclusive=True) as claim:

        def fill(run_dir: Path) -> list[Path]:
            best = _train_into(run_dir, algo, env_id, hp, timesteps, seed, n_envs,
                               progress_bar, evaluations, suite, torch_threads,
                               tensorboard_log, verbose, callbacks, report, constraint)
            command = ["suspension-bench", "train", algo, env_id, f"--timesteps {timesteps}",
                       f"--seed {seed}", f"--n-envs {n_envs}", f"--evaluations {evaluations}",
                       f"--selection-suite {suite}", f"--torch-threads {torch_threads}"]
            if params:
                command.append("--params " + " ".join(shlex.quote(p) for p in params))
            if cost_limit is not None:
                command.append(f"--cost-limit {cost_limit!r}")
            if lagrangian:
                command.append("--lagrangian " + " ".join(f"{k}:{v!r}"
                                                          for k, v in lagrangian.items()))
            config = {"algo": algo, "env_id": env_id, "seed": seed, "timesteps": timesteps,
                      "n_envs": n_envs, "hyperparams": hp, "overrides": overrides,
                      "selection_suite": suite, "selected_at_timestep": best,
                      "package_version": suspension_env.__version__,
                      "command": " ".join(command), "python": sys.version.split()[0]}
            if constraint is not None:  # unconstrained runs keep their config as it was
                config["constraint"] = {**constraint.as_dict(), "method": CONSTRAINT_METHOD}
            write_text_atomic(run_dir / "config.yml", yaml.safe_dump(config, sort_keys=False))
            _plot_evaluations(run_dir)
            return sorted(run_dir.iterdir())

        claim.write(fill)
    return final


def _train_into(run_dir: Path, algo: str, env_id: str, hp: dict[str, Any], timesteps: int,
                seed: int, n_envs: int, progress_bar: bool, evaluations: int, suite: str,
                torch_threads: int, tensorboard_log: Path | None, verbose: int,
                callbacks: Sequence[BaseCallback],
                report: Callable[[int, Mapping[str, float]], None] | None,
                constraint: LagrangianSettings | None = None) -> int:
    """The training itself, writing into ``run_dir``; returns the kept policy's timestep."""
    torch.set_num_threads(torch_threads)
    lagrangian = None if constraint is None else Lagrangian(constraint)
    venv = _vec_env(env_id, n_envs, seed, hp, lagrangian)
    kwargs = {k: v for k, v in hp.items() if k not in _RUN_KEYS}
    model = algorithm_class(algo)(hp["policy"], venv, seed=seed, verbose=max(verbose - 1, 0),
                             device="cpu", tensorboard_log=None if tensorboard_log is None
                             else str(tensorboard_log), **kwargs)
    own = [] if lagrangian is None else [lagrangian.attach(model)]
    scoring = _SuiteEvaluation(env_id, suite, hp, run_dir,
                               every=max(timesteps // (evaluations * n_envs), 1),
                               verbose=verbose, report=report, lagrangian=lagrangian)
    model.learn(total_timesteps=timesteps, callback=CallbackList([*own, scoring, *callbacks]),
                progress_bar=progress_bar, tb_log_name=f"{algo}_{run_dir.parent.name}")
    scoring.evaluate_now()  # the final policy competes too
    if lagrangian is not None:
        history = {k: np.array(v) for k, v in lagrangian.history.items()}
        write_file_atomic(run_dir / "constraint.npz", lambda tmp: _savez(tmp, history), ".npz")
    return scoring.best_timestep


def _savez(path: str, arrays: dict[str, Any]) -> None:
    with open(path, "wb") as f:
        np.savez(f, **arrays)


class _SuiteEvaluation(BaseCallback):
    """Every ``every`` calls, score the current policy on a frozen suite and keep the best one
    on disk (see :func:`train`)."""

    def __init__(self, env_id: str, suite: str, hp: dict[str, Any], run_dir: Path,
                 every: int, verbose: int = 0,
                 report: Callable[[int, Mapping[str, float]], None] | None = None,
                 lagrangian: Lagrangian | None = None) -> None:
        super().__init__(verbose)
        self.env_id, self.suite, self.hp, self.run_dir = env_id, suite, hp, run_dir
        self.every, self.report, self.lagrangian = every, report, lagrangian
        self.curve: dict[str, list[float]] = {"timesteps": [], "a_w": [],
                                              "endstop_contacts": [], "rms_acc": [],
                                              "endstop_reference_contacts": []}
        # Suite metrics are keys 1..4 of the curve; the constraint's columns come after them.
        self._scored = list(self.curve)[1:]
        if lagrangian is not None:
            self.curve.update({k: [] for k in lagrangian.curve_point()})
        self.best_key: tuple[bool, float] | None = None
        self.best_timestep = 0

    def _on_step(self) -> bool:
        if self.n_calls % self.every == 0:
            self.evaluate_now()
        return True

    def evaluate_now(self) -> None:
        venv = self.model.get_env()
        norm = venv if isinstance(venv, VecNormalize) else None
        # Scored synchronously: the statistics cannot move while the suite runs.
        normalization = None if norm is None else ObservationNormalization.from_vecnormalize(norm)
        agent = TrainedAgent(self.model, history_length(self.hp), normalization)
        # Scored as the leaderboard scores it: the suite's roads on the nominal vehicle.
        score = evaluate(None, self.env_id, self.suite,
                         env_kwargs=scoring_env_kwargs(self.hp.get("env_kwargs")),
                         make_policy=lambda env: run_policy(agent, self.hp, env)).aggregate
        self.curve["timesteps"].append(float(self.num_timesteps))
        for key in self._scored:
            self.curve[key].append(score[key])
        if self.lagrangian is not None:
            for key, value in self.lagrangian.curve_point().items():
                self.curve[key].append(value)
        curve = {k: np.array(v) for k, v in self.curve.items()}
        write_file_atomic(self.run_dir / "evaluations.npz", lambda tmp: _savez(tmp, curve),
                          ".npz")
        rank = (not is_admissible(score), float(score["a_w"]))
        if self.verbose:
            print(f"{self.num_timesteps} steps: {self.suite} a_w {score['a_w']:.4f} m/s², "
                  f"{score['endstop_contacts']:.0f} end-stop contacts (end-stop reference "
                  f"{score['endstop_reference_contacts']:.0f})"
                  + ("" if self.lagrangian is None else
                     f"; λ {self.lagrangian.multiplier.value:.3g}")
                  + ("; kept" if self.best_key is None or rank < self.best_key else ""),
                  flush=True)
        if self.best_key is None or rank < self.best_key:
            self.best_key, self.best_timestep = rank, self.num_timesteps
            write_file_atomic(self.run_dir / "model.zip", self.model.save, ".zip")
            if normalization is not None:
                write_file_atomic(self.run_dir / "normalization.npz", normalization.save,
                                  ".npz")
        if self.report is not None:
            self.report(self.num_timesteps, score)


def _plot_evaluations(run_dir: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    log = np.load(run_dir / "evaluations.npz")
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(log["timesteps"], log["a_w"], marker="o")
    for t, a_w, n in zip(log["timesteps"], log["a_w"], log["endstop_contacts"], strict=True):
        ax.annotate(f"{n:.0f}", (t, a_w), textcoords="offset points", xytext=(0, 5),
                    fontsize=7, ha="center")
    ax.set(xlabel="timesteps", ylabel="validation ISO 2631 a_w (m/s²)",
           title=f"{run_dir.parent.parent.name.upper()} on {run_dir.parent.name} "
                 "(labels: end-stop contacts)")
    if "lagrange_multiplier" in log.files:
        lam = ax.twinx()
        lam.plot(log["timesteps"], log["lagrange_multiplier"], color="tab:red", ls="--")
        lam.set_ylabel("Lagrange multiplier λ (dashed)", color="tab:red")
    fig.tight_layout()
    # small: 36 runs ship in a folder bounded to 10 MiB (tests/test_shipped_agents.py)
    save_figure_atomic(fig, run_dir / "evaluations.png", dpi=80, colors=32)

