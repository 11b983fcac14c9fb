"""``suspension/FullCar-v0`` and ``suspension/FullCarSemiActive-v0`` (Jeong et al. 2022, 7 DOF)."""

from __future__ import annotations

from suspension_env.envs.base import COST_SECTION, SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.definitions import FullCarDefinition, FullCarSemiActiveDefinition
from suspension_env.envs.quarter_car import CAR_SUITES, CAR_UNSEEN_SPEED_KMH
from suspension_env.registration import EnvDeclaration

_COMMON = """
    Corners are ordered front-left, front-right, rear-left, rear-right (Jeong et al. 2022's ①–④).

    ## Observation Space
    ``observation="sensors"`` (default), what Jeong et al. 2022 assumes a car measures (eqs 38,
    48–49):

    | index | observation | unit |
    |---|---|---|
    | 0 | body CG vertical acceleration + noise (300 µg/√Hz × ``sensor_noise``) | m/s² |
    | 1–4 | suspension strokes + noise (σ = 0.1 mm) | m |
    | 5–8 | stroke rates through a 20 Hz first-order low-pass | m/s |
    | 9–10 | roll and pitch rates + gyro noise (0.01 °/s/√Hz) | rad/s |
    | 11–14 | previous actions | – |

    ``observation="state"``: the 14 states of eq (16) (m, rad, m/s, rad/s) and the previous
    actions.

    ## Starting State
    Static equilibrium on the drawn road (the four wheels' road heights at t = 0).

    ## Episode End
    No termination; truncation after ``duration_s`` (default 10 s = 1000 steps, at
    any ``control_dt``). Every step's ``info["metrics"]`` holds the episode's ride metrics so
    far, the last step's the whole episode's (see ``suspension/TractorCabin-v0``).

    ## Arguments
    As ``suspension/TractorCabin-v0``; ``road="random"`` draws a class from A–D for two
    independent left/right tracks, the rear wheels following the front ones ``(l_f + l_r) / v``
    later; ``speed_kmh`` is drawn from (30, 90) km/h; ``params`` is a
    :class:`~suspension_env.plants.full_car.FullCarParams`. Strokes are limited to ±0.10 m;
    beyond it a bump stop of 10 × the mean spring rate acts.

    ## Version History
    * v0: initial release.
    """


class FullCarEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The 7-DOF full car of Jeong et al. 2022 (eqs 5–17, Table 1): body heave, roll and pitch and four
    wheels, with an active force actuator in parallel with each corner's spring and damper.

    ## Action Space
    ``Box(-1, 1, (4,), float32)``: corner forces ``u_i = a_i · 3000 N`` (an assumed limit;
    Jeong et al. 2022 assume ideal actuators). Finite actions outside [-1, 1] are clipped; NaN/inf
    or a wrong shape raise ``ValueError``.

    ## Rewards
    ``r = Σ w_i r_i``, each in ``info["rewards"]`` and each a mean over the step's physics
    substeps (see ``suspension/TractorCabin-v0``): ``comfort = −min((z̈_c /
    a_s)², 25)`` (CG heave) with ``a_s = 0.80 m/s² · 2^(class − C) · √(v / 60 km/h)``, ``stroke =
    −mean((stroke / 0.10 m)²)``, ``tire = −mean((k_t · tyre deflection / static load)²)``,
    ``effort = −mean((u / 3000 N)²)``, ``endstop = −1`` per step in contact; default weights 1,
    0.1, 0.1, 0, 10 (see ``suspension/TractorCabin-v0``). The passive car scores about −1 per
    step. Reference hardware: the
    passive car, u = 0.
    """ + _COMMON + COST_SECTION

    definition_type = FullCarDefinition


class FullCarSemiActiveEnv(SuspensionEnv):
    __doc__ = """
    ## Description
    The 7-DOF full car of Jeong et al. 2022 whose four passive dampers are replaced by semi-active
    ones (clipped-optimal rule: a force that would inject power falls back to the softest setting).

    ## Action Space
    ``Box(-1, 1, (4,), float32)``. ``action_mode="damping"`` (default): per corner
    ``c = c_min (c_max / c_min)^((a + 1) / 2)``, ``[c_min, c_max] = [500, 7000] N·s/m``;
    ``action_mode="force"``: desired forces ``a · 3000 N``. Finite actions outside [-1, 1] are
    clipped; NaN/inf or a wrong shape raise ``ValueError``.

    ## Rewards
    As ``suspension/FullCar-v0`` with 0.73 m/s² in ``a_s``: the mid-range dampers score
    about −1 per step. Reference hardware: the passive dampers of
    Table 1.
    """ + _COMMON + COST_SECTION

    definition_type = FullCarSemiActiveDefinition


class FullCarVectorEnv(SuspensionVectorEnv):
    """Batched :class:`FullCarEnv`; sub-env ``i`` equals the single env reset with ``seed + i``."""

    definition_type = FullCarDefinition


class FullCarSemiActiveVectorEnv(SuspensionVectorEnv):
    """Batched :class:`FullCarSemiActiveEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = FullCarSemiActiveDefinition


#: The registration of this module's envs (:mod:`suspension_env.registration`); the suites of
#: Jeong et al. 2022's cars (:data:`~suspension_env.envs.quarter_car.CAR_SUITES`).
ENV_SPECS = (
    EnvDeclaration(
        id=FullCarDefinition.env_id,
        entry_point=f"{__name__}:FullCarEnv",
        vector_entry_point=f"{__name__}:FullCarVectorEnv",
        suites=CAR_SUITES, order=4, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
    EnvDeclaration(
        id=FullCarSemiActiveDefinition.env_id,
        entry_point=f"{__name__}:FullCarSemiActiveEnv",
        vector_entry_point=f"{__name__}:FullCarSemiActiveVectorEnv",
        suites=CAR_SUITES, order=5, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
)
