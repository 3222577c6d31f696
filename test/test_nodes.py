"""Nodes in-process, over the real DDS on an isolated domain: crafted inputs in, outputs checked."""

from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import yaml

from test_planning import GOAL, START, as_leaves, brute_force_path_ok, room_voxels

rclpy = pytest.importorskip("rclpy")


def test_planner_node_serves_paths_on_the_latched_map(ros, spin_until):
    from nav_msgs.msg import Odometry, Path
    from nav_msgs.srv import GetPlan
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2

    from depth_completion_ros.msgs import RclpyTypes, leaves_to_cloud, matrix_to_odometry, matrix_to_pose_stamped
    from depth_completion_ros.nodes.common import LATCHED_QOS
    from depth_completion_ros.nodes.rrt_star_planner import RrtStarPlanner

    types = RclpyTypes()
    planner = RrtStarPlanner(context=ros, parameter_overrides=[Parameter("iterations", value=1500),
                                                               Parameter("time_budget", value=10.0),
                                                               Parameter("odometry_topic", value="/robot/odom")])
    tester = rclpy.create_node("planner_tester", context=ros)
    executor = SingleThreadedExecutor(context=ros)
    executor.add_node(planner)
    executor.add_node(tester)
    maps = tester.create_publisher(PointCloud2, "map_voxels", LATCHED_QOS)
    odom = tester.create_publisher(Odometry, "/robot/odom", 5)  # the rig's odometry topic, as the planner is told
    paths = []
    tester.create_subscription(Path, "planned_path", paths.append, LATCHED_QOS)
    client = tester.create_client(GetPlan, "plan_path")

    def publish_map(voxels, stamp_ns):
        previous = planner.map_stamp_ns
        maps.publish(leaves_to_cloud(*as_leaves(voxels), "map", stamp_ns, types))
        spin_until(executor, lambda: planner.map_stamp_ns not in (None, previous))

    def request(start=START, goal=GOAL, frame="map", tolerance=0.0):
        req = GetPlan.Request()
        pose = np.eye(4)
        pose[:3, 3] = start
        req.start = matrix_to_pose_stamped(pose, frame, 0, types)
        pose[:3, 3] = goal
        req.goal = matrix_to_pose_stamped(pose, "map", 0, types)
        req.tolerance = tolerance
        future = client.call_async(req)
        spin_until(executor, future.done)
        return np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in future.result().plan.poses])

    try:
        spin_until(executor, lambda: client.service_is_ready())
        assert len(request()) == 0  # no map yet: an empty plan
        voxels = room_voxels()
        publish_map(voxels, 1)
        waypoints = request()
        assert len(waypoints) > 2 and brute_force_path_ok(voxels, waypoints)
        np.testing.assert_allclose(waypoints[0], START, atol=1e-6)
        spin_until(executor, lambda: len(paths) == 1)
        assert len(paths[0].poses) == len(waypoints) and paths[0].header.frame_id == "map"

        # A malformed map is rejected and counted; the checker it had stays.
        bad = leaves_to_cloud(*as_leaves(voxels), "map", 2, types)
        bad.fields = bad.fields[:3]
        maps.publish(bad)
        spin_until(executor, lambda: planner.diagnostics.counts["malformed_map_voxels"] == 1)
        assert planner.map_stamp_ns == 1 and len(request()) > 2

        # An empty start frame plans from the latest odometry; another frame is refused.
        assert len(request(frame="")) == 0
        pose = np.eye(4)
        pose[:3, 3] = START
        odom.publish(matrix_to_odometry(pose, "map", "base_link", 3, types))
        spin_until(executor, lambda: planner.robot_pose is not None)
        assert len(request(start=(9, 9, 9), frame="")) > 2
        assert len(request(frame="odom")) == 0

        # The same gap left unknown: no path, and the node says so with an empty plan.
        publish_map(room_voxels(gap="unknown"), 4)
        assert len(request()) == 0 and planner.diagnostics.counts["plans_no_path"] == 1
    finally:
        executor.shutdown()
        planner.destroy_node()
        tester.destroy_node()


# ---------------------------------------------------------------------------------------------
# Crafted sensors: a small camera looking along the lidar's +x, and an organised 64-ring scan of a
# wavy surface 3-5 m ahead, with a few returns missing.
MS = 1_000_000
T0 = 1_700_000_000 * 10**9
LIDAR_TOPIC = "/points"


def direct_lidar():
    """A mapper's parameters for taking every scan the test publishes on LIDAR_TOPIC."""
    from rclpy.parameter import Parameter

    return [Parameter("lidar_topic", value=LIDAR_TOPIC), Parameter("every_nth_scan", value=1)]


def small_camera():
    from depth_completion_ros.sensors.camera import PinholeCamera

    return PinholeCamera.from_intrinsics(64, 48, 40.0, 40.0, 31.5, 23.5, frame_id="cam_optical")


def front_extrinsics():
    from depth_completion_ros.sim.rigs import get_rig

    return get_rig("ncd").cameras[0].T_lidar_cam


def crafted_scan(columns=48):
    from depth_completion_ros.msgs import OUSTER_POINT_DTYPE
    from depth_completion_ros.sensors.lidar import OS1_64

    elevation = np.deg2rad(OS1_64.elevations)[:, None]
    azimuth = np.deg2rad(np.linspace(-40, 40, columns))[None, :]
    rng = 4.0 + 0.8 * np.sin(3 * azimuth) * np.cos(5 * elevation)
    points = np.zeros((64, columns), OUSTER_POINT_DTYPE)
    points["x"] = rng * np.cos(elevation) * np.cos(azimuth)
    points["y"] = rng * np.cos(elevation) * np.sin(azimuth)
    points["z"] = rng * np.sin(elevation)
    points["ring"] = np.arange(64)[:, None]
    points[5:9, 10:14] = 0  # no returns
    return points


def moving_pose(t_ns):
    pose = np.eye(4)
    pose[:3, 3] = (1.0 * (t_ns - T0) * 1e-9, 0.0, 0.0)  # 1 m/s along x
    return pose


@contextmanager
def graph(ros, *nodes):
    """An executor spinning `nodes` with a tester node beside them; everything destroyed afterwards."""
    from rclpy.executors import SingleThreadedExecutor

    tester = rclpy.create_node("tester", context=ros)
    executor = SingleThreadedExecutor(context=ros)
    for node in (*nodes, tester):
        executor.add_node(node)
    try:
        yield tester, executor
    finally:
        executor.shutdown()
        for node in nodes:
            node.destroy_node()
        tester.destroy_node()


def inbox(tester, msg_type, topic, qos=10):
    received = []
    tester.create_subscription(msg_type, topic, received.append, qos)
    return received


