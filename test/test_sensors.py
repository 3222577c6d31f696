"""Sensor geometry against brute-force loops, OpenCV, scipy and hand-computed values, and on real
KITTI data (HDL-64E scans projected into the left colour camera)."""

import math

import cv2
import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from depth_completion_ros.sensors import (
    HDL_64E,
    OS1_64,
    PinholeCamera,
    PoseTrajectory,
    beam_mask,
    check_rigid,
    invert,
    make_pose,
    points_from_range_image,
    pose_from_xyz_quat,
    pose_to_xyz_quat,
    project_to_depth,
    range_image_from_organised,
    range_image_from_points,
    rings_from_scan_order,
    transform_points,
)

WIDE_LENS_D = np.array([-0.28, 0.07, 1e-3, -5e-4, 0.01])  # strong barrel distortion, plumb_bob


def _random_pose(rng) -> np.ndarray:
    return make_pose(Rotation.random(random_state=rng), rng.uniform(-1, 1, 3))


def _zbuffer_loop(points_cam, pixel_of, width, height, max_range=None, min_depth=0.1):
    """Reference z-buffer, one point at a time: the nearest point in front of the camera wins a pixel."""
    depth = np.zeros((height, width))
    for p in points_cam:
        if not np.all(np.isfinite(p)) or p[2] <= min_depth:
            continue
        if max_range is not None and math.sqrt(p @ p) > max_range:
            continue
        u, v = pixel_of(p)
        col, row = math.floor(u + 0.5), math.floor(v + 0.5)  # pixel centres at integer coordinates
        if 0 <= col < width and 0 <= row < height and (depth[row, col] == 0 or p[2] < depth[row, col]):
            depth[row, col] = p[2]
    return depth


def _pinhole_pixel(K):
    return lambda p: (K[0, 0] * p[0] / p[2] + K[0, 2], K[1, 1] * p[1] / p[2] + K[1, 2])


def _opencv_pixel(K, D):
    return lambda p: tuple(cv2.projectPoints(p.reshape(1, 3), np.zeros(3), np.zeros(3), K, D)[0].ravel())


