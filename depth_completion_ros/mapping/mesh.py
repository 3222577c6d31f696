"""Triangle mesh of the observed surfaces: marching cubes between observed free and occupied space."""

from __future__ import annotations

import itertools

import numpy as np
import trimesh
from skimage.measure import marching_cubes

CHUNK = 32  # voxels per chunk side; neighbouring chunks share their boundary samples
_CORNERS = list(itertools.product((0, 1), repeat=3))


def occupancy_mesh(occ_map) -> trimesh.Trimesh:
    """The zero crossing of the mean log-odds, sampled at voxel centres, in observed space only.

    As in supereight2, a cube of eight neighbouring voxel centres yields triangles only when all
    eight are observed, so the mesh holds no faces against unknown space (behind surfaces, at
    the edge of what was seen); vertices sit at the interpolated zero crossing. Only chunks
    holding occupied voxels (and the chunks just below them, which own the crossings at their
    lower faces) are sampled.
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
        value = occ_map.mean_log_odds((origin + samples + 0.5) * res).reshape((CHUNK + 1,) * 3)
        observed = np.isfinite(value)
        # skimage's mask entry (i, j, k) enables the cube whose upper corner is sample (i, j, k).
        cubes = np.zeros_like(observed)
        cubes[1:, 1:, 1:] = np.logical_and.reduce([observed[a:a + CHUNK, b:b + CHUNK, c:c + CHUNK]
                                                   for a, b, c in _CORNERS])
        field = np.where(observed, value, 0.0)
        if not (cubes.any() and field[observed].min() < 0.0 < field[observed].max()):
            continue
        try:
            v, f, _, _ = marching_cubes(field, level=0.0, spacing=(res, res, res), mask=cubes)
        except RuntimeError:  # the crossings all lie in cubes with an unobserved corner
            continue
        vertices.append(v + (origin + 0.5) * res)
        faces.append(f + count)
        count += len(v)
    if not vertices:
        return trimesh.Trimesh()
    return trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces), process=True)  # merges chunk seams
