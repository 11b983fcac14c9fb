"""Plant definitions of the six registered environments: hardware, sensing, limits, scales.

Each constant carries its unit and source or the stated assumption behind it. The reward scales
``acc_ref_m_s2`` and the travel limits were measured on 10 s episodes (seeds 0–2, end-stops
removed); ``tests/test_env_calibration.py`` checks that they still hold: the mid-range constant
damper (``u = 0`` on the active cars) scores about −1 per step on class C, and the softest
damper reaches the end-stops on the roughest default class at the top speed.
"""

from __future__ import annotations

import dataclasses
import functools
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from suspension_env.action_maps import CoefficientMap, ForceMap, HardnessMap, damping_action
from suspension_env.constants import STANDARD_GRAVITY_M_S2
from suspension_env.devices import (
    CVD,
    ActiveActuator,
    CVDParams,
    Device,
    SemiActiveDamper,
    SemiActiveDamperParams,
    passenger_car_damper,
    tractor_rear_damper,
)
from suspension_env.envs.batched_plant import (
    BatchedPlant,
    LinearBatchedPlant,
    MacphersonBatchedPlant,
)
from suspension_env.envs.plant_definition import PlantDefinition
from suspension_env.plants import full_car, macpherson, quarter_car, tractor
from suspension_env.plants.state_space import state_space
from suspension_env.sensors import LVDT, Accelerometer, Gyroscope

if TYPE_CHECKING:
    import control

Array = np.ndarray


class _SemiActiveMixin(PlantDefinition):
    """A controllable damper per actuator (``action_mode`` ``"damping"`` or ``"force"``)."""

    action_modes: tuple[str, ...] = ("damping", "force")
    device_kind = "semi_active"  # ControllerSpec.device
    damper: SemiActiveDamperParams

    def make_device(self, hardware: str, num_envs: int) -> Device:
        n = self.n_actuators_
        if hardware != "controlled":
            return _no_force(num_envs, n)
        c, p = self.config, self.damper
        mid = (p.c_min * p.c_max) ** 0.5  # the neutral action's coefficient
        return SemiActiveDamper(p, num_envs=num_envs, n_actuators=n, lag_s=c.actuator_lag_s,
                                delay_s=c.actuator_delay_s, dt_s=c.control_dt, c_initial=mid)

    @functools.cached_property
    def action_map(self) -> CoefficientMap:
        return CoefficientMap(mode=self.config.action_mode, force_scale_n=self.force_ref_n,
                              damper=self.damper)

    def neutral_action(self) -> Array:
        return np.zeros(self.n_actuators_)

    @property
    def force_scale_n(self) -> float:
        return self.force_ref_n

    def action_for_coefficient(self, c: Array) -> Array:
        """The ``"damping"`` action giving coefficient ``c`` (N·s/m): inverse of the log map."""
        return damping_action(c, self.damper)


class _ActiveMixin(PlantDefinition):
    """A force actuator per corner in parallel with the passive spring and damper."""

    action_modes: tuple[str, ...] = ("force",)
    device_kind = "active"  # ControllerSpec.device
    force_limit_n: float

    def make_device(self, hardware: str, num_envs: int) -> Device:
        n = self.n_actuators_
        if hardware != "controlled":
            return _no_force(num_envs, n)
        c = self.config
        return ActiveActuator(self.force_limit_n, num_envs=num_envs, n_actuators=n,
                              lag_s=c.actuator_lag_s, delay_s=c.actuator_delay_s,
                              dt_s=c.control_dt)

    @functools.cached_property
    def action_map(self) -> ForceMap:
        return ForceMap(force_scale_n=self.force_limit_n)

    def neutral_action(self) -> Array:
        return np.zeros(self.n_actuators_)

    @property
    def force_scale_n(self) -> float:
        return self.force_limit_n


