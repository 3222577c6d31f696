"""Spherical (spinning) lidar models, ring recovery, beam masks and range images.

Convention: ring 0 is the top beam (row 0 of an organised Ouster cloud); column c looks at
azimuth pi - 2*pi*(c + 0.5)/columns, i.e. columns sweep clockwise seen from above starting behind
the sensor, so the forward direction (+x) is the middle column.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SphericalLidar:
    name: str
    elevations_deg: tuple  # one per ring, top (ring 0) to bottom
    columns: int
    min_range: float = 0.3
    max_range: float = 120.0
    frame_id: str = "lidar"

    @property
    def rings(self) -> int:
        return len(self.elevations_deg)

    @property
    def elevations(self) -> np.ndarray:
        return np.deg2rad(np.asarray(self.elevations_deg, dtype=float))

    @property
    def azimuths(self) -> np.ndarray:
        return np.pi - 2 * np.pi * (np.arange(self.columns) + 0.5) / self.columns

    @property
    def horizontal_resolution(self) -> float:
        return 2 * np.pi / self.columns

    @property
    def vertical_resolution(self) -> np.ndarray:
        """Angular spacing (rad) of each ring to its neighbours: the beam's true angular height."""
        e = self.elevations
        gaps = np.abs(np.diff(e))
        left = np.concatenate([gaps[:1], gaps])
        right = np.concatenate([gaps, gaps[-1:]])
        return 0.5 * (left + right)

    def ray_directions(self) -> np.ndarray:
        """Unit directions (rings x columns x 3) of every beam in the lidar frame."""
        el = self.elevations[:, None]
        az = self.azimuths[None, :]
        return np.stack(
            [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el) * np.ones_like(az)], axis=-1
        )

    def column_of(self, points: np.ndarray) -> np.ndarray:
        az = np.arctan2(points[:, 1], points[:, 0])
        return np.floor((np.pi - az) / (2 * np.pi) * self.columns).astype(np.int64) % self.columns

    def ring_from_elevation(self, points: np.ndarray) -> np.ndarray:
        """Nearest beam by elevation angle, for clouds that carry no ring field."""
        points = np.asarray(points, dtype=float)
        el = np.arctan2(points[:, 2], np.hypot(points[:, 0], points[:, 1]))
        order = np.argsort(self.elevations)
        sorted_el = self.elevations[order]
        idx = np.clip(np.searchsorted(sorted_el, el), 1, len(sorted_el) - 1)
        nearer_low = (el - sorted_el[idx - 1]) < (sorted_el[idx] - el)
        return order[np.where(nearer_low, idx - 1, idx)]


def _uniform(top, bottom, n):
    return tuple(float(x) for x in np.linspace(top, bottom, n))


OS1_64 = SphericalLidar("os1-64", _uniform(16.6, -16.6, 64), 1024, 0.3, 120.0, "os1_lidar")
# HDL-64E: upper block of 32 lasers at ~1/3 deg spacing, lower block of 32 at ~1/2 deg (KITTI).
HDL_64E = SphericalLidar(
    "hdl-64e", _uniform(2.0, -8.33, 32) + _uniform(-8.83, -24.33, 32), 2048, 0.9, 120.0, "velo_link"
)
LIDARS = {m.name: m for m in (OS1_64, HDL_64E)}


def rings_from_scan_order(points: np.ndarray, expected_rings: int | None = None) -> np.ndarray:
    """Ring index of each point of a cloud stored ring by ring (KITTI .bin).

    Each ring is one contiguous azimuth sweep that starts where the scan was cut, which need not
    be behind the sensor (KITTI cuts near the forward direction). So azimuth is measured as the
    angle swept since half a step before the first point (a ring may start a hair before it), and
    a new ring starts where that angle jumps back by more than half a turn.
    """
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] < 2 or len(points) == 0:
        raise ValueError(f"rings_from_scan_order needs N x 2+ points, N > 0; got shape {points.shape}")
    az = np.arctan2(points[:, 1], points[:, 0])
    # Sweep direction and angular step from the median step; wraps are large steps against it.
    step = np.median(np.diff(az)) if len(az) > 1 else 0.0
    direction = np.sign(step) or 1.0
    swept = np.mod(direction * (az - az[0]) + 0.5 * abs(step), 2 * np.pi)
    wraps = np.diff(swept) < -np.pi
    rings = np.concatenate([[0], np.cumsum(wraps)])
    if expected_rings is not None and rings[-1] + 1 != expected_rings:
        raise ValueError(f"recovered {rings[-1] + 1} rings from scan order, expected {expected_rings}")
    return rings.astype(np.int64)


def beam_mask(rings: np.ndarray, keep_every: int = 4, offset: int = 0) -> np.ndarray:
    """Boolean mask keeping every k-th ring (64 -> 16 beams with k = 4, the paper's sparse lidar)."""
    if keep_every < 1:
        raise ValueError(f"keep_every must be >= 1, got {keep_every}")
    return (np.asarray(rings) - offset) % keep_every == 0


def range_image_from_organised(xyz: np.ndarray) -> np.ndarray:
    """Range image (rings x columns, metres, 0 = no return) of an organised cloud (H x W x 3)."""
    xyz = np.asarray(xyz, dtype=np.float32)
    rng = np.linalg.norm(xyz, axis=-1)
    rng[~np.isfinite(rng)] = 0.0
    return rng


def points_from_range_image(range_image: np.ndarray, lidar: SphericalLidar) -> np.ndarray:
    """Organised cloud (rings x columns x 3) from a range image, zeros where there is no return."""
    return (lidar.ray_directions() * np.asarray(range_image, dtype=float)[..., None]).astype(np.float32)


def range_image_from_points(points: np.ndarray, lidar: SphericalLidar, rings: np.ndarray | None = None) -> np.ndarray:
    """Range image of an unorganised cloud by ring (given or from elevation) and azimuth; nearest wins."""
    points = np.asarray(points, dtype=float)
    rng = np.linalg.norm(points, axis=1)
    ok = np.isfinite(rng) & (rng > 0)
    points, rng = points[ok], rng[ok]
    rings = lidar.ring_from_elevation(points) if rings is None else np.asarray(rings)[ok]
    cols = lidar.column_of(points)
    image = np.full(lidar.rings * lidar.columns, np.inf, dtype=np.float32)
    np.minimum.at(image, rings * lidar.columns + cols, rng.astype(np.float32))
    image[~np.isfinite(image)] = 0.0
    return image.reshape(lidar.rings, lidar.columns)
