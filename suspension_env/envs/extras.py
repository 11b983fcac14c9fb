"""What an observation may carry beyond the sensors: the episode's context and a road preview.

**Context per episode.** ``reset(options={"params": {...}})`` gives one episode its own plant
parameters (named fields of the env's parameter dataclass, checked by the dataclass and by the
substep-stability check of :mod:`~suspension_env.envs.stability`, as ``params=`` is at make);
``context_in_obs=True`` appends the episode's normalised context to every observation
(:func:`context_names`): each randomisable parameter (masses and inertias, stiffnesses,
dampings: :data:`~suspension_env.envs.core.RANDOMIZE_PREFIXES`) as its relative deviation from
the nominal value, the speed relative to the middle of the configured range, the road's ISO 8608
class in octaves from class C (each class doubles the roughness amplitude, ISO 8608 Table 1 /
Ahn et al. 2023 Table 1) and a flag for the event roads (bump, sine sweep, paved/unpaved).
Contextual RL reads the same kind of vector (CARL, Benjamins et al. 2023; gymnax's ``EnvParams``).

**Road preview.** A look-ahead sensor (camera or lidar) reads the road height ``d`` metres ahead
of each wheel: the wheel's own track at ``x = v (t − τ) − lag + d`` (``τ`` the sensor latency),
the interpolation of the kernel (:func:`~suspension_env.envs.kernel.wheel_height`) at a negative
lag, plus seeded Gaussian noise. The rear wheels run on the front tracks, so their preview is the
front track ``L_wb`` behind, i.e. what the front sensor saw ``(L_wb − d) / v`` earlier (real
preview suspensions replay the front record for the rear axle; here each entry draws its own
noise sample, an assumption: the replayed record was read at another range).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numba import njit

from suspension_env.envs.kernel import wheel_height
from suspension_env.roads import ROAD_CLASSES
from suspension_env.validation import check_range

Array = np.ndarray

#: Road-class octave of class C, the reference of :func:`context_vector`'s road entry.
_C_INDEX = list(ROAD_CLASSES).index("C")
#: Largest preview distance (m): the range of automotive preview sensors (stereo cameras and
#: lidars resolve the road profile to some 10–30 m ahead at road speeds; assumption: 30 m).
MAX_PREVIEW_M = 30.0
#: Largest preview noise σ (m): 0.1 m is beyond the RMS height of any class A–E road over the
#: ride band, so a noisier preview carries no information (assumption).
MAX_PREVIEW_NOISE_M = 0.1
#: Largest preview latency (s): camera pipelines run at 20–100 ms (assumption: 1 s bounds it).
MAX_PREVIEW_DELAY_S = 1.0
#: Default distances ahead of each wheel (m): 0.5 m to 5 m, the order of a camera preview at
#: 0.1–0.5 s look-ahead at 40–80 km/h.
DEFAULT_PREVIEW_M = (0.5, 1.0, 2.0, 3.0, 4.0, 5.0)
PREVIEW_DEFAULTS = {"preview_m": DEFAULT_PREVIEW_M, "preview_noise_m": 0.0,
                    "preview_delay_s": 0.0}


# ------------------------------------------------------------------------------- context
def context_names(fields: Sequence[str]) -> tuple[str, ...]:
    """Names of the context entries (:func:`context_vector`) for the parameter ``fields`` (the
    randomisable ones, :func:`~suspension_env.envs.config.context_fields`), in observation
    order."""
    return (*(f"context_{name}_rel" for name in fields), "context_speed_rel",
            "context_road_class_octaves", "context_road_event")


def context_vector(fields: Sequence[str], nominal: Any, episode: Any, speed_kmh: float,
                   road: str, speed_range_kmh: tuple[float, float]) -> Array:
    """The episode's normalised context: each context parameter ``(p − p_nom) / |p_nom|``
    (dimensionless; ``p_nom`` = 0 counts as 1 in its unit), the speed ``v / v_mid − 1`` with
    ``v_mid`` the middle of ``speed_range_kmh``, the ISO 8608 class in octaves from C (0 for an
    event) and 1 for an event road (0 for a class)."""
    values = []
    for name in fields:
        p0, p = float(getattr(nominal, name)), float(getattr(episode, name))
        values.append((p - p0) / (abs(p0) if p0 != 0.0 else 1.0))
    mid = 0.5 * (speed_range_kmh[0] + speed_range_kmh[1])
    is_class = road in ROAD_CLASSES
    octaves = list(ROAD_CLASSES).index(road) - _C_INDEX if is_class else 0
    return np.array([*values, speed_kmh / mid - 1.0, float(octaves), 0.0 if is_class else 1.0])


def episode_params(nominal: Any, option: Any) -> Any:
    """The parameters ``options["params"]`` asks for: a mapping of field names to values
    applied to ``nominal`` (the dataclass checks each value), or an instance of its type.
    ``ValueError`` naming the unknown fields and the accepted ones."""
    cls = type(nominal)
    if isinstance(option, cls):
        return option
    if not isinstance(option, Mapping):
        raise ValueError(f"options['params'] must be a mapping of {cls.__name__} field names to "
                         f"values, or a {cls.__name__}, got {option!r}")
    fields = [f.name for f in dataclasses.fields(nominal)]
    unknown = sorted(set(option) - set(fields))
    if unknown:
        raise ValueError(f"options['params'] names unknown {cls.__name__} fields {unknown}; "
                         f"accepted: {fields}")
    return dataclasses.replace(nominal, **{k: float(v) for k, v in option.items()})


def check_context_flag(value: Any) -> bool:
    """``context_in_obs`` as a bool; ``ValueError`` for anything else."""
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"context_in_obs must be True or False, got {value!r}")
    return bool(value)


# ------------------------------------------------------------------------------- preview
def check_preview(values: Mapping[str, Any]) -> dict[str, Any]:
    """The validated preview keywords (``preview_m``, ``preview_noise_m``,
    ``preview_delay_s``); ``ValueError`` naming the keyword and its accepted range."""
    distances = values["preview_m"]
    if isinstance(distances, int | float) and not isinstance(distances, bool):
        distances = (distances,)
    if not isinstance(distances, Sequence | np.ndarray) or len(distances) == 0:
        raise ValueError(f"preview_m must be a distance (m) or a non-empty increasing sequence "
                         f"of distances in [0, {MAX_PREVIEW_M:g}] m, got {values['preview_m']!r}")
    for d in distances:
        check_range("preview_m entries", d, 0.0, MAX_PREVIEW_M)
    out = tuple(float(d) for d in distances)
    if any(b <= a for a, b in itertools.pairwise(out)):
        raise ValueError(f"preview_m must be strictly increasing (m), got {values['preview_m']!r}")
    check_range("preview_noise_m", values["preview_noise_m"], 0.0, MAX_PREVIEW_NOISE_M)
    check_range("preview_delay_s", values["preview_delay_s"], 0.0, MAX_PREVIEW_DELAY_S)
    return {"preview_m": out, "preview_noise_m": float(values["preview_noise_m"]),
            "preview_delay_s": float(values["preview_delay_s"])}


@njit(cache=True)
def preview_heights(profile: Array, x0: Array, dx: float, speed: Array, wheel_track: Array,
                    wheel_lag: Array, distances: Array, delay_s: float, t: Array,
                    substeps: int, dt: float, noise: Array, noise_m: float, out: Array) -> None:
    """``out[i, b·D + j]``: the preview of wheel ``b`` of row ``i`` at distance ``distances[j]``
    at its control instant ``t[i]``: the wheel's track at ``x = v (t − τ) − lag_b + d_j``
    (:func:`~suspension_env.envs.kernel.wheel_height` at lag ``lag_b + v τ − d_j``) plus
    ``noise_m · noise[i, t[i], b·D + j]`` (no noise read when ``noise_m`` is 0)."""
    n_d = distances.shape[0]
    for i in range(out.shape[0]):
        k = t[i] * substeps
        for b in range(wheel_track.shape[0]):
            for j in range(n_d):
                lag = wheel_lag[b] + speed[i] * delay_s - distances[j]
                z = wheel_height(profile, i, wheel_track[b], x0[i], dx, speed[i], lag, k, dt)
                if noise_m > 0.0:
                    z += noise_m * noise[i, t[i], b * n_d + j]
                out[i, b * n_d + j] = z


@dataclass(frozen=True)
class PreviewSensor:
    """A look-ahead sensor on each wheel: distances ahead (m), noise σ (m), latency (s)."""

    distances_m: tuple[float, ...]
    noise_m: float
    delay_s: float
    wheel_names: tuple[str, ...]

    @property
    def names(self) -> tuple[str, ...]:
        """The observation's names: the speed, then each wheel's preview, distance by
        distance."""
        return ("speed_m_s", *(f"preview_{w}_{d:g}_m" for w in self.wheel_names
                               for d in self.distances_m))

    @property
    def n_entries(self) -> int:
        return len(self.wheel_names) * len(self.distances_m)

    def draw_noise(self, rng: np.random.Generator, n_steps: int) -> Array | None:
        """One episode's noise (n_steps, entries) standard normals, or ``None`` (σ = 0: no
        number drawn)."""
        if self.noise_m == 0.0:
            return None
        return rng.standard_normal((n_steps, self.n_entries))

    def read(self, ep: Any, noise: Array) -> Array:
        """The speed (m/s) and the preview (m) of every row at its control instant: (N, 1 +
        entries)."""
        lay = ep.layout
        out = np.empty((ep.t.shape[0], self.n_entries))
        preview_heights(ep.profile, ep.profile_x0_m, lay.dx_m, ep.speed_mps, lay.wheel_track,
                        lay.wheel_lag_m, np.asarray(self.distances_m), self.delay_s, ep.t,
                        lay.substeps, lay.physics_dt, noise, self.noise_m, out)
        return np.hstack([ep.speed_mps[:, None], out])

