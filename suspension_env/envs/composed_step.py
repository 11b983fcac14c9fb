"""One control step of a linear plant as one exact map: the substeps composed.

The core's substep scheme (``SuspensionCore.step``: the plant's exact ZOH per substep, the
device force held over each substep at its midpoint, the rate extrapolated from the previous
substep, the device setting held over the control step) is linear in

    ξ = [x₀, v_prev, r₀ … r_S]    (state, last substep's stroke rate, road at every substep)

and in the substep forces ``f₀ … f_{S−1}``. So everything the core needs from one control step
— the next state, the stroke rate for the next extrapolation, the midpoint strokes of the
end-stop test, and the strokes, rates and state part of every signal output at the end of each
substep — is one matrix applied to ``[ξ, f]``, built here by running the substep algebra once
on matrices instead of on numbers.

The forces follow from the device:

* an active actuator holds ``u``: ``f_j = u`` for every substep, folded into the map;
* a semi-active damper holds ``c``: ``f_j = −c (1.5 v_j − 0.5 v_{j−1})``, and ``v_j`` depends on
  ``f₀ … f_{j−1}`` only, so the forces solve a unit lower-triangular system, by forward
  substitution (one small product per substep, the same arithmetic for one row or many).

The map holds while no stroke leaves the travel (the end-stop force is then exactly zero);
:meth:`ComposedStep.advance` flags the rows where one did, and the core recomputes those rows
with the substep loop, which stays the reference implementation. Results equal the loop's to
round-off (tested to 1e-9 on every linear env, steps in end-stop contact included).
"""

from __future__ import annotations

import numpy as np

from suspension_env._batching import batched_rows_product

Array = np.ndarray


class ComposedStep:
    """The composed control step of one :class:`LinearBatchedPlant` (shared matrices).

    Parameters
    ----------
    plant : LinearBatchedPlant
        Its ``_step_matrix``, ``_kinematics_matrix`` and ``_output_matrix`` (2-D: not
        randomised per row).
    substeps : int
        Physics substeps per control step ``S``.
    dt_s : float
        Physics substep (s).
    force_law : str
        The device's :data:`~suspension_env.devices.ForceLaw`: ``"viscous"`` (forces from a
        held damping coefficient) or ``"constant"`` (a held active force).
    """

    #: The device force laws a composed step can hold (the CVD's curves are not linear).
    FORCE_LAWS = ("viscous", "constant")

    def __init__(self, plant, substeps: int, dt_s: float, force_law: str) -> None:
        if force_law not in self.FORCE_LAWS:
            raise ValueError(f"force_law must be one of {list(self.FORCE_LAWS)}, got "
                             f"{force_law!r}")
        semi_active = force_law == "viscous"
        M, K, Y = plant._step_matrix, plant._kinematics_matrix, plant._output_matrix
        n, k, w, S = M.shape[0], plant.n_actuators, plant.n_wheels, substeps
        self.n, self.k, self.S, self.semi_active = n, k, S, semi_active
        base = n + k + (S + 1) * w  # ξ
        width = base + S * k  # [ξ, f₀ … f_{S−1}]
        eye = np.eye(width)
        road = [eye[n + k + j * w: n + k + (j + 1) * w] for j in range(S + 1)]
        force = [eye[base + j * k: base + (j + 1) * k] for j in range(S)]
        x, v_before = eye[:n], eye[n: n + k]

        def kinematics(x_map: Array, j: int) -> tuple[Array, Array]:
            kin = K[:, :n] @ x_map + K[:, n:] @ road[j]
            return kin[:k], kin[k:]

        stroke, rate = kinematics(x, 0)
        mids, extrapolated, strokes, rates, records = [], [], [], [], []
        for j in range(S):
            mids.append(stroke + 0.5 * dt_s * rate)
            extrapolated.append(1.5 * rate - 0.5 * v_before)
            v_before = rate
            x = M[:, :n] @ x + M[:, n: n + k] @ force[j] + M[:, n + k:] @ road[j]
            stroke, rate = kinematics(x, j + 1)
            strokes.append(stroke)
            rates.append(rate)
            records.append(Y[:, :n] @ x)
        self._slices = {}
        blocks = {"x": [x], "v_prev": [v_before], "mid": mids, "stroke": strokes,
                  "stroke_rate": rates, "record": records}
        start = 0
        for name, parts in blocks.items():
            size = sum(p.shape[0] for p in parts)
            self._slices[name] = slice(start, start + size)
            start += size
        out = np.vstack([p for parts in blocks.values() for p in parts])  # (outputs, width)
        self.n_records = Y.shape[0]
        if semi_active:
            self._out = out
            extrapolated = np.vstack(extrapolated)  # (S·k, width)
            self._rate_of_base = extrapolated[:, :base]
            self._rate_of_force = extrapolated[:, base:]  # strictly block-lower-triangular
        else:  # f_j = u for every substep: fold the force columns into one u block
            self._out = np.hstack([out[:, :base], out[:, base:] @ np.tile(np.eye(k), (S, 1))])

    def advance(self, x: Array, v_prev: Array, road: Array, setting: Array, limit_m: float
                ) -> dict[str, Array]:
        """One control step from ``x`` (N, n), ``v_prev`` (N, k) and the road ``road``
        (N, S + 1, W) with the device's held ``setting`` (N, k): the damping coefficient
        (N·s/m) or the active force (N). Returns the next ``x``, ``v_prev``, the peak midpoint
        stroke |·| ``peak`` (N, k), the end-of-substep ``stroke``, ``stroke_rate`` (N, S, k)
        and ``record`` (N, S, outputs), and ``beyond`` (N,): the rows where a midpoint stroke
        left ±``limit_m``, for which the end-stop acted and these results do not hold."""
        N, S, k = x.shape[0], self.S, self.k
        xi = np.concatenate([x, v_prev, road.reshape(N, -1)], axis=1)
        if self.semi_active:
            forces = self._forces(xi, setting)
            out = batched_rows_product(np.concatenate([xi, forces], axis=1), self._out)
        else:
            out = batched_rows_product(np.concatenate([xi, setting], axis=1), self._out)
        s = self._slices
        mids = np.abs(out[:, s["mid"]])
        return {"x": out[:, s["x"]], "v_prev": out[:, s["v_prev"]],
                "peak": mids.reshape(N, S, k).max(axis=1),
                "stroke": out[:, s["stroke"]].reshape(N, S, k),
                "stroke_rate": out[:, s["stroke_rate"]].reshape(N, S, k),
                "record": out[:, s["record"]].reshape(N, S, self.n_records),
                "beyond": (mids > limit_m).any(axis=1)}

    def _forces(self, xi: Array, c: Array) -> Array:
        """The substep forces ``f_j = −c (1.5 v_j − 0.5 v_{j−1})``, (N, S·k), by forward
        substitution: ``v_j`` depends on the forces before ``j`` only."""
        k = self.k
        rate_of_base = batched_rows_product(xi, self._rate_of_base)  # (N, S·k)
        forces = np.empty_like(rate_of_base)
        forces[:, :k] = -c * rate_of_base[:, :k]
        for j in range(1, self.S):
            rows = slice(j * k, (j + 1) * k)
            # Σ_i f_i W_ji as an elementwise product summed along each row's own contiguous
            # values: a k-column BLAS product (gemv for k = 1) would round one row and many
            # rows differently, and the single env must equal the vector env bit for bit.
            coupling = (forces[:, None, : j * k] * self._rate_of_force[rows, : j * k]).sum(axis=2)
            forces[:, rows] = -c * (rate_of_base[:, rows] + coupling)
        return forces