def test_sync_node_projects_the_kept_beams_with_the_motion_between_scan_and_image(ros, spin_until):
    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import CameraInfo, Image, PointCloud2

    from depth_completion_ros.msgs import (RclpyTypes, array_to_cloud, array_to_image, camera_to_camera_info,
                                           image_to_array, matrix_to_odometry)
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.lidar_camera_sync import LidarCameraSync
    from depth_completion_ros.sensors.projection import project_to_depth
    from depth_completion_ros.sensors.se3 import invert

    types, camera = RclpyTypes(), small_camera()
    node = LidarCameraSync(context=ros, parameter_overrides=[
        Parameter("lidar_topic", value="/points"), Parameter("odometry_topic", value="/odom"),
        Parameter("camera_namespaces", value=["/front"]),
        Parameter("camera_extrinsics", value=front_extrinsics().reshape(-1).tolist())])
    with graph(ros, node) as (tester, executor):
        scans = tester.create_publisher(PointCloud2, "/points", 10)
        images = tester.create_publisher(Image, "/front/image_rect_raw", 10)
        infos = tester.create_publisher(CameraInfo, "/front/camera_info", 10)
        odom = tester.create_publisher(Odometry, "/odom", 100)
        sparse, synced = (inbox(tester, Image, t) for t in ("/front/sparse_depth", "/front/image_sync"))
        spin_until(executor, lambda: all(p.get_subscription_count() for p in (scans, images, infos, odom)))
        image = (np.arange(48 * 64) % 251).astype(np.uint8).reshape(48, 64)

        def frame(scan_ns, image_ns, scan=None, image_msg=None):
            scans.publish(array_to_cloud(crafted_scan() if scan is None else scan, "os1_lidar", scan_ns, types))
            scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", scan_ns + 100 * MS, types))  # skipped
            images.publish(image_msg or array_to_image(image, "mono8", "cam_optical", image_ns, types))

        # An image before any camera_info: refused and counted.
        frame(T0 + 10 * MS, T0 + 14 * MS)
        spin_until(executor, lambda: node.diagnostics.counts["malformed_no_camera_info"] == 1)
        infos.publish(camera_to_camera_info(camera, T0, types))
        for t in range(0, 1000, 20):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: node.poses.latest_ns == T0 + 980 * MS)
        frame(T0 + 210 * MS, T0 + 224 * MS)
        spin_until(executor, lambda: len(sparse) == 1 and len(synced) == 1)
        late = inbox(tester, Image, "/front/sparse_depth", RELAY_QOS)  # a completion node matching late
        spin_until(executor, lambda: len(late) == 1)
        assert late[0].header.stamp == sparse[0].header.stamp

        # Every other scan, 16 of 64 rings, and the core projection with the 14 ms of motion.
        assert node.diagnostics.counts["scans_in"] == 4 and node.diagnostics.counts["scans_kept"] == 2
        expected_points = crafted_scan().reshape(-1)
        expected_points = expected_points[(expected_points["ring"] % 4 == 0) & (expected_points["x"] != 0)]
        xyz = np.stack([expected_points[k] for k in "xyz"], axis=1)
        T_cam_lidar = invert(front_extrinsics()) @ invert(moving_pose(T0 + 224 * MS)) @ moving_pose(T0 + 210 * MS)
        expected = project_to_depth(xyz, T_cam_lidar, camera, max_range=50.0)
        got = image_to_array(sparse[0], "32FC1")
        assert sparse[0].header.stamp == synced[0].header.stamp and sparse[0].header.frame_id == "cam_optical"
        assert (expected > 0).sum() > 40
        np.testing.assert_allclose(got, expected, atol=1e-5)
        assert np.array_equal(got > 0, expected > 0)
        np.testing.assert_array_equal(image_to_array(synced[0], "mono8"), image)

        # Bad input is counted, once logged, and skipped.
        nan_scan = crafted_scan()
        for k in "xyz":
            nan_scan[k] = np.nan
        frame(T0 + 410 * MS, T0 + 414 * MS, scan=nan_scan)
        frame(T0 + 610 * MS, T0 + 614 * MS,
              image_msg=array_to_image(np.zeros((48, 64, 3), np.uint8), "rgb8", "cam_optical", T0 + 614 * MS, types))
        frame(T0 + 810 * MS, T0 + 814 * MS,
              image_msg=array_to_image(np.zeros((24, 32), np.uint8), "mono8", "cam_optical", T0 + 814 * MS, types))
        counts = node.diagnostics.counts
        spin_until(executor, lambda: counts["malformed_cloud"] == 1 and counts["malformed_image_encoding"] == 1
                   and counts["malformed_image_size"] == 1)
        # A bag that loops: stamps go back, the synchronisers start afresh, and good input works again.
        frame(T0 + 10 * MS, T0 + 14 * MS)
        spin_until(executor, lambda: counts["malformed_stamp_backwards"] == 1 and len(sparse) == 2)
        assert counts["pairs_without_motion_compensation"] == 1  # only the first, before any odometry


def random_completion_frame(seed: int):
    """A 64 x 48 grey image and sparse depth (5 % of the pixels, 2-8 m) for the completion node."""
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 255, (48, 64), dtype=np.uint8)
    sparse = np.where(rng.random((48, 64)) < 0.05, rng.uniform(2, 8, (48, 64)), 0).astype(np.float32)
    return image, sparse


def completion_input(tester, executor, spin_until, namespaces):
    """publish(ns, stamp, image, sparse, encoding) of the completion node's input pairs, once it listens."""
    from sensor_msgs.msg import Image

    from depth_completion_ros.msgs import RclpyTypes, array_to_image
    from depth_completion_ros.nodes.common import RELAY_QOS

    types = RclpyTypes()
    pubs = {(ns, kind): tester.create_publisher(Image, f"{ns}/{kind}", RELAY_QOS)
            for ns in namespaces for kind in ("image_sync", "sparse_depth")}
    spin_until(executor, lambda: all(p.get_subscription_count() for p in pubs.values()))

    def publish(ns, stamp, image, sparse, encoding="mono8"):
        pubs[(ns, "sparse_depth")].publish(array_to_image(sparse, "32FC1", "cam", stamp, types))
        pubs[(ns, "image_sync")].publish(array_to_image(image, encoding, "cam", stamp, types))

    return publish


