"""Safe space: where a spherical robot fits entirely inside known free space.

The planner never walks the octree per state. Once per map, the observed leaves are rasterised
into a grid at the planning resolution (a cell is free only if every map voxel in it is known
free), stored in blocks of 16^3 cells where the map knows something (a dense box over an
outdoor map is mostly unknown air and would cost a byte per cell of it), and the free cells are
eroded by a ball: the safe ones are those whose centre is farther than the robot radius (plus the
grid's quantisation margin) from every cell that is occupied or unknown. The erosion is exact and
bit-parallel (a block's rows of cells along z as bit masks, with a halo from its neighbours, ANDed
once per column of the ball), several times cheaper than a distance transform truncated at the
radius, which it replaced. A state query is then two array lookups.

A position p is valid iff every map voxel whose centre lies within `robot_radius` of p is known
free (unknown is not free: the paper plans only into observed free space). The margin
sqrt(3)/2 * (2 h - res), for planning cells h and map voxels res, makes the lookup imply that.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

FREE, UNKNOWN, OCCUPIED = -1, 0, 1


BLOCK = 16  # planning cells per block edge: only blocks that hold known space are stored


@njit(cache=True, nogil=True)
def _cell_range(first, n, origin, factor, shape, c0, c1, lo):
    """Planning cells [c0, c1) overlapped by a leaf (min corner `first`, edge `n` in map voxels)."""
    for a in range(3):
        lo[a] = first[a] - origin[a]
        c0[a] = max(lo[a] // factor, 0)
        c1[a] = min((lo[a] + n - 1) // factor + 1, shape[a])


@njit(cache=True, nogil=True)
def _voxel_boxes(centres, sizes, map_resolution):
    """Each leaf's first map voxel and edge in voxels, and the box [lo, hi) of them all, in one pass."""
    first = np.empty((len(sizes), 3), np.int64)
    extent = np.empty(len(sizes), np.int64)
    lo = np.full(3, np.iinfo(np.int64).max, np.int64)
    hi = np.full(3, np.iinfo(np.int64).min, np.int64)
    for i in range(len(sizes)):
        n = np.int64(np.rint(sizes[i] / map_resolution))
        extent[i] = n
        for a in range(3):
            f = np.int64(np.rint(centres[i, a] / map_resolution - 0.5 * n))
            first[i, a] = f
            lo[a] = min(lo[a], f)
            hi[a] = max(hi[a], f + n)
    return first, extent, lo, hi


