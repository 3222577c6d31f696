"""What every node shares: QoS profiles, the main loop, and per-second diagnostics."""

from __future__ import annotations

import os
import random
import threading
import time
from collections import Counter
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosbags.serde import SerdeError
from rosbags.typesys import Stores, get_typestore

from ..machine import reuse_large_buffers
from ..sensors.se3 import check_rigid
from ..sensors.calibration import load_calibration

ROS2_TYPES = get_typestore(Stores.ROS2_JAZZY)  # rosbags' message types, for the serialized (CDR) messages


def cloud_from_cdr(cdr: bytes):
    """A PointCloud2 taken serialized (a raw subscription), as a rosbags message whose data is a numpy
    view of the bytes. rclpy's own conversion copies every point of a scan (a 64-beam one is 3 MB)
    into a Python array, holding the interpreter lock the mapper's fusion needs between its kernels,
    though the nodes keep a quarter of the rings of every second scan."""
    try:
        return ROS2_TYPES.deserialize_cdr(cdr, "sensor_msgs/msg/PointCloud2")
    except SerdeError as exc:
        raise ValueError(f"not a serialized PointCloud2: {exc}") from None


# Sensor inputs keep the last few messages; a bag player in lockstep sends bursts of a few per topic.
SENSOR_QOS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE)
# Poses come at 50 Hz and are interpolated over: keep a second of them.
POSE_QOS = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE)
# Frames the graph's nodes hand to one another (kept scans, synced images, completed depth, the
# `integrated` acks), durable for the last few: DDS matches each writer and reader on its own time,
# seconds apart on a loaded computer, and a frame sent before its taker matched would be lost (in
# lockstep, a frame missing from the map and a wait of lockstep_timeout). Publishers and subscribers
# of these topics both use it; a volatile subscriber (a viewer) still connects, without the history.
RELAY_QOS = QoSProfile(depth=10, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL)
# Map outputs are latched: a subscriber that joins late gets the latest map at once.
LATCHED_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


# Parameters the nodes of one rig share (the `/**` section of a config file); defaults in one place.
RIG_PARAMETERS = {  # name: (default, description)
    "input": ("completed", "what the map fuses: raw16 | raw64 | completed (16 beams + completed camera depth), "
                       "or in the cameras' view only: sparse16 | sparse64 | completed_only"),
    "lidar_topic": ("/os1_cloud_node/points", "the lidar's PointCloud2 topic"),
    "odometry_topic": ("/ground_truth/odom", "nav_msgs/Odometry of the lidar in the map frame"),
    "map_frame": ("map", "frame of the map, the poses and the paths"),
    "camera_namespaces": (["/camera/infra1"], "namespaces with image_rect_raw and camera_info, in fusion order"),
    "camera_extrinsics": (None, "T_lidar_cam of every camera, 16 row-major numbers each (else calibration_file)"),
    "calibration_file": ("", "a calibration.yaml (as `dcr simulate` writes) giving the cameras' extrinsics"),
    "keep_every_nth_ring": (4, "beams kept for the sparse lidar: every n-th ring (64 -> 16 beams)"),
    "every_nth_scan": (2, "scans integrated: every n-th (10 Hz lidar -> the paper's 5 Hz)"),
    "sync_slop": (0.05, "seconds: images and scans match when their stamps differ by less"),
    "max_range": (50.0, "metres: only depth within this range is projected and integrated"),
    "fuse_untrusted": (False, "fuse completed depth the lidar does not bracket or on depth edges too (else its "
                              "sigma is infinite there and the map rejects it)"),
}


FASTDDS_PROFILE = Path(__file__).with_name("fastdds.xml")


def use_graph_transport():
    """Point Fast DDS at the package's large-data profile (see fastdds.xml) unless one is set; call it
    before the rclpy context is initialised."""
    os.environ.setdefault("FASTRTPS_DEFAULT_PROFILES_FILE", str(FASTDDS_PROFILE))


def use_private_domain():
    """A random ROS domain on this host only, for commands that start and drive a whole graph of their
    own (benchmarks, the demo) beside whatever else runs here; call it before rclpy is initialised."""
    os.environ.setdefault("ROS_DOMAIN_ID", str(random.randint(120, 220)))
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")


