"""Drive a whole graph from outside, as robot software would: `dcr launch` on a bag in lockstep
pacing, the graph's output topics recorded to MCAP, `plan_path` called once the planner holds the
final map, and `~/save_map` asked for the map file.

The session knows the graph only through its topics and services: /diagnostics says when the bag
has played (`passes_completed`), when the mapper has published its newest map on `map_voxels`
(`map_version`, `map_voxels_version`, `map_voxels_stamp_ns`) and when the planner's checker is
built from it (`checker_map_stamp_ns`).
"""

from __future__ import annotations

import bisect
import os
import signal
import struct
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..msgs.stamp import stamp_to_ns

CAMERA_TOPICS = tuple(f"/camera/infra1/{name}" for name in ("image_sync", "sparse_depth", "depth", "depth_uncertainty"))
RECORD_PERIOD_S = {  # topic -> seconds of message stamps between recorded messages (0: every one)
    "/integrated": 0.0, "/planned_path": 0.0, "/diagnostics": 0.0, "/ground_truth/odom": 0.0,
    **{topic: 4.0 for topic in CAMERA_TOPICS},
}
FINAL_ONLY = ("/occupied_cells", "/occupied_cells_vis_array")  # tens of MB each: the last one only
RECORDED_TYPES = {"/integrated": "std_msgs/msg/Header", "/planned_path": "nav_msgs/msg/Path",
                  "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray", "/ground_truth/odom": "nav_msgs/msg/Odometry",
                  "/occupied_cells": "sensor_msgs/msg/PointCloud2",
                  "/occupied_cells_vis_array": "visualization_msgs/msg/MarkerArray",
                  **{topic: "sensor_msgs/msg/Image" for topic in CAMERA_TOPICS}}
RELAYED = ("/integrated", *CAMERA_TOPICS)  # the nodes publish these with RELAY_QOS
STAMPED = ("sensor_msgs/msg/Image", "sensor_msgs/msg/PointCloud2", "std_msgs/msg/Header", "nav_msgs/msg/Odometry",
           "nav_msgs/msg/Path")  # types that begin with a std_msgs/Header


def header_stamp_ns(cdr: bytes) -> int:
    """The stamp of a serialised message that begins with a Header (after CDR's 4-byte encapsulation)."""
    sec, nanosec = struct.unpack_from("<iI" if cdr[1] == 1 else ">iI", cdr, 4)
    return sec * 1_000_000_000 + nanosec


@dataclass
class Recorder:
    """Writes serialised messages to an MCAP bag, thinned by their stamps (RECORD_PERIOD_S); of the
    FINAL_ONLY topics only the newest message, written at close."""

    path: Path
    written: dict = field(default_factory=dict)  # topic -> messages written
    _bucket: dict = field(default_factory=dict)
    _final: dict = field(default_factory=dict)

    def __post_init__(self):
        from ..bagio.writer import BagWriter

        self.lock = threading.Lock()
        self.writer = BagWriter(self.path, "mcap").__enter__()

    def add(self, topic: str, msgtype: str, cdr: bytes):
        t_ns = time.time_ns()
        with self.lock:
            if topic in FINAL_ONLY:
                self._final[topic] = (msgtype, cdr, t_ns)
                return
            period = RECORD_PERIOD_S[topic]
            if period > 0 and msgtype in STAMPED:
                bucket = header_stamp_ns(cdr) // round(period * 1e9)
                if self._bucket.get(topic) == bucket:
                    return
                self._bucket[topic] = bucket
            self.writer.write_serialized(topic, msgtype, cdr, t_ns)
            self.written[topic] = self.written.get(topic, 0) + 1

    def close(self) -> dict:
        with self.lock:
            for topic, (msgtype, cdr, t_ns) in self._final.items():
                self.writer.write_serialized(topic, msgtype, cdr, t_ns)
                self.written[topic] = self.written.get(topic, 0) + 1
            self.writer.__exit__(None, None, None)
        return dict(self.written)


