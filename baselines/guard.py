"""End-stop guard: any classical controller, held off the end-stops the way production
semi-active systems are.

Per actuator and control step the guard predicts the stroke one horizon ahead from what the
controller itself observes, ``ŝ = s + ṡ τ``, and while ``|ŝ| > margin × travel_limit_m`` with
the stroke moving outward (``ṡ ŝ > 0``) it replaces the controller's command with the
strongest force the device can give against that motion; elsewhere the controller's action
passes unchanged.

Strongest opposing force, per device (inverted through the env's action map,
:mod:`suspension_env.action_maps`):

* semi-active damper or CVD, ``action_mode="damping"``: the hardest setting, ``c_max`` or the
  hard Table 3 curve (``h = 1``), :meth:`~suspension_env.action_maps.CoefficientMap.
  two_state_action`;
* the same in ``action_mode="force"``: the largest request the action range allows against
  the motion, ``−sign(ṡ) × force_scale_n``, which the env realises at the true stroke rate as
  the hardest force of its device up to that size (eq (31) of Ahn et al. 2023: the
  coefficient ``min(force_scale_n / |ṡ|, c_max)``; eq (55) of Sohn et al. 2004: the hard
  curve, which passes 3 kN only in rebound beyond about 1.2 m/s);
* active actuator: the stiff spring-damper ``f = −(f_max / travel_limit_m) ŝ`` clipped to
  ``±f_max`` (spring rate ``f_max / travel``, damping rate that times ``τ``), so the guard
  asks for at least ``margin × f_max`` when it acts and the full force at the limit.

Signals (only what the controller may observe):

* ``observation="state"``: the stroke outputs of the env's linear model (the Macpherson
  strut's nonlinear geometry, :func:`suspension_env.plants.macpherson.make_kinematics`) and
  their rates (:func:`baselines.observers.velocity_rows`);
* ``observation="sensors"`` with stroke sensors: the LVDT strokes and their low-pass rates
  (tractor rear mount, every car corner);
* otherwise the controller's own observer, ``stroke_estimate()`` (Sohn et al. 2004's adaptive LQG
  on Macpherson-v0's one accelerometer), or, for a controller without one there, the same
  Kalman filter frozen at its class-C design (:class:`~baselines.adaptive_lqg.AdaptiveLQG`
  with ``adaptive=False``), fed with the forces actually sent.

A controller whose observer predicts with its own command learns the action sent
(:meth:`~baselines.base.Controller.commanded`).

Each guarded law comes tuned two ways (:data:`GUARD_TUNINGS`): ``<name>+guard``, its horizon
and margin tuned on the validation suite (:data:`TUNED`), and ``<name>+guard-rough``, tuned on
the validation suite one ISO 8608 class rougher (:data:`TUNED_ROUGH`, the ``rougher_road``
shift of :mod:`suspension_env.shifts`): a guard for harsher roads than the suites', bought with
some comfort on the suites' own.

:class:`EndStopGuard` is the guard itself; :class:`GuardedPolicy` runs any policy with SB3's
``predict`` (a trained agent) with it. Registered variants (:data:`GUARDED`): ``<name>+guard``
for skyhook (every semi-active env), Ahn et al. 2023's LQG, Sohn et al. 2004's adaptive LQG,
the best LQ design of each active car (Jeong et al. 2022: LQSOFq2, LQRf3) and ``preview_lqr``
on the preview cars (docs/preview.md), and their ``+guard-rough`` twins. Their horizon and
margin come from validation suites only (:mod:`baselines.guard_tuning`).
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from baselines.adaptive_lqg import AdaptiveLQG
from baselines.base import Controller, spec_of
from baselines.classic import Skyhook
from baselines.lq_controllers import LQRf3, LQSOFq2
from baselines.lqg_tractor import TractorLQG
from baselines.observers import velocity_rows
from baselines.preview_lqr import PreviewLQR
from suspension_env.envs.spec import ControllerSpec
from suspension_env.plants import macpherson
from suspension_env.validation import check_choice

Array = np.ndarray

#: s, accepted horizon τ: (0, 0.2]. 0.2 s is a quarter period of the car body modes (1.2–1.4
#: Hz, Table 1 of Jeong et al. 2022 and Sohn et al. 2004): over longer, a stroke's linear
#: extrapolation passes the turn of the motion it predicts.
HORIZON_RANGE_S = (0.0, 0.2)
#: Accepted margin (fraction of the travel): (0, 1].
MARGIN_RANGE = (0.0, 1.0)


@dataclass(frozen=True)
class GuardSetting:
    """A guard's horizon ``horizon_s`` (s) and ``margin`` (fraction of ``travel_limit_m``)."""

    horizon_s: float
    margin: float

    def __post_init__(self) -> None:
        check_guard_parameters(self.horizon_s, self.margin)


