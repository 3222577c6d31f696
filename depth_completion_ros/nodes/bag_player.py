"""bag_player: replays a bag (ROS 1 .bag, ROS 2 mcap or sqlite3) into the graph, as stored.

Messages go out as serialized CDR (ROS 1 messages converted by rosbags), never deserialised, with
`/clock` at each message's log time. An NCD `registered_poses.csv` can be given: its poses go out
as Odometry on `odometry_topic`, merged in time. `pacing: realtime` keeps the log's timing (scaled
by `rate`); `lockstep` waits, before each scan the graph integrates (every `every_nth_scan`-th of
`lidar_topic`), until the mapper has integrated all but the last `lockstep_window - 1` of the
ones before it, so every frame is processed and the map is deterministic; a window of 2 lets the
completion of one scan overlap the mapping of the one before. When `lockstep_max_failures` scans in a
row cannot be integrated (the mapper's `not_integrated` names why: no pose, no camera views) or time
out, lockstep stops with that cause and the node exits 1. `start` / `duration` cut the bag (seconds
from its start), `loop` replays it, `remap` renames topics ("from:=to"). A `poses_csv` that would
publish on a topic the bag carries too is refused unless `odometry_source` says which one wins.
"""

from __future__ import annotations

import heapq
import threading
from collections import deque
import time
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from diagnostic_msgs.msg import DiagnosticArray
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Header

from ..recordings.poses import read_poses_csv
from ..bagio.reader import open_bag
from ..msgs import RclpyTypes, matrix_to_odometry, ns_to_stamp, stamp_to_ns
from ..msgs.sync import EveryNthScan
from .common import (RELAY_QOS, RIG_PARAMETERS, ROS2_TYPES, Diagnostics, declare_parameters, init_node_process, node_executor,
                     spin_forever)

PARAMETERS = {
    "bag": ("", "the bag: a ROS 2 bag directory, a .bag/.mcap/.db3 file, or a folder with one .bag"),
    "rate": (1.0, "playback speed for realtime pacing (2.0: twice as fast)"),
    "start": (0.0, "seconds into the bag to start at"),
    "duration": (0.0, "seconds to play (0: to the end)"),
    "loop": (False, "play the bag again when it ends"),
    "remap": (None, "topic renames, a list of '/from:=/to'"),
    "pacing": ("realtime", "realtime | lockstep (wait for the mapper after every integrated scan)"),
    "lockstep_timeout": (60.0, "seconds lockstep waits for the mapper before going on (and warning)"),
    "lockstep_window": (2, "integrated scans lockstep lets be in flight (1: wait for each before the next)"),
    "lockstep_max_failures": (3, "scans in a row that may fail to integrate (no pose, no camera views, a timeout) "
                                 "before lockstep stops with the cause"),
    "poses_csv": ("", "an NCD registered_poses.csv to publish as Odometry on odometry_topic"),
    "odometry_source": ("", "which wins when poses_csv would publish on a topic the bag carries too: csv | bag "
                            "(empty: refuse to play)"),
    "lidar_frame": ("os1_lidar", "child frame of the Odometry from poses_csv"),
    "exit_on_end": (True, "stop the node when the bag has played"),
    "wait_for_graph": (120.0, "seconds to wait, before playing, for subscribers on lidar_topic and wait_for_topics "
                              "(and, for lockstep, the mapper's integrated; a mapper compiling its kernels on a fresh "
                              "install subscribes about 40 s after it starts)"),
    "wait_for_topics": (None, "more topics that need a subscriber before playing (e.g. the completion's inputs)"),
    **{name: RIG_PARAMETERS[name] for name in ("lidar_topic", "odometry_topic", "map_frame", "every_nth_scan")},
}
PLAYER_QOS = QoSProfile(depth=100, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE)


class LockstepStalled(RuntimeError):
    """Several scans in a row could not be integrated: replaying on would build nothing."""


def parse_remaps(remaps: list[str] | None) -> dict[str, str]:
    rules = {}
    for rule in remaps or []:
        source, sep, target = rule.partition(":=")
        if not sep or not source.startswith("/") or not target.startswith("/"):
            raise ValueError(f"remap {rule!r} must read '/from:=/to'")
        rules[source] = target
    return rules


