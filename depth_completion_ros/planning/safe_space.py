"""Safe space: where a spherical robot fits entirely inside known free space.

The planner never walks the octree per state. Once per map, the observed leaves are rasterised
into a grid at the planning resolution (a cell is free only if every map voxel in it is known
free), and a Euclidean distance transform of the free cells marks the safe ones: those whose
centre is farther than the robot radius (plus the grid's quantisation margin) from every cell
that is occupied or unknown. The transform is exact but truncated at that radius (a separable
squared-distance pass per axis over a window of +-radius cells), which is all the test needs and
several times faster than a full transform. A state query is then one array lookup.

A position p is valid iff every map voxel whose centre lies within `robot_radius` of p is known
free (unknown is not free: the paper plans only into observed free space). The margin
sqrt(3)/2 * (2 h - res), for planning cells h and map voxels res, makes the lookup imply that.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

FREE, UNKNOWN, OCCUPIED = -1, 0, 1


@njit(cache=True, nogil=True)
def _rasterise(first, extent, is_free, origin, factor, free_count, occupied):
    """Add every leaf (min corner `first` and edge `extent` in map voxels) to the planning cells it
    overlaps: the overlap volume (in voxels) to free_count for free leaves, a flag for occupied ones."""
    shape = free_count.shape
    lo = np.empty(3, np.int64)
    c0 = np.empty(3, np.int64)
    c1 = np.empty(3, np.int64)
    for i in range(len(first)):
        n = extent[i]
        for a in range(3):
            lo[a] = first[i, a] - origin[a]
            c0[a] = max(lo[a] // factor, 0)
            c1[a] = min((lo[a] + n - 1) // factor + 1, shape[a])
        for cx in range(c0[0], c1[0]):
            ox = min(lo[0] + n, (cx + 1) * factor) - max(lo[0], cx * factor)
            for cy in range(c0[1], c1[1]):
                oy = min(lo[1] + n, (cy + 1) * factor) - max(lo[1], cy * factor)
                for cz in range(c0[2], c1[2]):
                    if is_free[i]:
                        oz = min(lo[2] + n, (cz + 1) * factor) - max(lo[2], cz * factor)
                        free_count[cx, cy, cz] += ox * oy * oz
                    else:
                        occupied[cx, cy, cz] = True


@njit(cache=True, nogil=True, parallel=True)
def _clear_cells(passable, radius_cells):
    """Cells whose centre is farther than `radius_cells` (in cells) from every impassable cell's
    centre. The grid's outer layer must be impassable (nothing beyond it is nearer)."""
    nx, ny, nz = passable.shape
    k = int(np.ceil(radius_cells))
    cap = (k + 1) * (k + 1)
    along_z = np.empty((nx, ny, nz), np.int16)  # squared distance along z, capped
    for x in prange(nx):
        for y in range(ny):
            d = k + 1
            for z in range(nz):
                d = 0 if not passable[x, y, z] else min(d + 1, k + 1)
                along_z[x, y, z] = d
            d = k + 1
            for z in range(nz - 1, -1, -1):
                d = 0 if not passable[x, y, z] else min(d + 1, k + 1)
                along_z[x, y, z] = min(along_z[x, y, z], d) ** 2
    in_yz = np.full((nx, ny, nz), cap, np.int16)
    for x in prange(nx):
        for y in range(ny):
            for dy in range(-k, k + 1):
                if 0 <= y + dy < ny:
                    for z in range(nz):
                        v = along_z[x, y + dy, z] + dy * dy
                        if v < in_yz[x, y, z]:
                            in_yz[x, y, z] = v
    limit = radius_cells * radius_cells
    clear = np.zeros((nx, ny, nz), np.bool_)
    for x in prange(nx):
        for y in range(ny):
            for z in range(nz):
                best = cap
                for dx in range(-k, k + 1):
                    if 0 <= x + dx < nx:
                        v = in_yz[x + dx, y, z] + dx * dx
                        if v < best:
                            best = v
                clear[x, y, z] = best > limit
    return clear


