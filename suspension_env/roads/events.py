"""Deterministic road events and the mixed-surface run of Sohn et al. 2004.

* :func:`one_minus_cos_bump` — single bump of Jeong et al. 2022 (Fig. 8, CarMaker, 30 km/h). The
  paper only shows the bump in a figure; its height and length here are stated assumptions
  (arguments).
* :func:`sine_sweep_bump` — Jeong et al. 2022's "sine-sweep bump" (Fig. 11), "a bump profile [that]
  can generate a wide range of frequencies", used for frequency responses. Defined here as a train
  of 1 − cos bumps of constant height whose spatial frequency sweeps linearly with distance (so
  also linearly in time at constant speed).
* :func:`paved_unpaved_paved` — Sohn et al. 2004, Section 5: "driven on a paved road for 10 sec, a
  standard unpaved road for 10 sec, and again on a paved road for 10 sec, sequentially, at the
  speed of 60 km/h".
"""

from __future__ import annotations

import math

import numpy as np

from suspension_env.roads.iso8608 import (
    ISO8608_BAND_CPM,
    N0_CPM,
    _resolve_gd,
    iso8608,
)
from suspension_env.roads.timing import RoadTimeSeries, auto_dx_m, tracks_time_series
from suspension_env.validation import check_nonnegative, check_positive, check_range

#: Sohn et al. 2004's speed for the paved → unpaved → paved run (m/s): 60 km/h.
SOHN2004_SPEED_MPS: float = 60.0 / 3.6

#: Jeong et al. 2022's speed for the bump tests (m/s): 30 km/h.
JEONG2022_SPEED_MPS: float = 30.0 / 3.6


def one_minus_cos_bump(
    x_m: np.ndarray, height_m: float = 0.1, length_m: float = 4.0, start_m: float = 5.0
) -> np.ndarray:
    """Single 1 − cos bump: ``z = (h/2)·(1 − cos(2π (x − x_s) / L))`` on ``[x_s, x_s + L]``, else 0.

    Continuous with continuous slope; peak ``h`` at ``x_s + L/2``. Defaults (assumption: Jeong et
    al. 2022 gives the bump only as Fig. 8): 0.10 m high, 4.0 m long, starting 5 m ahead of the
    front wheel; at 30 km/h it lasts 0.48 s. On the linear quarter car of Jeong et al. 2022 (Table
    1: m_s/4, m_u = 62 kg, k_s = 35 000 N/m, b_s = 3 500 N·s/m, k_t = 391 961 N/m) it gives
    peak-to-peak sprung acceleration 13.0 m/s², stroke 0.119 m and tyre deflection 0.017 m, against
    the passive row of Jeong et al. 2022 Table 4 (CarMaker, nonlinear full car): 8.5 m/s², 0.138 m,
    0.019 m. No single (h, L) matches all three on the linear model (h = 0.1 m, L = 3 m: 16.9 m/s²,
    0.133 m,
    0.022 m; L = 5 m: 10.5 m/s², 0.104 m, 0.014 m).

    Parameters
    ----------
    x_m : array_like
        Positions along the road (m), any shape.
    height_m : float
        Peak height ``h`` (m), >= 0 (0 gives a flat road).
    length_m : float
        Bump length ``L`` (m), > 0.
    start_m : float
        Position ``x_s`` (m) where the bump begins.
    """
    check_nonnegative("height_m", height_m)
    check_positive("length_m", length_m)
    _check_finite_position("start_m", start_m)
    s = (np.asarray(x_m, dtype=float) - start_m) / length_m
    inside = (s >= 0.0) & (s <= 1.0)
    return np.where(inside, 0.5 * height_m * (1.0 - np.cos(2.0 * np.pi * s)), 0.0)


def sine_sweep_cycles(n_start_cpm: float, n_end_cpm: float, length_m: float) -> int:
    """Whole number of bumps in a sweep of nominal length L: ``max(1, round(L·(n_s + n_e)/2))``."""
    check_positive("n_start_cpm", n_start_cpm)
    check_positive("n_end_cpm", n_end_cpm)
    check_positive("length_m", length_m)
    return max(1, round(length_m * (n_start_cpm + n_end_cpm) / 2.0))


