"""Jeong et al. 2022's LQR and LQ static-output-feedback controllers as :class:`Controller`
policies.

Each controller takes its gains from :mod:`baselines.lq_design`, designed on the env's nominal
parameters (``controller_spec.params``; with ``randomize`` the episode's vehicle differs from the
design, as a real car's differs from its model) and the Table 2 Bryson weights, and commands the
active force through the env's action map (``controller_spec.action_map``; the env clips it at
its force limit; Jeong et al. 2022 assumes an ideal actuator, so saturation is a departure from the
paper's setting).

=============  ===================  ===========================  =============================
name           env                  feedback                     observation
=============  ===================  ===========================  =============================
LQRq           QuarterCar-v0        ``u = −K_q x`` (eq 7)        ``"state"``
LQSOFq1        QuarterCar-v0        acc, stroke (eq 23)          ``"sensors"`` or ``"state"``
LQSOFq2        QuarterCar-v0        acc, stroke rate (eq 24)     ``"sensors"`` or ``"state"``
LQSOFq3        QuarterCar-v0        stroke, stroke rate (eq 25)  ``"sensors"`` or ``"state"``
LQRfq          FullCar-v0           ``u = −H x`` (eq 37)         ``"state"``
LQRf1 … f3     FullCar-v0           ``u = −K_f x`` (eq 19)       ``"state"``
LQSOFfq4       FullCar-v0           strokes, rates (eq 39–44)    ``"sensors"`` or ``"state"``
LQSOFfq5, fr5  FullCar-v0           strokes, rates (eq 45–47)    ``"sensors"`` or ``"state"``
LQSOFfq6, fr6  FullCar-v0           roll/pitch rates, strokes,   ``"sensors"`` or ``"state"``
                                    stroke rates (eq 49–53)
=============  ===================  ===========================  =============================

With ``observation="sensors"`` a SOF controller reads exactly its outputs from the env's sensors
(noisy, the stroke rate low-pass filtered): ``u = K_SOF y``. The body accelerometer of LQSOFq1
and q2 also sees the force being applied (``D_s u`` of eq 23–24); the paper resolves that
algebraic loop (eq 27), and so do we: the force held over the last step is known (the
observation's previous action), so ``u = (1 − K_SOF D_s)⁻¹ K_SOF (y − D_s u_prev)`` — exactly
eq (27) for noise-free sensors and no actuator lag or delay. With ``observation="state"`` the
outputs are computed from the state, ``u = V x`` (eq 28).
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from baselines import lq_design
from baselines.base import Controller
from baselines.env_ids import FULL_CAR, QUARTER_CAR
from suspension_env.envs.spec import ControllerSpec
from suspension_env.plants import full_car, quarter_car

Array = np.ndarray

#: Env sensor reading (``observation_names``) that measures each design output.
SENSOR_OF_OUTPUT = {
    "acc": "body_acc_m_s2",
    "stroke": "stroke_m",
    "stroke_rate": "stroke_rate_m_s",
    "roll_rate": "roll_rate_rad_s",
    "pitch_rate": "pitch_rate_rad_s",
    **{f"stroke_{c}": f"stroke_{c}_m" for c in full_car.CORNERS},
    **{f"stroke_rate_{c}": f"stroke_rate_{c}_m_s" for c in full_car.CORNERS},
}


_ENV_OF_PLANT = {"quarter_car": QUARTER_CAR, "full_car": FULL_CAR}


class _LQController(Controller):
    """Common part: check the env, design the gain, apply ``u = F x`` or ``u = K_SOF y``."""

    action_modes: ClassVar[tuple[str, ...]] = ("force",)
    design_name: ClassVar[str]
    plant: ClassVar[str]  # "quarter_car" or "full_car"

    #: True for the designs tuned by CMA-ES on Jeong et al. 2022's own car (Table 3 gains): offered
    #: on its env of ``plant`` only; the LQR designs follow from any car's parameters and apply to
    #: every active env of that plant (:meth:`_supports`).
    paper_tuned: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "plant" in cls.__dict__ and cls.paper_tuned:  # Jeong et al. 2022's active env
            cls.env_ids = (_ENV_OF_PLANT[cls.plant],)
        if "name" in cls.__dict__:  # each controller applies the design of its name
            cls.design_name = cls.name

    @classmethod
    def _supports(cls, spec: ControllerSpec) -> bool:
        return spec.plant == cls.plant and spec.device == "active"

    @classmethod
    def designed_for(cls) -> str:
        if cls.env_ids is not None:
            return str(list(cls.env_ids))
        return f"active envs of the {cls.plant} plant"

    def __init__(self, env: Any, *, seed: int = 1) -> None:
        super().__init__(env)
        if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
            raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
        self.design = lq_design.design(self.design_name, self.spec.params, seed=int(seed))
        states = quarter_car.STATES if self.plant == "quarter_car" else full_car.STATES
        self._n_states = len(states)
        names = self.spec.observation_names
        self._prev_action = [names.index(f"previous_action_{i}")
                             for i in range(self.n_actuators)]

    @property
    def state_feedback(self) -> Array:
        """The design's ``F`` with ``u = F x`` (N per state unit)."""
        return self.design.F

    def _forces(self, observation: Array) -> Array:
        return observation[:, : self._n_states] @ self.design.F.T

    def act(self, observation: Array) -> Array:
        return np.asarray(self.spec.action_map.force_action(self._forces(observation)), dtype=float)


class _LQR(_LQController):
    needs_state: ClassVar[bool] = True

    def __init__(self, env: Any) -> None:
        super().__init__(env)