def test_completion_node_completes_every_camera_and_counts_what_it_drops(ros, spin_until, torch_one_thread):
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import Image

    from depth_completion_ros.completion.inference import DepthCompleter
    from depth_completion_ros.msgs import image_to_array
    from depth_completion_ros.nodes.depth_completion import DepthCompletion
    from depth_completion_ros.pipeline import trusted_pixels

    node = DepthCompletion(context=ros, parameter_overrides=[Parameter("camera_namespaces", value=["/a", "/b"]),
                                                            Parameter("device", value="cpu"), Parameter("workers", value=2)])
    image, sparse = random_completion_frame(0)
    with graph(ros, node) as (tester, executor):
        outs = {(ns, kind): inbox(tester, Image, f"{ns}/{kind}") for ns in ("/a", "/b") for kind in ("depth", "depth_uncertainty")}
        publish = completion_input(tester, executor, spin_until, ("/a", "/b"))

        def send(ns, stamp, img=image, encoding="mono8"):
            publish(ns, stamp, img, sparse, encoding)

        send("/a", T0)
        send("/b", T0)
        spin_until(executor, lambda: all(len(o) == 1 for o in outs.values()))
        depth, sigma = (image_to_array(outs[("/b", k)][0], "32FC1") for k in ("depth", "depth_uncertainty"))
        expected_depth, expected_sigma = DepthCompleter("default", device="cpu").complete(image, sparse)
        assert depth.shape == (48, 64) and np.all(sigma > 0)
        np.testing.assert_allclose(depth[sparse == 0], expected_depth[sparse == 0], rtol=1e-4, atol=1e-4)
        # The lidar's returns come back as measured; where the completion is not trusted (extrapolated,
        # or on a depth edge), sigma is infinite.
        measured = sparse > 0
        np.testing.assert_array_equal(depth[measured], sparse[measured])
        np.testing.assert_allclose(sigma[measured], np.clip(0.052 * sparse[measured], 0.06, 0.2), rtol=1e-6)
        trusted = trusted_pixels(expected_depth, sparse) & ~measured
        assert 0 < trusted.sum() < trusted.size and np.all(np.isinf(sigma[~trusted & ~measured]))
        np.testing.assert_allclose(sigma[trusted], expected_sigma[trusted], rtol=1e-4, atol=1e-4)
        assert node.diagnostics.counts["completed"] == 2 and outs[("/a", "depth")][0].header.stamp.sec == T0 // 10**9

        # A burst faster than the network: the newest is completed, the rest dropped and counted.
        for k in range(1, 9):
            send("/a", T0 + k * 100 * MS)
        counts = node.diagnostics.counts
        spin_until(executor, lambda: counts["completed"] + counts["dropped"] == 10 and not node.newest
                   and len(outs[("/a", "depth")]) == counts["completed"] - 1)
        assert counts["dropped"] >= 1 and outs[("/a", "depth")][-1].header.stamp.nanosec == 800 * MS % 10**9

        # Bad input (a colour image, sizes that disagree) is refused; good input still works.
        send("/b", T0 + 5 * MS, img=np.zeros((48, 64, 3), np.uint8), encoding="rgb8")
        send("/b", T0 + 6 * MS, img=np.zeros((24, 32), np.uint8))
        spin_until(executor, lambda: counts["malformed_image_sync"] == 1 and counts["malformed_size"] == 1)
        before = len(outs[("/b", "depth")])
        send("/b", T0 + 7 * MS)
        spin_until(executor, lambda: len(outs[("/b", "depth")]) == before + 1)


def voxel_set(points, resolution=0.065):
    return set(map(tuple, np.floor(np.asarray(points) / resolution).astype(np.int64).tolist()))


def call(executor, spin_until, client, request):
    spin_until(executor, client.service_is_ready)
    future = client.call_async(request)
    spin_until(executor, future.done)
    return future.result()