def sine_sweep_bump(
    x_m: np.ndarray,
    height_m: float = 0.02,
    n_start_cpm: float = 0.05,
    n_end_cpm: float = 2.5,
    length_m: float = 100.0,
    start_m: float = 5.0,
) -> np.ndarray:
    """Sine-sweep bump: 1 − cos bumps of constant height with a linear spatial-frequency sweep.

    ``z = (h/2)·(1 − cos φ(s))`` for ``s = x − x_s ∈ [0, L']`` and 0 elsewhere, with phase
    ``φ(s) = 2π (n_s·s + (n_e − n_s)·s² / (2L'))``, i.e. the local spatial frequency
    ``n(s) = n_s + (n_e − n_s)·s / L'`` goes linearly from ``n_s`` to ``n_e`` cycle/m (at speed v
    the temporal frequency is ``n·v`` Hz, sweeping linearly in time). The sweep length ``L'`` is
    the nominal ``length_m`` rounded so that the train holds a whole number of bumps
    (:func:`sine_sweep_cycles`): ``L' = 2·N / (n_s + n_e)``; then ``φ(L') = 2πN`` and profile and
    slope are continuous at both ends.

    Defaults (assumption, Jeong et al. 2022 shows the profile only as Fig. 11): 0.02 m high, 0.05 →
    2.5 cycle/m over ~100 m; at Jeong et al. 2022's 30 km/h that is 0.42 → 20.8 Hz in 24 s, which
    covers the body (≈1–2 Hz) and wheel-hop (≈10–13 Hz) modes and ISO 2631's 4–10 Hz band.
    """
    check_nonnegative("height_m", height_m)
    n_cycles = sine_sweep_cycles(n_start_cpm, n_end_cpm, length_m)
    _check_finite_position("start_m", start_m)
    sweep = 2.0 * n_cycles / (n_start_cpm + n_end_cpm)
    s = np.asarray(x_m, dtype=float) - start_m
    inside = (s >= 0.0) & (s <= sweep)
    phase = 2.0 * np.pi * (n_start_cpm * s + (n_end_cpm - n_start_cpm) * s**2 / (2.0 * sweep))
    return np.where(inside, 0.5 * height_m * (1.0 - np.cos(phase)), 0.0)


def sine_sweep_length_m(n_start_cpm: float = 0.05, n_end_cpm: float = 2.5,
                        length_m: float = 100.0) -> float:
    """Actual sweep length ``L'`` (m) of :func:`sine_sweep_bump` for the same arguments."""
    return 2.0 * sine_sweep_cycles(n_start_cpm, n_end_cpm, length_m) / (n_start_cpm + n_end_cpm)


