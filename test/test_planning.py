"""Planning: the safe-space checker against brute force, OMPL RRT* outcomes on crafted maps, `dcr plan`."""

import json

import numpy as np
import pytest

from depth_completion_ros.planning import SafeSpace, plan

RES = 0.1
RADIUS = 0.3
ROOM = (60, 40, 20)  # voxels: a 6 x 4 x 2 m room, all of it observed free but for the wall
WALL_X = (30, 32)  # voxels x in [3.0, 3.2) m are a wall ...
GAP_Y = (15, 27)  # ... except a 1.2 m gap, y in [1.5, 2.7) m
START, GOAL = (1.0, 2.0, 1.0), (5.0, 2.0, 1.0)


def room_voxels(gap: str = "free"):
    """Voxel index -> state (-1 free, +1 occupied) of the crafted room; gap: free | unknown."""
    g = np.stack(np.meshgrid(*[np.arange(n) for n in ROOM], indexing="ij"), -1).reshape(-1, 3)
    wall = (g[:, 0] >= WALL_X[0]) & (g[:, 0] < WALL_X[1])
    in_gap = wall & (g[:, 1] >= GAP_Y[0]) & (g[:, 1] < GAP_Y[1])
    state = np.where(wall & ~in_gap, 1, -1)
    keep = ~in_gap if gap == "unknown" else np.ones(len(g), bool)
    return {tuple(v): int(s) for v, s in zip(g[keep], state[keep])}


def as_leaves(voxels: dict, coarse: int = 4):
    """The voxels as multi-resolution leaves: free coarse cubes wherever a whole aligned cube of
    `coarse` voxels is free, single voxels elsewhere (as the octree stores free space)."""
    idx = np.array(list(voxels), np.int64)
    state = np.array(list(voxels.values()))
    block = idx // coarse
    keys, inverse, counts = np.unique(block, axis=0, return_inverse=True, return_counts=True)
    all_free = np.bincount(inverse.ravel(), weights=(state < 0)) == coarse ** 3
    whole = all_free[inverse.ravel()] & (counts[inverse.ravel()] == coarse ** 3)
    centres = np.concatenate([(keys[all_free & (counts == coarse ** 3)] + 0.5) * coarse * RES, (idx[~whole] + 0.5) * RES])
    sizes = np.concatenate([np.full(int(np.sum(all_free & (counts == coarse ** 3))), coarse * RES),
                            np.full(int(np.sum(~whole)), RES)])
    log_odds = np.concatenate([np.full(int(np.sum(all_free & (counts == coarse ** 3))), -3.0), 3.0 * state[~whole]])
    return centres, sizes, log_odds.astype(np.float32)


def space_of(voxels: dict, **options) -> SafeSpace:
    return SafeSpace(*as_leaves(voxels), RES, RADIUS, **options)


def brute_force_valid(voxels: dict, points: np.ndarray, radius: float) -> np.ndarray:
    """Every voxel whose centre lies within `radius` of the point is known free."""
    reach = int(np.ceil(radius / RES)) + 1
    offsets = np.stack(np.meshgrid(*[np.arange(-reach, reach + 1)] * 3, indexing="ij"), -1).reshape(-1, 3)
    out = []
    for p in np.atleast_2d(points):
        cells = np.floor(p / RES).astype(int) + offsets
        near = np.linalg.norm((cells + 0.5) * RES - p, axis=1) <= radius
        out.append(all(voxels.get(tuple(c), 0) == -1 for c in cells[near]))
    return np.array(out)


def brute_force_path_ok(voxels: dict, waypoints: np.ndarray) -> bool:
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        n = int(np.ceil(np.linalg.norm(b - a) / (0.25 * RES))) + 1
        if not brute_force_valid(voxels, a + np.linspace(0, 1, n)[:, None] * (b - a), RADIUS).all():
            return False
    return True


@pytest.fixture(scope="module")
def room():
    voxels = room_voxels()
    return voxels, space_of(voxels)


def test_multiresolution_leaves_rasterise_like_their_voxels(room):
    voxels, space = room
    fine = np.array(list(voxels), np.int64)
    single = SafeSpace((fine + 0.5) * RES, np.full(len(fine), RES), np.array(list(voxels.values()), np.float32),
                       RES, RADIUS)
    np.testing.assert_array_equal(space.dense("state"), single.dense("state"))
    np.testing.assert_array_equal(space.dense("safe"), single.dense("safe"))
    assert (space.dense("state") == -1).sum() == sum(v == -1 for v in voxels.values())


