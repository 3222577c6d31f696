"""The paper's map evaluation: accuracy, completeness, correct and incorrect free space, memory.

Ground truth is the occupancy a perfect dense 360-degree sensor would map from the same sensor
positions within the same range (mapping.ground_truth), at the same resolution as the map scored,
so multi-resolution leaves are compared voxel by voxel at the finest resolution (exact volumes).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from ..bagio.poses import read_poses_csv
from ..mapping import OccupancyMap
from .ground_truth import ground_truth_map
from ..mapping.mesh import occupancy_mesh
from ..mapping.octree import finest_voxels
from ..sim.render import Raycaster

MESH_SAMPLES = 200_000


def ground_truth_positions(gt_dir: Path, rate_hz: float = 5.0) -> np.ndarray:
    """Sensor positions of the trajectory at the rate the map integrated scans."""
    trajectory = read_poses_csv(Path(gt_dir) / "registered_poses.csv")
    t = trajectory.stamps_ns
    stamps = np.arange(t[0], t[-1] + 1, int(1e9 / rate_hz))
    return trajectory.at(stamps)[:, :3, 3]


def evaluate_map(occ_map: OccupancyMap, gt_dir: Path, progress: bool = True) -> dict:
    gt_dir = Path(gt_dir)
    world = trimesh.load(gt_dir / "world.ply", force="mesh", process=False)
    survey = np.asarray(trimesh.load(gt_dir / "survey_cloud.ply", process=False).vertices)
    if len(survey) == 0:
        raise ValueError(f"{gt_dir / 'survey_cloud.ply'} holds no points")
    gt = ground_truth_map(Raycaster(world), ground_truth_positions(gt_dir), occ_map.config, progress=progress)
    res = occ_map.config.resolution
    voxel = res ** 3

    centres, sizes, log_odds = occ_map.leaves()
    free = log_odds < 0
    correct_free = incorrect_free = 0
    for chunk in finest_voxels(centres[free], sizes[free], res):
        state = gt.classify(chunk)
        correct_free += int(np.count_nonzero(state < 0))
        incorrect_free += int(np.count_nonzero(state >= 0))
    ours_free = correct_free + incorrect_free

    gt_occupied = gt.occupied_voxels()
    completeness = int(np.count_nonzero(occ_map.classify(gt_occupied) > 0)) if len(gt_occupied) else 0

    mesh = occupancy_mesh(occ_map)
    if len(mesh.faces):
        samples, _ = trimesh.sample.sample_surface(mesh, MESH_SAMPLES, seed=0)
        accuracy = float(np.mean(cKDTree(survey).query(samples)[0]))
    else:
        accuracy = float("nan")
    return {
        "accuracy_m": accuracy,
        "completeness_m3": completeness * voxel,
        "gt_occupied_m3": len(gt_occupied) * voxel,
        "correct_free_m3": correct_free * voxel,
        "incorrect_free_pct": 100.0 * incorrect_free / ours_free if ours_free else 0.0,
        "free_m3": ours_free * voxel,
        "gt_free_m3": gt.free_volume(),
        "map_memory_mb": occ_map.memory_bytes() / 2**20,
    }
