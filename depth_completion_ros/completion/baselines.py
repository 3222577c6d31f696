"""Classical depth-completion baselines with the same `complete(image, sparse)` call as the networks.

Both return depth everywhere (pixels that the method leaves empty take the nearest filled value,
so metrics see a positive prediction at every pixel) and the linear sigma model as uncertainty.
"""

from __future__ import annotations

import cv2
import numpy as np
from scipy import ndimage
from scipy.interpolate import LinearNDInterpolator

from .inputs import ImageByImage, check_frame
from ..sensors.sigma import linear_sigma


def fill_nearest(depth: np.ndarray, filled: np.ndarray) -> np.ndarray:
    """Copy the nearest filled pixel's value into every pixel where `filled` is False."""
    if not filled.any():
        raise ValueError("sparse depth has no returns: nothing to complete from")
    idx = ndimage.distance_transform_edt(~filled, return_distances=False, return_indices=True)
    return depth[tuple(idx)]


class LinearInterpolation(ImageByImage):
    """Linear interpolation on the Delaunay triangulation of the sparse pixels; outside their
    convex hull the nearest filled pixel's depth is used."""

    name = "linear"

    def complete(self, image: np.ndarray, sparse: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        _, sparse = check_frame(image, sparse)
        v, u = np.nonzero(sparse > 0)
        if len(u) < 3:
            raise ValueError(f"linear interpolation needs at least 3 sparse returns, got {len(u)}")
        interp = LinearNDInterpolator(np.column_stack([u, v]), sparse[v, u], fill_value=np.nan)
        grid_v, grid_u = np.mgrid[: sparse.shape[0], : sparse.shape[1]]
        depth = interp(grid_u, grid_v).astype(np.float32)
        depth = fill_nearest(depth, np.isfinite(depth))
        return depth, linear_sigma(depth)


_DIAMOND_5 = np.array(
    [[0, 0, 1, 0, 0], [0, 1, 1, 1, 0], [1, 1, 1, 1, 1], [0, 1, 1, 1, 0], [0, 0, 1, 0, 0]], dtype=np.uint8
)


class IPBasic(ImageByImage):
    """IP-Basic (Ku et al. 2018, "fill_in_fast" with extrapolation and bilateral blur).

    Depth is inverted (offset - d) so that dilation prefers near points, then dilated with a
    diamond kernel, closed, holes filled with a 7x7 and (after extending each column's top value
    upwards) a 31x31 dilation, median- and bilateral-blurred, and re-inverted. The offset is the
    frame's maximum depth + 1 m rather than the paper's fixed 100 m, so returns beyond 100 m
    survive; it changes nothing else since the morphology only compares values.
    """

    name = "ipbasic"

    def complete(self, image: np.ndarray, sparse: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        _, sparse = check_frame(image, sparse)
        valid = sparse > 0.1
        if not valid.any():
            raise ValueError("sparse depth has no returns: nothing to complete from")
        offset = float(sparse.max()) + 1.0
        d = np.where(valid, offset - sparse, 0.0).astype(np.float32)
        d = cv2.dilate(d, _DIAMOND_5)
        d = cv2.morphologyEx(d, cv2.MORPH_CLOSE, np.ones((5, 5), np.uint8))
        d = self._fill_empty(d, 7)
        top = np.argmax(d > 0.1, axis=0)
        rows = np.arange(d.shape[0])[:, None]
        d = np.where(rows < top[None, :], d[top, np.arange(d.shape[1])][None, :], d)
        d = self._fill_empty(d, 31)
        d = cv2.medianBlur(d, 5)
        d = cv2.bilateralFilter(d, 5, 1.5, 2.0)
        filled = d > 0.1
        depth = np.where(filled, offset - d, 0.0).astype(np.float32)
        depth = fill_nearest(depth, filled & (depth > 0))
        return depth, linear_sigma(depth)

    @staticmethod
    def _fill_empty(d: np.ndarray, size: int) -> np.ndarray:
        dilated = cv2.dilate(d, np.ones((size, size), np.uint8))
        return np.where(d < 0.1, dilated, d).astype(np.float32)
