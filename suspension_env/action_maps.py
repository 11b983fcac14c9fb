"""Action maps: a normalised action in [-1, 1] ↔ a device command, and a desired force → a
feasible command. The env's devices and the baselines call these; each formula exists here once.

Formulas (functions on arrays, batched by numpy broadcasting; sign convention of
:mod:`suspension_env.devices.base`: ``v_rel`` positive in extension, ``f`` on the sprung side,
``f · v_rel ≤ 0`` passive):

=============================  ===================================================================
:func:`force_command`          ``"force"`` mode: ``f_des = a · force_scale_n``
:func:`damping_coefficient`    ``"damping"`` mode, coefficient dampers:
                               ``c = c_min (c_max / c_min)^((a + 1)/2)`` (a log map, ``a = 0``
                               the geometric mid-range)
:func:`hardness_command`       ``"damping"`` mode, Sohn et al. 2004 CVD: ``h = (a + 1)/2``
:func:`semi_active_coefficient` Ahn et al. 2023 eqs (29)–(31): desired force → coefficient, keeping
                               ``c_pre`` (``"hold"``) or falling to ``c_min`` (``"clip"``) where
                               the force would inject power
:func:`project_force`          Sohn et al. 2004 eq (55): desired force → the feasible interval
:func:`cvd_hardness`           the CVD hardness whose force between the Table 3 curves is ``f``
=============================  ===================================================================

and their inverses (:func:`force_action`, :func:`damping_action`, :func:`hardness_action`).

Map objects (frozen dataclasses, one per device kind, built by each env for its action mode:
``env.unwrapped.action_map``): :class:`CoefficientMap` (Ahn et al. 2023 and passenger-car
semi-active dampers), :class:`HardnessMap` (Sohn et al. 2004 CVD) and :class:`ForceMap` (active
actuators). The env calls :meth:`~CoefficientMap.apply` (action → device step); a controller calls
the inverse methods (``action_for_force``, ``two_state_action``, ``action_for_setting``), so what a
controller asks for and what the env applies come from the same arithmetic.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from suspension_env.validation import check_choice, check_positive

if TYPE_CHECKING:  # types only: the devices import this module
    from suspension_env.devices import ActuatorOutput, CVDParams, SemiActiveDamperParams

__all__ = [
    "ACTION_MODES",
    "CVD_SPAN_EPS",
    "CoefficientMap",
    "ForceMap",
    "HardnessMap",
    "clipped_optimal_coefficient",
    "cvd_hardness",
    "damping_action",
    "damping_coefficient",
    "force_action",
    "force_command",
    "hardness_action",
    "hardness_command",
    "project_force",
    "semi_active_coefficient",
]

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: The ``action_mode`` values: a device setting, or a desired force.
ACTION_MODES = ("damping", "force")
#: N, CVD curves closer than this define no hardness fraction (``h = (f − f_soft) / span``).
CVD_SPAN_EPS = 1e-9


# ============================================================================ the formulas
def force_command(action: Any, force_scale_n: float) -> Any:
    """``"force"`` mode: the desired force ``f_des = a · force_scale_n`` (N)."""
    return action * force_scale_n


def force_action(force_n: Any, force_scale_n: float) -> Any:
    """Inverse of :func:`force_command`: the action asking for ``force_n`` (N), unclipped."""
    return force_n / force_scale_n


def damping_coefficient(action: ArrayLike, damper: SemiActiveDamperParams) -> FloatArray:
    """The ``"damping"`` action's coefficient (N·s/m): ``c_min (c_max / c_min)^((a + 1) / 2)``.

    Equal action steps are equal ratios of damping, and ``a = 0`` is the geometric mid-range.
    """
    return damper.c_min * (damper.c_max / damper.c_min) ** ((np.asarray(action) + 1.0) / 2.0)


def damping_action(c: ArrayLike, damper: SemiActiveDamperParams) -> FloatArray:
    """Inverse of :func:`damping_coefficient`: the action giving coefficient ``c`` (N·s/m)."""
    c = np.asarray(c, dtype=float)
    return 2.0 * np.log(c / damper.c_min) / np.log(damper.c_max / damper.c_min) - 1.0


def hardness_command(action: Any) -> Any:
    """``"damping"`` mode on the Sohn et al. 2004 CVD: hardness ``h = (a + 1) / 2`` (0 soft, 1
    hard)."""
    return (action + 1.0) / 2.0


def hardness_action(h: Any) -> Any:
    """Inverse of :func:`hardness_command`: the action of hardness ``h``, ``2 h − 1``."""
    return 2.0 * h - 1.0


def semi_active_coefficient(
    f_des: ArrayLike,
    v_rel: ArrayLike,
    c_pre: ArrayLike,
    params: SemiActiveDamperParams,
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """Coefficient a semi-active damper uses for a desired force (Ahn et al. 2023 eq (31), batched).

    ``c = clip(−f_des / v_rel, c_min, c_max)`` when the desired force dissipates
    (``P = −f_des · v_rel ≥ 0``, eq (29)); otherwise (``P < 0``) and inside the dead band
    ``|v_rel| <= v_eps`` the rule's fallback: ``c_pre`` (``"hold"``) or ``c_min`` (``"clip"``).
    The range ``[c_min, c_max]`` is this package's addition: eq (31) has no bounds.

    Parameters
    ----------
    f_des : array_like
        Desired force, N (module sign convention).
    v_rel : array_like
        Stroke rate, m/s, positive in extension.
    c_pre : array_like
        Previous coefficient, N·s/m (used by ``"hold"``).
    params : SemiActiveDamperParams
        Range and rule.

    Returns
    -------
    c : ndarray
        Coefficient in ``[c_min, c_max]`` (``c_pre`` is returned as given under ``"hold"``).
    passivity_violation : ndarray of bool
        ``f_des · v_rel > 0``: the desired force would have injected power.
    saturated : ndarray of bool
        Passive command whose coefficient fell outside ``[c_min, c_max]``.
    """
    f, v, c_pre = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (f_des, v_rel, c_pre)))
    for name, arr in (("f_des", f), ("v_rel", v), ("c_pre", c_pre)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} must be finite (no NaN or inf)")
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        violation = f * v > 0
        dead = np.abs(v) <= params.v_eps
        c_req = -f / np.where(dead, 1.0, v)
    fallback = c_pre if params.rule == "hold" else np.full_like(f, params.c_min)
    use_fallback = violation | dead
    saturated = ~use_fallback & ((c_req < params.c_min) | (c_req > params.c_max))
    c = np.where(use_fallback, fallback, np.clip(c_req, params.c_min, params.c_max))
    return c, violation, saturated


def clipped_optimal_coefficient(
    f_des: ArrayLike, v_rel: ArrayLike, damper: SemiActiveDamperParams
) -> FloatArray:
    """The clipped-optimal coefficient (N·s/m) for a desired force: :func:`semi_active_coefficient`
    with the ``"clip"`` rule whatever the damper's own, i.e. ``clip(−f/v, c_min, c_max)`` where the
    force dissipates (``f v < 0``, ``|v| > v_eps``), else ``c_min`` (what a controller asks the
    damper for when it has no memory of the previous coefficient)."""
    clip = dataclasses.replace(damper, rule="clip")
    return semi_active_coefficient(f_des, v_rel, damper.c_min, clip)[0]


def project_force(
    f_des: FloatArray, v_rel: FloatArray, low: FloatArray, high: FloatArray
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """Sohn et al. 2004 eq (55): a desired force projected onto the feasible interval
    ``[low, high]``.

    Eq (55) (``f_s = f_s^*`` above the maximum, ``u_s`` between, ``f_{s*}`` below the minimum) is a
    clip onto the interval (for the CVD the Table 3 bounds at ``v_rel``,
    :func:`~suspension_env.devices.cvd_force_bounds`). A desired force that would inject power
    lands on the bound nearest zero.

    Returns
    -------
    f : ndarray
        Feasible force, N.
    passivity_violation : ndarray of bool
        ``f_des · v_rel > 0``.
    saturated : ndarray of bool
        Passive ``f_des`` outside ``[low, high]``.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        violation = f_des * v_rel > 0
    saturated = ~violation & ((f_des < low) | (f_des > high))
    return np.clip(f_des, low, high), violation, saturated


