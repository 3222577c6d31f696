"""Validation of the per-frame inputs that every completer (network or baseline) takes."""

from __future__ import annotations

import numpy as np


def check_frame(image: np.ndarray, sparse: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A grey uint8 image and a float32 sparse depth (metres, 0 = no return) of the same H x W."""
    image, sparse = np.asarray(image), np.asarray(sparse)
    if image.ndim != 2 or image.dtype != np.uint8:
        raise ValueError(f"image must be a grey uint8 H x W array, got {image.dtype} {image.shape}")
    if sparse.shape != image.shape:
        raise ValueError(f"sparse depth shape {sparse.shape} differs from image shape {image.shape}")
    if not np.issubdtype(sparse.dtype, np.floating):
        raise ValueError(f"sparse depth must be float metres, got {sparse.dtype}")
    if not np.all(np.isfinite(sparse)) or np.any(sparse < 0):
        raise ValueError("sparse depth must be finite and >= 0 (0 = no return)")
    return image, sparse.astype(np.float32, copy=False)


class ImageByImage:
    """`complete_batch` for methods that complete one image at a time (the classical baselines)."""

    def complete_batch(self, images: list, sparses: list) -> list:
        return [self.complete(image, sparse) for image, sparse in zip(images, sparses)]
