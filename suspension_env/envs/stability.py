"""Is the substep integration of an env stable for its parameters? (checked at ``make``)

The plant itself is advanced exactly (the linear plants' zero-order hold) or by RK4 (the
Macpherson strut), but the device and end-stop forces are explicit: over substep ``j`` the
compiled step (:func:`~suspension_env.envs.kernel.advance`) holds the force

    f_j = F(1.5 v_j − 0.5 v_{j−1}) − k_stop (s_j + dt/2 · v_j − limit)   (in contact),

the device's force at the stroke rate extrapolated to the substep's midpoint plus the end-stop
at the stroke advanced half a substep. Linearised, with the device's slope ``c = −∂F/∂v``, one
substep maps ``z_j = [x_j; v_{j−1}]`` to

    z_{j+1} = M z_j,  M = [[J_x + J_f (−1.5 c K_v − k_stop (K_s + dt/2 K_v)), 0.5 c J_f],
                           [K_v, 0]],

where ``J_x = ∂x⁺/∂x`` and ``J_f = ∂x⁺/∂f`` are the plant's substep map and ``K_s``, ``K_v``
the stroke and stroke rate of a state. The integration stays bounded only if the spectral
radius ``ρ(M) < 1`` for every slope the device can present and with and without end-stop
contact. For a damper ``c`` acting alone on a mass ``m`` this is Adams–Bashforth 2 on
``v̇ = −(c/m) v``: ``v_{j+1} = v_j − h (1.5 v_j − 0.5 v_{j−1})`` with ``h = c · dt / m``, whose
roots leave the unit circle at ``h = 1`` (the root −1). So the fastest device mode, ``c / m``
times ``physics_dt``, must stay below 1. The tractor's rear damper at ``c_max = 13 354 N·s/m``
and ``dt = 1 ms`` needs the cabin's mass seen at its rear corner, ``(1/m_c + L_cr²/I_c)⁻¹``,
above ``c_max · dt ≈ 13.4 kg``, i.e. ``m_c ≳ 14.3 kg`` (14.9 kg from the eigenvalues, with the
mount springs and the end-stop): that is why a cabin of 1–14 kg diverged (observations to inf,
rewards near −1e76) before this check. Every default env has ``ρ(M) < 1``.

:func:`check_substep_stability` evaluates ``ρ(M)`` from the plant's own substep map (central
differences of ``BatchedPlant.step`` and ``kinematics`` at the static equilibrium: exact for
the linear plants, the linearisation for the strut), for the controlled and the reference
hardware, at the nominal parameters and, with ``randomize``, at the corner of the draw that
is hardest on an explicit scheme (masses low, stiffnesses and dampings high). When it fails it
names the parameters changed from the defaults with the range accepted for each (the others as
given) and the largest stable ``physics_dt``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import numpy as np

from suspension_env.envs.config import randomized_fields
from suspension_env.envs.plant_definition import PlantDefinition

Array = np.ndarray

#: Probe sizes of the central differences: state units (m, m/s, rad) and N.
_H_STATE, _H_FORCE = 1e-6, 1.0
#: Bisection steps for the accepted ranges in the error message (log scale: about 1e-5 relative).
_BISECTIONS = 20
#: Configurations found stable (building the plants costs milliseconds; tests make hundreds
#: of envs): keyed by what the check depends on, see :func:`_cache_key`.
_STABLE: set[tuple[Any, ...]] = set()
_STABLE_MAX = 1024


@dataclasses.dataclass(frozen=True)
class _Worst:
    """The least stable case found: spectral radius, hardware, device slope, end-stop."""

    radius: float
    hardware: str
    slope_n_s_m: float
    contact: bool
    params_label: str


def substep_map(definition: PlantDefinition, hardware: str, slope_n_s_m: float,
                contact: bool, params: Any = None) -> Array:
    """The linearised substep map ``M`` of the module docstring for one device slope
    (N·s/m, on every actuator) with (``contact``) or without the end-stop acting."""
    jacobians = _jacobians(definition.make_plant(hardware, params))
    return _map(jacobians, slope_n_s_m, contact, definition)


def _map(jacobians: tuple[Array, Array, Array, Array], slope_n_s_m: float, contact: bool,
         definition: PlantDefinition) -> Array:
    jx, jf, ks, kv = jacobians
    k = jf.shape[1]
    dt = definition.config.physics_dt
    c = slope_n_s_m * np.eye(k)
    k_stop = definition.endstop_stiffness_n_m * np.eye(k) if contact else np.zeros((k, k))
    gain = -1.5 * c @ kv - k_stop @ (ks + 0.5 * dt * kv)  # f_j per x_j
    return np.block([[jx + jf @ gain, 0.5 * jf @ c], [kv, np.zeros((k, k))]])


def _jacobians(plant: Any) -> tuple[Array, Array, Array, Array]:
    """``J_x``, ``J_f``, ``K_s``, ``K_v`` at the static equilibrium on a flat road."""
    n, k, w = len(plant.state_names), plant.n_actuators, plant.n_wheels
    x0 = plant.initial_state(np.zeros((1, w)))
    eye_x, eye_f = np.eye(n), np.eye(k)
    x = np.vstack([x0 + _H_STATE * eye_x, x0 - _H_STATE * eye_x, np.repeat(x0, 2 * k, axis=0)])
    f = np.vstack([np.zeros((2 * n, k)), _H_FORCE * eye_f, -_H_FORCE * eye_f])
    road = np.zeros((len(x), w))
    x_next = plant.step(x, f, road)
    jx = (x_next[:n] - x_next[n : 2 * n]).T / (2 * _H_STATE)
    jf = (x_next[2 * n : 2 * n + k] - x_next[2 * n + k :]).T / (2 * _H_FORCE)
    stroke, rate = plant.kinematics(x[: 2 * n], road[: 2 * n])
    ks = (stroke[:n] - stroke[n:]).T / (2 * _H_STATE)
    kv = (rate[:n] - rate[n:]).T / (2 * _H_STATE)
    return jx, jf, ks, kv


def _slopes(definition: PlantDefinition, hardware: str) -> Array:
    """Device slopes to check: the range's ends and three log-spaced values between."""
    lo, hi = definition.make_device(hardware, 1).damping_slope_range()
    if hi <= 0.0:
        return np.zeros(1)
    return np.unique(np.r_[lo, np.geomspace(max(lo, 1e-3 * hi), hi, 4)])