@njit(cache=True, nogil=True)
def _segments_clear(safe, a, b):
    """Whether every grid cell that each segment a[i] -> b[i] (in cell units) passes through is safe:
    an exact voxel traversal (Amanatides and Woo), so any part of a clear segment is clear too."""
    out = np.ones(len(a), np.bool_)
    cell = np.empty(3, np.int64)
    step = np.empty(3, np.int64)
    t_max = np.empty(3)
    t_delta = np.empty(3)
    for i in range(len(a)):
        for k in range(3):
            cell[k] = int(np.floor(a[i, k]))
            d = b[i, k] - a[i, k]
            if d > 0:
                step[k], t_max[k], t_delta[k] = 1, (cell[k] + 1 - a[i, k]) / d, 1.0 / d
            elif d < 0:
                step[k], t_max[k], t_delta[k] = -1, (cell[k] - a[i, k]) / d, -1.0 / d
            else:
                step[k], t_max[k], t_delta[k] = 0, np.inf, np.inf
        while True:
            if not (0 <= cell[0] < safe.shape[0] and 0 <= cell[1] < safe.shape[1] and 0 <= cell[2] < safe.shape[2]) \
                    or not safe[cell[0], cell[1], cell[2]]:
                out[i] = False
                break
            k = 0 if t_max[0] <= t_max[1] and t_max[0] <= t_max[2] else (1 if t_max[1] <= t_max[2] else 2)
            if t_max[k] > 1.0:
                break
            cell[k] += step[k]
            t_max[k] += t_delta[k]
    return out


