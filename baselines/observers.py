"""Signal estimation for the classic laws: the velocities and accelerations at each damper.

Signals
-------
``observation="state"`` — from the state vector through the env's linear model
(:func:`velocity_rows`): the stroke rate is the rate of the stroke output, ``C_stroke A x``, the
unsprung (wheel) velocity the rate of the wheel height, ``C_tyre A x`` (the tyre deflection plus
the road, whose rate the state holds), the sprung corner velocity their sum (cars) or the state
the plant names (tractor ``x4 = ż_cr``, Macpherson ``z_s_dot``), the sprung corner acceleration
the rate of that velocity, ``S (A x + B f)``. These rows are kinematic, so they stay exact under
domain randomisation of masses, stiffnesses and damping. Exception: the Macpherson strut velocity
is read from the nonlinear geometry (:func:`suspension_env.plants.macpherson.strut_velocity`, what
the env's damper sees) rather than from its linearisation (within a few % of it).

``observation="sensors"`` — from what a car measures (:class:`SensorObserver`): the stroke rate
from the LVDT channel, the body velocity from the body accelerometer through a leaky integrator
(corner frequency :data:`LEAKY_INTEGRATOR_CORNER_HZ`), for the full car combined with the two
gyro rates by the linear model's corner geometry; the wheel velocity as ``v_s − v_rel``. The
tractor's one LVDT gives no cabin velocity and the Macpherson accelerometer no strut velocity,
so there the laws that need them require ``observation="state"``
(Macpherson sensors: only the continuous laws in force mode, which need ``v_s`` alone).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from baselines.base import spec_of
from suspension_env.plants import macpherson

Array = np.ndarray

#: Hz, corner of the leaky integrator turning body acceleration into body velocity,
#: ``H(s) = 1 / (s + 2π f_c)``. Assumption: 0.2 Hz sits a factor 5–7 under the body modes of the
#: cars (1.2–1.4 Hz: Jeong et al. 2022 Table 1, Sohn et al. 2004 Table 1), where it leads the phase
#: by atan(0.2/1.3) ≈ 9° and keeps 99 % of the gain, while it bounds the drift of an integrated
#: accelerometer: white noise of σ_a = 0.021 m/s² per 0.01 s sample (sensors.py) gives
#: σ_v = σ_a √(dt / (2 ω_c)) ≈ 1.3 mm/s, and road undulations below 0.2 Hz (wavelengths over
#: 80 m at 60 km/h), which the body simply follows, are not fought by the skyhook. Measured on
#: the training seeds 0–9 (default random roads, sensors, damping mode; a_w over the
#: physics-rate record), the continuous skyhook's mean a_w on QuarterCarSemiActive-v0 is
#: 1.67 / 1.54 / 1.26 / 1.22 m/s² at 0.05 / 0.1 / 0.2 / 0.4 Hz (FullCarSemiActive-v0: 0.82 /
#: 0.76 / 0.62 / 0.61): most of the gain is reached at 0.2 Hz, with half the phase lead of
#: 0.4 Hz.
LEAKY_INTEGRATOR_CORNER_HZ = 0.2


@dataclass(frozen=True)
class VelocityRows:
    """Rows mapping the plant state to per-actuator signals, each (k, n_states).

    ``sprung``/``unsprung``: absolute vertical velocity (m/s) of the sprung and unsprung sides at
    each damper; ``rate``: stroke rate (m/s, positive in extension); ``acc_x``/``acc_u``:
    sprung-side acceleration (m/s²) ``= acc_x x + acc_u f`` with ``f`` the damper forces (N), or
    ``None`` where the road enters it (Macpherson: the wheel mass couples the tyre force into
    ``z̈_s``, eq (1)).
    """

    sprung: Array
    unsprung: Array
    rate: Array
    acc_x: Array | None
    acc_u: Array | None


def _rows(model: Any, names: Sequence[str]) -> tuple[Array, Array]:
    """``C`` and ``D`` rows of named outputs of a ``control.StateSpace``."""
    labels = list(model.output_labels)
    idx = [labels.index(n) for n in names]
    return np.asarray(model.C)[idx], np.asarray(model.D)[idx]


def _rate_rows(model: Any, names: Sequence[str], k: int) -> Array:
    """Rows of the time derivative of position outputs: ``C A`` (requires ``C B = 0``, no
    feedthrough, and ``C L = 0``: a position's rate is a state combination)."""
    C, D = _rows(model, names)
    A, B = np.asarray(model.A), np.asarray(model.B)
    if np.any(D[:, :k]) or not np.allclose(C @ B, 0.0, atol=1e-12 * np.abs(B).max()):
        raise ValueError(f"outputs {list(names)} are not positions of the state")
    return C @ A


def velocity_rows(env: Any) -> VelocityRows:
    """Sprung/unsprung velocity, stroke rate and sprung acceleration rows of ``env``'s plant.

    Built from the env's ``linear_model`` (named outputs) and what its plant definition declares
    (``ControllerSpec.stroke_outputs``, ``velocity_signals``): the stroke rate is the rate of
    each stroke output; the sprung and unsprung velocities are the declared sums of state,
    output and output-rate rows — e.g. the quarter car's ``vel_s`` and ``vel_u`` outputs
    (Jeong et al. 2022 eq 4); the full car's wheel as the rate of ``tire_defl_i`` (+ road) and
    its body corner as ``stroke_i + z_ui`` (eqs 13, 38); the tractor's cabin corner
    ``x4 = ż_cr`` and the body under the mount ``ż_cr − ẋ2`` (Ahn et al. 2023 eqs 23–27);
    Macpherson's ``z_s_dot`` and the rate of ``tire_defl`` (Sohn et al. 2004 eqs 1–2; the strut
    velocity linearised, :class:`StateObserver` uses the exact geometry).
    """
    spec = spec_of(env)
    model = spec.linear_model
    states = list(spec.state_names)
    k = spec.n_actuators
    A, B = np.asarray(model.A), np.asarray(model.B)
    B_u, B_r = B[:, :k], B[:, k:]

    def rows(terms: Sequence[tuple[float, str, Sequence[str]]]) -> Array:
        if not terms:
            raise ValueError(f"{spec.env_id}: every velocity signal needs at least one term")
        total: Array | None = None
        for coefficient, kind, names in terms:
            if kind == "state":
                term = np.eye(len(states))[[states.index(name) for name in names]]
            elif kind == "output":
                term = _rows(model, names)[0]
            elif kind == "rate":
                term = _rate_rows(model, names, k)
            else:
                raise ValueError(f"velocity_signals kind must be 'state', 'output' or 'rate', "
                                 f"got {kind!r}")
            term = term if coefficient == 1.0 else coefficient * term
            total = term if total is None else total + term
        return np.asarray(total)

    sprung = rows(spec.velocity_signals["sprung"])
    unsprung = rows(spec.velocity_signals["unsprung"])
    rate = _rate_rows(model, spec.stroke_outputs, k)
    # The sprung acceleration is the rate of the sprung velocity when the road does not enter it.
    acc_x = acc_u = None
    if np.allclose(sprung @ B_r, 0.0):
        acc_x, acc_u = sprung @ A, sprung @ B_u
    return VelocityRows(sprung, unsprung, rate, acc_x, acc_u)


class StateObserver:
    """Signals from ``observation="state"`` (the plant state followed by the previous action)."""

    def __init__(self, env: Any) -> None:
        spec = spec_of(env)
        self.rows = velocity_rows(env)
        self.n_states = len(spec.state_names)
        self._macpherson = spec.plant == "macpherson"
        if self._macpherson:
            states = list(spec.state_names)
            self._theta = states.index("theta")
            self._theta_dot = states.index("theta_dot")
            self._params = spec.params
        self.available = {"v_s", "v_u", "v_rel"} | (set() if self.rows.acc_x is None
                                                   else {"acc"})

    def allocate(self, n: int) -> None:
        """Stateless."""

    def reset_rows(self, rows: Array) -> None:
        """Stateless."""

    def __call__(self, obs: Array) -> dict[str, Array]:
        x = obs[:, : self.n_states]
        out = {"v_s": x @ self.rows.sprung.T, "v_u": x @ self.rows.unsprung.T}
        if self._macpherson:  # the damper's own (nonlinear) strut velocity, eq (2) geometry
            out["v_rel"] = macpherson.strut_velocity(
                self._params, x[:, self._theta], x[:, self._theta_dot])[:, None]
        else:
            out["v_rel"] = x @ self.rows.rate.T
        return out

    def acceleration(self, obs: Array, force: Array) -> Array:
        """Sprung acceleration at each damper (m/s²) with damper forces ``force`` (N)."""
        if self.rows.acc_x is None or self.rows.acc_u is None:
            raise ValueError("the sprung acceleration is not a state signal here: the road "
                             "enters it")
        x = obs[:, : self.n_states]
        return x @ self.rows.acc_x.T + force @ self.rows.acc_u.T


def leaky_integrator_coefficients(corner_hz: float, dt_s: float) -> tuple[float, float]:
    """Tustin discretisation of ``1 / (s + ω_c)``: ``v[k] = pole v[k−1] + gain (a[k] + a[k−1])``.

    ``pole = (1 − ω_c dt/2) / (1 + ω_c dt/2)``, ``gain = (dt/2) / (1 + ω_c dt/2)`` (s); the
    trapezoidal rule has no phase error of its own at the body modes (≪ Nyquist).
    """
    w = 2.0 * math.pi * corner_hz
    return (1.0 - 0.5 * w * dt_s) / (1.0 + 0.5 * w * dt_s), 0.5 * dt_s / (1.0 + 0.5 * w * dt_s)


class SensorObserver:
    """Signals from ``observation="sensors"``: LVDT stroke rates, integrated body acceleration.

    The body accelerometer (Jeong et al. 2022 eq 23, Sohn et al. 2004 Sect. 1) passes through
    :func:`leaky_integrator_coefficients` at :data:`LEAKY_INTEGRATOR_CORNER_HZ`; the first sample
    after a reset primes it (the episode starts at rest, ``v = 0``). Full car: the integrated CG
    heave velocity and the measured roll and pitch rates (eqs 48–49) give each corner's velocity
    by the linear model's geometry ``ż_si = G_i [ż_c, φ̇, θ̇]`` (eq 13).
    """

    def __init__(self, env: Any, corner_hz: float = LEAKY_INTEGRATOR_CORNER_HZ) -> None:
        spec = spec_of(env)
        names = list(spec.observation_names)
        self.pole, self.gain = leaky_integrator_coefficients(corner_hz, spec.control_dt)
        self.corner_hz = float(corner_hz)
        self._acc = names.index("body_acc_m_s2") if "body_acc_m_s2" in names else None
        self._rate = [i for i, s in enumerate(names) if s.startswith("stroke_rate")]
        self._gyro = [names.index(s) for s in ("roll_rate_rad_s", "pitch_rate_rad_s")
                      if s in names]
        self.available: set[str] = set()
        if self._acc is not None:
            self.available.add("v_s")
            if self._rate:
                self.available |= {"v_u", "v_rel"}
            if not self._gyro:
                self.available.add("acc")  # the body accelerometer is the corner's
        self._geometry = None
        if self._gyro:  # a body with roll and pitch: corners from heave, roll and pitch
            model = spec.linear_model
            rows = velocity_rows(env).sprung
            basis, _ = _rows(model, ["heave_vel", "roll_rate", "pitch_rate"])
            geometry, *_ = np.linalg.lstsq(basis.T, rows.T, rcond=None)
            if not np.allclose(geometry.T @ basis, rows):
                raise ValueError("corner velocities are not heave, roll and pitch rates")
            self._geometry = geometry  # (3, 4): [ż_c, φ̇, θ̇] → corner velocities
        self.allocate(1)

    def allocate(self, n: int) -> None:
        self._v = np.zeros(n)
        self._a_prev = np.zeros(n)
        self._primed = np.zeros(n, dtype=bool)

    def reset_rows(self, rows: Array) -> None:
        self._v[rows] = 0.0
        self._a_prev[rows] = 0.0
        self._primed[rows] = False

    def __call__(self, obs: Array) -> dict[str, Array]:
        out: dict[str, Array] = {}
        if self._acc is None:
            return out
        a = obs[:, self._acc]
        a_prev = np.where(self._primed, self._a_prev, a)
        self._v = np.where(self._primed, self.pole * self._v + self.gain * (a + a_prev), 0.0)
        self._a_prev, self._primed = a.copy(), np.ones_like(self._primed)
        if self._geometry is not None:
            body = np.column_stack([self._v, obs[:, self._gyro]])
            out["v_s"] = body @ self._geometry
        else:
            out["v_s"] = self._v[:, None]
            out["acc"] = a[:, None]
        if self._rate:
            out["v_rel"] = obs[:, self._rate]
            out["v_u"] = out["v_s"] - out["v_rel"]
        return out


def observer_available(env: Any) -> set[str]:
    """Signals an observer offers on ``env`` (an env or its :class:`~suspension_env.envs.spec.
    ControllerSpec`, whose observation mode picks :class:`StateObserver` or
    :class:`SensorObserver`)."""
    spec = spec_of(env)
    observer = StateObserver(spec) if spec.observation == "state" else SensorObserver(spec)
    return set(observer.available)


__all__ = ["LEAKY_INTEGRATOR_CORNER_HZ", "SensorObserver", "StateObserver", "VelocityRows",
           "leaky_integrator_coefficients", "observer_available", "velocity_rows"]
