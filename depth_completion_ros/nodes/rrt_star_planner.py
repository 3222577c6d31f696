"""rrt_star_planner: the RRT* planning service on the mapper's known free space.

Builds its safe-space checker from the mapper's `map_voxels` (latched), never per request, on a
background thread at low priority that idles after each rebuild so that rebuilding takes at most
`rebuild_share` of a core. It listens to `map_voxels` only while it wants a map: it takes the first
map that differs from the one in use (the latched copy of that one is skipped), stops listening,
builds, idles and listens again. A mapper publishes only to listeners, so one that publishes every
second walks and sends its map (24 MB, 0.15-0.2 s of CPU for 1.2 M leaves) only when the planner will
use it, not ten times as often for checkers nobody builds. The listening runs on a helper node of its
own (`<name>_map_listener`) spun by the rebuild thread, so a request that waits for a map leaves the
node's executor free. After each rebuild the rebuild's memory goes back to the system
(machine.release_free_memory), so the planner's footprint between rebuilds is its checker, not its
largest rebuild. The rig's `odometry_topic` gives the robot's latest pose, and the mapper's
`integrated` tells it when the mapper has fused a frame since the map in use was taken. A request
answers from the checker of the newest map: when the mapper has fused since, or a newer map is being
built, it cuts the idle short and waits (at most `map_wait` seconds) for the checker of a map taken
after it came; its log line and the diagnostics say which map stamp it used. Serves `plan_path`
(nav_msgs/srv/GetPlan: an empty start frame means the robot's latest pose, `tolerance` is the goal
tolerance) and publishes each found path on `planned_path`. No path: an empty plan and one log
line with the outcome.
"""

from __future__ import annotations

import math
import threading
import time

import numpy as np
from nav_msgs.msg import Odometry, Path
from nav_msgs.srv import GetPlan
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

from ..machine import release_free_memory
from ..msgs import RclpyTypes, cloud_to_leaves, matrix_to_pose_stamped, pose_msg_to_matrix, stamp_to_ns
from ..planning import SafeSpace, plan
from .common import (LATCHED_QOS, POSE_QOS, RIG_PARAMETERS, SENSOR_QOS, Diagnostics, declare_parameters,
                     run_in_background, spin)

PARAMETERS = {  # name: (default, description)
    "frame_id": ("map", "frame of the map, the requests and the paths"),
    "odometry_topic": RIG_PARAMETERS["odometry_topic"],
    "robot_radius": (0.3, "metres: the robot is a sphere that may only enter known free space"),
    "time_budget": (5.0, "seconds of RRT* per request"),
    "iterations": (0, "stop RRT* after this many iterations if sooner (0: time only); reproducible for a seed"),
    "seed": (0, "OMPL random seed"),
    "map_wait": (5.0, "seconds a request waits for the checker of a map newer than the one in use, when the "
                      "mapper has fused since that one was taken"),
    "rebuild_share": (0.1, "the share of one core background rebuilds of the checker may take: each idles "
                           "(1 / share - 1) times as long as it took (a request that finds a newer map rebuilds at once)"),
    "start_tolerance": (1.0, "metres the start may move to the nearest valid state: the robot's own pose lies in "
                             "the lidar's blind zone, which the map never sees free"),
    "range": (0.0, "RRT* range in metres (0: 5 % of the space's extent)"),
    "planning_resolution": (0.0, "planning cell in metres, a multiple of the map's voxel (0: the voxel)"),
    "unknown_is_free": (False, "treat unknown space as free (for comparison only)"),
    "use_z_band": (False, "keep the robot's centre between z_min and z_max (ground robots)"),
    "z_min": (0.0, "lowest centre height in metres when use_z_band"),
    "z_max": (2.0, "highest centre height in metres when use_z_band"),
}


