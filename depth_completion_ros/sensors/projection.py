"""Projection of lidar points into a camera as a sparse depth image (z-buffered)."""

from __future__ import annotations

import numpy as np

from .camera import PinholeCamera
from .se3 import transform_points


def project_to_depth(
    points_lidar: np.ndarray,
    T_cam_lidar: np.ndarray,
    camera: PinholeCamera,
    max_range: float | None = None,
    min_depth: float = 0.1,
) -> np.ndarray:
    """Sparse depth image (H x W float32 metres, 0 = no return) of lidar points seen by a camera.

    Nearest point wins per pixel; points behind the camera, outside the image, non-finite or
    beyond `max_range` (Euclidean, in the camera frame) are dropped.
    """
    pts = np.asarray(points_lidar, dtype=np.float32).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    pc = transform_points(np.asarray(T_cam_lidar, dtype=np.float32), pts)
    keep = pc[:, 2] > min_depth
    if max_range is not None:
        keep &= np.einsum("ij,ij->i", pc, pc) <= max_range * max_range
    pc = pc[keep]
    depth = np.zeros(camera.shape, dtype=np.float32)
    if len(pc) == 0:
        return depth
    uv, z = camera.project(pc)
    # ROS convention: pixel centres at integer coordinates.
    u = np.floor(uv[:, 0] + 0.5).astype(np.int64)
    v = np.floor(uv[:, 1] + 0.5).astype(np.int64)
    inside = (u >= 0) & (u < camera.width) & (v >= 0) & (v < camera.height)
    flat = v[inside] * camera.width + u[inside]
    z = z[inside].astype(np.float32)
    # Sort by (pixel, depth) and keep the first of each pixel: the nearest return.
    order = np.lexsort((z, flat))
    flat, z = flat[order], z[order]
    first = np.ones(len(flat), dtype=bool)
    first[1:] = flat[1:] != flat[:-1]
    depth.reshape(-1)[flat[first]] = z[first]
    return depth


SUPPORT_REACH_PX = 4  # columns either side in which a return brackets a pixel (16 rings leave ~3 px between returns)


def lidar_support(sparse: np.ndarray, reach: int = SUPPORT_REACH_PX) -> np.ndarray:
    """True where the sparse depth brackets a pixel: a return above and one below it in its column
    (within `reach` columns either side). The network interpolates there and extrapolates elsewhere.
    Per column, the rows from its first return to its last, widened by `reach` columns: 1.0 ms at
    848x480 on the AMD EPYC, where a dilation of the image and two cumulative maxima took 3.5-4.5 ms."""
    valid = np.asarray(sparse) > 0
    if valid.ndim < 2:
        raise ValueError(f"sparse depth must be H x W (or N x H x W), got shape {valid.shape}")
    height = valid.shape[-2]
    seen = valid.any(axis=-2)
    first = np.where(seen, valid.argmax(axis=-2), height)
    last = np.where(seen, height - 1 - valid[..., ::-1, :].argmax(axis=-2), -1)
    low, high = first.copy(), last.copy()
    for d in range(1, reach + 1):
        np.minimum(low[..., :-d], first[..., d:], out=low[..., :-d])
        np.minimum(low[..., d:], first[..., :-d], out=low[..., d:])
        np.maximum(high[..., :-d], last[..., d:], out=high[..., :-d])
        np.maximum(high[..., d:], last[..., :-d], out=high[..., d:])
    rows = np.arange(height)[:, None]
    return (rows >= low[..., None, :]) & (rows <= high[..., None, :])