@pytest.mark.parametrize("input_kind", ["raw16", "completed", "sparse16", "completed_only"])
def test_mapper_node_fuses_like_the_core_and_publishes_octomap_style_topics(ros, spin_until, tmp_path, input_kind):
    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import CameraInfo, Image, PointCloud2
    from std_msgs.msg import Header
    from std_srvs.srv import Empty, Trigger
    from visualization_msgs.msg import MarkerArray

    from depth_completion_ros.bagio.frames import scan_arrays
    from depth_completion_ros.mapping import MapConfig, OccupancyMap
    from depth_completion_ros.msgs import (RclpyTypes, array_to_cloud, array_to_image, camera_to_camera_info,
                                           cloud_to_array, cloud_to_leaves, matrix_to_odometry)
    from depth_completion_ros.nodes.common import LATCHED_QOS, RELAY_QOS
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper
    from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline
    from depth_completion_ros.sensors.lidar import OS1_64

    types, camera = RclpyTypes(), small_camera()
    node = OccupancyMapper(context=ros, parameter_overrides=[
        Parameter("input", value=input_kind), Parameter("odometry_topic", value="/odom"), *direct_lidar(),
        Parameter("camera_namespaces", value=["/front"]), Parameter("publish_period", value=0.2),
        Parameter("camera_extrinsics", value=front_extrinsics().reshape(-1).tolist()),
        Parameter("camera_timeout", value=1.0), Parameter("publish_free_cells", value=True),
        Parameter("map_dir", value=str(tmp_path / "saved"))])
    core = ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig(input_kind))
    depth = np.full((48, 64), 4.5, np.float32)
    sigma = np.full((48, 64), 0.05, np.float32)
    completing = input_kind in ("completed", "completed_only")
    projected = [(camera, front_extrinsics())] if input_kind == "sparse16" else []  # the paper's protocol
    with graph(ros, node) as (tester, executor):
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        odom = tester.create_publisher(Odometry, "/odom", 100)
        infos = tester.create_publisher(CameraInfo, "/front/camera_info", 10)
        depths = tester.create_publisher(Image, "/front/depth", RELAY_QOS)
        sigmas = tester.create_publisher(Image, "/front/depth_uncertainty", RELAY_QOS)
        integrated = inbox(tester, Header, "integrated")
        outs = {name: inbox(tester, kind, name, LATCHED_QOS) for name, kind in (
            ("occupied_cells", PointCloud2), ("map_voxels", PointCloud2), ("occupied_cells_vis_array", MarkerArray),
            ("free_cells_vis_array", MarkerArray))}
        updates = inbox(tester, PointCloud2, "map_voxels_updates", RELAY_QOS)
        publishers = (scans, odom) + ((infos, depths, sigmas) if completing else (infos,) if projected else ())
        spin_until(executor, lambda: all(p.get_subscription_count() for p in publishers))
        counts = node.diagnostics.counts

        # A scan before any odometry waits for its pose, then is dropped as having none.
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 - 500 * MS, types))
        spin_until(executor, lambda: counts["malformed_no_pose"] == 1)
        infos.publish(camera_to_camera_info(camera, T0, types))
        for t in range(0, 1000, 20):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: node.poses.latest_ns == T0 + 980 * MS)

        scan_ns, image_ns = T0 + 100 * MS, T0 + 104 * MS
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", scan_ns, types))
        core.integrate_scan(*scan_arrays(array_to_cloud(crafted_scan(), "os1_lidar", scan_ns, types)), moving_pose(scan_ns),
                            projected)
        if completing:
            depths.publish(array_to_image(depth, "32FC1", "cam_optical", image_ns, types))
            sigmas.publish(array_to_image(sigma, "32FC1", "cam_optical", image_ns, types))
            core.fuse_completion(depth, sigma, camera, moving_pose(image_ns) @ front_extrinsics())
        spin_until(executor, lambda: len(integrated) == 1)
        assert integrated[0].frame_id == "map" and integrated[0].stamp.nanosec == 100 * MS
        assert counts["views_fused"] + counts["views_projected"] == (0 if input_kind == "raw16" else 1)
        np.testing.assert_array_equal(node.pipeline.map.occupied_voxels(), core.map.occupied_voxels())
        assert counts["map_mb"] == round(core.map.memory_bytes() / 1e6) and counts["map_version"] == 1

        # The latched topics: occupied voxel centres, every known leaf (free cubes merged), one CUBE_LIST per depth.
        spin_until(executor, lambda: all(len(o) for o in outs.values()))
        cells = cloud_to_array(outs["occupied_cells"][-1])
        assert voxel_set(np.stack([cells[k] for k in "xyz"], 1)) == voxel_set(core.map.occupied_voxels())
        centres, sizes, log_odds = cloud_to_leaves(outs["map_voxels"][-1])
        expected = core.map.leaves(merge_free=True)
        np.testing.assert_allclose(centres, expected[0], atol=1e-5)
        np.testing.assert_allclose(sizes, expected[1], rtol=1e-6)
        np.testing.assert_array_equal(log_odds, expected[2])
        markers = outs["occupied_cells_vis_array"][-1].markers
        assert [m.id for m in markers] == list(range(11)) and {m.ns for m in markers} == {"map"}
        assert {m.type for m in markers} == {6} and markers[10].scale.x == pytest.approx(0.065)
        assert markers[0].scale.x == pytest.approx(0.065 * 1024)
        assert sum(len(m.points) for m in markers) == int((expected[2] > 0).sum())
        assert all((m.action == 0) == (len(m.points) > 0) and len(m.colors) == len(m.points) for m in markers)
        assert sum(len(m.points) for m in outs["free_cells_vis_array"][-1].markers) == int((expected[2] < 0).sum())

        # Bad clouds are counted and skipped: the map stays as it was.
        nan_scan = crafted_scan()
        nan_scan["x"] = np.nan
        scans.publish(array_to_cloud(nan_scan, "os1_lidar", T0 + 300 * MS, types))
        no_xyz = np.zeros(10, [("intensity", "<f4")])
        scans.publish(array_to_cloud(no_xyz, "os1_lidar", T0 + 310 * MS, types))
        spin_until(executor, lambda: counts["malformed_cloud"] == 2)
        if completing:  # a sigma image of the wrong size is refused
            depths.publish(array_to_image(depth, "32FC1", "cam_optical", T0 + 504 * MS, types))
            sigmas.publish(array_to_image(sigma[:10], "32FC1", "cam_optical", T0 + 504 * MS, types))
            spin_until(executor, lambda: counts["malformed_depth"] == 1)
        # No completed depth comes (the completion node is down): the scan is fused alone after the timeout.
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 500 * MS, types))
        spin_until(executor, lambda: len(integrated) == 2)
        core.integrate_scan(*scan_arrays(array_to_cloud(crafted_scan(), "os1_lidar", 0, types)), moving_pose(T0 + 500 * MS),
                            projected)
        np.testing.assert_array_equal(node.pipeline.map.occupied_voxels(), core.map.occupied_voxels())
        for ours, theirs in zip(node.pipeline.map.leaves(), core.map.leaves()):
            np.testing.assert_array_equal(ours, theirs)
        assert counts["scans_without_cameras"] == (1 if completing else 0)
        # The first full map and every update since rebuild the newest full map, leaf for leaf.
        assert_updates_rebuild_the_map(executor, spin_until, node, outs["map_voxels"], updates)

        # ~/save_map writes a map file and a mesh; ~/reset empties the map, and that is published.
        saver = tester.create_client(Trigger, "/occupancy_mapper/save_map")
        answer = call(executor, spin_until, saver, Trigger.Request())
        assert answer.success, answer.message
        saved = OccupancyMap.load(tmp_path / "saved" / "map.npz")
        np.testing.assert_array_equal(saved.occupied_voxels(), core.map.occupied_voxels())
        assert (tmp_path / "saved" / "mesh.ply").stat().st_size > 0
        call(executor, spin_until, tester.create_client(Empty, "/occupancy_mapper/reset"), Empty.Request())
        spin_until(executor, lambda: len(cloud_to_leaves(outs["map_voxels"][-1])[1]) == 0)
        assert node.pipeline.map.free_volume() == 0
        assert_updates_rebuild_the_map(executor, spin_until, node, outs["map_voxels"], updates)


def assert_updates_rebuild_the_map(executor, spin_until, mapper, fulls, updates):
    """MapVoxelsAssembler on the first map_voxels and every map_voxels_updates since holds the
    newest map_voxels, once the mapper has published its current map."""
    from depth_completion_ros.msgs import cloud_to_leaves, stamp_to_ns
    from depth_completion_ros.msgs.map_voxels import MapVoxelsAssembler, cloud_to_update, split_to_tiles

    def received_newest():  # the mapper's newest publication, of both topics, has reached the inboxes
        newest_ns = mapper.diagnostics.counts.get("map_voxels_stamp_ns")
        return (mapper.published.get("map_voxels_updates") == mapper.version and fulls and updates
                and stamp_to_ns(fulls[-1].header.stamp) == newest_ns == stamp_to_ns(updates[-1].header.stamp))

    spin_until(executor, received_newest)
    assert len(updates) >= 2 and len(fulls) >= 2, "an update after the first map"
    assembler = MapVoxelsAssembler()
    for update in updates[:1]:  # an update that comes before any full map waits for it
        assembler.update(*cloud_to_update(update), stamp_to_ns(update.header.stamp))
    assembler.full(*cloud_to_leaves(fulls[0]), stamp_to_ns(fulls[0].header.stamp))
    for update in updates[1:]:
        assembler.update(*cloud_to_update(update), stamp_to_ns(update.header.stamp))
    assert assembler.stamp_ns == stamp_to_ns(fulls[-1].header.stamp)

    def canonical(leaves):
        c, s, v = split_to_tiles(*leaves, mapper.map_diff.tile)
        order = np.lexsort((s, c[:, 2], c[:, 1], c[:, 0]))
        return np.round(c[order], 4), s[order], v[order]

    for ours, theirs in zip(canonical(assembler.leaves()), canonical(cloud_to_leaves(fulls[-1]))):
        np.testing.assert_array_equal(ours, theirs)