def _variants(definition: PlantDefinition, params: Any) -> list[tuple[str, Any]]:
    """The nominal parameters and, with ``randomize``, the draw hardest on the scheme."""
    out = [("", params)]
    r = definition.config.randomize
    if r:
        scale = {"mass": 1.0 - r.get("mass", 0.0), "stiffness": 1.0 + r.get("stiffness", 0.0),
                 "damping": 1.0 + r.get("damping", 0.0)}
        changes = {name: getattr(params, name) * scale[category]
                   for category in r for name in randomized_fields(params, category)}
        label = ", ".join(f"{cat} × {scale[cat]:g}" for cat in sorted(r))
        out.append((f" at the extreme draw of randomize ({label})",
                    dataclasses.replace(params, **changes)))
    return out


def _worst(definition: PlantDefinition, params: Any) -> _Worst:
    """The largest spectral radius over hardware, slopes, contact and parameter variants."""
    worst = _Worst(-1.0, "", 0.0, False, "")
    for label, p in _variants(definition, params):
        for hardware in ("controlled", "reference"):
            jacobians = _jacobians(definition.make_plant(hardware, p))
            for slope in _slopes(definition, hardware):
                for contact in (False, True):
                    radius = float(np.max(np.abs(np.linalg.eigvals(
                        _map(jacobians, slope, contact, definition)))))
                    if radius > worst.radius:
                        worst = _Worst(radius, hardware, float(slope), contact, label)
    return worst


