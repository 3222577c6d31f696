"""OccupancyMap: a multi-resolution probabilistic occupancy octree (supereight2 MultiresOFusion).

Tao et al. (IROS 2022) feed it raw lidar with the linear sigma model and completed depth with the
network's per-pixel sigma, rejecting pixels whose sigma is implausibly large. The world is tiled
by root cubes of 2^ROOT_SCALE voxels allocated on demand, so the map grows without bounds.
"""

from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..sensors.camera import PinholeCamera
from ..sensors.lidar import SphericalLidar, range_image_from_organised, range_image_from_points
from ..sensors.se3 import check_rigid, invert
from . import io, kernels, mesh
from .config import MapConfig
from .sensor_model import PixelModel, pixel_model

_ARRAYS = ("node_child", "node_mean", "node_weight", "block_offset", "block_scale", "cell_mean", "cell_weight")
_DTYPES = (np.int32, np.float32, np.uint8, np.int64, np.int8, np.int16, np.uint8)
_ROOT_VOXELS = 1 << kernels.ROOT_SCALE
_KEY_OFFSET = 1 << 20  # root coordinates within +-2^20 roots (about 70,000 km) fit 21 bits each
# The virtual sensor of integrate_free_ball: every direction, 2-degree pixels.
_BALL_SENSOR = SphericalLidar("body_ball", tuple(np.linspace(89.0, -89.0, 90)), 180, min_range=0.0, max_range=1e3)


@dataclass(frozen=True)
class IntegrationStats:
    """Where one frame's integration went: the three kernel phases (wall seconds) and their work."""

    carve_s: float  # the tree against the image pyramid: free whole nodes, split, list near-surface blocks
    update_s: float  # the sensor model at the cells of the listed blocks, on config.threads threads
    release_s: float  # blocks that no longer need their cells folded back into leaves
    blocks: int  # blocks listed
    cells_tested: int  # their cells, each projected into the image
    cells_updated: int  # of those, the cells a ray updated


def _encode_roots(keys: np.ndarray) -> np.ndarray:
    k = keys.astype(np.int64) + _KEY_OFFSET
    return (k[:, 0] << 42) | (k[:, 1] << 21) | k[:, 2]


def _decode_roots(codes: np.ndarray) -> np.ndarray:
    mask = (1 << 21) - 1
    return np.stack([(codes >> 42) & mask, (codes >> 21) & mask, codes & mask], axis=1) - _KEY_OFFSET


def _points(points: np.ndarray) -> np.ndarray:
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"points must be N x 3, got shape {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise ValueError("points contain NaN or inf")
    return pts