class SafeSpace:
    """Collision checker for a spherical robot on an occupancy map's observed leaves.

    `SafeSpace(centres, sizes, log_odds, map_resolution, robot_radius)` takes what
    `OccupancyMap.leaves()` returns (or the mapper's `map_voxels` cloud); `SafeSpace.from_map`
    takes the map. `resolution` sets a coarser planning cell (a multiple of the map's voxel);
    `z_range` limits the robot's centre to a height band (for ground robots), which also keeps
    the grid small.
    """

    def __init__(self, centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, map_resolution: float,
                 robot_radius: float, resolution: float | None = None, unknown_is_free: bool = False,
                 z_range: tuple[float, float] | None = None, max_cells: int = 400_000_000):
        centres = np.asarray(centres, np.float64).reshape(-1, 3)
        sizes = np.asarray(sizes, np.float64).reshape(-1)
        log_odds = np.asarray(log_odds, np.float32).reshape(-1)
        if not len(centres) == len(sizes) == len(log_odds):
            raise ValueError(f"leaves need as many centres, sizes and log-odds, got {len(centres)}, {len(sizes)}, "
                             f"{len(log_odds)}")
        if not np.all(np.isfinite(centres)) or not np.all(np.isfinite(log_odds)) or np.any(~(sizes > 0)):
            raise ValueError("leaves must have finite centres and log-odds and positive sizes")
        if not map_resolution > 0:
            raise ValueError(f"map resolution must be positive, got {map_resolution}")
        if not robot_radius >= 0:
            raise ValueError(f"robot radius must be >= 0, got {robot_radius}")
        factor = 1 if resolution is None else int(round(resolution / map_resolution))
        if factor < 1 or abs(factor * map_resolution - (resolution or map_resolution)) > 1e-6:
            raise ValueError(f"planning resolution {resolution} must be a multiple of the map's {map_resolution}")
        if len(centres) == 0:
            raise ValueError("the map has no observed space to plan in")
        self.map_resolution = float(map_resolution)
        self.resolution = factor * self.map_resolution
        self.robot_radius = float(robot_radius)
        self.unknown_is_free = bool(unknown_is_free)
        self.margin = np.sqrt(3.0) / 2.0 * (2.0 * self.resolution - self.map_resolution)

        extent = np.rint(sizes / map_resolution).astype(np.int64)
        first = np.rint(centres / map_resolution - 0.5 * extent[:, None]).astype(np.int64)
        lo_voxel, hi_voxel = first.min(axis=0), (first + extent[:, None]).max(axis=0)
        self.bounds = np.stack([lo_voxel, hi_voxel]).astype(np.float64) * map_resolution  # the box of known space
        if z_range is not None:
            z_lo, z_hi = float(z_range[0]), float(z_range[1])
            if not z_lo < z_hi:
                raise ValueError(f"z range must be (low, high) with low < high, got {z_range}")
            self.bounds[0, 2], self.bounds[1, 2] = max(self.bounds[0, 2], z_lo), min(self.bounds[1, 2], z_hi)
            if self.bounds[0, 2] >= self.bounds[1, 2]:
                raise ValueError(f"z range {z_range} does not meet the known space (z {lo_voxel[2] * map_resolution:.2f}"
                                 f"..{hi_voxel[2] * map_resolution:.2f} m)")
            reach = int(np.ceil((self.robot_radius + self.margin) / map_resolution)) + factor
            lo_voxel[2] = max(lo_voxel[2], int(np.floor(z_lo / map_resolution)) - reach)
            hi_voxel[2] = min(hi_voxel[2], int(np.ceil(z_hi / map_resolution)) + reach)
            in_band = (first[:, 2] + extent > lo_voxel[2] - factor) & (first[:, 2] < hi_voxel[2] + factor)
            first, extent, log_odds = first[in_band], extent[in_band], log_odds[in_band]
        # One unknown cell of padding all round: beyond the box nothing is known.
        self.origin_cell = np.floor_divide(lo_voxel, factor) - 1
        origin = self.origin_cell * factor  # in map voxels
        shape = tuple(int(s) for s in -(-(hi_voxel - origin) // factor) + 1)
        if np.prod(shape, dtype=np.float64) > max_cells:
            raise ValueError(f"the planning grid would have {np.prod(shape, dtype=np.float64):.3g} cells "
                             f"({shape}); limit the height with a z range or plan at a coarser resolution")
        free_count = np.zeros(shape, np.int32)
        occupied = np.zeros(shape, np.bool_)
        _rasterise(first, extent, log_odds < 0, origin, factor, free_count, occupied)
        self.state = np.full(shape, UNKNOWN, np.int8)
        self.state[free_count == factor ** 3] = FREE
        self.state[occupied] = OCCUPIED
        del free_count, occupied
        passable = self.state != OCCUPIED if unknown_is_free else self.state == FREE
        passable[[0, -1], :, :] = passable[:, [0, -1], :] = passable[:, :, [0, -1]] = False
        self.safe = _clear_cells(passable, (self.robot_radius + self.margin) / self.resolution)
        if z_range is not None:
            z_centres = (self.origin_cell[2] + np.arange(shape[2]) + 0.5) * self.resolution
            self.safe[:, :, (z_centres < self.bounds[0, 2]) | (z_centres > self.bounds[1, 2])] = False

    @classmethod
    def from_map(cls, occ_map, robot_radius: float, **options) -> "SafeSpace":
        centres, sizes, log_odds = occ_map.leaves(merge_free=True)
        return cls(centres, sizes, log_odds, occ_map.config.resolution, robot_radius, **options)

    # ----------------------------------------------------------------- queries
    def cells(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Grid indices (N x 3) of world points and whether each lies inside the grid."""
        pts = np.asarray(points, np.float64).reshape(-1, 3)
        idx = np.floor(pts / self.resolution).astype(np.int64) - self.origin_cell
        inside = np.all((idx >= 0) & (idx < self.safe.shape), axis=1) & np.all(np.isfinite(pts), axis=1)
        return np.where(inside[:, None], idx, 0), inside

    def in_bounds(self, points: np.ndarray) -> np.ndarray:
        pts = np.asarray(points, np.float64).reshape(-1, 3)
        return np.all((pts >= self.bounds[0]) & (pts <= self.bounds[1]), axis=1)

    def is_valid(self, points: np.ndarray) -> np.ndarray:
        """Whether the robot, centred at each of N x 3 points, lies wholly in known free space."""
        idx, inside = self.cells(points)
        return inside & self.safe[idx[:, 0], idx[:, 1], idx[:, 2]]

    def segments_valid(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Validity of each straight motion a[i] -> b[i]: every state along it is valid (every grid
        cell it passes through is checked, however short its stretch in the cell)."""
        a, b = np.asarray(a, np.float64).reshape(-1, 3), np.asarray(b, np.float64).reshape(-1, 3)
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            return np.zeros(len(a), bool)
        return _segments_clear(self.safe, a / self.resolution - self.origin_cell, b / self.resolution - self.origin_cell)

    def nearest_valid(self, point: np.ndarray, tolerance: float) -> np.ndarray | None:
        """The valid cell centre nearest to `point` within `tolerance` metres, or None."""
        point = np.asarray(point, np.float64)
        reach = int(np.ceil(tolerance / self.resolution)) + 1
        offsets = np.stack(np.meshgrid(*[np.arange(-reach, reach + 1)] * 3, indexing="ij"), -1).reshape(-1, 3)
        centre_cell = np.floor(point / self.resolution).astype(np.int64)
        candidates = (centre_cell + offsets + 0.5) * self.resolution
        distance = np.linalg.norm(candidates - point, axis=1)
        ok = (distance <= tolerance) & self.is_valid(candidates) & self.in_bounds(candidates)
        return candidates[ok][np.argmin(distance[ok])] if ok.any() else None
