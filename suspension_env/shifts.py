"""Shifted copies of the frozen evaluation suites: the same scenarios and seeds, one thing changed.

The shifts (``SHIFTS``), each outside the suites:

* ``nominal`` — the suite itself;
* ``unseen_speed`` — every scenario at the env's declared ``unseen_speed_kmh``
  (:class:`~suspension_env.registration.EnvDeclaration`: above every suite speed);
* ``rougher_road`` — every ISO 8608 class one class rougher (A → B, …), Sohn et al. 2004's paved →
  unpaved run on classes one rougher than the env's default; the bump unchanged;
* ``double_sensor_noise`` — ``sensor_noise = 2`` (twice every sensor's noise);
* ``parameters_10pct`` — every mass, stiffness and damping parameter scaled by a factor drawn
  per episode from U(0.9, 1.1) (``randomize``; controllers keep their nominal design).

:func:`shifted` gives the shifted suite and the env arguments the shift adds; the generalisation
report (``agents/generalisation.py``) scores every controller under each shift of the test
suite, and a guard may be tuned on a shifted *validation* suite
(``baselines/guard_tuning.py``).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import gymnasium as gym

from suspension_env import evaluation, registration
from suspension_env.envs.config import RANDOMIZE_PREFIXES, randomized_fields
from suspension_env.roads import ROAD_CLASSES
from suspension_env.validation import check_choice

SHIFTS = ("nominal", "unseen_speed", "rougher_road", "double_sensor_noise",
          "parameters_10pct")
#: Relative half-range of the ``parameters_10pct`` shift.
PARAMETER_SPREAD = 0.1


def unseen_speed_kmh(env_id: str) -> float:
    """The speed of the ``unseen_speed`` shift on ``env_id`` (km/h), as its module declares it;
    ``ValueError`` for an env that declares none."""
    speed = registration.declaration(env_id).unseen_speed_kmh
    if speed is None:
        raise ValueError(f"{env_id} declares no unseen_speed_kmh (EnvDeclaration): the "
                         "unseen_speed shift needs one")
    return speed


def _unwrapped(env_id: str) -> Any:
    """The env ``env_id`` at its defaults (its configuration and parameters), closed."""
    with gym.make(env_id) as env:
        return env.unwrapped


def rougher(road_class: str) -> str:
    """The ISO 8608 class one rougher than ``road_class`` (A → B, …; the roughest stays)."""
    check_choice("road_class", road_class, list(ROAD_CLASSES))
    classes = list(ROAD_CLASSES)
    return classes[min(classes.index(road_class) + 1, len(classes) - 1)]


def shifted(env_id: str, suite: str, shift: str) -> tuple[evaluation.Suite, dict[str, Any]]:
    """The suite ``suite`` of ``env_id`` under ``shift`` (see the module doc), and the env
    arguments the shift adds."""
    check_choice("shift", shift, SHIFTS)
    base = evaluation.get_suite(env_id, suite)
    scenarios = base.scenarios
    kwargs: dict[str, Any] = {}
    if shift == "unseen_speed":
        speed = unseen_speed_kmh(env_id)
        scenarios = tuple(dataclasses.replace(s, speed_kmh=speed) for s in scenarios)
    elif shift == "rougher_road":
        scenarios = tuple(dataclasses.replace(s, road=rougher(s.road))
                          if s.road in ROAD_CLASSES else s for s in scenarios)
        if any(s.road == "paved_unpaved" for s in scenarios):
            default = _unwrapped(env_id).config.paved_unpaved_classes
            kwargs["paved_unpaved_classes"] = tuple(rougher(c) for c in default)
    elif shift == "double_sensor_noise":
        kwargs["sensor_noise"] = 2.0
    elif shift == "parameters_10pct":
        params = _unwrapped(env_id).params
        kwargs["randomize"] = {c: PARAMETER_SPREAD for c in RANDOMIZE_PREFIXES
                               if randomized_fields(params, c)}
    name = base.name if shift == "nominal" else f"{base.name}+{shift}"
    return evaluation.Suite(name, env_id, scenarios), kwargs


__all__ = ["PARAMETER_SPREAD", "SHIFTS", "rougher", "shifted", "unseen_speed_kmh"]
