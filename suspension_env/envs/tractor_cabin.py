"""``suspension/TractorCabin-v0``: the tractor cabin with a rear semi-active mount (Ahn et al.
2023)."""

from __future__ import annotations

from suspension_env.envs.base import COST_SECTION, SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.definitions import TractorDefinition
from suspension_env.registration import EnvDeclaration, ScenarioGrid


class TractorCabinEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The agricultural tractor half-car of Ahn et al. (2023): a 275 kg cabin on a
    2527 kg body (4 DOF, 8 states, eqs 23–28, Table 2), the cabin held by a stiff front rubber
    mount and a rear hydro-pneumatic mount whose damping is controllable. The agent sets the rear
    mount's damping every ``control_dt`` to keep the cabin's vertical acceleration low while the
    tractor drives over a seeded ISO 8608 road (eq 32) with the rear tyre following the front
    track ``L_wb / v`` later (eq 33).

    The damper is semi-active: it can only dissipate. With ``action_mode="force"`` a desired
    force that would inject power is replaced by the previous coefficient (Ahn et al. 2023 eq 31).

    ## Action Space
    ``Box(-1, 1, (1,), float32)``. ``action_mode="damping"`` (default): the coefficient
    ``c = c_min (c_max / c_min)^((a + 1) / 2)`` with ``[c_min, c_max] = [167, 13 354] N·s/m``
    (0.1–8 × critical damping of the rear mount mode,
    :func:`~suspension_env.devices.tractor_rear_damper`);
    ``a = 0`` is the geometric mid-range 1493 N·s/m. ``action_mode="force"``: desired force
    ``a · 2000 N``. Finite actions outside [-1, 1] are clipped; NaN/inf or a wrong shape raise
    ``ValueError``.

    ## Observation Space
    ``observation="sensors"`` (default), what Ahn et al. 2023's tractor measures — one LVDT on the
    rear mount (eq 38) and its low-pass-filtered derivative (Fig. 5 step 1):

    | index | observation | unit | source |
    |---|---|---|---|
    | 0 | rear mount deflection x2 + noise (σ = 0.1 mm × ``sensor_noise``) | m | eq (38) |
    | 1 | its rate through a 20 Hz first-order low-pass | m/s | Fig. 5 |
    | 2 | previous action | – | |

    ``observation="state"``: the 8 states x1…x8 (m, m/s; eqs 23–26) and the previous action.

    ## Rewards
    ``r = Σ w_i r_i``, each ``r_i`` reported in ``info["rewards"]`` and each the mean over the
    step's ``control_dt / physics_dt`` physics substeps (what happens between two control
    instants counts as much as what happens at them):
    ``comfort = −mean(min((z̈_c / a_s)², 25))`` (cabin CG acceleration, eq 34; ISO 2631
    Wk-weighted at the physics rate when ``comfort_weighting="Wk"``),
    ``stroke = −mean((x2 / 0.05 m)²)``, ``tire = −mean((k_t · tyre deflection / static
    load)²)``, ``effort = −mean((f / 2000 N)²)``, ``endstop = −1`` in a step touching an
    end-stop; default weights 1, 0.1, 0.1, 0, 10. The comfort scale follows the episode's ISO
    8608 road, ``a_s = 0.62 m/s² · 2^(class − C) · √(v / 6.5 km/h)`` (0.62 m/s² on events), so
    a mid-range constant damper scores about −1 per step on every class from 5 km/h up and the
    return measures the ride against its road, not the road's roughness. The cap (|z̈_c| = 5 a_s)
    keeps one end-stop impact from outweighing an episode; the ``endstop`` term prices it.

    ## Starting State
    Static equilibrium on the drawn road (all deflections zero; the road enters as velocity).
    The damper starts at the mid-range coefficient.

    ## Episode End
    No termination. Truncation after ``duration_s``, i.e. ``round(duration_s / control_dt)``
    steps (default 10 s = 1000 steps; nothing registers a ``max_episode_steps``, so
    ``duration_s=20`` runs 20 s at any ``control_dt``). ``gymnasium.make(...,
    max_episode_steps=m)`` may end it earlier. Every step's ``info["metrics"]`` holds the
    episode's ride metrics so far, so the step that ends it carries the whole episode's
    (whichever limit ended it). Every metric is over the physics-rate record (all substeps,
    1 kHz by default; never one sample per control step, which would alias the held action's
    intersample motion into Wk's 4–8 Hz band): RMS, peak, ISO 2631-1 a_w (Wk at the physics
    rate), VDV, MTVV and crest factor of the cabin acceleration, RMS and max stroke, RMS
    dynamic tyre load ratio, RMS force, end-stop contacts, passivity violations (physics
    substeps at which some actuator's power ``f · v_rel`` was positive, each substep counted
    once however many actuators inject, so at most the episode's substeps on every env: zero
    for semi-active hardware, a physics check) and infeasible commands (control steps at which
    some actuator's command would have injected power and was replaced by the device's rule).

    ## Arguments
    ``road`` ("random": class drawn each episode from ``road_classes``, default A–E; a class
    "A"…"H"; or "bump",
    "sine_sweep", "paved_unpaved" with ``paved_unpaved_classes`` (default ("E", "F"))),
    ``speed_kmh`` (default drawn from (3, 10)), ``duration_s``,
    ``control_dt`` (0.01 s), ``physics_dt`` (0.001 s), ``observation``, ``sensor_noise`` (1),
    ``actuator_lag_s`` (0), ``actuator_delay_s`` (0; whole control steps, shorter than the
    episode), ``action_mode``, ``reward_weights``,
    ``comfort_weighting`` (None, "Wk", "Wd"), ``params`` (a
    :class:`~suspension_env.plants.tractor.TractorParams`), ``randomize`` (None, or relative
    half-ranges ``{"mass": r, "stiffness": r, "damping": r}`` with r ≤ 0.5: each episode scales
    every mass and inertia (``m_*``, ``I_*``), stiffness (``k_*``) or damping (``c_*``, ``b_*``)
    field by its own factor from U(1 − r, 1 + r); ``env.unwrapped.episode_params`` is the draw,
    reward scales stay nominal). ``reset(options={"road": …, "speed_kmh": …})`` overrides the
    scenario for one episode; ``options={"params": {name: value, …}}`` sets named fields of the
    parameter dataclass for one episode (over ``randomize``'s draw, which keeps drawing the
    others), checked as ``params`` is (each field's range, the substep stability; unknown names
    raise ``ValueError``); the episode is then the env made with those ``params`` (its tyre-load
    and end-stop normalisations included). ``context_in_obs`` (False): True inserts the
    episode's normalised context before the previous actions (``observation_names``
    ``context_*``: each mass, stiffness and damping field as ``p / p_nom − 1``, the speed as
    ``v / v_mid − 1`` of the ``speed_kmh`` range, the ISO 8608 class in octaves from C, 1 on an
    event road), widening the observation space (docs/preview.md). Speeds are at most what
    ``physics_dt`` resolves of the road (636 km/h at 1 ms;
    :func:`~suspension_env.roads.max_speed_mps`). Unknown arguments raise ``TypeError``.

    Every step's ``info`` holds the physical signals (SI units): ``acc`` (cabin acceleration at
    the control instant, the end of the step: a sample, do not score a ride on it),
    ``acc_substeps`` (the step's physics-rate record, shape ``(control_dt / physics_dt,)``, at
    the end of every substep, ``physics_dt`` apart; its last entry is ``acc``), ``stroke`` and
    ``stroke_rate`` (rear mount), ``tire_defl``, ``force`` (applied mount force) and
    ``force_cmd`` (the force the action asked for), ``setting`` (the coefficient the valve
    applied this step, N·s/m — what a real valve controller knows; the CVD reports its hardness,
    active actuators their force), ``road`` (road height under each wheel),
    ``infeasible_command`` (the command would have injected power and was replaced),
    ``endstop`` (contact this step) and ``rewards``.

    The rear mount travel is ±0.05 m; beyond it an end-stop of stiffness k_rr = 618 599 N/m acts
    (``info["endstop"]``). Reference hardware (``reference_metrics()``): the rubber rear mount
    (k_rr, c_rr of Table 2) on the same road.

    ## Version History
    * v0: initial release.
    """ + COST_SECTION

    definition_type = TractorDefinition


class TractorCabinVectorEnv(SuspensionVectorEnv):
    """Batched :class:`TractorCabinEnv` (``gymnasium.make_vec(..., vectorization_mode=
    "vector_entry_point")``); sub-env ``i`` equals the single env reset with ``seed + i``."""

    definition_type = TractorDefinition


#: The registration of this module's env (:mod:`suspension_env.registration`). Suites, Ahn et al.
#: 2023: rotary work at 5 km/h on classes A–E, and transport up to 10 km/h; 6 seeds per cell (42
#: scenarios), so that one end-stop contact cannot decide a ranking.
ENV_SPECS = (
    EnvDeclaration(
        id=TractorDefinition.env_id,
        entry_point=f"{__name__}:TractorCabinEnv",
        vector_entry_point=f"{__name__}:TractorCabinVectorEnv",
        suites=(ScenarioGrid(("A", "B", "C", "D", "E"), (5.0,), seeds_per_cell=6),
                ScenarioGrid(("B", "D"), (10.0,), seeds_per_cell=6, seed_offset=100)),
        order=0, unseen_speed_kmh=15.0),  # km/h: the generalisation's, above the 3–10 default
)