def test_a_float_parameter_takes_an_integer_and_refuses_a_string(ros):
    """`-p rebuild_share:=1` or `publish_period: 1` in a file reach the node as integers, which ROS
    would refuse for a float parameter: the node takes them as floats, and names a wrong one."""
    from rclpy.parameter import Parameter

    from depth_completion_ros.nodes.rrt_star_planner import RrtStarPlanner

    planner = RrtStarPlanner(context=ros, parameter_overrides=[Parameter("rebuild_share", value=1),
                                                               Parameter("time_budget", value=2)])
    try:
        assert planner.p["rebuild_share"] == 1.0 and isinstance(planner.p["rebuild_share"], float)
        assert planner.p["time_budget"] == 2.0 and isinstance(planner.p["time_budget"], float)
    finally:
        planner.destroy_node()
    with pytest.raises(ValueError, match="parameter map_wait must be a number, got 'soon'"):
        RrtStarPlanner(context=ros, parameter_overrides=[Parameter("map_wait", value="soon")])


def test_spin_forever_logs_a_failed_callback_and_goes_on_but_ends_quietly_at_shutdown(ros, capfd):
    """A callback that raises is logged and the node spins on; one that fails because the context was
    shut down under it (Ctrl-C, the launcher's SIGINT) ends the spin without a spurious error."""
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor

    from depth_completion_ros.nodes.common import spin_forever

    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node("spin_forever_test", context=context)
    calls = []

    def tick():
        calls.append(len(calls) + 1)
        if len(calls) == 3:
            rclpy.shutdown(context=context)
        raise RuntimeError(f"failure {len(calls)}")

    node.create_timer(0.01, tick)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    spin_forever(executor, node)
    err = capfd.readouterr().err
    assert calls == [1, 2, 3]
    assert "a callback failed and was skipped: failure 1" in err and "skipped: failure 2" in err
    assert "failure 3" not in err
    node.destroy_node()


def test_the_same_pose_twice_is_a_duplicate_not_a_restart(ros, spin_until):
    """Two sources of one trajectory (a bag's odometry and its poses CSV) send each pose twice: the
    mapper and the sync node keep their poses and the mapper still fuses the scan."""
    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, matrix_to_odometry
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.lidar_camera_sync import LidarCameraSync
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper

    types = RclpyTypes()
    rig = [Parameter("input", value="raw16"), Parameter("odometry_topic", value="/odom")]
    mapper = OccupancyMapper(context=ros, parameter_overrides=[*rig, *direct_lidar()])
    sync = LidarCameraSync(context=ros, parameter_overrides=rig)
    with graph(ros, mapper, sync) as (tester, executor):
        odom = tester.create_publisher(Odometry, "/odom", 100)
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        integrated = inbox(tester, Header, "integrated", RELAY_QOS)
        spin_until(executor, lambda: odom.get_subscription_count() == 2 and scans.get_subscription_count() == 1)
        for t in range(0, 400, 20):
            for _ in range(2):
                odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: mapper.diagnostics.counts["odometry_duplicates"] == 20
                   and sync.diagnostics.counts["odometry_duplicates"] == 20)
        assert len(mapper.poses) == len(sync.poses) == 20 and "malformed_odometry_backwards" not in mapper.diagnostics.counts
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 200 * MS, types))
        spin_until(executor, lambda: len(integrated) == 1)
        assert mapper.diagnostics.counts["scans_fused"] == 1


def test_a_scan_fused_more_than_a_lidar_period_after_it_came_is_counted_late(ros, spin_until):
    """The mapper counts a scan that reached the map more than a lidar period (the stamps of it and the
    scan before) after it came: held up here by a reader holding the map."""
    import time

    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2

    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, matrix_to_odometry
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper

    types = RclpyTypes()
    mapper = OccupancyMapper(context=ros, parameter_overrides=[Parameter("input", value="raw16"),
                                                               Parameter("odometry_topic", value="/odom"), *direct_lidar()])
    with graph(ros, mapper) as (tester, executor):
        odom = tester.create_publisher(Odometry, "/odom", 100)
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        spin_until(executor, lambda: odom.get_subscription_count() == 1 and scans.get_subscription_count() == 1)
        for t in range(0, 2400, 40):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: len(mapper.poses) == 60)
        counts = mapper.diagnostics.counts
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 200 * MS, types))
        spin_until(executor, lambda: counts["scans_fused"] == 1)
        with mapper.map_lock:  # a scan 200 ms after the first waits for the map longer than that
            scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 400 * MS, types))
            spin_until(executor, lambda: mapper.last_scan_ns == T0 + 400 * MS)
            time.sleep(0.4)
        spin_until(executor, lambda: counts["scans_fused"] == 2)
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 2000 * MS, types))  # a second later: no period
        spin_until(executor, lambda: counts["scans_fused"] == 3)
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 2200 * MS, types))  # on time
        spin_until(executor, lambda: counts["scans_fused"] == 4)
        assert counts["scans_fused_late"] == 1 and counts["scans_dropped"] == 0
        assert counts["scan_wait_ms_total"] >= 400


def test_a_background_thread_holds_the_map_at_fusions_priority_and_gets_its_own_back():
    """realtime_while (the mapper's snapshot): a thread at nice +10 runs the block at SCHED_FIFO where
    the system allows it, and afterwards is SCHED_OTHER at nice +10 again; priority 0 leaves it alone."""
    import os
    import threading

    from depth_completion_ros.nodes.common import realtime_while, run_in_background, run_in_realtime

    seen = {}

    def state():
        return os.sched_getscheduler(0), os.sched_getparam(0).sched_priority, os.getpriority(os.PRIO_PROCESS, threading.get_native_id())

    def publisher_like():
        run_in_background()
        seen["before"] = state()
        with realtime_while(0):
            seen["off"] = state()
        with realtime_while(4):
            seen["inside"] = state()
        seen["after"] = state()
        seen["allowed"] = run_in_realtime(4) is None

    thread = threading.Thread(target=publisher_like)
    thread.start()
    thread.join()
    nice = seen["before"][2]
    assert seen["before"] == seen["off"] == seen["after"] == (os.SCHED_OTHER, 0, nice) and nice >= 10
    assert seen["inside"] == ((os.SCHED_FIFO, 4, nice) if seen["allowed"] else seen["before"])


