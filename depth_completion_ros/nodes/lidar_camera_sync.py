"""lidar_camera_sync: every kept scan, thinned to the sparse beams, projected into every camera.

Takes every `every_nth_scan`-th scan of `lidar_topic` (the same scans the mapper takes, by the same
rule, msgs.sync.EveryNthScan) and, of it, the beams the `input` keeps (every `keep_every_nth_ring`-th
ring). Per camera namespace, an approximate-time synchroniser (message_filters' rules) pairs the
kept scan with `<ns>/image_rect_raw`; the scan is projected with the camera's `<ns>/camera_info`
and extrinsics into `<ns>/sparse_depth` (32FC1, metres, 0 = none), published with the image on
`<ns>/image_sync`, both stamped like the image, for the completion node. When the odometry reaches
both stamps, the projection accounts for the motion between scan and image (as `dcr map` does); a
pair waits for it at most `pose_wait` seconds, then uses the static extrinsics and is counted. The
mapper takes the lidar itself, so a scan's way to the map does not pass through this node (which
runs at a lower priority).
"""

from __future__ import annotations

import time
from collections import deque

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

from ..bagio.frames import scan_arrays
from ..msgs import RclpyTypes, array_to_image, camera_info_to_camera, image_to_array, pose_msg_to_matrix, stamp_to_ns
from ..msgs.sync import ApproximateTimeSynchronizer, EveryNthScan
from ..pipeline import PipelineConfig
from ..sensors.projection import project_to_depth
from ..sensors.se3 import PoseBuffer, invert
from .common import (POSE_QOS, RELAY_QOS, RIG_PARAMETERS, SENSOR_QOS, Diagnostics, camera_extrinsics, cloud_from_cdr,
                     declare_parameters, spin)

PARAMETERS = {
    **RIG_PARAMETERS,
    "sync_queue_size": (10, "messages per input the synchroniser holds (message_filters queue_size)"),
    "pose_wait": (0.5, "seconds a pair waits for the odometry to reach its stamps"),
}


