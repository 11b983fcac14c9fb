"""Classic reference controllers: passive, constant damper, skyhook family, groundhook, ADD.

Every controller is a :class:`~baselines.base.Controller` (SB3's ``predict``) built from the env
it will drive; each class says where it applies (:meth:`applies_to`) so a registry offers only
the valid ones.

==================  ======================================================================
name                law (per actuator; ``v_s`` sprung and ``v_u`` unsprung absolute velocity
                    at the damper, ``v_rel`` its stroke rate, ``a_s`` sprung acceleration)
==================  ======================================================================
``passive``         ``u = 0`` on the active cars: the passive spring and damper alone
``constant``        the semi-active hardware held at one setting, tuned on training roads
``skyhook_on_off``  ``c_max`` if ``v_s v_rel > 0`` else ``c_min`` (two-state skyhook)
``skyhook``         ``f = −c_sky v_s`` clipped to the passive set (Karnopp et al. 1974)
``groundhook``      ``f = +c_gnd v_u`` clipped (Valášek et al. 1997)
``hybrid``          ``α f_sky + (1 − α) f_gnd`` of the gated laws (Ahmadian & Pare 2000)
``add``             ``c_max`` if ``a_s v_rel > 0`` else ``c_min`` (Savaresi et al. 2005)
==================  ======================================================================

References
----------
- Karnopp, D., Crosby, M. J., Harwood, R. A. (1974) "Vibration control using semi-active force
  generators", ASME J. Eng. Ind. 96(2):619–626 (seed 001 ref. [7]): the skyhook damper, a damper
  to an inertial frame, ``f = −c_sky ż_s``, and its semi-active realisation, which follows the
  skyhook force when the damper can dissipate it (``ż_s (ż_s − ż_u) > 0``) and goes as soft as
  possible otherwise. The two-state ("on–off") version switches between ``c_max`` and ``c_min``
  on the same condition.
- Valášek, M., Novák, M., Šika, Z., Vaculín, O. (1997) "Extended ground-hook — new concept of
  semi-active control of truck's suspension", Vehicle System Dynamics 27(5–6):289–303: the
  groundhook, a damper from the wheel to the ground, ``f_wheel = −c_gnd ż_u``.
- Ahmadian, M., Pare, C. A. (2000) "A quarter-car experimental analysis of alternative
  semiactive control methods", J. Intell. Mater. Syst. Struct. 11(8):604–612: the hybrid,
  a blend ``α`` of skyhook and groundhook.
- Savaresi, S. M., Silani, E., Bittanti, S. (2005) "Acceleration-driven-damper (ADD): an optimal
  control algorithm for comfort-oriented semiactive suspensions", ASME J. Dyn. Syst. Meas.
  Control 127(2):218–229: two-state law on the sign of ``z̈_s (ż_s − ż_u)``.
- Seed 001 (Sohn et al. 2004) Sect. 5 compares its LQG with "a conventional semi-active
  suspension system (skyhook control)" without stating the law or a gain; the conventional one is
  Karnopp's continuous skyhook, realised as seed 001 realises any desired force: the CVD's
  "transformation algorithm" (Sect. 4.5) turns the desired force and the strut velocity into a
  valve current, saturating by eq (55). :func:`conventional_skyhook` builds exactly that on
  ``suspension/Macpherson-v0`` (``action_mode="force"``, the env applies eq (55)).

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

Output
------
``action_mode="damping"``: the two-state laws command ``c_max`` or ``c_min`` (action ±1; on the
Macpherson CVD the hardest or softest curve, ``h = 1`` or ``0``); the continuous laws compute the
coefficient themselves, ``c = clip(−f / v_rel, c_min, c_max)`` where ``f v_rel < 0`` and ``c_min``
otherwise (the clipped-optimal realisation; on the CVD the hardness putting the force nearest
``f`` between the Table 3 curves). ``action_mode="force"``: the desired force (two-state laws:
``−c v_rel``; continuous laws: ``f``), which the env projects by its passivity rule.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

import suspension_env
from baselines.base import Controller, spec_of, suspension_env_of
from suspension_env.devices import SemiActiveDamperParams
from suspension_env.plants import full_car, macpherson
from suspension_env.rollout import ConstantPolicy, rollout

Array = np.ndarray

TRACTOR, MACPHERSON, QUARTER_CAR, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR, FULL_CAR_SEMI_ACTIVE = (
    suspension_env.ENV_IDS)
ACTIVE_IDS = (QUARTER_CAR, FULL_CAR)
SEMI_ACTIVE_IDS = (TRACTOR, MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)
#: Semi-active envs whose damper stands on a wheel (groundhook and hybrid need one; the
#: tractor's rear mount stands on the 2.5 t tractor body, not on a wheel).
WHEEL_IDS = (MACPHERSON, QUARTER_CAR_SEMI_ACTIVE, FULL_CAR_SEMI_ACTIVE)

#: Training seeds: controllers are tuned on ``reset(seed=s)`` for these (DESIGN.md, "Training
#: roads are drawn from reset(seed=…)"); the evaluation suites use seeds from
#: :data:`EVALUATION_SEED_START` up, so no tuned setting has seen an evaluation road.
TRAINING_SEEDS = tuple(range(10))
#: First seed of the evaluation range; tuning refuses seeds from here up.
EVALUATION_SEED_START = 10_000

#: Hz, corner of the leaky integrator turning body acceleration into body velocity,
#: ``H(s) = 1 / (s + 2π f_c)``. Assumption: 0.2 Hz sits a factor 5–7 under the body modes of the
#: cars (1.2–1.4 Hz: seed 002 Table 1, seed 001 Table 1), where it leads the phase by
#: atan(0.2/1.3) ≈ 9° and keeps 99 % of the gain, while it bounds the drift of an integrated
#: accelerometer: white noise of σ_a = 0.021 m/s² per 0.01 s sample (sensors.py) gives
#: σ_v = σ_a √(dt / (2 ω_c)) ≈ 1.3 mm/s, and road undulations below 0.2 Hz (wavelengths over
#: 80 m at 60 km/h), which the body simply follows, are not fought by the skyhook. Measured on
#: the training seeds 0–9 (default random roads, sensors, damping mode; a_w over the
#: physics-rate record), the continuous skyhook's mean a_w on QuarterCarSemiActive-v0 is
#: 1.67 / 1.54 / 1.26 / 1.22 m/s² at 0.05 / 0.1 / 0.2 / 0.4 Hz (FullCarSemiActive-v0: 0.82 /
#: 0.76 / 0.62 / 0.61): most of the gain is reached at 0.2 Hz, with half the phase lead of
#: 0.4 Hz.
LEAKY_INTEGRATOR_CORNER_HZ = 0.2

#: Blend of the hybrid law (1 = skyhook, 0 = groundhook). Assumption: equal weights, the middle
#: of the range Ahmadian & Pare (2000) sweep.
HYBRID_ALPHA = 0.5


def env_id_of(env: Any) -> str:
    """The registered id of a suspension-env environment (single or vector, wrapped or not)."""
    return suspension_env_of(env).env_id


# ============================================================================== state signals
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

    Built from the env's ``linear_model`` (named outputs) and its state names, per plant:

    - quarter car (seed 002 eq 4): ``vel_s``, ``vel_u``, ``stroke_rate`` outputs;
    - full car (seed 002 eqs 13, 38): stroke rate = rate of ``stroke_i``, wheel velocity = rate of
      ``tire_defl_i`` (+ road), body corner velocity = their sum (``z_si = stroke_i + z_ui``);
    - tractor (seed 000 eqs 23–27): cabin rear corner velocity ``x4 = ż_cr``, stroke rate = rate of
      ``defl_rear = x2``, the body under the mount ``ż_br = x4 − ẋ2``;
    - Macpherson (seed 001 eqs 1–2): ``z_s_dot``; wheel velocity = rate of ``tire_defl``; strut
      velocity = rate of ``stroke`` (linearised; :class:`StateObserver` uses the exact geometry).
    """
    spec = spec_of(env)
    model = spec.linear_model
    states = list(spec.state_names)
    n, k = len(states), spec.n_actuators
    A, B = np.asarray(model.A), np.asarray(model.B)
    B_u, B_r = B[:, :k], B[:, k:]

    def unit(name: str) -> Array:
        return np.eye(n)[states.index(name)]

    if spec.plant == "quarter_car":
        sprung, _ = _rows(model, ["vel_s"])
        unsprung, _ = _rows(model, ["vel_u"])
        rate, _ = _rows(model, ["stroke_rate"])
    elif spec.plant == "full_car":
        rate = _rate_rows(model, [f"stroke_{c}" for c in full_car.CORNERS], k)
        unsprung = _rate_rows(model, [f"tire_defl_{c}" for c in full_car.CORNERS], k)
        sprung = rate + unsprung
    elif spec.plant == "tractor":
        sprung = unit("x4")[None]
        rate = _rate_rows(model, ["defl_rear"], k)
        unsprung = sprung - rate
    else:
        sprung = unit("z_s_dot")[None]
        unsprung = _rate_rows(model, ["tire_defl"], k)
        rate = _rate_rows(model, ["stroke"], k)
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

    The body accelerometer (seed 002 eq 23, seed 001 Sect. 1) passes through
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
        if spec.plant == "full_car":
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


