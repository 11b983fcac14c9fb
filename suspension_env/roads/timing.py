"""Distance → time: what each wheel sees when the vehicle drives along a road at constant speed.

Position convention: ``x`` (m) is measured along the road from the *front* wheel's position at
``t = 0``. At time ``t`` the front wheels are at ``x = v·t`` and the rear wheels at
``x = v·t − L_wb``, so the rear wheels see the front track ``Δt = L_wb / v`` later (Ahn et al. 2023,
eq (33)); before that they see the road behind the front axle (never zeros). Wheelbases:
tractor ``L_wb = L_tf + L_tr`` (Ahn et al. 2023, Table 2: 1.508 + 1.244 m), car ``l_f + l_r``
(Jeong et al. 2022, Table 1: 1.172 + 1.488 m).

Time grid: ``t_k = k·dt`` for ``k = 0 … n_steps``, ``n_steps = round(duration / dt)``.
Displacement is sampled on all ``n_steps + 1`` instants; road *velocity* (the tractor plant's road
input, Ahn et al. 2023 eq (37)) is the forward difference ``(z[k+1] − z[k]) / dt`` on the
``n_steps`` intervals, so a velocity held constant (zero-order hold) over ``[t_k, t_{k+1})``
integrates exactly to the sampled displacement: ``z[k] = z[0] + dt · Σ_{j<k} ż[j]``.

Wheel order (rows of the arrays): one track → ``("wheel",)`` or, with a wheelbase,
``("front", "rear")``; two tracks → ``("left", "right")`` or
``("front_left", "front_right", "rear_left", "rear_right")``, the corner numbering ①–④ of
Jeong et al. 2022 (Fig. 2).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from suspension_env.roads.iso8608 import ISO8608_BAND_CPM, N0_CPM, iso8608
from suspension_env.validation import check_positive, check_range

#: Spatial samples per shortest wavelength of the band when ``dx_m`` is chosen automatically; with
#: linear interpolation the amplitude error at the band edge is below 0.5 %.
_SAMPLES_PER_WAVELENGTH = 20


#: Spatial samples per shortest wavelength of the band on an environment's road grid
#: (:func:`profile_dx_m`): 20 by default, 6 for the full cars (memory, see there).
PROFILE_SAMPLES_PER_WAVELENGTH = 20


def profile_dx_m(band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
                 samples_per_wavelength: int = PROFILE_SAMPLES_PER_WAVELENGTH) -> float:
    """Spatial step (m) of the environments' road profiles: ``1 / (m · n_high)``, ``m`` samples
    per shortest wave of the ISO 8608 band.

    The step is set by the band alone, never by the speed or the physics step, so a road is one
    realisation in space whatever ``physics_dt`` reads it with (a step-size convergence study
    sees the same road). For the default 0.011–2.83 cycle/m band:

    * sampling: ``dx ≤ 1 / (2 n_high)`` = 0.177 m is required for the band to exist on the grid
      (:func:`~suspension_env.roads.iso8608.iso8608`);
    * linear interpolation between the samples is a triangle filter ``|H(n)| = sinc²(n·dx)``,
      and the slope a velocity-input plant sees a segment mean (``|H| = sinc(n·dx)``);
    * ``m = 20`` (dx = 17.7 mm, the step ``auto_dx_m`` gave below 64 km/h at 1 ms): the band
      edge keeps 99.2 % of its amplitude and a ``w = 2`` road 99.7 % of its slope variance.
      The tractor needs it: at 3–10 km/h its cabin's 2–8 Hz ride maps to 0.7–10 cycle/m, the
      top of the band and the grid's kinks beyond it (6 samples lowered its a_w by 4 %);
    * ``m = 6`` (dx = 58.9 mm), the full cars: the band edge (0.353 m waves, where the
      0.1–0.3 m tyre contact patch already filters the road, ISO 8608's reason for the edge)
      keeps 91 %, 1 cycle/m (the wheel hop's 12 Hz at 43 km/h) 98.9 %, the body modes'
      ≤ 0.2 cycle/m 99.95 %; over the 42–45 scenarios of the test suite the passive car's a_w
      moved by −0.3 % against the 17.7 mm grid's realisations. Two tracks over 10 s at 90 km/h
      (2.66 m behind the front axle, two spare steps) are then 2 × 4 300 float32 samples, 34 KB
      a row: 35 MB at 1 024 rows, where the four wheels' input at each of 10 010 substeps took
      328 MB (at ``m = 20`` the road alone would be 117 MB).
    """
    if isinstance(samples_per_wavelength, bool) or not isinstance(samples_per_wavelength, int) \
            or samples_per_wavelength < 2:
        raise ValueError("samples_per_wavelength must be an integer >= 2 (the band's Nyquist "
                         f"step), got {samples_per_wavelength!r}")
    return 1.0 / (samples_per_wavelength * float(band_cpm[1]))


def wheel_layout(n_tracks: int, wheelbase_m: float | None) -> tuple[np.ndarray, np.ndarray]:
    """Each wheel row's track index and its lag behind the front axle (m), in the order of
    :func:`wheel_names`: the rear wheels run on the front wheels' tracks ``L_wb`` behind
    (Ahn et al. 2023, eq (33))."""
    n_tracks = _check_tracks(n_tracks)
    _check_wheelbase(wheelbase_m)
    n_axles = 1 if wheelbase_m is None else 2
    tracks = np.tile(np.arange(n_tracks), n_axles)
    lag = np.repeat([0.0, 0.0 if wheelbase_m is None else float(wheelbase_m)][:n_axles],
                    n_tracks)
    return tracks, lag


@dataclass(frozen=True)
class RoadProfile:
    """One episode's road as spatial tracks on a uniform grid, driven at a constant speed.

    Attributes
    ----------
    x0_m, dx_m : float
        The tracks are sampled at ``x0_m + i·dx_m`` (m); ``x`` as in the module docstring (the
        front wheel at ``x = 0`` at ``t = 0``, so ``x0_m = −L_wb`` with a rear axle).
    tracks_m : ndarray, shape (n_tracks, n_x)
        Road height (m) of each track (left first).
    speed_mps : float
        Vehicle speed (m/s).
    """

    x0_m: float
    dx_m: float
    tracks_m: np.ndarray
    speed_mps: float

    def time_series(self, duration_s: float, dt_s: float, *,
                    wheelbase_m: float | None = None) -> RoadTimeSeries:
        """What each wheel sees at the instants ``k·dt_s`` (:func:`tracks_time_series`)."""
        return tracks_time_series(self.x0_m, self.dx_m, self.tracks_m, self.speed_mps,
                                  duration_s, dt_s, wheelbase_m=wheelbase_m)


def kmh_to_mps(speed_kmh: float) -> float:
    """Convert a speed in km/h to m/s (e.g. Sohn et al. 2004's 60 km/h, Ahn et al. 2023's 5
    km/h)."""
    check_positive("speed_kmh", speed_kmh)
    return speed_kmh / 3.6


def wheelbase_delay_s(wheelbase_m: float, speed_mps: float) -> float:
    """Rear-wheel delay ``Δt = L_wb / v`` (s), Ahn et al. 2023 eq (33)."""
    check_positive("wheelbase_m", wheelbase_m)
    check_positive("speed_mps", speed_mps)
    return wheelbase_m / speed_mps


@dataclass(frozen=True)
class RoadTimeSeries:
    """Road input per wheel on a uniform time grid.

    Attributes
    ----------
    t_s : ndarray, shape (n_steps + 1,)
        Sample instants (s), ``k · dt_s``.
    displacement_m : ndarray, shape (n_wheels, n_steps + 1)
        Road height under each wheel (m) at ``t_s``.
    velocity_mps : ndarray, shape (n_wheels, n_steps)
        Road vertical velocity (m/s) on each interval ``[t_k, t_{k+1})``: the forward difference
        of ``displacement_m``, so its zero-order-hold integral reproduces ``displacement_m``.
    wheels : tuple of str
        Name of each row (see the module docstring for the order).
    speed_mps, dt_s : float
        Vehicle speed (m/s) and time step (s).
    """

    t_s: np.ndarray
    displacement_m: np.ndarray
    velocity_mps: np.ndarray
    wheels: tuple[str, ...]
    speed_mps: float
    dt_s: float

    @property
    def n_steps(self) -> int:
        """Number of control intervals."""
        return self.velocity_mps.shape[-1]


def road_velocity(displacement_m: np.ndarray, dt_s: float) -> np.ndarray:
    """Forward-difference road velocity (m/s) whose ZOH integral is exactly ``displacement_m``.

    ``displacement_m`` has time on the last axis (length ``n + 1``); the result has length ``n``.
    """
    check_positive("dt_s", dt_s)
    z = np.asarray(displacement_m, dtype=float)
    if z.shape[-1] < 2:
        raise ValueError("displacement_m needs at least 2 samples along the last axis")
    return np.diff(z, axis=-1) / dt_s


def interpolate_profile(
    x0_m: float, dx_m: float, profile_m: np.ndarray, x_query_m: np.ndarray
) -> np.ndarray:
    """Linear interpolation of profiles on the uniform grid ``x0 + i·dx`` at ``x_query_m``.

    ``profile_m`` has shape ``(n_x,)`` or ``(n_tracks, n_x)``; ``x_query_m`` any shape
    (broadcast against the leading track axis as ``(n_tracks, *x_query.shape)``). Queries outside
    the grid raise ``ValueError``.
    """
    check_positive("dx_m", dx_m)
    z = np.asarray(profile_m, dtype=float)
    xq = np.asarray(x_query_m, dtype=float)
    n_x = z.shape[-1]
    if n_x < 2:
        raise ValueError(f"profile_m needs at least 2 samples along the last axis, got {n_x}")
    s = (xq - x0_m) / dx_m
    tol = 1e-9 * n_x
    if np.any(s < -tol) or np.any(s > n_x - 1 + tol):
        raise ValueError(f"x_query_m must lie in the profile's range [{x0_m}, "
                         f"{x0_m + (n_x - 1) * dx_m}] m, got [{xq.min()}, {xq.max()}] m")
    s = np.clip(s, 0.0, n_x - 1)
    i = np.minimum(np.floor(s).astype(np.int64), n_x - 2)
    frac = s - i
    return z[..., i] * (1.0 - frac) + z[..., i + 1] * frac


def _time_grid(speed_mps: float, duration_s: float, dt_s: float) -> tuple[int, np.ndarray]:
    check_positive("speed_mps", speed_mps)
    check_positive("duration_s", duration_s)
    check_positive("dt_s", dt_s)
    n_steps = round(duration_s / dt_s)
    if n_steps < 1:
        raise ValueError(f"duration_s must be >= dt_s, got duration_s={duration_s!r}, "
                         f"dt_s={dt_s!r}")
    return n_steps, np.arange(n_steps + 1) * dt_s


def wheel_names(n_tracks: int, wheelbase_m: float | None) -> tuple[str, ...]:
    """Names of the road's wheel rows (see the module docstring for the order)."""
    if n_tracks == 1:
        return ("wheel",) if wheelbase_m is None else ("front", "rear")
    if wheelbase_m is None:
        return ("left", "right")
    return ("front_left", "front_right", "rear_left", "rear_right")


def _wheel_positions(t_s: np.ndarray, speed_mps: float, wheelbase_m: float | None) -> np.ndarray:
    """Axle positions (m), shape (n_axles, n_t): front, then rear."""
    front = speed_mps * t_s
    return front[None] if wheelbase_m is None else np.stack([front, front - wheelbase_m])


def _check_tracks(n_tracks: int) -> int:
    if isinstance(n_tracks, bool) or n_tracks not in (1, 2):
        raise ValueError(f"n_tracks must be 1 (one track) or 2 (left and right), got {n_tracks!r}")
    return int(n_tracks)


def _check_wheelbase(wheelbase_m: float | None) -> None:
    if wheelbase_m is not None:
        check_positive("wheelbase_m", wheelbase_m)


def tracks_time_series(
    x0_m: float,
    dx_m: float,
    tracks_m: np.ndarray,
    speed_mps: float,
    duration_s: float,
    dt_s: float,
    *,
    wheelbase_m: float | None = None,
) -> RoadTimeSeries:
    """Resample spatial tracks at the wheel positions of a constant-speed drive.

    Parameters
    ----------
    x0_m, dx_m : float
        The tracks are sampled at ``x0_m + i·dx_m`` (m). With a wheelbase the grid must start at
        or before ``-wheelbase_m`` (where the rear wheels are at ``t = 0``).
    tracks_m : ndarray, shape (n_x,) or (n_tracks, n_x) with n_tracks in {1, 2}
        Road height (m) of one track, or of the left and right tracks.
    speed_mps, duration_s, dt_s : float
        Vehicle speed (m/s), duration (s) and time step (s).
    wheelbase_m : float, optional
        Distance front → rear axle (m); ``None`` for a single axle (quarter car).
    """
    _check_wheelbase(wheelbase_m)
    _, t = _time_grid(speed_mps, duration_s, dt_s)
    z = np.atleast_2d(np.asarray(tracks_m, dtype=float))
    n_tracks = _check_tracks(z.shape[0])
    axles = _wheel_positions(t, speed_mps, wheelbase_m)
    # (n_tracks, n_axles, n_t) → rows ordered axle-major: FL, FR, RL, RR.
    disp = interpolate_profile(x0_m, dx_m, z, axles)
    disp = np.swapaxes(disp, 0, 1).reshape(-1, t.size)
    return RoadTimeSeries(t, disp, road_velocity(disp, dt_s),
                          wheel_names(n_tracks, wheelbase_m), float(speed_mps), float(dt_s))


def profile_time_series(
    profile: Callable[[np.ndarray], np.ndarray],
    speed_mps: float,
    duration_s: float,
    dt_s: float,
    *,
    wheelbase_m: float | None = None,
    n_tracks: int = 1,
) -> RoadTimeSeries:
    """Time series of a closed-form profile ``z = profile(x_m)`` (m), evaluated exactly at the wheel
    positions (no interpolation), the same on every track (Jeong et al. 2022: "the bump is evenly
    applied to the left and right wheels")."""
    _check_wheelbase(wheelbase_m)
    n_tracks = _check_tracks(n_tracks)
    _, t = _time_grid(speed_mps, duration_s, dt_s)
    axles = np.asarray(profile(_wheel_positions(t, speed_mps, wheelbase_m)), dtype=float)
    disp = np.repeat(axles, n_tracks, axis=0)
    return RoadTimeSeries(t, disp, road_velocity(disp, dt_s),
                          wheel_names(n_tracks, wheelbase_m), float(speed_mps), float(dt_s))


def correlated_pair(
    first_m: np.ndarray, second_m: np.ndarray, correlation: float
) -> np.ndarray:
    """Left/right tracks ``(a, ρ·a + sqrt(1 − ρ²)·b)`` from two independent profiles a, b.

    If ``a`` and ``b`` are independent realisations with the same PSD, both tracks keep that PSD
    and their correlation coefficient (and coherence ``ρ²``) is ``ρ`` at every wavelength. Real
    roads are more coherent at long wavelengths than at short ones; a constant ``ρ`` is the
    simplest documented assumption (``ρ = 0``: independent tracks, ``ρ = 1``: identical tracks).
    """
    check_range("correlation", correlation, -1.0, 1.0)
    a = np.asarray(first_m, dtype=float)
    b = np.asarray(second_m, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"first_m and second_m must have the same shape, got {a.shape} and "
                         f"{b.shape}")
    return np.stack([a, correlation * a + math.sqrt(1.0 - correlation**2) * b])


def auto_dx_m(speed_mps: float, dt_s: float, band_cpm: tuple[float, float]) -> float:
    """Spatial step (m) used when none is given: ``max(v·dt, 1/(20·n_high))``.

    Coarser than 1/20 of the shortest wavelength makes linear interpolation attenuate the top of
    the band; finer than the distance travelled per step is useless (the time samples cannot
    resolve it) and costs FFT length — at tractor speeds and a 1 ms step, ``v·dt`` is ~1 mm.
    """
    check_positive("speed_mps", speed_mps)
    check_positive("dt_s", dt_s)
    return max(speed_mps * dt_s, 1.0 / (_SAMPLES_PER_WAVELENGTH * float(band_cpm[1])))


def max_speed_mps(dt_s: float, band_cpm: tuple[float, float] = ISO8608_BAND_CPM) -> float:
    """The fastest speed (m/s) whose road ``band_cpm`` the time samples ``dt_s`` apart resolve:
    the band's top temporal frequency ``v · n_high`` at most their Nyquist frequency
    ``1 / (2 dt)``, i.e. the road travelled per sample at most half the shortest wavelength.

    The road's spatial grid does not depend on it (:func:`profile_dx_m`); this is the limit of
    the time samples alone: a plant whose input is held over each step ``dt_s`` sees the band's
    shortest wave with at least two samples per period."""
    check_positive("dt_s", dt_s)
    return 0.5 / (float(band_cpm[1]) * dt_s)


def road_time_series(
    road_class: str | None,
    speed_mps: float,
    duration_s: float,
    dt_s: float,
    rng: np.random.Generator,
    *,
    wheelbase_m: float | None = None,
    n_tracks: int = 1,
    track_correlation: float = 0.0,
    waviness: float = 2.0,
    gd_n0_m3: float | None = None,
    within_class: bool = False,
    band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
    n0_cpm: float = N0_CPM,
    dx_m: float | None = None,
) -> RoadTimeSeries:
    """Random ISO 8608 road (see :func:`~suspension_env.roads.iso8608.iso8608`) per wheel.

    One spatial profile per track is drawn from ``rng`` over ``[−L_wb, v·T]`` (the left track
    first), right track mixed by ``track_correlation`` (:func:`correlated_pair`), then resampled at
    the wheel positions by linear interpolation (:func:`tracks_time_series`). The temporal band
    is ``band_cpm · speed_mps`` Hz; choose ``dt_s`` so that its Nyquist frequency covers it.

    Parameters
    ----------
    road_class, waviness, gd_n0_m3, within_class, band_cpm, n0_cpm
        As in :func:`~suspension_env.roads.iso8608.iso8608`.
    speed_mps : float
        Constant vehicle speed (m/s), > 0.
    duration_s, dt_s : float
        Duration and time step (s); ``round(duration_s / dt_s)`` intervals.
    rng : numpy.random.Generator
        Source of randomness (e.g. the env's ``self.np_random``).
    wheelbase_m : float, optional
        Axle distance (m) for the rear-wheel delay, Ahn et al. 2023 eq (33); ``None``: single axle.
    n_tracks : {1, 2}
        One track, or left and right tracks (full car).
    track_correlation : float
        Correlation coefficient ρ ∈ [−1, 1] between the left and right tracks (0: independent).
    dx_m : float, optional
        Spatial sample spacing (m); default :func:`auto_dx_m`.
    """
    n_tracks = _check_tracks(n_tracks)
    _check_wheelbase(wheelbase_m)
    check_range("track_correlation", track_correlation, -1.0, 1.0)
    _time_grid(speed_mps, duration_s, dt_s)
    if dx_m is None:
        dx_m = auto_dx_m(speed_mps, dt_s, band_cpm)
    behind = 0.0 if wheelbase_m is None else float(wheelbase_m)
    length = behind + speed_mps * round(duration_s / dt_s) * dt_s + dx_m  # one spare sample
    profiles = iso8608(road_class, length, dx_m, rng, waviness, gd_n0_m3=gd_n0_m3,
                       within_class=within_class, band_cpm=band_cpm, n0_cpm=n0_cpm,
                       size=n_tracks)
    if n_tracks == 2:
        profiles = correlated_pair(profiles[0], profiles[1], track_correlation)
    return tracks_time_series(-behind, dx_m, profiles, speed_mps, duration_s, dt_s,
                              wheelbase_m=wheelbase_m)


__all__ = [
    "PROFILE_SAMPLES_PER_WAVELENGTH",
    "RoadProfile",
    "RoadTimeSeries",
    "auto_dx_m",
    "correlated_pair",
    "interpolate_profile",
    "kmh_to_mps",
    "max_speed_mps",
    "profile_dx_m",
    "profile_time_series",
    "road_time_series",
    "road_velocity",
    "tracks_time_series",
    "wheel_layout",
    "wheelbase_delay_s",
]
