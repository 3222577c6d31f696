"""The mapper's `map_voxels` cloud: every observed leaf of the octree, for planners, and its updates.

One point per leaf: its centre, edge length and fused log-odds (free < 0 < occupied), so a
subscriber rebuilds the known space exactly. The mapper sends OccupancyMap.leaves(merge_free=True):
cubes whose leaves are all free come as one leaf, with the state of every voxel unchanged.

`map_voxels_updates` carries what changed since the mapper's previous publication, so a subscriber
need not take the whole map each time: the world is cut into aligned cubic tiles (leaves larger
than a tile come as tile-sized pieces) and an update holds the whole new content of every tile that
changed, each point with the edge of its tile. Applying one replaces those tiles; a point with
log-odds 0 and the tile's size says the tile is now unknown (after a reset). Replacement is
absolute, so an update applies to any older copy that it covers. MapVoxelsAssembler is the
subscriber's side: the latched full map, then every newer update.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .pointcloud import array_to_cloud, cloud_to_array
from .types import MessageTypes

MAP_VOXEL_DTYPE = np.dtype([("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("size", "<f4"), ("log_odds", "<f4")])
MAP_UPDATE_DTYPE = np.dtype(MAP_VOXEL_DTYPE.descr + [("tile", "<f4")])
_KEY_BITS = 21  # per axis: 2^21 tiles of a few metres each way is far more than any map


def leaves_to_cloud(centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, frame_id: str, stamp_ns: int,
                    types: MessageTypes, tile: float | None = None):
    """The map_voxels cloud of these leaves; with `tile`, a map_voxels_updates cloud of whole tiles."""
    rows = np.empty((len(sizes), 5 if tile is None else 6), np.float32)
    rows[:, :3], rows[:, 3], rows[:, 4] = np.asarray(centres).reshape(-1, 3), sizes, log_odds
    if tile is not None:
        rows[:, 5] = tile
    return records_to_cloud(rows, frame_id, stamp_ns, types)


def records_to_cloud(rows: np.ndarray, frame_id: str, stamp_ns: int, types: MessageTypes):
    """The map_voxels cloud of float32 rows x, y, z, size, log-odds (OccupancyMap.leaf_records), sent as
    they lie in memory; rows with a sixth column, the tile edge, make a map_voxels_updates cloud."""
    rows = np.ascontiguousarray(rows, np.float32)
    if rows.ndim != 2 or rows.shape[1] not in (5, 6):
        raise ValueError(f"map_voxels rows must be N x 5 (or N x 6 with the tile edge), got shape {rows.shape}")
    dtype = MAP_VOXEL_DTYPE if rows.shape[1] == 5 else MAP_UPDATE_DTYPE
    return array_to_cloud(rows.view(dtype).reshape(-1), frame_id, stamp_ns, types)


def cloud_to_leaves(msg) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(centres N x 3, sizes N, log-odds N) of a map_voxels cloud; ValueError naming what is wrong."""
    points = _checked_points(msg, MAP_VOXEL_DTYPE)
    return _leaf_arrays(points)