def _observer_available(env_id: str, observation: str) -> set[str]:
    """Signals an observer offers on ``env_id`` (without building an env)."""
    if observation == "state":
        return {"v_s", "v_u", "v_rel"} | (set() if env_id == MACPHERSON else {"acc"})
    return {TRACTOR: set(), MACPHERSON: {"v_s"},
            QUARTER_CAR_SEMI_ACTIVE: {"v_s", "v_u", "v_rel", "acc"},
            FULL_CAR_SEMI_ACTIVE: {"v_s", "v_u", "v_rel"}}.get(env_id, set())


# ================================================================================== hardware
class SemiActiveHardware:
    """The env's controllable damper, for turning physical commands into actions.

    A thin front of the env's action map (:mod:`suspension_env.action_maps`, the arithmetic the
    env applies): coefficient dampers (:class:`~suspension_env.action_maps.CoefficientMap`,
    seed 000 eqs 30–31) and seed 001's CVD (:class:`~suspension_env.action_maps.HardnessMap`,
    Table 3 curves, eq 55; hardness ``h = (a + 1)/2``).
    """

    def __init__(self, env: Any) -> None:
        self.map = spec_of(env).action_map
        self.mode = self.map.mode
        self.force_ref_n = float(self.map.force_scale_n)
        self.damper: SemiActiveDamperParams | None = getattr(self.map, "damper", None)

    def two_state(self, hard: Array, v_rel: Array) -> Array:
        """Action for the hardest (``hard`` true) or softest setting."""
        return self.map.two_state_action(hard, v_rel)

    def force(self, f_des: Array, v_rel: Array | None) -> Array:
        """Action asking for the desired force ``f_des`` (N) at stroke rate ``v_rel`` (m/s).

        Force mode: ``f_des / force_ref`` (the env projects it; ``v_rel`` may be ``None``).
        Damping mode: the clipped-optimal coefficient ``clip(−f/v, c_min, c_max)`` where the force
        dissipates (``f v < 0``, ``|v| > v_eps``), else ``c_min``; on the CVD the hardness whose
        force between the soft and hard curves is nearest ``f`` (``h = 0`` if it would inject).
        """
        return self.map.action_for_force(f_des, v_rel)

    def realised_coefficient(self, action: Array, v_rel: Array, c_prev: Array) -> Array:
        """Coefficient (N·s/m) the env applies for ``action`` (no valve lag/delay assumed).

        Damping mode: the log map; force mode: the env's passivity rule
        (:func:`~suspension_env.action_maps.semi_active_coefficient`, seed 000 eq 31, ``c_prev``
        the previous target).
        """
        return self.map.realised_coefficient(action, v_rel, c_prev)


