"""What every node shares: QoS profiles, the main loop, and per-second diagnostics."""

from __future__ import annotations

from collections import Counter

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.executors import ExternalShutdownException
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

SENSOR_QOS = QoSProfile(depth=5, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE)
# Map outputs are latched: a subscriber that joins late gets the latest map at once.
LATCHED_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


class Diagnostics:
    """Counters (in, out, dropped, malformed, ...) and latency of a node, published on /diagnostics
    once a second; each kind of bad input is logged once, then only counted."""

    def __init__(self, node, period_s: float = 1.0):
        self.node = node
        self.counts = Counter()
        self.latencies: list[float] = []
        self._warned: set[str] = set()
        self._publisher = node.create_publisher(DiagnosticArray, "/diagnostics", 10)
        node.create_timer(period_s, self.publish)

    def count(self, key: str, n: int = 1):
        self.counts[key] += n

    def latency(self, seconds: float):
        self.latencies.append(seconds)

    def malformed(self, kind: str, error: Exception | str):
        """Count a rejected input; log the first of its kind as a warning, the rest are counted."""
        self.counts["malformed"] += 1
        self.counts[f"malformed_{kind}"] += 1
        if kind not in self._warned:
            self._warned.add(kind)
            self.node.get_logger().warning(f"rejected {kind}: {error} (further ones are only counted in /diagnostics)")

    def publish(self):
        values = dict(self.counts)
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


def spin(node_class, args=None):
    """The main loop of a node's console script: init, spin until Ctrl-C or shutdown, clean up."""
    rclpy.init(args=args)
    node = node_class()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
