"""Classical reference controllers for suspension-env, with stable-baselines3's ``predict``.

``baselines.available(env_id, observation, action_mode)`` lists the controllers that can drive an
env in that configuration; ``baselines.make(name, env, **kwargs)`` builds one from the env (its
linear model, parameters, control period and action scaling). Unknown names or keyword arguments
raise with the valid ones. ``<name>+guard`` entries are those controllers run with the
end-stop guard (:mod:`baselines.guard`). ``import baselines`` needs no torch.
"""

from __future__ import annotations

import inspect
from typing import Any

import suspension_env
from baselines.adaptive_lqg import AdaptiveLQG
from baselines.base import Controller
from baselines.classic import CONTROLLERS as _CLASSIC
from baselines.guard import GUARDED as _GUARDED
from baselines.lq_controllers import LQ_CONTROLLERS as _LQ
from baselines.lqg_tractor import TractorLQG, TractorLQR
from baselines.preview_lqr import PREVIEW_CONTROLLERS as _PREVIEW
from suspension_env.validation import check_choice

REGISTRY: dict[str, type[Controller]] = {
    **_CLASSIC, **_LQ, TractorLQG.name: TractorLQG, TractorLQR.name: TractorLQR,
    AdaptiveLQG.name: AdaptiveLQG, **_PREVIEW, **_GUARDED}


def available(env_id: str, observation: str = "sensors", action_mode: str | None = None
              ) -> list[str]:
    """Names of the controllers that apply to ``env_id`` with that observation (and action mode;
    ``None``: any mode the controller supports); ``env_id`` one of ``suspension_env.ENV_IDS``."""
    check_choice("env_id", env_id, suspension_env.ENV_IDS)
    return [name for name, cls in REGISTRY.items()
            if cls.applies_to(env_id, observation, action_mode)]


def make(name: str, env: Any, **kwargs: Any) -> Controller:
    """Build controller ``name`` for ``env`` (a suspension-env environment)."""
    if name not in REGISTRY:
        raise ValueError(f"unknown controller {name!r}; available: {sorted(REGISTRY)}")
    cls = REGISTRY[name]
    accepted = [p.name for p in inspect.signature(cls.__init__).parameters.values()
                if p.kind is inspect.Parameter.KEYWORD_ONLY]
    unknown = sorted(set(kwargs) - set(accepted))
    if unknown:
        raise TypeError(f"{name} got unknown keyword argument(s) {unknown}; accepted: {accepted}")
    return cls(env, **kwargs)


__all__ = ["REGISTRY", "Controller", "available", "make"]
