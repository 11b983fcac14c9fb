"""The tractor LQG's studies of Ahn et al. 2023, for the reproduction report
(:mod:`baselines.reproduce`): the accuracy of its estimates (Table 3, A1–A2) and its ride
against the rubber mount and the constant damper (Tables 4–6).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from baselines.lqg_tractor import ENV_ID, TractorLQG, TractorLQR
from suspension_env import metrics
from suspension_env.plants import tractor
from suspension_env.rollout import ConstantPolicy, make_env, rollout

Array = np.ndarray

TABLE3_SIGNALS = ("rear_deflection", "rear_relative_velocity", "cabin_vertical_velocity",
                  "cabin_vertical_acceleration")


def observer_accuracy(road: str = "A", seed: int = 0, *, speed_kmh: float = 5.0,
                      duration_s: float = 60.0, action_mode: str = "damping",
                      sensor_noise: float = 1.0, **controller_kwargs: Any) -> dict[str, float]:
    """Accuracy index (eq 50, %) of the LQG's estimates, Ahn et al. 2023 Table 3 (A1, A2 for B, C).

    Runs :class:`TractorLQG` in closed loop on ``suspension/TractorCabin-v0`` (``road``, speed,
    seed; LVDT sensors) and compares, sample by sample over the episode, the filtered
    estimate with the plant's true value of the four signals of Table 3: rear deflection x2,
    rear relative velocity ẋ2, cabin vertical velocity ż_c and acceleration z̈_c (eq 34; the
    estimate uses the force the observer assumed). ``action_mode`` is the env's (``"damping"``:
    the controller applies eq 31; ``"force"``: the env does), ``sensor_noise`` its LVDT noise
    scale (the filter is designed for it); ``controller_kwargs`` go to
    :class:`TractorLQG`. Each estimate is the filtered one at the sample time (``x̂_k`` after
    the measurement ``y_k``), compared with the state the env holds at that instant.

    Unlike the ride metrics, this index is over the control instants, not the physics-rate
    record: the filter produces one estimate per control step, and eq (50) scores that estimate
    against the true signal at the same instant (``info["acc"]``, the last entry of
    ``info["acc_substeps"]``). Holding the estimate over the step and scoring it at every
    physics substep would measure the zero-order hold, not the observer.
    """
    kwargs: dict[str, Any] = {"road": road, "speed_kmh": speed_kmh, "duration_s": duration_s,
                              "action_mode": action_mode, "sensor_noise": sensor_noise}
    env = make_env(ENV_ID, **kwargs)
    ctrl = TractorLQG(env, **controller_kwargs)
    C = np.asarray(ctrl.model.C)
    D = np.asarray(ctrl.model.D)[:, 0]  # only acc has a force feedthrough (eq 36)
    rows = [tractor.OUTPUTS.index(name)
            for name in ("defl_rear", "rel_vel_rear", "cabin_vel", "acc")]
    estimates = _EstimateRecorder(ctrl, C[rows], D[rows])
    run = rollout(env, estimates, seed=seed, record=("state", "acc"))
    estimates.predict(run.observation)  # the estimate at the last sample comes with y_n
    env.close()
    true = np.zeros((4, run.steps))
    est = np.zeros_like(true)
    for k in range(run.steps):
        true[:3, k] = C[rows[:3]] @ run.records["state"][k]
        true[3, k] = run.records["acc"][k]
        # The filtered estimate at t_{k+1} comes with y_{k+1}, in the next predict.
        est[:, k] = estimates.values[k + 1]
    accuracy = np.atleast_1d(metrics.accuracy_index(true, est))
    return dict(zip(TABLE3_SIGNALS, (float(a) for a in accuracy), strict=True))


class _EstimateRecorder:
    """A :class:`TractorLQG` that keeps, after each ``predict``, its estimate of the Table 3
    signals ``C x̂ + D û`` (the rows ``C``, ``D`` of the signals, eq 34)."""

    def __init__(self, ctrl: TractorLQG, C: Array, D: Array) -> None:
        self.ctrl, self.C, self.D = ctrl, C, D
        self.values: list[Array] = []

    def predict(self, observation: Any, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[Array, Any]:
        action, state = self.ctrl.predict(observation, state, episode_start, deterministic)
        self.values.append(self.C @ self.ctrl.estimate[0] + self.D * self.ctrl.force_estimate[0])
        return action, state


def ride_comparison(road: str = "A", seed: int = 0, *, num_envs: int = 4, speed_kmh: float = 5.0,
                    duration_s: float = 60.0, **controller_kwargs: Any) -> dict[str, dict]:
    """Ahn et al. 2023 Tables 4–6 on the env: RMS and peak cabin acceleration per configuration.

    For the roads of seeds ``seed … seed + num_envs − 1`` (one class, one speed), returns per
    configuration a dict of arrays (one entry per seed) ``rms_acc``, ``peak_acc`` (m/s²),
    ``max_stroke`` (m), ``passivity_violations`` and ``infeasible_commands`` (counts) and,
    except for the reference, ``rms_reduction`` / ``peak_reduction`` (eq 52, %, against the
    rubber mount on the same road). All are the env's episode metrics (``info["metrics"]``,
    ``reference_metrics()``), over every physics substep:

    * ``"rubber"`` — the reference rear rubber mount (k_rr, c_rr, Table 2; ``reference_metrics``),
    * ``"lqg"`` — :class:`TractorLQG` (``controller_kwargs``), damping mode (eq 31 applied by
      the controller), LVDT sensors,
    * ``"lqg_force"`` — the same in force mode (eq 31 applied by the env),
    * ``"lqr"`` — :class:`TractorLQR` on the true state, same weights,
    * ``"c_min"`` / ``"c_mid"`` — the semi-active mount held at its softest and at its
      mid-range coefficient (damping-mode actions −1 and 0).
    """
    common: dict[str, Any] = {"road": road, "speed_kmh": speed_kmh, "duration_s": duration_s}
    rubber = []
    for i in range(num_envs):
        env = make_env(ENV_ID, **common)
        env.reset(seed=seed + i)
        rubber.append(env.unwrapped.reference_metrics())
        env.close()
    weights = {k: controller_kwargs[k] for k in ("q", "q9", "q10", "r") if k in controller_kwargs}
    runs = {
        "lqg": ({"action_mode": "damping"}, lambda e: TractorLQG(e, **controller_kwargs)),
        "lqg_force": ({"action_mode": "force"}, lambda e: TractorLQG(e, **controller_kwargs)),
        "lqr": ({"action_mode": "force", "observation": "state"},
                lambda e: TractorLQR(e, **weights)),
        "c_min": ({"action_mode": "damping"}, ConstantPolicy(np.full((num_envs, 1), -1.0,
                                                                    dtype=np.float32))),
        "c_mid": ({"action_mode": "damping"}, ConstantPolicy(np.full((num_envs, 1), 0.0,
                                                                    dtype=np.float32))),
    }
    keys = ("rms_acc", "peak_acc", "max_stroke", "passivity_violations", "infeasible_commands")
    out = {"rubber": {k: np.array([m[k] for m in rubber]) for k in keys}}
    for name, (kwargs, policy) in runs.items():
        build = {"policy": policy} if isinstance(policy, ConstantPolicy) else {
            "make_policy": policy}
        info = rollout(ENV_ID, num_envs=num_envs, env_kwargs={**common, **kwargs}, seed=seed,
                       **build).info
        out[name] = {k: np.asarray(info["metrics"][k]) for k in keys}
        for index in ("rms", "peak"):
            out[name][f"{index}_reduction"] = np.asarray(metrics.reduction_ratio(
                out["rubber"][f"{index}_acc"], out[name][f"{index}_acc"]))
    return out
