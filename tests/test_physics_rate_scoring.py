"""The comfort figures are computed from the physics-rate record, not the control instants.

Reference: a twin env with ``control_dt = physics_dt`` (one substep per step) replaying the same
actions, each held for the ten physics steps of one 10 ms control step, on the same road seed.
The twin's record is the acceleration at every physics step, so the 10 ms env must report the
same a_w and RMS; sampling once per control step (the old scoring) does not.
"""

from __future__ import annotations

import control
import gymnasium as gym
import numpy as np
import pytest

import baselines
import suspension_env
from suspension_env import metrics

DURATION_S = 2.0
SUBSTEPS = 10  # control_dt / physics_dt at the defaults (10 ms / 1 ms)
TWIN_SEED = 10005


def _make(env_id: str, control_dt: float, **kwargs) -> gym.Env:
    n = round(DURATION_S / control_dt)
    return gym.make(env_id, road="C", duration_s=DURATION_S, control_dt=control_dt,
                    sensor_noise=0.0, max_episode_steps=n, **kwargs)


def _replay(env_id: str, actions: np.ndarray, control_dt: float, hold: int, **kwargs
            ) -> tuple[dict[str, float], np.ndarray]:
    """Metrics of an episode driven by ``actions``, each repeated ``hold`` times, and the
    acceleration at the control instants (``info["acc"]``)."""
    env = _make(env_id, control_dt, **kwargs)
    env.reset(seed=TWIN_SEED)
    instants = []
    for a in np.repeat(actions, hold, axis=0):
        _, _, _, truncated, info = env.step(a)
        instants.append(info["acc"])
    assert truncated
    return info["metrics"], np.asarray(instants)


def _record_actions(env_id: str, policy_name: str, **kwargs) -> np.ndarray:
    """The actions a controller takes over one 10 ms episode."""
    env = _make(env_id, 0.01, **kwargs)
    obs, _ = env.reset(seed=TWIN_SEED)
    policy = baselines.make(policy_name, env.unwrapped)
    actions, done = [], False
    while not done:
        action, _ = policy.predict(obs, deterministic=True)
        actions.append(np.asarray(action, dtype=np.float32))
        obs, _, _, done, _ = env.step(action)
    return np.asarray(actions)


def _assert_same_ride(ours: dict[str, float], twin: dict[str, float]) -> None:
    # The same trajectory: far inside the 1 % the protocol asks for.
    for key in ("a_w", "rms_acc", "peak_acc", "vdv", "rms_stroke", "max_stroke",
                "rms_dynamic_tire_load_ratio", "rms_force"):
        assert ours[key] == pytest.approx(twin[key], rel=1e-6, abs=1e-12), key
    assert ours["endstop_contacts"] == twin["endstop_contacts"]


@pytest.mark.parametrize("env_id", suspension_env.ENV_IDS)
def test_open_loop_staircase_scores_as_the_one_millisecond_twin(env_id):
    env = _make(env_id, 0.01)
    k = env.action_space.shape[0]
    actions = np.random.default_rng(7).uniform(-1.0, 1.0, (round(DURATION_S / 0.01), k))
    actions = actions.astype(np.float32)
    kwargs = {"action_mode": "damping"} if "damping" in env.unwrapped.definition.action_modes \
        else {}
    ours, instants = _replay(env_id, actions, 0.01, 1, **kwargs)
    twin, _ = _replay(env_id, actions, 0.001, SUBSTEPS, **kwargs)
    _assert_same_ride(ours, twin)
    assert ours["steps"] * SUBSTEPS == twin["steps"]
    if env_id in ("suspension/QuarterCar-v0", "suspension/FullCar-v0"):
        # The staircase force feeds straight into the body acceleration: its value at the
        # control instants alone misses the RMS by more than 10 % (the old scoring; measured
        # 17 % on both cars).
        assert abs(metrics.rms(instants) / ours["rms_acc"] - 1.0) > 0.10


@pytest.mark.parametrize(("env_id", "policy"), [("suspension/QuarterCar-v0", "LQRq"),
                                                ("suspension/FullCar-v0", "LQRfq")])
def test_state_feedback_lqr_scores_as_the_one_millisecond_twin(env_id, policy):
    actions = _record_actions(env_id, policy, observation="state")
    ours, _ = _replay(env_id, actions, 0.01, 1, observation="state")
    twin, _ = _replay(env_id, actions, 0.001, SUBSTEPS, observation="state")
    _assert_same_ride(ours, twin)


class SampledDeadbeat:
    """Active quarter car: the force that nulls the body acceleration at the next control
    instant (exact ZOH prediction over the hold, road held at its last value).

    This is the exploit a policy finds when it is scored on the acceleration sampled once per
    control step: the instants go quiet while the ride between them does not.
    """

    def __init__(self, env: gym.Env) -> None:
        u = env.unwrapped
        model = u.linear_model  # inputs (u, z_r), outputs acc first; state = observation
        sysd = control.c2d(model, u.control_dt, "zoh")
        Phi, Gam = np.asarray(sysd.A), np.asarray(sysd.B)
        c, d = np.asarray(model.C)[0], np.asarray(model.D)[0]
        self.n = Phi.shape[0]
        self.gain_u = float(c @ Gam[:, 0] + d[0])
        self.c_phi, self.road = c @ Phi, float(c @ Gam[:, 1] + d[1])
        self.env = u

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        x = np.asarray(obs, dtype=float)[: self.n]
        road = float(self.env.core.ep.road_disp_at_steps[0, self.env.core.ep.t[0], 0])
        force = -(self.c_phi @ x + self.road * road) / self.gain_u
        return np.clip(self.env.action_for_force(np.array([force])), -1.0, 1.0), None


def test_nulling_the_sampled_acceleration_does_not_beat_lqr_over_the_record():
    env_id = "suspension/QuarterCar-v0"
    results = {}
    for name in ("deadbeat", "LQRq"):
        env = _make(env_id, 0.01, observation="state")
        obs, _ = env.reset(seed=TWIN_SEED)
        policy = SampledDeadbeat(env) if name == "deadbeat" else baselines.make(name, env)
        instants, done = [], False
        while not done:
            obs, _, _, done, info = env.step(policy.predict(obs)[0])
            instants.append(info["acc"])
        results[name] = (metrics.weighted_rms(np.asarray(instants), 100.0, "Wk"),
                         info["metrics"]["a_w"])
    (deadbeat_sampled, deadbeat_record), (lqr_sampled, lqr_record) = (
        results["deadbeat"], results["LQRq"])
    assert deadbeat_sampled < 0.5 * lqr_sampled  # the exploit wins at the instants ...
    assert deadbeat_record >= lqr_record  # ... and loses over the record