def cloud_to_update(msg) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(centres, sizes, log-odds, tile edge) of a map_voxels_updates cloud; ValueError naming what is wrong."""
    points = _checked_points(msg, MAP_UPDATE_DTYPE)
    tiles = np.unique(points["tile"])
    if len(tiles) > 1 or (len(tiles) == 1 and not (np.isfinite(tiles[0]) and tiles[0] > 0)):
        raise ValueError(f"map_voxels_updates cloud needs one positive tile edge, got {tiles[:5].tolist()}")
    centres, sizes, log_odds = _leaf_arrays(points)
    if len(sizes) and np.any(sizes > tiles[0] * (1 + 1e-6)):
        raise ValueError(f"map_voxels_updates cloud has leaves larger than its tile edge {tiles[0]:g} m")
    return centres, sizes, log_odds, float(tiles[0]) if len(tiles) else 0.0


def _checked_points(msg, dtype: np.dtype) -> np.ndarray:
    points = cloud_to_array(msg).reshape(-1)
    missing = [name for name in dtype.names if name not in (points.dtype.names or ())]
    if missing:
        raise ValueError(f"map_voxels cloud lacks field(s) {missing}; it has {list(points.dtype.names or ())}")
    return points


def _leaf_arrays(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    centres = np.stack([points[k] for k in "xyz"], axis=1).astype(np.float64)
    sizes, log_odds = points["size"].astype(np.float64), points["log_odds"].astype(np.float32)
    if not (np.all(np.isfinite(centres)) and np.all(np.isfinite(log_odds)) and np.all(sizes > 0)):
        raise ValueError("map_voxels cloud has non-finite centres or log-odds, or non-positive sizes")
    return centres, sizes, log_odds


def split_to_tiles(centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, tile: float):
    """The same leaves with every one larger than `tile` cut into tile-sized cubes of its value, so
    each leaf lies in exactly one tile (octree leaves are aligned, and tiles are a power-of-two multiple
    of the voxel)."""
    big = sizes > tile * (1 + 1e-6)
    if not big.any():
        return centres, sizes, log_odds
    parts = [(centres[~big], sizes[~big], log_odds[~big])]
    for size in np.unique(sizes[big]):
        same = big & (sizes == size)
        n = int(round(size / tile))
        steps = (np.arange(n) + 0.5) * tile - 0.5 * size
        offsets = np.stack(np.meshgrid(steps, steps, steps, indexing="ij"), -1).reshape(-1, 3)
        parts.append(((centres[same][:, None, :] + offsets[None]).reshape(-1, 3),
                      np.full(np.count_nonzero(same) * len(offsets), tile), np.repeat(log_odds[same], len(offsets))))
    return tuple(np.concatenate(p) for p in zip(*parts))


def tile_keys(centres: np.ndarray, tile: float) -> np.ndarray:
    """One int64 per point naming the tile that holds it."""
    return _tile_keys(np.ascontiguousarray(centres, np.float64).reshape(-1, 3), float(tile))


@njit(cache=True, nogil=True)
def _tile_keys(centres, tile):
    """tile_keys in one pass: numpy's floor, shift and or over N x 3 temporaries took 46-172 ms for the
    2.3 M leaves of a 55 s map, and the publisher pays it at every map_voxels_updates."""
    half = np.int64(1) << (_KEY_BITS - 1)
    keys = np.empty(centres.shape[0], np.int64)
    for i in range(centres.shape[0]):
        kx = np.int64(np.floor(centres[i, 0] / tile)) + half
        ky = np.int64(np.floor(centres[i, 1] / tile)) + half
        kz = np.int64(np.floor(centres[i, 2] / tile)) + half
        keys[i] = (kx << (2 * _KEY_BITS)) | (ky << _KEY_BITS) | kz
    return keys


def _key_centres(keys: np.ndarray, tile: float) -> np.ndarray:
    mask = (1 << _KEY_BITS) - 1
    k = np.stack([keys >> (2 * _KEY_BITS), (keys >> _KEY_BITS) & mask, keys & mask], axis=1) - (1 << (_KEY_BITS - 1))
    return (k + 0.5) * tile


def _leaf_hashes(centres, sizes, log_odds) -> np.ndarray:
    """A 64-bit hash per leaf of its float32 centre, size and value (what the cloud carries)."""
    words = np.empty((len(sizes), 5), np.float32)
    words[:, :3], words[:, 3], words[:, 4] = centres, sizes, log_odds
    return _hash_rows(words.view(np.uint32))


@njit(cache=True, nogil=True)
def _hash_rows(words):
    """FNV-1a over each row's words with a final xor-shift per word, in one pass (numpy's five
    vectorised passes took 146-303 ms on a 55 s map)."""
    hashes = np.empty(words.shape[0], np.uint64)
    for i in range(words.shape[0]):
        h = np.uint64(0xCBF29CE484222325)
        for j in range(words.shape[1]):
            h = (h ^ np.uint64(words[i, j])) * np.uint64(0x100000001B3)
            h ^= h >> np.uint64(29)
        hashes[i] = h
    return hashes


class MapVoxelsDiff:
    """The publisher's side of map_voxels_updates: a digest per tile of what it last published."""

    def __init__(self, tile: float):
        if not tile > 0:
            raise ValueError(f"tile edge must be positive, got {tile}")
        self.tile = float(tile)
        self.keys = np.empty(0, np.int64)
        self.digests = np.empty(0, np.uint64)

    def changes(self, centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, everything: bool = False):
        """(centres, sizes, log-odds) of every tile whose content differs from the last call (all of
        them with `everything`), plus one unknown leaf per tile that has emptied; remembers this map."""
        c, s, v = split_to_tiles(np.asarray(centres, np.float64).reshape(-1, 3), np.asarray(sizes, np.float64),
                                 np.asarray(log_odds, np.float32), self.tile)
        keys = tile_keys(c, self.tile)
        order = np.argsort(keys, kind="stable")
        keys = keys[order]
        starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]]) if len(keys) else np.empty(0, np.int64)
        tiles = keys[starts]
        digests = np.add.reduceat(_leaf_hashes(c, s, v)[order], starts) if len(keys) else self.digests[:0]
        at = np.clip(np.searchsorted(self.keys, tiles), 0, max(len(self.keys) - 1, 0))
        same = np.zeros(len(tiles), bool) if everything or not len(self.keys) else (
            (self.keys[at] == tiles) & (self.digests[at] == digests))
        changed = np.repeat(~same, np.diff(np.r_[starts, len(keys)]))
        emptied = np.setdiff1d(self.keys, tiles, assume_unique=True)
        self.keys, self.digests = tiles, digests
        picked = order[changed]
        return (np.concatenate([c[picked], _key_centres(emptied, self.tile)]),
                np.concatenate([s[picked], np.full(len(emptied), self.tile)]),
                np.concatenate([v[picked], np.zeros(len(emptied), np.float32)]))


