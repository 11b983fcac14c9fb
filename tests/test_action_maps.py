"""The action maps (suspension_env.action_maps) and the device protocol (suspension_env.devices).

References: closed forms of the maps (log map end points and mid-range, h = (a + 1)/2), the force
a request realises on a fresh device (a controller's inverse map followed by the env's forward
map, checked against the desired force), each force law against its defining formula, and the
earlier public names of ``suspension_env.actuators``.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import suspension_env
from suspension_env import action_maps as am
from suspension_env import actuators, devices
from suspension_env.devices import (
    CVD,
    ActiveActuator,
    CVDParams,
    Device,
    SemiActiveDamper,
    cvd_force_bounds,
    passenger_car_damper,
    tractor_rear_damper,
)

CAR = passenger_car_damper()


def _velocities(rng: np.random.Generator, n: int) -> np.ndarray:
    v = rng.normal(0.0, 0.3, (n, 1))
    v[: n // 10] = 0.0
    return v


def test_log_map_end_points_mid_range_and_inverse():
    a = np.array([-1.0, 0.0, 1.0])
    c = am.damping_coefficient(a, CAR)
    np.testing.assert_allclose(c, [500.0, math.sqrt(500.0 * 7000.0), 7000.0], rtol=1e-14)
    # Equal action steps are equal ratios of damping.
    c4 = am.damping_coefficient(np.linspace(-1.0, 1.0, 5), CAR)
    np.testing.assert_allclose(c4[1:] / c4[:-1], (7000.0 / 500.0) ** 0.25, rtol=1e-13)
    np.testing.assert_allclose(am.damping_action(c, CAR), a, atol=1e-14)
    assert am.hardness_command(np.array([-1.0, 0.0, 1.0])).tolist() == [0.0, 0.5, 1.0]
    assert am.hardness_action(np.array([0.0, 0.5, 1.0])).tolist() == [-1.0, 0.0, 1.0]
    assert am.force_command(0.25, 3000.0) == 750.0 and am.force_action(750.0, 3000.0) == 0.25


def test_clipped_optimal_coefficient_closed_form():
    # Dissipative: c = −f/v inside the range, clipped outside; injecting or in the dead band:
    # c_min, whatever the damper's own rule (the tractor's is "hold").
    p = tractor_rear_damper()
    f = np.array([-200.0, -1e6, -1.0, 50.0, -10.0])
    v = np.array([0.2, 0.1, 0.1, 0.2, 1e-7])
    c = am.clipped_optimal_coefficient(f, v, p)
    np.testing.assert_array_equal(c, [1000.0, p.c_max, p.c_min, p.c_min, p.c_min])


@pytest.mark.parametrize("mode", ["damping", "force"])
@pytest.mark.parametrize("damper", [tractor_rear_damper(), passenger_car_damper()],
                         ids=["tractor", "car"])
def test_coefficient_request_realises_the_desired_force_where_feasible(mode, damper):
    """A controller's ``action_for_force`` applied by the env's ``apply`` gives the desired force
    wherever a coefficient in range produces it (the two directions share one arithmetic)."""
    rng = np.random.default_rng(0)
    n = 400
    v = _velocities(rng, n)
    c_wanted = np.exp(rng.uniform(np.log(damper.c_min), np.log(damper.c_max), (n, 1)))
    f_des = -c_wanted * v
    m = am.CoefficientMap(mode=mode, force_scale_n=20_000.0, damper=damper)
    action = m.action_for_force(f_des, v)
    assert np.all(np.abs(action) <= 1.0 + 1e-12)
    device = SemiActiveDamper(damper, num_envs=n)
    out, force_cmd = m.apply(device, action, v)
    moving = np.abs(v) > damper.v_eps
    np.testing.assert_allclose(out.force[moving], f_des[moving], rtol=1e-9)
    np.testing.assert_allclose(out.force, -out.setting * v, rtol=0, atol=0)
    np.testing.assert_allclose(m.realised_coefficient(action, v, device.previous_target),
                               out.setting, rtol=1e-12)
    if mode == "force":
        np.testing.assert_array_equal(force_cmd, action * 20_000.0)


@pytest.mark.parametrize("mode", ["damping", "force"])
def test_hardness_request_realises_the_desired_force_between_the_curves(mode):
    rng = np.random.default_rng(1)
    n = 400
    v = _velocities(rng, n)
    lo, hi = cvd_force_bounds(v)
    f_des = lo + rng.uniform(0.0, 1.0, (n, 1)) * (hi - lo)  # inside the Table 3 interval
    m = am.HardnessMap(mode=mode, force_scale_n=3000.0, cvd=CVDParams())
    device = CVD(num_envs=n, h_initial=0.5)
    out, _ = m.apply(device, m.action_for_force(f_des, v), v)
    defined = np.abs(hi - lo) > 1e-6
    np.testing.assert_allclose(out.force[defined], f_des[defined], rtol=1e-9, atol=1e-9)


def test_two_state_actions_are_the_extreme_settings():
    rng = np.random.default_rng(2)
    v = _velocities(rng, 50)
    hard = rng.random((50, 1)) < 0.5
    for damper in (tractor_rear_damper(), passenger_car_damper()):
        force_map = am.CoefficientMap(mode="force", force_scale_n=2000.0, damper=damper)
        want = -np.where(hard, damper.c_max, damper.c_min) * v / 2000.0
        np.testing.assert_allclose(force_map.two_state_action(hard, v), want, rtol=1e-15)
    cvd_force = am.HardnessMap(mode="force", force_scale_n=3000.0, cvd=CVDParams())
    full = CVD(num_envs=50, h_initial=1.0).force_at(v)
    none = CVD(num_envs=50, h_initial=0.0).force_at(v)
    np.testing.assert_allclose(cvd_force.two_state_action(hard, v) * 3000.0,
                               np.where(hard, full, none), rtol=1e-15)
    damping = am.HardnessMap(mode="damping", force_scale_n=3000.0, cvd=CVDParams())
    np.testing.assert_array_equal(damping.two_state_action(hard, v), np.where(hard, 1.0, -1.0))


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: am.CoefficientMap(mode="soft", force_scale_n=1.0, damper=CAR),
         r"CoefficientMap.mode must be one of \['damping', 'force'\]"),
        (lambda: am.HardnessMap(mode="damping", force_scale_n=0.0, cvd=CVDParams()),
         r"HardnessMap.force_scale_n must be a finite number > 0"),
        (lambda: am.ForceMap(mode="damping", force_scale_n=3000.0),
         r"ForceMap.mode must be one of \['force'\]"),
        (lambda: SemiActiveDamper(CAR).reset(c_initial=100.0),
         r"c_initial must lie in \[c_min, c_max\] = \[500.0, 7000.0\] N·s/m"),
        (lambda: CVD().reset(h_initial=-0.5), r"h_initial must lie in \[0.0, 1.0\]"),
    ],
)
def test_bad_maps_and_settings_raise_naming_the_parameter(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_maps_are_frozen():
    m = am.ForceMap(force_scale_n=3000.0)
    with pytest.raises(AttributeError):
        m.force_scale_n = 1.0  # type: ignore[misc]


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_every_env_device_follows_its_declared_force_law(env_id):
    """The core's devices (controlled and reference) implement the protocol, and the force law
    each declares (the law the compiled step applies) is the one its ``force_at`` computes."""
    env = gym.make(env_id)
    env.reset(seed=3)
    for _ in range(5):
        env.step(env.action_space.sample())
    core = env.unwrapped.core
    reference = core.definition.make_device("reference", 1)
    rng = np.random.default_rng(3)
    for device in (core.device, reference):
        assert isinstance(device, Device)
        v = rng.normal(0.0, 0.3, (7, *device.shape))  # a leading substep axis
        force = device.force_at(v)
        if device.force_law == "viscous":
            np.testing.assert_array_equal(force, -device.setting * v)
        elif device.force_law == "constant":
            np.testing.assert_array_equal(force, np.broadcast_to(device.setting, v.shape))
        else:
            lo, hi = cvd_force_bounds(v)
            assert np.all((force >= lo) & (force <= hi))
    # The reference holds its passive setting: the Macpherson's c_p damper, else no force.
    v = np.full(reference.shape, 0.2)
    out = reference.step_passive(v)
    if env_id == "suspension/Macpherson-v0":
        np.testing.assert_allclose(out.force, -env.unwrapped.params.c_passive * 0.2, rtol=1e-15)
    else:
        assert isinstance(reference, ActiveActuator)
        np.testing.assert_array_equal(out.force, 0.0)


def test_earlier_actuators_names_are_the_devices():
    earlier = ["CVD", "CVD_V_FIT_HIGH", "CVD_V_FIT_LOW", "PASSENGER_CAR_C_MAX",
               "PASSENGER_CAR_C_MIN", "SEMI_ACTIVE_RULES", "TRACTOR_REAR_C_CRIT",
               "TRACTOR_REAR_C_MAX", "TRACTOR_REAR_C_MIN", "TRACTOR_REAR_M_EFF",
               "ActiveActuator", "ActuatorDynamics", "ActuatorOutput", "CVDParams",
               "SemiActiveDamper", "SemiActiveDamperParams", "cvd_force_bounds",
               "cvd_paper_curves", "cvd_project", "passenger_car_damper",
               "rear_mount_effective_mass", "semi_active_coefficient", "tractor_rear_damper",
               "CVD_SPAN_EPS", "cvd_curves"]
    for name in earlier:
        assert getattr(actuators, name) is getattr(devices, name), name
    assert actuators.semi_active_coefficient is am.semi_active_coefficient