def cvd_hardness(force_n: Any, hard: FloatArray, soft: FloatArray, undefined: Any) -> FloatArray:
    """The CVD hardness ``h`` whose force ``f_soft + h (f_hard − f_soft)`` is ``force_n``,
    unclipped: ``(f − f_soft) / (f_hard − f_soft)``, and ``undefined`` where the two curves meet
    (``|f_hard − f_soft| <= CVD_SPAN_EPS``, e.g. at ``v_rel = 0``)."""
    span = hard - soft
    defined = np.abs(span) > CVD_SPAN_EPS
    return np.where(defined, (force_n - soft) / np.where(defined, span, 1.0), undefined)


# ============================================================================ the map objects
@dataclass(frozen=True, kw_only=True)
class _ActionMap:
    """An env's action map: its ``action_mode`` and the N per unit action of ``"force"``."""

    mode: str
    force_scale_n: float  # N per unit action ("force" mode)

    #: The modes this device accepts.
    modes: ClassVar[tuple[str, ...]] = ACTION_MODES

    def __post_init__(self) -> None:
        check_choice(f"{type(self).__name__}.mode", self.mode, self.modes)
        check_positive(f"{type(self).__name__}.force_scale_n", self.force_scale_n)

    def force_action(self, force_n: Any) -> Any:
        """The ``"force"``-mode action asking for ``force_n`` (N), unclipped."""
        return force_action(force_n, self.force_scale_n)