class MapVoxelsAssembler:
    """A subscriber's copy of the map: the latched map_voxels, then every newer map_voxels_updates
    (updates that arrive first wait for the full map; those no newer than it are already in it)."""

    def __init__(self):
        self.stamp_ns: int | None = None
        self._leaves = (np.empty((0, 3)), np.empty(0), np.empty(0, np.float32))
        self._pending: list[tuple[int, tuple]] = []
        self.tile: float | None = None

    def full(self, centres, sizes, log_odds, stamp_ns: int):
        self._leaves, self.stamp_ns, self.tile = (centres, sizes, log_odds), int(stamp_ns), None
        pending, self._pending = self._pending, []
        for stamp, update in sorted(pending, key=lambda p: p[0]):
            self.update(*update, stamp)

    def update(self, centres, sizes, log_odds, tile: float, stamp_ns: int):
        if self.stamp_ns is None:
            self._pending.append((int(stamp_ns), (centres, sizes, log_odds, tile)))
            return
        if stamp_ns <= self.stamp_ns:
            return
        if len(sizes):
            if self.tile != tile:
                self._leaves, self.tile = split_to_tiles(*self._leaves, tile), tile
            c, s, v = self._leaves
            replaced = np.isin(tile_keys(c, tile), tile_keys(centres, tile))
            known = log_odds != 0
            self._leaves = (np.concatenate([c[~replaced], centres[known]]),
                            np.concatenate([s[~replaced], sizes[known]]), np.concatenate([v[~replaced], log_odds[known]]))
        self.stamp_ns = int(stamp_ns)

    def leaves(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._leaves