def _no_force(num_envs: int, n: int) -> ActiveActuator:
    """The reference hardware's 'device' where all of it is inside the plant matrices."""
    return ActiveActuator(None, num_envs=num_envs, n_actuators=n)


# ------------------------------------------------------------------------------ tractor
class TractorDefinition(_SemiActiveMixin, PlantDefinition):
    """Ahn et al. 2023 tractor, rear semi-active cabin mount; reference: the rubber rear mount."""

    env_id = "suspension/TractorCabin-v0"
    reference_name = "the rubber rear mount (k_rr, c_rr, Table 2)"
    plant_name = "tractor"  # ControllerSpec.plant
    stroke_outputs = ("defl_rear",)
    # cabin rear corner x4 = ż_cr (eqs 23–27); the body under the mount ż_cr − ẋ2
    velocity_signals = MappingProxyType({
        "sprung": ((1.0, "state", ("x4",)),),
        "unsprung": ((1.0, "state", ("x4",)), (-1.0, "rate", ("defl_rear",)))})

    params_type = tractor.TractorParams
    damper = tractor_rear_damper(rule="hold")  # eq (31)
    random_road_classes = ("A", "B", "C", "D", "E")  # field work is rougher than the paper's A–C
    default_speed_kmh = (3.0, 10.0)  # Ahn et al. 2023 Figs 14–15 sweep
    n_actuators_ = 1
    #: Rear mount travel ± (m), the order of tractor cab suspensions (assumption); with it the
    #: softest damper (c_min) reaches the stops on class E at 10 km/h (max stroke 0.13 m without
    #: stops) while the mid-range one stays clear on class C at 6.5 km/h (0.011 m).
    travel_limit_m = 0.05
    #: End-stop rate (N/m): the mount bottoms out on rubber as stiff as the rubber rear mount
    #: (Table 2, k_rr).
    endstop_stiffness_n_m = tractor.TractorParams().k_rr
    #: m/s², RMS cabin acceleration of the mid-range damper on class C at 6.5 km/h (reward scale).
    acc_ref_m_s2 = 0.62
    acc_ref_speed_kmh = 6.5
    force_ref_n = 2000.0  # N, ≈ c_max × 0.15 m/s, the largest useful mount force
    n_noise = 1
    sensor_names = ("rear_deflection_m", "rear_deflection_rate_m_s")
    sensor_recipe = (("lvdt", "position", "stroke", 0, 0), ("lvdt", "rate", "stroke", 0, 0))

    @property
    def wheelbase_m(self) -> float:
        return self.params.wheelbase

    def make_plant(self, hardware: str, params: Any = None) -> BatchedPlant:
        mount: Literal["semi_active", "rubber"] = (
            "semi_active" if hardware == "controlled" else "rubber")
        return LinearBatchedPlant(
            tractor.state_matrices(params or self.params, mount), tractor.OUTPUTS,
            {"acc": ["acc"], "stroke": ["defl_rear"], "stroke_rate": ["rel_vel_rear"],
             "tire_defl": ["tire_defl_front", "tire_defl_rear"]},
            tractor.STATES, "velocity", self.config.physics_dt)

    def make_sensors(self, num_envs: int) -> dict[str, Any]:
        c = self.config
        return {"lvdt": LVDT(dt_s=c.control_dt, n_channels=num_envs,
                             noise_scale=c.sensor_noise)}

    def sensor_observation(self, sensors: dict[str, Any], sig: dict[str, Array],
                           noise: Array, mask: Array | None) -> Array:
        defl, rate = sensors["lvdt"].measure(sig["stroke"][:, 0], noise[:, 0], mask)
        return np.stack([defl, rate], axis=1)

    def linear_model(self) -> control.StateSpace:
        return tractor.linear_model(self.params, rear_mount="semi_active")

    def static_tire_loads(self) -> Array:
        return tractor.static_tire_loads(self.params)

    def mount_deflections(self, x: Array, sig: dict[str, Array]) -> tuple[Array, Array]:
        # The front rubber mount x1 and the controlled rear mount x2 (module doc of plants.tractor).
        return np.stack([x[:, 0], sig["stroke"][:, 0]], axis=1), np.array([False, True])

    def tire_stiffness(self) -> Array:
        return np.array([self.params.k_tf, self.params.k_tr])