def run_in_realtime(priority: int) -> str | None:
    """Give the calling thread SCHED_FIFO `priority` (Linux; 0 leaves it as it is), as ros2_control's
    realtime_tools does for control loops; threads it starts inherit it. Returns why not, or None:
    an unprivileged user needs an rtprio limit (`ulimit -r`, /etc/security/limits.conf)."""
    if priority == 0:
        return None
    if not 1 <= priority <= 99:
        raise ValueError(f"a SCHED_FIFO priority lies in 1..99 (0: off), got {priority}")
    if not hasattr(os, "sched_setscheduler"):
        return "this system has no SCHED_FIFO"
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except OSError as exc:
        return f"SCHED_FIFO priority {priority} refused ({exc.strerror}); allow it with an rtprio limit " \
               "(ulimit -r, /etc/security/limits.conf)"
    return None


@contextmanager
def realtime_while(priority: int):
    """Run the block at SCHED_FIFO `priority`, then give the thread back its own scheduling (its
    nice value too). A background thread that holds a lock a realtime thread waits for (the
    publisher's map snapshot) is then not preempted by every process between the two: the priority
    ceiling protocol (POSIX's PTHREAD_PRIO_PROTECT, which Python's locks lack). Where SCHED_FIFO is
    refused, the block runs as the thread is."""
    if priority == 0 or not hasattr(os, "sched_getscheduler"):
        yield
        return
    policy, param = os.sched_getscheduler(0), os.sched_getparam(0)
    raised = policy != os.SCHED_FIFO and run_in_realtime(priority) is None
    try:
        yield
    finally:
        if raised:
            os.sched_setscheduler(0, policy, param)


def run_in_background():
    """Lower the calling thread's CPU priority (nice +10, Linux): map publication and checker rebuilds
    yield to the sensor pipeline on a small computer, and take idle cores freely."""
    if hasattr(os, "setpriority"):
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(19, os.getpriority(os.PRIO_PROCESS, tid) + 10))


def declare_parameters(node, parameters: dict) -> dict:
    """Declare {name: (default, description)} with descriptors and return their values.

    A None default declares a dynamically typed parameter that may stay unset. A float parameter
    takes an integer too (`-p rebuild_share:=1`, `publish_period: 1` in a file), which ROS would
    refuse as the wrong type; anything else there is a ValueError naming the parameter."""
    values = {}
    for name, (default, description) in parameters.items():
        real = isinstance(default, float)
        node.declare_parameter(name, default, ParameterDescriptor(description=description,
                                                                  dynamic_typing=default is None or real))
        values[name] = node.get_parameter(name).value
        if real:
            if isinstance(values[name], bool) or not isinstance(values[name], (int, float)):
                raise ValueError(f"parameter {name} must be a number, got {values[name]!r}")
            values[name] = float(values[name])
    return values


def camera_extrinsics(namespaces: list[str], flat, calibration_file: str) -> dict[str, np.ndarray]:
    """T_lidar_cam of every camera namespace: from 16 numbers per camera, or from a calibration.yaml."""
    if flat is not None and len(flat) > 0:
        values = np.asarray(flat, dtype=float)
        if values.size != 16 * len(namespaces):
            raise ValueError(f"camera_extrinsics needs 16 numbers per camera ({16 * len(namespaces)} for "
                             f"{len(namespaces)} cameras), got {values.size}")
        return {ns: check_rigid(T, f"camera_extrinsics of {ns}") for ns, T in zip(namespaces, values.reshape(-1, 4, 4))}
    if not calibration_file:
        raise ValueError("no extrinsics: set camera_extrinsics or calibration_file")
    if not Path(calibration_file).exists():
        raise ValueError(f"calibration_file {calibration_file} does not exist")
    by_namespace = {c.image_topic.rsplit("/", 1)[0]: c.T_lidar_cam for c in load_calibration(calibration_file).cameras}
    missing = [ns for ns in namespaces if ns not in by_namespace]
    if missing:
        raise ValueError(f"{calibration_file} has no camera for {missing} (it has {sorted(by_namespace)})")
    return {ns: check_rigid(by_namespace[ns], f"T_lidar_cam of {ns}") for ns in namespaces}