def test_the_mappers_fusion_thread_runs_at_realtime_priority_and_its_helpers_inherit_it(ros):
    """run_in_realtime gives the calling thread SCHED_FIFO, which threads it starts inherit, or says
    why not (no rtprio limit); the mapper's fusion thread takes fusion_priority and reports it."""
    import os
    import threading
    import time

    import pytest
    from rclpy.parameter import Parameter

    from depth_completion_ros.nodes.common import run_in_realtime
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper

    seen = {}

    def helper():
        seen["helper"] = os.sched_getscheduler(0), os.sched_getparam(0).sched_priority

    def fusion_like():
        seen["refused"] = run_in_realtime(3)
        seen["own"] = os.sched_getscheduler(0), os.sched_getparam(0).sched_priority
        started = threading.Thread(target=helper)
        started.start()
        started.join()

    thread = threading.Thread(target=fusion_like)
    thread.start()
    thread.join()
    assert run_in_realtime(0) is None and os.sched_getscheduler(0) == os.SCHED_OTHER  # 0 leaves this thread alone
    with pytest.raises(ValueError, match="1..99"):
        run_in_realtime(100)
    if seen["refused"] is None:
        assert seen["own"] == seen["helper"] == (os.SCHED_FIFO, 3)
    else:
        assert "rtprio" in seen["refused"] and seen["own"][0] == os.SCHED_OTHER

    for priority in (0, 2):
        mapper = OccupancyMapper(context=ros, parameter_overrides=[Parameter("input", value="raw16"),
                                                                   Parameter("fusion_priority", value=priority)])
        try:
            deadline = time.monotonic() + 30  # the fusion thread sets it as it starts
            while "fusion_realtime" not in mapper.diagnostics.counts:
                assert time.monotonic() < deadline, "the fusion thread did not start"
                time.sleep(0.01)
            assert mapper.diagnostics.counts["fusion_realtime"] == int(priority > 0 and seen["refused"] is None)
        finally:
            mapper.destroy_node()
    with pytest.raises(ValueError, match="fusion_priority"):
        OccupancyMapper(context=ros, parameter_overrides=[Parameter("fusion_priority", value=120)])


def test_a_frame_relayed_before_its_taker_matched_still_arrives(ros, spin_until):
    """DDS matches each reader on its own time, seconds late on a loaded computer, so the frames the
    graph's nodes hand to one another keep their last few for late readers: a reader of `integrated`
    that matches after the ack went out (the bag player's, the demo's) still hears it (the sync
    node's pairs likewise, in the sync node's test). Volatile, they were lost: in lockstep, a frame
    missing from the map and a lockstep_timeout wait (a CI run saw 1 of 3 scans fused)."""
    from nav_msgs.msg import Odometry
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, matrix_to_odometry
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper

    types = RclpyTypes()
    mapper = OccupancyMapper(context=ros, parameter_overrides=[
        Parameter("input", value="raw16"), Parameter("odometry_topic", value="/odom"), *direct_lidar()])
    with graph(ros, mapper) as (tester, executor):
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        odom = tester.create_publisher(Odometry, "/odom", 100)
        spin_until(executor, lambda: scans.get_subscription_count() == 1 and odom.get_subscription_count() == 1)
        for t in range(0, 1000, 20):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 100 * MS, types))
        spin_until(executor, lambda: mapper.diagnostics.counts["scans_fused"] == 1)
        assert mapper.pipeline.map.occupied_voxels().size > 0 and tester.count_subscribers("integrated") == 0

        acks = inbox(tester, Header, "integrated", RELAY_QOS)  # after the ack was published
        spin_until(executor, lambda: len(acks) == 1)
        assert acks[0].stamp.sec * 10**9 + acks[0].stamp.nanosec == T0 + 100 * MS


def test_a_mapper_killed_mid_run_resumes_from_its_autosaved_map_file(ros, spin_until, tmp_path):
    """A real mapper process, autosaving into map_file, is killed with SIGKILL after two scans; started
    again on the same file it holds both, publishes them, and goes on fusing."""
    import os
    import signal
    import subprocess
    import sys

    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.bagio.frames import scan_arrays
    from depth_completion_ros.mapping import MapConfig, OccupancyMap
    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, cloud_to_leaves, matrix_to_odometry
    from depth_completion_ros.nodes.common import LATCHED_QOS, RELAY_QOS
    from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline
    from depth_completion_ros.sensors.lidar import OS1_64

    types, map_file = RclpyTypes(), tmp_path / "robot_map.npz"
    core = ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig("raw16"))
    command = [sys.executable, "-m", "depth_completion_ros.nodes.occupancy_mapper", "--ros-args", "-p", "input:=raw16",
               "-p", "odometry_topic:=/odom", "-p", f"map_file:={map_file}", "-p", "autosave_period:=0.2",
               "-p", "publish_period:=0.2", "-p", f"lidar_topic:={LIDAR_TOPIC}", "-p", "every_nth_scan:=1"]

    def start():
        return subprocess.Popen(command, stdout=open(tmp_path / "log.txt", "a"), stderr=subprocess.STDOUT, env=dict(os.environ))

    def send(scans, odom, t_ms):
        cloud = array_to_cloud(crafted_scan(), "os1_lidar", T0 + t_ms * MS, types)
        scans.publish(cloud)
        core.integrate_scan(*scan_arrays(cloud), moving_pose(T0 + t_ms * MS))

    def saved_equals_core():
        try:
            saved = OccupancyMap.load(map_file)
        except (FileNotFoundError, ValueError):
            return False
        return all(np.array_equal(a, b) for a, b in zip(saved.leaves(), core.map.leaves()))

    with graph(ros) as (tester, executor):
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        odom = tester.create_publisher(Odometry, "/odom", 100)
        integrated = inbox(tester, Header, "integrated", RELAY_QOS)
        voxels = inbox(tester, PointCloud2, "map_voxels", LATCHED_QOS)
        odometry_readers = lambda: {bytes(i.endpoint_gid) for i in tester.get_subscriptions_info_by_topic("/odom")}
        first = start()
        try:
            spin_until(executor, lambda: scans.get_subscription_count() and odom.get_subscription_count(), 60)
            first_readers = odometry_readers()
            for t in range(0, 1000, 20):
                odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
            send(scans, odom, 100)
            send(scans, odom, 300)
            spin_until(executor, lambda: len(integrated) == 2, 60)
            spin_until(executor, saved_equals_core, 30)
        finally:
            first.send_signal(signal.SIGKILL)
            first.wait(30)
        voxels.clear()
        second = start()
        try:
            # The map published again at start is the one saved before the kill: both scans.
            spin_until(executor, lambda: len(voxels) > 0, 60)
            centres, sizes, log_odds = cloud_to_leaves(voxels[-1])
            expected = core.map.leaves(merge_free=True)
            np.testing.assert_allclose(centres, expected[0], atol=1e-5)
            np.testing.assert_array_equal(log_odds, expected[2])
            # The killed process's reader stays matched until DDS notices it is gone: wait for the new one's,
            # or the poses (volatile) may go to the dead reader alone.
            spin_until(executor, lambda: odometry_readers() - first_readers and scans.get_subscription_count(), 60)
            for t in range(0, 1000, 20):
                odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
            # A replay sends the new mapper the two scans again: they are acked as already in the map.
            for t_ms in (100, 300):
                scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + t_ms * MS, types))
            spin_until(executor, lambda: len(integrated) == 4, 60)
            send(scans, odom, 500)
            spin_until(executor, lambda: len(integrated) == 5, 60)
            assert [i.stamp.nanosec for i in integrated] == [100 * MS, 300 * MS, 100 * MS, 300 * MS, 500 * MS]
            spin_until(executor, saved_equals_core, 30)
        finally:
            second.send_signal(signal.SIGINT)
            second.wait(30)