def _cloud_in_camera(rng, n, half_fov=0.8):
    """Points around a camera's view: inside and outside the image, behind it, too near, too far, NaN."""
    z = rng.uniform(-3.0, 30.0, n)
    z[: n // 20] = rng.uniform(0.0, 0.1, n // 20)  # in front of the camera but nearer than min_depth
    xy = rng.uniform(-half_fov, half_fov, (n, 2)) * np.abs(z)[:, None]
    points = np.c_[xy, z]
    points[:5] = np.nan
    # Copies of some points pushed further along their ray: same pixel, farther, must lose.
    far = points[5:n // 4] * rng.uniform(1.05, 2.0, (n // 4 - 5, 1))
    return np.vstack([points, far])[rng.permutation(n + len(far))]


# ---------------------------------------------------------------- projection to sparse depth


@pytest.mark.parametrize("max_range", [None, 18.0])
def test_project_to_depth_matches_per_point_zbuffer(max_range):
    rng = np.random.default_rng(1)
    camera = PinholeCamera.from_intrinsics(40, 30, 30.0, 32.0, 19.3, 14.6)
    T_cam_lidar = _random_pose(rng)
    points_cam = _cloud_in_camera(rng, 4000)
    points_lidar = transform_points(invert(T_cam_lidar), points_cam)

    depth = project_to_depth(points_lidar, T_cam_lidar, camera, max_range=max_range)
    expected = _zbuffer_loop(points_cam, _pinhole_pixel(camera.K), 40, 30, max_range)

    assert depth.dtype == np.float32 and depth.shape == (30, 40)
    np.testing.assert_array_equal(depth > 0, expected > 0)
    np.testing.assert_allclose(depth, expected, rtol=1e-5)
    assert 0.5 < np.mean(depth > 0) < 1.0  # the test exercises both filled and empty pixels


def test_project_to_depth_with_plumb_bob_matches_opencv_zbuffer():
    rng = np.random.default_rng(2)
    K = np.array([[60.0, 0, 39.5], [0, 60.0, 29.5], [0, 0, 1]])
    camera = PinholeCamera(80, 60, K, WIDE_LENS_D)
    T_cam_lidar = _random_pose(rng)
    points_cam = _cloud_in_camera(rng, 3000, half_fov=0.7)
    points_lidar = transform_points(invert(T_cam_lidar), points_cam)

    depth = project_to_depth(points_lidar, T_cam_lidar, camera)
    expected = _zbuffer_loop(points_cam, _opencv_pixel(K, WIDE_LENS_D), 80, 60)

    np.testing.assert_array_equal(depth > 0, expected > 0)
    np.testing.assert_allclose(depth, expected, rtol=1e-5)


def test_project_to_depth_pixel_centres_are_integer_coordinates():
    # fx = fy = 100, principal point on pixel (2, 1) of a 5 x 3 image; all points at z = 2.
    camera = PinholeCamera.from_intrinsics(5, 3, 100.0, 100.0, 2.0, 1.0)
    z = 2.0
    at = lambda u, v, depth=z: [(u - 2.0) * depth / 100.0, (v - 1.0) * depth / 100.0, depth]  # noqa: E731
    points = np.array([
        at(2.0, 1.0),  # the principal point: centre of pixel (2, 1)
        at(-0.4, 0.0),  # left half of pixel 0 is still pixel 0
        at(-0.6, 0.0),  # beyond the left edge: dropped
        at(4.4, 2.4),  # bottom-right pixel
        at(4.6, 2.0),  # beyond the right edge: dropped
        at(1.6, 2.0, 3.0), at(1.6, 2.0, 2.5),  # same pixel (2, 2): nearer wins whatever the order
        [0.01, 0.0, -2.0],  # behind the camera
        at(0.0, 2.0, 40.0),  # beyond max_range
    ])
    depth = project_to_depth(points, np.eye(4), camera, max_range=30.0)
    expected = np.zeros((3, 5), np.float32)
    expected[1, 2] = expected[0, 0] = expected[2, 4] = 2.0
    expected[2, 2] = 2.5
    np.testing.assert_array_equal(depth, expected)


def test_project_to_depth_of_a_full_os1_scan_into_a_realsense():
    """65k points into 848 x 480: nearest-wins agrees with an np.minimum.at z-buffer."""
    rng = np.random.default_rng(3)
    ranges = rng.uniform(0.5, 40.0, (OS1_64.rings, OS1_64.columns))
    points = points_from_range_image(ranges, OS1_64).reshape(-1, 3)
    assert len(points) == 65536
    camera = PinholeCamera.from_intrinsics(848, 480, 425.0, 425.0, 423.5, 239.5)
    optical = np.array([[0.0, -1, 0], [0, 0, -1], [1, 0, 0]])  # lidar +x forward -> optical +z
    T_cam_lidar = make_pose(optical, (0.0, 0.11, -0.06))

    depth = project_to_depth(points, T_cam_lidar, camera)

    pc = transform_points(T_cam_lidar, points.astype(np.float64))
    front = pc[:, 2] > 0.1
    u = np.floor(425.0 * pc[front, 0] / pc[front, 2] + 423.5 + 0.5).astype(int)
    v = np.floor(425.0 * pc[front, 1] / pc[front, 2] + 239.5 + 0.5).astype(int)
    inside = (u >= 0) & (u < 848) & (v >= 0) & (v < 480)
    expected = np.full(848 * 480, np.inf)
    np.minimum.at(expected, v[inside] * 848 + u[inside], pc[front, 2][inside])
    expected[np.isinf(expected)] = 0
    np.testing.assert_allclose(depth.ravel(), expected, rtol=1e-5)
    assert 10_000 < np.count_nonzero(depth) < inside.sum()  # many pixels, and some got several points


# ---------------------------------------------------------------- pinhole camera


def test_distorted_projection_matches_opencv_and_undistort_inverts_it():
    rng = np.random.default_rng(4)
    camera = PinholeCamera(848, 480, [[425.0, 0, 423.5], [0, 428.0, 239.5], [0, 0, 1]], WIDE_LENS_D)
    xy = np.c_[rng.uniform(-0.9, 0.9, 2000), rng.uniform(-0.5, 0.5, 2000)]
    z = rng.uniform(0.5, 20.0, 2000)
    points = np.c_[xy * z[:, None], z]

    uv, depth = camera.project(points)
    reference, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), camera.K, camera.D)
    np.testing.assert_allclose(uv, reference.reshape(-1, 2), atol=1e-9)
    np.testing.assert_array_equal(depth, z)

    ideal = xy * [425.0, 428.0] + [423.5, 239.5]
    np.testing.assert_allclose(camera.undistort_pixels(uv), ideal, atol=1e-6)