# ============================================================================ the controllers
class _ClassicController(Controller):
    """The classic laws share their applicability rules (``env_ids``, ``_supports``)."""

    env_ids: ClassVar[tuple[str, ...]] = ()


class Passive(_ClassicController):
    """The passive car: ``u = 0`` on the active cars (DESIGN.md reference: passive spring/damper).

    ``suspension/QuarterCar-v0`` and ``suspension/FullCar-v0`` keep their passive spring and
    damper of seed 002 Table 1 in parallel with the actuator; with ``u = 0`` the episode is the
    env's reference run (``reference_metrics()``).
    """

    name = "passive"
    action_modes = ("force",)
    env_ids = ACTIVE_IDS

    def act(self, observation: Array) -> Array:
        return np.zeros((observation.shape[0], self.n_actuators))


@dataclass(frozen=True)
class TuningResult:
    """A grid search of a constant damper on training roads.

    ``setting_name`` is ``"coefficient_n_s_m"`` (N·s/m) or ``"hardness"`` (CVD, 0 soft … 1 hard);
    ``mean_a_w`` (m/s², ISO 2631-1 Wk) and ``endstop_contacts`` (summed over the seeds) are per
    grid point; ``best`` the chosen setting.
    """

    env_id: str
    setting_name: str
    grid: tuple[float, ...]
    seeds: tuple[int, ...]
    mean_a_w: tuple[float, ...]
    endstop_contacts: tuple[int, ...]
    best: float