def test_the_robot_plans_from_where_it_stands_on_the_map_of_its_first_scans(ros, spin_until):
    """Mapper and planner on the real DDS: after a few scans, GetPlan with an empty start (the robot's
    latest pose) back to where it stood at the first scan is found without moving the start, because
    the mapper fused the robot's body as free; the planner says which map it answered from."""
    from nav_msgs.msg import Odometry
    from nav_msgs.srv import GetPlan
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, matrix_to_odometry, matrix_to_pose_stamped
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper
    from depth_completion_ros.nodes.rrt_star_planner import RrtStarPlanner

    types = RclpyTypes()
    rig = [Parameter("input", value="raw16"), Parameter("odometry_topic", value="/odom")]
    mapper = OccupancyMapper(context=ros, parameter_overrides=[*rig, Parameter("publish_period", value=0.2), *direct_lidar()])
    planner = RrtStarPlanner(context=ros, parameter_overrides=[
        rig[1], Parameter("start_tolerance", value=0.0), Parameter("iterations", value=800), Parameter("time_budget", value=30.0)])
    with graph(ros, mapper, planner) as (tester, executor):
        odom = tester.create_publisher(Odometry, "/odom", 100)
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        integrated = inbox(tester, Header, "integrated", RELAY_QOS)
        client = tester.create_client(GetPlan, "plan_path")
        spin_until(executor, lambda: odom.get_subscription_count() == 2 and scans.get_subscription_count() == 1
                   and client.service_is_ready())
        for t in range(0, 520, 20):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        for t in range(100, 600, 100):
            scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: len(integrated) == 5 and planner.robot_pose is not None
                   and planner.robot_pose[0, 3] == pytest.approx(0.5))
        published = lambda: mapper.diagnostics.counts["map_voxels_version"] == mapper.version
        spin_until(executor, published)
        request = GetPlan.Request()
        request.start.header.frame_id = ""  # from where the robot stands
        request.goal = matrix_to_pose_stamped(moving_pose(T0 + 100 * MS), "map", 0, types)
        future = client.call_async(request)
        spin_until(executor, future.done, 60)
        waypoints = np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in future.result().plan.poses])
        assert len(waypoints) >= 2, planner.diagnostics.counts
        np.testing.assert_allclose(waypoints[0], moving_pose(T0 + 500 * MS)[:3, 3], atol=1e-6)
        np.testing.assert_allclose(waypoints[-1], moving_pose(T0 + 100 * MS)[:3, 3], atol=1e-6)
        assert planner.diagnostics.counts["last_request_map_stamp_ns"] == planner.map_stamp_ns == planner.received_stamp_ns
    # Without the body the same pose lies in the lidar's blind zone: unknown, so no valid start.
    from depth_completion_ros.mapping import MapConfig, OccupancyMap
    from depth_completion_ros.bagio.frames import scan_arrays
    from depth_completion_ros.pipeline import PipelineConfig, ReconstructionPipeline
    from depth_completion_ros.planning import plan
    from depth_completion_ros.sensors.lidar import OS1_64

    core = ReconstructionPipeline(OccupancyMap(MapConfig()), OS1_64, PipelineConfig("raw16", body_radius=0.0))
    for t in range(100, 600, 100):
        core.integrate_scan(*scan_arrays(array_to_cloud(crafted_scan(), "os1_lidar", T0 + t * MS, types)), moving_pose(T0 + t * MS))
    result = plan(core.map, moving_pose(T0 + 500 * MS)[:3, 3], moving_pose(T0 + 100 * MS)[:3, 3], iterations=800, start_tolerance=0.0)
    assert result.outcome == "invalid_start"


def test_the_planner_takes_a_map_only_when_it_wants_one_and_a_request_waits_for_a_fresh_one(ros, spin_until):
    """The planner listens to map_voxels only while it wants a map, so a mapper that goes on fusing
    publishes none for it while it idles between rebuilds; a request after the mapper has fused more
    waits for a map taken after it came, the one publication made for it, and answers from that."""
    import time

    from nav_msgs.msg import Odometry
    from nav_msgs.srv import GetPlan
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, matrix_to_odometry, matrix_to_pose_stamped
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper
    from depth_completion_ros.nodes.rrt_star_planner import RrtStarPlanner

    types = RclpyTypes()
    rig = [Parameter("input", value="raw16"), Parameter("odometry_topic", value="/odom")]
    mapper = OccupancyMapper(context=ros, parameter_overrides=[*rig, Parameter("publish_period", value=0.1), *direct_lidar()])
    planner = RrtStarPlanner(context=ros, parameter_overrides=[  # idles 9999 times as long as a rebuild took
        rig[1], Parameter("rebuild_share", value=1e-4), Parameter("map_wait", value=30.0),
        Parameter("iterations", value=300), Parameter("time_budget", value=30.0)])
    with graph(ros, mapper, planner) as (tester, executor):
        odom = tester.create_publisher(Odometry, "/odom", 100)
        scans = tester.create_publisher(PointCloud2, LIDAR_TOPIC, 10)
        integrated = inbox(tester, Header, "integrated", RELAY_QOS)
        client = tester.create_client(GetPlan, "plan_path")
        map_voxels = mapper.map_publishers["map_voxels"]
        spin_until(executor, lambda: odom.get_subscription_count() == 2 and scans.get_subscription_count() == 1
                   and client.service_is_ready() and map_voxels.get_subscription_count() == 1)
        for t in range(0, 620, 20):
            odom.publish(matrix_to_odometry(moving_pose(T0 + t * MS), "map", "os1_lidar", T0 + t * MS, types))
        for t in (100, 200):
            scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: len(integrated) == 2 and planner.map_stamp_ns is not None)
        first = planner.map_stamp_ns
        # Idling: no longer listening, so the mapper fuses on and publishes no map.
        spin_until(executor, lambda: map_voxels.get_subscription_count() == 0)
        maps_out = mapper.diagnostics.counts["maps_out"]
        for t in (300, 400, 500):
            scans.publish(array_to_cloud(crafted_scan(), "os1_lidar", T0 + t * MS, types))
        spin_until(executor, lambda: len(integrated) == 5 and planner.integrated_at > planner.taken_at)
        quiet_until = time.monotonic() + 1.0  # ten publish periods
        spin_until(executor, lambda: time.monotonic() > quiet_until)
        assert mapper.diagnostics.counts["maps_out"] == maps_out and planner.map_stamp_ns == first
        assert mapper.published["map_voxels"] < mapper.version

        request = GetPlan.Request()
        request.start.header.frame_id = ""  # from where the robot stands
        request.goal = matrix_to_pose_stamped(moving_pose(T0 + 100 * MS), "map", 0, types)
        asked_at = time.monotonic()
        future = client.call_async(request)
        spin_until(executor, future.done, 60)
        assert planner.map_stamp_ns != first and planner.taken_at > asked_at
        assert planner.diagnostics.counts["last_request_map_stamp_ns"] == planner.map_stamp_ns
        assert mapper.published["map_voxels"] == mapper.version and mapper.diagnostics.counts["maps_out"] == maps_out + 1
        assert len(future.result().plan.poses) >= 2, planner.diagnostics.counts