class RrtStarPlanner(Node):
    def __init__(self, **node_options):
        super().__init__("rrt_star_planner", **node_options)
        self.p = declare_parameters(self, PARAMETERS)
        if not 0 < self.p["rebuild_share"] <= 1:
            raise ValueError(f"rebuild_share must be in (0, 1], got {self.p['rebuild_share']}")
        if not self.p["robot_radius"] >= 0 or not self.p["time_budget"] > 0:
            raise ValueError(f"robot_radius must be >= 0 and time_budget > 0, got {self.p['robot_radius']}, "
                             f"{self.p['time_budget']}")
        self.types = RclpyTypes()
        self.diagnostics = Diagnostics(self)
        self.space: SafeSpace | None = None
        self.map_stamp_ns: int | None = None  # of the map the checker in use was built from
        self.received_stamp_ns: int | None = None  # of the last map taken off map_voxels (built or refused)
        self.taken_at = -math.inf  # monotonic time it was taken
        self.building = False  # whether its checker is being built
        self.integrated_at = -math.inf  # monotonic time of the mapper's last `integrated`
        self.map_arrived = threading.Condition()  # guards the six above
        self.stopping = threading.Event()
        self.wake = threading.Event()  # a request cuts the idle between rebuilds short
        self.map_listener = Node(f"{self.get_name()}_map_listener", namespace=self.get_namespace(), context=self.context,
                                 start_parameter_services=False, enable_rosout=False)
        self.rebuilder = threading.Thread(target=self.rebuild_loop, name="checker_rebuild", daemon=True)
        self.robot_pose: np.ndarray | None = None
        self.path_publisher = self.create_publisher(Path, "planned_path", LATCHED_QOS)
        self.create_subscription(Odometry, self.p["odometry_topic"], self.on_odom, POSE_QOS)
        self.create_subscription(Header, "integrated", self.on_integrated, SENSOR_QOS)
        self.create_service(GetPlan, "plan_path", self.on_plan)
        self.rebuilder.start()
        self.get_logger().info(f"waiting for map_voxels; robot radius {self.p['robot_radius']} m")

    def on_integrated(self, msg: Header):
        with self.map_arrived:
            self.integrated_at = time.monotonic()

    def rebuild_loop(self):
        """Take a new map off map_voxels and build its checker; the next listening waits (1 / rebuild_share
        - 1) times as long as this one took, unless a request cuts the wait short."""
        run_in_background()
        executor = SingleThreadedExecutor(context=self.context)
        executor.add_node(self.map_listener)
        try:
            while True:
                msg = self.take_map(executor)
                if msg is None:
                    return
                t0 = time.perf_counter()
                try:
                    space, leaves = self.checker_from(msg)
                except ValueError as exc:
                    self.diagnostics.malformed("map_voxels", exc)
                    space = None
                with self.map_arrived:
                    if space is not None:
                        self.space, self.map_stamp_ns = space, stamp_to_ns(msg.header.stamp)
                    self.building = False
                    self.map_arrived.notify_all()
                if space is None:
                    continue
                del msg  # the map and the old checker dropped: their memory goes back to the system until the next rebuild
                release_free_memory()
                self.diagnostics.gauge("checker_map_stamp_ns", self.map_stamp_ns)
                took = time.perf_counter() - t0
                self.diagnostics.latency(took)
                self.get_logger().info(f"checker rebuilt from {leaves} leaves in {took:.2f} s ({space.safe_cells} safe cells)")
                self.wake.wait(took * (1.0 / self.p["rebuild_share"] - 1.0))
                self.wake.clear()
                if self.stopping.is_set():
                    return
        finally:
            executor.shutdown()

    def take_map(self, executor) -> PointCloud2 | None:
        """Listen to map_voxels until a map other than the last one taken comes (None if stopping first)."""
        taken = []

        def on_map(msg: PointCloud2):
            if not taken and stamp_to_ns(msg.header.stamp) != self.received_stamp_ns:
                taken.append(msg)

        subscription = self.map_listener.create_subscription(PointCloud2, "map_voxels", on_map, LATCHED_QOS)
        try:
            while not taken and not self.stopping.is_set():
                executor.spin_once(timeout_sec=0.1)
        finally:
            self.map_listener.destroy_subscription(subscription)
        if not taken:
            return None
        self.diagnostics.count("maps_in")
        with self.map_arrived:
            self.received_stamp_ns, self.taken_at = stamp_to_ns(taken[0].header.stamp), time.monotonic()
            self.building = True
            self.map_arrived.notify_all()
        return taken[0]

    def checker_from(self, msg: PointCloud2) -> tuple[SafeSpace, int]:
        """The safe-space checker of a map_voxels cloud, and its leaf count; ValueError naming what is wrong."""
        centres, sizes, log_odds = cloud_to_leaves(msg)
        z_range = (self.p["z_min"], self.p["z_max"]) if self.p["use_z_band"] else None
        space = SafeSpace(centres, sizes, log_odds, float(sizes.min()),  # the finest leaf is the voxel
                          self.p["robot_radius"], resolution=self.p["planning_resolution"] or None,
                          unknown_is_free=self.p["unknown_is_free"], z_range=z_range)
        return space, len(sizes)

    def destroy_node(self):
        self.stopping.set()
        self.wake.set()
        self.rebuilder.join(timeout=60)
        self.map_listener.destroy_node()
        return super().destroy_node()

    def on_odom(self, msg: Odometry):
        try:
            self.robot_pose = pose_msg_to_matrix(msg)
        except ValueError as exc:
            self.diagnostics.malformed("odom", exc)

    def on_plan(self, request: GetPlan.Request, response: GetPlan.Response) -> GetPlan.Response:
        self.diagnostics.count("requests")
        now_ns = self.get_clock().now().nanoseconds
        response.plan.header.frame_id = self.p["frame_id"]
        response.plan.header.stamp = self.get_clock().now().to_msg()
        space, map_stamp_ns = self.newest_checker()
        if space is None:
            self.get_logger().warning("plan_path: no map received yet on map_voxels")
            return response
        for name, pose in (("start", request.start), ("goal", request.goal)):
            frame = pose.header.frame_id
            if frame not in ("", self.p["frame_id"]):
                self.get_logger().warning(f"plan_path: {name} is in frame {frame!r}, plans are in {self.p['frame_id']!r}")
                return response
        if request.start.header.frame_id == "":
            if self.robot_pose is None:
                self.get_logger().warning(f"plan_path: empty start frame but no pose received yet on {self.p['odometry_topic']}")
                return response
            start = self.robot_pose[:3, 3]
        else:
            start = pose_msg_to_matrix(request.start)[:3, 3]
        goal = pose_msg_to_matrix(request.goal)[:3, 3]
        result = plan(space, start, goal, time_budget=self.p["time_budget"], seed=self.p["seed"],
                      range_m=self.p["range"] or None, goal_tolerance=max(0.0, float(request.tolerance)),
                      start_tolerance=self.p["start_tolerance"],
                      iterations=self.p["iterations"] or None)
        self.diagnostics.count(f"plans_{result.outcome}")
        self.diagnostics.gauge("last_request_map_stamp_ns", map_stamp_ns)
        used = f"(map stamp {map_stamp_ns} ns, {space.safe_cells} safe cells)"
        if not result.found:
            self.get_logger().info(f"plan_path: {result.outcome}: {result.message} {used}")
            return response
        orientation = np.eye(4)
        for waypoint in result.waypoints:
            orientation[:3, 3] = waypoint
            response.plan.poses.append(matrix_to_pose_stamped(orientation, self.p["frame_id"], now_ns, self.types))
        self.path_publisher.publish(response.plan)
        self.get_logger().info(f"plan_path: {result.message} {used}")
        return response

    def newest_checker(self):
        """(checker, its map stamp): of the newest map, waiting at most map_wait for the checker of a map
        taken after the request came when the mapper has fused since the map in use was taken, or for the
        one being built; the one in use when the wait runs out (counted)."""
        asked_at = time.monotonic()
        with self.map_arrived:
            fresh = self.integrated_at > self.taken_at
            if fresh or self.building:
                self.wake.set()
                done = lambda: self.stopping.is_set() or not self.building and (not fresh or self.taken_at > asked_at)
                if not self.map_arrived.wait_for(done, timeout=self.p["map_wait"]):
                    self.diagnostics.count("requests_on_an_older_map")
                    self.get_logger().warning(f"plan_path: the checker of a newer map is not built after map_wait "
                                              f"({self.p['map_wait']} s); answering from map {self.map_stamp_ns} ns")
            return self.space, self.map_stamp_ns


def main(args=None):
    spin(RrtStarPlanner, args)


if __name__ == "__main__":
    main()
