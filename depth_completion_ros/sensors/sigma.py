"""The linear depth-noise model shared by raw lidar, the classical baselines and the mapper."""

from __future__ import annotations

import numpy as np

# Tao et al. 2022 (after supereight2): sigma grows with depth, clamped to a sensible band.
K_SIGMA = 0.052
SIGMA_MIN = 0.06
SIGMA_MAX = 0.20


def linear_sigma(depth, k_sigma: float = K_SIGMA, sigma_min: float = SIGMA_MIN, sigma_max: float = SIGMA_MAX) -> np.ndarray:
    """sigma(d) = clamp(k_sigma * d, sigma_min, sigma_max), in metres, elementwise (float32)."""
    if not 0 < sigma_min <= sigma_max:
        raise ValueError(f"need 0 < sigma_min <= sigma_max, got {sigma_min}, {sigma_max}")
    return np.clip(k_sigma * np.asarray(depth, dtype=np.float32), sigma_min, sigma_max).astype(np.float32)