def paved_unpaved_paved_profile(
    rng: np.random.Generator,
    speed_mps: float = SOHN2004_SPEED_MPS,
    segment_s: tuple[float, float, float] = (10.0, 10.0, 10.0),
    *,
    paved_class: str | None = "E",
    unpaved_class: str | None = "F",
    paved_gd_n0_m3: float | None = None,
    unpaved_gd_n0_m3: float | None = None,
    waviness: float = 2.0,
    band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
    n0_cpm: float = N0_CPM,
    transition_m: float = 1.0,
    dx_m: float = 0.01,
    start_m: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Spatial profile of Sohn et al. 2004's paved → unpaved → paved run: ``(x_m, z_m)``.

    One unit-roughness ISO 8608 realisation ``u(x)`` (``G_d(n0) = 1 m³``, drawn from ``rng``) is
    scaled by ``sqrt(G_d(n0))`` of the current surface, ``z = sqrt(G_d(x))·u(x)``, so the profile
    is continuous at the surface changes; the scale changes over ``transition_m`` with a
    raised-cosine ramp. Segment lengths are ``speed_mps · segment_s``; the grid starts at
    ``start_m`` (the front wheel at t = 0) and covers the whole run plus one sample.

    Class choice (assumption, calibrated against the Macpherson plant later): Sohn et al. 2004 names
    the surfaces only "paved" and "standard unpaved", but its passive RMS sprung acceleration is
    7.22 m/s² over the run (and skyhook 6.63 m/s² on the unpaved part alone), which is far above
    what smooth paved roads produce. An equivalent linear quarter car (m_s = 453 kg, m_u = 36 kg,
    k_t = 183 887 N/m, wheel rate 12–18 kN/m, wheel damping 1.4–2 kN·s/m) at 60 km/h gives RMS
    accelerations of 3.2–3.8 m/s² on class E and 6.3–7.6 m/s² on class F, so the defaults are
    E ("paved", a degraded surface) and F ("unpaved"), one class apart; both are arguments.
    """
    check_positive("speed_mps", speed_mps)
    durations = _check_segments(segment_s)
    check_nonnegative("transition_m", transition_m)
    check_positive("dx_m", dx_m)
    _check_finite_position("start_m", start_m)
    gd_paved = _resolve_gd(paved_class, paved_gd_n0_m3, False, rng)
    gd_unpaved = _resolve_gd(unpaved_class, unpaved_gd_n0_m3, False, rng)

    edges = start_m + speed_mps * np.cumsum((0.0, *durations))
    length = edges[-1] - start_m + dx_m
    unit = iso8608(None, length, dx_m, rng, waviness, gd_n0_m3=1.0, band_cpm=band_cpm,
                   n0_cpm=n0_cpm)
    x = start_m + dx_m * np.arange(unit.size)
    # Scale: paved → unpaved at edges[1], unpaved → paved at edges[2].
    scale = math.sqrt(gd_paved) + (math.sqrt(gd_unpaved) - math.sqrt(gd_paved)) * (
        _ramp(x, edges[1], transition_m) - _ramp(x, edges[2], transition_m))
    return x, scale * unit


def paved_unpaved_paved(
    rng: np.random.Generator,
    dt_s: float,
    speed_mps: float = SOHN2004_SPEED_MPS,
    segment_s: tuple[float, float, float] = (10.0, 10.0, 10.0),
    *,
    paved_class: str | None = "E",
    unpaved_class: str | None = "F",
    paved_gd_n0_m3: float | None = None,
    unpaved_gd_n0_m3: float | None = None,
    waviness: float = 2.0,
    band_cpm: tuple[float, float] = ISO8608_BAND_CPM,
    transition_m: float = 1.0,
    dx_m: float | None = None,
) -> RoadTimeSeries:
    """Sohn et al. 2004's run as a single-wheel time series (the Macpherson quarter car).

    See :func:`paved_unpaved_paved_profile` for the surfaces; the duration is ``sum(segment_s)``.
    """
    durations = _check_segments(segment_s)
    if dx_m is None:
        dx_m = auto_dx_m(speed_mps, dt_s, band_cpm)
    x, z = paved_unpaved_paved_profile(
        rng, speed_mps, durations, paved_class=paved_class, unpaved_class=unpaved_class,
        paved_gd_n0_m3=paved_gd_n0_m3, unpaved_gd_n0_m3=unpaved_gd_n0_m3, waviness=waviness,
        band_cpm=band_cpm, transition_m=transition_m, dx_m=dx_m)
    return tracks_time_series(x[0], dx_m, z, speed_mps, sum(durations), dt_s)


def _ramp(x: np.ndarray, centre_m: float, width_m: float) -> np.ndarray:
    """0 → 1 raised-cosine step centred on ``centre_m`` over ``width_m`` (a hard step if 0)."""
    if width_m == 0.0:
        return (x >= centre_m).astype(float)
    s = np.clip((x - centre_m) / width_m + 0.5, 0.0, 1.0)
    return 0.5 * (1.0 - np.cos(np.pi * s))


def _check_segments(segment_s: tuple[float, float, float]) -> tuple[float, float, float]:
    try:
        durations = tuple(float(v) for v in segment_s)
    except (TypeError, ValueError):
        raise ValueError(f"segment_s must be 3 durations (s) > 0, got {segment_s!r}") from None
    if len(durations) != 3:
        raise ValueError(f"segment_s must be 3 durations (s) > 0, got {segment_s!r}")
    for i, d in enumerate(durations):
        check_positive(f"segment_s[{i}]", d)
    return durations  # type: ignore[return-value]


def _check_finite_position(name: str, value: float) -> None:
    check_range(name, value, -1e12, 1e12)


__all__ = [
    "JEONG2022_SPEED_MPS",
    "SOHN2004_SPEED_MPS",
    "one_minus_cos_bump",
    "paved_unpaved_paved",
    "paved_unpaved_paved_profile",
    "sine_sweep_bump",
    "sine_sweep_cycles",
    "sine_sweep_length_m",
]