class _SOF(_LQController):
    needs_state: ClassVar[bool] = False
    paper_tuned: ClassVar[bool] = True

    def __init__(self, env: Any, *, seed: int = 1) -> None:
        super().__init__(env, seed=seed)
        self._sensors = self.spec.observation == "sensors"
        if self._sensors:
            names = self.spec.observation_names
            missing = [o for o in self.design.outputs if SENSOR_OF_OUTPUT[o] not in names]
            if missing:
                raise ValueError(f"{self.name} needs the outputs {missing}, not among the env's "
                                 f"sensors {list(names)}")
            self._columns = [names.index(SENSOR_OF_OUTPUT[o]) for o in self.design.outputs]
            self._K = np.asarray(self.design.gain)
            if self.plant == "quarter_car":
                D = lq_design.quarter_sof_output(self.design_name, self.spec.params)[1]
            else:
                D = np.zeros((len(self.design.outputs), self.n_actuators))
            self._D = D
            # (I − K D)⁻¹ of eq (27); the identity when no output has a feed-through.
            self._loop = np.linalg.inv(np.eye(self.n_actuators) - self._K @ D)

    def _forces(self, observation: Array) -> Array:
        if not self._sensors:
            return super()._forces(observation)  # u = V x, eq (28)
        y = observation[:, self._columns]
        u_prev = observation[:, self._prev_action] * self.spec.force_scale_n
        return (y - u_prev @ self._D.T) @ self._K.T @ self._loop.T


# ------------------------------------------------------------------------- quarter car
class LQRq(_LQR):
    """LQRq (Jeong et al. 2022 eq 7): full-state LQR ``u = −K_q x`` minimising eq (5) with the Table
    2 Bryson weights; needs ``observation="state"`` of ``suspension/QuarterCar-v0``."""

    name = "LQRq"
    plant = "quarter_car"


class LQSOFq1(_SOF):
    """LQSOFq1 (eqs 22–23, 26–29): ``u = K_SOF1 [z̈_s, z_s − z_u]`` found by CMA-ES.

    Keyword-only ``seed``: the CMA-ES seed (int ≥ 0, default 1)."""

    name = "LQSOFq1"
    plant = "quarter_car"


class LQSOFq2(_SOF):
    """LQSOFq2 (eqs 22, 24, 26–29): ``u = K_SOF2 [z̈_s, ż_s − ż_u]`` found by CMA-ES.

    Keyword-only ``seed``: the CMA-ES seed (int ≥ 0, default 1)."""

    name = "LQSOFq2"
    plant = "quarter_car"


class LQSOFq3(_SOF):
    """LQSOFq3 (eqs 22, 25–31): ``u = q1 (z_s − z_u) + q2 (ż_s − ż_u)`` found by CMA-ES.

    Keyword-only ``seed``: the CMA-ES seed (int ≥ 0, default 1)."""

    name = "LQSOFq3"
    plant = "quarter_car"


# ---------------------------------------------------------------------------- full car
class LQRfq(_LQR):
    """LQRfq (eq 37): LQRq of the quarter car (``m_s / 4``, front corner) at every corner of
    ``suspension/FullCar-v0``; needs ``observation="state"``."""

    name = "LQRfq"
    plant = "full_car"


class LQRf1(_LQR):
    """LQRf1 (eqs 18–19): full-car LQR of eq (18); needs ``observation="state"``."""

    name = "LQRf1"
    plant = "full_car"


class LQRf2(_LQR):
    """LQRf2 (eqs 19–20): full-car LQR of eq (20); needs ``observation="state"``."""

    name = "LQRf2"
    plant = "full_car"


class LQRf3(_LQR):
    """LQRf3 (eqs 19, 21): full-car LQR of eq (21); needs ``observation="state"``."""

    name = "LQRf3"
    plant = "full_car"


class LQSOFfq4(_SOF):
    """LQSOFfq4 (eqs 38–44): LQSOFq3's ``[q1, q2]`` on every corner's stroke and stroke rate.

    Keyword-only ``seed``: the CMA-ES seed of LQSOFq3 (int ≥ 0, default 1)."""

    name = "LQSOFfq4"
    plant = "full_car"


class LQSOFfq5(_SOF):
    """LQSOFfq5 (eqs 45–47): ``[q1 I, q2 I]`` on strokes and rates, CMA-ES on eq (20).

    Keyword-only ``seed``: the CMA-ES seed (int ≥ 0, default 1)."""

    name = "LQSOFfq5"
    plant = "full_car"


class LQSOFfr5(_SOF):
    """LQSOFfr5 (eqs 45–47 with eq 21): as LQSOFfq5 with the roll/pitch objective eq (21).

    Keyword-only ``seed``: the CMA-ES seed (int ≥ 0, default 1)."""

    name = "LQSOFfr5"
    plant = "full_car"


class LQSOFfq6(_SOF):
    """LQSOFfq6 (eqs 48–53): roll and pitch rates, strokes and stroke rates, five gains
    (eq 52) by CMA-ES on eq (20). Keyword-only ``seed`` (int ≥ 0, default 1)."""

    name = "LQSOFfq6"
    plant = "full_car"


class LQSOFfr6(_SOF):
    """LQSOFfr6 (eqs 48–53 with eq 21): as LQSOFfq6 with the objective eq (21).
    Keyword-only ``seed`` (int ≥ 0, default 1)."""

    name = "LQSOFfr6"
    plant = "full_car"


#: Every controller of this module by its registry name (the paper's names).
LQ_CONTROLLERS: dict[str, type[Controller]] = {
    cls.name: cls for cls in (LQRq, LQSOFq1, LQSOFq2, LQSOFq3, LQRfq, LQRf1, LQRf2, LQRf3,
                              LQSOFfq4, LQSOFfq5, LQSOFfr5, LQSOFfq6, LQSOFfr6)
}
