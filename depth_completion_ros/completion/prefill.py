"""A fast, differentiable-free dense prior from sparse lidar depth, in torch.

Spinning-lidar returns in an image lie on near-horizontal ring curves, dense along a ring and ~16 px
apart across rings for 16 beams. The prior closes the small gaps along rings (nearest return wins
within a few pixels), then interpolates linearly down each column between the ring above and the
ring below in inverse depth (exact for planes, since 1/z is affine in the pixel row on a plane),
extrapolating below the lowest ring with the slope of the last two rings (the ground ahead) and
extending the top ring upward. The networks refine this prior in log depth,
so an untrained network already starts from interpolation and learns the image-guided corrections.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F

from .inputs import ImageByImage, check_frame
from ..sensors.sigma import linear_sigma

_FAR = 1.0e4  # metres; inverted depth (FAR - d) makes max-pooling pick the nearest return


def _along_rings(sparse: torch.Tensor, width: int) -> torch.Tensor:
    inv = torch.where(sparse > 0, _FAR - sparse, torch.zeros_like(sparse))
    pooled = F.max_pool2d(inv, kernel_size=(1, width), stride=1, padding=(0, width // 2))
    return torch.where(pooled > 0, _FAR - pooled, torch.zeros_like(pooled))


def lidar_prior(sparse: torch.Tensor, ring_gap_px: int = 5, min_depth: float = 0.3) -> torch.Tensor:
    """Dense depth (B x 1 x H x W, metres) from sparse depth (0 = no return); columns without any
    return stay 0."""
    filled = _along_rings(sparse, ring_gap_px)
    valid = filled > 0
    inv = torch.where(valid, 1.0 / filled.clamp(min=min_depth), torch.zeros_like(filled))
    h = filled.shape[-2]
    rows = torch.arange(h, device=filled.device).view(1, 1, h, 1).expand_as(filled)
    none = torch.full_like(rows, -1)
    above = torch.cummax(torch.where(valid, rows, none), dim=2).values
    below = torch.cummax(torch.where(valid, h - 1 - rows, none).flip(2), dim=2).values.flip(2)
    below = torch.where(below >= 0, h - 1 - below, none)
    has_above, has_below = above >= 0, below >= 0
    i_above = torch.gather(inv, 2, above.clamp(min=0))
    i_below = torch.gather(inv, 2, below.clamp(min=0))
    t = (rows - above).to(inv.dtype) / (below - above).clamp(min=1).to(inv.dtype)
    between = i_above + t * (i_below - i_above)
    # Below the lowest ring: continue the inverse-depth slope between the two lowest rings.
    second = torch.gather(above, 2, (above - 1).clamp(min=0))
    i_second = torch.gather(inv, 2, second.clamp(min=0))
    slope = torch.where(second >= 0, (i_above - i_second) / (above - second).clamp(min=1).to(inv.dtype),
                        torch.zeros_like(inv))
    extrapolated = (i_above + slope.clamp(min=0) * (rows - above).to(inv.dtype)).clamp(max=1.0 / min_depth)
    result = torch.where(has_above & has_below, between,
                         torch.where(has_above, extrapolated, torch.where(has_below, i_below, torch.zeros_like(inv))))
    return torch.where(result > 0, 1.0 / result.clamp(min=1e-6), torch.zeros_like(result))


class RingPrior(ImageByImage):
    """The prior alone as a completion baseline (what the networks refine), with the linear sigma model."""

    name = "prior"

    def complete(self, image, sparse):
        _, sparse = check_frame(image, sparse)
        with torch.inference_mode():
            depth = lidar_prior(torch.from_numpy(sparse)[None, None])[0, 0].numpy()
        depth = np.where(depth > 0, depth, np.float32(sparse[sparse > 0].mean() if sparse.any() else 1.0))
        return depth, linear_sigma(depth)