def test_blocked_grid_clearance_equals_a_dense_distance_transform():
    """Scattered free blobs over a box many blocks wide, most of it unknown: the safe cells equal an
    exact Euclidean distance transform of the dense free grid, across block borders."""
    from scipy import ndimage

    rng = np.random.default_rng(5)
    shape = (120, 90, 40)
    free = np.zeros(shape, bool)
    g = np.stack(np.meshgrid(*[np.arange(n) for n in shape], indexing="ij"), -1)
    for centre in rng.uniform((0, 0, 0), shape, size=(8, 3)):
        free |= np.linalg.norm(g + 0.5 - centre, axis=-1) < rng.uniform(6, 14)
    free &= rng.random(shape) > 0.002  # specks of unknown inside the free space
    occupied = ~free & ndimage.binary_dilation(free, iterations=2) & (rng.random(shape) < 0.5)  # surfaces
    known = np.argwhere(free | occupied)
    space = SafeSpace((known + 0.5) * RES, np.full(len(known), RES),
                      np.where(free[tuple(known.T)], -2.0, 2.0).astype(np.float32), RES, RADIUS)
    assert len(space.block_keys) < np.prod(space.block_index.shape)  # blocks of unknown are not stored
    dense_free = space.dense("state") == -1
    expected = np.zeros(space.shape, bool)
    expected[tuple((np.argwhere(free) - space.origin_cell).T)] = True
    np.testing.assert_array_equal(dense_free, expected)
    passable = dense_free.copy()
    passable[[0, -1]] = passable[:, [0, -1]] = passable[:, :, [0, -1]] = False
    distance = ndimage.distance_transform_edt(passable)  # to the nearest impassable cell centre
    reference = distance > (RADIUS + space.margin) / space.resolution
    np.testing.assert_array_equal(space.dense("safe"), reference)
    assert 1000 < space.safe_cells == reference.sum()
    points = rng.uniform(-0.2, np.array(shape) * RES + 0.2, size=(5000, 3))
    idx, inside = space.cells(points)
    np.testing.assert_array_equal(space.is_valid(points), inside & reference[tuple(idx.T)])


def test_the_erosion_is_exact_out_to_a_whole_block_of_reach_and_refuses_beyond_it():
    """A robot whose radius (plus margin) spans 15.5 planning cells, so each block gathers a halo of 16
    cells, a whole block, from its neighbours: the safe cells still equal a dense distance transform. A radius
    beyond a block's reach is refused with the remedy named, and works at a coarser planning cell."""
    from scipy import ndimage

    shape = (72, 72, 72)
    g = np.stack(np.meshgrid(*[np.arange(n) for n in shape], indexing="ij"), -1)
    free = np.linalg.norm(g + 0.5 - np.array([36.0, 33.0, 38.0]), axis=-1) < 31
    free[tuple(np.array([[36, 33, 50], [20, 40, 30], [45, 45, 45]]).T)] = False  # specks of unknown
    occupied = ~free & ndimage.binary_dilation(free, iterations=1)
    known = np.argwhere(free | occupied)
    leaves = ((known + 0.5) * RES, np.full(len(known), RES), np.where(free[tuple(known.T)], -2.0, 2.0).astype(np.float32))
    margin = np.sqrt(3.0) / 2.0 * RES
    space = SafeSpace(*leaves, RES, 15.5 * RES - margin)
    passable = space.dense("state") == -1
    passable[[0, -1]] = passable[:, [0, -1]] = passable[:, :, [0, -1]] = False
    reference = ndimage.distance_transform_edt(passable) > 15.5
    np.testing.assert_array_equal(space.dense("safe"), reference)
    assert 100 < space.safe_cells == reference.sum()
    with pytest.raises(ValueError, match=r"spans 17\.9 planning cells.*plan at a coarser resolution \(0\.200 m or more\)"):
        SafeSpace(*leaves, RES, 1.7)
    assert SafeSpace(*leaves, RES, 1.7, resolution=2 * RES).safe_cells > 0


