"""``suspension/QuarterCar-v0`` and ``suspension/QuarterCarSemiActive-v0`` (Jeong et al. 2022)."""

from __future__ import annotations

from suspension_env.envs.base import COST_SECTION, SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.definitions import (
    QuarterCarDefinition,
    QuarterCarSemiActiveDefinition,
)
from suspension_env.registration import EnvDeclaration, ScenarioGrid

_COMMON = """
    ## Observation Space
    ``observation="sensors"`` (default), what Jeong et al. 2022 assumes a car measures:

    | index | observation | unit | source |
    |---|---|---|---|
    | 0 | sprung-mass acceleration + noise (300 µg/√Hz × ``sensor_noise``) | m/s² | eq (23) |
    | 1 | suspension stroke z_s − z_u + noise (σ = 0.1 mm) | m | eq (24) |
    | 2 | its rate through a 20 Hz first-order low-pass | m/s | eq (25) |
    | 3 | previous action | – | |

    ``observation="state"``: ``[z_s, z_u (m), ż_s, ż_u (m/s)]`` (eq 3) and the previous action.

    ## Starting State
    Static equilibrium on the drawn road (the car lifted by the road height at t = 0).

    ## Episode End
    No termination; truncation after ``duration_s`` (default 10 s = 1000 steps, at
    any ``control_dt``). Every step's ``info["metrics"]`` holds the episode's ride metrics so
    far, the last step's the whole episode's (see ``suspension/TractorCabin-v0``).

    ## Arguments
    As ``suspension/TractorCabin-v0``; ``road="random"`` draws a class from A–D, ``speed_kmh``
    is drawn from (30, 90) km/h, ``params`` is a
    :class:`~suspension_env.plants.quarter_car.QuarterCarParams` (Table 1: m_s / 4). The stroke
    is limited to ±0.10 m; beyond it a bump stop of 10 k_s = 350 kN/m acts.

    ## Version History
    * v0: initial release.
    """


class QuarterCarEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The 2-DOF quarter car of Jeong et al. 2022 (eqs 1–4, Table 1) with an active force actuator in
    parallel with its passive spring and damper. The agent sets the force every ``control_dt``
    to keep the body's vertical acceleration low on a seeded ISO 8608 road.

    ## Action Space
    ``Box(-1, 1, (1,), float32)``: force ``u = a · 3000 N`` (positive pushes body and wheel
    apart; the limit is an assumption, Jeong et al. 2022 assumes an ideal actuator). Finite actions
    outside [-1, 1] are clipped; NaN/inf or a wrong shape raise ``ValueError``.

    ## Rewards
    ``r = Σ w_i r_i``, each in ``info["rewards"]`` and each a mean over the step's physics
    substeps (see ``suspension/TractorCabin-v0``): ``comfort = −min((z̈_s / a_s)², 25)``
    with ``a_s = 1.60 m/s² · 2^(class − C) · √(v / 60 km/h)``, ``stroke = −(stroke / 0.10 m)²``,
    ``tire = −(k_t · tyre deflection / static load)²``, ``effort = −(u / 3000 N)²``, ``endstop
    = −1`` per step in contact; default weights 1, 0.1, 0.1, 0, 10 (see
    ``suspension/TractorCabin-v0``). The passive car (u = 0) scores about −1 per step.
    Reference hardware: the passive car, u = 0.
    """ + _COMMON + COST_SECTION

    definition_type = QuarterCarDefinition


class QuarterCarSemiActiveEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The 2-DOF quarter car of Jeong et al. 2022 (eqs 1–4, Table 1) whose passive damper b_s is
    replaced by a semi-active one (it can only dissipate: a force that would inject power falls back
    to the softest setting, the clipped-optimal rule). The agent sets it every ``control_dt``.

    ## Action Space
    ``Box(-1, 1, (1,), float32)``. ``action_mode="damping"`` (default): coefficient
    ``c = c_min (c_max / c_min)^((a + 1) / 2)`` with ``[c_min, c_max] = [500, 7000] N·s/m``
    (:func:`~suspension_env.devices.passenger_car_damper`); ``action_mode="force"``: desired
    force ``a · 3000 N``. Finite actions outside [-1, 1] are clipped; NaN/inf or a wrong shape
    raise ``ValueError``.

    ## Rewards
    As ``suspension/QuarterCar-v0`` with 1.34 m/s² in ``a_s``: the mid-range damper
    (1871 N·s/m) scores about −1 per step. Reference hardware: the
    passive damper b_s = 3500 N·s/m of Table 1.
    """ + _COMMON + COST_SECTION

    definition_type = QuarterCarSemiActiveDefinition


class QuarterCarVectorEnv(SuspensionVectorEnv):
    """Batched :class:`QuarterCarEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = QuarterCarDefinition


class QuarterCarSemiActiveVectorEnv(SuspensionVectorEnv):
    """Batched :class:`QuarterCarSemiActiveEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = QuarterCarSemiActiveDefinition


#: Suites of Jeong et al. 2022's cars: public roads at two speeds, and its single bump at 30 km/h (5
#: s), 5 seeds per cell (45 scenarios): enough that one end-stop contact cannot decide a ranking.
CAR_SUITES = (ScenarioGrid(("A", "B", "C", "D"), (40.0, 80.0), seeds_per_cell=5),
              ScenarioGrid(("bump",), (30.0,), seeds_per_cell=5, seed_offset=100,
                           duration_s=5.0))
#: km/h, the cars' unseen speed (the generalisation shift): motorway speed, above the suites'
#: 80 km/h and the default 30–90 km/h.
CAR_UNSEEN_SPEED_KMH = 120.0

#: The registration of this module's envs (:mod:`suspension_env.registration`).
ENV_SPECS = (
    EnvDeclaration(
        id=QuarterCarDefinition.env_id,
        entry_point=f"{__name__}:QuarterCarEnv",
        vector_entry_point=f"{__name__}:QuarterCarVectorEnv",
        suites=CAR_SUITES, order=2, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
    EnvDeclaration(
        id=QuarterCarSemiActiveDefinition.env_id,
        entry_point=f"{__name__}:QuarterCarSemiActiveEnv",
        vector_entry_point=f"{__name__}:QuarterCarSemiActiveVectorEnv",
        suites=CAR_SUITES, order=3, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
)
