"""``suspension/Macpherson-v0``: the nonlinear Macpherson strut with a CVD (Sohn et al. 2004)."""

from __future__ import annotations

from suspension_env.envs.base import COST_SECTION, SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.definitions import MacphersonDefinition
from suspension_env.registration import EnvDeclaration, ScenarioGrid


class MacphersonEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The Macpherson strut quarter car of Sohn et al. (2004): a 453 kg sprung mass and a
    36 kg wheel on a rotating control arm, with the coil spring and a continuously variable
    damper (CVD) along the strut (nonlinear eqs 1–2, Table 1; stepped by RK4 at ``physics_dt``).
    The agent sets the CVD valve every ``control_dt`` to keep the body's vertical acceleration
    low at 60 km/h on a seeded ISO 8608 road.

    The CVD can only produce forces between its softest and hardest measured curves at the
    current strut velocity (Table 3, eq 55): it is semi-active, and a desired force is projected
    onto that interval.

    ## Action Space
    ``Box(-1, 1, (1,), float32)``. ``action_mode="damping"`` (default): valve hardness
    ``h = (a + 1) / 2`` from the softest (1.6 A, h = 0) to the hardest (0 A, h = 1) curve of
    Table 3, forces interpolated linearly between them. ``action_mode="force"``: desired force
    ``a · 3000 N`` projected by eq (55). Finite actions outside [-1, 1] are clipped; NaN/inf or
    a wrong shape raise ``ValueError``.

    ## Observation Space
    ``observation="sensors"`` (default): Sohn et al. 2004's single sprung-mass accelerometer.

    | index | observation | unit | source |
    |---|---|---|---|
    | 0 | body acceleration z̈_s + noise (300 µg/√Hz × ``sensor_noise``) | m/s² | eq (4) |
    | 1 | previous action | – | |

    ``observation="state"``: ``[z_s (m), ż_s (m/s), θ (rad), θ̇ (rad/s)]`` and the previous action.

    ## Rewards
    ``r = Σ w_i r_i``, each in ``info["rewards"]`` and each a mean over the step's physics
    substeps (see ``suspension/TractorCabin-v0``): ``comfort = −min((z̈_s / a_s)², 25)``
    with ``a_s = 0.83 m/s² · 2^(class − C) · √(v / 60 km/h)``, ``stroke = −(strut extension /
    0.09 m)²``, ``tire = −(k_t · tyre deflection / static load)²``, ``effort = −(f / 3000 N)²``,
    ``endstop = −1`` per step in contact; default weights 1, 0.1, 0.1, 0, 10 (see
    ``suspension/TractorCabin-v0``). The mid valve setting scores about −1 per step.

    ## Starting State
    Static equilibrium on the drawn road (the quarter car lifted by the road height); h = 0.5.

    ## Episode End
    No termination; truncation after ``duration_s`` (default 10 s = 1000 steps, at
    any ``control_dt``). Every step's ``info["metrics"]`` holds the episode's ride metrics so
    far, the last step's the whole episode's (see ``suspension/TractorCabin-v0``).

    ## Arguments
    As ``suspension/TractorCabin-v0``; ``road="random"`` draws a class from A–D,
    ``speed_kmh`` defaults to 60, ``params`` is a
    :class:`~suspension_env.plants.macpherson.MacphersonParams`. ``road="paved_unpaved"`` is
    Sohn et al. 2004's paved → unpaved → paved run in three equal thirds of the episode, on the ISO
    8608 classes ``paved_unpaved_classes`` (default ("D", "E")). The paper gives neither the run's
    classes nor a strut travel (its model has no end-stops). On D/E the passive damper stays
    within the ±0.09 m travel but for a few end-stop contacts (2–10 per 30 s run over the road
    seeds measured); ("E", "F"), whose passive RMS (5.3–7.9 m/s²) is nearer the published
    7.22 m/s², puts it on the end-stops 37–56 times per run, so the comparison would be about
    the end-stops rather than the controllers. :mod:`baselines.reproduce` reports both.

    The strut travel is ±0.09 m from static; beyond it an end-stop of 100 kN/m acts.
    Reference hardware (``reference_metrics()``): the passive damper c_p = 2000 N·s/m (Sect. 6).
    ``linear_model`` is the numerical linearisation at static equilibrium.

    ## Version History
    * v0: initial release.
    """ + COST_SECTION

    definition_type = MacphersonDefinition


class MacphersonVectorEnv(SuspensionVectorEnv):
    """Batched :class:`MacphersonEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = MacphersonDefinition


#: The registration of this module's env (:mod:`suspension_env.registration`). Suites, Sohn et al.
#: 2004: 60 km/h on classes A–D (10 seeds each), and its paved–unpaved run (30 s, 5 seeds): 45
#: scenarios, so that one end-stop contact cannot decide a ranking.
ENV_SPECS = (
    EnvDeclaration(
        id=MacphersonDefinition.env_id,
        entry_point=f"{__name__}:MacphersonEnv",
        vector_entry_point=f"{__name__}:MacphersonVectorEnv",
        suites=(ScenarioGrid(("A", "B", "C", "D"), (60.0,), seeds_per_cell=10),
                ScenarioGrid(("paved_unpaved",), (60.0,), seeds_per_cell=5, seed_offset=100,
                             duration_s=30.0)),
        order=1, unseen_speed_kmh=90.0),  # km/h: the generalisation's speed, 1.5 × the suites'
)
