"""``python -m baselines.preview_comparison``: :mod:`baselines.preview_lqr` against the feedback
LQRs on the same roads (each car's test suite), with the preview degraded one way at a time:
only the road under the wheel, 5 mm of sensor noise, 50 ms of latency (docs/preview.md)."""

from __future__ import annotations

import functools
from typing import Any

from baselines.preview_lqr import PREVIEW_CONTROLLERS

#: The comparison of ``python -m baselines.preview_comparison``: (label, env id, controller, env
#: arguments), every row on the test suite of its env (the same roads).
COMPARISON: tuple[tuple[str, str, str, dict[str, Any]], ...] = (
    ("LQRq, no preview", "suspension/QuarterCar-v0", "LQRq", {}),
    ("preview_lqr, the road under the wheel only", "suspension/QuarterCarPreview-v0",
     "preview_lqr", {"preview_m": (0.0,)}),
    ("preview_lqr, 0.5-5 m", "suspension/QuarterCarPreview-v0", "preview_lqr", {}),
    ("preview_lqr, 0.5-5 m, noise 5 mm", "suspension/QuarterCarPreview-v0", "preview_lqr",
     {"preview_noise_m": 0.005}),
    ("preview_lqr, 0.5-5 m, latency 50 ms", "suspension/QuarterCarPreview-v0", "preview_lqr",
     {"preview_delay_s": 0.05}),
    ("LQRfq, no preview", "suspension/FullCar-v0", "LQRfq", {}),
    ("preview_lqr, 0.5-5 m", "suspension/FullCarPreview-v0", "preview_lqr", {}),
)


def main() -> None:
    """Print each :data:`COMPARISON` row's test-suite a_w, its ratio to the row of the same car
    without preview, its end-stop contacts and the end-stop reference's."""
    from baselines.lq_controllers import LQ_CONTROLLERS
    from suspension_env import evaluation

    controllers = {**LQ_CONTROLLERS, **PREVIEW_CONTROLLERS}

    print("| controller | env | a_w (m/s²) | / no preview | contacts | reference contacts |")
    print("|---|---|---|---|---|---|")
    base = 1.0
    for label, env_id, name, kwargs in COMPARISON:
        result = evaluation.evaluate(
            None, env_id, "test", env_kwargs={"observation": "state", **kwargs},
            make_policy=functools.partial(_build, controllers[name]))
        a_w = float(result.aggregate["a_w"])
        base = a_w if "no preview" in label else base
        reference = sum(int(m["endstop_reference_contacts"]) for m in
                        evaluation.reference_metrics(env_id, "test"))
        print(f"| {label} | `{env_id}` | {a_w:.4f} | {a_w / base:.3f} | "
              f"{result.aggregate['endstop_contacts']} | {reference} |")


def _build(cls: Any, env: Any) -> Any:
    return cls(env)


if __name__ == "__main__":
    main()