def _check_training_seeds(seeds: Sequence[int]) -> tuple[int, ...]:
    seeds = tuple(int(s) for s in seeds)
    if not seeds or any(s < 0 or s >= EVALUATION_SEED_START for s in seeds):
        raise ValueError(f"training seeds must be non-empty and in [0, {EVALUATION_SEED_START}) "
                         f"(the evaluation range starts there), got {seeds!r}")
    return seeds


#: Default grid of the constant-damper search: 17 equally spaced damping-mode actions, i.e.
#: coefficients in equal ratios (c_max/c_min)^(1/16) from c_min to c_max (≈ 18 % steps on the
#: cars, 32 % on the tractor), or CVD hardness in steps of 1/16.
CONSTANT_GRID_POINTS = 17


_TUNING_CACHE: dict[str, TuningResult] = {}


class ConstantDamper(_ClassicController):
    """The semi-active hardware held at one setting — the honest floor every controller must beat.

    DESIGN.md: "also report the semi-active hardware held at a constant coefficient, so the
    leaderboard shows what control adds beyond softer hardware". The setting is a coefficient
    ``coefficient`` (N·s/m, in the damper's ``[c_min, c_max]``) or, on the Macpherson CVD, a
    hardness ``hardness`` in [0, 1] (seed 001 Table 3 curves interpolated). Without one, the
    setting is tuned (:meth:`tune`) on :data:`TRAINING_SEEDS` of the env's own configuration
    (its roads and speeds; the default is the env's random roads) and cached per configuration.

    Damping mode only (a constant coefficient is a damping command); any observation.
    """

    name = "constant"
    action_modes = ("damping",)
    env_ids = SEMI_ACTIVE_IDS

    def __init__(self, env: Any, *, coefficient: float | None = None,
                 hardness: float | None = None,
                 seeds: Sequence[int] = TRAINING_SEEDS) -> None:
        super().__init__(env)
        cvd = self.env_id == MACPHERSON
        if coefficient is not None and hardness is not None:
            raise ValueError("give coefficient or hardness, not both")
        if cvd and coefficient is not None:
            raise ValueError("the Macpherson CVD is set by hardness in [0, 1], not coefficient")
        if not cvd and hardness is not None:
            raise ValueError(f"{self.env_id} has a coefficient damper: give coefficient (N·s/m)")
        if coefficient is None and hardness is None:
            result = self.tune(self.env_id, seeds=seeds, **self.spec.env_kwargs)
            setting = result.best
        else:
            setting = float(hardness if cvd else coefficient)
        if cvd:
            if not 0.0 <= setting <= 1.0 or not math.isfinite(setting):
                raise ValueError(f"hardness must lie in [0, 1], got {setting!r}")
            action = self.spec.action_map.action_for_setting(setting)
        else:
            p = self.spec.damper
            if not p.c_min <= setting <= p.c_max:
                raise ValueError(f"coefficient must lie in [c_min, c_max] = [{p.c_min}, "
                                 f"{p.c_max}] N·s/m, got {setting!r}")
            action = float(self.spec.action_map.action_for_setting(setting))
        self.setting = setting
        self._action = np.full(self.n_actuators, action)

    def act(self, observation: Array) -> Array:
        return np.tile(self._action, (observation.shape[0], 1))

    @classmethod
    def tune(cls, env_id: str, *, grid: Sequence[float] | None = None,
             seeds: Sequence[int] = TRAINING_SEEDS, **env_kwargs: Any) -> TuningResult:
        """Pick the setting with the lowest mean ISO 2631 a_w and no end-stop contact.

        Every grid point (coefficients in N·s/m, or CVD hardness; default
        :data:`CONSTANT_GRID_POINTS` equal steps of the damping action) runs on every training
        seed (default roads of ``env_id`` with ``env_kwargs``) in one vector env. Among the
        settings without any end-stop contact on any seed the lowest mean a_w wins; if every
        setting hits the stops, the fewest contacts, then the lowest a_w. Deterministic: the same
        seeds give the same choice. Results are cached per arguments.
        """
        if env_id not in cls.env_ids:
            raise ValueError(f"constant applies to {list(cls.env_ids)}, got {env_id!r}")
        seeds = _check_training_seeds(seeds)
        env_kwargs = {**env_kwargs, "action_mode": "damping", "observation": "state"}
        key = repr((env_id, None if grid is None else tuple(grid), seeds, sorted(
            env_kwargs.items())))
        if key in _TUNING_CACHE:
            return _TUNING_CACHE[key]
        actions = np.linspace(-1.0, 1.0, CONSTANT_GRID_POINTS)
        n_settings = len(actions) if grid is None else len(grid)
        envs = gym.make_vec(env_id, num_envs=n_settings * len(seeds),
                            vectorization_mode="vector_entry_point", **env_kwargs)
        try:
            spec = spec_of(envs)
            action_map = spec.action_map
            cvd = env_id == MACPHERSON
            if grid is None:
                settings = action_map.setting_for_action(actions)
            else:
                settings = np.asarray(grid, dtype=float)
                actions = action_map.action_for_setting(settings)
                if np.any(np.abs(actions) > 1.0 + 1e-12):
                    raise ValueError(f"grid outside the damper's range: {list(grid)!r}")
            row_actions = np.repeat(actions, len(seeds))[:, None] * np.ones(
                (1, spec.n_actuators))
            info = rollout(envs, ConstantPolicy(row_actions),
                           seed=[s for _ in range(n_settings) for s in seeds]).info
            a_w = info["metrics"]["a_w"].reshape(n_settings, len(seeds)).mean(axis=1)
            contacts = info["metrics"]["endstop_contacts"].reshape(n_settings, len(seeds)).sum(
                axis=1).astype(int)
        finally:
            envs.close()
        order = np.lexsort((a_w, contacts))  # fewest contacts first, then lowest a_w
        result = TuningResult(
            env_id=env_id, setting_name="hardness" if cvd else "coefficient_n_s_m",
            grid=tuple(float(s) for s in settings), seeds=seeds,
            mean_a_w=tuple(float(v) for v in a_w),
            endstop_contacts=tuple(int(v) for v in contacts), best=float(settings[order[0]]))
        _TUNING_CACHE[key] = result
        return result


