"""Occupancy octree against hand-computed sensor-model values and a brute-force dense voxel grid.

Scenes are closed-form: a box-shaped room with a box inside, ray cast analytically, so depth and
range images are exact and the reference needs no renderer.
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from depth_completion_ros.mapping import MapConfig, OccupancyMap, inverse_sensor_model, pixel_model
from depth_completion_ros.mapping.kernels import CELL_STEPS, ROOT_SCALE, decode_mean, encode_mean
from depth_completion_ros.mapping.mesh import occupancy_mesh
from depth_completion_ros.mapping.octree import _encode_roots as encode_roots
from depth_completion_ros.sensors import OS1_64, PinholeCamera, beam_mask, invert, make_pose, transform_points

RES = 0.065
L_MIN = -5.015
ROOM = (np.array([-4.0, -5.0, 0.0]), np.array([8.0, 5.0, 3.0]))
OBSTACLE = (np.array([3.0, -1.0, 0.0]), np.array([4.0, 0.5, 1.2]))
CAMERA = PinholeCamera.from_intrinsics(160, 120, 100.0, 100.0, 79.5, 59.5)
# Optical frame (z forward, x right, y down) looking along world +x.
R_WORLD_OPTICAL = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


def box_hits(origin, dirs, lo, hi, inside):
    """Ray parameter of the first hit with an axis-aligned box (leaving it if `inside`), inf on a miss."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (lo - origin) / dirs
        t2 = (hi - origin) / dirs
    near = np.nanmax(np.minimum(t1, t2), axis=1)
    far = np.nanmin(np.maximum(t1, t2), axis=1)
    if inside:
        return far
    return np.where((far >= near) & (near > 0), near, np.inf)


def scene_hits(origin, dirs):
    return np.minimum(box_hits(origin, dirs, *ROOM, inside=True), box_hits(origin, dirs, *OBSTACLE, inside=False))


def render_depth(T_world_cam):
    """Exact z-depth: pixel rays have z = 1, so the ray parameter is the depth."""
    rays = CAMERA.pixel_rays().reshape(-1, 3) @ T_world_cam[:3, :3].T
    return scene_hits(T_world_cam[:3, 3], rays).reshape(CAMERA.shape).astype(np.float32)


def render_ranges(T_world_lidar, lidar=OS1_64, hits=scene_hits):
    dirs = lidar.ray_directions().reshape(-1, 3) @ T_world_lidar[:3, :3].T
    return hits(T_world_lidar[:3, 3], dirs).reshape(lidar.rings, lidar.columns).astype(np.float32)


def camera_pose(yaw_deg, position):
    return make_pose(Rotation.from_euler("z", yaw_deg, degrees=True).as_matrix() @ R_WORLD_OPTICAL, position)


CAMERA_POSES = [camera_pose(0, [-1.0, 0.3, 1.4]), camera_pose(25, [-2.0, -2.0, 1.0]), camera_pose(-40, [0.5, 2.5, 2.0])]
LIDAR_POSES = [make_pose(Rotation.from_euler("xyz", [3, -2, 30], degrees=True), [0.2, 0.1, 1.5]),
               make_pose(np.eye(3), [-2.5, 3.0, 1.0])]


# ------------------------------------------------------------------------ brute-force reference
def model(delta, sigma, tau):
    """The inverse sensor model written out again with numpy (NaN: no update)."""
    ramp = L_MIN - L_MIN / (3 * sigma) * (delta + 3 * sigma)
    return np.select([delta < -3 * sigma, delta < tau / 2, delta < tau], [L_MIN, ramp, -L_MIN * tau / (6 * sigma)],
                     np.nan)


def sigma_tau(d, cfg):
    return np.clip(cfg.k_sigma * d, cfg.sigma_min, cfg.sigma_max), np.clip(cfg.k_tau * d, cfg.tau_min, cfg.tau_max)


def edge_ranges(image, valid, wrap):
    """Each pixel's nearest range at its four cell edges, by shifting whole images: toward the
    nearest valid pixel within 4 along its row or column, inverse range moves halfway to the
    neighbour's divided by the gap; the pixel's own range where none is nearer."""
    inverse = np.where(valid, 1.0 / np.where(valid, image, 1.0), np.nan)
    nearest = inverse.copy()
    for axis in (0, 1):
        for sign in (1, -1):
            found = np.zeros(image.shape, bool)
            for gap in range(1, 5):
                shifted = np.full(image.shape, np.nan)
                if axis == 1 and wrap:
                    shifted = np.roll(inverse, -sign * gap, axis=1)
                elif axis == 0:
                    if sign > 0:
                        shifted[:-gap] = inverse[gap:]
                    else:
                        shifted[gap:] = inverse[:-gap]
                else:
                    if sign > 0:
                        shifted[:, :-gap] = inverse[:, gap:]
                    else:
                        shifted[:, gap:] = inverse[:, :-gap]
                take = ~found & np.isfinite(shifted)
                nearest = np.where(take, np.fmax(nearest, inverse + (shifted - inverse) / (2 * gap)), nearest)
                found |= take
    return 1.0 / nearest