# ---------------------------------------------------------------------------- Macpherson
class MacphersonDefinition(PlantDefinition):
    """Sohn et al. 2004 Macpherson strut with its CVD; reference: the passive damper c_p = 2000
    N·s/m."""

    env_id = "suspension/Macpherson-v0"
    benchmark_max_ratios = (10.0, 4.0)  # RK4 on the nonlinear strut
    reference_name = "the passive damper c_p = 2000 N·s/m (Sect. 6)"
    #: The CVD of Table 3 cannot match the passive damper in compression (386–600 N at −1 m/s
    #: against its 2000 N), so no controller of this device could be held to the passive car's
    #: end-stop contacts: the end-stop reference is the CVD at its hardest setting instead (h = 1,
    #: the firmest this car can be without control). Comfort stays compared with c_p.
    endstop_reference_setting = 1.0
    endstop_reference_name = "the CVD held at its hardest setting (h = 1, Table 3)"
    plant_name = "macpherson"
    stroke_outputs = ("stroke",)
    # the linearised strut (baselines.observers.StateObserver reads the exact geometry)
    velocity_signals = MappingProxyType({
        "sprung": ((1.0, "state", ("z_s_dot",)),),
        "unsprung": ((1.0, "rate", ("tire_defl",)),)})
    device_kind = "cvd"

    params_type = macpherson.MacphersonParams
    action_modes = ("damping", "force")
    random_road_classes = ("A", "B", "C", "D")  # public roads at 60 km/h
    default_speed_kmh = 60.0  # Sohn et al. 2004 Sect. 6
    n_actuators_ = 1
    cvd = CVDParams()  # Table 3's fit range of Sohn et al. 2004 Sect. 4.5 (±1.4 m/s)
    #: m, strut travel ±: the softest CVD setting reaches it on class D at 60 km/h (0.109 m
    #: without stops), the mid setting stays clear on class C (0.044 m).
    travel_limit_m = 0.09
    endstop_stiffness_n_m = 100_000.0  # N/m, a jounce bumper ≈ 6 × the coil spring (Table 1)
    acc_ref_m_s2 = 0.83  # m/s², RMS of the mid CVD setting on class C at 60 km/h
    force_ref_n = 3000.0  # N, ≈ the hard Table 3 curve at 0.4 m/s
    n_noise = 1
    sensor_names = ("body_acc_m_s2",)
    sensor_recipe = (("accelerometer", "value", "acc", 0, 0),)
    wheelbase_m = None
    #: Sohn et al. 2004's run (paved → unpaved → paved): the paper gives neither its road classes
    #: nor a strut travel. With the ±0.09 m travel, paved D / unpaved E keeps the passive damper off
    #: the end-stops but for a few contacts (2–10 per 30 s run, road seeds 0–4, 10 100, 20 000);
    #: E/F, nearer the published passive RMS, puts it on them 37–56 times per run.
    default_paved_unpaved_classes = ("D", "E")

    @classmethod
    def defaults(cls) -> dict[str, Any]:
        return {**super().defaults(), "paved_unpaved_classes": cls.default_paved_unpaved_classes}

    def make_plant(self, hardware: str, params: Any = None) -> BatchedPlant:
        return MacphersonBatchedPlant(params or self.params, self.config.physics_dt)

    def make_device(self, hardware: str, num_envs: int) -> Device:
        c = self.config
        if hardware == "controlled":
            return CVD(self.cvd, num_envs=num_envs, lag_s=c.actuator_lag_s,
                       delay_s=c.actuator_delay_s, dt_s=c.control_dt, h_initial=0.5)
        cp = self.params.c_passive
        return SemiActiveDamper(SemiActiveDamperParams(c_min=cp, c_max=cp), num_envs=num_envs)

    @functools.cached_property
    def action_map(self) -> HardnessMap:
        return HardnessMap(mode=self.config.action_mode, force_scale_n=self.force_ref_n,
                           cvd=self.cvd)

    def neutral_action(self) -> Array:
        return np.zeros(1)

    @property
    def force_scale_n(self) -> float:
        return self.force_ref_n

    def make_sensors(self, num_envs: int) -> dict[str, Any]:
        c = self.config
        return {"accelerometer": Accelerometer(dt_s=c.control_dt, n_channels=num_envs,
                                               noise_scale=c.sensor_noise)}

    def sensor_observation(self, sensors: dict[str, Any], sig: dict[str, Array],
                           noise: Array, mask: Array | None) -> Array:
        return sensors["accelerometer"].measure(sig["acc"], noise[:, 0])[:, None]

    def linear_model(self) -> control.StateSpace:
        return macpherson.linear_model(self.params)

    def static_tire_loads(self) -> Array:
        p = self.params
        return np.array([(p.m_s + p.m_u) * STANDARD_GRAVITY_M_S2])

    def tire_stiffness(self) -> Array:
        return np.array([self.params.k_t])


