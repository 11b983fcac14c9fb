"""The ranking rule of the leaderboard, on rows of metrics, and what a trained run is scored on.

A controller is *admissible* on a suite when its end-stop contacts, summed over the suite's
scenarios, do not exceed those of the env's end-stop reference on the same scenarios (the
reference hardware; Macpherson-v0: the CVD at its hardest setting). Admissible controllers rank
first, by ISO 2631 a_w (lowest first), then the inadmissible ones, also by a_w; equal a_w goes
to fewer end-stop contacts, then to the controller's name. Training keeps its best policy by
the same rule (:mod:`agents.training`), and so does the choice of the seed that ships
(:mod:`agents.seeds`).

An agent is compared with a classical controller by :func:`verdict_codes`' rule (*no worse*:
admissible as it is, or more so, and an a_w at most its; *worse*; *inadmissible*: the classical
controller is admissible, the agent is not), and :func:`verdict_stability` says how often the
suite's own scenarios give that verdict: the share of paired bootstrap resamples of the
scenarios — the same draw for both controllers and the end-stop reference — with the same
verdict. Below :data:`DECIDED_SHARE` the suite does not decide it: another draw of as many
scenarios could turn it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

#: Env arguments of a training config that set the training *distribution* (the speeds drawn,
#: the random road classes, the randomised vehicle), not the policy's interface: a run is
#: scored without them, on the suite's own scenarios and the nominal vehicle, as every
#: baseline is.
TRAINING_DISTRIBUTION_KWARGS = ("speed_kmh", "road_classes", "randomize")

#: The verdicts of :func:`verdict_codes`, by code.
VERDICTS = ("no worse", "worse", "inadmissible")
#: The per-scenario metrics a row keeps (``per_scenario``) for :func:`verdict_stability`.
SCENARIO_METRICS = ("a_w", "endstop_contacts", "endstop_reference_contacts")
#: A verdict given by at least this share of the resamples is decided by the suite.
DECIDED_SHARE = 0.95
#: Resamples of :func:`verdict_stability` and the seed of NumPy's ``default_rng`` drawing them.
RESAMPLES, RESAMPLE_SEED = 5000, 0


def scoring_env_kwargs(env_kwargs: Mapping[str, Any] | None) -> dict[str, Any]:
    """A trained run's env arguments as it is scored: ``env_kwargs`` without
    :data:`TRAINING_DISTRIBUTION_KWARGS`."""
    return {k: v for k, v in (env_kwargs or {}).items()
            if k not in TRAINING_DISTRIBUTION_KWARGS}


def is_admissible(row: Mapping[str, Any]) -> bool:
    """No more end-stop contacts over the suite than the end-stop reference on it (the
    reference hardware; Macpherson-v0: the CVD at its hardest setting)."""
    return bool(row["endstop_contacts"] <= row["endstop_reference_contacts"])


def rank_rows(rows: Iterable[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The module doc's rule: copies of ``rows`` with ``admissible`` and ``rank`` (1, 2, …
    per env), each env's rows together in rank order, envs in order of first appearance."""
    rows = list(rows)
    ranked = []
    for env_id in dict.fromkeys(r["env_id"] for r in rows):
        env_rows = [{**r, "admissible": is_admissible(r)} for r in rows if r["env_id"] == env_id]
        env_rows.sort(key=lambda r: (not r["admissible"], r["a_w"], r["endstop_contacts"],
                                     r["controller"]))
        for rank, row in enumerate(env_rows, 1):
            row["rank"] = rank
        ranked += env_rows
    return ranked


def per_scenario(metrics: Sequence[Mapping[str, Any]]) -> dict[str, list[float]]:
    """The :data:`SCENARIO_METRICS` of a suite's per-scenario ``metrics``, one list each (a
    row's ``per_scenario``)."""
    return {key: [m[key] for m in metrics] for key in SCENARIO_METRICS}


def verdict_codes(admissible: Any, classical_admissible: Any, ratio: Any) -> np.ndarray:
    """The module doc's verdict of an agent against a classical controller, as indices into
    :data:`VERDICTS`, from both admissibilities and the agent's a_w over the classical one's
    (numbers or arrays)."""
    admissible, classical = np.asarray(admissible), np.asarray(classical_admissible)
    return np.where(admissible != classical, np.where(admissible, 0, 2),
                    np.where(np.asarray(ratio) <= 1, 0, 1))


def compare(agent: Mapping[str, Any], classical: Mapping[str, Any]) -> str:
    """The verdict of ``agent`` against ``classical`` (two rows of one suite) on the whole
    suite."""
    return VERDICTS[int(verdict_codes(is_admissible(agent), is_admissible(classical),
                                      agent["a_w"] / classical["a_w"]))]


def verdict_stability(agent: Mapping[str, Any], classical: Mapping[str, Any],
                      reps: int = RESAMPLES, seed: int = RESAMPLE_SEED) -> float:
    """The share of ``reps`` paired bootstrap resamples of the suite's scenarios (drawn with
    replacement, the same draw for both rows) in which the verdict of ``agent`` against
    ``classical`` (two rows of one suite, with their ``per_scenario`` metrics) is
    :func:`compare`'s on the whole suite: each resample's mean a_w and summed contacts, its
    end-stop reference's contacts the bar of both."""
    a, c = ({key: np.asarray(row["per_scenario"][key], dtype=float) for key in SCENARIO_METRICS}
            for row in (agent, classical))
    n = len(a["a_w"])
    if n == 0 or any(len(v) != n for row in (a, c) for v in row.values()):
        raise ValueError("both rows need per_scenario metrics of the same scenarios")
    draw = np.random.default_rng(seed).integers(0, n, size=(reps, n))

    def admissible(m: dict[str, np.ndarray]) -> np.ndarray:
        return m["endstop_contacts"][draw].sum(1) <= m["endstop_reference_contacts"][draw].sum(1)

    codes = verdict_codes(admissible(a), admissible(c),
                          a["a_w"][draw].mean(1) / c["a_w"][draw].mean(1))
    return float(np.mean(codes == VERDICTS.index(compare(agent, classical))))


def decided_label(share: float) -> str:
    """A :func:`verdict_stability` as the summaries print it: ``"yes (100 %)"`` from
    :data:`DECIDED_SHARE`, else ``"no (63 %)"``."""
    return f"{'yes' if share >= DECIDED_SHARE else 'no'} ({100 * share:.0f} %)"