class DenseGrid:
    """Every voxel of a box, fused exactly as the paper says, one voxel centre at a time."""

    def __init__(self, lo, hi, cfg):
        self.lo = np.floor(lo / RES).astype(int)
        shape = np.floor(hi / RES).astype(int) - self.lo
        idx = np.stack(np.meshgrid(*[np.arange(n) for n in shape], indexing="ij"), -1).reshape(-1, 3)
        self.centres = (idx + self.lo + 0.5) * RES
        self.mean = np.zeros(len(idx))
        self.weight = np.zeros(len(idx))
        self.cfg = cfg

    def fuse(self, measured, measurement, ok, edge):
        """measured: each voxel's pixel's range; measurement: the voxel's own; edge: the pixel's
        nearest edge range (free only nearer than it less 3 sigma)."""
        sigma, tau = sigma_tau(measured, self.cfg)
        delta = measurement - measured
        value = model(delta, sigma, tau)
        value = np.where((delta <= -3 * sigma) & (measurement >= edge - 3 * sigma), np.nan, value)
        upd = ok & np.isfinite(value)
        w = self.weight[upd]
        self.mean[upd] = (self.mean[upd] * w + value[upd]) / (w + 1)
        self.weight[upd] = np.minimum(w + 1, self.cfg.weight_cap)

    def add_depth(self, depth, T_world_cam):
        p = transform_points(invert(T_world_cam), self.centres)
        z = p[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u = np.floor(CAMERA.K[0, 0] * p[:, 0] / z + CAMERA.K[0, 2] + 0.5)
            v = np.floor(CAMERA.K[1, 1] * p[:, 1] / z + CAMERA.K[1, 2] + 0.5)
        ok = (z > 0) & (u >= 0) & (u < CAMERA.width) & (v >= 0) & (v < CAMERA.height)
        pixel = np.where(ok, v, 0).astype(int), np.where(ok, u, 0).astype(int)
        measured = np.where(ok, depth[pixel], np.nan)
        with np.errstate(invalid="ignore"):
            edge = edge_ranges(depth, np.isfinite(depth) & (depth > 0) & (depth <= self.cfg.max_range), wrap=False)
        self.fuse(measured, z, ok & (measured <= self.cfg.max_range), np.where(ok, edge[pixel], np.nan))

    def add_scan(self, ranges, T_world_lidar, lidar=OS1_64):
        p = transform_points(invert(T_world_lidar), self.centres)
        rng = np.linalg.norm(p, axis=1)
        el = np.arcsin(p[:, 2] / rng)
        e = lidar.elevations
        h = lidar.vertical_resolution / 2
        edges = np.concatenate([[e[0] + h[0]], (e[:-1] + e[1:]) / 2, [e[-1] - h[-1]]])
        ring = np.searchsorted(-edges, -el) - 1  # edges descend; ring i spans edges[i+1] .. edges[i]
        col = np.floor((np.pi - np.arctan2(p[:, 1], p[:, 0])) / (2 * np.pi) * lidar.columns).astype(int) % lidar.columns
        ok = (ring >= 0) & (ring < lidar.rings)
        pixel = np.clip(ring, 0, lidar.rings - 1), col
        measured = np.where(ok, ranges[pixel], np.nan)
        with np.errstate(invalid="ignore"):
            valid = np.isfinite(ranges) & (ranges >= lidar.min_range) & (ranges <= self.cfg.max_range)
            edge = edge_ranges(ranges, valid, wrap=True)
        self.fuse(measured, rng, ok & (measured >= lidar.min_range) & (measured <= self.cfg.max_range),
                  np.where(ok, edge[pixel], np.nan))

    @property
    def state(self):
        return np.where(self.weight > 0, np.sign(self.mean), 0).astype(np.int8)


# ---------------------------------------------------------------------------------------- tests
@pytest.mark.parametrize("lidar", ["os1-64", "hdl-64e"])
@pytest.mark.parametrize("keep_every", [1, 4])
def test_a_blocks_listed_cells_are_those_whose_centre_lies_in_a_row_with_rays(lidar, keep_every):
    """The cells update_blocks lists for a block, with their row, column and range, against a
    float64 search of every cell centre (DenseGrid's): the same cells and pixels but for centres
    within float32 rounding of a row edge or the polynomial atan's error of a column edge. Blocks
    of every scale at random places and a tilted lidar (HDL-64E's rows are of two widths)."""
    from depth_completion_ros.mapping import kernels
    from depth_completion_ros.sensors import LIDARS

    sensor = LIDARS[lidar]
    el = sensor.elevations
    half = 0.5 * sensor.vertical_resolution
    edges = np.concatenate([[el[0] + half[0]], 0.5 * (el[:-1] + el[1:]), [el[-1] - half[-1]]])
    row_rays = beam_mask(np.arange(sensor.rings), keep_every).astype(np.uint8)
    sp = np.array([sensor.columns, sensor.rings, 0.0, edges[0], edges[-1]])
    R = Rotation.from_euler("xyz", [4, -3, 50], degrees=True).as_matrix()
    rot = tuple(R.reshape(-1))
    offsets = kernels._cell_offsets(rot, RES)
    bands = kernels._ray_bands(row_rays, np.sin(edges))
    picked = np.empty_like(bands)
    scratch = np.empty((4, 512), np.float32)
    cells, pixels, ranges = np.empty(512, np.int64), np.empty(512, np.int64), np.empty(512)
    rng = np.random.default_rng(1)
    listed = expected = same = 0
    for _ in range(400):
        s = int(rng.integers(0, 4))
        origin = rng.uniform(-1, 1, 3) * rng.choice([1.0, 8.0, 30.0])
        origin[2] *= 0.2
        n = kernels._bands_in_view(bands, picked, s, tuple(origin), rot, (1 << s) * RES)
        count = kernels._spherical_cells(offsets, s, tuple(origin), sp, picked, n, scratch, cells, pixels, ranges) \
            if n else 0
        idx = np.arange((8 >> s) ** 3)
        ijk = np.stack([idx % (8 >> s), (idx // (8 >> s)) % (8 >> s), idx // (8 >> s) ** 2], 1)
        p = origin + (1 << s) * RES * ijk @ R.T
        r = np.linalg.norm(p, axis=1)
        row = np.searchsorted(-edges, -np.arcsin(p[:, 2] / r)) - 1
        col = np.floor((np.pi - np.arctan2(p[:, 1], p[:, 0])) / (2 * np.pi) * sensor.columns).astype(int) % sensor.columns
        inside = (row >= 0) & (row < sensor.rings)
        truth = set(idx[inside & (row_rays[np.clip(row, 0, sensor.rings - 1)] != 0)])
        got = dict(zip(cells[:count], pixels[:count]))
        listed += len(got)
        expected += len(truth)
        same += sum(got.get(c) == row[c] * sensor.columns + col[c] for c in truth)
        assert np.allclose(ranges[:count], r[cells[:count]], rtol=1e-6)
    assert expected > 5_000, expected
    assert abs(listed - expected) <= 1e-4 * expected
    assert same >= 0.99 * expected, (same, expected)


def test_sensor_model_breakpoints():
    sigma, tau = 0.2, 0.39
    peak = -L_MIN * tau / (6 * sigma)
    assert inverse_sensor_model(-0.61, sigma, tau, L_MIN) == pytest.approx(L_MIN)
    assert inverse_sensor_model(-0.6, sigma, tau, L_MIN) == pytest.approx(L_MIN)
    assert inverse_sensor_model(-0.3, sigma, tau, L_MIN) == pytest.approx(L_MIN / 2)
    assert inverse_sensor_model(0.0, sigma, tau, L_MIN) == pytest.approx(0.0, abs=1e-12)
    assert inverse_sensor_model(tau / 2 - 1e-9, sigma, tau, L_MIN) == pytest.approx(peak, rel=1e-6)
    assert inverse_sensor_model(tau / 2, sigma, tau, L_MIN) == pytest.approx(peak)
    assert inverse_sensor_model(tau - 1e-9, sigma, tau, L_MIN) == pytest.approx(peak)
    assert np.isnan(inverse_sensor_model(tau, sigma, tau, L_MIN))


def test_cell_fixed_point_is_exact_at_l_min_keeps_signs_and_saturates():
    step = -L_MIN / CELL_STEPS
    assert decode_mean(encode_mean(L_MIN, L_MIN), L_MIN) == np.float32(L_MIN)  # every free sample
    values = np.array([-3.3, -1e-9, 1e-9, 0.6 * step, 2.2, 7.9])
    decoded = np.array([decode_mean(encode_mean(v, L_MIN), L_MIN) for v in values])
    assert np.all(np.sign(decoded) == np.sign(values))
    big = values[np.abs(values) > step]
    assert np.all(np.abs(decoded[np.abs(values) > step] - big) <= step / 2 + 1e-6)
    assert encode_mean(0.0, L_MIN) == 0
    assert decode_mean(encode_mean(1e6, L_MIN), L_MIN) == pytest.approx(32767 * step)
    assert decode_mean(encode_mean(-1e6, L_MIN), L_MIN) == pytest.approx(-32767 * step)


def test_one_ray_free_then_occupied_band_then_unknown():
    ring, col, measured = 31, 512, 10.0
    direction = OS1_64.ray_directions()[ring, col]
    R = Rotation.align_vectors([[1.0, 0.0, 0.0]], [direction])[0]  # the beam points along world +x
    origin = np.array([10.0, 20.0, 1.0]) * RES + RES / 2  # a voxel centre: voxel centres lie on the ray
    ranges = np.zeros((OS1_64.rings, OS1_64.columns), np.float32)
    ranges[ring, col] = measured
    occ_map = OccupancyMap()
    occ_map.integrate_scan(ranges, OS1_64, make_pose(R, origin))

    t = np.arange(1, 200) * RES
    got = occ_map.log_odds(origin + t[:, None] * [1.0, 0.0, 0.0])
    cfg = occ_map.config
    sigma, tau = sigma_tau(measured, cfg)
    expected = model(t - measured, sigma, tau)
    half_step = -L_MIN / (2 * CELL_STEPS)  # cells store the mean in fixed point
    np.testing.assert_allclose(got, expected, rtol=1e-6, atol=half_step + 1e-6)  # NaN (unknown) in the same places
    assert np.all(np.sign(got[np.isfinite(got)]) == np.sign(expected[np.isfinite(got)]))
    assert np.all(got[t < measured - 3 * sigma] == np.float32(L_MIN))
    band = (t >= measured) & (t < measured + tau)
    assert band.sum() >= 5 and np.all(got[band] > 0)
    assert np.all(np.isnan(got[t >= measured + tau]))
    beside = origin + np.array([[5.0, 1.0, 0.0], [5.0, 0.0, -1.0], [-5.0, 0.0, 0.0]])
    assert np.all(occ_map.classify(beside) == 0)


def test_a_cells_edge_range_is_interpolated_in_inverse_range_toward_the_nearest_return():
    """Hand-computed: halfway to a neighbour one pixel away, an eighth of the way to one four rows
    away (a 16-beam scan's next kept ring), across the seam of a lidar's columns only when they
    wrap; a farther neighbour or none leaves the pixel's own range. The edge range is the free end
    plus 3 sigma."""
    nan = np.nan
    config = MapConfig()

    def edge_range(image, height, width, wrap):
        pm = pixel_model(np.asarray(image, np.float32).reshape(height, width), None, config, 0.0, 50.0, wrap)
        return pm.free_end + 3 * pm.sigma

    row = np.array([10.0, 5.0, nan])
    np.testing.assert_allclose(edge_range(row, 1, 3, False)[:2], [1 / 0.15, 5.0], rtol=1e-6)
    assert np.isnan(edge_range(row, 1, 3, False)[2])
    column = np.array([20.0, nan, nan, nan, 10.0])
    np.testing.assert_allclose(edge_range(column, 5, 1, False)[[0, 4]], [1 / (0.05 + 0.05 / 8), 10.0], rtol=1e-6)
    seam = np.array([10.0, nan, nan, 5.0])
    assert edge_range(seam, 1, 4, True)[0] == pytest.approx(1 / 0.15, rel=1e-6)
    assert edge_range(seam, 1, 4, False)[0] == pytest.approx(1 / (0.1 + 0.1 / 6), rel=1e-6)


def test_pixel_model_matches_its_rules_pixel_by_pixel():
    """Against the rules in numpy on random images with every kind of bad pixel (NaN, inf, negative,
    beyond range, a sigma that is NaN, inf, zero or beyond rho sigma(d)): which pixels cast a ray,
    their sigma and thickness, and their free end from a per-pixel search of the four neighbours."""
    rng = np.random.default_rng(7)
    config = MapConfig(rejection_ratio=1.5)
    height, width = 9, 13
    for wrap, min_range in ((False, 0.0), (True, 0.6)):
        depth = rng.uniform(0.1, 60.0, (height, width)).astype(np.float32)
        depth.flat[rng.choice(depth.size, 40, replace=False)] = [np.nan, np.inf, -1.0, 0.0] * 10
        sigma = rng.uniform(0.0, 0.5, depth.shape).astype(np.float32)
        sigma.flat[rng.choice(sigma.size, 12, replace=False)] = [np.nan, np.inf, 0.0] * 4
        for predicted in (None, sigma):
            pm = pixel_model(depth, predicted, config, min_range, 50.0, wrap)
            d = depth.reshape(-1).astype(np.float64)
            linear = np.clip(config.k_sigma * d, config.sigma_min, config.sigma_max)
            with np.errstate(invalid="ignore"):
                valid = np.isfinite(d) & (d > 0) & (d >= min_range) & (d <= 50.0)
                s = linear if predicted is None else predicted.reshape(-1).astype(np.float64)
                valid &= np.isfinite(s) & (s > 0) & (s <= config.rejection_ratio * linear)
            assert np.array_equal(np.isfinite(pm.measurement), valid)
            np.testing.assert_allclose(pm.measurement[valid], d[valid], rtol=1e-7)
            np.testing.assert_allclose(pm.sigma[valid], s[valid], rtol=1e-6)
            np.testing.assert_allclose(pm.tau[valid], np.clip(config.k_tau * d[valid], config.tau_min, config.tau_max),
                                       rtol=1e-6)
            assert np.all(np.isnan(pm.sigma[~valid]) & np.isnan(pm.tau[~valid]) & np.isnan(pm.free_end[~valid]))
            grid = np.where(valid, d, np.nan).reshape(height, width)
            for r, c in zip(*np.nonzero(valid.reshape(height, width))):
                nearest = 1 / grid[r, c]
                for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                    for g in range(1, 5):
                        rr, cc = r + dr * g, c + dc * g
                        cc = cc % width if wrap else cc
                        if not (0 <= rr < height and 0 <= cc < width):
                            break
                        if np.isfinite(grid[rr, cc]):
                            nearest = max(nearest, 1 / grid[r, c] + (1 / grid[rr, cc] - 1 / grid[r, c]) / (2 * g))
                            break
                i = r * width + c
                assert pm.free_end[i] == pytest.approx(1 / nearest - 3 * s[i], rel=1e-5, abs=1e-5)


def test_grazing_rings_free_nothing_below_the_floor_they_hit():
    """A 16-beam scan of a flat floor from 1.5 m: each kept ring's cell reaches a fifth of a degree
    below its ray, where the floor is nearer than the ray's return (at 30 m, 3 m nearer). Every cell
    the scan frees outright (l_min) lies above the floor, though the cells reach to 45 m; the
    ramp through the surface (within 3 sigma of the return) is the sensor's own uncertainty."""
    T = make_pose(np.eye(3), [0.0, 0.0, 1.5 + RES / 2])

    def floor(origin, dirs):
        with np.errstate(divide="ignore"):
            t = np.where(dirs[:, 2] < 0, -origin[2] / dirs[:, 2], np.inf)
        return np.where(t <= 45.0, t, np.inf)

    ranges = render_ranges(T, hits=floor)
    ranges[~beam_mask(np.arange(OS1_64.rings), 4)] = 0.0
    occ_map = OccupancyMap()
    occ_map.integrate_scan(np.nan_to_num(ranges, posinf=0.0), OS1_64, T)
    centres, sizes, log_odds = occ_map.leaves()
    freed = log_odds <= np.float32(L_MIN)
    assert np.max(np.linalg.norm(centres[freed][:, :2], axis=1)) > 25.0
    assert np.all(centres[freed][:, 2] - sizes[freed] / 2 >= -1e-6)


@pytest.fixture(scope="module")
def room_maps():
    cfg = MapConfig()
    grid = DenseGrid(ROOM[0] - 0.6, ROOM[1] + 0.6, cfg)
    occ_map = OccupancyMap(cfg)
    for T in CAMERA_POSES:
        depth = render_depth(T)
        occ_map.integrate_depth(depth, None, CAMERA, T)
        grid.add_depth(depth, T)
    for T in LIDAR_POSES:
        ranges = render_ranges(T)
        occ_map.integrate_scan(ranges, OS1_64, T)
        grid.add_scan(ranges, T)
    return occ_map, grid


def test_octree_matches_dense_reference(room_maps):
    occ_map, grid = room_maps
    observed = grid.weight > 0
    assert observed.mean() > 0.5
    state = occ_map.classify(grid.centres)
    observed |= state != 0
    agree = np.mean(state[observed] == grid.state[observed])
    assert agree >= 0.99, agree
    assert np.sum(grid.state == 1) > 10_000  # walls, floor, ceiling and the box are there
    value = occ_map.log_odds(grid.centres)
    reference = grid.mean * grid.weight
    both = (grid.weight > 0) & np.isfinite(value)
    assert np.median(np.abs(value[both] - reference[both])) < 1e-3  # a fixed-point step
    # Settled free blocks are summarised by their least free cell, never more free than the evidence
    # (up to the coarser cells the octree keeps far from the sensor).
    free = both & (grid.state == -1)
    assert np.mean(value[free] >= reference[free] - 1e-3) > 0.9

    free_ref = np.sum(grid.state == -1) * RES ** 3
    assert occ_map.free_volume() == pytest.approx(free_ref, rel=0.02)
    assert occ_map.occupied_volume() == pytest.approx(np.sum(grid.state == 1) * RES ** 3, rel=0.05)


def test_no_node_keeps_children_that_agree(room_maps):
    """After every frame, pruning has merged each group of 8 leaf siblings that hold one value or are
    all settled free (a whole free sample or more): free space far from surfaces is stored coarse."""
    from depth_completion_ros.mapping.kernels import BLOCK_SCALE, SETTLED_FREE

    occ_map = room_maps[0]
    child, mean, weight = (a[:occ_map._counts[0]] for a in occ_map._arrays[:3])
    scale = np.full(len(child), -1)
    scale[occ_map._root_nodes] = ROOT_SCALE
    for s in range(ROOT_SCALE, BLOCK_SCALE, -1):  # scales by breadth: children sit one scale below
        parents = np.flatnonzero((scale == s) & (child >= 0))
        for o in range(8):
            scale[child[parents] + o] = s - 1
    parents = np.flatnonzero((scale > BLOCK_SCALE) & (child >= 0))
    kids = child[parents, None] + np.arange(8)
    all_leaves = np.all(child[kids] < 0, axis=1)
    value = mean[kids] * weight[kids]
    same = np.all((mean[kids] == mean[kids[:, :1]]) & (weight[kids] == weight[kids[:, :1]]), axis=1)
    settled = np.all((weight[kids] > 0) & (value <= SETTLED_FREE * occ_map.config.l_min), axis=1)
    assert len(parents) > 100 and np.any(scale > BLOCK_SCALE + 1)
    assert not np.any(all_leaves & (same | settled))
    # Free space is stored at coarse scales: whole-block leaves and larger hold much of the free volume
    # of this small room, whose walls are never more than 2.5 m away.
    centres, sizes, log_odds = occ_map.leaves()
    free = log_odds < 0
    share = np.sum(sizes[free & (sizes >= 8 * RES)] ** 3) / np.sum(sizes[free] ** 3)
    assert share > 0.3, share


def test_nodes_that_pruning_frees_are_reused_so_repeated_frames_leave_no_garbage():
    """Each frame splits the nodes it walks and pruning merges most of them back: the freed groups of
    8 go on a free list that the next split takes first, so seeing the same place again allocates no
    nodes and never makes the map compact itself (which copies the whole map)."""
    occ_map = OccupancyMap()
    compactions = []
    occ_map._compact = lambda original=occ_map._compact: (compactions.append(1), original())[1]
    counts = []
    for _ in range(3):
        for T in LIDAR_POSES:
            occ_map.integrate_scan(render_ranges(T), OS1_64, T)
        counts.append(occ_map._counts.copy())
    assert counts[1][6] >= 0, "pruning freed groups that wait on the free list"
    assert counts[2][0] == counts[1][0], "the third pass split only into freed groups"
    assert compactions == []
    live = occ_map.leaves()
    occ_map._compact()  # compaction drops the free list with the rest of the garbage: the same map
    assert occ_map._counts[6] == -1 and occ_map._counts[0] < counts[2][0]
    for ours, theirs in zip(occ_map.leaves(), live):
        np.testing.assert_array_equal(ours, theirs)


def test_a_walk_sized_by_the_last_one_gives_every_leaf_as_a_counting_walk_does():
    """Walks size their arrays by the last walk's count (shared with copies, as a publisher's snapshot
    is): a map that has grown past that guess is walked again, one that shrank returns only its own
    leaves, and both give exactly what a fresh map that counts first gives."""

    def counted_first(occ_map, **kw):
        fresh = occ_map.copy()
        fresh._leaf_counts = {}
        return fresh.leaves(**kw)

    occ_map = OccupancyMap()
    occ_map.integrate_scan(render_ranges(LIDAR_POSES[0]), OS1_64, LIDAR_POSES[0])
    first = occ_map.copy().leaves(merge_free=True)
    assert occ_map._leaf_counts[True] == len(first[0]), "the copy's walk taught the map its count"
    for T in LIDAR_POSES[1:]:
        occ_map.integrate_scan(render_ranges(T), OS1_64, T)
    occ_map._leaf_counts[True] = 1000  # as if the last walk had seen the map when it was small
    grown = occ_map.leaf_records(merge_free=True)
    assert len(grown) > 1000 * 9 // 8 + 1024 and occ_map._leaf_counts[True] == len(grown)
    reference = counted_first(occ_map, merge_free=True)
    np.testing.assert_array_equal(grown[:, :3], reference[0].astype(np.float32))
    np.testing.assert_array_equal(grown[:, 4], reference[2])
    occ_map._leaf_counts[True] = 10 * len(grown)  # a guess far too large: only the leaves come back
    for ours, theirs in zip(occ_map.leaves(merge_free=True), reference):
        np.testing.assert_array_equal(ours, theirs)
    for ours, theirs in zip(occ_map.leaves(), counted_first(occ_map)):
        np.testing.assert_array_equal(ours, theirs)


def test_rejected_pixels_change_nothing_accepted_ones_update():
    T = CAMERA_POSES[0]
    depth = render_depth(T)
    cfg = MapConfig()
    sigma_d = np.clip(cfg.k_sigma * depth, cfg.sigma_min, cfg.sigma_max)
    rejected = OccupancyMap(cfg)
    rejected.integrate_depth(depth, 3 * sigma_d, CAMERA, T)
    assert rejected.memory_bytes() == 0 and len(rejected.leaves()[0]) == 0
    accepted = OccupancyMap(cfg)
    accepted.integrate_depth(depth, sigma_d, CAMERA, T)
    raw = OccupancyMap(cfg)
    raw.integrate_depth(depth, None, CAMERA, T)
    assert len(accepted.leaves()[0]) > 1000
    for a, b in zip(accepted.leaves(), raw.leaves()):
        np.testing.assert_array_equal(a, b)
    # Half the image rejected: its rays leave the space they cross unknown.
    half = sigma_d.copy()
    half[:, : CAMERA.width // 2] *= 3
    mixed = OccupancyMap(cfg)
    mixed.integrate_depth(depth, half, CAMERA, T)
    ahead = transform_points(T, np.array([[-0.5, 0.0, 2.0], [0.5, 0.0, 2.0]]))  # left and right of the axis
    np.testing.assert_array_equal(mixed.classify(ahead), [0, -1])


def _open_field(origin, dirs):
    """Flat ground at z = 0 and walls 30 m out."""
    return np.minimum(box_hits(origin, dirs, np.array([-30.0, -30.0, 0.0]), np.array([30.0, 30.0, 40.0]), True), np.inf)


def test_sixteen_beams_leave_the_gaps_between_beams_unknown():
    T = make_pose(Rotation.from_euler("z", 17, degrees=True), [0.3, -0.2, 1.6])
    ranges = render_ranges(T, hits=_open_field)
    rings = np.arange(OS1_64.rings)
    sparse = np.where(beam_mask(rings, 4)[:, None], ranges, 0.0)
    dense_map, sparse_map = OccupancyMap(), OccupancyMap()
    dense_map.integrate_scan(ranges, OS1_64, T)
    sparse_map.integrate_scan(sparse, OS1_64, T)

    dirs = OS1_64.ray_directions()
    t = np.linspace(6.0, 14.0, 9)
    upper = rings[(rings < 30)]  # above the horizon: these rays reach the walls, 30 m away
    kept = upper[upper % 4 == 0]
    between = upper[upper % 4 == 2]
    cols = np.arange(0, OS1_64.columns, 37)

    def points(ring_ids):
        d = dirs[ring_ids][:, cols].reshape(-1, 3) @ T[:3, :3].T
        return (T[:3, 3] + d[:, None, :] * t[None, :, None]).reshape(-1, 3)

    # Cells are updated by the beam through their centre; at 6-14 m a beam is thinner than a voxel,
    # so only part of the voxels it grazes are freed, and none between the beams.
    assert np.mean(sparse_map.classify(points(kept)) == -1) > 0.5
    assert np.all(sparse_map.classify(points(kept)) <= 0)
    assert np.all(sparse_map.classify(points(between)) == 0)
    assert np.all(dense_map.classify(points(between)) == -1)
    assert sparse_map.free_volume() < 0.6 * dense_map.free_volume()
    _, sizes, value = dense_map.leaves()
    coarse = sizes > 8 * RES
    assert np.all(value[coarse] < 0) and np.sum(sizes[coarse] ** 3) > 0.3 * dense_map.free_volume()


def test_integration_stats_count_the_cells_the_dense_reference_updates():
    # Inside the room every block is of the finest scale and straddles the dropped rings, so a
    # 16-beam scan frees no node whole: each of its updates is a cell update, one per voxel the
    # reference fuses. A 64-beam scan frees part of the room as whole nodes, which are no cell updates.
    T = LIDAR_POSES[0]
    ranges = render_ranges(T)
    reach = MapConfig().tau_max + RES  # the occupied band behind the walls lies outside the room
    for keep_every in (4, 1):
        scan = np.where(beam_mask(np.arange(OS1_64.rings), keep_every)[:, None], ranges, 0.0)
        occ_map = OccupancyMap()
        assert occ_map.last_integration is None
        occ_map.integrate_scan(scan, OS1_64, T)
        grid = DenseGrid(ROOM[0] - reach, ROOM[1] + reach, MapConfig())
        grid.add_scan(scan, T)
        stats = occ_map.last_integration
        reference = np.sum(grid.weight > 0)
        assert reference > 200_000
        if keep_every == 4:
            assert stats.cells_updated == pytest.approx(reference, rel=1e-3)
            assert stats.cells_updated < stats.cells_tested / 4
        else:
            assert 0.5 * reference < stats.cells_updated < 0.95 * reference
        assert stats.cells_tested == 512 * stats.blocks
        assert min(stats.carve_s, stats.update_s, stats.release_s) > 0
        occ_map.integrate_scan(np.zeros_like(scan), OS1_64, T)  # casts no ray: the last frame that did stays
        assert occ_map.last_integration is stats


def test_unobserved_pixels_and_bad_depth_are_ignored():
    T = CAMERA_POSES[1]
    depth = render_depth(T)
    bad = depth.copy()
    bad[10:20, 30:60] = np.nan
    bad[40, :] = np.inf
    bad[50:55, 100:120] = -3.0
    bad[60, 60] = 80.0  # beyond max range
    clean = bad.copy()
    clean[~np.isfinite(clean) | (clean < 0) | (clean > 50)] = 0.0
    a, b = OccupancyMap(), OccupancyMap()
    a.integrate_depth(bad, None, CAMERA, T)
    b.integrate_depth(clean, None, CAMERA, T)
    for x, y in zip(a.leaves(), b.leaves()):
        np.testing.assert_array_equal(x, y)


def _snapshot(occ_map):
    return occ_map.memory_bytes(), [x.copy() for x in occ_map.leaves()]


def _assert_same(before, after):
    assert before[0] == after[0]
    for x, y in zip(before[1], after[1]):
        np.testing.assert_array_equal(x, y)


def test_bad_input_is_refused_and_leaves_the_map_unchanged():
    T = CAMERA_POSES[0]
    depth = render_depth(T)
    occ_map = OccupancyMap()
    occ_map.integrate_depth(depth, None, CAMERA, T)
    before = _snapshot(occ_map)
    sheared = T.copy()
    sheared[:3, :3] = sheared[:3, :3] @ np.array([[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match="sigma has shape"):
        occ_map.integrate_depth(depth, np.ones((10, 10)), CAMERA, T)
    with pytest.raises(ValueError, match="orthonormal"):
        occ_map.integrate_depth(depth, None, CAMERA, sheared)
    with pytest.raises(ValueError, match="depth has shape"):
        occ_map.integrate_depth(depth[:, :-1], None, CAMERA, T)
    with pytest.raises(ValueError, match="T_world_lidar"):
        occ_map.integrate_scan(np.ones((64, 1024)), OS1_64, np.eye(3))
    with pytest.raises(ValueError, match="range image"):
        occ_map.integrate_scan(np.ones((16, 1024)), OS1_64, np.eye(4))
    with pytest.raises(ValueError, match="N x 3"):
        occ_map.classify(np.ones((4, 2)))
    _assert_same(before, _snapshot(occ_map))


def test_save_load_round_trip_is_exact(tmp_path, room_maps):
    occ_map = OccupancyMap(resolution=0.1, max_range=30.0)
    far = make_pose(np.eye(3), [-700.0, 1300.0, -40.0])  # roots far from the origin, negative coordinates
    ranges = render_ranges(make_pose(np.eye(3), [0.2, 0.1, 1.5]))
    occ_map.integrate_scan(ranges, OS1_64, far)
    occ_map.integrate_scan(ranges, OS1_64, far @ make_pose(Rotation.from_euler("z", 40, degrees=True), [1, 0, 0]))
    for m in (occ_map, room_maps[0]):
        path = tmp_path / "map.npz"
        m.save(path)
        loaded = OccupancyMap.load(path)
        assert loaded.config == m.config
        _assert_same(_snapshot(m), _snapshot(loaded))
        centres = m.leaves()[0]
        probe = np.concatenate([centres[::97], centres[::89] + 0.3 * m.config.resolution])
        np.testing.assert_array_equal(loaded.log_odds(probe), m.log_odds(probe))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.npz"]  # no temporary left behind


def test_load_refuses_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError):
        OccupancyMap.load(tmp_path / "missing.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="not a readable"):
        OccupancyMap.load(tmp_path / "junk.npz")
    occ_map = OccupancyMap()
    occ_map.integrate_depth(render_depth(CAMERA_POSES[0]), None, CAMERA, CAMERA_POSES[0])
    occ_map.save(tmp_path / "good.npz")
    data = dict(np.load(tmp_path / "good.npz"))
    np.savez(tmp_path / "v1.npz", **{**data, "format_version": np.array(1)})  # float32 cells, before fixed point
    with pytest.raises(ValueError, match="version 1"):
        OccupancyMap.load(tmp_path / "v1.npz")
    child = data["node_child"].copy()
    child[np.argmax(child > 0)] = len(child) + 5
    np.savez(tmp_path / "corrupt.npz", **{**data, "node_child": child})
    with pytest.raises(ValueError, match="corrupt octree"):
        OccupancyMap.load(tmp_path / "corrupt.npz")
    np.savez(tmp_path / "dtype.npz", **{**data, "cell_mean": data["cell_mean"].astype(np.float64)})
    with pytest.raises(ValueError, match="cell_mean"):
        OccupancyMap.load(tmp_path / "dtype.npz")


def test_release_folds_exactly_the_uniform_and_the_all_settled_free_blocks_into_leaves():
    """release_blocks against a brute-force reading of every cell, on blocks whose corners tell and
    blocks whose corners mislead: uniform corners over a mixed inside, mixed corners over all-free cells."""
    from depth_completion_ros.mapping.kernels import SETTLED_FREE, release_blocks

    rng = np.random.default_rng(7)
    settled_step = -SETTLED_FREE * CELL_STEPS  # a cell is settled free at mean * weight <= this
    corners = [ii + 8 * (jj + 8 * kk) for kk in (0, 7) for jj in (0, 7) for ii in (0, 7)]
    inside = [i for i in range(512) if i not in corners]
    blocks = []
    for kind in ["uniform", "free", "mixed corners", "mixed inside", "free inside", "free, corners differ"] * 4:
        mean = np.full(512, -CELL_STEPS, np.int16)
        weight = np.full(512, 20, np.uint8)
        if kind == "uniform":
            mean[:], weight[:] = rng.integers(-CELL_STEPS, CELL_STEPS), rng.integers(0, 21)
        elif kind == "free":
            mean[:] = rng.integers(-CELL_STEPS, settled_step // 20 + 1, 512)
        elif kind == "mixed corners":
            mean[corners[3]], weight[corners[5]] = 0, 0
        elif kind == "mixed inside":
            mean[rng.choice(inside)], weight[rng.choice(inside)] = 100, 0
        elif kind == "free inside":
            mean[rng.choice(inside, 40)] = -CELL_STEPS // 2
        else:
            mean[corners[6]] = -CELL_STEPS + 7
        blocks.append((kind, mean, weight))
    n = len(blocks)
    node_child = np.arange(n, dtype=np.int32)
    node_mean = np.zeros(n, np.float32)
    node_weight = np.zeros(n, np.uint8)
    cell_mean = np.concatenate([m for _, m, _ in blocks])
    cell_weight = np.concatenate([w for _, _, w in blocks])
    counts = np.array([n, n, 512 * n, 0, 0, 0, -1], np.int64)
    release_blocks(np.arange(n), np.arange(n), np.ones(n, np.uint8), node_child, node_mean, node_weight,
                   np.arange(n, dtype=np.int64) * 512, np.zeros(n, np.int8), cell_mean, cell_weight, counts, n,
                   512 * n, L_MIN)
    for b, (kind, mean, weight) in enumerate(blocks):
        value = mean.astype(np.int64) * weight
        uniform = np.all(mean == mean[0]) and np.all(weight == weight[0])
        released = uniform or np.all(value <= settled_step)
        assert (node_child[b] == -1) == released, kind
        assert released == (kind in ("uniform", "free", "free inside", "free, corners differ")), kind
        if released:
            least = np.argmax(value)
            assert node_mean[b] == decode_mean(mean[least], L_MIN) and node_weight[b] == weight[least], kind
    assert counts[4] == sum(node_child == -1)  # the released blocks are garbage now


def test_free_updates_clear_a_removed_obstacle_and_prune_its_blocks():
    T = LIDAR_POSES[1]
    occ_map = OccupancyMap()
    occ_map.integrate_scan(render_ranges(T), OS1_64, T)
    box_centre = (OBSTACLE[0] + OBSTACLE[1]) / 2
    assert occ_map.classify(box_centre[None] - [0.5 - RES, 0, 0])[0] == 1  # the box's near face

    def fine_leaves_in_box():
        centres, sizes, _ = occ_map.leaves()
        inside = np.all((centres > OBSTACLE[0] + [0, 0, 0.6]) & (centres < OBSTACLE[1]), axis=1)
        return np.sum(inside & (sizes < 8 * RES))

    before = fine_leaves_in_box()
    assert before > 1000
    empty_room = render_ranges(T, hits=lambda o, d: box_hits(o, d, *ROOM, inside=True))
    for _ in range(6):
        occ_map.integrate_scan(empty_room, OS1_64, T)
    assert occ_map.classify(box_centre[None] - [0.5 - RES, 0, 0])[0] == -1
    assert fine_leaves_in_box() < 0.2 * before  # most of its blocks were freed whole and pruned


def test_weight_cap_bounds_confidence():
    T = CAMERA_POSES[0]
    depth = render_depth(T)
    occ_map = OccupancyMap(weight_cap=20)
    for _ in range(25):
        occ_map.integrate_depth(depth, None, CAMERA, T)
    _, _, value = occ_map.leaves()
    assert value.min() == pytest.approx(20 * L_MIN, rel=1e-5)


def box_surface_distance(points, lo, hi):
    """Exact distance from points to the surface of an axis-aligned box (inside or out)."""
    q = np.maximum(lo - points, points - hi)
    return np.abs(np.linalg.norm(np.maximum(q, 0), axis=1) + np.minimum(q.max(axis=1), 0))


def test_mesh_holds_only_observed_surfaces_and_round_trips_as_ply(tmp_path, room_maps):
    import trimesh

    occ_map = room_maps[0]
    mesh = occ_map.write_mesh(tmp_path / "room.ply")
    assert len(mesh.faces) > 10_000
    samples, _ = trimesh.sample.sample_surface(mesh, 100_000, seed=0)
    # Nothing behind the walls or inside the box: their far sides were never observed free.
    assert np.all(np.all((samples > ROOM[0] - RES) & (samples < ROOM[1] + RES), axis=1))
    assert not np.any(np.all((samples > OBSTACLE[0] + RES) & (samples < OBSTACLE[1] - RES), axis=1))
    distance = np.minimum(box_surface_distance(samples, *ROOM), box_surface_distance(samples, *OBSTACLE))
    assert distance.mean() < RES / 2  # exact depth: only the voxel sampling errs
    on_far_wall = np.abs(mesh.vertices[:, 0] - ROOM[1][0]) < RES
    assert on_far_wall.sum() > 1000
    back = trimesh.load(tmp_path / "room.ply")
    assert back.vertices.shape == mesh.vertices.shape and back.faces.shape == mesh.faces.shape
    with pytest.raises(ValueError, match=".ply"):
        occ_map.write_mesh(tmp_path / "room.obj")


def test_a_wall_seen_from_one_side_is_one_sheet_at_the_wall():
    import trimesh

    wall_x, noise = 5.0, 0.02
    rng = np.random.default_rng(4)
    occ_map = OccupancyMap()
    for k in range(5):
        T = camera_pose(0, [0.0, 0.1 * k, 1.5])
        rays = CAMERA.pixel_rays().reshape(-1, 3) @ T[:3, :3].T
        depth = ((wall_x - T[0, 3]) / rays[:, 0]).reshape(CAMERA.shape)  # z-depth of the plane x = wall_x
        occ_map.integrate_depth((depth + noise * rng.standard_normal(depth.shape)).astype(np.float32), None,
                                CAMERA, T)
    samples, _ = trimesh.sample.sample_surface(occupancy_mesh(occ_map), 50_000, seed=0)
    assert samples[:, 0].max() < wall_x + RES  # no back face where the occupied band ends, tau behind
    assert np.mean(np.abs(samples[:, 0] - wall_x)) < RES / 2 + noise


class _RoomRaycaster:
    def distances(self, origins, directions):
        return scene_hits(np.asarray(origins, float), np.asarray(directions, float)).astype(np.float32)


def test_ground_truth_from_dense_360_scans():
    from depth_completion_ros.evaluation.ground_truth import ground_truth_map

    gt = ground_truth_map(_RoomRaycaster(), [[0.2, 0.1, 1.5], [-2.5, 3.0, 1.0], [6.0, -3.0, 2.0]], rings=180,
                          columns=360)
    probes = np.array([[0.0, 0.0, 1.0], [5.0, 3.0, 2.5],  # inside the room
                       [8.1, 0.0, 1.0], [1.0, 5.1, 2.0], [2.0, 0.0, -0.1], [3.1, 0.0, 0.5],  # just behind surfaces
                       [9.0, 0.0, 1.0], [3.5, -0.25, 0.6], [0.0, 0.0, 30.0]])  # deep behind, inside the box, far away
    np.testing.assert_array_equal(gt.classify(probes), [-1, -1, 1, 1, 1, 1, 0, 0, 0])
    room = np.prod(ROOM[1] - ROOM[0]) - np.prod(OBSTACLE[1] - OBSTACLE[0])
    assert 0.95 * room < gt.free_volume() < room


def test_bench_map_command_writes_the_comparison(tmp_path, room_maps):
    import json

    from depth_completion_ros.cli import main

    out = tmp_path / "bench.json"
    room_maps[0].save(tmp_path / "room.npz")
    assert main(["bench-map", "--scans", "1", "--map", str(tmp_path / "room.npz"), "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    consumers = result["consumers"]
    assert consumers["leaves"] == len(room_maps[0].leaves()[1]) > consumers["merged_leaves"] > 0
    assert consumers["map_voxels_mb"] == pytest.approx(20 * consumers["merged_leaves"] / 1e6)  # 5 float32 a leaf
    assert consumers["safe_cells"] > 0 and 0 < consumers["map_voxels_s"] and 0 < consumers["planner_rebuild_s"]
    assert consumers["box_queries_s"] > 0 and 0 < consumers["boxes_known_free"] < 1  # robot-sized boxes at leaves
    assert consumers["occupied_leaves"] == int((room_maps[0].leaves(merge_free=True)[2] > 0).sum()) > 0
    assert consumers["markers_s"] > 0
    for key in ("scan64_s", "scan64_octomap_s", "scan64_speedup", "scan16_s", "scan16_octomap_s", "scan16_speedup",
                "depth_image_s", "memory_mb", "octomap_memory_mb", "free_volume_ratio", "scan16_to_scan64",
                "scan64_carve_s", "scan64_update_s", "scan16_cells_updated", "scan16_cells_tested"):
        assert np.isfinite(result[key]) and result[key] > 0, key
    assert result["scan16_cells_updated"] < result["scan64_cells_updated"] < result["scan64_cells_tested"]
    assert result["scan64_speedup"] > 1 and result["memory_mb"] < result["octomap_memory_mb"]


def merged_reference(centres: np.ndarray, sizes: np.ndarray, log_odds: np.ndarray, resolution: float):
    """leaves(merge_free=True) by brute force, level by level in numpy: every aligned cube of 8 free
    leaves of one size becomes one leaf holding the largest of their log-odds, up to the root scale."""
    free = log_odds < 0
    kept = [(centres[~free], sizes[~free], log_odds[~free])]
    scale = np.rint(np.log2(sizes[free] / resolution)).astype(np.int64)
    corner = np.rint((centres[free] - 0.5 * sizes[free, None]) / resolution).astype(np.int64)
    value = log_odds[free]

    def emit(sel):
        size = resolution * (1 << scale[sel]).astype(np.float64)
        kept.append(((corner[sel] + 0.5 * (1 << scale[sel])[:, None]) * resolution, size, value[sel]))

    for level in range(ROOT_SCALE):
        here = scale == level
        if not here.any():
            continue
        parent = encode_roots(corner[here] >> (level + 1))
        order = np.argsort(parent, kind="stable")
        _, first, count = np.unique(parent[order], return_index=True, return_counts=True)
        whole = np.repeat(count == 8, count)  # all eight children present, all free
        idx = np.flatnonzero(here)[order]
        emit(idx[~whole])
        merged_first = idx[first[count == 8]]
        merged_value = np.maximum.reduceat(value[idx], first)[count == 8]
        rest = ~here
        corner = np.concatenate([corner[rest], (corner[merged_first] >> (level + 1)) << (level + 1)])
        value = np.concatenate([value[rest], merged_value])
        scale = np.concatenate([scale[rest], np.full(len(merged_first), level + 1)])
    emit(np.ones(len(scale), bool))
    return (np.concatenate([k[0] for k in kept]).reshape(-1, 3), np.concatenate([k[1] for k in kept]),
            np.concatenate([k[2] for k in kept]).astype(np.float32))


def test_merged_free_leaves_keep_every_voxel_state_in_fewer_leaves(room_maps):
    # The reference by hand: eight free siblings become their parent with the least free value; a
    # cube with one occupied child stays as it is.
    corners = np.stack(np.meshgrid(*[np.arange(2)] * 3, indexing="ij"), -1).reshape(-1, 3)
    centres = np.concatenate([(corners + 0.5) * RES, (corners + [2, 0, 0] + 0.5) * RES])
    values = np.concatenate([-np.arange(1.0, 9.0), [-1.0] * 7 + [2.0]]).astype(np.float32)
    merged = merged_reference(centres, np.full(16, RES), values, RES)
    assert len(merged[1]) == 1 + 8
    big = merged[1] == 2 * RES
    np.testing.assert_allclose(merged[0][big], [[RES, RES, RES]])
    assert merged[2][big][0] == -1.0

    occ_map = room_maps[0]
    centres, sizes, log_odds = occ_map.leaves()
    merged_centres, merged_sizes, merged_values = occ_map.leaves(merge_free=True)
    # The tree's own merged walk gives exactly the brute-force merge of its leaves.
    expected = merged_reference(centres, sizes, log_odds, occ_map.config.resolution)
    order, expected_order = (np.lexsort((*np.rint(2 * m[0] / RES).T, np.rint(m[1] / RES)))
                             for m in ((merged_centres, merged_sizes), expected))
    np.testing.assert_allclose(merged_centres[order], expected[0][expected_order], atol=1e-9)
    np.testing.assert_allclose(merged_sizes[order], expected[1][expected_order], rtol=1e-12)
    np.testing.assert_array_equal(merged_values[order], expected[2][expected_order])
    assert len(merged_sizes) < 0.7 * len(sizes)
    # The rows map_voxels sends are the same walk, written as float32 x, y, z, edge, log-odds.
    for merge, (c, s, v) in ((True, (merged_centres, merged_sizes, merged_values)), (False, (centres, sizes, log_odds))):
        rows = occ_map.leaf_records(merge_free=merge)
        assert rows.dtype == np.float32 and rows.flags.c_contiguous and rows.shape == (len(s), 5)
        np.testing.assert_array_equal(rows, np.column_stack([c, s, v]).astype(np.float32))
    for sign in (-1, 1):
        assert np.sum(merged_sizes[np.sign(merged_values) == sign] ** 3) == pytest.approx(
            np.sum(sizes[np.sign(log_odds) == sign] ** 3), rel=1e-9)
    rng = np.random.default_rng(1)
    pick = rng.choice(len(merged_sizes), 20_000, replace=False)
    points = merged_centres[pick] + (rng.random((20_000, 3)) - 0.5) * 0.999 * merged_sizes[pick, None]
    np.testing.assert_array_equal(occ_map.classify(points), np.sign(merged_values[pick]).astype(np.int8))


def box_voxels(lo, hi):
    """Centres of every voxel that overlaps the box [lo, hi)."""
    first = np.floor(lo / RES).astype(int)
    last = np.maximum(np.ceil(hi / RES).astype(int), first + 1)
    axes = [np.arange(a, b) for a, b in zip(first, last)]
    return (np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3) + 0.5) * RES


def test_box_bounds_give_the_least_and_largest_log_odds_of_every_voxel_in_the_box(room_maps):
    """Every node keeps its subtree's least and largest log-odds (unknown as 0); a box query answers
    from them and from the leaves and cells it cuts, exactly as the voxels it overlaps, brute force."""
    occ_map = room_maps[0].copy()
    rng = np.random.default_rng(7)
    lo_room, hi_room = np.array(ROOM[0]) - 0.6, np.array(ROOM[1]) + 0.6
    corners = lo_room + rng.random((60, 3)) * (hi_room - lo_room)
    edges = rng.choice([0.03, RES, 0.2, 0.5, 1.3], size=(60, 1)) * rng.uniform(0.5, 1.5, (60, 3))
    lo, hi = corners, corners + edges
    # The coarsest leaves whole (answered by one node), a box beyond every root, and the whole room.
    centres, sizes, values = occ_map.leaves()
    big = np.argsort(sizes)[-3:]
    lo = np.vstack([lo, centres[big] - sizes[big, None] / 2, [[500.0, 500.0, 500.0]], [lo_room]])
    hi = np.vstack([hi, centres[big] + sizes[big, None] / 2, [[501.0, 501.0, 501.0]], [hi_room]])

    def brute_force(k):
        truth = np.nan_to_num(occ_map.log_odds(box_voxels(lo[k], hi[k])), nan=0.0)
        return truth.min(), truth.max()

    least, largest = occ_map.box_bounds(lo, hi)
    for k in range(len(lo)):
        assert (least[k], largest[k]) == brute_force(k), k
    assert least[-1] < 0 < largest[-1] and (least[-2], largest[-2]) == (0.0, 0.0)
    assert np.any(largest < 0) and np.any(least > 0)  # boxes wholly free and wholly occupied both occur
    # The bounds follow the map: after another frame they answer for the new state.
    occ_map.integrate_scan(render_ranges(LIDAR_POSES[0]), OS1_64, LIDAR_POSES[0])
    least, largest = occ_map.box_bounds(lo, hi)
    assert (least[-1], largest[-1]) == brute_force(len(lo) - 1)
    with pytest.raises(ValueError, match="lo < hi"):
        occ_map.box_bounds(hi[:1], lo[:1])


def test_the_body_ball_frees_exactly_the_cells_wholly_inside_it_and_marks_nothing_occupied():
    res = 0.065
    occupancy = OccupancyMap(MapConfig(resolution=res))
    centres_of_balls = [np.array([1.03, -2.2, 0.7]), np.array([1.13, -2.2, 0.7])]
    for centre in centres_of_balls:
        occupancy.integrate_free_ball(centre, 0.5)
    around = np.stack(np.meshgrid(*[np.arange(-0.8, 0.8, res)] * 3, indexing="ij"), -1).reshape(-1, 3)
    voxels = np.unique(np.floor((centres_of_balls[0] + around) / res), axis=0)
    centres = (voxels + 0.5) * res
    corners = (voxels[:, None, :] + np.array(np.meshgrid([0, 1], [0, 1], [0, 1], indexing="ij")).reshape(3, 8).T) * res
    inside = np.zeros(len(voxels), bool)
    for c in centres_of_balls:  # all eight corners in one ball: the voxel lies wholly inside it
        inside |= np.all(np.linalg.norm(corners - c, axis=2) <= 0.5, axis=1)
    state = occupancy.classify(centres)
    assert not np.any(state == 1)
    assert not np.any((state == -1) & ~inside)  # nothing the body did not fill
    # Within half a voxel's diagonal of the ball's surface a voxel may stay unknown; deeper, all are free.
    deep = np.zeros(len(voxels), bool)
    for c in centres_of_balls:
        deep |= np.linalg.norm(centres - c, axis=1) < 0.5 - np.sqrt(3) * res
    assert np.all(state[deep] == -1) and deep.sum() > 1000


def test_the_robots_protocol_frees_its_body_along_the_trajectory_and_nothing_else():
    from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline
    from depth_completion_ros.sensors.lidar import OS1_64

    scan = np.stack(np.meshgrid(np.arange(64), np.arange(1024), indexing="ij"), -1)
    directions = OS1_64.ray_directions()
    points = (directions * 6.0).reshape(-1, 3)  # a sphere of 6 m around the lidar
    rings = scan[..., 0].reshape(-1)
    poses = []
    maps = {r: ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig("raw16", body_radius=r)) for r in (0.0, 0.5)}
    for x in (0.0, 0.2, 0.4):
        pose = np.eye(4)
        pose[:3, 3] = (x, 0.0, 1.0)
        poses.append(pose[:3, 3])
        for pipeline in maps.values():
            pipeline.integrate_scan(points, rings, pose)
    grid = np.stack(np.meshgrid(np.arange(-0.8, 1.2, 0.065), np.arange(-0.8, 0.8, 0.065), np.arange(0.2, 1.8, 0.065),
                                indexing="ij"), -1).reshape(-1, 3)
    with_body, without = maps[0.5].map.classify(grid), maps[0.0].map.classify(grid)
    freed = (with_body == -1) & (without != -1)
    assert freed.sum() > 100 and np.all(with_body[np.linalg.norm(grid - poses[1], axis=1) < 0.35] == -1)
    distance = np.min([np.linalg.norm(grid - p, axis=1) for p in poses], axis=0)
    assert np.all(distance[freed] <= 0.5)
    assert np.all(with_body[distance > 0.5] == without[distance > 0.5])  # elsewhere the map is unchanged


def test_a_warmed_up_process_compiles_no_kernel_when_a_mapper_starts_fusing(tmp_path):
    """In a fresh process (no kernel loaded yet): after OccupancyMap.warm_up, what a mapper node does
    (a 16-beam scan of float32 points with int64 rings and its body ball, on two threads; a completed
    848x480 view; a scan projected into a camera; a publication's merged walk; a save, which compacts)
    adds no signature to any numba kernel of the map, so none compiles mid-run."""
    import subprocess
    import sys

    code = f"""
import numpy as np
from depth_completion_ros.mapping import MapConfig, OccupancyMap, kernels, sensor_model
from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline
from depth_completion_ros.sensors import OS1_64, PinholeCamera, make_pose

def signatures():
    return {{f"{{m.__name__}}.{{n}}": len(f.signatures) for m in (kernels, sensor_model)
            for n, f in vars(m).items() if hasattr(f, "signatures")}}

OccupancyMap.warm_up(MapConfig())
before = signatures()
rng = np.random.default_rng(0)
directions = rng.normal(size=(60000, 3))
xyz = (directions / np.linalg.norm(directions, axis=1, keepdims=True) * rng.uniform(2, 30, (60000, 1))).astype(np.float32)
rings = OS1_64.ring_from_elevation(xyz.astype(float)).astype(np.int64)
camera = PinholeCamera.from_intrinsics(848, 480, 430.0, 430.0, 423.5, 239.5)
T_lidar_cam = np.array([[0.0, 0.0, 1.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
for kind in ("completed", "sparse16"):
    pipeline = ReconstructionPipeline(OccupancyMap(MapConfig(threads=2)), OS1_64, PipelineConfig(kind))
    for k in range(2):
        T = make_pose(np.eye(3), [0.3 * k, 0.0, 0.0])
        pipeline.integrate_scan(xyz, rings, T, [(camera, T_lidar_cam)] if kind == "sparse16" else [])
        depth = rng.uniform(3, 20, camera.shape).astype(np.float32)
        pipeline.fuse_completion(depth, np.full(camera.shape, 0.1, np.float32), camera, T @ T_lidar_cam)
    pipeline.map.copy().leaf_records(merge_free=True)
    pipeline.map.save({str(tmp_path / "map.npz")!r})
after = signatures()
print(sorted(name for name in after if after[name] != before[name]))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=600).stdout
    assert out.strip().splitlines()[-1] == "[]", out
