"""``suspension/QuarterCarPreview-v0`` and ``suspension/FullCarPreview-v0``: Jeong et al. 2022's
active cars with a look-ahead road sensor (the sensor and its geometry: :mod:`~.extras`).

Everything but the observation is the active car's: the plant, the actuator, the reward, the
suites (:data:`~suspension_env.envs.quarter_car.CAR_SUITES`) and, for a seed, the road under the
wheels, the sensor noise and the parameter draws (the road is drawn longer by the farthest
preview distance: an ISO 8608 road is a window of one periodic realisation, the same for any
episode shorter than ``8 / (n_low · dx)`` of road, about 29 s at 90 km/h on the full car's grid,
so the preview car drives the feedback car's road; the preview noise is drawn after everything
else). Preview control itself: Tomizuka 1976 (optimal continuous finite preview), its discrete
form for suspensions in Hać 1992 and Marzbanrad et al. 2004; ``baselines.preview_lqr``.
"""

from __future__ import annotations

from typing import Any

from suspension_env.envs.base import SuspensionEnv, SuspensionVectorEnv
from suspension_env.envs.definitions import FullCarDefinition, QuarterCarDefinition
from suspension_env.envs.extras import PREVIEW_DEFAULTS, PreviewSensor
from suspension_env.envs.full_car import FullCarEnv
from suspension_env.envs.plant_definition import PlantDefinition
from suspension_env.envs.quarter_car import CAR_SUITES, CAR_UNSEEN_SPEED_KMH, QuarterCarEnv
from suspension_env.registration import EnvDeclaration
from suspension_env.roads.timing import wheel_names


class _PreviewMixin(PlantDefinition):
    """A look-ahead sensor on an active car: its keywords and its reading."""

    @classmethod
    def defaults(cls) -> dict[str, Any]:
        return {**super().defaults(), **PREVIEW_DEFAULTS}

    def road_length_m(self, speed_kmh: float) -> float:
        """The feedback car's road plus the farthest preview distance ahead (m)."""
        return super().road_length_m(speed_kmh) + max(self.config.preview_m)

    def preview_sensor(self) -> PreviewSensor:
        c = self.config
        return PreviewSensor(c.preview_m, c.preview_noise_m, c.preview_delay_s,
                             wheel_names(self.n_tracks, self.wheelbase_m))


class QuarterCarPreviewDefinition(_PreviewMixin, QuarterCarDefinition):
    """The active quarter car of Jeong et al. 2022 with a look-ahead road sensor."""

    env_id = "suspension/QuarterCarPreview-v0"


class FullCarPreviewDefinition(_PreviewMixin, FullCarDefinition):
    """The active full car of Jeong et al. 2022 with a look-ahead sensor on each front track."""

    env_id = "suspension/FullCarPreview-v0"


_PREVIEW = """
    ## Preview
    A look-ahead sensor (camera or lidar) reads the road height ``d`` metres ahead of each wheel
    for every ``d`` of ``preview_m`` (default 0.5, 1, 2, 3, 4, 5 m; each in [0, 30] m, strictly
    increasing): at the control instant ``t`` the wheel's own track at ``x = v (t − τ) + d``
    (``τ = preview_delay_s``, the sensor latency, in [0, 1] s, default 0) plus Gaussian noise of
    σ = ``preview_noise_m`` (in [0, 0.1] m, default 0; drawn at reset from the episode's
    Generator after every other draw, none when σ = 0). Before ``t = τ`` the sensor reads the
    road at the start. {rear}The observation inserts, after the sensor readings (or the
    state) and before the previous actions, the speed ``speed_m_s`` (m/s; a car knows it from
    its wheel speeds) and ``preview_<wheel>_<d>_m`` (m), wheel by wheel, distance by distance
    (``observation_names``). The rest (plant, actuator, reward, cost, suites; for a seed the
    road under the wheels, the sensor noise, the parameter draws) is ``{base}``'s.
"""

_FULL_REAR = """The rear wheels run on the front tracks
    ``l_f + l_r`` behind: their preview is the front track the front sensor has read, replayed
    with the wheelbase delay ``(l_f + l_r) / v`` as real preview suspensions do (each entry with
    its own noise sample, an assumption). """


def _doc(env: type, base_id: str, rear: str) -> str:
    doc = env.__doc__ or ""
    head, sep, tail = doc.partition("    ## Version History")
    return head + _PREVIEW.format(rear=rear, base=base_id) + sep + tail


class QuarterCarPreviewEnv(SuspensionEnv):
    __doc__ = _doc(QuarterCarEnv, "suspension/QuarterCar-v0", "")
    definition_type = QuarterCarPreviewDefinition


class FullCarPreviewEnv(SuspensionEnv):
    __doc__ = _doc(FullCarEnv, "suspension/FullCar-v0", _FULL_REAR)
    definition_type = FullCarPreviewDefinition


class QuarterCarPreviewVectorEnv(SuspensionVectorEnv):
    """Batched :class:`QuarterCarPreviewEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = QuarterCarPreviewDefinition


class FullCarPreviewVectorEnv(SuspensionVectorEnv):
    """Batched :class:`FullCarPreviewEnv`; sub-env ``i`` equals the single env reset with
    ``seed + i``."""

    definition_type = FullCarPreviewDefinition


#: The registration of this module's envs (:mod:`suspension_env.registration`): the active cars'
#: suites, so a preview controller and a feedback one are ranked on the same roads.
ENV_SPECS = (
    EnvDeclaration(
        id=QuarterCarPreviewDefinition.env_id,
        entry_point=f"{__name__}:QuarterCarPreviewEnv",
        vector_entry_point=f"{__name__}:QuarterCarPreviewVectorEnv",
        suites=CAR_SUITES, order=6, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
    EnvDeclaration(
        id=FullCarPreviewDefinition.env_id,
        entry_point=f"{__name__}:FullCarPreviewEnv",
        vector_entry_point=f"{__name__}:FullCarPreviewVectorEnv",
        suites=CAR_SUITES, order=7, unseen_speed_kmh=CAR_UNSEEN_SPEED_KMH),
)