def test_rectified_projection_uses_p_with_its_baseline_column():
    P = np.array([[721.5, 0, 609.6, 44.86], [0, 721.5, 172.9, 0.2164], [0, 0, 1, 0.002746]])
    camera = PinholeCamera(1242, 375, P[:, :3], P=P)
    X, Y, Z = 1.5, -0.4, 12.0
    uv, z = camera.project(np.array([[X, Y, Z], [X, Y, -Z]]))
    w = Z + 0.002746
    np.testing.assert_allclose(uv[0], [(721.5 * X + 609.6 * Z + 44.86) / w, (721.5 * Y + 172.9 * Z + 0.2164) / w])
    assert np.all(np.isnan(uv[1])) and z[0] == Z  # behind the camera: no pixel


def test_pixel_rays_hit_pixel_centres_and_crops_shift_the_principal_point():
    camera = PinholeCamera.from_intrinsics(64, 48, 50.0, 52.0, 31.5, 23.5)
    rays = camera.pixel_rays()
    assert rays.shape == (48, 64, 3) and np.all(rays[..., 2] == 1)
    uv, _ = camera.project(rays.reshape(-1, 3))
    u, v = np.meshgrid(np.arange(64), np.arange(48))
    np.testing.assert_allclose(uv, np.c_[u.ravel(), v.ravel()], atol=1e-9)

    crop = camera.cropped(top=8, left=10, height=20, width=30)
    assert crop.shape == (20, 30)
    points = rays[8:28, 10:40].reshape(-1, 3) * 3.0
    uv_crop, _ = crop.project(points)
    np.testing.assert_allclose(uv_crop + [10, 8], camera.project(points)[0], atol=1e-9)


@pytest.mark.parametrize("kwargs, message", [
    ({"D": np.zeros(3)}, "coefficients"),
    ({"width": 0}, "size"),
    ({"K": np.diag([-1.0, 1.0, 1.0])}, "focal"),
])
def test_camera_rejects_bad_intrinsics(kwargs, message):
    args = {"width": 4, "height": 3, "K": np.eye(3)} | kwargs
    with pytest.raises(ValueError, match=message):
        PinholeCamera(**args)


# ---------------------------------------------------------------- range images, rings, beams


def test_organised_range_image_round_trip_and_beam_directions():
    rng = np.random.default_rng(5)
    ranges = rng.uniform(0.5, 80.0, (64, 1024)).astype(np.float32)
    ranges[rng.random(ranges.shape) < 0.2] = 0.0  # no return
    xyz = points_from_range_image(ranges, OS1_64)
    assert xyz.shape == (64, 1024, 3) and xyz.dtype == np.float32
    np.testing.assert_allclose(range_image_from_organised(xyz), ranges, rtol=1e-6)
    assert np.all(xyz[ranges == 0] == 0)

    hit = ranges > 0
    rows, cols = np.nonzero(hit)
    np.testing.assert_array_equal(OS1_64.ring_from_elevation(xyz[hit]), rows)
    np.testing.assert_array_equal(OS1_64.column_of(xyz[hit]), cols)


def test_column_convention_starts_behind_and_sweeps_clockwise():
    """Column c looks at azimuth pi - 2 pi (c + 0.5) / columns: behind, left, forward, right."""
    directions = np.array([[-1.0, 1e-6, 0], [0, 1, 0], [1, -1e-6, 0], [0, -1, 0], [-1, -1e-6, 0]])
    np.testing.assert_array_equal(OS1_64.column_of(directions), [0, 256, 512, 768, 1023])
    np.testing.assert_array_equal(OS1_64.column_of(OS1_64.ray_directions()[7]), np.arange(1024))


