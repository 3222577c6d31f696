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


def _input_panel(ax, image, sparse):
    ax.imshow(image, cmap="gray", vmin=0, vmax=255)
    v, u = np.nonzero(sparse)
    ax.scatter(u, v, c=sparse[v, u], s=0.4, cmap="turbo", vmin=DEPTH_RANGE_M[0], vmax=DEPTH_RANGE_M[1], linewidths=0)
    ax.set_title(f"input: grey image + {len(u)} lidar returns", fontsize=9)
    ax.axis("off")


def _error(depth, gt):
    """|depth - truth| where the truth is scored (finite, within MAX_DEPTH), NaN elsewhere."""
    with np.errstate(invalid="ignore"):
        scored = np.isfinite(gt) & (gt > 0) & (gt <= MAX_DEPTH)
    return np.where(scored, np.abs(depth - np.nan_to_num(gt)), np.nan), scored


def write_frames_figure(path: Path, title: str, frames: list[dict]) -> Path:
    """The paper's Fig. 5: a row per frame (dict of image, sparse, depth, sigma, gt, label) with the
    input, the completed depth, its sigma and its error against the truth."""
    fig, axes = plt.subplots(len(frames), 4, figsize=(21, 3.4 * len(frames)), squeeze=False)
    for row, frame in zip(axes, frames):
        error, scored = _error(frame["depth"], frame["gt"])
        error_max = float(np.nanpercentile(error, 99)) if scored.any() else 1.0
        _input_panel(row[0], frame["image"], frame["sparse"])
        row[0].set_title(f"{frame['label']}: {row[0].get_title()}", fontsize=9)
        _panel(fig, row[1], frame["depth"], "completed depth", "turbo", *DEPTH_RANGE_M, "m")
        _panel(fig, row[2], frame["sigma"], "predicted sigma", "magma", 0.0, error_max or 1.0, "m")
        _panel(fig, row[3], error, f"|error| (truth within {MAX_DEPTH:.0f} m)", "magma", 0.0, error_max or 1.0, "m")
    return save_figure(fig, path, title, fontsize=11)


def write_evaluation_figure(path: Path, title: str, image, sparse, depth, sigma, gt, curves: dict,
                            reliability: dict) -> Path:
    """PNG with the frame's panels, the dataset's sparsification curves (DepthMetrics.curves) and its
    sigma reliability curve (DepthMetrics.reliability)."""
    error, scored = _error(depth, gt)
    error_max = float(np.nanpercentile(error, 99)) if scored.any() else 0.0
    error_max = error_max if error_max > 0 else 1.0
    fig, axes = plt.subplots(2, 4, figsize=(21, 6.5))
    _input_panel(axes[0, 0], image, sparse)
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
    ax = axes[1, 3]
    ax.plot([0, 1], [0, 1], "k:", label="calibrated")
    ax.plot(reliability["expected"], reliability["observed"], "o-", label="predicted sigma")
    ax.set_xlabel("Gaussian interval probability")
    ax.set_ylabel("share of pixels with |error| inside it")
    ax.set_title("sigma calibration (all frames): above the diagonal = sigma too large", fontsize=9)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.legend(fontsize=8)
    ax = axes[0, 3]
    ratio = error[scored] / sigma[scored]
    ax.hist(np.clip(ratio, 0, 5), bins=50, range=(0, 5), density=True, alpha=0.7, label="this frame")
    grid = np.linspace(0, 5, 200)
    ax.plot(grid, np.sqrt(2 / np.pi) * np.exp(-grid ** 2 / 2), "k:", label="|N(0, 1)|")
    ax.set_xlabel("|error| / sigma (clipped at 5)")
    ax.set_title("normalised error", fontsize=9)
    ax.legend(fontsize=8)
    return save_figure(fig, path, title, fontsize=11)
