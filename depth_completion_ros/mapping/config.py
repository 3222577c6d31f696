"""Map parameters with their defaults in one place (Tao et al. IROS 2022 and supereight2)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from ..sensors.sigma import K_SIGMA, SIGMA_MAX, SIGMA_MIN


@dataclass(frozen=True)
class MapConfig:
    """Occupancy map and inverse sensor model parameters.

    The surface thickness tau = k_tau * d is clamped to [tau_min_factor, tau_max_factor] voxels as
    in supereight2's defaults; sigma(d) = clamp(k_sigma * d, sigma_min, sigma_max) is the paper's
    linear model for raw depth. `threads` parallelises the per-voxel updates of one frame.
    """

    resolution: float = 0.065
    max_range: float = 50.0
    k_sigma: float = K_SIGMA
    sigma_min: float = SIGMA_MIN
    sigma_max: float = SIGMA_MAX
    k_tau: float = 0.026
    tau_min_factor: float = 6.0
    tau_max_factor: float = 16.0
    l_min: float = -5.015
    weight_cap: int = 20
    rejection_ratio: float = 2.0
    threads: int = 2

    def __post_init__(self):
        for name in ("resolution", "max_range", "k_sigma", "sigma_min", "sigma_max", "k_tau",
                     "tau_min_factor", "tau_max_factor", "rejection_ratio"):
            value = getattr(self, name)
            if not (value > 0 and value < float("inf")):
                raise ValueError(f"MapConfig.{name} must be positive and finite, got {value}")
        if self.sigma_min > self.sigma_max:
            raise ValueError(f"MapConfig.sigma_min {self.sigma_min} exceeds sigma_max {self.sigma_max}")
        if self.tau_min_factor > self.tau_max_factor:
            raise ValueError(f"MapConfig.tau_min_factor {self.tau_min_factor} exceeds tau_max_factor "
                             f"{self.tau_max_factor}")
        if not self.l_min < 0:
            raise ValueError(f"MapConfig.l_min must be negative, got {self.l_min}")
        if not 1 <= int(self.weight_cap) <= 255 or int(self.weight_cap) != self.weight_cap:
            raise ValueError(f"MapConfig.weight_cap must be an integer in [1, 255], got {self.weight_cap}")
        if int(self.threads) != self.threads or self.threads < 1:
            raise ValueError(f"MapConfig.threads must be a positive integer, got {self.threads}")

    @property
    def tau_min(self) -> float:
        return self.tau_min_factor * self.resolution

    @property
    def tau_max(self) -> float:
        return self.tau_max_factor * self.resolution

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, values: dict) -> "MapConfig":
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f"unknown MapConfig fields: {unknown}")
        return cls(**values)
