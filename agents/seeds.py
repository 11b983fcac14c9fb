"""Several training seeds of one agent: which run ships, and the spread over the seeds.

An (algorithm, env) pair is trained with several seeds, each run folder keeping its best
policy on the validation suite (:func:`agents.training.train`). :func:`shipped_run` picks the
run whose kept policy scored best *on validation* in the leaderboard's order (admissible first,
then lowest a_w), never on the test suite, so the shipped policy is chosen without looking at
the figures it is ranked by.

:func:`iqm_with_ci` reports the spread the way RL research does (Agarwal et al., "Deep RL at
the edge of the statistical precipice", NeurIPS 2021, with their ``rliable`` library): the
interquartile mean of a score over runs × scenarios, with a 95 % stratified-bootstrap
confidence interval that resamples runs within each scenario (rliable's numbers, all
resamples at once). The score is each scenario's a_w over the reference hardware's on the same
road (1 = the reference's ride, lower is better), so scenarios of different roughness weigh
alike.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from agents.ranking import is_admissible, scoring_env_kwargs
from suspension_env import evaluation

#: Bootstrap resamples of the confidence interval, and the seed of the legacy NumPy generator
#: (``RandomState``) they are drawn from, as rliable draws them from the global one.
BOOTSTRAP_REPS = 5000
BOOTSTRAP_SEED = 0
CONFIDENCE = 0.95


#: Shipped agents: ``agents/trained/<algo>/<env>/<run>/``, run folders of ``suspension-bench
#: train``, one per training seed (e.g. ``seed0`` … ``seed2``); a second agent of one kind on
#: an env (a residual PPO on another base controller) sits one level down, in a group folder:
#: ``agents/trained/<algo>/<env>/<group>/<run>/``.
TRAINED_DIR = Path(__file__).resolve().parent / "trained"
#: The kinds of shipped agent, folders of :data:`TRAINED_DIR`: the algorithms, and PPO
#: residual on a reference controller (:mod:`agents.residual`).
AGENT_KINDS = ("ppo", "sac", "ppo-residual")


@dataclass(frozen=True)
class ShippedAgent:
    """One algorithm's shipped runs on an env: ``runs`` with the run that ships first (best on
    the validation suite, :func:`shipped_run`), then its other seeds; ``env_kwargs``, what
    they are scored with (:func:`agents.ranking.scoring_env_kwargs` of their config)."""

    algo: str
    runs: tuple[Path, ...]
    env_kwargs: dict[str, Any]
    #: The leaderboard's name of the agent: the algorithm (``PPO``), or a residual run's
    #: ``<controller>+<ALGO>`` (``skyhook+PPO``).
    label: str


def shipped_agents(env_id: str) -> list[ShippedAgent]:
    """Every algorithm's shipped runs of ``env_id`` under :data:`TRAINED_DIR` (run folders with
    a ``model.zip``), in algorithm order; ``ValueError`` if one algorithm's seeds were trained
    with different env arguments."""
    import yaml  # the rl extra: needed only when agents are shipped

    by_folder: dict[Path, list[Path]] = {}  # an agent's seeds share the folder that holds them
    for run in run_folders(env_id.split("/")[1]):
        by_folder.setdefault(run.parent, []).append(run)
    agents = []
    for folder, runs in by_folder.items():
        algo = folder.relative_to(TRAINED_DIR).parts[0]
        configs = [yaml.safe_load((run / "config.yml").read_text(encoding="utf-8"))
                   for run in runs]
        kwargs = [scoring_env_kwargs(c["hyperparams"].get("env_kwargs")) for c in configs]
        if len({repr(sorted(k.items())) for k in kwargs}) > 1:
            raise ValueError(f"the {algo} runs of {env_id} under {TRAINED_DIR} were trained "
                             "with different env_kwargs: one agent's seeds must share them")
        best = shipped_run(env_id, runs, kwargs[0]) if len(runs) > 1 else runs[0]
        agents.append(ShippedAgent(algo, (best, *(r for r in runs if r != best)), kwargs[0],
                                   agent_label(configs[runs.index(best)])))
    return agents


def run_folders(env_dir: str = "*") -> list[Path]:
    """Every shipped run folder (one holding a ``model.zip``) of the env folder ``env_dir``
    (``"QuarterCar-v0"``; ``"*"``: every env) under :data:`TRAINED_DIR`, in or under a group
    folder: by kind and env, a kind's own runs before its groups'."""
    runs = {model.parent for pattern in (f"*/{env_dir}/*/model.zip", f"*/{env_dir}/*/*/model.zip")
            for model in TRAINED_DIR.glob(pattern)}

    def key(run: Path) -> tuple[str, ...]:
        kind, env, *group, name = run.relative_to(TRAINED_DIR).parts
        return (kind, env, *(group or [""]), name)

    return sorted(runs, key=key)


def agent_label(config: dict[str, Any]) -> str:
    """A run's name on the leaderboard from its ``config.yml``: ``PPO``, ``skyhook+PPO`` for
    a residual run on skyhook (:mod:`agents.residual`), ``+shield`` after it for a run trained
    and scored through the end-stop guard (:mod:`agents.shield`)."""
    hp = config["hyperparams"]
    residual, algo = hp.get("residual"), config["algo"].upper()
    label = algo if residual is None else f"{residual['controller']}+{algo}"
    return label if hp.get("shield") is None else f"{label}+shield"


def validation_key(run_dir: Path, reference_contacts: float) -> tuple[bool, float]:
    """The kept policy's validation score of a run folder, as a sort key: ``(inadmissible,
    a_w)`` of its best point in ``evaluations.npz``; ``reference_contacts`` are the end-stop
    reference's contacts summed over the validation suite."""
    log = np.load(Path(run_dir) / "evaluations.npz")
    keys = [(not is_admissible({"endstop_contacts": n,
                                "endstop_reference_contacts": reference_contacts}), float(a_w))
            for n, a_w in zip(log["endstop_contacts"], log["a_w"], strict=True)]
    if not keys:
        raise ValueError(f"{run_dir}/evaluations.npz holds no evaluation")
    return min(keys)


