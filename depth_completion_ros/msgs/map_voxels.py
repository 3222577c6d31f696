"""The mapper's `map_voxels` cloud: every observed leaf of the octree, for planners.

One point per leaf: its centre, edge length and fused log-odds (free < 0 < occupied), so a
subscriber rebuilds the known space exactly. The mapper sends OccupancyMap.leaves(merge_free=True):
cubes whose leaves are all free come as one leaf, with the state of every voxel unchanged.
"""

from __future__ import annotations

import numpy as np

from .pointcloud import array_to_cloud, cloud_to_array
from .types import MessageTypes

MAP_VOXEL_DTYPE = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("size", "<f4"), ("log_odds", "<f4")])


def leaves_to_cloud(centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, frame_id: str, stamp_ns: int,
                    types: MessageTypes):
    points = np.empty(len(sizes), MAP_VOXEL_DTYPE)
    points["x"], points["y"], points["z"] = np.asarray(centres, np.float32).reshape(-1, 3).T
    points["size"], points["log_odds"] = sizes, log_odds
    return array_to_cloud(points, frame_id, stamp_ns, types)


def cloud_to_leaves(msg) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centres N x 3, sizes N, log-odds N) of a map_voxels cloud; ValueError naming what is wrong."""
    points = cloud_to_array(msg).reshape(-1)
    missing = [name for name in MAP_VOXEL_DTYPE.names if name not in (points.dtype.names or ())]
    if missing:
        raise ValueError(f"map_voxels cloud lacks field(s) {missing}; it has {list(points.dtype.names or ())}")
    centres = np.stack([points[k] for k in "xyz"], axis=1).astype(np.float64)
    sizes, log_odds = points["size"].astype(np.float64), points["log_odds"].astype(np.float32)
    if not (np.all(np.isfinite(centres)) and np.all(np.isfinite(log_odds)) and np.all(sizes > 0)):
        raise ValueError("map_voxels cloud has non-finite centres or log-odds, or non-positive sizes")
    return centres, sizes, log_odds