# ---------------------------------------------------------------------------- quarter car
class _QuarterCarBase(PlantDefinition):
    plant_name = "quarter_car"  # ControllerSpec.plant
    stroke_outputs = ("stroke",)
    velocity_signals = MappingProxyType({  # Jeong et al. 2022 eq 4's ż_s and ż_u
        "sprung": ((1.0, "output", ("vel_s",)),),
        "unsprung": ((1.0, "output", ("vel_u",)),)})
    params_type = quarter_car.QuarterCarParams
    random_road_classes = ("A", "B", "C", "D")  # public roads
    default_speed_kmh = (30.0, 90.0)
    n_actuators_ = 1
    #: m, ± suspension travel of a passenger car: the softest semi-active damper reaches it on
    #: class D at 90 km/h (0.17 m without stops), the mid-range one does not (0.087 m), nor the
    #: passive car (0.063 m).
    travel_limit_m = 0.10
    n_noise = 2
    sensor_names = ("body_acc_m_s2", "stroke_m", "stroke_rate_m_s")
    sensor_recipe = (("accelerometer", "value", "acc", 0, 0),
                     ("lvdt", "position", "stroke", 0, 1), ("lvdt", "rate", "stroke", 0, 1))
    wheelbase_m = None
    force_ref_n = 3000.0

    @property
    def endstop_stiffness_n_m(self) -> float:
        return 10.0 * self.params.k_s  # N/m, a bump stop ≈ 10 × the spring rate (assumption)

    def _matrices(self, hardware: str, params: Any = None) -> dict[str, Array]:
        return quarter_car.state_matrices(params or self.params)

    def make_plant(self, hardware: str, params: Any = None) -> BatchedPlant:
        return LinearBatchedPlant(
            self._matrices(hardware, params), quarter_car.OUTPUTS,
            {"acc": ["acc"], "stroke": ["stroke"], "stroke_rate": ["stroke_rate"],
             "tire_defl": ["tire_defl"]},
            quarter_car.STATES, "displacement", self.config.physics_dt)

    def make_sensors(self, num_envs: int) -> dict[str, Any]:
        c = self.config
        return {"accelerometer": Accelerometer(dt_s=c.control_dt, n_channels=num_envs,
                                               noise_scale=c.sensor_noise),
                "lvdt": LVDT(dt_s=c.control_dt, n_channels=num_envs, noise_scale=c.sensor_noise)}

    def sensor_observation(self, sensors: dict[str, Any], sig: dict[str, Array],
                           noise: Array, mask: Array | None) -> Array:
        acc = sensors["accelerometer"].measure(sig["acc"], noise[:, 0])
        stroke, rate = sensors["lvdt"].measure(sig["stroke"][:, 0], noise[:, 1], mask)
        return np.stack([acc, stroke, rate], axis=1)

    def linear_model(self) -> control.StateSpace:
        return state_space(self._matrices("controlled"), quarter_car.STATES, quarter_car.INPUTS,
                           quarter_car.OUTPUTS, "quarter_car")

    def static_tire_loads(self) -> Array:
        return np.array([quarter_car.static_tire_load(self.params)])

    def tire_stiffness(self) -> Array:
        return np.array([self.params.k_t])


