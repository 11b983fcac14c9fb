"""A side view of one environment for ``render()``: road, masses, mounts, comfort trace.

Each wheel of the vehicle is one panel, front to rear (left before right on the cars): the road
profile passing under the wheel (its height over the last and the next second of the drive,
against the distance ahead of the wheel), the tyre, the body above the tyre (unsprung mass,
axle) at ``road + tyre deflection``, the suspension or cabin mount, and the sprung mass or cabin
corner above it at ``body + mount deflection``. Heights are the true displacements (mm) drawn
around fixed nominal levels, so a 1 mm motion is 1 mm on every panel; the mount carrying the
controlled device is drawn with a damper and labelled with its force and setting, and it turns
red, marked "end-stop", in a step where its stroke left the travel. Below, the comfort
acceleration at every physics substep over the last two seconds.

The figure is drawn with Matplotlib's Agg canvas (``"rgb_array"``: an (H, W, 3) uint8 array) or
shown in a Matplotlib window (``"human"``, which needs an interactive backend).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

Array = np.ndarray

#: Frame size (pixels) of ``"rgb_array"``: 8 × 6 in at 100 dpi.
FRAME_SIZE_IN, FRAME_DPI = (8.0, 6.0), 100
#: Seconds of road behind and ahead of the wheel, and of comfort acceleration, on a frame.
ROAD_WINDOW_S, ACC_WINDOW_S = 1.0, 2.0


@dataclass(frozen=True)
class Corner:
    """One wheel's column of the side view at the current instant (heights in m)."""

    label: str
    road_distance_m: Array  # distance ahead of the wheel of each profile sample
    road_height_m: Array  # road height there
    road_m: float  # road height under the wheel now
    body_m: float  # unsprung mass / axle: road + tyre deflection
    sprung_m: float  # sprung mass / cabin corner: body + mount deflection
    actuated: bool  # the controlled device sits in this mount
    text: str  # the device's force and setting, or the mount's name


def corners_now(core, last_output: tuple[Array, Array, bool] | None
                ) -> tuple[list[Corner], bool]:
    """Row 0 of a :class:`~suspension_env.envs.core.SuspensionCore` at its current instant as
    side-view corners, and whether the last step touched an end-stop. ``last_output`` is that
    step's device force, setting and end-stop flag (``None`` right after a reset: the force at
    the instant, no setting yet)."""
    from suspension_env.roads import kmh_to_mps, wheel_names

    d, c = core.definition, core.config
    t = int(core.ep.t[0])
    sig = core._signals_at(core.x, core._road_at(core.ep.t))
    mounts, actuated = d.mount_deflections(core.x, sig)
    force, setting, endstop = last_output or (sig["device_force"][0],
                                              np.full(core.n_actuators, np.nan), False)
    name, unit = core.device.setting_label
    window = round(ROAD_WINDOW_S / c.control_dt)
    steps = np.arange(max(t - window, 0), min(t + window, core.horizon) + 1)
    distance = kmh_to_mps(core.ep.scenarios[0].speed_kmh) * c.control_dt * (steps - t)
    road = core.ep.road_at_steps(0, steps)  # (steps, W), as the kernel reads it
    road_now = core.ep.road_at_steps(0, [t])[0]
    corners, k = [], 0
    for w, label in enumerate(wheel_names(d.n_tracks, d.wheelbase_m)):
        text = "passive mount"
        if actuated[w]:
            text = f"f {force[k]:+.0f} N" + ("" if np.isnan(setting[k])
                                             else f"\n{name} {setting[k]:.4g} {unit}")
            k += 1
        now = float(road_now[w])
        body = now + float(sig["tire_defl"][0, w])
        corners.append(Corner(label, distance, road[:, w], now, body,
                              body + float(mounts[0, w]), bool(actuated[w]), text))
    return corners, endstop