class GraphListener:
    """A client node in this process, on its own rclpy context and spun on a thread, that hears what
    a running graph reports: the arrival time of every `/integrated` frame, each node's newest
    /diagnostics values (strings, as published) and, given `lidar_topic`, when the player sent each
    scan, which gives every integrated scan's latency from that moment. `dcr demo` and
    `dcr bench-graph` both listen so. The scans are taken raw (only their header is read); the
    player's `/clock`, which gave the same moments before, ticks at every bag message (about 90 a
    second), and hearing it cost the listener about 0.08 of the two cores it measured."""

    def __init__(self, name: str, lidar_topic: str | None = None):
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray
        from sensor_msgs.msg import PointCloud2
        from std_msgs.msg import Header

        from ..nodes.common import RELAY_QOS, SENSOR_QOS

        self.integrated_at: list[float] = []  # time.monotonic() of each /integrated message
        self.first_scan_at: float | None = None  # time.monotonic() the player's first scan was heard
        # Each ack as (time.monotonic() heard, scan stamp, sent), and the player's scans (stamp, sent)
        # per pass of the bag: a bag played in a loop starts its stamps again, and a scan of the last
        # pass may still be on its way. "Sent" is the writer's source timestamp (system clock, ns), so
        # this process's own delays in hearing either do not count, and an ack heard before its scan
        # still finds it.
        self._acks: list[tuple[float, int, int]] = []
        self._passes: list[tuple[list[int], list[int]]] = [([], [])]
        self.diagnostics: dict[str, dict[str, str]] = {}
        self.context = rclpy.Context()
        rclpy.init(args=[], context=self.context)  # not the command line, whose -p NAME:=VALUE rcl takes for remaps
        self.node = rclpy.create_node(name, context=self.context)
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diagnostics, 100)
        self.node.create_subscription(Header, "/integrated", self._on_integrated, RELAY_QOS)
        if lidar_topic:
            self.node.create_subscription(PointCloud2, lidar_topic, self._on_scan, SENSOR_QOS, raw=True)
        # Not the nodes' EventsExecutor: in rclpy 7.1.6 it fails on a callback that takes the message info
        # ("SystemError: null argument to internal routine"), which the latencies need. Nor a
        # MultiThreadedExecutor: hearing the player's /clock (a tick per bag message, 90 a second) it
        # took a whole core on an idle host and 0.20-0.22 of the AMD EPYC's two beside the graph it
        # measured, this one about 0.08.
        self.executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self.spinner.start()

    def _on_scan(self, cdr: bytes, info):
        from ..nodes.common import cloud_from_cdr

        stamp_ns = stamp_to_ns(cloud_from_cdr(cdr).header.stamp)
        if self.first_scan_at is None:
            self.first_scan_at = time.monotonic()
        stamps, _ = self._passes[-1]
        if stamps and stamp_ns < stamps[-1]:
            self._passes.append(([], []))
        self._passes[-1][0].append(stamp_ns)
        self._passes[-1][1].append(info["source_timestamp"])

    def _on_integrated(self, msg, info):
        self.integrated_at.append(time.monotonic())
        self._acks.append((self.integrated_at[-1], stamp_to_ns(msg.stamp), info["source_timestamp"]))

    @property
    def scan_latency_s(self) -> list[tuple[float, float]]:
        """(time.monotonic() the ack was heard, seconds from the player's sending the scan to the
        mapper's sending its ack) of every ack matched to a scan: of the passes' scans with its stamp,
        the latest that went out before the ack."""
        latencies = []
        for heard, stamp_ns, acked_ns in self._acks:
            sent = []
            for stamps, sent_ns in self._passes:
                i = bisect.bisect_left(stamps, stamp_ns)
                if i < len(stamps) and stamps[i] == stamp_ns and sent_ns[i] <= acked_ns:
                    sent.append(sent_ns[i])
            if sent:
                latencies.append((heard, (acked_ns - max(sent)) / 1e9))
        return latencies

    def _on_diagnostics(self, msg):
        for status in msg.status:
            self.diagnostics[status.name.strip("/")] = {kv.key: kv.value for kv in status.values}

    def value(self, node: str, key: str) -> int | None:
        """An integer gauge (published exactly as str(int)); None until the node has reported it."""
        raw = self.diagnostics.get(node, {}).get(key)
        return None if raw is None else int(raw)

    def numbers(self) -> dict[str, dict[str, float]]:
        """Every node's values as floats, a snapshot (a node's values are replaced whole, never edited)."""
        return {node: {key: float(v) for key, v in values.items()} for node, values in dict(self.diagnostics).items()}

    def close(self):
        self.executor.shutdown()
        self.spinner.join(timeout=10)  # its last wait may still hold the node's handles: destroyed after it
        self.node.destroy_node()
        self.context.try_shutdown()


