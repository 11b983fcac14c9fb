"""The active actuator: any force within ``±f_max`` (Jeong et al. 2022 assumes an ideal actuator).

Sign convention: :mod:`suspension_env.devices.base`.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from suspension_env.devices.base import (
    ActuatorDynamics,
    ActuatorOutput,
    FloatArray,
    ForceLaw,
    batch,
    batch_shape,
    row_mask,
)
from suspension_env.validation import check_positive


class ActiveActuator:
    """Batched force actuator with saturation ``|f| <= f_max`` and optional lag and delay.

    The command is clipped to ``[−f_max, f_max]`` and then delayed and lagged
    (:class:`ActuatorDynamics`, acting on the force: motor or servo-valve dynamics), so the output
    stays within the limit. Jeong et al. 2022 assumes an ideal actuator (infinite bandwidth, Sect.
    IV; no force limit given): ``f_max=None`` and no dynamics reproduce it. An active actuator may
    inject power, so ``passivity_violation`` is always ``False``.

    Parameters
    ----------
    f_max : float or None
        Force limit, N, ``> 0``; ``None`` for no limit.
    num_envs, n_actuators : int
        Batch shape.
    lag_s, delay_s, dt_s : float
        Actuator dynamics, see :class:`ActuatorDynamics` (default none).
    """

    setting_label: ClassVar[tuple[str, str]] = ("u", "N")
    force_law: ClassVar[ForceLaw] = "constant"

    def __init__(
        self,
        f_max: float | None = None,
        *,
        num_envs: int = 1,
        n_actuators: int = 1,
        lag_s: float = 0.0,
        delay_s: float = 0.0,
        dt_s: float | None = None,
    ) -> None:
        if f_max is not None:
            check_positive("f_max", f_max)
        self.f_max = None if f_max is None else float(f_max)
        self.shape = batch_shape(num_envs, n_actuators)
        self.dynamics = ActuatorDynamics(lag_s, delay_s, dt_s, self.shape, 0.0)
        self._force = np.zeros(self.shape)

    def reset(self, f_initial: ArrayLike = 0.0, mask: ArrayLike | None = None) -> None:
        """Steady state at ``f_initial`` (N, within the limit) for the rows in ``mask``."""
        f0 = batch("f_initial", f_initial, self.shape)
        if self.f_max is not None and np.any(np.abs(f0) > self.f_max):
            raise ValueError(f"f_initial must lie in [-f_max, f_max] = [{-self.f_max}, "
                             f"{self.f_max}] N, got {f_initial!r}")
        rows = row_mask(mask, self.shape[0])
        self.dynamics.reset(f0, rows)
        self._force[rows] = f0[rows]

    def step(self, f_des: ArrayLike) -> ActuatorOutput:
        """Apply a desired force ``f_des`` (N, module sign)."""
        f_des = batch("f_des", f_des, self.shape)
        if self.f_max is None:
            f_cmd, saturated = np.array(f_des, dtype=float), np.zeros(self.shape, bool)
        else:
            f_cmd = np.clip(f_des, -self.f_max, self.f_max)
            saturated = np.abs(f_des) > self.f_max
        force = self.dynamics.step(f_cmd)
        if self.f_max is not None:
            force = np.clip(force, -self.f_max, self.f_max)  # round-off of the lag only
        self._force = force
        return ActuatorOutput(force, force.copy(), np.zeros(self.shape, bool), saturated)

    def step_passive(self, v_rel: ArrayLike) -> ActuatorOutput:
        """One step without force (the reference hardware's 'device': the passive car)."""
        return self.step(np.zeros(np.shape(v_rel)))

    @property
    def force(self) -> FloatArray:
        """Force held over the current step, N (a copy)."""
        return self._force.copy()

    @property
    def setting(self) -> FloatArray:
        """The held force, N (a copy): the active actuator's setting is its force."""
        return self._force.copy()

    def force_at(self, v_rel: ArrayLike, rows: np.ndarray | None = None) -> FloatArray:
        """Force (N) of the last step of every row or of the rows selected by ``rows``: an
        active force does not depend on the stroke rate.

        Shaped like ``v_rel``, which may carry leading axes (e.g. substeps).
        """
        force = self._force if rows is None else self._force[rows]
        shape = np.shape(v_rel)
        if shape == force.shape:
            return force.copy()
        return force + np.zeros(shape)  # cheaper than np.broadcast_to on small arrays

    def damping_slope_range(self) -> tuple[float, float]:
        """``−∂f/∂v_rel`` (N·s/m): an active force does not depend on the stroke rate."""
        return 0.0, 0.0
