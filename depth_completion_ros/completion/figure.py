"""The picture of a depth-completion evaluation: one frame (input, truth, prediction, sigma, error)
and the sparsification curves behind AUSE, so a reader sees where a model is wrong and whether its
sigma knows it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..plotting import plt, save_figure
from .metrics import MAX_DEPTH

DEPTH_RANGE_M = (0.0, 40.0)  # colour scale of the depth panels; sky and beyond saturate


def _panel(fig, ax, data, title, cmap, vmin, vmax, unit):
    shown = ax.imshow(np.ma.masked_invalid(data), cmap=cmap, vmin=vmin, vmax=vmax, interpolation="nearest")
    fig.colorbar(shown, ax=ax, fraction=0.035, pad=0.01, label=unit)
    ax.set_title(title, fontsize=9)
    ax.axis("off")


def write_evaluation_figure(path: Path, title: str, image, sparse, depth, sigma, gt, curves: dict) -> Path:
    """PNG with the frame's panels and the dataset's sparsification curves (from DepthMetrics.curves)."""
    with np.errstate(invalid="ignore"):
        scored = np.isfinite(gt) & (gt > 0) & (gt <= MAX_DEPTH)
    error = np.where(scored, np.abs(depth - np.nan_to_num(gt)), np.nan)
    error_max = float(np.nanpercentile(error, 99)) if scored.any() else 0.0
    error_max = error_max if error_max > 0 else 1.0
    fig, axes = plt.subplots(2, 3, figsize=(16, 6.5))
    ax = axes[0, 0]
    ax.imshow(image, cmap="gray", vmin=0, vmax=255)
    v, u = np.nonzero(sparse)
    ax.scatter(u, v, c=sparse[v, u], s=0.4, cmap="turbo", vmin=DEPTH_RANGE_M[0], vmax=DEPTH_RANGE_M[1], linewidths=0)
    ax.set_title(f"input: grey image + {len(u)} lidar returns", fontsize=9)
    ax.axis("off")
    _panel(fig, axes[0, 1], np.where(gt > 0, gt, np.nan), "ground truth", "turbo", *DEPTH_RANGE_M, "m")
    _panel(fig, axes[0, 2], depth, "predicted depth", "turbo", *DEPTH_RANGE_M, "m")
    _panel(fig, axes[1, 0], sigma, "predicted sigma", "magma", 0.0, error_max, "m")
    _panel(fig, axes[1, 1], error, f"|error| (truth within {MAX_DEPTH:.0f} m)", "magma", 0.0, error_max, "m")
    ax = axes[1, 2]
    ax.plot(curves["fractions"], curves["by_sigma"], label="removing by predicted sigma")
    ax.plot(curves["fractions"], curves["oracle"], "--", label="removing by true error (oracle)")
    ax.fill_between(curves["fractions"], curves["oracle"], curves["by_sigma"], alpha=0.2, label="AUSE")
    ax.set_xlabel("fraction of pixels removed")
    ax.set_ylabel("RMSE of the rest / full RMSE")
    ax.set_title("sparsification (all frames)", fontsize=9)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, max(1.05, float(np.max(curves["by_sigma"])) * 1.05))
    ax.legend(fontsize=8)
    return save_figure(fig, path, title, fontsize=11)