class GraphSession:
    """`with GraphSession(config, bag, input_kind, map_dir, record=PATH) as graph:` starts the graph
    (every node its own process) and a client node in this process; `graph.wait_until_mapped()`,
    `graph.plan(start, goal)`, `graph.save_map()`; leaving the block stops the graph."""

    def __init__(self, config: Path, bag: Path, input_kind: str, map_dir: Path, record: Path | None = None,
                 params: tuple[str, ...] = (), log: Path | None = None):
        self.command = [sys.executable, "-m", "depth_completion_ros.cli", "launch", str(config), "--bag", str(bag),
                        "--pacing", "lockstep", "-p", f"input:={input_kind}", "-p", f"map_dir:={Path(map_dir).resolve()}",
                        *(arg for p in params for arg in ("-p", p))]
        self.record_path, self.log_path = record, log

    # ------------------------------------------------------------------ lifetime
    def __enter__(self) -> "GraphSession":
        from ..nodes.common import use_graph_transport, use_private_domain

        use_graph_transport()
        use_private_domain()
        self.listener = GraphListener("dcr_graph_session")
        self.recorder = Recorder(self.record_path) if self.record_path else None
        if self.recorder:
            self._subscribe_recorded()
        # The graph starts once this client listens, so its subscriptions are known before the
        # first frame is played (a short bag's only recorded frame was otherwise lost at times).
        self.log = open(self.log_path, "w") if self.log_path else subprocess.DEVNULL
        self.proc = subprocess.Popen(self.command, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True,
                                     env=dict(os.environ, PYTHONUNBUFFERED="1"))
        return self

    def __exit__(self, *exc):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
        try:
            self.proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
        self.recorded = self.recorder.close() if self.recorder else {}
        self.listener.close()
        if self.log is not subprocess.DEVNULL:
            self.log.close()

    def _subscribe_recorded(self):
        """Subscribe (serialised, no decoding) to every recorded topic, before the graph starts."""
        from rclpy.qos import QoSProfile, ReliabilityPolicy

        from ..msgs import RclpyTypes
        from ..nodes.common import LATCHED_QOS, RELAY_QOS

        for topic, msgtype in RECORDED_TYPES.items():
            if topic in FINAL_ONLY or topic == "/planned_path":
                qos = LATCHED_QOS
            elif topic in RELAYED:
                qos = RELAY_QOS
            else:  # the bag's and the nodes' volatile topics
                qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
            self.listener.node.create_subscription(
                RclpyTypes.message_class(msgtype), topic,
                lambda cdr, topic=topic, msgtype=msgtype: self.recorder.add(topic, msgtype, cdr), qos, raw=True)

    @property
    def integrated(self) -> int:
        """Frames the mapper has integrated so far."""
        return len(self.listener.integrated_at)

    def value(self, node: str, key: str) -> int | None:
        return self.listener.value(node, key)

    def _wait(self, what: str, condition, timeout_s: float, progress=None):
        deadline = time.monotonic() + timeout_s
        while not condition():
            if self.proc.poll() is not None:
                raise RuntimeError(f"the graph stopped (exit {self.proc.returncode}) while waiting for {what}; "
                                   f"see {self.log_path or 'its log'}")
            if time.monotonic() > deadline:
                raise TimeoutError(f"no {what} within {timeout_s:.0f} s")
            if progress:
                progress(self)
            time.sleep(0.25)

    # ------------------------------------------------------------------ what a client does
    def wait_until_mapped(self, timeout_s: float = 3600.0, progress=None):
        """Until the bag has played, the mapper has published its final map on map_voxels and the
        planner's checker is built from that map."""
        self._wait("end of the bag", lambda: (self.value("bag_player", "passes_completed") or 0) >= 1, timeout_s, progress)

        def planner_has_final_map():
            version = self.value("occupancy_mapper", "map_version")
            return (version is not None and self.value("occupancy_mapper", "map_voxels_version") == version
                    and self.value("rrt_star_planner", "checker_map_stamp_ns")
                    == self.value("occupancy_mapper", "map_voxels_stamp_ns"))

        self._wait("planner checker on the final map", planner_has_final_map, 600.0)

    def plan(self, start, goal, tolerance: float = 0.0, timeout_s: float = 120.0) -> np.ndarray:
        """GetPlan through the planner's service: the path's waypoints (N x 3; none if no path)."""
        from nav_msgs.srv import GetPlan

        from ..msgs import RclpyTypes, matrix_to_pose_stamped

        client = self.listener.node.create_client(GetPlan, "/plan_path")
        if not client.wait_for_service(timeout_sec=30.0):
            raise TimeoutError("the planner's plan_path service did not appear")
        request, pose, types = GetPlan.Request(), np.eye(4), RclpyTypes()
        pose[:3, 3] = start
        request.start = matrix_to_pose_stamped(pose, "map", 0, types)
        pose[:3, 3] = goal
        request.goal = matrix_to_pose_stamped(pose, "map", 0, types)
        request.tolerance = float(tolerance)
        response = self._call(client, request, timeout_s)
        return np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in response.plan.poses]).reshape(-1, 3)

    def save_map(self, timeout_s: float = 300.0) -> str:
        from std_srvs.srv import Trigger

        client = self.listener.node.create_client(Trigger, "/occupancy_mapper/save_map")
        if not client.wait_for_service(timeout_sec=30.0):
            raise TimeoutError("the mapper's save_map service did not appear")
        response = self._call(client, Trigger.Request(), timeout_s)
        if not response.success:
            raise RuntimeError(f"save_map failed: {response.message}")
        return response.message

    def _call(self, client, request, timeout_s: float):
        future = client.call_async(request)
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        if not done.wait(timeout_s):
            raise TimeoutError(f"{client.srv_name} gave no answer within {timeout_s:.0f} s")
        return future.result()
