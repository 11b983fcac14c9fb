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
  generators", ASME J. Eng. Ind. 96(2):619–626 (Sohn et al. 2004 ref. [7]): the skyhook damper, a
  damper to an inertial frame, ``f = −c_sky ż_s``, and its semi-active realisation, which follows
  the skyhook force when the damper can dissipate it (``ż_s (ż_s − ż_u) > 0``) and goes as soft as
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
- Sohn et al. (2004) Sect. 5 compares its LQG with "a conventional semi-active
  suspension system (skyhook control)" without stating the law or a gain; the conventional one is
  Karnopp's continuous skyhook, realised as Sohn et al. 2004 realises any desired force: the CVD's
  "transformation algorithm" (Sect. 4.5) turns the desired force and the strut velocity into a
  valve current, saturating by eq (55). :func:`conventional_skyhook` builds exactly that on
  ``suspension/Macpherson-v0`` (``action_mode="force"``, the env applies eq (55)).

Signals
-------
From :mod:`baselines.observers`: the state (:class:`~baselines.observers.StateObserver`) or what
a car measures (:class:`~baselines.observers.SensorObserver`); where neither gives a law its
signals, the law does not apply. The constant damper's tuning is in :mod:`baselines.tuning`.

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
from typing import Any, ClassVar

import numpy as np

from baselines.base import Controller, damper_of, spec_of, suspension_env_of
from baselines.env_ids import (  # re-exported: the shipped ids by hardware
    ACTIVE_IDS,
    FULL_CAR,
    FULL_CAR_SEMI_ACTIVE,
    MACPHERSON,
    QUARTER_CAR,
    QUARTER_CAR_SEMI_ACTIVE,
    SEMI_ACTIVE_IDS,
    TRACTOR,
    WHEEL_IDS,
)
from baselines.observers import (
    LEAKY_INTEGRATOR_CORNER_HZ,
    SensorObserver,
    StateObserver,
    VelocityRows,
    leaky_integrator_coefficients,
    observer_available,
    velocity_rows,
)
from baselines.tuning import (
    CONSTANT_GRID_POINTS,
    EVALUATION_SEED_START,
    TUNING_SEEDS,
    TuningResult,
    tune_constant,
)
from suspension_env.devices import SemiActiveDamperParams
from suspension_env.envs.spec import ControllerSpec

Array = np.ndarray

#: Blend of the hybrid law (1 = skyhook, 0 = groundhook). Assumption: equal weights, the middle
#: of the range Ahmadian & Pare (2000) sweep.
HYBRID_ALPHA = 0.5


def env_id_of(env: Any) -> str:
    """The registered id of a suspension-env environment (single or vector, wrapped or not)."""
    return suspension_env_of(env).env_id


# ================================================================================== hardware
class SemiActiveHardware:
    """The env's controllable damper, for turning physical commands into actions.

    A thin front of the env's action map (:mod:`suspension_env.action_maps`, the arithmetic the
    env applies): coefficient dampers (:class:`~suspension_env.action_maps.CoefficientMap`,
    Ahn et al. 2023 eqs 30–31) and Sohn et al. 2004's CVD
    (:class:`~suspension_env.action_maps.HardnessMap`, Table 3 curves, eq 55; hardness
    ``h = (a + 1)/2``).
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
        (:func:`~suspension_env.action_maps.semi_active_coefficient`, Ahn et al. 2023 eq 31,
        ``c_prev`` the previous target).
        """
        return self.map.realised_coefficient(action, v_rel, c_prev)


# ============================================================================ the controllers
#: Devices of a semi-active (dissipative) setting: Ahn et al. 2023's damper and Sohn et al. 2004's
#: CVD.
SEMI_ACTIVE_DEVICES = ("semi_active", "cvd")
#: Plants whose controlled device does not stand on a wheel (the tractor's rear cabin mount
#: stands on the 2.5 t tractor body): groundhook and hybrid, which hook the wheel to the road,
#: do not apply there.
OFF_WHEEL_PLANTS = ("tractor",)


