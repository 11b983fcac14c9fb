"""``suspension-bench reproduce``: the papers' tables rebuilt next to their published values.

Each section returns :class:`Row` objects keyed ``"seedNNN/table/row/column"``; the report writes
them as one flat JSON object (``{"published": …, "ours": …}`` per key), a Markdown file with one
table per paper table, and PNG figures. Published numbers are quoted from the papers with their
table numbers; ``ours`` is always computed here, on this package's models and environments.

Every comfort figure (RMS, peak, peak-to-peak, a_w of the body or cabin acceleration) comes from
the physics-rate record — ``info["acc_substeps"]``, the env's ``info["metrics"]`` or
``reference_episode()``, sampled every ``physics_dt`` — never from one sample per control step:
a held force is a staircase whose intersample motion that sampling would miss or alias.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, cast

import gymnasium as gym
import numpy as np

import suspension_env  # noqa: F401  (registers the environments)
from baselines import lq_design
from baselines.adaptive_lqg import AdaptiveLQG
from baselines.base import Controller, suspension_env_of
from baselines.classic import Skyhook, conventional_skyhook
from baselines.lq_controllers import LQRfq, LQRq, LQSOFfq4, LQSOFfq6
from baselines.lqg_tractor import (
    TABLE3_SENSOR_NOISE,
)
from baselines.lqg_tractor_studies import TABLE3_SIGNALS, observer_accuracy, ride_comparison
from suspension_env import evaluation, metrics
from suspension_env.envs.base import SuspensionEnv
from suspension_env.envs.definitions import MacphersonDefinition
from suspension_env.results_io import save_figure_atomic, write_text_atomic
from suspension_env.rollout import ConstantPolicy, make_env, rollout
from suspension_env.sensors import LVDT_NOISE_STD_M

Array = np.ndarray


@dataclass(frozen=True)
class Row:
    """One reproduced number (or vector): where it comes from, the paper's value and ours."""

    key: str
    published: float | list[float] | None
    ours: float | list[float]


def _number(x: Any) -> float | list[float]:
    arr = np.asarray(x, dtype=float)
    return float(arr) if arr.ndim == 0 else [float(v) for v in arr.ravel()]


@dataclass(frozen=True)
class Budget:
    """How long the simulated records are: the full report, or a reduced one for CI."""

    tractor_s: float = 60.0  # s per tractor episode (the paper's Fig. 3 profiles look ~60–100 s)
    tractor_seeds: int = 4
    macpherson_s: float = 30.0  # s, Sohn et al. 2004's 10 + 10 + 10 s run
    speeds_kmh: tuple[float, ...] = (3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0)  # Figs 14–15
    suite: str = "test"  # evaluation suite of Jeong et al. 2022's random-road rows


FULL = Budget()
QUICK = Budget(tractor_s=10.0, tractor_seeds=2, macpherson_s=6.0, speeds_kmh=(3.0, 10.0),
               suite="smoke")
#: Evaluation seeds of the report (disjoint from the training seeds 0–9 of the baselines).
REPORT_SEED = 20_000


# ------------------------------------------------------------------------------- Ahn et al. 2023
#: Ahn et al. 2023 Table 3 (class A) and Tables A1 (B), A2 (C): observer accuracy index (eq 50), %.
ACCURACY_PUBLISHED = {
    "A": (99.26, 99.54, 83.31, 79.87), "B": (99.08, 99.46, 75.15, 70.54),
    "C": (98.48, 99.37, 74.85, 70.62),
}
ACCURACY_TABLE = {"A": "table3", "B": "tableA1", "C": "tableA2"}
#: Ahn et al. 2023 Tables 4–6 (classes A–C, 5 km/h): (peak, RMS) cabin acceleration, m/s², rubber
#: mount ("passive" in the paper) and LQG semi-active mount, and the reduction ratio (eq 52), %.
RIDE_PUBLISHED = {
    "A": {"peak": (3.37, 1.89, 43.74), "rms": (1.16, 0.68, 41.12)},
    "B": {"peak": (3.55, 1.81, 48.97), "rms": (1.24, 0.70, 43.12)},
    "C": {"peak": (5.94, 3.58, 39.78), "rms": (2.16, 1.14, 47.06)},
}
RIDE_TABLE = {"A": "table4", "B": "table5", "C": "table6"}
#: Ahn et al. 2023 Figs 14–15 (3–10 km/h): ranges of the peak and RMS reductions, %.
SPEED_SWEEP_PUBLISHED = {"fig14/peak_reduction": (35.64, 57.34),
                         "fig15/rms_reduction": (30.98, 53.95)}