def test_a_coarser_planning_cell_is_free_only_where_all_its_voxels_are(room):
    """Planning cells of 2 x 2 x 2 voxels (leaves of 1 and 4 voxels cross them): FREE where every voxel
    is known free, OCCUPIED where any is occupied, UNKNOWN else; and never unsafe by brute force."""
    voxels = dict(room[0])
    del voxels[(10, 10, 10)]  # one unknown voxel in a coarse leaf's place
    space = space_of(voxels, resolution=2 * RES)
    state = space.dense("state")
    expected = np.zeros(space.shape, np.int8)
    cells = np.array(list(voxels)) // 2 - space.origin_cell
    values = np.array(list(voxels.values()))
    counts = np.zeros(space.shape, int)
    np.add.at(counts, tuple(cells[values < 0].T), 1)
    occupied = np.zeros(space.shape, bool)
    occupied[tuple(cells[values > 0].T)] = True
    expected[counts == 8] = -1
    expected[occupied] = 1
    np.testing.assert_array_equal(state, expected)
    assert state[tuple(np.array([5, 5, 5]) - space.origin_cell)] == 0
    rng = np.random.default_rng(1)
    points = rng.uniform([-0.2, -0.2, -0.2], [6.2, 4.2, 2.2], size=(2000, 3))
    valid = space.is_valid(points)
    assert 0.1 < valid.mean() and np.all(brute_force_valid(voxels, points[valid], RADIUS))


def test_checker_agrees_with_a_brute_force_sphere_test(room):
    voxels, space = room
    rng = np.random.default_rng(0)
    points = rng.uniform([-0.2, -0.2, -0.2], [6.2, 4.2, 2.2], size=(3000, 3))
    valid = space.is_valid(points)
    # Never unsafe: every voxel centre within the radius is free wherever the checker says valid ...
    assert np.all(brute_force_valid(voxels, points[valid], RADIUS))
    # ... and no more conservative than the grid's quantisation margin.
    assert np.all(valid[brute_force_valid(voxels, points, RADIUS + 2 * space.margin)])
    assert 0.2 < valid.mean() < 0.6


def test_plan_through_the_gap_is_collision_free_by_brute_force(room):
    voxels, space = room
    result = plan(space, START, GOAL, seed=3, iterations=1500, time_budget=10)
    assert result.outcome == "found", result.message
    w = result.waypoints
    np.testing.assert_allclose(w[0], START)
    np.testing.assert_allclose(w[-1], GOAL, atol=0.5 * space.resolution)
    assert np.all(np.linalg.norm(np.diff(w, axis=0), axis=1) <= 0.25 + 1e-9)
    crossing = w[np.argmin(np.abs(w[:, 0] - 3.1))]
    assert GAP_Y[0] * RES + RADIUS <= crossing[1] <= GAP_Y[1] * RES - RADIUS
    assert 4.0 <= result.length_m < 4.6 and result.length_m == pytest.approx(np.linalg.norm(np.diff(w, axis=0), axis=1).sum())
    assert brute_force_path_ok(voxels, w)


def test_the_same_seed_gives_the_same_path(room):
    _, space = room
    start, goal = (1.0, 0.7, 0.6), (5.0, 3.3, 1.4)  # round the gap's edges: no straight line
    a, b = (plan(space, start, goal, seed=11, iterations=800, time_budget=10) for _ in range(2))
    c = plan(space, start, goal, seed=12, iterations=800, time_budget=10)
    assert a.found and b.found and c.found
    np.testing.assert_array_equal(a.waypoints, b.waypoints)
    assert a.waypoints.shape != c.waypoints.shape or not np.array_equal(a.waypoints, c.waypoints)


def test_unknown_gap_means_no_path_unless_unknown_is_free():
    voxels = room_voxels(gap="unknown")
    result = plan(space_of(voxels), START, GOAL, seed=0, time_budget=0.5)
    assert result.outcome == "no_path" and not result.found and "no path within 0.5 s" in result.message
    optimistic = plan(space_of(voxels, unknown_is_free=True), START, GOAL, seed=0, iterations=1500, time_budget=10)
    assert optimistic.found, optimistic.message


def test_invalid_start_and_goal_are_reported(room):
    _, space = room
    in_wall = plan(space, (3.1, 0.5, 1.0), GOAL, time_budget=0.2)
    assert in_wall.outcome == "invalid_start" and "within 0.3 m of occupied or unknown" in in_wall.message
    outside = plan(space, (9.0, 2.0, 1.0), GOAL, time_budget=0.2)
    assert outside.outcome == "invalid_start" and "outside the known space" in outside.message
    goal_in_wall = (3.0 + 0.2, 0.6, 1.0)  # 0.2 m inside the wall
    assert plan(space, START, goal_in_wall, time_budget=0.2).outcome == "invalid_goal"
    moved = plan(space, START, goal_in_wall, goal_tolerance=0.5, seed=1, iterations=1500, time_budget=10)
    assert moved.found and 0.2 <= moved.goal_moved_m <= 0.5
    assert space.is_valid(moved.goal)[0] and "goal moved" in moved.message
    np.testing.assert_allclose(moved.waypoints[-1], moved.goal, atol=0.5 * space.resolution)
    start_in_wall = (3.0 - 0.2, 0.6, 1.0)
    from_wall = plan(space, start_in_wall, GOAL, start_tolerance=0.6, seed=1, iterations=1500, time_budget=10)
    assert from_wall.found and 0 < from_wall.start_moved_m <= 0.6 and "start moved" in from_wall.message
    np.testing.assert_allclose(from_wall.waypoints[0], from_wall.start, atol=1e-9)
    assert space.is_valid(from_wall.start)[0]


