"""Nodes in-process, over the real DDS on an isolated domain: crafted inputs in, outputs checked."""

import os
import random

import numpy as np
import pytest

from test_planning import GOAL, START, as_leaves, brute_force_path_ok, room_voxels

rclpy = pytest.importorskip("rclpy")


@pytest.fixture(scope="module")
def ros():
    """An rclpy context on a random domain, seen only on this machine."""
    os.environ["ROS_DOMAIN_ID"] = str(random.randint(1, 101))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    from rclpy.context import Context

    context = Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)


def spin_until(executor, condition, timeout_s=20.0):
    import time

    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "timed out waiting for the nodes"
        executor.spin_once(timeout_sec=0.05)


def test_planner_node_serves_paths_on_the_latched_map(ros):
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
                                                               Parameter("time_budget", value=10.0)])
    tester = rclpy.create_node("planner_tester", context=ros)
    executor = SingleThreadedExecutor(context=ros)
    executor.add_node(planner)
    executor.add_node(tester)
    maps = tester.create_publisher(PointCloud2, "map_voxels", LATCHED_QOS)
    odom = tester.create_publisher(Odometry, "odom", 5)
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