#: The class of the speed sweep: the paper does not say; B, the middle of its A–C.
SPEED_SWEEP_CLASS = "B"


def ahn2023_observer(budget: Budget = FULL) -> list[Row]:
    """Table 3 and A1–A2: accuracy (eq 50) of the LQG's estimates at 5 km/h, with the LVDT
    noise calibrated on Table 3's rear-deflection accuracy (``TABLE3_SENSOR_NOISE``) and, as
    ``…_default_noise``, with the env's default LVDT."""
    rows = []
    for road, table in ACCURACY_TABLE.items():
        for suffix, noise in (("", TABLE3_SENSOR_NOISE), ("_default_noise", 1.0)):
            ours = observer_accuracy(road, REPORT_SEED, duration_s=budget.tractor_s,
                                     sensor_noise=noise)
            for signal, published in zip(TABLE3_SIGNALS, ACCURACY_PUBLISHED[road], strict=True):
                rows.append(Row(f"ahn2023/{table}{suffix}/{signal}",
                                published if suffix == "" else None, ours[signal]))
    return rows


def _tractor_skyhook(road: str, speed_kmh: float, budget: Budget) -> Array:
    """RMS cabin acceleration of the state-feedback skyhook on the report's tractor roads (the
    env's episode metrics: over every physics substep)."""
    kwargs = {"road": road, "speed_kmh": speed_kmh, "duration_s": budget.tractor_s,
              "observation": "state"}
    info = rollout("suspension/TractorCabin-v0", make_policy=Skyhook,
                   num_envs=budget.tractor_seeds, env_kwargs=kwargs, seed=REPORT_SEED).info
    return np.asarray(info["metrics"]["rms_acc"])


def ahn2023_ride(budget: Budget = FULL) -> list[Row]:
    """Tables 4–6: rubber mount vs LQG at 5 km/h, plus constant-damper and skyhook rows."""
    rows = []
    for road, table in RIDE_TABLE.items():
        runs = ride_comparison(road, REPORT_SEED, num_envs=budget.tractor_seeds,
                               duration_s=budget.tractor_s)
        for index in ("peak", "rms"):
            rubber, lqg, reduction = RIDE_PUBLISHED[road][index]
            key = f"ahn2023/{table}/{index}"
            rows += [Row(f"{key}/passive", rubber, float(np.mean(runs["rubber"][f"{index}_acc"]))),
                     Row(f"{key}/semi_active", lqg, float(np.mean(runs["lqg"][f"{index}_acc"]))),
                     Row(f"{key}/reduction", reduction,
                         float(np.mean(runs["lqg"][f"{index}_reduction"])))]
            for name in ("c_min", "c_mid"):  # the semi-active hardware held constant
                rows.append(Row(f"{key}/constant_{name}", None,
                                float(np.mean(runs[name][f"{index}_acc"]))))
        rows.append(Row(f"ahn2023/{table}/rms/skyhook_state", None,
                        float(np.mean(_tractor_skyhook(road, 5.0, budget)))))
    return rows


def ahn2023_speed_sweep(budget: Budget = FULL) -> list[Row]:
    """Figs 14–15: LQG reduction of peak and RMS cabin acceleration vs speed (3–10 km/h), one
    row per speed (the figures print no values) and the published ranges."""
    curves: dict[str, list[float]] = {"fig14/peak_reduction": [], "fig15/rms_reduction": []}
    rows = []
    for speed in budget.speeds_kmh:
        runs = ride_comparison(SPEED_SWEEP_CLASS, REPORT_SEED, num_envs=budget.tractor_seeds,
                               speed_kmh=speed, duration_s=budget.tractor_s)
        for key, values in curves.items():
            index = key.split("/")[1].split("_")[0]
            values.append(float(np.mean(runs["lqg"][f"{index}_reduction"])))
            rows.append(Row(f"ahn2023/{key}/{speed:g}kmh", None, values[-1]))
    for key, (low, high) in SPEED_SWEEP_PUBLISHED.items():
        rows += [Row(f"ahn2023/{key}/min", low, min(curves[key])),
                 Row(f"ahn2023/{key}/max", high, max(curves[key]))]
    return rows