class _ClassicController(Controller):
    """The classic laws decide where they apply from the env's spec (``_supports``): its
    device kind, plant kind and the signals its observation offers — not from a list of ids."""

    #: ``ControllerSpec.device`` values the law commands.
    devices: ClassVar[tuple[str, ...]] = SEMI_ACTIVE_DEVICES

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return spec.device in cls.devices

    @classmethod
    def designed_for(cls) -> str:
        return f"envs with a device in {list(cls.devices)}"


class Passive(_ClassicController):
    """The passive car: ``u = 0`` on the active cars (the reference hardware: passive
    spring/damper).

    ``suspension/QuarterCar-v0`` and ``suspension/FullCar-v0`` keep their passive spring and
    damper of Jeong et al. 2022 Table 1 in parallel with the actuator; with ``u = 0`` the episode is
    the env's reference run (``reference_metrics()``).
    """

    name = "passive"
    action_modes = ("force",)
    devices = ("active",)

    def act(self, observation: Array) -> Array:
        return np.zeros((observation.shape[0], self.n_actuators))


class ConstantDamper(_ClassicController):
    """The semi-active hardware held at one setting — the honest floor every controller must beat.

    The leaderboard reports the semi-active hardware held at a constant coefficient so that it
    shows what control adds beyond softer hardware. The setting is a coefficient
    ``coefficient`` (N·s/m, in the damper's ``[c_min, c_max]``) or, on the Macpherson CVD, a
    hardness ``hardness`` in [0, 1] (Sohn et al. 2004 Table 3 curves interpolated). Without one, the
    setting is tuned (:meth:`tune`) on :data:`~baselines.tuning.TUNING_SEEDS` of the env's own
    configuration (its roads and speeds; the default is the env's random roads) and cached per
    configuration; the leaderboard passes the one tuned on the default roads
    (:meth:`tuned_kwargs`).

    Damping mode only (a constant coefficient is a damping command); any observation.
    """

    name = "constant"
    action_modes = ("damping",)

    def __init__(self, env: Any, *, coefficient: float | None = None,
                 hardness: float | None = None,
                 seeds: Sequence[int] = TUNING_SEEDS) -> None:
        super().__init__(env)
        cvd = self.spec.device == "cvd"
        if coefficient is not None and hardness is not None:
            raise ValueError("give coefficient or hardness, not both")
        if cvd and coefficient is not None:
            raise ValueError("the Macpherson CVD is set by hardness in [0, 1], not coefficient")
        if not cvd and hardness is not None:
            raise ValueError(f"{self.env_id} has a coefficient damper: give coefficient (N·s/m)")
        given = hardness if hardness is not None else coefficient
        if given is None:
            result = self.tune(self.env_id, seeds=seeds, **self.spec.env_kwargs)
            setting = result.best
        else:
            setting = float(given)
        if cvd:
            if not 0.0 <= setting <= 1.0 or not math.isfinite(setting):
                raise ValueError(f"hardness must lie in [0, 1], got {setting!r}")
            action = self.spec.action_map.action_for_setting(setting)
        else:
            p = damper_of(self.spec)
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
             seeds: Sequence[int] = TUNING_SEEDS, **env_kwargs: Any) -> TuningResult:
        """The grid search of :func:`baselines.tuning.tune_constant` (its arguments)."""
        return tune_constant(env_id, grid=grid, seeds=seeds, **env_kwargs)

    @classmethod
    def tuned_kwargs(cls, env_id: str) -> dict[str, Any]:
        """The setting tuned once on ``env_id``'s default (random) training roads: an evaluation
        suite's scenarios must not tune it to their own road class."""
        result = cls.tune(env_id)
        name = "hardness" if result.setting_name == "hardness" else "coefficient"
        return {name: result.best}