@pytest.mark.parametrize("pass_rings", [True, False])
def test_unorganised_range_image_matches_nearest_wins_loop(pass_rings):
    """Points jittered within their beam's cell land in that cell; the nearest per cell is kept."""
    rng = np.random.default_rng(6)
    lidar = OS1_64
    n = 30_000
    ring = rng.integers(0, lidar.rings, n)
    col = rng.integers(0, lidar.columns, n)
    gap = np.min(np.abs(np.diff(lidar.elevations)))
    el = lidar.elevations[ring] + rng.uniform(-0.4, 0.4, n) * gap
    az = lidar.azimuths[col] + rng.uniform(-0.4, 0.4, n) * lidar.horizontal_resolution
    r = rng.uniform(0.5, 60.0, n)
    points = np.c_[r * np.cos(el) * np.cos(az), r * np.cos(el) * np.sin(az), r * np.sin(el)]

    image = range_image_from_points(points, lidar, ring if pass_rings else None)

    expected = np.zeros((lidar.rings, lidar.columns))
    for i in range(n):
        if expected[ring[i], col[i]] == 0 or r[i] < expected[ring[i], col[i]]:
            expected[ring[i], col[i]] = r[i]
    np.testing.assert_allclose(image, expected, rtol=1e-6)
    assert image.dtype == np.float32 and 0.3 < np.mean(image > 0) < 0.5


def test_beam_mask_keeps_every_kth_ring():
    rings = np.repeat(np.arange(64), 3)
    assert np.array_equal(np.unique(rings[beam_mask(rings, 4)]), np.arange(0, 64, 4))
    assert len(np.unique(rings[beam_mask(rings, 4)])) == 16
    assert np.array_equal(np.unique(rings[beam_mask(rings, 4, offset=1)]), np.arange(1, 64, 4))
    assert beam_mask(rings, 1).all()
    with pytest.raises(ValueError, match="keep_every"):
        beam_mask(rings, 0)


@pytest.mark.parametrize("lidar", [OS1_64, HDL_64E], ids=lambda m: m.name)
def test_ring_from_elevation_recovers_synthetic_beams(lidar):
    rng = np.random.default_rng(7)
    assert lidar.rings == 64 and np.all(np.diff(lidar.elevations) < 0)  # ring 0 is the top beam
    ring = rng.integers(0, 64, 5000)
    # Neighbouring beams are at least `gap` apart, so 0.45 gap of jitter stays nearest to its own.
    gap = np.min(np.abs(np.diff(lidar.elevations)))
    el = lidar.elevations[ring] + rng.uniform(-0.45, 0.45, 5000) * gap
    az = rng.uniform(-np.pi, np.pi, 5000)
    r = rng.uniform(1.0, 100.0, 5000)
    points = np.c_[r * np.cos(el) * np.cos(az), r * np.cos(el) * np.sin(az), r * np.sin(el)]
    np.testing.assert_array_equal(lidar.ring_from_elevation(points), ring)
    beyond = np.array([[10.0, 0, 10.0], [10.0, 0, -10.0]])  # above the top, below the bottom beam
    np.testing.assert_array_equal(lidar.ring_from_elevation(beyond), [0, 63])


