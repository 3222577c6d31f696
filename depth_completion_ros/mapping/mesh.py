"""Triangle mesh of the occupancy iso-surface: marching cubes on the fused log-odds."""

from __future__ import annotations

import itertools

import numpy as np
import trimesh
from skimage.measure import marching_cubes

CHUNK = 32  # voxels per chunk side; neighbouring chunks share their boundary samples


def occupancy_mesh(occ_map) -> trimesh.Trimesh:
    """The log-odds = 0 surface around occupied space, sampled at voxel centres.

    Unknown space counts as free, so every occupied region is closed. Only chunks holding
    occupied voxels (and the chunks just below them, which own the crossings at their lower
    faces) are sampled; log-odds are clipped to [-1, 1] so vertices sit between voxel centres.
    """
    res = occ_map.config.resolution
    occupied = occ_map.occupied_voxels()
    if len(occupied) == 0:
        return trimesh.Trimesh()
    chunks = np.unique(np.floor_divide(np.floor(occupied / res).astype(np.int64), CHUNK), axis=0)
    below = np.array(list(itertools.product((0, -1), repeat=3)))
    chunks = np.unique((chunks[:, None, :] + below[None]).reshape(-1, 3), axis=0)
    samples = np.stack(np.meshgrid(*[np.arange(CHUNK + 1)] * 3, indexing="ij"), -1).reshape(-1, 3)
    vertices, faces, count = [], [], 0
    for chunk in chunks:
        origin = chunk * CHUNK
        value = occ_map.log_odds((origin + samples + 0.5) * res)
        field = np.where(np.isnan(value), -1.0, np.clip(value, -1.0, 1.0)).reshape((CHUNK + 1,) * 3)
        if not field.min() < 0.0 < field.max():
            continue
        v, f, _, _ = marching_cubes(field, level=0.0, spacing=(res, res, res))
        vertices.append(v + (origin + 0.5) * res)
        faces.append(f + count)
        count += len(v)
    if not vertices:
        return trimesh.Trimesh()
    return trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces), process=True)  # merges chunk seams