class _SemiActiveLaw(_ClassicController):
    """A semi-active law on (v_s, v_u, v_rel, a_s) from a state or a sensor observer."""

    env_ids = SEMI_ACTIVE_IDS
    #: Signals the law needs in both action modes, and in damping mode only.
    requires: ClassVar[frozenset[str]] = frozenset()
    requires_damping: ClassVar[frozenset[str]] = frozenset()

    @classmethod
    def _supports(cls, env_id: str, observation: str, action_mode: str) -> bool:
        need = cls.requires | (cls.requires_damping if action_mode == "damping" else set())
        return need <= _observer_available(env_id, observation)

    def __init__(self, env: Any) -> None:
        super().__init__(env)
        self.hardware = SemiActiveHardware(self.env)
        self.observer = (StateObserver(self.env) if self.spec.observation == "state"
                         else SensorObserver(self.env))

    def _allocate(self, n: int) -> None:
        self.observer.allocate(n)

    def _reset_rows(self, rows: Array) -> None:
        self.observer.reset_rows(rows)


class _TwoStateLaw(_SemiActiveLaw):
    """``c_max`` when the switching function is positive, else ``c_min``."""

    requires = frozenset({"v_rel"})

    def switch(self, sig: dict[str, Array], obs: Array) -> Array:
        raise NotImplementedError

    def act(self, observation: Array) -> Array:
        sig = self.observer(observation)
        return self.hardware.two_state(self.switch(sig, observation) > 0, sig["v_rel"])