# ------------------------------------------------------------------------------- Sohn et al. 2004
#: Sohn et al. 2004 Sect. 5: RMS body acceleration (m/s²) over the paved–unpaved–paved run at 60
#: km/h and over its unpaved part (no passive value is given for the unpaved part).
RUN_PUBLISHED = {"passive": 7.22, "skyhook": 4.94, "adaptive_lqg": 4.49}
UNPAVED_PUBLISHED = {"passive": None, "skyhook": 6.63, "adaptive_lqg": 4.98}
#: The run's road classes (paved, unpaved). The paper gives neither them nor a strut travel (its
#: model has no end-stops); two calibrations: ``""`` — the env default D/E, one class apart as
#: the published skyhook's paved/unpaved RMS ratio (3.8 / 6.6) suggests, the roughest such pair
#: on which the passive damper stays within its ±0.09 m strut travel but for a few contacts
#: (2–10 per run); ``"_EF"`` — E/F, the pair whose passive RMS (5.3 m/s²) is nearest the
#: published 7.22, on which the passive damper hits the end-stops 37–56 times per run (F/G would
#: bury every controller in end-stop contacts).
RUN_CLASSES = {"": MacphersonDefinition.default_paved_unpaved_classes, "_EF": ("E", "F")}


def _macpherson_env(budget: Budget, classes: tuple[str, str]) -> gym.Env:
    kwargs: dict[str, Any] = {"road": "paved_unpaved", "speed_kmh": 60.0,
                              "duration_s": budget.macpherson_s, "action_mode": "force",
                              "paved_unpaved_classes": classes}
    return make_env("suspension/Macpherson-v0", **kwargs)


def _macpherson_run(policy: Callable[[Any], Any], budget: Budget,
                    classes: tuple[str, str]) -> Array:
    """Body acceleration (m/s²) at every physics substep of ``policy(env)`` over Sohn et al. 2004's
    run (the report's road seed)."""
    run = rollout(_macpherson_env(budget, classes), make_policy=policy, seed=REPORT_SEED,
                  record=("acc_substeps",))
    return run.records["acc_substeps"].reshape(-1)


def _passive_run(budget: Budget, classes: tuple[str, str]) -> Array:
    """The same record for the passive damper c_p = 2000 N·s/m (the env's reference)."""
    env = _macpherson_env(budget, classes)
    env.reset(seed=REPORT_SEED)
    single = suspension_env_of(env)
    assert isinstance(single, SuspensionEnv)  # made by make_env: a single env
    return single.reference_episode()["acc"]


def sohn2004_run(budget: Budget = FULL) -> list[Row]:
    """RMS body acceleration of passive, skyhook and adaptive LQG over Sohn et al. 2004's run, on
    each calibration of :data:`RUN_CLASSES`, and each controller's ratio to passive; the unpaved RMS
    is over the middle third of the physics-rate record."""
    rows = []
    for suffix, classes in RUN_CLASSES.items():
        records = {"passive": _passive_run(budget, classes),
                   "skyhook": _macpherson_run(conventional_skyhook, budget, classes),
                   "adaptive_lqg": _macpherson_run(AdaptiveLQG, budget, classes)}
        lengths = {len(acc) for acc in records.values()}
        if len(lengths) != 1:
            raise RuntimeError(f"Sohn et al. 2004's records differ in length: {sorted(lengths)}")
        third = lengths.pop() // 3
        passive = float(metrics.rms(records["passive"]))
        for name, acc in records.items():
            rms = float(metrics.rms(acc))
            rows.append(Row(f"sohn2004/rms{suffix}/{name}", RUN_PUBLISHED[name], rms))
            rows.append(Row(f"sohn2004/rms_unpaved{suffix}/{name}", UNPAVED_PUBLISHED[name],
                            float(metrics.rms(acc[third: 2 * third]))))
            if name != "passive":
                rows.append(Row(f"sohn2004/ratio_to_passive{suffix}/{name}",
                                RUN_PUBLISHED[name] / RUN_PUBLISHED["passive"], rms / passive))
    return rows


# ------------------------------------------------------------------------------- Jeong et al. 2022
#: Table 3's matrix names for the designs (Jeong et al. 2022).
TABLE3_NAMES = {"LQRq": "K_q", "LQSOFq1": "K_SOF1", "LQSOFq2": "K_SOF2", "LQSOFq3": "K_SOF3",
                "LQSOFfq5": "K_SOF5", "LQSOFfq6": "K_SOF6"}