def check_guard_parameters(horizon_s: Any, margin: Any) -> tuple[Array, Array]:
    """``horizon_s`` and ``margin`` (numbers, or one per row of a batch) as float arrays;
    ``ValueError`` naming the parameter and its range otherwise."""
    out = []
    for name, value, (low, high), unit in (("horizon_s", horizon_s, HORIZON_RANGE_S, " s"),
                                           ("margin", margin, MARGIN_RANGE, "")):
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            arr = None
        if (arr is None or isinstance(value, bool) or arr.ndim > 1 or arr.size == 0
                or not np.all(np.isfinite(arr)) or np.any(arr <= low) or np.any(arr > high)):
            raise ValueError(f"{name} must be a number (or one per row) in ({low}, {high}]"
                             f"{unit}, got {value!r}")
        out.append(arr)
    return out[0], out[1]


#: A light setting (τ = 20 ms, margin 0.9) for a variant on an env :data:`TUNED` has no entry
#: for.
DEFAULT_SETTING = GuardSetting(horizon_s=0.02, margin=0.9)

#: (controller, env id) → the setting tuned on the validation suite, reproduced by
#: ``python -m baselines.guard_tuning --tune ENV_ID`` (default grid τ ∈ {10, 20, 30, 50} ms ×
#: margin ∈ {0.6, 0.7, 0.8, 0.9}; rule: :mod:`baselines.guard_tuning`). Validation a_w (m/s²)
#: and contacts unguarded → guarded; end-stop reference's contacts in brackets:
TUNED: dict[tuple[str, str], GuardSetting] = {
    # 0.694, 11 → 0.705, 0 [0]
    ("skyhook", "suspension/TractorCabin-v0"): GuardSetting(horizon_s=0.02, margin=0.9),
    # 0.6045, 0 → 0.6054, 0 [0]
    ("lqg", "suspension/TractorCabin-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.621, 98 → 0.625, 95 [110, the CVD at h = 1]
    ("skyhook", "suspension/Macpherson-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.625, 123 → 0.626, 118 [110]: no setting meets the reference (the CVD gives at most
    # 764 N in compression, Table 3); nor does a longer look-ahead (--horizons 0.08 0.12 0.2
    # --margins 0.3 0.5 0.7: at best 111 contacts, at a_w 0.690)
    ("adaptive_lqg", "suspension/Macpherson-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.924, 0 → 0.924, 0 [0]
    ("skyhook", "suspension/QuarterCarSemiActive-v0"): GuardSetting(horizon_s=0.02, margin=0.9),
    # 0.454, 0 → 0.454, 0 [0]
    ("skyhook", "suspension/FullCarSemiActive-v0"): GuardSetting(horizon_s=0.01, margin=0.8),
    # 0.898, 2 → 0.905, 0 [0]
    ("LQSOFq2", "suspension/QuarterCar-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.427, 0 → 0.427, 0 [0]
    ("LQRf3", "suspension/FullCar-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.5230, 0 → 0.5230, 0 [0]
    ("preview_lqr", "suspension/QuarterCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.2365, 0 → 0.2366, 0 [0]
    ("preview_lqr", "suspension/FullCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.4294, 0 → 0.4294, 0 [0]
    ("LQRf3", "suspension/FullCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
}

#: The shift of :mod:`suspension_env.shifts` applied to the validation suite a guard is tuned
#: on → the suffix of its rows' names.
GUARD_TUNINGS: dict[str, str] = {"nominal": "+guard", "rougher_road": "+guard-rough"}

#: (controller, env id) → the setting tuned on the validation suite one class rougher
#: (``python -m baselines.guard_tuning --tune ENV_ID --variant NAME+guard-rough``, the same grid
#: and rule). Rougher validation a_w (m/s²) and contacts unguarded → guarded; the end-stop
#: reference's contacts on the same rougher roads in brackets:
TUNED_ROUGH: dict[tuple[str, str], GuardSetting] = {
    # 1.728, 166 → 1.751, 0 [0]
    ("skyhook", "suspension/TractorCabin-v0"): GuardSetting(horizon_s=0.02, margin=0.9),
    # 1.984, 223 → 1.617, 0 [0]: guarded, LQG rides better than alone (on these roads its
    # end-stop impacts dominate its a_w)
    ("lqg", "suspension/TractorCabin-v0"): GuardSetting(horizon_s=0.01, margin=0.8),
    # 1.606, 632 → 1.706, 625 [609, the CVD at h = 1]: no setting meets it (the fewest contacts)
    ("skyhook", "suspension/Macpherson-v0"): GuardSetting(horizon_s=0.05, margin=0.9),
    # 1.817, 689 → 1.816, 679 [609]: nor here
    ("adaptive_lqg", "suspension/Macpherson-v0"): GuardSetting(horizon_s=0.05, margin=0.7),
    # 1.828, 85 → 1.955, 15 [16]
    ("skyhook", "suspension/QuarterCarSemiActive-v0"): GuardSetting(horizon_s=0.02, margin=0.8),
    # 0.860, 194 → 0.932, 20 [23]
    ("skyhook", "suspension/FullCarSemiActive-v0"): GuardSetting(horizon_s=0.02, margin=0.8),
    # 1.888, 71 → 2.348, 14 [16]
    ("LQSOFq2", "suspension/QuarterCar-v0"): GuardSetting(horizon_s=0.05, margin=0.8),
    # 0.852, 35 → 0.855, 12 [23]
    ("LQRf3", "suspension/FullCar-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 0.852, 35 → 0.855, 12 [23] (the full car's LQRf3: the preview does not reach it)
    ("LQRf3", "suspension/FullCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.9),
    # 1.298, 31 → 1.352, 13 [16]
    ("preview_lqr", "suspension/QuarterCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.8),
    # 0.601, 68 → 0.617, 18 [23]
    ("preview_lqr", "suspension/FullCarPreview-v0"): GuardSetting(horizon_s=0.01, margin=0.8),
}

#: The tuned settings of each of :data:`GUARD_TUNINGS`.
TUNED_BY_SHIFT: dict[str, dict[tuple[str, str], GuardSetting]] = {
    "nominal": TUNED, "rougher_road": TUNED_ROUGH}


# ================================================================================ signals
class _StateStrokes:
    """Strokes and rates from ``observation="state"``: linear-model rows (Macpherson: the
    strut's nonlinear geometry, as the env's end-stop sees it)."""

    def __init__(self, spec: ControllerSpec) -> None:
        self.n = len(spec.state_names)
        if spec.plant == "macpherson":
            self._kinematics = macpherson.make_kinematics(spec.params)
            return
        self._kinematics = None
        model = spec.linear_model
        labels = list(model.output_labels)
        idx = [labels.index(name) for name in spec.stroke_outputs]
        if np.any(np.asarray(model.D)[idx]):
            raise ValueError("the stroke outputs are not positions of the state")
        self._stroke = np.asarray(model.C)[idx]
        self._rate = velocity_rows(spec).rate

    def __call__(self, obs: Array) -> tuple[Array, Array]:
        x = obs[:, : self.n]
        if self._kinematics is not None:
            stroke, rate = self._kinematics(x)
            return stroke[:, None], rate[:, None]
        return x @ self._stroke.T, x @ self._rate.T


class _MeasuredStrokes:
    """Strokes and rates from the stroke sensors (LVDT deflection and its low-pass rate)."""

    def __init__(self, columns: tuple[list[int], list[int]]) -> None:
        self.strokes, self.rates = columns

    def __call__(self, obs: Array) -> tuple[Array, Array]:
        return obs[:, self.strokes], obs[:, self.rates]

    @staticmethod
    def columns(spec: ControllerSpec) -> tuple[list[int], list[int]] | None:
        """Observation columns of the k strokes (m) and their rates (m/s), or ``None``."""
        names = spec.observation_names
        measured = [i for i, n in enumerate(names) if n.startswith(("stroke", "rear_deflection"))]
        strokes = [i for i in measured if "rate" not in names[i]]
        rates = [i for i in measured if "rate" in names[i]]
        k = spec.n_actuators
        return (strokes, rates) if len(strokes) == len(rates) == k else None


def _signal_kind(spec: ControllerSpec, inner: type[Controller] | None) -> str | None:
    """Where the guard reads strokes: ``"state"``, ``"sensors"``, ``"controller"`` (the
    ``stroke_estimate`` of ``inner``'s observer), ``"observer"`` (the frozen Sohn et al. 2004
    filter) or ``None``."""
    if spec.observation == "state":
        return "state"  # every plant declares its strokes (ControllerSpec.stroke_outputs)
    if _MeasuredStrokes.columns(spec) is not None:
        return "sensors"
    if inner is not None and hasattr(inner, "stroke_estimate"):
        return "controller"
    if AdaptiveLQG.applies_to(spec.env_id, spec.observation, spec.action_mode):
        return "observer"
    return None


# ================================================================================ the guard
class EndStopGuard:
    """The guard alone: per row and actuator, the controller's action or the device's
    strongest opposing force (module docstring), for a batch of observations.

    Parameters
    ----------
    env : the suspension-env environment the policy drives (single or vector).
    horizon_s, margin : τ (s, in (0, 0.2]) and the margin (in (0, 1]), each a number or one
        per row of the batch (a grid in one vector env).
    estimate : a callable returning ``(stroke, rate)`` (N, k) of the policy's own observer
        after each step, or ``None``: then the guard reads them from the observation (state or
        stroke sensors) or runs its own filter (Macpherson-v0's accelerometer).

    Attributes: ``guard_steps`` (N, k) actuator-steps commanded by the guard since the batch
    was allocated; ``observer``, the filter it runs (or ``None``).
    """

    def __init__(self, env: Any, *, horizon_s: Any, margin: Any,
                 estimate: Any = None) -> None:
        self.spec = spec_of(env)
        self.horizon_s, self.margin = check_guard_parameters(horizon_s, margin)
        self.travel_m = float(self.spec.travel_limit_m)
        kind = "controller" if estimate is not None else _signal_kind(self.spec, None)
        self.observer: Controller | None = None
        if kind == "state":
            self._strokes = _StateStrokes(self.spec)
        elif kind == "sensors":
            self._strokes = _MeasuredStrokes(_MeasuredStrokes.columns(self.spec))
        elif kind == "controller":
            self._strokes = lambda obs: estimate()
        elif kind == "observer":
            self.observer = AdaptiveLQG(env, adaptive=False)
            self._strokes = lambda obs: self.observer.stroke_estimate()
        else:
            raise ValueError(f"the guard has no stroke signal on {self.spec.env_id} with "
                             f"observation={self.spec.observation!r}, action_mode="
                             f"{self.spec.action_mode!r}")
        self.allocate(1 if self.horizon_s.ndim == self.margin.ndim == 0 else
                      max(self.horizon_s.size, self.margin.size))

    def allocate(self, n: int) -> None:
        """Per-row state for a batch of ``n`` rows."""
        for name, arr in (("horizon_s", self.horizon_s), ("margin", self.margin)):
            if arr.ndim == 1 and arr.size != n:
                raise ValueError(f"{name} has {arr.size} values, one per row, for a batch of "
                                 f"{n} rows")
        if self.observer is not None:
            self.observer._batch = n
            self.observer._allocate(n)
        self.guard_steps = np.zeros((n, self.spec.n_actuators), dtype=int)

    def reset_rows(self, rows: Array) -> None:
        """A new episode on ``rows`` (bool mask)."""
        if self.observer is not None:
            self.observer._reset_rows(rows)

    def __call__(self, observation: Array, action: Array) -> Array:
        """The actions (N, k) sent for the policy's ``action`` (N, k) on ``observation``."""
        action = np.clip(action, -1.0, 1.0)
        if self.observer is not None:
            self.observer.act(observation)
        stroke, rate = self._strokes(observation)
        predicted = stroke + rate * self.horizon_s.reshape(-1, 1)
        guard = (np.abs(predicted) > self.margin.reshape(-1, 1) * self.travel_m) & (
            rate * predicted > 0)
        if guard.any():
            action = np.where(guard, self.strongest(predicted, rate), action)
            self.guard_steps += guard
        if self.observer is not None:
            self.observer.commanded(action)
        return action

    def strongest(self, predicted: Array, rate: Array) -> Array:
        """The action (N, k) of the device's strongest force against the stroke's motion
        (module docstring), for the predicted strokes and rates (m, m/s)."""
        m = self.spec.action_map
        if self.spec.device == "active":
            f_max = m.force_scale_n
            return m.force_action(np.clip(-f_max / self.travel_m * predicted, -f_max, f_max))
        if m.mode == "damping":
            return m.two_state_action(np.ones_like(rate, dtype=bool), rate)
        return m.force_action(-np.sign(rate) * m.force_scale_n)


class GuardedPolicy:
    """Any policy with stable-baselines3's ``predict`` (a trained agent, a user's controller)
    run with an :class:`EndStopGuard` on ``env``; ``predict`` has the same signature and
    returns the guarded action, and a policy with a ``commanded`` method (a residual agent's
    base controller, :mod:`agents.residual`) is told it where the guard overrode the policy.
    ``horizon_s`` and ``margin`` as :class:`EndStopGuard` (default :data:`DEFAULT_SETTING`)."""

    def __init__(self, policy: Any, env: Any, *, horizon_s: Any = DEFAULT_SETTING.horizon_s,
                 margin: Any = DEFAULT_SETTING.margin) -> None:
        if not callable(getattr(policy, "predict", None)):
            raise TypeError(f"policy must have SB3's predict(), got {type(policy).__name__}")
        self.policy = policy
        self.guard = EndStopGuard(env, horizon_s=horizon_s, margin=margin)
        self._batch: int | None = None

    @property
    def guard_steps(self) -> Array:
        """The guard's :attr:`EndStopGuard.guard_steps`."""
        return self.guard.guard_steps

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[Array, Any]:
        action, state = self.policy.predict(observation, state, episode_start, deterministic)
        obs = np.asarray(observation, dtype=float)
        single = obs.ndim == 1
        batch, act = (obs[None], np.asarray(action)[None]) if single else (obs, action)
        if self._batch != batch.shape[0]:
            self._batch = batch.shape[0]
            self.guard.allocate(self._batch)
        if episode_start is not None:
            starts = np.asarray(episode_start, dtype=bool).reshape(-1)
            if starts.any():
                self.guard.reset_rows(np.broadcast_to(starts, (self._batch,)))
        out = self.guard(batch, np.asarray(act, dtype=float).reshape(batch.shape[0], -1))
        commanded = getattr(self.policy, "commanded", None)
        if commanded is not None and np.any(out != act):  # e.g. a residual agent's observer
            commanded(out)
        out = out.astype(np.float32).reshape(np.shape(act))
        return (out[0] if single else out), state


class GuardedController(Controller):
    """A registered controller run with the end-stop guard (module docstring).

    Subclasses (one per guarded law and tuning, :func:`guarded`) set :attr:`inner_type` and
    :attr:`tuned_on`; the env must suit both the law and the guard's signals. Keyword
    arguments: ``horizon_s`` and ``margin`` (:class:`EndStopGuard`; default: the setting tuned
    for this env on the :attr:`tuned_on` validation suite, :data:`TUNED_BY_SHIFT`, else
    :data:`DEFAULT_SETTING`); every other keyword goes to the wrapped controller.

    Attributes: ``inner`` (the wrapped controller), ``guard`` (its :class:`EndStopGuard`),
    ``setting`` (the :class:`GuardSetting`, when scalar), ``guard_steps`` (the guard's).
    """

    inner_type: ClassVar[type[Controller]]
    #: The shift of the validation suite the default setting was tuned on (:data:`GUARD_TUNINGS`).
    tuned_on: ClassVar[str] = "nominal"

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return cls.inner_type._supports(spec) and _signal_kind(spec, cls.inner_type) is not None

    @classmethod
    def tuned_kwargs(cls, env_id: str) -> dict[str, Any]:
        return cls.inner_type.tuned_kwargs(env_id)

    def __init__(self, env: Any, *, horizon_s: Any = None, margin: Any = None,
                 **kwargs: Any) -> None:
        super().__init__(env)
        tuned = TUNED_BY_SHIFT[self.tuned_on].get((self.inner_type.name, self.env_id),
                                                  DEFAULT_SETTING)
        horizon_s = tuned.horizon_s if horizon_s is None else horizon_s
        margin = tuned.margin if margin is None else margin
        check_guard_parameters(horizon_s, margin)  # before the (costly) inner design
        self.inner = self.inner_type(self.env, **kwargs)
        own = _signal_kind(self.spec, self.inner_type) == "controller"  # else measured
        estimate = self.inner.stroke_estimate if own else None  # type: ignore[attr-defined]
        self.guard = EndStopGuard(self.env, horizon_s=horizon_s, margin=margin,
                                  estimate=estimate)
        g = self.guard
        self.setting = (GuardSetting(float(g.horizon_s), float(g.margin))
                        if g.horizon_s.ndim == g.margin.ndim == 0 else None)

    @property
    def guard_steps(self) -> Array:
        return self.guard.guard_steps

    def _allocate(self, n: int) -> None:
        self.inner._batch = n
        self.inner._allocate(n)
        self.guard.allocate(n)

    def _reset_rows(self, rows: Array) -> None:
        self.inner._reset_rows(rows)
        self.guard.reset_rows(rows)

    def act(self, observation: Array) -> Array:
        action = self.guard(observation, self.inner.act(observation))
        self.inner.commanded(action)
        return action


def guarded(inner: type[Controller], tuned_on: str = "nominal") -> type[GuardedController]:
    """The registry class ``<inner.name>+guard`` (``+guard-rough`` for ``tuned_on=
    "rougher_road"``, :data:`GUARD_TUNINGS`): ``inner`` with the guard, wherever both apply;
    ``make`` accepts ``inner``'s keyword arguments besides ``horizon_s`` and ``margin``."""
    check_choice("tuned_on", tuned_on, list(GUARD_TUNINGS))

    def init(self: GuardedController, env: Any, **kwargs: Any) -> None:
        GuardedController.__init__(self, env, **kwargs)

    own = [p for p in inspect.signature(GuardedController.__init__).parameters.values()
           if p.kind is inspect.Parameter.KEYWORD_ONLY]
    theirs = [p for p in inspect.signature(inner.__init__).parameters.values()
              if p.kind is inspect.Parameter.KEYWORD_ONLY]
    positional = list(inspect.signature(GuardedController.__init__).parameters.values())[:2]
    init.__signature__ = inspect.Signature([*positional, *theirs, *own])  # type: ignore
    suffix = GUARD_TUNINGS[tuned_on]
    return type(f"Guarded{inner.__name__}" + ("" if tuned_on == "nominal" else "Rough"),
                (GuardedController,), {
        "__init__": init, "__doc__": f"``{inner.name}`` with the end-stop guard tuned on the "
        f"{tuned_on} validation suite (:class:`GuardedController`).", "__module__": __name__,
        "name": inner.name + suffix, "inner_type": inner, "tuned_on": tuned_on,
        "env_ids": inner.env_ids, "needs_state": inner.needs_state,
        "action_modes": inner.action_modes})


#: The guarded variants, by registry name.
GUARDED: dict[str, type[GuardedController]] = {
    cls.name: cls for tuned_on in GUARD_TUNINGS
    for cls in (guarded(inner, tuned_on) for inner in (Skyhook, TractorLQG, AdaptiveLQG,
                                                       LQSOFq2, LQRf3, PreviewLQR))}


__all__ = ["DEFAULT_SETTING", "GUARDED", "GUARD_TUNINGS", "HORIZON_RANGE_S", "MARGIN_RANGE",
           "TUNED", "TUNED_BY_SHIFT", "TUNED_ROUGH",
           "EndStopGuard", "GuardSetting", "GuardedController", "GuardedPolicy",
           "check_guard_parameters", "guarded"]
