"""Training losses, each averaged over the pixels with valid ground truth (finite and > 0)."""

from __future__ import annotations

import math

import torch


def valid_mask(target: torch.Tensor) -> torch.Tensor:
    return torch.isfinite(target) & (target > 0)


def _scored(target: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(mask of valid pixels, target with 1 elsewhere): no NaN or 0 reaches a loss's arithmetic,
    whose gradient would otherwise turn NaN even at the masked-out pixels."""
    mask = valid_mask(target)
    return mask, torch.where(mask, target, torch.ones_like(target))


def _masked_mean(values: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    # With no valid pixel the loss is 0 but still connected to the graph, so backward() works.
    return values[mask].sum() / mask.sum().clamp(min=1)


def rel_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """REL = mean(|y - f| / y): scale-free, so near and far pixels weigh alike."""
    mask, y = _scored(target)
    return _masked_mean((y - pred).abs() / y, mask)


def l1_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """mean |y - f| in metres."""
    mask, y = _scored(target)
    return _masked_mean((y - pred).abs(), mask)


def l2_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """mean (y - f)^2 in square metres (the MSE, not its root)."""
    mask, y = _scored(target)
    return _masked_mean((y - pred) ** 2, mask)


def log_l1_loss(pred: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """mean |log y - log f|: REL to first order, but unbounded for underestimates (REL saturates at 1),
    so a network that puts the sky (256 m) at the nearest wall's depth keeps being pulled outwards."""
    mask, y = _scored(target)
    return _masked_mean((torch.log(y) - torch.log(pred.clamp(min=1e-6))).abs(), mask)


def uncertainty_loss(pred: torch.Tensor, log_var: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """L_unc = mean(|y - f|^2 / sigma^2 + log sigma^2), written in log sigma^2 for stability."""
    mask, y = _scored(target)
    return _masked_mean((y - pred) ** 2 * torch.exp(-log_var) + log_var, mask)


def laplace_uncertainty_loss(pred: torch.Tensor, log_var: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Twice the Laplace negative log-likelihood with standard deviation sigma (scale b = sigma / sqrt 2),
    up to a constant: mean(2 sqrt(2) |y - f| / sigma + log sigma^2). Real depth errors are heavy-tailed:
    the Gaussian L_unc lets a few gross errors (depth edges) inflate sigma for every pixel like them,
    the Laplace one grows only linearly with the error, so sigma can stay small where depth is good."""
    mask, y = _scored(target)
    return _masked_mean(2.0 * math.sqrt(2.0) * (y - pred).abs() * torch.exp(-0.5 * log_var) + log_var, mask)


DEPTH_LOSSES = {"rel": rel_loss, "logl1": log_l1_loss, "l1": l1_loss, "l2": l2_loss}
UNCERTAINTY_LOSSES = {"gaussian": uncertainty_loss, "laplace": laplace_uncertainty_loss}
