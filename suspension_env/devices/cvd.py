"""The continuously variable damper (CVD) of Sohn et al. 2004: Table 3 force curves, eq (55).

The force at a stroke rate lies between the two measured curves of Table 3
(:func:`cvd_force_bounds`); a desired force is projected onto them by eq (55)
(:func:`~suspension_env.action_maps.project_force`, :func:`cvd_project`) and the device holds the
valve **hardness** ``h ∈ [0, 1]`` that produces it (:class:`CVD`). Sign convention:
:mod:`suspension_env.devices.base`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from suspension_env.action_maps import CVD_SPAN_EPS, cvd_hardness, project_force
from suspension_env.devices.base import (
    ActuatorOutput,
    BoolArray,
    FloatArray,
    ForceLaw,
    SettingDevice,
    batch_shape,
)
from suspension_env.validation import check_range

__all__ = ["CVD", "CVD_SPAN_EPS", "CVD_V_FIT_HIGH", "CVD_V_FIT_LOW", "CVDParams", "cvd_curves",
           "cvd_force_bounds", "cvd_paper_curves", "cvd_project"]

#: m/s, default validity range of the Table 3 fit: Sohn et al. 2004 Sect. 4.5 evaluates the
#: polynomials for "relative velocity ... within ±1.4 m/s"; beyond it the curves are extended
#: linearly.
CVD_V_FIT_LOW = -1.4
CVD_V_FIT_HIGH = 1.4
V_PIECE_EXT = 0.25  # m/s, Table 3 piece boundary in extension
V_PIECE_COMP = -0.1  # m/s, Table 3 piece boundary in compression


@dataclass(frozen=True)
class CVDParams:
    """Validity range of the Table 3 polynomials of Sohn et al. 2004 (outside it: linear extension).

    Attributes
    ----------
    v_fit_low : float
        Lowest stroke rate where the fit is used, m/s, in ``[-10, -0.1]``.
    v_fit_high : float
        Highest stroke rate where the fit is used, m/s, in ``[0.25, 10]``.
    """

    v_fit_low: float = CVD_V_FIT_LOW  # m/s
    v_fit_high: float = CVD_V_FIT_HIGH  # m/s

    def __post_init__(self) -> None:
        # The ranges must contain Table 3's inner piece boundaries (−0.1 and 0.25 m/s).
        check_range("CVDParams.v_fit_low", self.v_fit_low, -10.0, V_PIECE_COMP)
        check_range("CVDParams.v_fit_high", self.v_fit_high, V_PIECE_EXT, 10.0)

    def curves(self, v_rel: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Hard and soft curve at stroke rate ``v_rel`` (m/s) as forces on the sprung side, N
        (:func:`cvd_curves` with this fit range)."""
        return cvd_curves(v_rel, self)


# Table 3 of Sohn et al. 2004, literally, in the paper's sign (force positive in extension): for
# each piece of x = Δl̇ (m/s), the coefficients of x⁰, x¹, x², x³ of the hard (0 A) and soft (1.6 A)
# curves. ``x = 0`` belongs to the compression piece (force 0); the table's strict inequalities
# leave it open.
TABLE3 = np.array([
    # x < -0.1 (compression, outer)
    [[-190.0, 410.0, 0.0, 0.0], [-16.0, 370.0, 0.0, 0.0]],
    # -0.1 <= x <= 0 (compression, inner)
    [[0.0, 6700.0, 78000.0, 340000.0], [0.0, 530.0, 0.0, 0.0]],
    # 0 < x <= 0.25 (extension, inner)
    [[0.0, 8500.0, -36500.0, 66450.0], [37.0, 1504.0, -7284.0, 17164.0]],
    # x > 0.25 (extension, outer)
    [[440.0, 1650.0, 420.0, 0.0], [95.0, 405.0, 402.0, 0.0]],
])
# Their derivatives: coefficients of x⁰, x¹, x² (exact in floats).
TABLE3_SLOPE = TABLE3[..., 1:] * np.array([1.0, 2.0, 3.0])


def _horner(coef: FloatArray, x: FloatArray) -> FloatArray:
    """``Σ_k coef[..., k] x^k`` by Horner's rule."""
    value = coef[..., -1]
    for k in range(coef.shape[-1] - 2, -1, -1):
        value = value * x + coef[..., k]
    return value


