"""Demo: the tractor of Ahn et al. 2023 with its rubber rear mount on an ISO 8608 road.

``suspension-demo`` (or ``python -m suspension_env.demo``) draws a seeded ISO 8608 road, drives the
tractor half-car over it at constant speed and prints cabin ride figures next to Ahn et al. 2023's
published values for the same class at 5 km/h (Tables 4–6, rubber mount). The published roads are
single realisations of unknown seed and length, so expect agreement in magnitude, not in digits.
"""

from __future__ import annotations

import argparse
import math

import numpy as np
import scipy.signal

import suspension_env
from suspension_env import metrics
from suspension_env.plants import tractor
from suspension_env.plants.discretize import zoh
from suspension_env.roads import ROAD_CLASSES, kmh_to_mps, road_time_series

#: Ahn et al. 2023 Tables 4–6, rubber mount at 5 km/h: (peak, RMS) of the cabin acceleration (m/s²).
PUBLISHED_RUBBER_MOUNT = {"A": (3.37, 1.16), "B": (3.55, 1.24), "C": (5.94, 2.16)}
PHYSICS_DT_S = 1e-3  # s; 1 kHz resolves the 18 Hz cabin and body modes and the road band


def simulate_rubber_mount(
    road_class: str, speed_kmh: float, duration_s: float, seed: int
) -> dict[str, float]:
    """Cabin ride figures of the rubber-mounted tractor on one seeded ISO 8608 road."""
    params = tractor.TractorParams()
    road = road_time_series(road_class, kmh_to_mps(speed_kmh), duration_s, PHYSICS_DT_S,
                            np.random.default_rng(seed), wheelbase_m=params.wheelbase)
    sys = tractor.linear_model(params, rear_mount="rubber")
    Ad, Bd = zoh(sys.A, sys.B, PHYSICS_DT_S)
    # Road velocity is held over each step (ZOH), exactly what the discretisation assumes.
    _, y, _ = scipy.signal.dlsim((Ad, Bd, sys.C, sys.D, PHYSICS_DT_S), road.velocity_mps.T)
    acc = y[:, tractor.OUTPUTS.index("acc")]
    fs = 1.0 / PHYSICS_DT_S
    return {"rms": float(metrics.rms(acc)), "peak": float(metrics.peak(acc)),
            "a_w": float(metrics.weighted_rms(acc, fs, "Wk")),
            "vdv": float(metrics.vdv(acc, fs, "Wk"))}


def _positive(text: str) -> float:
    """An argparse type: a finite number > 0, else a usage error."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number > 0, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a number > 0, got {text!r}")
    return value


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="suspension-demo",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version",
                        version=f"%(prog)s {suspension_env.__version__}")
    parser.add_argument("--road-class", default="B", choices=sorted(ROAD_CLASSES),
                        help="ISO 8608 class (default: B)")
    parser.add_argument("--speed-kmh", type=_positive, default=5.0,
                        help="tractor speed, km/h > 0 (default: 5)")
    parser.add_argument("--duration-s", type=_positive, default=120.0,
                        help="simulated time, s > 0 (default: 120)")
    parser.add_argument("--seed", type=int, default=0, help="road seed (default: 0)")
    args = parser.parse_args(argv)

    result = simulate_rubber_mount(args.road_class, args.speed_kmh, args.duration_s, args.seed)
    print(f"Tractor (Ahn et al. 2023, Table 2), rubber rear mount, "
          f"ISO 8608 class {args.road_class}, {args.speed_kmh:g} km/h, {args.duration_s:g} s, "
          f"road seed {args.seed}")
    print(f"  RMS cabin acceleration        {result['rms']:6.3f} m/s²")
    print(f"  peak cabin acceleration       {result['peak']:6.3f} m/s²")
    print(f"  ISO 2631-1 a_w (Wk)           {result['a_w']:6.3f} m/s²")
    print(f"  VDV (Wk)                      {result['vdv']:6.3f} m/s^1.75")
    if args.road_class in PUBLISHED_RUBBER_MOUNT and args.speed_kmh == 5.0:
        peak, rms = PUBLISHED_RUBBER_MOUNT[args.road_class]
        print(f"  published (Ahn et al. 2023 Tables 4–6): RMS {rms} m/s², peak {peak} m/s²")


if __name__ == "__main__":
    main()