#: Jeong et al. 2022 Tables 4 (peak-to-peak) and 5 (RMS), CarMaker single bump at 30 km/h: body CG
#: acceleration (m/s²), pitch (deg), front suspension stroke SS (m), tyre deflection TD (m),
#: front control input (N).
TABLE45_COLUMNS = ("acc", "pitch_deg", "stroke", "tire_defl", "force")
TABLE4_PUBLISHED = {
    "passive": (8.5, 6.6, 0.138, 0.019, 0.0), "LQRq": (6.6, 4.0, 0.154, 0.014, 5678.0),
    "LQSOFq1": (7.2, 5.5, 0.139, 0.014, 2330.0), "LQSOFq2": (7.0, 5.2, 0.140, 0.014, 2728.0),
    "LQSOFq3": (5.9, 4.8, 0.153, 0.012, 4926.0), "LQSOFfq6": (6.2, 4.2, 0.153, 0.013, 5035.0),
}
TABLE5_PUBLISHED = {
    "passive": (1.53, 1.45, 0.028, 0.004, 0.0), "LQRq": (1.08, 0.56, 0.023, 0.002, 993.0),
    "LQSOFq1": (1.41, 1.21, 0.029, 0.003, 473.0), "LQSOFq2": (1.40, 1.15, 0.030, 0.003, 555.0),
    "LQSOFq3": (1.11, 0.81, 0.025, 0.002, 839.0), "LQSOFfq6": (1.10, 0.67, 0.026, 0.002, 962.0),
}


