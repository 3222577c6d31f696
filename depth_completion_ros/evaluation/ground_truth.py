"""Ground-truth occupancy of a simulated world: what a perfect, dense 360-degree sensor would map.

At every trajectory position a dense spherical range image of the world mesh is rendered and
integrated with a tiny sigma at the map's resolution, so free space, surfaces and unknown space
follow the same definitions (and the same 50 m limit) as the maps being scored.
"""

from __future__ import annotations

import numpy as np
from tqdm import tqdm

from ..sensors.lidar import SphericalLidar
from ..sensors.se3 import make_pose
from ..sim.render import render_range_image
from ..mapping.config import MapConfig
from ..mapping.octree import OccupancyMap


def dense_lidar(rings: int = 720, columns: int = 1440, max_range: float = 50.0) -> SphericalLidar:
    """A virtual lidar covering the whole sphere with `rings` x `columns` beams (0.25 deg by default)."""
    step = 180.0 / rings
    elevations = tuple(np.linspace(90.0 - step / 2, -90.0 + step / 2, rings))
    return SphericalLidar("dense-360", elevations, columns, min_range=0.05, max_range=max_range, frame_id="gt")


def ground_truth_map(raycaster, positions: np.ndarray, config: MapConfig | None = None, rings: int = 720,
                     columns: int = 1440, sigma: float = 1e-3, progress: bool = False) -> OccupancyMap:
    """Occupancy seen by a dense 360-degree sensor at each of `positions` (N x 3, world frame).

    `raycaster` is anything with `distances(origins, directions) -> ranges` (inf on a miss), such
    as depth_completion_ros.sim.Raycaster.
    """
    positions = np.asarray(positions, dtype=float).reshape(-1, 3)
    if not np.all(np.isfinite(positions)):
        raise ValueError("ground-truth positions contain NaN or inf")
    if not sigma > 0:
        raise ValueError(f"sigma must be positive, got {sigma}")
    occ_map = OccupancyMap(config)
    lidar = dense_lidar(rings, columns, occ_map.config.max_range)
    sigma_image = np.full((lidar.rings, lidar.columns), sigma, np.float32)
    for p in tqdm(positions, desc="ground truth", unit="pose", disable=not progress):
        T = make_pose(np.eye(3), p)
        occ_map.integrate_scan(render_range_image(raycaster, T, lidar), lidar, T, sigma=sigma_image)
    return occ_map