class Diagnostics:
    """Counters (in, out, dropped, malformed, ...) and latency of a node, published on /diagnostics
    once a second; each kind of bad input is logged once, then only counted. Safe to call from the
    node's worker threads beside its executor."""

    def __init__(self, node, period_s: float = 1.0):
        self.node = node
        self.counts = Counter()
        self.latencies: list[float] = []
        self.busy_s = 0.0  # total processing time since start, for throughput accounting
        self._warned: set[str] = set()
        self._lock = threading.Lock()
        self._publisher = node.create_publisher(DiagnosticArray, "/diagnostics", 10)
        node.create_timer(period_s, self.publish)

    def count(self, key: str, n: int = 1):
        with self._lock:
            self.counts[key] += n

    def gauge(self, key: str, value: int):
        """A value reported as it stands (a stamp, a version), not summed."""
        with self._lock:
            self.counts[key] = value

    def latency(self, seconds: float):
        with self._lock:
            self.latencies.append(seconds)
            self.busy_s += seconds

    def malformed(self, kind: str, error: Exception | str):
        """Count a rejected input; log the first of its kind as a warning, the rest are counted."""
        with self._lock:
            self.counts["malformed"] += 1
            self.counts[f"malformed_{kind}"] += 1
            first = kind not in self._warned
            self._warned.add(kind)
        if first:
            self.node.get_logger().warning(f"rejected {kind}: {error} (further ones are only counted in /diagnostics)")

    def publish(self):
        with self._lock:
            values = dict(self.counts, busy_s=self.busy_s, cpu_s=time.process_time())  # cpu_s: the whole process
            if self.latencies:
                values["latency_mean_ms"] = 1e3 * sum(self.latencies) / len(self.latencies)
                values["latency_max_ms"] = 1e3 * max(self.latencies)
                self.latencies.clear()
        status = DiagnosticStatus(level=DiagnosticStatus.OK, name=self.node.get_fully_qualified_name(),
                                  message="running", hardware_id="depth_completion_ros",
                                  values=[KeyValue(key=k, value=f"{v:.4g}" if isinstance(v, float) else str(v))
                                          for k, v in sorted(values.items())])
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self._publisher.publish(msg)


def spin_forever(executor, node, until=lambda: False):
    """Spin until shutdown or `until()`; a message that fails to come in (rclpy raises from inside the
    executor) is logged and counted, and the node goes on. A callback that fails because the context
    was shut down under it (Ctrl-C, the launcher's SIGINT) ends the spin quietly instead."""
    while rclpy.ok(context=node.context) and not until():
        try:
            executor.spin_once(timeout_sec=0.1)
        except (KeyboardInterrupt, ExternalShutdownException):
            raise
        except RuntimeError as exc:
            if not rclpy.ok(context=node.context):
                return
            getattr(node, "diagnostics", None) and node.diagnostics.count("executor_errors")
            node.get_logger().error(f"a callback failed and was skipped: {exc}")


def init_node_process(args=None):
    """What a node's process does first: glibc reusing message buffers, the graph's DDS profile, rclpy."""
    reuse_large_buffers()
    use_graph_transport()
    rclpy.init(args=args)


def node_executor():
    """The executor a node's process spins: rclpy's EventsExecutor, which dispatches each message from
    C++ as it comes, where SingleThreadedExecutor rebuilds a wait set in Python for every callback:
    a 1.6 MB image taken cost 1.15-1.27 ms of CPU against 1.69-2.20 ms (the AMD EPYC), and a node
    graph takes about 300 messages a second."""
    return EventsExecutor()


def spin(node_class, args=None):
    """The main loop of a node's console script: init, spin until Ctrl-C or shutdown, clean up."""
    init_node_process(args)
    node = node_class()
    executor = node_executor()
    executor.add_node(node)
    try:
        spin_forever(executor, node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