def _ring_by_ring_cloud(rng, start_azimuth, direction, rings=64, per_ring=1800):
    """Rings stored one after another, each sweeping a full turn from `start_azimuth`, with dropouts
    and one ring that lost half a turn of returns (sky)."""
    chunks, labels = [], []
    for k in range(rings):
        az = start_azimuth + direction * 2 * np.pi * np.arange(per_ring) / per_ring
        keep = rng.random(per_ring) > 0.15
        keep[0] = True
        if k == 5:
            keep[per_ring // 4: 3 * per_ring // 4] = False
        el = np.deg2rad(2.0 - 0.4 * k)
        r = rng.uniform(2.0, 50.0, keep.sum())
        a = az[keep]
        chunks.append(np.c_[r * np.cos(el) * np.cos(a), r * np.cos(el) * np.sin(a), r * np.sin(el)])
        labels.append(np.full(keep.sum(), k))
    return np.vstack(chunks), np.concatenate(labels)


@pytest.mark.parametrize("start_azimuth, direction", [
    (np.pi - 1e-3, -1.0),  # Ouster-like: starts behind the sensor, clockwise
    (-np.pi + 1e-3, 1.0),  # starts behind, counter-clockwise
    (np.deg2rad(9.0), 1.0),  # KITTI: cut near the forward direction, counter-clockwise
    (np.deg2rad(-40.0), -1.0),
], ids=["behind-cw", "behind-ccw", "forward-ccw", "side-cw"])
def test_rings_from_scan_order_on_a_synthetic_ring_by_ring_cloud(start_azimuth, direction):
    points, labels = _ring_by_ring_cloud(np.random.default_rng(8), start_azimuth, direction)
    np.testing.assert_array_equal(rings_from_scan_order(points, expected_rings=64), labels)
    with pytest.raises(ValueError, match="expected 32"):
        rings_from_scan_order(points, expected_rings=32)
    with pytest.raises(ValueError, match="points"):
        rings_from_scan_order(np.zeros((0, 3)))


# ---------------------------------------------------------------- SE(3)


def test_invert_transform_points_and_quaternion_round_trip():
    rng = np.random.default_rng(9)
    T = _random_pose(rng)
    np.testing.assert_allclose(invert(T), np.linalg.inv(T), atol=1e-12)
    np.testing.assert_allclose(invert(T) @ T, np.eye(4), atol=1e-12)
    points = rng.normal(size=(50, 3))
    homogeneous = (T @ np.c_[points, np.ones(50)].T).T[:, :3]
    np.testing.assert_allclose(transform_points(T, points), homogeneous, atol=1e-12)
    assert transform_points(T, points.astype(np.float32)).dtype == np.float32
    xyz, q = pose_to_xyz_quat(T)
    np.testing.assert_allclose(pose_from_xyz_quat(xyz, q), T, atol=1e-12)
    np.testing.assert_array_equal(check_rigid(T), T)


@pytest.mark.parametrize("T, message", [
    (np.eye(3), "must be 4x4"),
    (np.where(np.eye(4) == 1, np.nan, 0.0), "NaN"),
    (np.vstack([np.eye(4)[:3], [0, 0, 1, 1]]), "last row"),
    (np.diag([1.0, 2.0, 1.0, 1.0]), "orthonormal"),
    (np.diag([1.0, 1.0, -1.0, 1.0]), "det"),  # a reflection
], ids=["shape", "nan", "last-row", "scaled", "reflection"])
def test_check_rigid_names_what_is_wrong(T, message):
    with pytest.raises(ValueError, match=f"extrinsic.*{message}"):
        check_rigid(T, "extrinsic")


def test_pose_trajectory_interpolates_slerp_and_linear_translation():
    t0, t1 = 1_000_000_000, 1_200_000_000
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    R1 = Rotation.from_rotvec(axis * np.deg2rad(100))
    T0 = make_pose(np.eye(3), (0.0, 0.0, 0.0))
    T1 = make_pose(R1, (2.0, -4.0, 1.0))
    traj = PoseTrajectory([t0, t1], [T0, T1])

    quarter = traj.at(t0 + 50_000_000)
    # Slerp from the identity at a quarter: a quarter of the angle about the same axis.
    np.testing.assert_allclose(quarter[:3, :3], Rotation.from_rotvec(axis * np.deg2rad(25)).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(quarter[:3, 3], [0.5, -1.0, 0.25], atol=1e-12)
    np.testing.assert_allclose(traj.at(t1), T1, atol=1e-12)
    np.testing.assert_array_equal(traj.at(np.array([t0, t1, t0])).shape, (3, 4, 4))
    assert traj.covers(t1) and not traj.covers(t1 + 1) and len(traj) == 2
    for outside in (t0 - 1, t1 + 1, np.array([t0, t1 + 5])):
        with pytest.raises(ValueError, match="outside trajectory"):
            traj.at(outside)


def test_pose_trajectory_midpoint_between_general_rotations_is_the_geodesic_midpoint():
    rng = np.random.default_rng(10)
    R0, R1 = Rotation.random(2, random_state=rng)
    traj = PoseTrajectory([0, 10, 20], [make_pose(R0, (0, 0, 0)), make_pose(R1, (1, 1, 1)), make_pose(R0, (3, 1, 1))])
    middle = R0 * Rotation.from_rotvec(0.5 * (R0.inv() * R1).as_rotvec())  # geodesic midpoint
    np.testing.assert_allclose(traj.at(5)[:3, :3], middle.as_matrix(), atol=1e-12)
    np.testing.assert_allclose(traj.at(15)[:3, 3], [2.0, 1.0, 1.0], atol=1e-12)


def test_pose_trajectory_rejects_bad_input():
    with pytest.raises(ValueError, match="strictly increasing"):
        PoseTrajectory([0, 0], np.tile(np.eye(4), (2, 1, 1)))
    with pytest.raises(ValueError, match="N stamps"):
        PoseTrajectory([0, 1, 2], np.tile(np.eye(4), (2, 1, 1)))
    with pytest.raises(ValueError, match="at least one"):
        PoseTrajectory([], np.zeros((0, 4, 4)))
    single = PoseTrajectory([7], [make_pose(np.eye(3), (1, 2, 3))])
    np.testing.assert_array_equal(single.at(7)[:3, 3], [1, 2, 3])


# ---------------------------------------------------------------- real data: KITTI raw HDL-64E


@pytest.fixture(scope="module")
def kitti(kitti_sample_dir):
    from depth_completion_ros.completion.kitti_sample import KittiSample

    return KittiSample(kitti_sample_dir)


def test_kitti_scans_recover_64_rings_with_ring_0_on_top(kitti):
    assert len(kitti) == 40  # the sample holds 40 consecutive frames (4 s at 10 Hz)
    for i in range(len(kitti)):
        points = kitti.scan(i)[:, :3]
        rings = rings_from_scan_order(points, expected_rings=64)
        assert np.all(np.diff(rings) >= 0)
        elevation = np.degrees(np.arctan2(points[:, 2], np.hypot(points[:, 0], points[:, 1])))
        median = np.array([np.median(elevation[rings == k]) for k in range(64)])
        # Ring 0 is the top beam, ring 63 the bottom one; elevation falls ring by ring (up to
        # parallax of the near returns that dominate some rings).
        assert np.argmax(median) == 0 and np.argmin(median) == 63
        assert np.mean(np.diff(median) < 0) >= 0.95
        assert median[0] > 1.5 and median[63] < -20


def test_kitti_projection_into_image_02_is_dense_where_the_lidar_sees(kitti, kitti_sample_dir):
    # The published chain, written out from calib.yaml: [u w, v w, w] = P_rect_02 R_rect_00 T_cam0_velo X.
    calib = yaml.safe_load((kitti_sample_dir / "calib.yaml").read_text())
    R_rect = np.eye(4)
    R_rect[:3, :3] = np.reshape(calib["R_rect_00"], (3, 3))
    chain = np.reshape(calib["P_rect_02"], (3, 4)) @ R_rect @ np.reshape(calib["T_cam0_velo"], (4, 4))
    width, height = calib["image_size"]
    assert kitti.camera.shape == (height, width) == (375, 1242)
    for i in range(len(kitti)):
        points = kitti.scan(i)[:, :3]
        h = (chain @ np.c_[points, np.ones(len(points))].T).T
        # Leave out the few points within 1e-3 px of a pixel border: float32 rounding may put them
        # on either side.
        with np.errstate(divide="ignore", invalid="ignore"):
            offset = np.mod(h[:, :2] / h[:, 2:] + 0.5, 1.0)
        clear = np.all((offset > 1e-3) & (offset < 1 - 1e-3), axis=1)
        points, h = points[clear], h[clear]
        depth = project_to_depth(points, kitti.T_cam_lidar, kitti.camera)

        front = h[:, 2] > 0.1
        u = np.floor(h[front, 0] / h[front, 2] + 0.5).astype(int)
        v = np.floor(h[front, 1] / h[front, 2] + 0.5).astype(int)
        inside = (u >= 0) & (u < width) & (v >= 0) & (v < height)
        expected = np.full(width * height, np.inf)
        np.minimum.at(expected, v[inside] * width + u[inside], h[front, 2][inside])
        expected[np.isinf(expected)] = 0
        # w is the depth of camera 2, 2.7 mm (P_rect_02's Tz) beyond the rectified camera-0 depth.
        np.testing.assert_allclose(depth.ravel(), expected, atol=3e-3)

        filled = depth > 0
        assert 0.02 < filled.mean() < 0.05  # about 3 % of the pixels overall
        # The HDL-64E looks at most ~2 degrees up: the top rows are nearly empty, the road is dense.
        top, bottom = filled[:90].mean(), filled[200:].mean()
        assert top < 0.005 and bottom > 0.04 and bottom > 20 * top
        assert 3.0 < np.median(depth[filled]) < 40.0


def test_pose_buffer_takes_a_repeated_stamp_as_a_duplicate_and_an_earlier_one_as_a_restart():
    from depth_completion_ros.sensors.se3 import PoseBuffer

    buffer, pose = PoseBuffer(), np.eye(4)
    assert [buffer.offer(s, pose) for s in (10, 20, 20, 30)] == ["appended", "appended", "duplicate", "appended"]
    assert len(buffer) == 3 and buffer.offer(5, pose) == "restarted" and len(buffer) == 1 and buffer.latest_ns == 5