class SkyhookOnOff(_TwoStateLaw):
    """Two-state skyhook: ``c_max`` if ``v_s v_rel > 0``, else ``c_min``.

    The damper force ``−c v_rel`` opposes the body velocity exactly when ``v_s v_rel > 0``; there
    it is made as large as possible, elsewhere as small (Karnopp et al. 1974's switching
    condition with the two extreme settings). Force mode: ``f = −c v_rel``.
    """

    name = "skyhook_on_off"
    requires = frozenset({"v_s", "v_rel"})

    def switch(self, sig: dict[str, Array], obs: Array) -> Array:
        return sig["v_s"] * sig["v_rel"]


class AccelerationDrivenDamper(_TwoStateLaw):
    """ADD (Savaresi et al. 2005): ``c_max`` if ``a_s v_rel > 0``, else ``c_min``.

    ``a_s`` is the sprung acceleration at the damper: the body accelerometer (quarter car,
    sensors) or, from the state, ``S (A x + B f)`` with the damper force ``f = −c v_rel`` of the
    coefficient in force — tracked per row from the commands (the env's own rules, no valve lag
    assumed; the env starts at the mid-range coefficient). Not on the Macpherson strut (its
    ``z̈_s`` depends on the unobserved road, eq 1) nor on the full car's sensors (no corner
    accelerometers).
    """

    name = "add"
    requires = frozenset({"acc", "v_rel"})

    def _allocate(self, n: int) -> None:
        super()._allocate(n)
        p = self.hardware.damper
        self._c = np.full((n, self.n_actuators), math.sqrt(p.c_min * p.c_max))

    def _reset_rows(self, rows: Array) -> None:
        super()._reset_rows(rows)
        p = self.hardware.damper
        self._c[rows] = math.sqrt(p.c_min * p.c_max)  # the env device's c_initial (definitions)

    def act(self, observation: Array) -> Array:
        sig = self.observer(observation)
        v = sig["v_rel"]
        if isinstance(self.observer, StateObserver):
            acc = self.observer.acceleration(observation, -self._c * v)
        else:
            acc = sig["acc"]
        action = self.hardware.two_state(acc * v > 0, v)
        self._c = self.hardware.realised_coefficient(action, v, self._c)
        return action


