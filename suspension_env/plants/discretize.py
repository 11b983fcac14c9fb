"""Time integration shared by the plants: exact zero-order hold for the linear models, RK4 for
the nonlinear Macpherson strut. Both advance a batch of states of shape ``(N, n)``."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from suspension_env.validation import check_positive

Array = np.ndarray


def zoh(A: Array, B: Array, dt: float) -> tuple[Array, Array]:
    """Exact zero-order-hold discretisation of ``xdot = A x + B u`` over ``dt`` seconds.

    Uses the matrix exponential of the augmented matrix ``[[A, B], [0, 0]] * dt`` (Van Loan), so
    ``x[k+1] = Ad x[k] + Bd u[k]`` is exact for inputs held constant over each step.
    """
    check_positive("dt", dt)
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], -1)
    n, m = B.shape
    augmented = np.zeros((n + m, n + m))
    augmented[:n, :n] = A * dt
    augmented[:n, n:] = B * dt
    import scipy.linalg

    phi = scipy.linalg.expm(augmented)
    return phi[:n, :n], phi[:n, n:]


def step_linear(Ad: Array, Bd: Array, x: Array, u: Array) -> Array:
    """One discrete step for a batch: ``x`` (N, n) and ``u`` (N, m) give the next ``x`` (N, n)."""
    return x @ Ad.T + u @ Bd.T


def rk4_step(
    f: Callable[[Array, Array], Array], x: Array, u: Array, dt: float
) -> Array:
    """One classical Runge–Kutta (RK4) step of ``xdot = f(x, u)``, ``u`` held over ``dt``.

    ``f`` must accept a batch ``x`` of shape ``(N, n)`` with inputs ``u`` of shape ``(N, m)``.
    """
    k1 = f(x, u)
    k2 = f(x + 0.5 * dt * k1, u)
    k3 = f(x + 0.5 * dt * k2, u)
    k4 = f(x + dt * k3, u)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
