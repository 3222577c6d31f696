"""Inverse sensor model (supereight2 / Tao et al.) and the per-pixel measurement model.

`inverse_sensor_model` is the scalar function the integration kernels call for every voxel;
`pixel_model` turns one depth or range image (and an optional predicted sigma) into the per-pixel
sigma and surface thickness, with invalid and rejected pixels marked NaN so no ray is cast there,
and how far the pixel's whole angular cell is known free (`nearest_edge_range`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from ..sensors import sigma as sigma_model
from .config import MapConfig


@njit(cache=True, nogil=True, inline="always")
def inverse_sensor_model(delta: float, sigma: float, tau: float, l_min: float) -> float:
    """Log-odds sample for a point `delta` metres behind the measured surface along the ray.

    Free (l_min) more than 3 sigma in front; a linear ramp through 0 at the surface up to
    -l_min * tau / (6 sigma) at tau/2; constant to tau; NaN (no update) from tau on.
    """
    return sloped_sensor_model(delta, ramp_slope(sigma, l_min), tau, l_min)


@njit(cache=True, nogil=True, inline="always")
def ramp_slope(sigma: float, l_min: float) -> float:
    """-l_min / (3 sigma): the log-odds per metre of the ramp through the surface."""
    return -l_min / (3.0 * sigma)


@njit(cache=True, nogil=True, inline="always")
def sloped_sensor_model(delta: float, slope: float, tau: float, l_min: float) -> float:
    """inverse_sensor_model from the ramp's slope, which the kernels compute once a pixel: the ramp
    slope * delta meets l_min at -3 sigma and is held from tau/2, so two clamps and a select make
    it, with no division and no data-dependent branch (a mispredicted branch per cell cost more
    than the arithmetic)."""
    value = max(l_min, slope * min(delta, 0.5 * tau))
    return value if delta < tau else np.nan


def linear_sigma(d: np.ndarray, config: MapConfig) -> np.ndarray:
    """The paper's raw-depth noise model with this map's parameters."""
    return sigma_model.linear_sigma(d, config.k_sigma, config.sigma_min, config.sigma_max)


def surface_thickness(d: np.ndarray, config: MapConfig) -> np.ndarray:
    """tau(d) = clamp(k_tau * d, tau_min, tau_max): how far behind the surface stays occupied."""
    return np.clip(config.k_tau * np.asarray(d, dtype=np.float32), config.tau_min, config.tau_max).astype(np.float32)


# How far (pixels) along its row and its column a pixel looks for the returns that bound its cell's
# surface: past the three dropped rings between two kept rings of a 16-beam scan stored as 64.
EDGE_SEARCH_PIXELS = 4


@njit(cache=True, nogil=True)
def nearest_edge_range(measurement, height, width, wrap):
    """The nearest range (or depth) the surface reaches at the four edges of each pixel's cell.

    A pixel's cell is wider than its ray: a 16-beam ring's cell is 0.53 deg tall, 0.28 m at 30 m.
    Freeing the whole cell up to the pixel's own range carves through what the cell's edge sees
    nearer: the ground below a grazing ray, an object's rim beside a depth edge (on a campus bag,
    the cell, not the ray, carved most of the free space a 360 deg map got wrong). At each edge
    the surface is interpolated between the pixel and the nearest return within
    EDGE_SEARCH_PIXELS along its row or column, in inverse range, which is exact for a plane seen
    by a pinhole and close to it for a lidar's rows; with no return there, or a farther one, the
    pixel's own range bounds that edge.
    `wrap`: columns wrap around (a spinning lidar). NaN for a pixel without a ray.
    """
    out = np.empty(height * width, np.float32)
    for r in range(height):
        for c in range(width):
            i = r * width + c
            m = measurement[i]
            if not m == m:
                out[i] = np.nan
                continue
            inverse = 1.0 / m
            nearest = inverse
            for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                for g in range(1, EDGE_SEARCH_PIXELS + 1):
                    rr = r + dr * g
                    cc = c + dc * g
                    if wrap:
                        cc %= width
                    if rr < 0 or rr >= height or cc < 0 or cc >= width:
                        break
                    n = measurement[rr * width + cc]
                    if n == n:
                        nearest = max(nearest, inverse + (1.0 / n - inverse) / (2.0 * g))
                        break
            out[i] = 1.0 / nearest
    return out


@dataclass
class PixelModel:
    """Per-pixel measurement (NaN = no ray), its sigma, surface thickness and free end, flat float32.

    free_end: a cell nearer than it is free wherever in the pixel's angular cell it lies: the
    nearest edge range less 3 sigma. Between it and measurement - 3 sigma nothing is updated.
    """

    measurement: np.ndarray
    sigma: np.ndarray
    tau: np.ndarray
    free_end: np.ndarray

    @property
    def front(self) -> np.ndarray:
        """free_end: everything nearer in the pixel's cell is certainly free (-inf if no ray)."""
        out = self.free_end.copy()
        out[~np.isfinite(out)] = -np.inf
        return out

    @property
    def back(self) -> np.ndarray:
        """measurement + tau: nothing farther along the ray is updated (-inf if no ray)."""
        out = self.measurement + self.tau
        out[~np.isfinite(out)] = -np.inf
        return out


def pixel_model(measurement: np.ndarray, sigma: np.ndarray | None, config: MapConfig,
                min_range: float, max_range: float, wrap: bool = False) -> PixelModel:
    """Which pixels cast a ray, with which sigma, and how far each one's cell is free.

    `measurement` is the image (rows x columns); `wrap` says its columns wrap around (a lidar).
    Measurements that are NaN, inf, <= 0, below `min_range` or beyond `max_range` cast none. With a
    predicted `sigma` (completed depth), a pixel is rejected when sigma_p > rejection_ratio *
    sigma(d) or sigma_p is not positive and finite; otherwise sigma_p is used as is.
    """
    height, width = np.shape(measurement)
    m = np.asarray(measurement, dtype=np.float32).reshape(-1)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(m) & (m > 0) & (m >= min_range) & (m <= max_range)
        s_lin = linear_sigma(np.where(valid, m, 1.0), config)
        if sigma is None:
            s = s_lin
        else:
            s = np.asarray(sigma, dtype=np.float32).reshape(-1)
            valid &= np.isfinite(s) & (s > 0) & (s <= config.rejection_ratio * s_lin)
    m = np.where(valid, m, np.nan).astype(np.float32)
    s = np.where(valid, s, np.nan).astype(np.float32)
    tau = np.where(valid, surface_thickness(np.where(valid, m, 1.0), config), np.nan).astype(np.float32)
    free_end = (nearest_edge_range(m, height, width, wrap) - 3.0 * s).astype(np.float32)
    return PixelModel(m, s, tau, free_end)