class SideView:
    """Draws frames of one env row; keeps the comfort-acceleration history between steps."""

    def __init__(self, title: str, travel_limit_m: float, physics_dt: float,
                 mode: str) -> None:
        self.title, self.travel_mm, self.mode = title, 1e3 * travel_limit_m, mode
        self.physics_dt = physics_dt
        self._acc: deque[float] = deque(maxlen=round(ACC_WINDOW_S / physics_dt))
        self._figure = None

    def reset(self) -> None:
        """Forget the acceleration history (a new episode)."""
        self._acc.clear()

    def record(self, acc_substeps: Sequence[float]) -> None:
        """Append one step's comfort acceleration record (m/s²)."""
        self._acc.extend(acc_substeps)

    def draw(self, corners: Sequence[Corner], time_s: float, endstop: bool) -> Array | None:
        """The frame at ``time_s``: an RGB array (``"rgb_array"``), or ``None`` after updating
        the window (``"human"``)."""
        fig = self._get_figure(len(corners))
        axes, ax_acc = fig.axes[:-1], fig.axes[-1]
        gap = 2.5 * self.travel_mm  # nominal spacing of road, body and sprung levels (mm)
        # The view follows the road's mean height under the wheels, so long waves stay in it.
        level = 1e3 * float(np.mean([corner.road_m for corner in corners]))
        for ax, corner in zip(axes, corners, strict=True):
            ax.clear()
            self._draw_corner(ax, corner, gap, endstop)
            ax.set_ylim(level - gap, level + 3 * gap)
        ax_acc.clear()
        acc = np.fromiter(self._acc, dtype=float)
        t = time_s - self.physics_dt * np.arange(acc.size)[::-1]
        ax_acc.plot(t, acc, lw=0.8, color="tab:blue")
        ax_acc.set_xlim(time_s - ACC_WINDOW_S, time_s)
        ax_acc.set(xlabel="time (s)", ylabel="comfort acc. (m/s²)")
        ax_acc.grid(alpha=0.3)
        fig.suptitle(f"{self.title}   t = {time_s:.2f} s", fontsize=10)
        fig.canvas.draw()
        if self.mode == "human":
            import matplotlib.pyplot as plt

            plt.pause(1e-3)
            return None
        return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()

    def _draw_corner(self, ax, corner: Corner, gap: float, endstop: bool) -> None:
        mm = 1e3
        half = 0.5 * (corner.road_distance_m.max() - corner.road_distance_m.min())
        width = 0.25 * half
        road, body, sprung = (mm * corner.road_m, gap + mm * corner.body_m,
                              2 * gap + mm * corner.sprung_m)
        ax.fill_between(corner.road_distance_m, mm * corner.road_height_m,
                        mm * corner.road_height_m.min() - 2 * gap, color="0.75")
        ax.plot(corner.road_distance_m, mm * corner.road_height_m, color="0.3", lw=1)
        contact = corner.actuated and endstop
        color = "tab:red" if contact else "tab:gray"
        _spring(ax, 0.0, road, body - 0.1 * gap, 0.3 * width, "black")  # tyre
        ax.add_patch(_block(0.0, body, width, 0.2 * gap, "tab:olive"))
        _spring(ax, -0.3 * width, body + 0.1 * gap, sprung - 0.1 * gap, 0.25 * width, color)
        if corner.actuated:  # the damper beside the spring
            _damper(ax, 0.3 * width, body + 0.1 * gap, sprung - 0.1 * gap, 0.2 * width, color)
        ax.add_patch(_block(0.0, sprung, 1.4 * width, 0.2 * gap, "tab:blue"))
        ax.text(0.8 * width, 0.5 * (body + sprung), corner.text
                + ("\nEND-STOP" if contact else ""), ha="left", va="center", fontsize=7,
                color="tab:red" if contact else "black")
        ax.set_xlim(-half, half)
        ax.set_title(corner.label, fontsize=9)
        ax.set_xlabel("distance ahead (m)", fontsize=8)
        first = ax is ax.figure.axes[0]
        ax.tick_params(labelsize=7, labelleft=first)
        if first:
            ax.set_ylabel("height (mm) about nominal levels", fontsize=8)

    def _get_figure(self, n_corners: int):
        if self._figure is None:
            if self.mode == "human":
                import matplotlib.pyplot as plt

                plt.ion()
                fig = plt.figure(figsize=FRAME_SIZE_IN, dpi=FRAME_DPI)
            else:
                from matplotlib.backends.backend_agg import FigureCanvasAgg
                from matplotlib.figure import Figure

                fig = Figure(figsize=FRAME_SIZE_IN, dpi=FRAME_DPI)
                FigureCanvasAgg(fig)
            grid = fig.add_gridspec(2, n_corners, height_ratios=(2.2, 1), hspace=0.45)
            for i in range(n_corners):
                fig.add_subplot(grid[0, i], sharey=fig.axes[0] if i else None)
            fig.add_subplot(grid[1, :])
            self._figure = fig
        return self._figure

    def close(self) -> None:
        if self._figure is not None and self.mode == "human":
            import matplotlib.pyplot as plt

            plt.close(self._figure)
        self._figure = None


def _block(x: float, y: float, width: float, height: float, color: str):
    from matplotlib.patches import Rectangle

    return Rectangle((x - width / 2, y - height / 2), width, height, color=color, zorder=3)


def _spring(ax, x: float, y0: float, y1: float, width: float, color: str) -> None:
    """A zigzag from height ``y0`` to ``y1`` at ``x``."""
    ys = np.linspace(y0, y1, 14)
    xs = x + width / 2 * np.r_[0, np.tile([1, -1], 6), 0]
    ax.plot(xs, ys, color=color, lw=1.2)


def _damper(ax, x: float, y0: float, y1: float, width: float, color: str) -> None:
    """A dashpot from ``y0`` to ``y1`` at ``x``: cylinder on the lower, rod on the upper."""
    middle = 0.5 * (y0 + y1)
    ax.plot([x, x], [y0, middle], color=color, lw=1.2)
    ax.plot([x - width / 2, x - width / 2, x + width / 2, x + width / 2],
            [middle + 0.3 * (y1 - y0), middle, middle, middle + 0.3 * (y1 - y0)],
            color=color, lw=1.2)
    ax.plot([x - width / 3, x + width / 3], [middle + 0.15 * (y1 - y0)] * 2, color=color,
            lw=2)
    ax.plot([x, x], [middle + 0.15 * (y1 - y0), y1], color=color, lw=1.2)
