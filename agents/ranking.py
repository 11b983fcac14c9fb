"""The ranking rule of the leaderboard, on rows of metrics, and what a trained run is scored on.

A controller is *admissible* on a suite when its end-stop contacts, summed over the suite's
scenarios, do not exceed those of the env's end-stop reference on the same scenarios (the
reference hardware; Macpherson-v0: the CVD at its hardest setting). Admissible controllers rank
first, by ISO 2631 a_w (lowest first), then the inadmissible ones, also by a_w; equal a_w goes
to fewer end-stop contacts, then to the controller's name. Training keeps its best policy by
the same rule (:mod:`agents.training`), and so does the choice of the seed that ships
(:mod:`agents.seeds`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

#: Env arguments of a training config that set the training *distribution* (the speeds drawn,
#: the random road classes, the randomised vehicle), not the policy's interface: a run is
#: scored without them, on the suite's own scenarios and the nominal vehicle, as every
#: baseline is.
TRAINING_DISTRIBUTION_KWARGS = ("speed_kmh", "road_classes", "randomize")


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
