"""Plants advanced one physics substep at a time for a batch of environments.

Two kinds share one interface (:class:`BatchedPlant`): the linear plants (tractor, quarter car,
full car), stepped by their exact zero-order-hold discretisation, and the nonlinear Macpherson
strut, stepped by RK4. Every method takes and returns arrays with a leading batch axis ``N``.

Bit-for-bit batching: every product goes through
:func:`~suspension_env._batching.batched_rows_product`, which rounds every row alike whatever
the batch size, so a single environment equals the same environment inside a batch.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from suspension_env._batching import batched_rows_product
from suspension_env.envs import kernel
from suspension_env.plants import macpherson
from suspension_env.plants.discretize import rk4_step, zoh

Array = np.ndarray


class BatchedPlant(ABC):
    """A plant for a batch of ``N`` environments.

    ``force`` is ``(N, n_actuators)`` (N, positive pushing sprung and unsprung apart), ``road``
    is ``(N, n_wheels)`` — road velocity (m/s) for the tractor, displacement (m) otherwise — and
    both are held over the substep. :meth:`signals` returns at least ``acc`` (N,), ``stroke`` and
    ``stroke_rate`` (N, n_actuators) at the actuators, and ``tire_defl`` (N, n_wheels).
    """

    state_names: tuple[str, ...]
    n_actuators: int
    n_wheels: int
    road_input: str  # "velocity" or "displacement"

    @abstractmethod
    def step(self, x: Array, force: Array, road: Array) -> Array:
        """State after one physics substep."""

    @abstractmethod
    def signals(self, x: Array, force: Array, road: Array) -> dict[str, Array]:
        """Named outputs at state ``x`` with inputs ``force`` and ``road``."""

    @abstractmethod
    def kinematics(self, x: Array, road: Array) -> tuple[Array, Array]:
        """``(stroke, stroke_rate)`` at the actuators, each (N, n_actuators)."""

    @abstractmethod
    def kernel_arrays(self) -> dict[str, Any]:
        """What the compiled step (:func:`~suspension_env.envs.kernel.advance`) reads of this
        plant (unrandomised: one set of matrices or constants): ``kind``, ``step_m``,
        ``kin_m``, ``out_m``, ``strut_c`` (the unused ones empty), ``acc_row``, ``tire_row``
        and ``slices``, each signal's rows of the output vector."""

    @abstractmethod
    def initial_state(self, road: Array) -> Array:
        """Static equilibrium for the road under each wheel at t = 0 (N, n_wheels)."""

    @abstractmethod
    def set_row(self, row: int, plant: BatchedPlant, num_envs: int) -> None:
        """Give row ``row`` (of ``num_envs``) the physics of ``plant`` (domain randomisation)."""


class LinearBatchedPlant(BatchedPlant):
    """``ẋ = A x + B u + L r``, ``y = C x + D_u u + D_r r``, discretised exactly (ZOH) per substep.

    Parameters
    ----------
    matrices : mapping
        ``A``, ``B``, ``L``, ``C``, ``D_u``, ``D_r`` as returned by the plants' ``state_matrices``.
    output_names : sequence of str
        Names of the rows of ``C``.
    signal_rows : mapping of str to sequence of str
        Each signal and the outputs it stacks, e.g. ``{"acc": ["acc"], "stroke": ["stroke"]}``;
        a signal of one output named like it is returned as shape (N,) when ``scalar``.
    state_names : sequence of str
    road_input : {"velocity", "displacement"}
    dt_s : float
        Physics substep (s).
    """

    def __init__(
        self,
        matrices: Mapping[str, Array],
        output_names: Sequence[str],
        signal_rows: Mapping[str, Sequence[str]],
        state_names: Sequence[str],
        road_input: str,
        dt_s: float,
        scalar_signals: Sequence[str] = ("acc",),
    ) -> None:
        A, B, L = (np.asarray(matrices[k], dtype=float) for k in ("A", "B", "L"))
        self.state_names = tuple(state_names)
        self.n_actuators, self.n_wheels = B.shape[1], L.shape[1]
        self.road_input = road_input
        Ad, Bd = zoh(A, np.hstack([B, L]), dt_s)
        self._step_matrix = np.hstack([Ad, Bd])  # x⁺ = [Ad Bd] · [x; u; r]
        full = np.hstack([matrices["C"], matrices["D_u"], matrices["D_r"]])
        index = {name: i for i, name in enumerate(output_names)}
        rows, self._slices, start = [], {}, 0
        for signal, names in signal_rows.items():
            rows.extend(index[n] for n in names)
            self._slices[signal] = slice(start, start + len(names))
            start += len(names)
        self._output_matrix = full[rows]
        self._scalar = set(scalar_signals)
        kin = [index[n] for n in (*signal_rows["stroke"], *signal_rows["stroke_rate"])]
        # Strokes and their rates never feed through from the force: [C | D_r] suffices.
        self._kinematics_matrix = np.hstack([matrices["C"], matrices["D_r"]])[kin]
        if np.any(np.asarray(matrices["D_u"])[kin]):
            raise ValueError("stroke and stroke_rate outputs must not feed through the force")
        # Static equilibrium x = −A⁻¹ L r for a constant road displacement (velocity roads: 0).
        self._equilibrium = (
            -np.linalg.solve(A, L) if road_input == "displacement" else np.zeros_like(L)
        )

    def step(self, x: Array, force: Array, road: Array) -> Array:
        return batched_rows_product(np.hstack([x, force, road]), self._step_matrix)

    def signals(self, x: Array, force: Array, road: Array) -> dict[str, Array]:
        y = batched_rows_product(np.hstack([x, force, road]), self._output_matrix)
        return {name: (y[:, s.start] if name in self._scalar else y[:, s])
                for name, s in self._slices.items()}

    def kinematics(self, x: Array, road: Array) -> tuple[Array, Array]:
        y = batched_rows_product(np.hstack([x, road]), self._kinematics_matrix)
        return y[:, : self.n_actuators], y[:, self.n_actuators :]

    def kernel_arrays(self) -> dict[str, Any]:
        n_out = self._output_matrix.shape[0]
        return {"kind": kernel.LINEAR, "step_m": self._step_matrix[None],
                "kin_m": self._kinematics_matrix[None], "out_m": self._output_matrix[None],
                "strut_c": np.zeros((1, 1)), "acc_row": self._slices["acc"].start,
                "tire_row": self._slices["tire_defl"].start, "slices": dict(self._slices),
                "n_outputs": n_out}

    def initial_state(self, road: Array) -> Array:
        return batched_rows_product(road, self._equilibrium)

    _MATRICES = ("_step_matrix", "_output_matrix", "_kinematics_matrix", "_equilibrium")

    def set_row(self, row: int, plant: BatchedPlant, num_envs: int) -> None:
        for name in self._MATRICES:
            matrix = getattr(self, name)
            if matrix.ndim == 2:  # first randomised row: one matrix per row from now on
                matrix = np.repeat(matrix[None], num_envs, axis=0)
                setattr(self, name, matrix)
            matrix[row] = getattr(plant, name)