class _CornerSOF:
    """LQSOFq1/q2 at every corner of the full car (``lq_design.corner_sof_state_feedback``),
    on the true state: the env senses no corner accelerations, the paper's CarMaker car did."""

    def __init__(self, env: Any, name: str) -> None:
        self.env = env
        self.spec = env.unwrapped.controller_spec
        self.V = lq_design.corner_sof_state_feedback(name, self.spec.params)

    def predict(self, observation: Array, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[Array, Any]:
        x = np.asarray(observation)[: self.V.shape[1]]
        return np.asarray(self.spec.action_map.force_action(self.V @ x), dtype=float), state


#: On the full car the paper's quarter-car designs act per corner (Sect. IV): LQRq as LQRfq
#: (eq 37), LQSOFq1/q2 on each corner's acceleration (:class:`_CornerSOF`) and LQSOFq3 as
#: LQSOFfq4 (eq 43).
FULL_CAR_FORM: dict[str, Callable[[Any], Any] | None] = {
    "passive": None, "LQRq": LQRfq,
    "LQSOFq1": lambda env: _CornerSOF(env, "LQSOFq1"),
    "LQSOFq2": lambda env: _CornerSOF(env, "LQSOFq2"),
    "LQSOFq3": LQSOFfq4, "LQSOFfq6": LQSOFfq6}
#: The bump of the reproduction (roads.events.one_minus_cos_bump defaults): 0.10 m high, 4 m
#: long, both tracks; Jeong et al. 2022 shows it only in Fig. 8. Window: 4 s at 30 km/h from 5 m
#: before the bump, so the RMS values depend on this window (the paper's includes a standing start).
BUMP_SPEED_KMH = 30.0
BUMP_DURATION_S = 4.0
#: The control periods of Jeong et al. 2022's rows: the env's default (10 ms, key without suffix)
#: and control_dt = physics_dt = 1 ms (suffix ``"/1ms"``), the paper's ideal actuator ("infinite
#: bandwidth", Sect. III): a force that follows the state within the physics step.
CONTROL_PERIODS: dict[str, dict[str, float]] = {
    "": {}, "/1ms": {"control_dt": 0.001, "physics_dt": 0.001}}
#: Jeong et al. 2022's state-feedback LQR on each active car for the random-road rows: LQRq (eq 7)
#: on the quarter car, its full-car form LQRfq (eq 37).
SUITE_CONTROLLERS: dict[str, type[Controller]] = {"QuarterCar-v0": LQRq, "FullCar-v0": LQRfq}


def table3_comparison(names: tuple[str, ...] = tuple(lq_design.TABLE3_PUBLISHED), seed: int = 1
                      ) -> list[dict[str, object]]:
    """Rows ``{name, published, ours, rel_diff, published_cost, our_cost}`` for the report.

    ``published`` is Table 3 (PUBLISHED); ``ours`` the same free parameters from our design with
    Table 1 / Table 2; ``rel_diff`` = ours / published − 1 element-wise; costs by eq (29) / (47)
    / (53) on our model (``inf`` = the published gain does not stabilise it).
    """
    rows = []
    for name in names:
        pub = lq_design.TABLE3_PUBLISHED[name]
        ours = lq_design.design(name, seed=seed)
        rows.append({"name": name, "published": pub.copy(), "ours": ours.free.copy(),
                     "rel_diff": ours.free / pub - 1.0,
                     "published_cost": lq_design.published_cost(name), "our_cost": ours.cost})
    return rows


def jeong2022_table3(budget: Budget = FULL) -> list[Row]:
    """Table 3 gains: published vs our designs (Table 1 parameters, Table 2 weights)."""
    rows = []
    for r in table3_comparison():
        key = f"jeong2022/table3/{TABLE3_NAMES[str(r['name'])]}"
        rows.append(Row(key, _number(r["published"]), _number(r["ours"])))
        rows.append(Row(f"{key}/cost", float(cast(float, r["published_cost"])),
                        float(cast(float, r["our_cost"]))))
    return rows


def _bump_episode(controller: Callable[[Any], Any] | None, **env_kwargs: Any
                  ) -> dict[str, Array]:
    """The records of Tables 4–5 on the bump: body acceleration at every physics substep; pitch,
    front-left stroke, tyre deflection and force at every control instant."""
    kwargs = {"road": "bump", "speed_kmh": BUMP_SPEED_KMH, "duration_s": BUMP_DURATION_S,
              "observation": "state", "sensor_noise": 0.0, **env_kwargs}
    env = make_env("suspension/FullCar-v0", **kwargs).unwrapped
    theta = env.controller_spec.state_names.index("theta")
    build = ({"policy": ConstantPolicy(np.zeros(4))} if controller is None
             else {"make_policy": controller})
    run = rollout(env, seed=0, record=("acc_substeps", "observation", "stroke", "tire_defl",
                                       "force"), **build)
    rec = run.records
    # The env reports pitch, stroke and tyre deflection at the control instants only (the
    # physics-rate values stay inside the core): these records are sampled every control_dt
    # (physics-rate with the "/1ms" rows). They are smooth — the body's and the wheel's own
    # motion, no feed-through of the held force — so the sampled peak-to-peak and RMS are
    # close to the physics-rate ones. The force is exact: the ideal actuator holds each
    # control step's force, which the end-of-step sample reports. Stroke, tyre deflection and
    # force of the front-left corner (the text of Sect. IV.B).
    return {"acc": rec["acc_substeps"].reshape(-1),
            "pitch_deg": np.array([math.degrees(v) for v in rec["observation"][:, theta]]),
            "stroke": rec["stroke"][:, 0], "tire_defl": rec["tire_defl"][:, 0],
            "force": rec["force"][:, 0]}


def jeong2022_tables45(budget: Budget = FULL) -> list[Row]:
    """Tables 4 (peak-to-peak) and 5 (RMS) on the single bump at 30 km/h, full car, at each of
    :data:`CONTROL_PERIODS`."""
    rows = []
    for suffix, dt in CONTROL_PERIODS.items():
        for name, controller in FULL_CAR_FORM.items():
            rec = _bump_episode(controller, **dt)
            for i, col in enumerate(TABLE45_COLUMNS):
                rows.append(Row(f"jeong2022/table4/{name}/{col}{suffix}", TABLE4_PUBLISHED[name][i],
                                float(metrics.peak_to_peak(rec[col]))))
                rows.append(Row(f"jeong2022/table5/{name}/{col}{suffix}", TABLE5_PUBLISHED[name][i],
                                float(metrics.rms(rec[col]))))
    return rows


def suite_ride(env_id: str, controller: Callable[[Any], Any], suite: str = "test",
               **env_kwargs: Any) -> dict[str, float]:
    """Suite means of ``controller`` (a state-feedback force controller built from the env) on
    ``env_id``'s frozen ``suite`` (:func:`suspension_env.evaluation.evaluate`), with the passive
    car's (``reference_*``) and the reduction against it on each scenario's road
    (``reduction_a_w``, %, the mean over the scenarios); the env's metrics, over every physics
    substep."""
    result = evaluation.evaluate(
        None, env_id, suite, make_policy=controller,
        env_kwargs={"observation": "state", "action_mode": "force", **env_kwargs})
    return result.aggregate


def jeong2022_suite(budget: Budget = FULL) -> list[Row]:
    """ISO 2631 a_w of the passive car and of LQRq (quarter car) / LQRfq (full car) on the env's
    frozen evaluation suite (its ISO 8608 random roads and its bump; ``budget.suite``), and the
    reduction, at each of :data:`CONTROL_PERIODS`. The paper reports no random-road figures."""
    rows = []
    for suffix, dt in CONTROL_PERIODS.items():
        for env_name, controller in SUITE_CONTROLLERS.items():
            agg = suite_ride(f"suspension/{env_name}", controller, budget.suite, **dt)
            key = f"jeong2022/suite_a_w/{env_name}"
            name = controller.name
            rows += [Row(f"{key}/passive{suffix}", None, agg["reference_a_w"]),
                     Row(f"{key}/{name}{suffix}", None, agg["a_w"]),
                     Row(f"{key}/{name}/reduction{suffix}", None, agg["reduction_a_w"])]
    return rows


# --------------------------------------------------------------------------------- report
SECTIONS: dict[str, Callable[[Budget], list[Row]]] = {
    "ahn2023/observer": ahn2023_observer,
    "ahn2023/ride": ahn2023_ride,
    "ahn2023/speed": ahn2023_speed_sweep,
    "sohn2004/run": sohn2004_run,
    "jeong2022/table3": jeong2022_table3,
    "jeong2022/tables4-5": jeong2022_tables45,
    "jeong2022/suite": jeong2022_suite,
}


#: Settings the papers leave open, stated in the report.
NOTES = (
    "ahn2023 Tables 3, A1, A2: LQG in damping mode (eq 31 in the controller), road model "
    "band-limited to ISO 8608's band; LVDT noise "
    f"σ = {TABLE3_SENSOR_NOISE * LVDT_NOISE_STD_M * 1e6:g} µm, calibrated so that the rear "
    "deflection's accuracy is Table 3's 99.26 % (the paper gives no noise); `_default_noise` "
    f"rows: the env's {LVDT_NOISE_STD_M * 1e3:g} mm LVDT.",
    "ahn2023 Tables 4–6, Figs 14–15: 5 km/h (3–10 km/h) on classes A–C (B), seeds from "
    f"{REPORT_SEED}; the speed sweep's class is not given in the paper.",
    "sohn2004: the run's road classes are not given in the paper; rows without a suffix use "
    "paved D / unpaved E (the env default: the passive damper stays within its ±0.09 m strut "
    "travel but for a few contacts), `_EF` rows paved E / unpaved F (passive RMS nearest the "
    "published, on the end-stops dozens of times per run; see RUN_CLASSES).",
    "jeong2022 Tables 4–5: a 1 − cos bump 0.10 m high and 4 m long on both tracks at 30 km/h "
    "(the paper shows it only in Fig. 8), recorded for 4 s from 5 m before it; body "
    "acceleration at every physics step, pitch, stroke, tyre deflection and force at every "
    "control step.",
    "jeong2022 rows without a suffix: control_dt = 10 ms (the env default); `/1ms`: control_dt = "
    "physics_dt = 1 ms, the paper's ideal actuator. `suite_a_w` rows: mean over the env's "
    "frozen `test` evaluation suite (random roads A–D at 40 and 80 km/h and the bump; the "
    "`smoke` suite with --quick); `reduction` is the mean of the per-scenario reductions vs "
    "the passive car (%).",
    "Every acceleration figure is over the physics-rate record (every physics_dt), not one "
    "sample per control step.",
)


def _fmt(value: float | list[float] | None) -> str:
    if value is None:
        return "–"
    if isinstance(value, list):
        return "[" + ", ".join(f"{v:.4g}" for v in value) + "]"
    return f"{value:.4g}"


def markdown(rows: Sequence[Row]) -> str:
    """One Markdown table of every row: key, published, ours, ratio where both are scalars."""
    lines = ["| key | published | ours | ours / published |", "|---|---:|---:|---:|"]
    for r in rows:
        ratio = (f"{r.ours / r.published:.3f}" if isinstance(r.published, float)
                 and isinstance(r.ours, float) and r.published else "–")
        lines.append(f"| `{r.key}` | {_fmt(r.published)} | {_fmt(r.ours)} | {ratio} |")
    return "\n".join(lines) + "\n"


def reproduce(sections: Sequence[str] | None = None, budget: Budget = FULL,
              progress: bool = False) -> list[Row]:
    """Run the named sections (all by default) and return their rows; ``progress`` shows a
    bar over the sections."""
    from tqdm import tqdm

    names = list(SECTIONS) if sections is None else list(sections)
    unknown = sorted(set(names) - set(SECTIONS))
    if unknown:
        raise ValueError(f"unknown sections {unknown}; available: {list(SECTIONS)}")
    rows = []
    bar = tqdm(names, desc="reproduce", unit="section", disable=not progress)
    for name in bar:
        bar.set_postfix_str(name)
        rows += SECTIONS[name](budget)
    return rows


def _figures(rows: Sequence[Row], out_dir: Path) -> list[Path]:
    """PNG figures of the rows present: Figs 14–15 (reduction vs speed) and Sohn et al. 2004's
    RMS."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by_key = {r.key: r for r in rows}
    written = []
    if any(k.startswith("ahn2023/fig15/rms_reduction/") and k.endswith("kmh") for k in by_key):
        fig, ax = plt.subplots(figsize=(6, 3.5))
        for key, label in (("fig14/peak_reduction", "peak"), ("fig15/rms_reduction", "RMS")):
            pts = sorted((float(k.rsplit("/", 1)[1][:-3]), r.ours) for k, r in by_key.items()
                         if k.startswith(f"ahn2023/{key}/") and k.endswith("kmh"))
            (line,) = ax.plot(*zip(*pts, strict=True), marker="o", label=f"ours, {label}")
            low, high = SPEED_SWEEP_PUBLISHED[key]
            ax.axhspan(low, high, color=line.get_color(), alpha=0.12,
                       label=f"published range, {label}")
        ax.set(xlabel="speed (km/h)", ylabel="reduction vs rubber mount (%)",
               title=f"Ahn et al. 2023 Figs 14–15: LQG, class {SPEED_SWEEP_CLASS}")
        ax.legend(fontsize=7)
        fig.tight_layout()
        written.append(save_figure_atomic(fig, out_dir / "ahn2023_reduction_vs_speed.png"))
    names = [n for n in RUN_PUBLISHED if f"sohn2004/rms/{n}" in by_key]
    if names:
        fig, ax = plt.subplots(figsize=(6, 3.5))
        x = np.arange(len(names))
        width = 0.8 / (1 + len(RUN_CLASSES))
        ax.bar(x - 0.4 + width / 2, [RUN_PUBLISHED[n] for n in names], width, label="published")
        for i, (suffix, classes) in enumerate(RUN_CLASSES.items(), 1):
            if all(f"sohn2004/rms{suffix}/{n}" in by_key for n in names):
                ax.bar(x - 0.4 + (i + 0.5) * width,
                       [by_key[f"sohn2004/rms{suffix}/{n}"].ours for n in names], width,
                       label=f"ours, classes {'/'.join(classes)}")
        ax.set_xticks(x, names)
        ax.set(ylabel="RMS body acceleration (m/s²)",
               title="Sohn et al. 2004: paved–unpaved–paved run, 60 km/h")
        ax.legend()
        fig.tight_layout()
        written.append(save_figure_atomic(fig, out_dir / "sohn2004_rms.png"))
    return written


def write_report(rows: Sequence[Row], out_dir: Path, json_path: Path | None = None
                 ) -> list[Path]:
    """``reproduction.md``, ``reproduction.json`` and PNG figures in ``out_dir`` (the JSON also
    at ``json_path``); every file is written atomically. Returns the files written."""
    payload = {r.key: {"published": r.published, "ours": r.ours} for r in rows}
    text = json.dumps(payload, indent=1, allow_nan=False)
    written = [write_text_atomic(out_dir / "reproduction.json", text)]
    if json_path is not None:
        written.append(write_text_atomic(json_path, text))
    figures = _figures(rows, out_dir)
    links = "".join(f"![{p.stem}]({p.name})\n" for p in figures)
    notes = "".join(f"- {n}\n" for n in NOTES)
    written.append(write_text_atomic(out_dir / "reproduction.md",
                                     "# Reproduction of the three papers\n\n" + notes + "\n"
                                     + markdown(rows) + "\n" + links))
    return [*written, *figures]
