"""Top-down picture of a plan: known free, occupied and unknown space in the robot's height band."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .rrt_star import PlanResult
from .safe_space import FREE, OCCUPIED, SafeSpace

# Column classes, drawn in this order of colours.
CLASSES = ("unknown", "partly known free", "free", "robot fits", "occupied")
COLOURS = ("#9e9e9e", "#d9d9d9", "#ffffff", "#b7e4b0", "#202020")


def height_band_classes(space: SafeSpace, z_low: float, z_high: float) -> np.ndarray:
    """Per x, y column of the grid, the index into CLASSES of the cells between z_low and z_high."""
    z = (space.origin_cell[2] + np.arange(space.shape[2]) + 0.5) * space.resolution
    band = (z >= z_low) & (z <= z_high)
    if not band.any():
        band[np.argmin(np.abs(z - 0.5 * (z_low + z_high)))] = True
    state, safe = space.dense("state")[:, :, band], space.dense("safe")[:, :, band]
    classes = np.zeros(state.shape[:2], np.int8)
    classes[np.any(state == FREE, axis=2)] = 1
    classes[np.all(state == FREE, axis=2)] = 2
    classes[np.any(safe, axis=2)] = 3
    classes[np.any(state == OCCUPIED, axis=2)] = 4
    return classes


def plot_plan(space: SafeSpace, result: PlanResult, path: Path, title: str) -> Path:
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    from ..plotting import plt, save_figure

    start, goal = np.asarray(result.start), np.asarray(result.goal)
    low = min(start[2], goal[2]) - space.robot_radius
    high = max(start[2], goal[2]) + space.robot_radius
    classes = height_band_classes(space, low, high)
    x0, y0 = space.origin_cell[:2] * space.resolution
    extent = (x0, x0 + classes.shape[0] * space.resolution, y0, y0 + classes.shape[1] * space.resolution)
    fig, ax = plt.subplots(figsize=(9, 8))
    ax.imshow(classes.T, origin="lower", extent=extent, cmap=ListedColormap(COLOURS), vmin=0, vmax=len(CLASSES) - 1,
              interpolation="nearest")
    if len(result.waypoints):
        ax.plot(result.waypoints[:, 0], result.waypoints[:, 1], "-", color="#d62728", lw=2, label="path")
    ax.plot(*start[:2], "o", color="#1f77b4", ms=9, label="start")
    ax.plot(*goal[:2], "*", color="#ff7f0e", ms=14, label="goal")
    span = max(np.ptp([start[0], goal[0]]), np.ptp([start[1], goal[1]])) + 8.0
    centre = 0.5 * (start[:2] + goal[:2])
    ax.set_xlim(centre[0] - span / 2, centre[0] + span / 2)
    ax.set_ylim(centre[1] - span / 2, centre[1] + span / 2)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    handles = [Patch(facecolor=c, edgecolor="k", label=n) for n, c in zip(CLASSES, COLOURS)]
    ax.legend(handles=handles + ax.get_legend_handles_labels()[0], loc="upper right", fontsize=8)
    ax.set_title(f"{result.outcome}: {result.message}\nheights {low:.2f}..{high:.2f} m", fontsize=8)
    return save_figure(fig, path, title)