def test_completion_node_workers_complete_at_once_and_each_camera_in_order(ros, spin_until, torch_one_thread):
    """Two workers, two cameras, three frames each kept (as in lockstep): every frame is completed
    once, each on its own camera's topic in stamp order, though the workers finish in any order."""
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import Image

    from depth_completion_ros.nodes.depth_completion import DepthCompletion

    node = DepthCompletion(context=ros, parameter_overrides=[
        Parameter("camera_namespaces", value=["/a", "/b"]), Parameter("device", value="cpu"),
        Parameter("workers", value=2), Parameter("pending_per_camera", value=3)])
    assert len(node.workers) == 2
    image, sparse = random_completion_frame(1)
    with graph(ros, node) as (tester, executor):
        depths = {ns: inbox(tester, Image, f"{ns}/depth") for ns in ("/a", "/b")}
        publish = completion_input(tester, executor, spin_until, ("/a", "/b"))
        for k in range(3):
            for ns in ("/a", "/b"):
                publish(ns, T0 + k * MS, image, sparse)
        spin_until(executor, lambda: all(len(d) == 3 for d in depths.values()))
        for ns in ("/a", "/b"):
            assert [d.header.stamp.nanosec for d in depths[ns]] == [k * MS for k in range(3)]
        assert node.diagnostics.counts["completed"] == 6 and node.diagnostics.counts["dropped"] == 0


def test_completion_node_keeps_to_its_target_rate_per_camera(ros, spin_until, torch_one_thread):
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import Image

    from depth_completion_ros.msgs import RclpyTypes, array_to_image
    from depth_completion_ros.nodes.common import RELAY_QOS
    from depth_completion_ros.nodes.depth_completion import DepthCompletion

    types = RclpyTypes()
    node = DepthCompletion(context=ros, parameter_overrides=[Parameter("camera_namespaces", value=["/a"]),
                                                            Parameter("model", value="linear"), Parameter("target_rate", value=2.0)])
    image = np.full((48, 64), 100, np.uint8)
    sparse = np.zeros((48, 64), np.float32)
    sparse[::4] = 5.0
    with graph(ros, node) as (tester, executor):
        pubs = {kind: tester.create_publisher(Image, f"/a/{kind}", RELAY_QOS) for kind in ("image_sync", "sparse_depth")}
        depths = inbox(tester, Image, "/a/depth", RELAY_QOS)
        spin_until(executor, lambda: all(p.get_subscription_count() for p in pubs.values()))
        for t_ms in (0, 100, 300, 500, 600):  # at 2 Hz: 0 and 500 are completed, 100 and 300 skipped, 600 too
            pubs["sparse_depth"].publish(array_to_image(sparse, "32FC1", "cam", T0 + t_ms * MS, types))
            pubs["image_sync"].publish(array_to_image(image, "mono8", "cam", T0 + t_ms * MS, types))
            spin_until(executor, lambda: node.diagnostics.counts["messages_in"] == 2 * (1 + (0, 100, 300, 500, 600).index(t_ms)))
            spin_until(executor, lambda: not node.newest)
        spin_until(executor, lambda: len(depths) == 2)
        assert [d.header.stamp.nanosec for d in depths] == [0, 500 * MS] and node.diagnostics.counts["skipped_for_rate"] == 3


@pytest.mark.parametrize("config", sorted((Path(__file__).resolve().parents[1] / "config").glob("*.yaml")),
                         ids=lambda p: p.name)
def test_every_shipped_config_lets_the_robot_plan_from_its_own_pose(ros, config):
    """Read by the real nodes from the parameter file: the planner follows the rig's odometry topic
    (an empty start plans from the latest pose there), and the mapper fuses the robot's body free with
    every 360-degree scan, so that pose is a valid start (the node test above plans from it)."""
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper
    from depth_completion_ros.nodes.rrt_star_planner import RrtStarPlanner
    from depth_completion_ros.pipeline import PipelineConfig

    args = ["--ros-args", "--params-file", str(config)]
    if "camera_extrinsics" not in config.read_text():  # the launcher takes them from the bag's calibration
        cameras = yaml.safe_load(config.read_text())["/**"]["ros__parameters"]["camera_namespaces"]
        args += ["-p", f"camera_extrinsics:={[float(v) for v in np.eye(4).ravel()] * len(cameras)}"]
    mapper = OccupancyMapper(context=ros, cli_args=args)
    planner = RrtStarPlanner(context=ros, cli_args=args)
    try:
        odometry = mapper.p["odometry_topic"]
        assert odometry.startswith("/") and planner.p["odometry_topic"] == odometry
        assert odometry in [s.topic_name for s in planner.subscriptions]
        assert PipelineConfig(mapper.p["input"]).fuses_scan and mapper.p["body_radius"] > planner.p["robot_radius"]
    finally:
        mapper.destroy_node()
        planner.destroy_node()


def test_a_scan_taken_serialized_reads_as_rclpy_reads_it_and_garbage_is_named():
    """The mapper and the sync node take the lidar raw (cloud_from_cdr): the same points and stamp as
    rclpy's own message, and bytes that are no PointCloud2 a ValueError that says so."""
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import PointCloud2

    from depth_completion_ros.bagio.frames import scan_arrays
    from depth_completion_ros.msgs import RclpyTypes, array_to_cloud, stamp_to_ns
    from depth_completion_ros.nodes.common import cloud_from_cdr

    cdr = serialize_message(array_to_cloud(crafted_scan(), "os1_lidar", T0 + 7, RclpyTypes()))
    ours, theirs = cloud_from_cdr(cdr), deserialize_message(cdr, PointCloud2)
    assert stamp_to_ns(ours.header.stamp) == stamp_to_ns(theirs.header.stamp) == T0 + 7
    assert ours.header.frame_id == "os1_lidar"
    for a, b in zip(scan_arrays(ours), scan_arrays(theirs)):
        np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="not a serialized PointCloud2"):
        cloud_from_cdr(cdr[:40])
