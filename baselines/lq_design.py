"""LQR and LQ static-output-feedback (SOF) designs of Jeong, Sohn, Chang & Yim (2022).

Pure design functions, no environment: Bryson weights (eq 6, Table 2), the LQ objectives of the
quarter car (eq 5) and the full car (eqs 18, 20, 21), the LQRs LQRq (eq 7), LQRf1–f3 (eq 19) and
LQRfq (eq 37), and the LQ SOF designs found by CMA-ES (Hansen et al. 2003, the paper's [49]):
LQSOFq1–q3 (eqs 22–29), LQSOFfq4 (eqs 38–44), LQSOFfq5 / fr5 (eqs 45–47) and LQSOFfq6 / fr6
(eqs 48–53). :func:`baselines.reproduce.table3_comparison` puts the published Table 3 gains next
to ours.

Sign conventions (the paper's):

- LQR: ``u = −K x`` (eqs 7, 19, 37); Table 3's ``K_q`` is such a ``K``.
- SOF: ``u = K_SOF y`` (eq 22) with ``y = C_s x + D_s u``; the equivalent state feedback is
  ``u = V x`` with ``V = (I − K_SOF D_s)⁻¹ K_SOF C_s`` (eqs 27–28).
- Every :class:`Design` also carries ``F`` with ``u = F x`` (``F = −K`` for an LQR, ``F = V``
  for a SOF) so that closed loops ``A + B F`` and costs are computed one way for all of them.

Forces in N, positive extending the suspension (pushing body and wheel apart); states in the
plants' units (m, rad, m/s, rad/s) and orders (``suspension_env.plants.quarter_car.STATES``,
``suspension_env.plants.full_car.STATES``).

The cost of a state feedback ``u = F x`` is eq (29): ``J = ½ trace(P)`` with ``P`` the solution
of the Lyapunov equation ``(A + B F)ᵀ P + P (A + B F) + Q + Fᵀ Nᵀ + N F + Fᵀ R F = 0``, i.e.
half the expected LQ cost of eq (5) over initial states with identity covariance. It is finite
only for a stable closed loop.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import cma
import control
import numpy as np
import scipy.linalg

from suspension_env.plants import full_car, quarter_car
from suspension_env.plants.full_car import FullCarParams
from suspension_env.plants.quarter_car import QuarterCarParams
from suspension_env.validation import check_choice, check_positive, resolve_params

Array = np.ndarray

QUARTER_SOF = ("LQSOFq1", "LQSOFq2", "LQSOFq3")
#: The full-car SOF designs optimised here, and the objective each minimises (eq 20 or 21).
FULL_SOF_OBJECTIVE = {"LQSOFfq5": "fq", "LQSOFfr5": "fr", "LQSOFfq6": "fq", "LQSOFfr6": "fr"}
#: LQRf1–f3 and their objectives: eq (18), eq (20), eq (21).
FULL_LQR_OBJECTIVE = {"LQRf1": "f1", "LQRf2": "fq", "LQRf3": "fr"}
OBJECTIVES = ("f1", "fq", "fr")


# ------------------------------------------------------------------------- Bryson weights
@dataclass(frozen=True)
class BrysonLimits:
    """Maximum allowable values η_1 … η_10 of Table 2, in SI units (degrees converted to rad).

    Table 2 prints η_5 … η_10 in degrees; the plant states are in radians, so they are converted
    here (assumption: the paper's full-car states are in radians, as its small-angle
    linearisation of eq 12 requires). η_3 bounds ``z_u`` as eq (5) weights ``z_u²``.
    """

    acc: float = 1.0  # η_1, sprung-mass vertical acceleration (m/s²)
    stroke: float = 0.2  # η_2, suspension stroke z_s − z_u (m)
    z_u: float = 0.2  # η_3, unsprung displacement z_u (m) (the tyre deflection when z_r = 0)
    force: float = 3000.0  # η_4, actuator force u (N)
    roll_acc: float = math.radians(10.0)  # η_5, roll acceleration φ̈ (rad/s²), 10 deg/s²
    pitch_acc: float = math.radians(10.0)  # η_6, pitch acceleration θ̈ (rad/s²), 10 deg/s²
    roll: float = math.radians(3.0)  # η_7, roll angle φ (rad), 3 deg
    roll_rate: float = math.radians(10.0)  # η_8, roll rate φ̇ (rad/s), 10 deg/s
    pitch: float = math.radians(3.0)  # η_9, pitch angle θ (rad), 3 deg
    pitch_rate: float = math.radians(10.0)  # η_10, pitch rate θ̇ (rad/s), 10 deg/s

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            check_positive(f.name, getattr(self, f.name))


def bryson_weights(limits: BrysonLimits | None = None) -> dict[str, float]:
    """Bryson's rule, eq (6): ``ρ_i = 1 / η_i²`` for each limit of Table 2 (keys ``rho1`` …).

    Units are the inverse squares of :class:`BrysonLimits`' (e.g. ``rho1`` in (m/s²)⁻²).
    """
    lim = resolve_params(limits, BrysonLimits)
    return {f"rho{i}": 1.0 / getattr(lim, f.name) ** 2
            for i, f in enumerate(dataclasses.fields(lim), start=1)}


@dataclass(frozen=True)
class LQWeights:
    """The block weight ``[[Q, N], [Nᵀ, R]]`` of ``∫ [x; u]ᵀ [[Q, N], [Nᵀ, R]] [x; u] dt``."""

    Q: Array
    N: Array
    R: Array


def _weights_from_outputs(rows: list[tuple[Array, Array, float]], rho_u: float,
                          n_inputs: int) -> LQWeights:
    """``Σ ρ_j (c_j x + d_j u)² + ρ_u |u|²`` as ``Q, N, R``; rows are ``(c_j, d_j, ρ_j)``."""
    Cz = np.vstack([r[0] for r in rows])
    Dz = np.vstack([np.reshape(r[1], (1, n_inputs)) for r in rows])
    W = np.diag([r[2] for r in rows])
    Q, R = Cz.T @ W @ Cz, Dz.T @ W @ Dz + rho_u * np.eye(n_inputs)
    # Symmetric by construction; averaging with the transpose removes the rounding asymmetry.
    return LQWeights(Q=(Q + Q.T) / 2, N=Cz.T @ W @ Dz, R=(R + R.T) / 2)


def quarter_car_weights(params: QuarterCarParams | None = None,
                        limits: BrysonLimits | None = None) -> LQWeights:
    """``Q_q, N_q, R_q`` of eq (5): ``ρ1 z̈_s² + ρ2 (z_s − z_u)² + ρ3 z_u² + ρ4 u²``.

    ``z̈_s = A_q,3 x + B_2q,3 u`` (the third rows, as eq 23) has a feed-through from ``u``,
    hence the cross weight ``N_q`` and the extra ``ρ1 / m_q²`` in ``R_q``.
    """
    m = quarter_car.state_matrices(params)
    rho = bryson_weights(limits)
    out = quarter_car.OUTPUTS
    row = {name: (m["C"][out.index(name)], m["D_u"][out.index(name)]) for name in out}
    return _weights_from_outputs(
        [(*row["acc"], rho["rho1"]), (*row["stroke"], rho["rho2"]), (*row["z_u"], rho["rho3"])],
        rho["rho4"], 1)


def full_car_weights(objective: str, params: FullCarParams | None = None,
                     limits: BrysonLimits | None = None) -> LQWeights:
    """``Q, N, R`` of the full-car objectives, with 4 actuators each weighted ``ρ4``.

    ``objective``:

    - ``"f1"``, eq (18): ``ρ1 z̈_c² + ρ2 Σ (z_si − z_ui)² + ρ3 Σ z_ui² + ρ4 Σ u_i² + ρ5 φ̈²
      + ρ6 θ̈² + ρ7 φ² + ρ8 φ̇² + ρ9 θ² + ρ10 θ̇²`` (the printed eq 18 repeats ``ρ9 θ̇²``; read
      as ``ρ9 θ²``, the pitch angle, as in eq 21 and Table 2's η_9 = 3 deg);
    - ``"fq"``, eq (20): ``ρ1 Σ z̈_si² + ρ2 Σ (z_si − z_ui)² + ρ3 Σ z_ui² + ρ4 Σ u_i²`` — the
      body accelerations above the four wheels, i.e. eq (5) summed over the corners;
    - ``"fr"``, eq (21): ``ρ1 z̈_c² + ρ2 Σ (z_si − z_ui)² + ρ3 Σ z_ui² + ρ4 Σ u_i² + ρ7 φ²
      + ρ9 θ²``.
    """
    check_choice("objective", objective, OBJECTIVES)
    m = full_car.state_matrices(params)
    rho = bryson_weights(limits)
    out = full_car.OUTPUTS
    row = {name: (m["C"][out.index(name)], m["D_u"][out.index(name)]) for name in out}
    e, zero = np.eye(len(full_car.STATES)), np.zeros(4)
    corners = full_car.CORNERS
    rows = [(*row[f"stroke_{c}"], rho["rho2"]) for c in corners]
    rows += [(e[full_car.STATES.index(f"z_u_{c}")], zero, rho["rho3"]) for c in corners]
    if objective == "fq":
        rows += [(*row[f"acc_{c}"], rho["rho1"]) for c in corners]
    else:
        rows += [(*row["acc"], rho["rho1"]), (*row["roll"], rho["rho7"]),
                 (*row["pitch"], rho["rho9"])]
    if objective == "f1":
        rows += [(*row["roll_acc"], rho["rho5"]), (*row["pitch_acc"], rho["rho6"]),
                 (*row["roll_rate"], rho["rho8"]), (*row["pitch_rate"], rho["rho10"])]
    return _weights_from_outputs(rows, rho["rho4"], 4)


# ----------------------------------------------------------------------------- LQ cost
def lq_cost(A: Array, B: Array, F: Array, w: LQWeights) -> float:
    """Eq (29)/(47)/(53): ``½ trace(P)`` of the closed loop ``u = F x``; ``inf`` if unstable.

    ``P`` solves ``(A + B F)ᵀ P + P (A + B F) + Q + Fᵀ Nᵀ + N F + Fᵀ R F = 0`` (solved with
    :func:`scipy.linalg.solve_continuous_lyapunov`).
    """
    Acl = A + B @ F
    if not np.all(np.isfinite(Acl)) or np.max(np.linalg.eigvals(Acl).real) >= 0.0:
        return math.inf
    Qcl = w.Q + F.T @ w.N.T + w.N @ F + F.T @ w.R @ F
    P = scipy.linalg.solve_continuous_lyapunov(Acl.T, -Qcl)
    return 0.5 * float(np.trace(P))


def closed_loop_poles(A: Array, B: Array, F: Array) -> Array:
    """Eigenvalues of ``A + B F`` (1/s)."""
    return np.linalg.eigvals(A + B @ F)


@dataclass(frozen=True)
class Design:
    """One designed controller.

    Attributes
    ----------
    name : the paper's name (``"LQRq"``, ``"LQSOFq3"``, …).
    plant : ``"quarter_car"`` or ``"full_car"``.
    F : state feedback ``u = F x`` (N per state unit), (1, 4) or (4, 14).
    gain : the gain as Table 3 prints it: ``K`` (``u = −K x``) for an LQR, ``K_SOF``
        (``u = K_SOF y``) for a SOF design.
    outputs : names of the plant outputs ``y`` the SOF gain multiplies (empty for an LQR).
    free : the free parameters (q1, q2; h1 … h5; …) — for an LQR the gain itself.
    cost : eq (29) cost of ``F`` with the design's objective.
    objective : ``"q"`` (eq 5), ``"f1"``, ``"fq"`` or ``"fr"``.
    evaluations : cost evaluations of the optimiser (0 for closed-form designs).
    """

    name: str
    plant: str
    F: Array
    gain: Array
    outputs: tuple[str, ...]
    free: Array
    cost: float
    objective: str
    evaluations: int = 0

    def __post_init__(self) -> None:
        for name in ("F", "gain", "free"):  # designs are cached and shared: read-only arrays
            value = np.array(getattr(self, name), dtype=float)
            value.flags.writeable = False
            object.__setattr__(self, name, value)

    def poles(self, params: QuarterCarParams | FullCarParams | None = None) -> Array:
        """Closed-loop eigenvalues (1/s) on the plant (default parameters: Table 1)."""
        A, B = _plant_matrices(self.plant, params)
        return closed_loop_poles(A, B, self.F)


def _plant_matrices(plant: str, params: QuarterCarParams | FullCarParams | None
                    ) -> tuple[Array, Array]:
    module = quarter_car if plant == "quarter_car" else full_car
    m = module.state_matrices(params)
    return m["A"], m["B"]


# ----------------------------------------------------------------------------------- LQR
def lqr_quarter(params: QuarterCarParams | None = None,
                limits: BrysonLimits | None = None) -> Design:
    """LQRq, eq (7): ``K_q`` minimising eq (5), from :func:`control.lqr` with ``N_q``."""
    p = resolve_params(params, QuarterCarParams)
    m = quarter_car.state_matrices(p)
    w = quarter_car_weights(p, limits)
    K, _, _ = control.lqr(m["A"], m["B"], w.Q, w.R, w.N)
    K = np.asarray(K)
    return Design("LQRq", "quarter_car", -K, K, (), K.ravel(), lq_cost(m["A"], m["B"], -K, w), "q")


def lqr_full(name: str, params: FullCarParams | None = None,
             limits: BrysonLimits | None = None) -> Design:
    """LQRf1, LQRf2 or LQRf3, eq (19): the 4 × 14 ``K_f`` minimising eq (18), (20) or (21)."""
    check_choice("name", name, tuple(FULL_LQR_OBJECTIVE))
    p = resolve_params(params, FullCarParams)
    m = full_car.state_matrices(p)
    objective = FULL_LQR_OBJECTIVE[name]
    w = full_car_weights(objective, p, limits)
    K, _, _ = control.lqr(m["A"], m["B"], w.Q, w.R, w.N)
    K = np.asarray(K)
    return Design(name, "full_car", -K, K, (), K.ravel(), lq_cost(m["A"], m["B"], -K, w),
                  objective)


def quarter_car_of(params: FullCarParams | None = None) -> QuarterCarParams:
    """The quarter car of a full car as Table 1 builds it: ``m_q = m_s / 4`` and the front-left
    corner's ``m_u``, ``k_s``, ``b_s``, ``k_t`` (Table 1's quarter car uses the front spring)."""
    p = resolve_params(params, FullCarParams)
    return QuarterCarParams(m_q=p.m_s / 4.0, m_u=p.m_u1, k_s=p.k_s1, b_s=p.b_s1, k_t=p.k_t1)


def per_corner_state_feedback(F_q: Array, params: FullCarParams | None = None) -> Array:
    """Eq (37)/(44): a quarter-car ``u_i = F_q x_qi`` applied at every corner of the full car.

    ``x_qi = [z_si, z_ui, ż_si, ż_ui]`` (eq 32) with ``z_s = Gᵀ p`` (eq 14), so the full-car
    gain is ``F_q1 Gᵀ C_1 + F_q2 C_3 + F_q3 Gᵀ C_2 + F_q4 C_4`` with ``C_1 … C_4`` of eq (36).
    Returns (4, 14); with ``F_q = −K_q`` it is ``−H`` of eq (37).
    """
    f = np.asarray(F_q, dtype=float).reshape(4)
    Gt = full_car.corner_geometry(params)
    n = len(full_car.STATES)
    C1, C2 = np.eye(n)[0:3], np.eye(n)[7:10]  # p and ṗ, eq (36)
    C3, C4 = np.eye(n)[3:7], np.eye(n)[10:14]  # z_u and ż_u
    return f[0] * Gt @ C1 + f[1] * C3 + f[2] * Gt @ C2 + f[3] * C4


def lqr_per_corner(params: FullCarParams | None = None,
                   limits: BrysonLimits | None = None) -> Design:
    """LQRfq, eq (37): LQRq designed on :func:`quarter_car_of` and applied at each corner.

    Its cost is reported with the full-car objective eq (20), which sums eq (5) over corners.
    """
    p = resolve_params(params, FullCarParams)
    kq = lqr_quarter(quarter_car_of(p), limits)
    F = per_corner_state_feedback(kq.F, p)
    A, B = _plant_matrices("full_car", p)
    return Design("LQRfq", "full_car", F, -F, (), kq.gain.ravel(),
                  lq_cost(A, B, F, full_car_weights("fq", p, limits)), "fq")


# ------------------------------------------------------------------- SOF structures
#: Outputs of the quarter-car SOF designs, eqs (23)–(25): ``acc`` = z̈_s (m/s²), ``stroke`` =
#: z_s − z_u (m), ``stroke_rate`` = ż_s − ż_u (m/s).
QUARTER_SOF_OUTPUTS = {
    "LQSOFq1": ("acc", "stroke"),
    "LQSOFq2": ("acc", "stroke_rate"),
    "LQSOFq3": ("stroke", "stroke_rate"),
}


def quarter_sof_output(name: str, params: QuarterCarParams | None = None
                       ) -> tuple[Array, Array]:
    """``(C_s, D_s)`` of eq (23), (24) or (25): ``y = C_s x + D_s u`` (2 × 4, 2 × 1)."""
    check_choice("name", name, QUARTER_SOF)
    m = quarter_car.state_matrices(params)
    idx = [quarter_car.OUTPUTS.index(o) for o in QUARTER_SOF_OUTPUTS[name]]
    return m["C"][idx], m["D_u"][idx]


def sof_state_feedback(K_sof: Array, C_s: Array, D_s: Array) -> Array:
    """Eq (27)–(28): ``V = (I − K D_s)⁻¹ K C_s`` of ``u = K (C_s x + D_s u)``.

    Raises ``ValueError`` when ``I − K D_s`` is singular (the algebraic loop has no solution).
    """
    K = np.atleast_2d(np.asarray(K_sof, dtype=float))
    M = np.eye(K.shape[0]) - K @ D_s
    if abs(np.linalg.det(M)) < 1e-12:
        raise ValueError("I − K_SOF D_s is singular: the algebraic loop u = K_SOF y has no "
                         "solution")
    return np.linalg.solve(M, K @ C_s)


def full_sof_output(structure: int, params: FullCarParams | None = None) -> Array:
    """``C_f4`` of eq (38) (``structure=4``: strokes then stroke rates, 8 × 14) or ``C_f6`` of
    eq (49) (``structure=6``: roll rate, pitch rate, strokes, stroke rates, 10 × 14)."""
    check_choice("structure", structure, (4, 6))
    C_f4 = np.vstack([full_car.stroke_matrix(params), full_car.stroke_rate_matrix(params)])
    if structure == 4:
        return C_f4
    e = np.eye(len(full_car.STATES))
    return np.vstack([e[full_car.STATES.index("phi_dot")], e[full_car.STATES.index("theta_dot")],
                      C_f4])


FULL_SOF4_OUTPUTS = (*(f"stroke_{c}" for c in full_car.CORNERS),
                     *(f"stroke_rate_{c}" for c in full_car.CORNERS))
FULL_SOF6_OUTPUTS = ("roll_rate", "pitch_rate", *FULL_SOF4_OUTPUTS)


def sof5_gain(q: Array) -> Array:
    """``K_SOF5 = [q1 I₄, q2 I₄]`` of eq (45) (and ``K_SOF4`` of eq 41), 4 × 8.

    ``q1`` in N/m (stroke), ``q2`` in N·s/m (stroke rate).
    """
    q1, q2 = np.asarray(q, dtype=float).reshape(2)
    return np.hstack([q1 * np.eye(4), q2 * np.eye(4)])


def sof6_gain(h: Array) -> Array:
    """``K_SOF6`` of eq (52), 4 × 10, from ``h = [h1 … h5]``.

    Columns: roll rate ``[−h1, h1, −h1, h1]``, pitch rate ``[h2, h2, h3, h3]`` (N·s/rad), then
    ``h4 I₄`` on the strokes (N/m) and ``h5 I₄`` on the stroke rates (N·s/m).
    """
    h1, h2, h3, h4, h5 = np.asarray(h, dtype=float).reshape(5)
    rates = np.array([[-h1, h2], [h1, h2], [-h1, h3], [h1, h3]])
    return np.hstack([rates, h4 * np.eye(4), h5 * np.eye(4)])


# --------------------------------------------------------------------------- CMA-ES
@dataclass(frozen=True)
class CMAResult:
    """Best point (in physical units), its cost and the number of cost evaluations."""

    x: Array
    cost: float
    evaluations: int


def cma_minimize(cost: Callable[[Array], float], scale: Array, *, seed: int = 1,
                 sigma0: float = 0.5, x0: Array | None = None, max_evaluations: int = 20_000,
                 tolfun: float = 1e-10, tolx: float = 1e-9) -> CMAResult:
    """Minimise ``cost(x)`` with CMA-ES (the ``cma`` package), seeded and deterministic.

    The search runs on ``x / scale`` (the gains relative to the passive hardware's natural
    scales), starting from ``x0`` (default 0, the passive suspension, which is stable) with step
    ``sigma0`` in those units, without bounds as in the paper (Sect. II.C). Points whose closed
    loop is unstable (``cost`` not finite) are rejected and resampled. The normal samples come
    from a private ``numpy.random.Generator(PCG64(seed))``, so the global NumPy state is neither
    used nor changed.
    """
    scale = np.asarray(scale, dtype=float)
    start = np.zeros_like(scale) if x0 is None else np.asarray(x0, dtype=float) / scale
    if not np.isfinite(cost(start * scale)):
        raise ValueError("the CMA-ES start point must give a stable closed loop")
    rng = np.random.Generator(np.random.PCG64(seed))
    opts = {"seed": math.nan, "randn": lambda *shape: rng.standard_normal(shape),
            "verbose": -9, "maxfevals": max_evaluations, "tolfun": tolfun, "tolx": tolx,
            "tolflatfitness": 10}

    def scaled(z: Array) -> float:
        value = cost(np.asarray(z) * scale)
        return value if np.isfinite(value) else math.nan  # nan: cma resamples the point

    es = cma.CMAEvolutionStrategy(start, sigma0, opts)
    while not es.stop():
        X, fit = es.ask_and_eval(scaled)
        es.tell(X, fit)
    best = np.asarray(es.result.xbest) * scale
    return CMAResult(best, float(cost(best)), int(es.result.evaluations))


# ------------------------------------------------------------------- SOF designs
def _quarter_sof_scale(name: str, p: QuarterCarParams) -> Array:
    # Natural scales (assumption): the passive hardware, N per unit of each output — m_q for the
    # acceleration (N/(m/s²)), k_s for the stroke (N/m), b_s for the stroke rate (N·s/m).
    # With b_s = 0 the rate scale falls back to √(k_s m_q) (N·s/m, damping ratio 0.5).
    rate = p.b_s if p.b_s > 0 else math.sqrt(p.k_s * p.m_q)
    unit = {"acc": p.m_q, "stroke": p.k_s, "stroke_rate": rate}
    return np.array([unit[o] for o in QUARTER_SOF_OUTPUTS[name]])


def quarter_sof_cost(name: str, K_sof: Array, params: QuarterCarParams | None = None,
                     limits: BrysonLimits | None = None) -> float:
    """Eq (29) for a quarter-car SOF gain ``K_sof`` (1 × 2) of design ``name``; ``inf`` when the
    loop is unstable or the algebraic loop singular."""
    p = resolve_params(params, QuarterCarParams)
    C_s, D_s = quarter_sof_output(name, p)
    try:
        V = sof_state_feedback(K_sof, C_s, D_s)
    except ValueError:
        return math.inf
    A, B = _plant_matrices("quarter_car", p)
    return lq_cost(A, B, V, quarter_car_weights(p, limits))


def design_quarter_sof(name: str, params: QuarterCarParams | None = None,
                       limits: BrysonLimits | None = None, seed: int = 1) -> Design:
    """LQSOFq1, q2 or q3: ``K_SOF`` minimising eq (29) by CMA-ES (deterministic for ``seed``).

    Cached on the resolved arguments: ``params=None`` and ``QuarterCarParams()``, positional or
    keyword, return the same :class:`Design`.
    """
    check_choice("name", name, QUARTER_SOF)
    return _design_quarter_sof(name, resolve_params(params, QuarterCarParams),
                               resolve_params(limits, BrysonLimits), seed)


@functools.lru_cache(maxsize=64)
def _design_quarter_sof(name: str, p: QuarterCarParams, limits: BrysonLimits, seed: int
                        ) -> Design:
    res = cma_minimize(lambda k: quarter_sof_cost(name, k, p, limits),
                       _quarter_sof_scale(name, p), seed=seed)
    C_s, D_s = quarter_sof_output(name, p)
    K = res.x.reshape(1, 2)
    return Design(name, "quarter_car", sof_state_feedback(K, C_s, D_s), K,
                  QUARTER_SOF_OUTPUTS[name], res.x, res.cost, "q", res.evaluations)


def corner_sof_state_feedback(name: str, params: FullCarParams | None = None,
                              limits: BrysonLimits | None = None, seed: int = 1) -> Array:
    """LQSOFq1 or q2 applied at every corner of the full car, as Jeong et al. 2022's Tables 4–5 run
    them (Sect. IV): ``u_i = K_SOF [z̈_si, s_i or ṡ_i]`` with the quarter-car ``K_SOF`` designed
    on :func:`quarter_car_of`, each corner reading its own body acceleration. The corner
    accelerations feel every force (``D_u`` of the full car), so the loop of eq (27) is closed
    over the four corners at once: ``V = (I − K D)⁻¹ K C`` (4, 14), ``u = V x``.
    """
    check_choice("name", name, ("LQSOFq1", "LQSOFq2"))
    p = resolve_params(params, FullCarParams)
    K = design_quarter_sof(name, quarter_car_of(p), limits, seed).gain.reshape(1, 2)
    second = QUARTER_SOF_OUTPUTS[name][1]  # "stroke" or "stroke_rate"
    rows = [full_car.OUTPUTS.index(f"{o}_{c}") for c in full_car.CORNERS
            for o in ("acc", second)]
    m = full_car.state_matrices(p)
    if np.any(m["D_r"][rows]):
        raise AssertionError("corner outputs must not feel the road directly")
    return sof_state_feedback(np.kron(np.eye(4), K), m["C"][rows], m["D_u"][rows])


def full_sof_state_feedback(name: str, free: Array, params: FullCarParams | None = None
                            ) -> Array:
    """``K_f = K_SOF C_f`` (eqs 43, 46, 50) of a full-car SOF design from its free parameters:
    ``[q1, q2]`` for LQSOFfq4/fq5/fr5, ``[h1 … h5]`` for LQSOFfq6/fr6."""
    check_choice("name", name, ("LQSOFfq4", *FULL_SOF_OBJECTIVE))
    if name.endswith("6"):
        return sof6_gain(free) @ full_sof_output(6, params)
    return sof5_gain(free) @ full_sof_output(4, params)


def full_sof_cost(name: str, free: Array, params: FullCarParams | None = None,
                  limits: BrysonLimits | None = None) -> float:
    """Eq (47) / (53) (``½ trace P_f``) of a full-car SOF design, with its objective: eq (20) for
    the ``fq`` designs, eq (21) for the ``fr`` ones (LQSOFfq4 is scored with eq 20)."""
    p = resolve_params(params, FullCarParams)
    A, B = _plant_matrices("full_car", p)
    objective = FULL_SOF_OBJECTIVE.get(name, "fq")
    return lq_cost(A, B, full_sof_state_feedback(name, free, p),
                   full_car_weights(objective, p, limits))


def _full_sof_scale(name: str, p: FullCarParams) -> Array:
    # Natural scales (assumption), as for the quarter car: the front corner's k_s1 (N/m) and
    # b_s1 (N·s/m); for the roll / pitch-rate gains (N·s/rad) the moment arm times b_s1.
    k = p.k_s1
    b = p.b_s1 if p.b_s1 > 0 else math.sqrt(p.k_s1 * p.m_s / 4.0)  # as the quarter car
    if name.endswith("6"):
        return np.array([b * p.t_f, b * p.l_f, b * p.l_r, k, b])
    return np.array([k, b])


def design_full_sof(name: str, params: FullCarParams | None = None,
                    limits: BrysonLimits | None = None, seed: int = 1) -> Design:
    """LQSOFfq4 (from LQSOFq3, eqs 40–44), or LQSOFfq5 / fr5 / fq6 / fr6 by CMA-ES on eq (47) /
    (53) with objective eq (20) (``fq``) or eq (21) (``fr``). Cached on the resolved arguments,
    as :func:`design_quarter_sof`."""
    check_choice("name", name, ("LQSOFfq4", *FULL_SOF_OBJECTIVE))
    return _design_full_sof(name, resolve_params(params, FullCarParams),
                            resolve_params(limits, BrysonLimits), seed)


@functools.lru_cache(maxsize=64)
def _design_full_sof(name: str, p: FullCarParams, limits: BrysonLimits, seed: int) -> Design:
    if name == "LQSOFfq4":
        q3 = design_quarter_sof("LQSOFq3", quarter_car_of(p), limits, seed)
        free, evaluations = q3.free, 0
    else:
        res = cma_minimize(lambda z: full_sof_cost(name, z, p, limits), _full_sof_scale(name, p),
                           seed=seed)
        free, evaluations = res.x, res.evaluations
    gain = sof6_gain(free) if name.endswith("6") else sof5_gain(free)
    outputs = FULL_SOF6_OUTPUTS if name.endswith("6") else FULL_SOF4_OUTPUTS
    return Design(name, "full_car", full_sof_state_feedback(name, free, p), gain, outputs,
                  np.asarray(free), full_sof_cost(name, free, p, limits),
                  FULL_SOF_OBJECTIVE.get(name, "fq"), evaluations)


# ---------------------------------------------------------------------- Table 3
#: Jeong et al. 2022 Table 3, as published (N per state/output unit; Table 3 prints no units). K_q
#: is an LQR gain (u = −K_q x, x of eq 3); the others are SOF gains (u = K_SOF y). K_SOF5 is
#: [q1 I, q2 I]; K_SOF6 as eq (52) with h1 = 633.2, h2 = 1121.5, h3 = −1229.3. Its stroke and
#: stroke-rate entries print as "21112.01" and "2075.01" (the "1" being the I of h4 I₄, h5 I₄)
#: in the extracted text; we read h4 = 21112.0 N/m, h5 = 2075.0 N·s/m, but the digits are
#: uncertain (the OCR of that cell is garbled).
TABLE3_PUBLISHED = {
    "LQRq": np.array([-28929.0, 31605.0, -1533.4, 3019.5]),
    "LQSOFq1": np.array([-380.9, -234.0]),
    "LQSOFq2": np.array([-353.2, 2273.2]),
    "LQSOFq3": np.array([31336.0, 2991.7]),
    "LQSOFfq5": np.array([32007.0, 3037.0]),
    "LQSOFfq6": np.array([633.2, 1121.5, -1229.3, 21112.0, 2075.0]),
}


def table3_published() -> dict[str, Array]:
    """Jeong et al. 2022 Table 3 (PUBLISHED values, not ours), as the free parameters of each
    design:
    ``K_q`` (4), ``K_SOF1`` … ``K_SOF3`` (2), ``[q1, q2]`` of ``K_SOF5``, ``[h1 … h5]`` of
    ``K_SOF6``. Copies, so callers cannot alter the table."""
    return {name: value.copy() for name, value in TABLE3_PUBLISHED.items()}


def published_cost(name: str) -> float:
    """Eq (29)/(47)/(53) cost of Table 3's published gain of ``name`` (Table 1 parameters,
    Table 2 weights); ``inf`` if that gain does not stabilise the model."""
    pub = TABLE3_PUBLISHED[name]
    if name == "LQRq":
        A, B = _plant_matrices("quarter_car", None)
        return lq_cost(A, B, -pub.reshape(1, 4), quarter_car_weights())
    if name in QUARTER_SOF:
        return quarter_sof_cost(name, pub)
    return full_sof_cost(name, pub)


ALL_DESIGNS = ("LQRq", *QUARTER_SOF, "LQRfq", "LQSOFfq4", "LQSOFfq5", "LQSOFfr5",
               "LQSOFfq6", "LQSOFfr6", *FULL_LQR_OBJECTIVE)


def design(name: str, params: QuarterCarParams | FullCarParams | None = None,
           limits: BrysonLimits | None = None, seed: int = 1) -> Design:
    """Any of :data:`ALL_DESIGNS` by name (quarter-car designs take
    :class:`QuarterCarParams`, the others :class:`FullCarParams`)."""
    check_choice("name", name, ALL_DESIGNS)
    quarter = name == "LQRq" or name in QUARTER_SOF
    car = QuarterCarParams if quarter else FullCarParams
    if params is not None and not isinstance(params, car):
        raise ValueError(f"params of {name} must be {car.__name__}, got {type(params).__name__}")
    p: Any = params  # of the design's own car (checked)
    if name == "LQRq":
        return lqr_quarter(p, limits)
    if quarter:
        return design_quarter_sof(name, p, limits, seed)
    if name == "LQRfq":
        return lqr_per_corner(p, limits)
    if name in FULL_LQR_OBJECTIVE:
        return lqr_full(name, p, limits)
    return design_full_sof(name, p, limits, seed)