class _SemiActiveLaw(_ClassicController):
    """A semi-active law on (v_s, v_u, v_rel, a_s) from a state or a sensor observer."""

    #: Signals the law needs in both action modes, and in damping mode only.
    requires: ClassVar[frozenset[str]] = frozenset()
    requires_damping: ClassVar[frozenset[str]] = frozenset()
    #: True for the laws that hook the wheel to the road (the device must stand on a wheel).
    needs_wheel: ClassVar[bool] = False

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        if not super()._supports(spec) or (cls.needs_wheel and spec.plant in OFF_WHEEL_PLANTS):
            return False
        need = cls.requires | (cls.requires_damping if spec.action_mode == "damping" else set())
        return need <= observer_available(spec)

    @classmethod
    def designed_for(cls) -> str:
        where = " standing on a wheel" if cls.needs_wheel else ""
        return (f"envs with a device in {list(cls.devices)}{where} whose observation gives "
                f"{sorted(cls.requires)}")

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
        p = damper_of(self.spec)
        self._c = np.full((n, self.n_actuators), math.sqrt(p.c_min * p.c_max))

    def _reset_rows(self, rows: Array) -> None:
        super()._reset_rows(rows)
        p = damper_of(self.spec)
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

    Coefficient dampers: ``c_max`` (passenger car 7000 N·s/m, damping ratio 0.85 of the Jeong et al.
    2022 quarter-car body mode; tractor 13 354 N·s/m, see ``tractor_rear_damper``). The Macpherson
    CVD: the hard Table 3 curve's compression slope at zero velocity, 6700 N·s/m (the extension one
    is 8500). Assumption: with a gain at the hardware's limit the law follows the skyhook force
    wherever the device can produce it, which is Karnopp's intent; gains tuned otherwise can be
    passed explicitly. Sensitivity measured on QuarterCarSemiActive-v0 (state, damping mode,
    training seeds 0–9, default random roads; a_w over the physics-rate record): mean a_w
    1.02 / 1.02 / 1.04 / 1.21 m/s² at c_sky = 3000 / 5000 / 7000 / 20 000 N·s/m, with
    end-stop contacts below 5000 (1 at 3000, 9 at 1000); the tuned constant damper scores 1.29
    there.
    """
    spec = spec_of(env)
    if spec.device == "cvd":
        return 6700.0  # N·s/m, Sohn et al. 2004 Table 3, −0.1 < Δl̇ < 0: 6700 Δl̇ + … (hard curve)
    return float(damper_of(spec).c_max)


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
    needs_wheel = True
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
    needs_wheel = True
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
    """Sohn et al. 2004's "conventional skyhook" on ``suspension/Macpherson-v0`` (Sect. 5, Fig.
    8(b)).

    Sohn et al. 2004 names the comparison without stating its law or gain; the conventional law is
    Karnopp's ``f = −c_sky ż_s``, and Sohn et al. 2004 realises every desired force through the
    CVD's transformation block with the saturation of eq (55) (Sect. 4.4–4.5) — i.e. the env in
    ``action_mode="force"``. With its one accelerometer (``observation="sensors"``) the body
    velocity comes from the leaky integrator; with ``observation="state"`` from ``z_s_dot``.
    """
    inner = suspension_env_of(env)
    spec = inner.controller_spec
    if spec.env_id != MACPHERSON or spec.action_mode != "force":
        raise ValueError("conventional_skyhook drives suspension/Macpherson-v0 with "
                         "action_mode='force' (Sohn et al. 2004 eq 55 realises the desired force)")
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
    "ACTIVE_IDS", "CONSTANT_GRID_POINTS", "CONTROLLERS", "EVALUATION_SEED_START", "FULL_CAR",
    "FULL_CAR_SEMI_ACTIVE", "HYBRID_ALPHA", "LEAKY_INTEGRATOR_CORNER_HZ", "MACPHERSON",
    "OFF_WHEEL_PLANTS", "QUARTER_CAR", "QUARTER_CAR_SEMI_ACTIVE", "SEMI_ACTIVE_DEVICES",
    "SEMI_ACTIVE_IDS", "TRACTOR", "TUNING_SEEDS", "WHEEL_IDS",
    "AccelerationDrivenDamper", "ConstantDamper", "Groundhook", "Hybrid", "Passive",
    "SemiActiveHardware", "SensorObserver", "Skyhook", "SkyhookOnOff", "StateObserver",
    "TuningResult", "VelocityRows", "applicable", "conventional_skyhook", "default_gain",
    "env_id_of", "leaky_integrator_coefficients", "velocity_rows",
]