class QuarterCarDefinition(_ActiveMixin, _QuarterCarBase):
    """Jeong et al. 2022 quarter car with an active force; reference: the passive car, u = 0."""

    env_id = "suspension/QuarterCar-v0"
    reference_name = "the passive car (u = 0)"

    #: N, actuator force limit (assumption: Jeong et al. 2022 assumes an ideal actuator; 3 kN is
    #: about the static corner load and the order of electro-hydraulic active suspension units).
    force_limit_n = 3000.0
    acc_ref_m_s2 = 1.60  # m/s², RMS of the passive car (u = 0) on class C at 60 km/h


class QuarterCarSemiActiveDefinition(_SemiActiveMixin, _QuarterCarBase):
    """Jeong et al. 2022 quarter car whose damper is semi-active; reference: the passive b_s
    damper."""

    env_id = "suspension/QuarterCarSemiActive-v0"
    reference_name = "the passive damper b_s (Table 1)"

    damper = passenger_car_damper(rule="clip")
    acc_ref_m_s2 = 1.34  # m/s², RMS of the mid-range damper on class C at 60 km/h

    def _matrices(self, hardware: str, params: Any = None) -> dict[str, Array]:
        params = params or self.params
        if hardware == "controlled":  # the controllable damper replaces b_s
            return quarter_car.state_matrices(dataclasses.replace(params, b_s=0.0))
        return quarter_car.state_matrices(params)


# ------------------------------------------------------------------------------- full car
_CORNER_OUTPUTS = {
    "stroke": [f"stroke_{c}" for c in full_car.CORNERS],
    "stroke_rate": [f"stroke_rate_{c}" for c in full_car.CORNERS],
    "tire_defl": [f"tire_defl_{c}" for c in full_car.CORNERS],
}


