"""Inverse sensor model (supereight2 / Tao et al.) and the per-pixel measurement model.

`inverse_sensor_model` is the scalar function the integration kernels call for every voxel;
`pixel_model` turns one depth or range image (and an optional predicted sigma) into the per-pixel
sigma and surface thickness, with invalid and rejected pixels marked NaN so no ray is cast there.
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


@dataclass
class PixelModel:
    """Per-pixel measurement (NaN = no ray), its sigma and surface thickness, flat float32."""

    measurement: np.ndarray
    sigma: np.ndarray
    tau: np.ndarray

    @property
    def front(self) -> np.ndarray:
        """measurement - 3 sigma: everything nearer along the ray is certainly free (-inf if no ray)."""
        out = self.measurement - 3.0 * self.sigma
        out[~np.isfinite(out)] = -np.inf
        return out

    @property
    def back(self) -> np.ndarray:
        """measurement + tau: nothing farther along the ray is updated (-inf if no ray)."""
        out = self.measurement + self.tau
        out[~np.isfinite(out)] = -np.inf
        return out


def pixel_model(measurement: np.ndarray, sigma: np.ndarray | None, config: MapConfig,
                min_range: float, max_range: float) -> PixelModel:
    """Which pixels cast a ray and with which sigma.

    Measurements that are NaN, inf, <= 0, below `min_range` or beyond `max_range` cast none. With a
    predicted `sigma` (completed depth), a pixel is rejected when sigma_p > rejection_ratio *
    sigma(d) or sigma_p is not positive and finite; otherwise sigma_p is used as is.
    """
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
    return PixelModel(m, s, tau)