def check_substep_stability(definition: PlantDefinition) -> None:
    """Raise ``ValueError`` if the env's substep integration would diverge (module docstring):
    the message names the failing case, the parameters changed from their defaults with the
    range accepted for each (the others as given) and the largest stable ``physics_dt``."""
    key = _cache_key(definition)
    if key is not None and key in _STABLE:
        return
    worst = _worst(definition, definition.params)
    if worst.radius < 1.0:
        if key is not None:
            if len(_STABLE) >= _STABLE_MAX:
                _STABLE.clear()
            _STABLE.add(key)
        return
    c = definition.config
    device = ("the reference hardware" if worst.hardware == "reference"
              else "the controlled device")
    case = (f"{device} at a damping slope of {worst.slope_n_s_m:.6g} N·s/m"
            + (" with the end-stop acting" if worst.contact else "") + worst.params_label)
    hints = [*_parameter_ranges(definition), _physics_dt_range(definition)]
    raise ValueError(
        f"{definition.env_id}: these parameters make the substep integration diverge at "
        f"physics_dt = {c.physics_dt:g} s: with {case} the substep map's spectral radius is "
        f"{worst.radius:.4g} > 1. The device and end-stop forces are explicit (held from the "
        f"stroke rate extrapolated to the substep midpoint, 1.5 v_j − 0.5 v_(j−1): "
        f"Adams–Bashforth 2), stable only while c · physics_dt / m < 1 for the mass m the "
        f"device moves. Accepted, the others as given: " + "; or ".join(hints) + ".")


def _cache_key(definition: PlantDefinition) -> tuple[Any, ...] | None:
    """What the verdict depends on: the plant definition, its parameters, ``physics_dt`` and
    ``randomize`` (the device's slope range and the end-stop follow from these); ``None`` if
    the parameters are not hashable."""
    c = definition.config
    key = (type(definition), definition.params, c.physics_dt, tuple(sorted(c.randomize.items())))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def _stable(definition: PlantDefinition, params: Any) -> bool:
    return _worst(definition, params).radius < 1.0


def _parameter_ranges(definition: PlantDefinition) -> list[str]:
    """For each parameter changed from its default (which must be stable), the bound between
    the two values where the integration becomes stable, by bisection in log scale."""
    params = definition.params
    default = type(params)()
    if not _stable(definition, default):
        return []
    out = []
    for f in dataclasses.fields(params):
        given, nominal = getattr(params, f.name), getattr(default, f.name)
        if (not isinstance(given, float | int) or given == nominal or given <= 0
                or nominal <= 0):
            continue
        bound = _bisect(lambda v, name=f.name: _stable(
            definition, dataclasses.replace(params, **{name: v})), given, nominal)
        if bound is not None:
            side = ">=" if nominal > given else "<="
            out.append(f"params.{f.name} {side} {bound:.4g} (given {given:g})")
    return out


def _physics_dt_range(definition: PlantDefinition) -> str:
    c = definition.config

    def stable(dt: float) -> bool:
        trial = type(definition)(dataclasses.replace(c, physics_dt=dt))
        return _stable(trial, definition.params)

    bound = _bisect(stable, c.physics_dt, c.physics_dt * 2.0**-20)
    if bound is None:
        return "no physics_dt down to 2^-20 of the given one"
    return (f"physics_dt <= {bound:.4g} s (control_dt = {c.control_dt:g} s must be a whole "
            f"multiple of it)")


def _bisect(stable: Callable[[float], bool], unstable_at: float, stable_at: float
            ) -> float | None:
    """The value nearest ``unstable_at`` on the way to ``stable_at`` (log scale) where
    ``stable`` holds, or ``None`` if ``stable_at`` itself is not stable."""
    if not stable(stable_at):
        return None
    lo, hi = math.log(unstable_at), math.log(stable_at)
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        if stable(math.exp(mid)):
            hi = mid
        else:
            lo = mid
    return math.exp(hi)