def test_z_range_keeps_the_robot_in_a_height_band(room):
    voxels, _ = room
    banded = space_of(voxels, z_range=(0.8, 1.2))
    points = np.c_[np.full(5, 1.0), np.full(5, 2.0), [0.5, 0.8, 1.0, 1.2, 1.5]]
    np.testing.assert_array_equal(banded.is_valid(points), [False, True, True, True, False])
    assert banded.bounds[0, 2] == 0.8 and banded.bounds[1, 2] == 1.2
    with pytest.raises(ValueError, match="does not meet the known space"):
        space_of(voxels, z_range=(5.0, 6.0))


def test_bad_leaves_are_refused():
    with pytest.raises(ValueError, match="finite"):
        SafeSpace([[np.nan, 0, 0]], [RES], [1.0], RES, RADIUS)
    with pytest.raises(ValueError, match="no observed space"):
        SafeSpace(np.zeros((0, 3)), [], [], RES, RADIUS)
    with pytest.raises(ValueError, match="multiple"):
        SafeSpace([[0, 0, 0]], [RES], [1.0], RES, RADIUS, resolution=0.15)


def test_dcr_plan_on_a_simulated_map(simulated_bags, tmp_path):
    from depth_completion_ros.cli import main as dcr
    from depth_completion_ros.mapping import OccupancyMap
    from depth_completion_ros.sim.planning_queries import read_query

    sim = simulated_bags["mcap"]
    assert dcr(["map", "--bag", str(sim.root), "--input", "raw64", "--out", str(tmp_path / "map")]) == 0
    # The lidar never sees within its minimum range: plan between points 2-3 m away that the scans
    # observed all round.
    sensor = read_query(sim.ground_truth, "courtyard")["start"]
    occ_map = OccupancyMap.load(tmp_path / "map" / "map.npz")
    space = SafeSpace.from_map(occ_map, 0.2, z_range=(sensor[2] - 0.1, sensor[2] + 0.1))
    start = space.nearest_valid(sensor + np.array([-2.0, -1.0, 0.0]), 1.0)
    goal = space.nearest_valid(sensor + np.array([-2.0, -3.0, 0.0]), 1.0)
    assert start is not None and goal is not None
    out = tmp_path / "plan.json"
    args = ["plan", "--map", str(tmp_path / "map"), "--start", ",".join(map(str, start)), "--goal",
            ",".join(map(str, goal)), "--robot-radius", "0.2", "--iterations", "300", "--runs", "2",
            "--z-band=-0.1,0.1", "--json", str(out), "--plot", str(tmp_path / "plan.png")]
    assert dcr(args) == 0
    report = json.loads(out.read_text())
    for key in ("found", "outcome", "length_m", "waypoints", "planning_s", "checker_build_s"):
        assert key in report
    # RRT* is a sampler: the first seed finds this path; the rate counts what the seeds found.
    assert report["found"] and (tmp_path / "plan.png").stat().st_size > 10_000
    assert report["success_rate"] == sum(o == "found" for o in report["outcomes"]) / 2
    # Independently of the checker: every voxel within the radius of the path is free in the map.
    w = np.array(report["waypoints"])
    res = occ_map.config.resolution
    ball = np.stack(np.meshgrid(*[np.arange(-4, 5)] * 3, indexing="ij"), -1).reshape(-1, 3)
    for a, b in zip(w[:-1], w[1:]):
        for p in a + np.linspace(0, 1, int(np.linalg.norm(b - a) / (0.25 * res)) + 2)[:, None] * (b - a):
            centres = (np.floor(p / res) + ball + 0.5) * res
            near = centres[np.linalg.norm(centres - p, axis=1) <= 0.2]
            assert np.all(occ_map.classify(near) == -1)
    # The named query of the ground truth starts beyond what this short bag saw.
    far = tmp_path / "far.json"
    assert dcr(["plan", "--map", str(tmp_path / "map"), "--query", "passage", "--gt", str(sim.ground_truth),
                "--time", "0.2", "--json", str(far)]) == 1
    assert json.loads(far.read_text())["outcome"] == "invalid_start"