class MacphersonBatchedPlant(BatchedPlant):
    """Sohn et al. 2004's nonlinear strut (eqs 1–2), one RK4 step per substep.

    With domain randomisation each row has its own parameters and is integrated on its own
    (a loop over the rows: slower, but every row computes exactly what it would alone).
    """

    state_names = macpherson.STATE_NAMES
    n_actuators = 1
    n_wheels = 1
    road_input = "displacement"

    def __init__(self, params: macpherson.MacphersonParams, dt_s: float) -> None:
        self.params = params
        self._f = macpherson.make_dynamics(params)
        self._kinematics = macpherson.make_kinematics(params)
        self.dt_s = dt_s
        self._rows: list[MacphersonBatchedPlant] | None = None

    def _per_row(self, method: str, *arrays: Array) -> Array | tuple[Array, ...]:
        parts = [getattr(p, method)(*(a[i : i + 1] for a in arrays))
                 for i, p in enumerate(self._rows)]
        if isinstance(parts[0], tuple):
            return tuple(np.concatenate(c) for c in zip(*parts, strict=True))
        if isinstance(parts[0], dict):
            return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
        return np.concatenate(parts)

    def step(self, x: Array, force: Array, road: Array) -> Array:
        if self._rows is not None:
            return self._per_row("step", x, force, road)
        return rk4_step(self._f, x, np.hstack([force, road]), self.dt_s)

    def signals(self, x: Array, force: Array, road: Array) -> dict[str, Array]:
        if self._rows is not None:
            return self._per_row("signals", x, force, road)
        y = macpherson.outputs(self.params, x, force[:, 0], road[:, 0])
        return {"acc": y["acc"], "stroke": y["stroke"][:, None],
                "stroke_rate": y["strut_vel"][:, None], "tire_defl": y["tire_defl"][:, None]}

    def kernel_arrays(self) -> dict[str, Any]:
        empty = np.zeros((1, 1, 1))
        return {"kind": kernel.STRUT, "step_m": empty, "kin_m": empty, "out_m": empty,
                "strut_c": macpherson.kernel_constants(self.params)[None], "acc_row": 0,
                "tire_row": 3, "slices": dict(kernel.STRUT_OUTPUTS), "n_outputs": 4}

    def kinematics(self, x: Array, road: Array) -> tuple[Array, Array]:
        if self._rows is not None:
            return self._per_row("kinematics", x, road)
        stroke, strut_vel = self._kinematics(x)
        return stroke[:, None], strut_vel[:, None]

    def initial_state(self, road: Array) -> Array:
        # Lifting the whole quarter car by the road height leaves every spring at rest.
        x = np.zeros((road.shape[0], 4))
        x[:, 0] = road[:, 0]
        return x

    def set_row(self, row: int, plant: BatchedPlant, num_envs: int) -> None:
        if self._rows is None:
            self._rows = [MacphersonBatchedPlant(self.params, self.dt_s) for _ in range(num_envs)]
        self._rows[row] = plant