class _ContinuousLaw(_SemiActiveLaw):
    """A desired force, realised by :meth:`SemiActiveHardware.force`."""

    requires_damping = frozenset({"v_rel"})

    def desired_force(self, sig: dict[str, Array]) -> Array:
        raise NotImplementedError

    def act(self, observation: Array) -> Array:
        sig = self.observer(observation)
        return self.hardware.force(self.desired_force(sig), sig.get("v_rel"))

    @staticmethod
    def _check_gain(name: str, value: float) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not (
                math.isfinite(value) and value >= 0):
            raise ValueError(f"{name} must be a finite number >= 0 (N·s/m), got {value!r}")
        return float(value)


def default_gain(env: Any) -> float:
    """Default gain (N·s/m) of the continuous laws: the hardest low-speed damping the device has.

    Coefficient dampers: ``c_max`` (passenger car 7000 N·s/m, damping ratio 0.85 of the seed 002
    quarter-car body mode; tractor 13 354 N·s/m, see ``tractor_rear_damper``). The Macpherson CVD:
    the hard Table 3 curve's compression slope at zero velocity, 6700 N·s/m (the extension one is
    8500). Assumption: with a gain at the hardware's limit the law follows the skyhook force
    wherever the device can produce it, which is Karnopp's intent; gains tuned otherwise can be
    passed explicitly. Sensitivity measured on QuarterCarSemiActive-v0 (state, damping mode,
    training seeds 0–9, default random roads; a_w over the physics-rate record): mean a_w
    1.02 / 1.02 / 1.04 / 1.21 m/s² at c_sky = 3000 / 5000 / 7000 / 20 000 N·s/m, with
    end-stop contacts below 5000 (1 at 3000, 9 at 1000); the tuned constant damper scores 1.29
    there.
    """
    spec = spec_of(env)
    if spec.device == "cvd":
        return 6700.0  # N·s/m, seed 001 Table 3, −0.1 < Δl̇ < 0: 6700 Δl̇ + … (hard curve)
    return float(spec.damper.c_max)


class Skyhook(_ContinuousLaw):
    """Continuous skyhook (Karnopp et al. 1974): ``f = −c_sky v_s`` where the damper can dissipate
    it, clipped to its range; softest setting elsewhere.

    Damping mode: ``c = clip(c_sky v_s / v_rel, c_min, c_max)`` if ``v_s v_rel > 0`` else ``c_min``
    (CVD: the hardness nearest the force). Force mode: ``f = −c_sky v_s`` (the env projects it).
    ``c_sky`` (N·s/m) defaults to :func:`default_gain`.
    """

    name = "skyhook"
    requires = frozenset({"v_s"})

    def __init__(self, env: Any, *, c_sky: float | None = None) -> None:
        super().__init__(env)
        self.c_sky = self._check_gain("c_sky", default_gain(self.env) if c_sky is None
                                      else c_sky)

    def desired_force(self, sig: dict[str, Array]) -> Array:
        return -self.c_sky * sig["v_s"]


class Groundhook(_ContinuousLaw):
    """Continuous groundhook (Valášek et al. 1997): the wheel hooked to the road,
    ``f_wheel = −c_gnd v_u``, i.e. a sprung-side force ``f = +c_gnd v_u``, clipped as
    :class:`Skyhook`. Favours road holding over comfort. ``c_gnd`` defaults to
    :func:`default_gain`.
    """

    name = "groundhook"
    env_ids = WHEEL_IDS
    requires = frozenset({"v_u"})

    def __init__(self, env: Any, *, c_gnd: float | None = None) -> None:
        super().__init__(env)
        self.c_gnd = self._check_gain("c_gnd", default_gain(self.env) if c_gnd is None
                                      else c_gnd)

    def desired_force(self, sig: dict[str, Array]) -> Array:
        return self.c_gnd * sig["v_u"]