class _FullCarBase(PlantDefinition):
    plant_name = "full_car"  # ControllerSpec.plant
    stroke_outputs = tuple(_CORNER_OUTPUTS["stroke"])
    # the wheel: rate of tire_defl_i (+ road); the body corner z_si = stroke_i + z_ui (eq 13)
    velocity_signals = MappingProxyType({
        "unsprung": ((1.0, "rate", tuple(_CORNER_OUTPUTS["tire_defl"])),),
        "sprung": ((1.0, "rate", stroke_outputs),
                   (1.0, "rate", tuple(_CORNER_OUTPUTS["tire_defl"])))})
    params_type = full_car.FullCarParams
    random_road_classes = ("A", "B", "C", "D")
    default_speed_kmh = (30.0, 90.0)
    n_tracks = 2
    benchmark_max_ratios = (5.0, 4.0)  # four corners, two tracks
    # Two tracks at up to 90 km/h: the finer grid would take 117 MB at 1 024 rows; 6 samples per
    # shortest wave keep the ride band (≤ 1 cycle/m) within 1.1 % (roads.profile_dx_m).
    road_samples_per_wavelength = 6
    n_actuators_ = 4
    travel_limit_m = 0.10  # m, as for the quarter car (softest 0.15 m, mid 0.083 m on class D)
    n_noise = 1 + 4 + 2
    sensor_names = ("body_acc_m_s2", *(f"stroke_{c}_m" for c in full_car.CORNERS),
                    *(f"stroke_rate_{c}_m_s" for c in full_car.CORNERS),
                    "roll_rate_rad_s", "pitch_rate_rad_s")
    sensor_recipe = (("accelerometer", "value", "acc", 0, 0),
                     *(("lvdt", "position", "stroke", c, 1 + c) for c in range(4)),
                     *(("lvdt", "rate", "stroke", c, 1 + c) for c in range(4)),
                     *(("gyroscope", "value", "rates", c, 5 + c) for c in range(2)))
    force_ref_n = 3000.0

    @property
    def wheelbase_m(self) -> float:
        return self.params.wheelbase

    @property
    def endstop_stiffness_n_m(self) -> float:
        return 10.0 * float(np.mean(self.params.k_s))  # as for the quarter car

    def _matrices(self, hardware: str, params: Any = None) -> dict[str, Array]:
        return full_car.state_matrices(params or self.params)

    def make_plant(self, hardware: str, params: Any = None) -> BatchedPlant:
        return LinearBatchedPlant(
            self._matrices(hardware, params), full_car.OUTPUTS,
            {"acc": ["acc"], **_CORNER_OUTPUTS, "rates": ["roll_rate", "pitch_rate"]},
            full_car.STATES, "displacement", self.config.physics_dt)

    def make_sensors(self, num_envs: int) -> dict[str, Any]:
        c = self.config
        return {
            "accelerometer": Accelerometer(dt_s=c.control_dt, n_channels=num_envs,
                                           noise_scale=c.sensor_noise),
            "lvdt": LVDT(dt_s=c.control_dt, n_channels=(num_envs, 4), noise_scale=c.sensor_noise),
            "gyroscope": Gyroscope(dt_s=c.control_dt, n_channels=(num_envs, 2),
                                   noise_scale=c.sensor_noise),
        }

    def sensor_observation(self, sensors: dict[str, Any], sig: dict[str, Array],
                           noise: Array, mask: Array | None) -> Array:
        acc = sensors["accelerometer"].measure(sig["acc"], noise[:, 0])
        stroke, rate = sensors["lvdt"].measure(sig["stroke"], noise[:, 1:5], mask)
        rates = sensors["gyroscope"].measure(sig["rates"], noise[:, 5:7])
        return np.hstack([acc[:, None], stroke, rate, rates])

    def linear_model(self) -> control.StateSpace:
        return state_space(self._matrices("controlled"), full_car.STATES, full_car.INPUTS,
                           full_car.OUTPUTS, "full_car")

    def static_tire_loads(self) -> Array:
        return full_car.static_tire_loads(self.params)

    def tire_stiffness(self) -> Array:
        return self.params.k_t


class FullCarDefinition(_ActiveMixin, _FullCarBase):
    """Jeong et al. 2022 full car with four active forces; reference: the passive car, u = 0."""

    env_id = "suspension/FullCar-v0"
    reference_name = "the passive car (u = 0)"

    force_limit_n = 3000.0  # N per corner, as for the quarter car
    acc_ref_m_s2 = 0.80  # m/s², RMS of the passive car on class C at 60 km/h


class FullCarSemiActiveDefinition(_SemiActiveMixin, _FullCarBase):
    """Jeong et al. 2022 full car with four semi-active dampers; reference: the passive b_s
    dampers."""

    env_id = "suspension/FullCarSemiActive-v0"
    reference_name = "the passive dampers b_s (Table 1)"

    damper = passenger_car_damper(rule="clip")
    acc_ref_m_s2 = 0.73  # m/s², RMS of the mid-range dampers on class C at 60 km/h

    def _matrices(self, hardware: str, params: Any = None) -> dict[str, Array]:
        params = params or self.params
        if hardware == "controlled":
            no_damping = {f"b_s{i}": 0.0 for i in range(1, 5)}
            return full_car.state_matrices(dataclasses.replace(params, **no_damping))
        return full_car.state_matrices(params)