@dataclass(frozen=True, kw_only=True)
class ForceMap(_ActionMap):
    """An active actuator: ``"force"`` mode only, ``f_des = a · force_scale_n`` (Jeong et al. 2022's
    force per corner; the device saturates it at its limit)."""

    mode: str = "force"
    modes: ClassVar[tuple[str, ...]] = ("force",)

    def apply(self, device: Any, action: FloatArray, v_rel: FloatArray
              ) -> tuple[ActuatorOutput, FloatArray]:
        """One device step for ``action`` (N, k) in [-1, 1]: ``(output, commanded force)``."""
        f_des = force_command(action, self.force_scale_n)
        return device.step(f_des), f_des


@dataclass(frozen=True, kw_only=True)
class CoefficientMap(_ActionMap):
    """A damper of variable coefficient (Ahn et al. 2023 eqs (29)–(31), the passenger-car damper).

    ``"damping"``: the log map :func:`damping_coefficient`; ``"force"``:
    ``f_des = a · force_scale_n``, which the device turns into a coefficient by its rule
    (:func:`semi_active_coefficient`, Ahn et al. 2023 eq (31)).
    """

    damper: SemiActiveDamperParams

    def apply(self, device: Any, action: FloatArray, v_rel: FloatArray
              ) -> tuple[ActuatorOutput, FloatArray]:
        """One device step for ``action`` (N, k) in [-1, 1]: ``(output, commanded force)``."""
        if self.mode == "damping":
            c = damping_coefficient(action, self.damper)
            return device.step_coefficient(c, v_rel), -c * v_rel
        f_des = force_command(action, self.force_scale_n)
        return device.step_force(f_des, v_rel), f_des

    def setting_for_action(self, action: ArrayLike) -> FloatArray:
        """``"damping"`` mode: the coefficient (N·s/m) of ``action``."""
        return damping_coefficient(action, self.damper)

    def action_for_setting(self, c: ArrayLike) -> FloatArray:
        """``"damping"`` mode: the action (unclipped) of coefficient ``c`` (N·s/m)."""
        return damping_action(c, self.damper)

    def two_state_action(self, hard: ArrayLike, v_rel: FloatArray) -> FloatArray:
        """Action for the hardest (``hard`` true) or softest coefficient at ``v_rel`` (m/s)."""
        if self.mode == "damping":  # c_max ↔ a = 1, c_min ↔ a = −1
            return np.where(hard, 1.0, -1.0)
        c = np.where(hard, self.damper.c_max, self.damper.c_min)
        return self.force_action(-c * v_rel)

    def action_for_force(self, f_des: FloatArray, v_rel: FloatArray | None) -> FloatArray:
        """Action asking for the desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s).

        ``"force"``: ``f_des / force_scale_n`` (the env applies eq (31); ``v_rel`` may be
        ``None``). ``"damping"``: the action of :func:`clipped_optimal_coefficient`.
        """
        if self.mode == "force":
            return self.force_action(f_des)
        if v_rel is None:
            raise ValueError("v_rel must be given in the 'damping' action mode (the coefficient "
                             "of a force depends on the stroke rate)")
        c = clipped_optimal_coefficient(f_des, v_rel, self.damper)
        return np.asarray(self.action_for_setting(c), dtype=float)

    def realised_coefficient(self, action: ArrayLike, v_rel: FloatArray, c_prev: FloatArray
                             ) -> FloatArray:
        """Coefficient (N·s/m) the env applies for ``action`` (no valve lag or delay assumed):
        the log map, or eq (31) on ``f_des`` with ``c_prev`` the previous target."""
        a = np.clip(action, -1.0, 1.0)
        if self.mode == "damping":
            return damping_coefficient(a, self.damper)
        return semi_active_coefficient(force_command(a, self.force_scale_n), v_rel, c_prev,
                                       self.damper)[0]


