"""Inverse sensor model (supereight2 / Tao et al.) and the per-pixel measurement model.

`inverse_sensor_model` is the scalar function the integration kernels call for every voxel;
`pixel_model` turns one depth or range image (and an optional predicted sigma) into the per-pixel
sigma and surface thickness, with invalid and rejected pixels marked NaN so no ray is cast there,
and how far the pixel's whole angular cell is known free (`_nearest_edge_inverse`).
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


# How far (pixels) along its row and its column a pixel looks for the returns that bound its cell's
# surface: past the three dropped rings between two kept rings of a 16-beam scan stored as 64.
EDGE_SEARCH_PIXELS = 4


@njit(cache=True, nogil=True, inline="always")
def _nearest_edge_inverse(inverse, i, height, width, wrap):
    """The nearest inverse range (or depth) the surface reaches at the four edges of pixel i's cell, from
    every pixel's inverse range (NaN: no ray; each divided once, not at every read).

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
    own = inverse[i]
    nearest = own
    if own == own:
        r, c = i // width, i % width
        for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            for g in range(1, EDGE_SEARCH_PIXELS + 1):
                rr = r + dr * g
                cc = c + dc * g
                if wrap:
                    cc %= width
                if rr < 0 or rr >= height or cc < 0 or cc >= width:
                    break
                n = inverse[rr * width + cc]
                if n == n:
                    nearest = max(nearest, own + (n - own) / (2.0 * g))
                    break
    return nearest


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


def pixel_model(measurement: np.ndarray, sigma: np.ndarray | None, config: MapConfig,
                min_range: float, max_range: float, wrap: bool = False) -> PixelModel:
    """Which pixels cast a ray, with which sigma, and how far each one's cell is free.

    `measurement` is the image (rows x columns); `wrap` says its columns wrap around (a lidar).
    Measurements that are NaN, inf, <= 0, below `min_range` or beyond `max_range` cast none. With a
    predicted `sigma` (completed depth), a pixel is rejected when sigma_p > rejection_ratio *
    sigma(d) or sigma_p is not positive and finite; otherwise sigma_p is used as is.
    """
    height, width = np.shape(measurement)
    m = np.ascontiguousarray(measurement, dtype=np.float32).reshape(-1)
    s = np.ascontiguousarray(m if sigma is None else sigma, dtype=np.float32).reshape(-1)
    thresholds = np.array([config.k_sigma, config.sigma_min, config.sigma_max, config.rejection_ratio, config.k_tau,
                           config.tau_min, config.tau_max, min_range, max_range], np.float32)
    return PixelModel(*_pixel_arrays(m, s, sigma is not None, thresholds, height, width, wrap))


@njit(cache=True, nogil=True)
def _pixel_arrays(m, s, predicted, thresholds, height, width, wrap):
    """pixel_model's arrays in two passes over the pixels, float32 as numpy computed them (in a dozen
    passes, 9.2 ms against 4.1-4.4 for an 848x480 image on one thread of the AMD EPYC): the rays, their sigma and
    thickness, then each one's free end. `s` is the predicted sigma where `predicted`. The surface
    thickness is tau(d) = clamp(k_tau * d, tau_min, tau_max): how far behind the surface stays occupied."""
    k_sigma, sigma_min, sigma_max, ratio, k_tau, tau_min, tau_max, min_range, max_range = thresholds
    n = m.shape[0]
    measurement = np.empty(n, np.float32)
    sigma = np.empty(n, np.float32)
    tau = np.empty(n, np.float32)
    inverse = np.empty(n, np.float64)
    for i in range(n):
        d = m[i]
        valid = d > 0 and d >= min_range and d <= max_range  # False for NaN; +inf is beyond max_range
        linear = min(max(k_sigma * d, sigma_min), sigma_max)
        own = s[i] if predicted else linear
        if predicted:
            valid = valid and own > 0 and own <= ratio * linear  # False for NaN; +inf is beyond the bound
        measurement[i] = d if valid else np.nan
        sigma[i] = own if valid else np.nan
        tau[i] = min(max(k_tau * d, tau_min), tau_max) if valid else np.nan
        inverse[i] = 1.0 / d if valid else np.nan
    free_end = np.empty(n, np.float32)
    for i in range(n):
        edge = np.float32(1.0 / _nearest_edge_inverse(inverse, i, height, width, wrap))
        free_end[i] = edge - np.float32(3.0) * sigma[i]
    return measurement, sigma, tau, free_end
