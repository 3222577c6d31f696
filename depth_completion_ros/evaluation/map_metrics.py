"""The paper's map evaluation: accuracy, completeness, correct and incorrect free space, memory.

Ground truth is the occupancy a perfect dense 360-degree sensor would map from the same sensor
positions within the same range (mapping.ground_truth), at the same resolution as the map scored,
so multi-resolution leaves are compared voxel by voxel at the finest resolution (exact volumes).
Real data has no survey: there a map is scored against a reference map of the same drive (the
64-beam map), optionally inside a region such as the cameras' field of view.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from ..recordings.poses import read_poses_csv
from ..mapping import OccupancyMap
from .ground_truth import ground_truth_map
from ..mapping.mesh import occupancy_mesh
from ..mapping.octree import finest_voxels
from ..sim.render import Raycaster

MESH_SAMPLES = 200_000
# Part of the ground truth's cache key: raised whenever integration changes what a dense sensor maps
# (2: a pixel's cell is freed only up to the surface its edges reach), so no map is scored against
# a cached truth that the integrator of its build would not make.
GROUND_TRUTH_RULES = 2


def ground_truth_positions(gt_dir: Path, rate_hz: float = 5.0) -> np.ndarray:
    """Sensor positions of the trajectory at the rate the map integrated scans."""
    trajectory = read_poses_csv(Path(gt_dir) / "registered_poses.csv")
    t = trajectory.stamps_ns
    stamps = np.arange(t[0], t[-1] + 1, int(1e9 / rate_hz))
    return trajectory.at(stamps)[:, :3, 3]


def ground_truth_occupancy(gt_dir: Path, config, progress: bool = True) -> OccupancyMap:
    """The dense ground-truth map of a simulated bag at a map configuration. It takes minutes, so it
    is kept in GT_DIR/cache/, keyed by the configuration, the positions and the world mesh."""
    gt_dir = Path(gt_dir)
    positions = ground_truth_positions(gt_dir)
    settings = {k: v for k, v in config.to_dict().items() if k != "threads"}  # threads change no voxel
    key = hashlib.sha256(json.dumps([settings, GROUND_TRUTH_RULES], sort_keys=True).encode() + positions.tobytes()
                         + (gt_dir / "world.ply").read_bytes()).hexdigest()[:16]
    cached = gt_dir / "cache" / f"ground_truth_{key}.npz"
    if cached.is_file():
        try:
            return OccupancyMap.load(cached)
        except ValueError:  # a damaged cache file: build it again
            cached.unlink()
    world = trimesh.load(gt_dir / "world.ply", force="mesh", process=False)
    gt = ground_truth_map(Raycaster(world), positions, config, progress=progress)
    cached.parent.mkdir(exist_ok=True)
    gt.save(cached)  # atomic
    return gt


def evaluate_map(occ_map: OccupancyMap, gt_dir: Path, progress: bool = True, gt: OccupancyMap | None = None) -> dict:
    gt_dir = Path(gt_dir)
    survey = np.asarray(trimesh.load(gt_dir / "survey_cloud.ply", process=False).vertices)
    if len(survey) == 0:
        raise ValueError(f"{gt_dir / 'survey_cloud.ply'} holds no points")
    if gt is None:
        gt = ground_truth_occupancy(gt_dir, occ_map.config, progress)
    elif gt.config.resolution != occ_map.config.resolution:
        raise ValueError(f"ground truth at {gt.config.resolution} m cannot score a map at {occ_map.config.resolution} m")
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


def compare_to_reference(occ_map: OccupancyMap, reference: OccupancyMap, inside=None) -> dict:
    """Free space of `occ_map` scored voxel by voxel against a reference map of the same place.

    Each finest voxel the map calls free is confirmed (the reference calls it free), contradicted
    (the reference calls it occupied: certainly wrong) or unseen (the reference never observed it),
    reported apart in m^3. A contradicted voxel with a face neighbour the reference calls free lies
    on the reference's surface boundary, where two maps of the same lidar already disagree by a
    voxel (rays cast through other pixels); the rest are counted apart as `free_contradicted_inside`.
    `inside(points) -> bool mask` restricts the count to a region.
    """
    if occ_map.config.resolution != reference.config.resolution:
        raise ValueError(f"map resolution {occ_map.config.resolution} differs from the reference's "
                         f"{reference.config.resolution}")
    res = occ_map.config.resolution
    centres, sizes, log_odds = occ_map.leaves()
    free = log_odds < 0
    faces = np.concatenate([np.eye(3), -np.eye(3)]) * res
    counts = np.zeros(4, np.int64)  # confirmed, contradicted, unseen, contradicted away from the boundary
    for chunk in finest_voxels(centres[free], sizes[free], res):
        if inside is not None:
            chunk = chunk[inside(chunk)]
        state = reference.classify(chunk)
        wrong = chunk[state > 0]
        on_boundary = np.zeros(len(wrong), bool)
        for face in faces:
            on_boundary |= reference.classify(wrong + face) < 0
        counts += [np.count_nonzero(state < 0), len(wrong), np.count_nonzero(state == 0),
                   np.count_nonzero(~on_boundary)]
    confirmed, contradicted, unseen, contradicted_inside = counts * res ** 3
    total = confirmed + contradicted + unseen
    return {
        "free_m3": total,
        "free_confirmed_m3": confirmed,
        "free_contradicted_m3": contradicted,
        "free_contradicted_inside_m3": contradicted_inside,
        "free_unseen_m3": unseen,
        "free_contradicted_pct": 100.0 * contradicted / total if total else 0.0,
        "free_contradicted_inside_pct": 100.0 * contradicted_inside / total if total else 0.0,
        "free_unseen_pct": 100.0 * unseen / total if total else 0.0,
    }


def in_camera_views(camera, T_world_cams, max_depth: float):
    """inside() for compare_to_reference: points in front of a camera at any of the given poses
    (4x4 world <- optical frame), projecting into its image within `max_depth`."""
    from ..sensors.se3 import invert

    T_cam_worlds = [invert(T) for T in T_world_cams]

    def inside(points: np.ndarray) -> np.ndarray:
        seen = np.zeros(len(points), bool)
        for T in T_cam_worlds:
            uv, z = camera.project(points @ T[:3, :3].T + T[:3, 3])
            with np.errstate(invalid="ignore"):
                seen |= ((z > 0) & (z <= max_depth) & (uv[:, 0] >= -0.5) & (uv[:, 0] < camera.width - 0.5)
                         & (uv[:, 1] >= -0.5) & (uv[:, 1] < camera.height - 0.5))
        return seen

    return inside