class LidarCameraSync(Node):
    def __init__(self, **node_options):
        super().__init__("lidar_camera_sync", **node_options)
        self.p = declare_parameters(self, PARAMETERS)
        self.config = PipelineConfig(input=self.p["input"], keep_every_nth_ring=self.p["keep_every_nth_ring"])
        if not self.p["max_range"] > 0:
            raise ValueError(f"max_range must be positive, got {self.p['max_range']}")
        namespaces = self.p["camera_namespaces"] if self.config.completes else []
        self.T_cam_lidar = {ns: invert(T) for ns, T in camera_extrinsics(
            namespaces, self.p["camera_extrinsics"], self.p["calibration_file"]).items()} if namespaces else {}
        self.types = RclpyTypes()
        self.diagnostics = Diagnostics(self)
        self.kept_scans = EveryNthScan(self.p["every_nth_scan"])
        self.cameras = {}
        self.poses = PoseBuffer()
        self.waiting: deque = deque()  # (arrived_s, ns, scan stamp, points, image msg) until posed
        self.create_subscription(PointCloud2, self.p["lidar_topic"], self.on_scan, SENSOR_QOS, raw=True)
        self.synchronisers = {}
        for ns in namespaces:
            self.synchronisers[ns] = ApproximateTimeSynchronizer(
                2, self.p["sync_queue_size"], self.p["sync_slop"], lambda scan, image, ns=ns: self.on_pair(ns, scan, image))
            self.create_subscription(Image, f"{ns}/image_rect_raw", lambda m, ns=ns: self.on_image(ns, m), SENSOR_QOS)
            self.create_subscription(CameraInfo, f"{ns}/camera_info", lambda m, ns=ns: self.on_info(ns, m), SENSOR_QOS)
        self.sparse_publishers = {ns: self.create_publisher(Image, f"{ns}/sparse_depth", RELAY_QOS) for ns in namespaces}
        self.image_publishers = {ns: self.create_publisher(Image, f"{ns}/image_sync", RELAY_QOS) for ns in namespaces}
        self.create_subscription(Odometry, self.p["odometry_topic"], self.on_odom, POSE_QOS)
        self.create_timer(0.1, self.project_waiting)
        self.get_logger().info(f"input {self.config.input}: every {self.p['every_nth_scan']} scan(s) of "
                               f"{self.p['lidar_topic']}, cameras {namespaces or 'none'}")

    def on_scan(self, cdr: bytes):
        self.diagnostics.count("scans_in")
        t0 = time.perf_counter()
        try:
            msg = cloud_from_cdr(cdr)
        except ValueError as exc:
            self.diagnostics.malformed("cloud", exc)
            return
        stamp = stamp_to_ns(msg.header.stamp)
        last_ns = self.kept_scans.last_ns
        if last_ns is not None and stamp <= last_ns:
            # A looping bag or a restarted driver: match afresh (the keeper starts counting afresh).
            self.diagnostics.malformed("stamp_backwards", f"scan stamp {stamp} ns after {last_ns} ns; "
                                                          "synchronisers reset")
            for synchroniser in self.synchronisers.values():
                synchroniser.forget_after(stamp)
            self.waiting = deque(item for item in self.waiting if item[2] <= stamp)
        if not self.kept_scans.keep(stamp):
            return
        try:
            points, _ = self.config.kept_returns(*scan_arrays(msg))
            if len(points) == 0:
                raise ValueError("no finite returns on the kept beams")
        except ValueError as exc:
            self.diagnostics.malformed("cloud", exc)
            return
        self.diagnostics.count("scans_kept")
        for synchroniser in self.synchronisers.values():
            synchroniser.add(0, stamp, (stamp, points))
        self.diagnostics.latency(time.perf_counter() - t0)

    def on_odom(self, msg: Odometry):
        try:
            if self.poses.offer(stamp_to_ns(msg.header.stamp), pose_msg_to_matrix(msg)) == "duplicate":
                self.diagnostics.count("odometry_duplicates")
                return
        except ValueError as exc:
            self.diagnostics.malformed("odometry", exc)
            return
        self.project_waiting()

    def on_info(self, ns: str, msg: CameraInfo):
        try:
            self.cameras[ns] = camera_info_to_camera(msg)
        except ValueError as exc:
            self.diagnostics.malformed("camera_info", exc)

    def on_image(self, ns: str, msg: Image):
        self.diagnostics.count("images_in")
        try:
            image_to_array(msg, "mono8")  # refused before it can take a scan's place in the synchroniser
        except ValueError as exc:
            self.diagnostics.malformed("image_encoding", f"{ns}: {exc}")
            return
        self.synchronisers[ns].add(1, stamp_to_ns(msg.header.stamp), msg)

    def on_pair(self, ns: str, scan: tuple, msg: Image):
        self.waiting.append((time.monotonic(), ns, *scan, msg))
        self.project_waiting()

    def project_waiting(self):
        """Project the pairs whose stamps the odometry reaches, oldest first; past pose_wait, without it."""
        while self.waiting:
            arrived_s, ns, scan_ns, points, msg = self.waiting[0]
            image_ns = stamp_to_ns(msg.header.stamp)
            posed = self.poses.covers(scan_ns) and self.poses.covers(image_ns)
            if not posed and time.monotonic() - arrived_s < self.p["pose_wait"]:
                return
            self.waiting.popleft()
            T_cam_lidar = self.T_cam_lidar[ns]
            if posed:
                T_cam_lidar = T_cam_lidar @ invert(self.poses.at(image_ns)) @ self.poses.at(scan_ns)
            else:
                self.diagnostics.count("pairs_without_motion_compensation")
            self.project(ns, points, T_cam_lidar, msg)

    def project(self, ns: str, points: np.ndarray, T_cam_lidar: np.ndarray, msg: Image):
        t0 = time.perf_counter()
        camera = self.cameras.get(ns)
        if camera is None:
            self.diagnostics.malformed("no_camera_info", f"no camera_info received yet on {ns}/camera_info")
            return
        image = image_to_array(msg, "mono8")
        if image.shape != camera.shape:
            self.diagnostics.malformed("image_size", f"{ns} image is {image.shape[1]}x{image.shape[0]} but its "
                                                     f"camera_info says {camera.width}x{camera.height}")
            return
        sparse = project_to_depth(points, T_cam_lidar, camera, max_range=self.p["max_range"])
        self.sparse_publishers[ns].publish(
            array_to_image(sparse, "32FC1", msg.header.frame_id, stamp_to_ns(msg.header.stamp), self.types))
        self.image_publishers[ns].publish(msg)
        self.diagnostics.count("pairs_out")
        self.diagnostics.latency(time.perf_counter() - t0)


def main(args=None):
    spin(LidarCameraSync, args)


if __name__ == "__main__":
    main()
