"""Road inputs: ISO 8608 random profiles, distance → time per wheel, events, shaping filter.

* :mod:`~suspension_env.roads.iso8608` — classes A–H (Ahn et al. 2023, eq (32), Table 1), profiles.
* :mod:`~suspension_env.roads.timing` — constant-speed resampling, wheelbase delay (Ahn et al. 2023,
  eq (33)), left/right tracks, road velocity consistent with displacement, and the envs' fixed
  spatial grid (:func:`~suspension_env.roads.timing.profile_dx_m`, set by the ISO 8608 band).
* :mod:`~suspension_env.roads.events` — 1 − cos bump and sine-sweep bump (Jeong et al. 2022), the
  paved → unpaved → paved run (Sohn et al. 2004).
* :mod:`~suspension_env.roads.shaping_filter` — road as filtered white noise (Sohn et al. 2004,
  eqs (5)–(11)).

All lengths in m, spatial frequencies in cycle/m (``_cpm``), speeds in m/s (``_mps``), times in s.
"""

from __future__ import annotations

from suspension_env.roads.events import (
    JEONG2022_SPEED_MPS,
    SOHN2004_SPEED_MPS,
    one_minus_cos_bump,
    paved_unpaved_paved,
    paved_unpaved_paved_profile,
    sine_sweep_bump,
    sine_sweep_cycles,
    sine_sweep_length_m,
)
from suspension_env.roads.iso8608 import (
    ISO8608_BAND_CPM,
    N0_CPM,
    ROAD_CLASSES,
    RoadClass,
    draw_gd_n0,
    iso8608,
    iso8608_psd,
    iso8608_variance,
    road_class_gd_n0,
)
from suspension_env.roads.shaping_filter import (
    SHAPING_NOISE_INTENSITY,
    discretize_shaping_filter,
    iso8608_shaping_coefficients,
    shaping_filter,
    shaping_filter_samples,
    spatial_psd,
    temporal_psd,
)
from suspension_env.roads.timing import (
    PROFILE_SAMPLES_PER_WAVELENGTH,
    RoadProfile,
    RoadTimeSeries,
    auto_dx_m,
    correlated_pair,
    interpolate_profile,
    kmh_to_mps,
    max_speed_mps,
    profile_dx_m,
    profile_time_series,
    road_time_series,
    road_velocity,
    tracks_time_series,
    wheel_layout,
    wheel_names,
    wheelbase_delay_s,
)

__all__ = [
    "ISO8608_BAND_CPM",
    "JEONG2022_SPEED_MPS",
    "N0_CPM",
    "PROFILE_SAMPLES_PER_WAVELENGTH",
    "ROAD_CLASSES",
    "SHAPING_NOISE_INTENSITY",
    "SOHN2004_SPEED_MPS",
    "RoadClass",
    "RoadProfile",
    "RoadTimeSeries",
    "auto_dx_m",
    "correlated_pair",
    "discretize_shaping_filter",
    "draw_gd_n0",
    "interpolate_profile",
    "iso8608",
    "iso8608_psd",
    "iso8608_shaping_coefficients",
    "iso8608_variance",
    "kmh_to_mps",
    "max_speed_mps",
    "one_minus_cos_bump",
    "paved_unpaved_paved",
    "paved_unpaved_paved_profile",
    "profile_dx_m",
    "profile_time_series",
    "road_class_gd_n0",
    "road_time_series",
    "road_velocity",
    "shaping_filter",
    "shaping_filter_samples",
    "sine_sweep_bump",
    "sine_sweep_cycles",
    "sine_sweep_length_m",
    "spatial_psd",
    "temporal_psd",
    "tracks_time_series",
    "wheel_layout",
    "wheel_names",
    "wheelbase_delay_s",
]