def finest_voxels(centres: np.ndarray, sizes: np.ndarray, resolution: float, chunk: int = 4_000_000):
    """Yield chunks (about `chunk` rows) of the finest-voxel centres that tile the given leaves, so
    multi-resolution leaves can be compared voxel by voxel with exact volumes."""
    for size in np.unique(sizes):
        n = int(round(size / resolution))
        offsets = (np.stack(np.meshgrid(*[np.arange(n)] * 3, indexing="ij"), -1).reshape(-1, 3) + 0.5) * resolution
        corners = centres[sizes == size] - 0.5 * size
        per_chunk = max(1, chunk // len(offsets))
        for start in range(0, len(corners), per_chunk):
            yield (corners[start:start + per_chunk, None, :] + offsets[None]).reshape(-1, 3)


class OccupancyMap:
    """Multi-resolution log-odds occupancy octree: 8^3 voxel blocks under coarse free-space nodes.

    `OccupancyMap(resolution=0.065, max_range=50.0)` or `OccupancyMap(MapConfig(...))`. Frames are
    integrated one at a time (not thread-safe: serialise calls); queries are vectorised.
    """

    def __init__(self, config: MapConfig | None = None, **overrides):
        config = MapConfig() if config is None else config
        self.config = replace(config, **overrides) if overrides else config
        self._executor = None
        self.last_integration: IntegrationStats | None = None  # of the last frame that cast a ray
        self.meta: dict = {}  # what the file it was loaded from kept with it (see save)
        self.reset()

    # ----------------------------------------------------------------- state
    def reset(self):
        """Forget everything: the whole world is unknown again."""
        self._arrays = [np.empty(0, dtype) for dtype in _DTYPES]
        self._counts = np.array([0, 0, 0, 0, 0, 0, -1], np.int64)  # see kernels: used, garbage, free nodes
        self._root_codes = np.empty(0, np.int64)
        self._root_nodes = np.empty(0, np.int64)
        self._bounds = None  # subtree_bounds() of this state, until the map changes
        self._leaf_counts = {}  # merge_free -> leaves the last walk found, shared with copies (see _walk_leaves)

    @classmethod
    def warm_up(cls, config: MapConfig) -> np.ndarray:
        """A throwaway map of `config` on which every kernel a mapper runs has run once: a lidar scan, the
        body's ball, a depth image with and without sigma, the leaf walks of a publication and a save,
        and a compaction. Numba compiles a kernel at its first call, or loads it from its cache, and
        compiling holds the interpreter lock: with an empty cache (a fresh install, a changed kernel) the
        first scan took 37 s, the first publication's walk 7 s and the first compaction 1 s on two
        cores, and a mapper's fusion stopped behind each, mid-run. One thread, so it leaves no thread
        pool behind. Returns the map's merged leaf records (leaf_records), for kernels of the caller's own."""
        occ = cls(replace(config, threads=1))
        T = np.eye(4)
        occ.integrate_scan(np.full((_BALL_SENSOR.rings, _BALL_SENSOR.columns), 3.0, np.float32), _BALL_SENSOR, T)
        occ.integrate_free_ball(T[:3, 3], 1.0)
        camera = PinholeCamera.from_intrinsics(64, 48, 40.0, 40.0, 31.5, 23.5)
        T_world_cam = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
        depth = np.full(camera.shape, 2.0, np.float32)
        occ.integrate_depth(depth, np.full(camera.shape, 0.05, np.float32), camera, T_world_cam)
        occ.integrate_depth(depth, None, camera, T_world_cam)
        rows = occ.leaf_records(merge_free=True)
        occ.leaves()
        occ._compact()
        return rows

    def copy(self) -> "OccupancyMap":
        """An independent copy, cheap next to a walk of the leaves: readers (publishing, saving) take
        one under the integration lock and work on it while integration goes on."""
        other = OccupancyMap(self.config)
        other._arrays = [a.copy() for a in self._arrays]
        other._counts = self._counts.copy()
        other._root_codes = self._root_codes.copy()
        other._root_nodes = self._root_nodes.copy()
        other._bounds = self._bounds
        other._leaf_counts = self._leaf_counts
        return other

    def memory_bytes(self) -> int:
        """Bytes the live map occupies (nodes, blocks, cells and the root table)."""
        live = self._counts[:3] - self._counts[3:6]
        per_item = [sum(a.itemsize for a in self._arrays[0:3]), sum(a.itemsize for a in self._arrays[3:5]),
                    sum(a.itemsize for a in self._arrays[5:7])]
        return int(np.dot(live, per_item) + 16 * len(self._root_codes))

    @property
    def num_blocks(self) -> int:
        return int(self._counts[1] - self._counts[4])

    # ------------------------------------------------------------ integration
    def integrate_depth(self, depth: np.ndarray, sigma: np.ndarray | None, camera: PinholeCamera,
                        T_world_cam: np.ndarray):
        """Fuse one dense depth image (z-depth, metres) from a rectified pinhole camera.

        `sigma=None` means raw depth with the linear sigma model; otherwise `sigma` is the
        completed depth's predicted per-pixel sigma (same shape) and implausible pixels are
        rejected. Non-finite, non-positive and out-of-range depths cast no ray.
        """
        T = check_rigid(T_world_cam, "T_world_cam")
        depth = np.asarray(depth)
        if depth.shape != camera.shape:
            raise ValueError(f"depth has shape {depth.shape}, camera expects {camera.shape}")
        if sigma is not None and np.shape(sigma) != depth.shape:
            raise ValueError(f"sigma has shape {np.shape(sigma)}, depth has {depth.shape}")
        if camera.is_distorted:
            raise ValueError("camera has distortion; integrate depth in the rectified image (D = 0)")
        pm = pixel_model(depth, sigma, self.config, 0.0, self.config.max_range)
        fx, fy, cx, cy = camera.P[0, 0], camera.P[1, 1], camera.P[0, 2], camera.P[1, 2]
        sp = np.array([camera.width, camera.height, 1.0 / min(fx, fy), fx, fy, cx, cy])
        corner_x = (max(cx, camera.width - 1 - cx) + 0.5) / fx
        corner_y = (max(cy, camera.height - 1 - cy) + 0.5) / fy
        ray_factor = np.sqrt(1.0 + corner_x ** 2 + corner_y ** 2)
        self._integrate(kernels.PINHOLE, sp, np.zeros(1), pm, camera.height, camera.width, T, ray_factor)

    def integrate_scan(self, scan: np.ndarray, lidar: SphericalLidar, T_world_lidar: np.ndarray,
                       sigma: np.ndarray | None = None):
        """Fuse one lidar scan: a range image (rings x columns, metres, 0 = no return), an
        organised cloud (rings x columns x 3) or an N x 3 cloud, all in the lidar frame.

        Each beam covers its true angular cell (vertical_resolution x horizontal_resolution), so
        a scan with dropped rings (zeros) leaves the space between its beams unknown. `sigma`
        (range images only) works as in integrate_depth; None means the linear model.
        """
        T = check_rigid(T_world_lidar, "T_world_lidar")
        scan = np.asarray(scan)
        shape = (lidar.rings, lidar.columns)
        if scan.shape == shape:
            ranges = scan
        elif scan.shape == shape + (3,):
            ranges = range_image_from_organised(scan)
        elif scan.ndim == 2 and scan.shape[1] == 3:
            ranges = range_image_from_points(scan, lidar)
        else:
            raise ValueError(f"scan must be a {shape} range image, a {shape + (3,)} organised cloud or N x 3 "
                             f"points, got shape {scan.shape}")
        if sigma is not None and (ranges is not scan or np.shape(sigma) != shape):
            raise ValueError(f"sigma must accompany a {shape} range image with the same shape, got {np.shape(sigma)}")
        elevations = lidar.elevations
        if np.any(np.diff(elevations) >= 0):
            raise ValueError(f"lidar {lidar.name!r} rings must be ordered from the top beam down")
        self._integrate_spherical(lidar, pixel_model(ranges, sigma, self.config, lidar.min_range,
                                                     min(self.config.max_range, lidar.max_range), wrap=True), T)

    def _integrate_spherical(self, lidar: SphericalLidar, pm: PixelModel, T_world_lidar: np.ndarray):
        elevations = lidar.elevations
        half = 0.5 * lidar.vertical_resolution
        edges = np.concatenate([[elevations[0] + half[0]], 0.5 * (elevations[:-1] + elevations[1:]),
                                [elevations[-1] - half[-1]]])
        pixel_angle = max(float(lidar.vertical_resolution.max()), lidar.horizontal_resolution)
        sp = np.array([lidar.columns, lidar.rings, pixel_angle])
        self._integrate(kernels.SPHERICAL, sp, np.sin(edges), pm, lidar.rings, lidar.columns, T_world_lidar, 1.0)

    def integrate_free_ball(self, centre: np.ndarray, radius: float):
        """Fuse as free the cells wholly inside the ball of `radius` metres around `centre` (world frame):
        the space the robot's body filled, which its own lidar never sees (its blind zone). The ball is
        measured from inside by a virtual sensor looking every way at `radius` less half a voxel's
        diagonal, with no surface: its surface thickness is zero, so the inverse sensor model frees up
        to the measured range and updates nothing at or beyond it."""
        centre = np.asarray(centre, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(centre)) or not radius > 0:
            raise ValueError(f"the body's ball needs a finite centre and a positive radius, got {centre}, {radius}")
        reach = radius - 0.5 * np.sqrt(3.0) * self.config.resolution
        if reach <= 0:
            return
        sensor = _BALL_SENSOR
        pixels = sensor.rings * sensor.columns
        sigma = self.config.resolution / 3.0
        pm = PixelModel(np.full(pixels, reach, np.float32), np.full(pixels, sigma, np.float32),
                        np.zeros(pixels, np.float32), np.full(pixels, reach - 3.0 * sigma, np.float32))
        T = np.eye(4)
        T[:3, 3] = centre
        self._integrate_spherical(sensor, pm, T)

    def _integrate(self, kind: int, sp: np.ndarray, sin_edges: np.ndarray, pm: PixelModel, height: int,
                   width: int, T_world_sensor: np.ndarray, ray_factor: float):
        valid = np.isfinite(pm.measurement)
        if not valid.any():
            return
        self._bounds = None
        reach = float(np.max(pm.measurement[valid] + pm.tau[valid])) * ray_factor
        fp, bp, offsets = kernels.build_pyramid(pm.measurement, pm.tau, pm.free_end, height, width)
        roots, corners = self._roots_around(T_world_sensor[:3, 3], reach)
        T_sw = invert(T_world_sensor)
        res, l_min, cap = self.config.resolution, self.config.l_min, self.config.weight_cap
        sensor = (kind, sp, sin_edges, T_sw, res)
        first_block, first_cell = int(self._counts[1]), int(self._counts[2])
        t_carve = time.perf_counter()
        *arrays, jobs, job_node, job_corner, parents = kernels.carve(*self._arrays, self._counts, roots, corners, *sensor,
                                                            fp, bp, offsets, l_min, cap)
        self._arrays = arrays
        row_rays = valid.reshape(height, width).any(axis=1).astype(np.uint8)
        t_update = time.perf_counter()
        cumulative_cells = np.cumsum((8 >> self._arrays[4][jobs].astype(np.int64)) ** 3)
        rays = kernels.pixel_rays(pm.measurement, pm.sigma, pm.tau, pm.free_end, l_min)
        touched = np.zeros(len(jobs), np.uint8)
        updated = self._update_blocks(jobs, job_corner, cumulative_cells,
                                      sensor + (rays, l_min, cap, row_rays, touched))
        t_release = time.perf_counter()
        kernels.release_blocks(jobs, job_node, touched, *self._arrays, self._counts, first_block, first_cell, l_min)
        kernels.prune(*self._arrays[:3], self._counts, parents, l_min)
        self.last_integration = IntegrationStats(t_update - t_carve, t_release - t_update,
                                                 time.perf_counter() - t_release, len(jobs),
                                                 int(cumulative_cells[-1]) if len(jobs) else 0, updated)
        self._compact_if_wasteful()

    def _update_blocks(self, jobs: np.ndarray, job_corner: np.ndarray, cumulative_cells: np.ndarray,
                       args: tuple) -> int:
        """update_blocks on config.threads threads, split into runs of equal cell counts. Returns the
        number of cells updated."""
        block_offset, block_scale, cell_mean, cell_weight = self._arrays[3:7]
        threads = min(self.config.threads, max(1, len(jobs) // 256))
        if threads == 1:
            return kernels.update_blocks(jobs, job_corner, 0, len(jobs), block_offset, block_scale, cell_mean,
                                         cell_weight, *args)
        # Split the jobs into runs of equal work (cells per block vary 512:1 with scale).
        bounds = np.searchsorted(cumulative_cells, np.linspace(0, cumulative_cells[-1], threads + 1)[1:-1])
        bounds = np.concatenate([[0], bounds, [len(jobs)]])
        if self._executor is None:
            self._executor = ThreadPoolExecutor(max_workers=self.config.threads, thread_name_prefix="occupancy")
        futures = [self._executor.submit(kernels.update_blocks, jobs, job_corner, int(lo), int(hi), block_offset,
                                         block_scale, cell_mean, cell_weight, *args)
                   for lo, hi in zip(bounds[:-1], bounds[1:])]
        return sum(f.result() for f in futures)

    def _roots_around(self, origin: np.ndarray, reach: float) -> tuple[np.ndarray, np.ndarray]:
        """Root nodes (allocated if new) and their min-corner voxels for the cube origin +- reach."""
        root_size = _ROOT_VOXELS * self.config.resolution
        lo = np.floor((origin - reach) / root_size).astype(np.int64)
        hi = np.floor((origin + reach) / root_size).astype(np.int64)
        axes = [np.arange(a, b + 1) for a, b in zip(lo, hi)]
        keys = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        codes = _encode_roots(keys)
        new = codes[~np.isin(codes, self._root_codes)]
        if len(new):
            first = int(self._counts[0])
            for i in range(3):
                self._arrays[i] = kernels.grown(self._arrays[i], first + len(new))
            self._arrays[0][first:first + len(new)] = -1
            self._arrays[1][first:first + len(new)] = 0.0
            self._arrays[2][first:first + len(new)] = 0
            self._counts[0] += len(new)
            all_codes = np.concatenate([self._root_codes, new])
            all_nodes = np.concatenate([self._root_nodes, np.arange(first, first + len(new))])
            order = np.argsort(all_codes)
            self._root_codes, self._root_nodes = all_codes[order], all_nodes[order]
        nodes = self._root_nodes[np.searchsorted(self._root_codes, codes)]
        return nodes, keys * _ROOT_VOXELS

    def _compact_if_wasteful(self):
        garbage, used = self._counts[3:6], self._counts[:3]
        if np.any((garbage > 4096) & (garbage > used // 4)):
            self._compact()

    def _compact(self):
        self._bounds = None  # nodes are renumbered
        self._arrays = list(kernels.compact(*self._arrays, self._counts, self._root_nodes))
        self._root_nodes = np.arange(len(self._root_codes), dtype=np.int64)

    # ---------------------------------------------------------------- queries
    def _root_nodes_at(self, keys: np.ndarray) -> np.ndarray:
        """The root node (int64) of each root key (N x 3 root coordinates), -1 where none is allocated."""
        codes = _encode_roots(keys)
        idx = np.minimum(np.searchsorted(self._root_codes, codes), max(len(self._root_codes) - 1, 0))
        found = (self._root_codes[idx] == codes) if len(self._root_codes) else np.zeros(len(codes), bool)
        return np.where(found, self._root_nodes[idx] if len(self._root_nodes) else -1, -1).astype(np.int64)

    def _lookup(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pts = _points(points)
        vox = np.floor(pts / self.config.resolution).astype(np.int64)
        point_root = self._root_nodes_at(vox >> kernels.ROOT_SCALE)
        return kernels.lookup(*self._arrays, point_root, vox, self.config.l_min)

    def log_odds(self, points: np.ndarray) -> np.ndarray:
        """Fused log-odds (float32) at N x 3 world points; NaN where never observed."""
        mean, weight = self._lookup(points)
        value = (mean * weight).astype(np.float32)
        value[weight == 0] = np.nan
        return value

    def mean_log_odds(self, points: np.ndarray) -> np.ndarray:
        """Log-odds per observation (the fused value over its weight) at N x 3 world points; NaN
        where never observed. It stays on the sensor model's scale however often a voxel was
        seen, so its zero crossing between neighbours is where the surface is."""
        mean, weight = self._lookup(points)
        mean = mean.astype(np.float32)
        mean[weight == 0] = np.nan
        return mean

    def classify(self, points: np.ndarray) -> np.ndarray:
        """int8 state of N x 3 world points: free -1, unknown 0, occupied 1."""
        return np.nan_to_num(np.sign(self.log_odds(points)), nan=0.0).astype(np.int8)

    def subtree_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Per node, the least and the largest log-odds (float32) in its subtree, unknown counting as
        0: supereight's min and max occupancy, so a node answers "known free throughout" (largest < 0)
        or "known occupied throughout" (least > 0) at once. Kept with the map and refreshed, in one
        pass over the tree, at the first call after the map changed (not in every frame's integration,
        where the pass would cost each frame as much as a query asks once)."""
        if self._bounds is None:
            n = max(int(self._counts[0]), 1)
            low, high = np.zeros(n, np.float32), np.zeros(n, np.float32)
            kernels.subtree_bounds(*self._arrays, self._root_nodes, self.config.l_min, low, high)
            self._bounds = (low, high)
        return self._bounds

    def box_bounds(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Least and largest log-odds over every voxel that overlaps each axis-aligned box (M x 3 world
        corners lo < hi), unknown counting as 0: a box is known free where the largest is < 0 and holds
        something occupied where it is > 0. Nodes wholly inside a box answer from subtree_bounds."""
        lo, hi = _points(lo), _points(hi)
        if lo.shape != hi.shape or np.any(hi <= lo):
            raise ValueError(f"boxes need lo < hi on every axis, of equal shapes, got {lo.shape} and {hi.shape}")
        res = self.config.resolution
        box_lo = np.floor(lo / res).astype(np.int64)
        box_hi = np.maximum(np.ceil(hi / res).astype(np.int64), box_lo + 1)
        root_lo, root_hi = box_lo >> kernels.ROOT_SCALE, (box_hi - 1) >> kernels.ROOT_SCALE
        extent = root_hi - root_lo + 1
        per_box = np.prod(extent, axis=1)
        pair_box = np.repeat(np.arange(len(lo)), per_box)
        j = np.arange(len(pair_box)) - np.repeat(np.cumsum(per_box) - per_box, per_box)  # index within its box
        ex = extent[pair_box]
        keys = root_lo[pair_box] + np.stack([j % ex[:, 0], (j // ex[:, 0]) % ex[:, 1], j // (ex[:, 0] * ex[:, 1])], 1)
        pair_root = self._root_nodes_at(keys)
        low, high = self.subtree_bounds()
        out_low, out_high = np.full(len(lo), np.inf, np.float32), np.full(len(lo), -np.inf, np.float32)
        kernels.box_bounds(*self._arrays, low, high, self.config.l_min, pair_box, pair_root, keys * _ROOT_VOXELS,
                           box_lo, box_hi, out_low, out_high)
        return out_low, out_high

    def _walk_leaves(self, fill: bool, merge_free: bool = False, records: bool = False):
        corners = _decode_roots(self._root_codes) * _ROOT_VOXELS
        args = (*self._arrays, self._root_nodes, corners, self.config.resolution, self.config.l_min, merge_free,
                self.subtree_bounds()[1] if merge_free else np.empty(1, np.float32))
        if not fill:
            return kernels.walk_leaves(*args, np.empty((0, 3)), np.empty(0), np.empty(0, np.float32))[1:]
        # Room for the last walk's count and an eighth more: a map grows little between two walks (a
        # publisher's), so one walk fills the arrays instead of a walk to count and one to fill.
        last = self._leaf_counts.get(merge_free)
        capacity = 0 if last is None else last + last // 8 + 1024
        while True:
            if records:
                rows = np.empty((capacity, 5), np.float32)
                out = rows[:, :3], rows[:, 3], rows[:, 4]
            else:
                out = np.empty((capacity, 3)), np.empty(capacity), np.empty(capacity, np.float32)
            count = int(kernels.walk_leaves(*args, *out)[0])
            self._leaf_counts[merge_free] = count
            if count <= capacity:
                return rows[:count] if records else tuple(a[:count] for a in out)
            capacity = count

    def leaves(self, merge_free: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every observed leaf: centres (N x 3), edge lengths (N) in metres and log-odds (N, float32).

        `merge_free` reports each aligned cube whose leaves are all free as one leaf holding the least
        free of their log-odds (the summary supereight keeps for planning): every voxel keeps its
        state in a fraction of the leaves. It is what planners and the mapper's map_voxels take."""
        return self._walk_leaves(fill=True, merge_free=merge_free)

    def leaf_records(self, merge_free: bool = False) -> np.ndarray:
        """leaves() as one float32 array, a row per leaf: centre x, y, z, edge length, log-odds, the layout
        of a map_voxels point (msgs.map_voxels), written by the walk itself: publishing a map of millions
        of leaves then converts and interleaves no column (float32 centres are within 4e-6 m of the
        float64 ones for a map 100 m across)."""
        return self._walk_leaves(fill=True, merge_free=merge_free, records=True)

    def occupied_voxels(self) -> np.ndarray:
        """Centres (M x 3) of the finest-resolution voxels inside occupied leaves."""
        centres, sizes, value = self.leaves()
        occupied = value > 0
        chunks = finest_voxels(centres[occupied], sizes[occupied], self.config.resolution)
        return np.concatenate([np.empty((0, 3)), *chunks])

    def free_volume(self) -> float:
        """Cubic metres known to be free, each leaf counted at its own size."""
        return self._walk_leaves(fill=False)[0]

    def occupied_volume(self) -> float:
        """Cubic metres known to be occupied, each leaf counted at its own size."""
        return self._walk_leaves(fill=False)[1]

    # -------------------------------------------------------------------- files
    def write_mesh(self, path: str | Path):
        """Write the occupancy iso-surface (marching cubes, see mesh.py) as a PLY file; returns the trimesh."""
        path = Path(path)
        if path.suffix.lower() != ".ply":
            raise ValueError(f"mesh path must end in .ply, got {path.name}")
        surface = mesh.occupancy_mesh(self)
        surface.export(path)
        return surface

    def save(self, path: str | Path):
        """Write the map to an .npz file (versioned; atomic: a temp file replaced into place), with `.meta`
        (JSON-able), which load() gives back."""
        self._compact()
        arrays = {name: a[:n] for name, a, n in zip(_ARRAYS, self._arrays, np.repeat(self._counts[:3], [3, 2, 2]))}
        io.write_map_file(path, json.dumps(self.config.to_dict()), self._root_codes, arrays, json.dumps(self.meta))

    @classmethod
    def load(cls, path: str | Path) -> "OccupancyMap":
        """Read a map written by save(), its meta in `.meta`; raises ValueError naming what is wrong with a bad file."""
        config_json, root_codes, arrays, meta_json = io.read_map_file(path, dict(zip(_ARRAYS, _DTYPES)))
        try:
            config = MapConfig.from_dict(json.loads(config_json))
            meta = json.loads(meta_json)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{path}: bad map config or meta: {exc}") from exc
        if np.any(np.diff(root_codes) <= 0):
            raise ValueError(f"{path}: root codes must be strictly increasing")
        occ_map = cls(config)
        occ_map.meta = meta if isinstance(meta, dict) else {}
        occ_map._arrays = [arrays[name] for name in _ARRAYS]
        occ_map._root_codes = root_codes
        occ_map._root_nodes = np.arange(len(root_codes), dtype=np.int64)
        occ_map._counts[:3] = [len(arrays["node_child"]), len(arrays["block_offset"]), len(arrays["cell_mean"])]
        problem = kernels.check_structure(*occ_map._arrays, len(root_codes), config.weight_cap)
        if problem:
            raise ValueError(f"{path}: corrupt octree ({kernels.STRUCTURE_PROBLEMS[problem]})")
        return occ_map