def _table3(x: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Table 3 at ``x = Δl̇`` (m/s), paper sign: the hard and soft forces (N) and their slopes,
    each of shape ``x.shape + (2,)`` (``[..., 0]`` hard, ``[..., 1]`` soft). Only the piece that
    contains each ``x`` is evaluated."""
    piece = (x >= V_PIECE_COMP).astype(np.intp) + (x > 0) + (x > V_PIECE_EXT)
    xe = x[..., None]
    return _horner(TABLE3[piece], xe), _horner(TABLE3_SLOPE[piece], xe)


def cvd_paper_curves(
    dl_dot: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """The two damping-force curves of Sohn et al. 2004 Table 3 in the **paper's** sign convention.

    Sohn et al. 2004 plots and tabulates the damper force positive in extension (``Δl̇ > 0``, first
    quadrant of its Fig. 5) and negative in compression: the force *resisting* the stroke
    (tension positive, ``f_s = c_p Δl̇`` in Sect. 3). Table 3's "maximum" curve (0 A, hardest) and
    "minimum" curve (1.6 A, softest) are ordered by *magnitude*: in compression the "maximum" one
    is the algebraically lower. Within ``[v_fit_low, v_fit_high]`` the piecewise polynomials are
    used as printed; beyond, each curve continues along its tangent at the range end (a linear
    high-speed damper characteristic; the quadratic term of the outer piece is not extrapolated).

    Parameters
    ----------
    dl_dot : array_like
        Strut stroke rate ``Δl̇``, m/s, positive in extension (the module's ``v_rel``).
    params : CVDParams or None
        Fit range (default :class:`CVDParams`).

    Returns
    -------
    hard, soft : ndarray
        "Maximum" (hardest) and "minimum" (softest) damping force, N, paper sign.
    """
    curves = _paper_curves(np.asarray(dl_dot, dtype=float), params)
    return curves[..., 0], curves[..., 1]


def _paper_curves(x: FloatArray, params: CVDParams | None) -> FloatArray:
    """:func:`cvd_paper_curves` stacked on a last axis ``[hard, soft]``."""
    p = CVDParams() if params is None else params
    xc = np.clip(x, p.v_fit_low, p.v_fit_high)
    force, slope = _table3(xc)
    return force + slope * (x - xc)[..., None]


def cvd_curves(
    v: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """Hard and soft curve at stroke rate ``v`` as forces on the sprung side (module sign:
    ``f = −F_paper``), N."""
    curves = -_paper_curves(np.asarray(v, dtype=float), params)
    return curves[..., 0], curves[..., 1]


def cvd_force_bounds(
    v_rel: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, FloatArray]:
    """Feasible force interval ``[f_low, f_high]`` of the Sohn et al. 2004 CVD at stroke rate
    ``v_rel``.

    Mapping onto the module convention: ``v_rel = Δl̇`` (both positive in extension) and
    ``f = −F_paper`` (the paper's tension-positive damper force pulls the sprung side down in
    extension). ``f_low``/``f_high`` are the algebraic min/max of the two Table 3 curves, which
    also handles the two places the table does not order them: compression (see
    :func:`cvd_paper_curves`) and ``0 < Δl̇ < 5.4`` mm/s, where the soft fit's constant 37 N
    exceeds the hard fit's ``8500 Δl̇``. Both curves are passive (``f · v_rel <= 0``): every
    Table 3 piece has the sign of ``Δl̇`` on its interval.

    Returns
    -------
    f_low, f_high : ndarray
        Bounds in N, ``f_low <= f_high``; for ``v_rel > 0`` both ``<= 0``, for ``v_rel < 0`` both
        ``>= 0``; both 0 at ``v_rel = 0``.
    """
    return _ordered(*cvd_curves(np.asarray(v_rel, dtype=float), params))


def _ordered(a: FloatArray, b: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Elementwise ``(min, max)`` of two curves."""
    return np.minimum(a, b), np.maximum(a, b)


def cvd_project(
    f_des: ArrayLike, v_rel: ArrayLike, params: CVDParams | None = None
) -> tuple[FloatArray, BoolArray, BoolArray]:
    """Sohn et al. 2004 eq (55) at stroke rate ``v_rel``: a desired force projected onto the CVD's
    feasible interval :func:`cvd_force_bounds`
    (:func:`~suspension_env.action_maps.project_force`). A desired force that would inject power
    lands on the bound nearest zero (usually the soft curve).

    Returns
    -------
    f : ndarray
        Feasible force, N (module sign).
    passivity_violation : ndarray of bool
        ``f_des · v_rel > 0``.
    saturated : ndarray of bool
        Passive ``f_des`` outside ``[f_low, f_high]``.
    """
    f_des, v = np.broadcast_arrays(np.asarray(f_des, dtype=float), np.asarray(v_rel, dtype=float))
    return project_force(f_des, v, *cvd_force_bounds(v, params))


class CVD(SettingDevice):
    """Batched continuously variable damper of Sohn et al. 2004 (Table 3 curves, eq (55)).

    The device state is the valve **hardness** ``h ∈ [0, 1]``: the force at stroke rate ``v`` is
    ``f = f_soft(v) + h (f_hard(v) − f_soft(v))`` — ``h = 1`` the 0 A (hardest) curve, ``h = 0`` the
    1.6 A (softest) one; intermediate currents are interpolated linearly between the two measured
    curves (Sohn et al. 2004 maps force to current through its own look-up, not published). As for
    :class:`~suspension_env.devices.SemiActiveDamper` (the same state machine,
    :class:`~suspension_env.devices.base.SettingDevice`), lag and delay act on the valve setting
    ``h``, and the force follows the current stroke rate, so it always lies on or between the two
    curves.

    One control step: command → target ``h`` at the current ``v_rel`` (a desired force projected
    by eq (55) and converted to ``h`` by :func:`~suspension_env.action_maps.cvd_hardness`; or ``h``
    directly, clipped to [0, 1]) → delay, lag → force. Where the two curves coincide
    (``v_rel = 0``) a force defines no ``h``: the previous target is kept.

    Parameters
    ----------
    params : CVDParams or None
        Fit range of Table 3 (default :class:`CVDParams`).
    num_envs, n_actuators : int
        Batch shape.
    lag_s, delay_s, dt_s : float
        Valve dynamics, see :class:`~suspension_env.devices.base.ActuatorDynamics` (default none,
        as in Sohn et al. 2004 Sect. 4.5).
    h_initial : float
        Hardness before the first step, in [0, 1].
    """

    setting_label: ClassVar[tuple[str, str]] = ("hardness", "")
    force_law: ClassVar[ForceLaw] = "nonlinear"
    _initial_name: ClassVar[str] = "h_initial"
    _command_name: ClassVar[str] = "h_cmd"

    def __init__(
        self,
        params: CVDParams | None = None,
        *,
        num_envs: int = 1,
        n_actuators: int = 1,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
        h_initial: float = 0.0,
    ) -> None:
        if params is not None and not isinstance(params, CVDParams):
            raise ValueError(f"params must be a CVDParams or None, got {type(params).__name__}")
        self.params = CVDParams() if params is None else params
        shape = batch_shape(num_envs, n_actuators)
        check_range("h_initial", h_initial, 0.0, 1.0)
        super().__init__(0.0, 1.0, float(h_initial), shape, lag_s, delay_s, dt_s)
        self.h_initial = self.initial  # the hardness of a default reset

    def _range_text(self) -> str:
        return "[0.0, 1.0]"

    #: Hardness applied in the last step (a copy).
    hardness = SettingDevice.setting

    def reset(self, h_initial: ArrayLike | None = None, mask: ArrayLike | None = None) -> None:
        """Steady state at ``h_initial`` (default: the constructor's) for the rows in ``mask``."""
        super().reset(h_initial, mask)

    def _target_for_force(self, f_des: FloatArray, v: FloatArray
                          ) -> tuple[FloatArray, tuple[FloatArray, FloatArray], BoolArray,
                                     BoolArray]:
        """Eq (55): the projection onto the Table 3 curves, then the hardness that produces it
        (the previous target where the curves meet)."""
        curves = cvd_curves(v, self.params)
        hard, soft = curves
        f_proj, violation, saturated = project_force(f_des, v, *_ordered(hard, soft))
        h = cvd_hardness(f_proj, hard, soft, self._target)
        return np.clip(h, 0.0, 1.0), curves, violation, saturated

    def step_hardness(self, h_cmd: ArrayLike, v_rel: ArrayLike) -> ActuatorOutput:
        """Apply a hardness command ``h_cmd`` (0 softest … 1 hardest), clipped to [0, 1].

        Every hardness is passive, so ``passivity_violation`` is all ``False``; ``saturated`` marks
        commands outside [0, 1].
        """
        return self.step_setting(h_cmd, v_rel)

    def _command_violation(self, command: FloatArray, v: FloatArray) -> BoolArray:
        return np.zeros(self.shape, bool)

    def _at_rate(self, v: FloatArray) -> tuple[FloatArray, FloatArray]:
        return cvd_curves(v, self.params)

    def _force(self, at_rate: tuple[FloatArray, FloatArray], setting: FloatArray) -> FloatArray:
        """Force (N) between the curves ``(hard, soft)`` at hardness ``setting``."""
        hard, soft = at_rate
        # Written as a convex combination so the result stays inside [f_low, f_high] in floats.
        force = (1.0 - setting) * soft + setting * hard
        return np.clip(force, *_ordered(hard, soft))

    def damping_slope_range(self) -> tuple[float, float]:
        """Least and greatest ``−∂f/∂v_rel`` (N·s/m) of any hardness at any stroke rate: the
        slopes of the Table 3 curves (``f`` interpolates them, so its slope lies between
        theirs) over the fit range, beyond which they continue along their end tangents."""
        edges = (V_PIECE_COMP, 0.0, np.nextafter(0.0, 1.0), V_PIECE_EXT,
                 np.nextafter(V_PIECE_EXT, 1.0))
        v = np.r_[np.linspace(self.params.v_fit_low, self.params.v_fit_high, 4001), edges]
        slopes = _table3(v)[1]  # paper sign: ∂F/∂Δl̇ = −∂f/∂v_rel
        return float(slopes.min()), float(slopes.max())