def shipped_run(env_id: str, runs: Sequence[Path], env_kwargs: dict | None = None) -> Path:
    """The run of ``runs`` (seeds of one algorithm on ``env_id``) whose kept policy is best on
    the validation suite: admissible first, then lowest a_w; ties go to the first run."""
    if not runs:
        raise ValueError("runs must name at least one run folder")
    reference = evaluation.reference_metrics(env_id, "validation", env_kwargs)
    contacts = sum(m["endstop_reference_contacts"] for m in reference)
    return min(runs, key=lambda run: validation_key(run, contacts))


def iqm_with_ci(scores: np.ndarray) -> tuple[float, float, float]:
    """Interquartile mean of ``scores`` (runs × scenarios) and its 95 % stratified-bootstrap
    confidence interval over runs: ``(iqm, low, high)``. With one run the interval is the
    point itself.

    The numbers are ``rliable``'s (``get_interval_estimates`` of ``aggregate_iqm``, percentile
    method, NumPy's global generator seeded :data:`BOOTSTRAP_SEED`), computed on all
    :data:`BOOTSTRAP_REPS` resamples at once: rliable draws each resample's run indices with
    ``np.random.choice(runs, scores.shape)``, one call per resample, which is the same stream
    as one call for all of them, and trims each resample as ``scipy.stats.trim_mean`` does.
    """
    scores = np.asarray(scores, dtype=float)
    if scores.ndim != 2 or scores.size == 0 or not np.all(np.isfinite(scores)):
        raise ValueError(f"scores must be a finite (runs, scenarios) array, got shape "
                         f"{scores.shape}")
    runs, scenarios = scores.shape
    draws = np.random.RandomState(BOOTSTRAP_SEED).choice(runs, (BOOTSTRAP_REPS, runs, scenarios))
    estimates = _interquartile_means(scores[draws, np.arange(scenarios)].reshape(
        BOOTSTRAP_REPS, -1))
    alpha = (1.0 - CONFIDENCE) / 2  # arch's percentile interval, its arithmetic
    low, high = np.percentile(estimates, [100 * alpha, 100 * (1.0 - alpha)])
    return float(_interquartile_means(scores.reshape(1, -1))[0]), float(low), float(high)


def _interquartile_means(samples: np.ndarray) -> np.ndarray:
    """Each row's 25 %-trimmed mean, as ``scipy.stats.trim_mean(row, 0.25)`` computes it (the
    same partition and the same mean of the kept middle, so the same rounding)."""
    n = samples.shape[1]
    cut = int(0.25 * n)
    middle = np.partition(samples, (cut, n - cut - 1), axis=1)[:, cut:n - cut]
    return np.mean(middle, axis=1)


def a_w_ratios(result: evaluation.EvaluationResult) -> np.ndarray:
    """Each scenario's a_w over the reference hardware's on the same scenario."""
    return np.array([m["a_w"] / m["reference_a_w"] for m in result.per_scenario])