@njit(cache=True, nogil=True)
def _touch_blocks(first, extent, origin, factor, shape, touched):
    """Mark every block that a leaf overlaps."""
    lo = np.empty(3, np.int64)
    c0 = np.empty(3, np.int64)
    c1 = np.empty(3, np.int64)
    for i in range(len(first)):
        _cell_range(first[i], extent[i], origin, factor, shape, c0, c1, lo)
        if c1[0] > c0[0] and c1[1] > c0[1] and c1[2] > c0[2]:
            for bx in range(c0[0] // BLOCK, (c1[0] - 1) // BLOCK + 1):  # loops, not a slice: most leaves are one voxel
                for by in range(c0[1] // BLOCK, (c1[1] - 1) // BLOCK + 1):
                    for bz in range(c0[2] // BLOCK, (c1[2] - 1) // BLOCK + 1):
                        touched[bx, by, bz] = True


@njit(cache=True, nogil=True)
def _paint_voxel_cells(first, extent, is_free, origin, shape, index, state):
    """Planning cells that are the map's voxels: each leaf fills whole cells (leaves are disjoint), so
    it is painted FREE or OCCUPIED one box per block it overlaps, with no per-voxel count."""
    lo = np.empty(3, np.int64)
    c0 = np.empty(3, np.int64)
    c1 = np.empty(3, np.int64)
    for i in range(len(first)):
        _cell_range(first[i], extent[i], origin, 1, shape, c0, c1, lo)
        value = FREE if is_free[i] else OCCUPIED
        for bx in range(c0[0] // BLOCK, (c1[0] - 1) // BLOCK + 1):
            x0, x1 = max(c0[0] - bx * BLOCK, 0), min(c1[0] - bx * BLOCK, BLOCK)
            for by in range(c0[1] // BLOCK, (c1[1] - 1) // BLOCK + 1):
                y0, y1 = max(c0[1] - by * BLOCK, 0), min(c1[1] - by * BLOCK, BLOCK)
                for bz in range(c0[2] // BLOCK, (c1[2] - 1) // BLOCK + 1):
                    z0, z1 = max(c0[2] - bz * BLOCK, 0), min(c1[2] - bz * BLOCK, BLOCK)
                    n = index[bx, by, bz]
                    for x in range(x0, x1):  # loops, not a slice: most leaves are one voxel
                        for y in range(y0, y1):
                            for z in range(z0, z1):
                                state[n, x, y, z] = value


@njit(cache=True, nogil=True)
def _rasterise(first, extent, is_free, origin, factor, shape, index, free_count, occupied):
    """Add every leaf to the planning cells it overlaps: the overlap volume (in voxels) to
    free_count for free leaves, a flag for occupied ones (both stored per block)."""
    lo = np.empty(3, np.int64)
    c0 = np.empty(3, np.int64)
    c1 = np.empty(3, np.int64)
    for i in range(len(first)):
        n = extent[i]
        _cell_range(first[i], n, origin, factor, shape, c0, c1, lo)
        for cx in range(c0[0], c1[0]):
            ox = min(lo[0] + n, (cx + 1) * factor) - max(lo[0], cx * factor)
            for cy in range(c0[1], c1[1]):
                oy = min(lo[1] + n, (cy + 1) * factor) - max(lo[1], cy * factor)
                for cz in range(c0[2], c1[2]):
                    b = index[cx // BLOCK, cy // BLOCK, cz // BLOCK]
                    x, y, z = cx % BLOCK, cy % BLOCK, cz % BLOCK
                    if is_free[i]:
                        oz = min(lo[2] + n, (cz + 1) * factor) - max(lo[2], cz * factor)
                        free_count[b, x, y, z] += ox * oy * oz
                    else:
                        occupied[b, x, y, z] = True


@njit(cache=True, nogil=True)
def _passable_at(passable, index, gx, gy, gz):
    """A cell of the whole grid; cells of blocks that are not stored are impassable."""
    if gx < 0 or gy < 0 or gz < 0:
        return False
    bx, by, bz = gx // BLOCK, gy // BLOCK, gz // BLOCK
    if bx >= index.shape[0] or by >= index.shape[1] or bz >= index.shape[2]:
        return False
    b = index[bx, by, bz]
    return b >= 0 and passable[b, gx % BLOCK, gy % BLOCK, gz % BLOCK]


@njit(cache=True, nogil=True, inline="always")
def _neighbours_all_passable(n_passable, index, key, whole):
    """Whether a block and its 26 neighbours are stored and passable in every cell."""
    for dx in range(-1, 2):
        for dy in range(-1, 2):
            for dz in range(-1, 2):
                bx, by, bz = key[0] + dx, key[1] + dy, key[2] + dz
                if bx < 0 or by < 0 or bz < 0 or bx >= index.shape[0] or by >= index.shape[1] or bz >= index.shape[2]:
                    return False
                n = index[bx, by, bz]
                if n < 0 or n_passable[n] != whole:
                    return False
    return True


@njit(cache=True, nogil=True, inline="always")
def _span(d, k):
    """For a neighbour offset d (-1, 0, 1) along an axis: the source cells in that block and where
    they start in a window of the block with a halo of k <= BLOCK cells."""
    if d < 0:
        return BLOCK - k, BLOCK, 0
    if d == 0:
        return 0, BLOCK, k
    return 0, k, k + BLOCK


@njit(cache=True, nogil=True, parallel=True)
def _row_masks(passable):
    """Every row of cells along z of every stored block as a bit mask (bit z set: passable)."""
    rows = np.zeros(passable.shape[:3], np.uint64)
    one = np.uint64(1)
    for b in prange(len(passable)):
        for x in range(BLOCK):
            for y in range(BLOCK):
                mask = np.uint64(0)
                for z in range(BLOCK):
                    if passable[b, x, y, z]:
                        mask |= one << np.uint64(z)
                rows[b, x, y] = mask
    return rows


@njit(cache=True, nogil=True)
def _gather_window(rows, index, key, k, window):
    """The rows of a block's window (the block and a halo of k <= BLOCK cells from its 26 neighbours)
    as bit masks along z, bit k + z for the block's cell z; cells of blocks not stored are impassable."""
    w = BLOCK + 2 * k
    full = (np.uint64(1) << np.uint64(w)) - np.uint64(1)
    below, above = np.uint64(BLOCK - k), np.uint64(BLOCK + k)
    window[:] = 0
    for dx in range(-1, 2):
        bx = key[0] + dx
        if bx < 0 or bx >= index.shape[0]:
            continue
        sx0, sx1, tx = _span(dx, k)
        for dy in range(-1, 2):
            by = key[1] + dy
            if by < 0 or by >= index.shape[1]:
                continue
            sy0, sy1, ty = _span(dy, k)
            for dz in range(-1, 2):
                bz = key[2] + dz
                if bz < 0 or bz >= index.shape[2]:
                    continue
                n = index[bx, by, bz]
                if n < 0:
                    continue
                for x in range(sx0, sx1):
                    for y in range(sy0, sy1):
                        row = rows[n, x, y]
                        if dz < 0:
                            piece = row >> below
                        elif dz == 0:
                            piece = row << np.uint64(k)
                        else:
                            piece = (row << above) & full
                        window[tx + x - sx0, ty + y - sy0] |= piece


def _ball_rows(radius_cells: float) -> np.ndarray:
    """The cell offsets (dx, dy, dz) with dx^2 + dy^2 + dz^2 <= radius_cells^2, as rows along z: one
    (dx, dy, h) per column of the ball, h the largest |dz| in it."""
    k = int(np.ceil(radius_cells))
    d = np.arange(-k, k + 1)
    dx, dy = (a.ravel() for a in np.meshgrid(d, d, indexing="ij"))
    rest = radius_cells * radius_cells - (dx * dx + dy * dy)
    inside = rest >= 0
    dx, dy, rest = dx[inside], dy[inside], rest[inside]
    h = np.floor(np.sqrt(rest)).astype(np.int64)
    h += (h + 1) ** 2 <= rest  # exact despite the square root's rounding
    h -= h * h > rest
    return np.stack([dx, dy, h], axis=1).astype(np.int64)


@njit(cache=True, nogil=True, parallel=True)
def _clear_blocks(passable, index, keys, ball, k):
    """Per stored block, the cells with no impassable cell at any offset of `ball` (`_ball_rows`:
    the cells within the robot's radius, k = its reach <= BLOCK cells): the passable cells eroded by
    the ball, exactly. Bit-parallel along z: a cell's row is clear of a ball column (dx, dy, h) where
    the window's row at (dx, dy) is passable within +-h of it, so a block costs an AND per row and
    column of the ball. A block with no passable cell, or passable throughout with its neighbours
    (wide free space), needs none."""
    w = BLOCK + 2 * k
    one = np.uint64(1)
    full = (one << np.uint64(w)) - one
    rows = _row_masks(passable)
    clear = np.zeros(passable.shape, np.bool_)
    n_passable = np.zeros(len(keys), np.int64)
    for b in prange(len(keys)):
        n_passable[b] = passable[b].sum()
    whole = BLOCK ** 3
    for b in prange(len(keys)):
        if n_passable[b] == 0:
            continue  # nothing here to clear
        if _neighbours_all_passable(n_passable, index, keys[b], whole):
            clear[b] = True  # every cell of the window is passable: the coarse free space of the map
            continue
        window = np.empty((w, w), np.uint64)
        _gather_window(rows, index, keys[b], k, window)
        eroded = np.empty((k + 1, w, w), np.uint64)  # eroded[h]: passable within +-h along z
        for x in range(w):
            for y in range(w):
                row = window[x, y]
                kept = row
                eroded[0, x, y] = kept
                for h in range(1, k + 1):
                    kept &= (row << np.uint64(h)) & (row >> np.uint64(h))
                    eroded[h, x, y] = kept
        for x in range(BLOCK):
            for y in range(BLOCK):
                safe = full
                for i in range(len(ball)):
                    safe &= eroded[ball[i, 2], x + k + ball[i, 0], y + k + ball[i, 1]]
                    if safe == 0:
                        break
                for z in range(BLOCK):
                    clear[b, x, y, z] = (safe >> np.uint64(z + k)) & one != 0
    return clear


@njit(cache=True, nogil=True)
def _lookup(safe, index, cells):
    out = np.zeros(len(cells), np.bool_)
    for i in range(len(cells)):
        out[i] = _passable_at(safe, index, cells[i, 0], cells[i, 1], cells[i, 2])
    return out


@njit(cache=True, nogil=True)
def _segments_clear(safe, index, a, b):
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
            if not _passable_at(safe, index, cell[0], cell[1], cell[2]):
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
        radius_cells = (self.robot_radius + self.margin) / self.resolution
        if radius_cells > BLOCK:  # the coarsest cell needed: (r + sqrt(3)/2 (2 h - res)) / h <= BLOCK
            needed = (self.robot_radius - np.sqrt(3.0) / 2.0 * self.map_resolution) / (BLOCK - np.sqrt(3.0))
            raise ValueError(f"the robot radius {self.robot_radius} m (plus the grid's margin) spans {radius_cells:.1f} "
                             f"planning cells of {self.resolution:.3f} m, more than the {BLOCK} a block's neighbours "
                             f"reach: plan at a coarser resolution ({np.ceil(needed / self.map_resolution - 1e-9) * self.map_resolution:.3f} m "
                             f"or more)")

        first, extent, lo_voxel, hi_voxel = _voxel_boxes(centres, sizes, self.map_resolution)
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
        self.shape = tuple(int(s) for s in -(-(hi_voxel - origin) // factor) + 1)
        touched = np.full(tuple(-(-s // BLOCK) for s in self.shape), unknown_is_free, np.bool_)
        _touch_blocks(first, extent, origin, factor, np.array(self.shape), touched)
        self.block_keys = np.argwhere(touched)
        stored = len(self.block_keys) * BLOCK ** 3
        if stored > max_cells:
            raise ValueError(f"the planning grid would store {stored:.3g} cells of the {np.prod(self.shape, dtype=float):.3g} "
                             f"in its box {self.shape}; limit the height with a z range or plan at a coarser resolution")
        self.block_index = np.full(touched.shape, -1, np.int32)
        self.block_index[tuple(self.block_keys.T)] = np.arange(len(self.block_keys), dtype=np.int32)
        self.state = np.full((len(self.block_keys),) + (BLOCK,) * 3, UNKNOWN, np.int8)  # per stored block
        if factor == 1:
            _paint_voxel_cells(first, extent, log_odds < 0, origin, np.array(self.shape), self.block_index, self.state)
        else:  # a cell is free only if free leaves cover every voxel of it
            free_count = np.zeros(self.state.shape, np.int32)
            occupied = np.zeros(self.state.shape, np.bool_)
            _rasterise(first, extent, log_odds < 0, origin, factor, np.array(self.shape), self.block_index, free_count,
                       occupied)
            self.state[free_count == factor ** 3] = FREE
            self.state[occupied] = OCCUPIED
            del free_count, occupied
        passable = self.state != OCCUPIED if unknown_is_free else self.state == FREE
        inner = [(1 <= c) & (c < n - 1) for c, n in zip(self._axis_cells(), self.shape)]  # not the padding
        self._keep_only(passable, *inner)
        ball = _ball_rows(radius_cells)
        self.safe = _clear_blocks(passable, self.block_index, self.block_keys, ball, int(np.ceil(radius_cells)))
        if z_range is not None:
            z_centres = (self.origin_cell[2] + self._axis_cells()[2] + 0.5) * self.resolution
            in_band = (z_centres >= self.bounds[0, 2]) & (z_centres <= self.bounds[1, 2])
            self._keep_only(self.safe, *inner[:2], in_band)

    def _axis_cells(self) -> list[np.ndarray]:
        """Cell coordinates along each axis of the block grid."""
        return [np.arange(n * BLOCK) for n in self.block_index.shape]

    def _keep_only(self, stored: np.ndarray, keep_x: np.ndarray, keep_y: np.ndarray, keep_z: np.ndarray):
        """stored (a value per stored cell) &= whether the cell's coordinate is kept on every axis (one bool
        array per axis of the block grid), in place. Only blocks with a cell not kept are touched: for
        the padding, the shell of blocks on the grid's faces, not every stored cell."""
        offsets = np.arange(BLOCK)
        per_axis = [keep[self.block_keys[:, axis, None] * BLOCK + offsets]
                    for axis, keep in enumerate((keep_x, keep_y, keep_z))]  # (stored blocks, BLOCK) each
        cut = np.flatnonzero(~np.logical_and.reduce([kept.all(axis=1) for kept in per_axis]))
        kx, ky, kz = (kept[cut] for kept in per_axis)
        stored[cut] &= kx[:, :, None, None] & ky[:, None, :, None] & kz[:, None, None, :]

    @classmethod
    def from_map(cls, occ_map, robot_radius: float, **options) -> "SafeSpace":
        centres, sizes, log_odds = occ_map.leaves(merge_free=True)
        return cls(centres, sizes, log_odds, occ_map.config.resolution, robot_radius, **options)

    # ----------------------------------------------------------------- queries
    @property
    def safe_cells(self) -> int:
        return int(self.safe.sum())

    def dense(self, which: str = "safe") -> np.ndarray:
        """The whole grid of `safe` (bool) or `state` (FREE, UNKNOWN, OCCUPIED) as one array, for
        plots and tests: it takes a byte per cell of the box, which the checker itself never does."""
        stored = {"safe": self.safe, "state": self.state}[which]
        out = np.full(tuple(int(n) * BLOCK for n in self.block_index.shape), UNKNOWN if which == "state" else False,
                      stored.dtype)
        for (bx, by, bz), block in zip(self.block_keys, stored):
            out[bx * BLOCK:(bx + 1) * BLOCK, by * BLOCK:(by + 1) * BLOCK, bz * BLOCK:(bz + 1) * BLOCK] = block
        return out[:self.shape[0], :self.shape[1], :self.shape[2]]

    def cells(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Grid indices (N x 3) of world points and whether each lies inside the grid."""
        pts = np.asarray(points, np.float64).reshape(-1, 3)
        idx = np.floor(pts / self.resolution).astype(np.int64) - self.origin_cell
        inside = np.all((idx >= 0) & (idx < self.shape), axis=1) & np.all(np.isfinite(pts), axis=1)
        return np.where(inside[:, None], idx, 0), inside

    def in_bounds(self, points: np.ndarray) -> np.ndarray:
        pts = np.asarray(points, np.float64).reshape(-1, 3)
        return np.all((pts >= self.bounds[0]) & (pts <= self.bounds[1]), axis=1)

    def is_valid(self, points: np.ndarray) -> np.ndarray:
        """Whether the robot, centred at each of N x 3 points, lies wholly in known free space."""
        idx, inside = self.cells(points)
        return inside & _lookup(self.safe, self.block_index, idx)

    def segments_valid(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Validity of each straight motion a[i] -> b[i]: every state along it is valid (every grid
        cell it passes through is checked, however short its stretch in the cell)."""
        a, b = np.asarray(a, np.float64).reshape(-1, 3), np.asarray(b, np.float64).reshape(-1, 3)
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
            return np.zeros(len(a), bool)
        return _segments_clear(self.safe, self.block_index, a / self.resolution - self.origin_cell, b / self.resolution - self.origin_cell)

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