class Hybrid(_ContinuousLaw):
    """Hybrid skyhook–groundhook (Ahmadian & Pare 2000): a blend of the two *gated* laws,
    ``f = α f_sky + (1 − α) f_gnd`` with ``f_sky = −c_hyb v_s`` where ``v_s v_rel > 0`` (else 0)
    and ``f_gnd = +c_hyb v_u`` where ``v_u v_rel < 0`` (else 0), realised as :class:`Skyhook`.

    Each gated part dissipates wherever it acts, so their blend does too. (The ungated blend
    ``−c (α v_s − (1 − α) v_u)`` would be no control law at α = ½: ``−(c/2) v_rel``, a passive
    damper.) ``alpha`` in [0, 1] (1: skyhook, 0: groundhook; default :data:`HYBRID_ALPHA`),
    ``c_hyb`` (N·s/m) defaults to :func:`default_gain`. Needs ``v_rel`` in both action modes.
    """

    name = "hybrid"
    env_ids = WHEEL_IDS
    requires = frozenset({"v_s", "v_u", "v_rel"})

    def __init__(self, env: Any, *, c_hyb: float | None = None,
                 alpha: float = HYBRID_ALPHA) -> None:
        super().__init__(env)
        self.c_hyb = self._check_gain("c_hyb", default_gain(self.env) if c_hyb is None
                                      else c_hyb)
        if isinstance(alpha, bool) or not isinstance(alpha, int | float) or not 0 <= alpha <= 1:
            raise ValueError(f"alpha must lie in [0, 1], got {alpha!r}")
        self.alpha = float(alpha)

    def desired_force(self, sig: dict[str, Array]) -> Array:
        v_s, v_u, v = sig["v_s"], sig["v_u"], sig["v_rel"]
        f_sky = np.where(v_s * v > 0, -self.c_hyb * v_s, 0.0)
        f_gnd = np.where(v_u * v < 0, self.c_hyb * v_u, 0.0)
        return self.alpha * f_sky + (1.0 - self.alpha) * f_gnd


def conventional_skyhook(env: Any, *, c_sky: float | None = None) -> Skyhook:
    """Seed 001's "conventional skyhook" on ``suspension/Macpherson-v0`` (Sect. 5, Fig. 8(b)).

    Seed 001 names the comparison without stating its law or gain; the conventional law is
    Karnopp's ``f = −c_sky ż_s``, and seed 001 realises every desired force through the CVD's
    transformation block with the saturation of eq (55) (Sect. 4.4–4.5) — i.e. the env in
    ``action_mode="force"``. With its one accelerometer (``observation="sensors"``) the body
    velocity comes from the leaky integrator; with ``observation="state"`` from ``z_s_dot``.
    """
    inner = suspension_env_of(env)
    spec = inner.controller_spec
    if spec.env_id != MACPHERSON or spec.action_mode != "force":
        raise ValueError("conventional_skyhook drives suspension/Macpherson-v0 with "
                         "action_mode='force' (seed 001 eq 55 realises the desired force)")
    return Skyhook(inner, c_sky=c_sky)


#: Every controller of this module, by registry name.
CONTROLLERS: dict[str, type[_ClassicController]] = {
    cls.name: cls for cls in (Passive, ConstantDamper, SkyhookOnOff, Skyhook, Groundhook, Hybrid,
                              AccelerationDrivenDamper)
}


def applicable(env_id: str, observation: str = "sensors",
               action_mode: str | None = None) -> list[str]:
    """Names of the controllers of this module that can drive ``env_id`` in that configuration."""
    return [name for name, cls in CONTROLLERS.items()
            if cls.applies_to(env_id, observation, action_mode)]


__all__ = [
    "ACTIVE_IDS", "CONTROLLERS", "EVALUATION_SEED_START", "HYBRID_ALPHA",
    "LEAKY_INTEGRATOR_CORNER_HZ", "SEMI_ACTIVE_IDS", "TRAINING_SEEDS", "WHEEL_IDS",
    "AccelerationDrivenDamper", "ConstantDamper", "Groundhook", "Hybrid", "Passive",
    "SemiActiveHardware", "SensorObserver", "Skyhook", "SkyhookOnOff", "StateObserver",
    "TuningResult", "VelocityRows", "applicable", "conventional_skyhook", "default_gain",
    "env_id_of", "leaky_integrator_coefficients", "velocity_rows",
]