@dataclass(frozen=True, kw_only=True)
class HardnessMap(_ActionMap):
    """Sohn et al. 2004's continuously variable damper (Table 3 curves, eq (55)).

    ``"damping"``: hardness ``h = (a + 1)/2`` (:func:`hardness_command`); ``"force"``:
    ``f_des = a · force_scale_n``, projected by the device onto its curves (eq (55)).
    """

    cvd: CVDParams

    def apply(self, device: Any, action: FloatArray, v_rel: FloatArray
              ) -> tuple[ActuatorOutput, FloatArray]:
        """One device step for ``action`` (N, k) in [-1, 1]: ``(output, commanded force)``."""
        if self.mode == "damping":
            out = device.step_hardness(hardness_command(action), v_rel)
            return out, out.force
        f_des = force_command(action, self.force_scale_n)
        return device.step_force(f_des, v_rel), f_des

    def setting_for_action(self, action: Any) -> Any:
        """``"damping"`` mode: the hardness of ``action``."""
        return hardness_command(action)

    def action_for_setting(self, h: Any) -> Any:
        """``"damping"`` mode: the action of hardness ``h`` in [0, 1]."""
        return hardness_action(h)

    def two_state_action(self, hard: ArrayLike, v_rel: FloatArray) -> FloatArray:
        """Action for the hard (``hard`` true, 0 A) or soft (1.6 A) curve at ``v_rel`` (m/s)."""
        if self.mode == "damping":  # h = 1 ↔ a = 1, h = 0 ↔ a = −1
            return np.where(hard, 1.0, -1.0)
        f_hard, f_soft = self.cvd.curves(v_rel)
        return self.force_action(np.where(hard, f_hard, f_soft))

    def action_for_force(self, f_des: FloatArray, v_rel: FloatArray | None) -> FloatArray:
        """Action asking for the desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s).

        ``"force"``: ``f_des / force_scale_n`` (the env projects it, eq (55); ``v_rel`` may be
        ``None``). ``"damping"``: the hardness whose force between the soft and hard curves is
        nearest ``f_des`` (:func:`cvd_hardness` clipped to [0, 1]), ``h = 0`` where ``f_des``
        would not dissipate.
        """
        if self.mode == "force":
            return self.force_action(f_des)
        if v_rel is None:
            raise ValueError("v_rel must be given in the 'damping' action mode (the hardness "
                             "of a force depends on the stroke rate)")
        f_hard, f_soft = self.cvd.curves(v_rel)
        h = cvd_hardness(f_des, f_hard, f_soft, 0.0)
        h = np.where(f_des * v_rel < 0, np.clip(h, 0.0, 1.0), 0.0)
        return hardness_action(h)