class BagPlayer(Node):
    def __init__(self, **node_options):
        super().__init__("bag_player", **node_options)
        self.p = p = declare_parameters(self, PARAMETERS)
        if p["pacing"] not in ("realtime", "lockstep"):
            raise ValueError(f"pacing must be realtime or lockstep, got {p['pacing']!r}")
        if not p["rate"] > 0 or p["start"] < 0 or p["duration"] < 0 or p["every_nth_scan"] < 1 or p["lockstep_window"] < 1 \
                or p["lockstep_max_failures"] < 1:
            raise ValueError("rate must be positive, start and duration >= 0, every_nth_scan, lockstep_window and "
                             "lockstep_max_failures >= 1")
        if p["odometry_source"] not in ("", "csv", "bag"):
            raise ValueError(f"odometry_source must be csv, bag or empty, got {p['odometry_source']!r}")
        if not p["bag"]:
            raise ValueError("parameter 'bag' is not set")
        self.remaps = parse_remaps(p["remap"])
        with open_bag(Path(p["bag"])) as reader:  # fails here, with the reason, if the bag is unreadable
            self.connections = [(c.topic, c.msgtype) for c in reader.connections]
            self.bag_start_ns = reader.start_time
        self.poses = read_poses_csv(Path(p["poses_csv"])) if p["poses_csv"] else None
        clash = [t for t, _ in self.connections if self.remaps.get(t, t) == p["odometry_topic"]] if self.poses else []
        if clash and not p["odometry_source"]:
            raise ValueError(f"poses_csv {p['poses_csv']} would publish on {p['odometry_topic']}, which the bag carries "
                             f"too ({clash[0]}): two sources of poses on one topic; leave one out, or set "
                             "odometry_source to csv or bag")
        if clash and p["odometry_source"] == "bag":
            self.poses = None
        skipped = set(clash) if p["odometry_source"] == "csv" else set()
        self.types = RclpyTypes()
        self.diagnostics = Diagnostics(self)
        self.publishers_ = {}
        for topic, msgtype in dict(self.connections).items():
            if topic in skipped:
                continue
            self.publishers_[topic] = self.create_publisher(RclpyTypes.message_class(msgtype), self.remaps.get(topic, topic), PLAYER_QOS)
        if self.poses is not None:
            from nav_msgs.msg import Odometry

            self.odometry_publisher = self.create_publisher(Odometry, p["odometry_topic"], PLAYER_QOS)
        self.clock_publisher = self.create_publisher(Clock, "/clock", 10)
        self.acked_ns = -1
        self.ack = threading.Condition()
        self.not_integrated: dict[int, str] = {}  # scan stamp -> why the mapper could not integrate it
        self.failures_in_row = 0
        self.ack_subscription = self.create_subscription(Header, "integrated", self.on_integrated, RELAY_QOS)
        self.create_subscription(DiagnosticArray, "not_integrated", self.on_not_integrated, RELAY_QOS)
        self.ack_topic = self.ack_subscription.topic_name
        self.finished = threading.Event()
        self.failed: str | None = None
        self.thread = threading.Thread(target=self.play, name="bag_player", daemon=True)
        poses_note = f"; poses from {p['poses_csv']}" if self.poses is not None else ""
        if skipped:
            poses_note += f" instead of the bag's {clash[0]}"
        self.get_logger().info(f"playing {p['bag']} ({len(self.publishers_)} topics, {p['pacing']} pacing"
                               f"{', rate ' + str(p['rate']) if p['pacing'] == 'realtime' else ''}{poses_note})")
        self.thread.start()

    def on_integrated(self, msg: Header):
        with self.ack:
            self.acked_ns = stamp_to_ns(msg.stamp)
            self.ack.notify_all()

    def on_not_integrated(self, msg: DiagnosticArray):
        with self.ack:
            self.not_integrated[stamp_to_ns(msg.header.stamp)] = msg.status[0].message if msg.status else "no reason given"
            self.ack.notify_all()

    def records(self, reader):
        """(t_ns, topic, cdr bytes) in time order: the bag's messages within start/duration, and the poses."""
        begin = self.bag_start_ns + round(self.p["start"] * 1e9)
        end = begin + round(self.p["duration"] * 1e9) if self.p["duration"] > 0 else None
        convert = not reader.is2

        def bag():
            connections = [c for c in reader.connections if c.topic in self.publishers_]
            for conn, t_ns, raw in reader.messages(connections=connections, start=begin, stop=end):
                yield t_ns, conn.topic, bytes(ROS2_TYPES.ros1_to_cdr(raw, conn.msgtype)) if convert else bytes(raw)

        def poses():
            for stamp, pose in zip(self.poses.stamps_ns, self.poses.poses):
                if stamp >= begin and (end is None or stamp < end):
                    odom = matrix_to_odometry(pose, self.p["map_frame"], self.p["lidar_frame"], int(stamp), self.types)
                    yield int(stamp), None, serialize_message(odom)

        return heapq.merge(bag(), poses(), key=lambda r: r[0]) if self.poses is not None else bag()

    def wait_for_mapper(self, stamp_ns: int):
        """Wait until the mapper has integrated the scan, or said why it could not; raise LockstepStalled
        when lockstep_max_failures scans in a row have failed."""
        with self.ack:
            arrived = self.ack.wait_for(lambda: self.acked_ns >= stamp_ns or stamp_ns in self.not_integrated
                                        or not rclpy.ok(context=self.context), timeout=self.p["lockstep_timeout"])
            reason = self.not_integrated.pop(stamp_ns, None)
            for stale in [s for s in self.not_integrated if s < stamp_ns]:
                del self.not_integrated[stale]
        if not arrived:
            self.diagnostics.count("lockstep_timeouts")
            reason = f"no 'integrated' for scan {stamp_ns} ns within lockstep_timeout ({self.p['lockstep_timeout']} s)"
            self.get_logger().warning(f"lockstep: {reason}; going on")
        if reason is None:
            self.failures_in_row = 0
            return
        self.diagnostics.count("lockstep_failures")
        self.failures_in_row += 1
        if self.failures_in_row >= self.p["lockstep_max_failures"]:
            raise LockstepStalled(f"lockstep stopped: {self.failures_in_row} scans in a row were not integrated; "
                                  f"the last: {reason}")

    def graph_ready(self) -> bool:
        """Someone takes the lidar and every wait_for_topics topic, every publisher of the player has
        matched each subscriber the graph knows of (a volatile reader misses what was sent before its
        writer matched it: the first scans, images or poses, and lockstep waits out its timeout), and
        for lockstep the acks arrive and the mapper takes the odometry the player publishes."""
        lockstep = self.p["pacing"] == "lockstep"
        matched = {self.remaps.get(topic, topic): pub for topic, pub in self.publishers_.items()}  # by topic published
        if self.poses is not None:
            matched[self.p["odometry_topic"]] = self.odometry_publisher
        lidar = self.remaps.get(self.p["lidar_topic"], self.p["lidar_topic"])
        odometry = self.p["odometry_topic"] if self.poses is not None else \
            self.remaps.get(self.p["odometry_topic"], self.p["odometry_topic"])
        checked = [lidar] + ([odometry] if lockstep and odometry in matched else [])
        if any(self.count_subscribers(t) == 0 for t in checked + list(self.p["wait_for_topics"] or [])):
            return False
        if any(pub.get_subscription_count() < self.count_subscribers(t) for t, pub in matched.items()):
            return False
        if not lockstep:
            return True
        # The node that acks (the mapper) must itself be among the lidar's and the odometry's
        # subscribers: other nodes (the sync node) take them too, and their subscriptions may be known first.
        ackers = {(i.node_namespace, i.node_name) for i in self.get_publishers_info_by_topic(self.ack_topic)}
        if not ackers or not ackers <= {(i.node_namespace, i.node_name) for i in self.get_subscriptions_info_by_topic(lidar)}:
            return False
        if odometry not in matched:
            return True
        takers = {(i.node_namespace, i.node_name) for i in self.get_subscriptions_info_by_topic(odometry)}
        return bool(ackers) and ackers <= takers

    def play(self):
        deadline = time.monotonic() + self.p["wait_for_graph"]
        while not self.graph_ready() and rclpy.ok(context=self.context):
            if time.monotonic() > deadline:
                self.get_logger().warning(f"the graph is not up after {self.p['wait_for_graph']} s; playing anyway")
                break
            time.sleep(0.05)
        try:
            while True:
                self.play_once()
                if not self.p["loop"] or not rclpy.ok(context=self.context):
                    break
                self.get_logger().info("bag ended: looping")
        except LockstepStalled as exc:
            self.failed = str(exc)
            self.get_logger().error(self.failed)
        except Exception as exc:  # a bag that breaks mid-way: say so, stop playing
            if rclpy.ok(context=self.context):  # (not just shutting down)
                self.failed = f"playback of {self.p['bag']} failed: {exc}"
                self.get_logger().error(self.failed)
        self.finished.set()

    def play_once(self):
        lockstep = self.p["pacing"] == "lockstep"
        integrated, in_flight, wall0, log0 = EveryNthScan(self.p["every_nth_scan"]), deque(), None, None
        with self.ack:
            self.acked_ns = -1
            self.not_integrated.clear()
        with open_bag(Path(self.p["bag"])) as reader:
            for t_ns, topic, cdr in self.records(reader):
                if not rclpy.ok(context=self.context):
                    return
                if topic == self.p["lidar_topic"] and integrated.keep(t_ns) and lockstep:
                    if len(in_flight) >= self.p["lockstep_window"]:
                        self.wait_for_mapper(in_flight.popleft())
                    in_flight.append(t_ns)
                if not lockstep:
                    wall0, log0 = (time.monotonic(), t_ns) if wall0 is None else (wall0, log0)
                    delay = wall0 + (t_ns - log0) * 1e-9 / self.p["rate"] - time.monotonic()
                    if delay > 0:
                        time.sleep(delay)
                self.clock_publisher.publish(Clock(clock=ns_to_stamp(t_ns, self.types)))
                (self.odometry_publisher if topic is None else self.publishers_[topic]).publish(cdr)
                self.diagnostics.count("messages_out")
        while in_flight:
            self.wait_for_mapper(in_flight.popleft())
        self.diagnostics.count("passes_completed")
        self.get_logger().info(f"bag played: {self.diagnostics.counts['messages_out']} messages")


def main(args=None):
    """Play until the bag ends (with exit_on_end) or Ctrl-C; exit 1 if the bag could not be played."""
    init_node_process(args)
    try:
        node = BagPlayer()
    except ValueError as exc:
        print(f"bag_player: error: {exc}")
        rclpy.try_shutdown()
        raise SystemExit(1) from None
    executor = node_executor()
    executor.add_node(node)
    try:
        spin_forever(executor, node, until=lambda: node.p["exit_on_end"] and node.finished.is_set())
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    raise SystemExit(1 if node.failed else 0)


if __name__ == "__main__":
    main()
