"""depth_completion: dense depth and its uncertainty from every camera's image and sparse depth.

Pairs `<ns>/image_sync` with `<ns>/sparse_depth` by exact stamp and completes them with the network
(the bundled `default` unless `model` names a checkpoint) or a baseline (`linear`, `ipbasic`),
publishing `<ns>/depth` and `<ns>/depth_uncertainty` (32FC1, metres; sigma) as the map fuses them
(pipeline.completion_for_map, as `dcr map` does): the lidar's own returns kept as measured with the
sensor's sigma, and, unless `fuse_untrusted`, sigma infinite where the completion is not trusted
(pixels the lidar does not bracket, pixels on depth edges), so the map rejects them. Each camera
holds only its newest pair (`pending_per_camera` of them in lockstep), and the cameras are served
a frame at a time to each worker, in turn (msgs.sync.NewestRoundRobin): when pairs come faster than the network
completes them, the older ones are dropped and counted, no queue grows, no camera starves, and every
view leaves one network step after it was taken up (a batch of all the cameras would hold each back
for the others, for about 5 % more frames a second on a CPU). `workers` threads complete at once,
each its own camera's frame, so a camera's views leave in order.
"""

from __future__ import annotations

import os
import threading
import time

from rclpy.node import Node
from sensor_msgs.msg import Image

from ..msgs import RclpyTypes, array_to_image, image_to_array, stamp_to_ns
from ..msgs.sync import ExactPairs, NewestRoundRobin
from ..pipeline import completion_for_map
from .common import RELAY_QOS, RIG_PARAMETERS, Diagnostics, declare_parameters, spin

PARAMETERS = {
    "camera_namespaces": RIG_PARAMETERS["camera_namespaces"],
    "model": ("default", "bundled network (default, fast: half width for two-core CPUs, kitti), a checkpoint path, or a baseline (linear, ipbasic)"),
    "device": ("auto", "torch device for networks: auto | cpu | cuda"),
    "precision": ("auto", "network precision: auto | float32 | bfloat16"),
    "backend": ("auto", "network runtime: auto (the fastest measured here that matches torch) | torch | onnxruntime | openvino"),
    "threads": (0, "CPU threads for the network (0: half of this computer's cores, the rest left to the mapper, as dcr "
                   "map does; see completion.inference.use_inference_threads)"),
    "workers": (0, "frames completed at once, each by a thread of its own on `threads` threads (0: as many as "
                   "this computer's cores hold, at most one per camera; 2 on 2 cores): a worker that the mapper "
                   "preempts holds up only its own frame, where the threads of one frame wait for each other"),
    "target_rate": (0.0, "Hz per camera to complete at most (sensor time; 0: as fast as the CPU allows): the frames "
                         "between are skipped and counted, leaving the CPU to the mapper"),
    "pending_per_camera": (1, "pairs each camera keeps waiting, completed oldest first (1: only the newest, in realtime; "
                              "lockstep pacing sets lockstep_window, so no frame is dropped)"),
    "fuse_untrusted": RIG_PARAMETERS["fuse_untrusted"],
}
PAIR_BUFFER = 10  # unmatched images or sparse depths kept per camera while their partner is on its way


class DepthCompletion(Node):
    def __init__(self, **node_options):
        super().__init__("depth_completion", **node_options)
        self.p = declare_parameters(self, PARAMETERS)
        from ..completion.inference import make_completer, use_inference_threads  # torch loads here, not at import

        threads = use_inference_threads(self.p["threads"])
        if self.p["workers"] < 0:
            raise ValueError(f"workers must be >= 0, got {self.p['workers']}")
        self.namespaces = list(self.p["camera_namespaces"])
        workers = self.p["workers"] or max(1, min(len(self.namespaces), len(os.sched_getaffinity(0)) // threads))
        self.completer = make_completer(self.p["model"], self.p["device"], self.p["precision"], self.p["backend"],
                                        streams=workers)
        self.types = RclpyTypes()
        self.diagnostics = Diagnostics(self)
        self.pairs = {ns: ExactPairs(PAIR_BUFFER) for ns in self.namespaces}  # image_sync + sparse_depth
        if self.p["pending_per_camera"] < 1:
            raise ValueError(f"pending_per_camera must be >= 1, got {self.p['pending_per_camera']}")
        # ns -> (stamp, image msg, image, sparse) of the pairs to complete next
        self.newest = NewestRoundRobin(self.namespaces, self.p["pending_per_camera"])
        self.last_completed_ns = {}  # ns -> stamp of the last pair taken for completion (for target_rate)
        self.condition = threading.Condition()
        self.running = True
        self.publishers_ = {ns: (self.create_publisher(Image, f"{ns}/depth", RELAY_QOS),
                                 self.create_publisher(Image, f"{ns}/depth_uncertainty", RELAY_QOS))
                            for ns in self.namespaces}
        for ns in self.namespaces:
            self.create_subscription(Image, f"{ns}/image_sync", lambda m, ns=ns: self.on_half(ns, 0, m), RELAY_QOS)
            self.create_subscription(Image, f"{ns}/sparse_depth", lambda m, ns=ns: self.on_half(ns, 1, m), RELAY_QOS)
        self.workers = [threading.Thread(target=self.complete_loop, name=f"depth_completion_{k}", daemon=True)
                        for k in range(workers)]
        for worker in self.workers:
            worker.start()
        self.get_logger().info(f"completing {self.namespaces} with {self.p['model']!r}: {workers} at once, "
                               f"on {threads} threads each")

    def on_half(self, ns: str, which: int, msg: Image):
        stamp = stamp_to_ns(msg.header.stamp)
        try:
            array = image_to_array(msg, ("mono8", "32FC1")[which])
            if array.size == 0:
                raise ValueError("the image is empty")
        except ValueError as exc:
            self.diagnostics.malformed(("image_sync", "sparse_depth")[which], exc)
            return
        self.diagnostics.count("messages_in")
        pairs, dropped = self.pairs[ns], self.pairs[ns].dropped
        pair = pairs.add(which, stamp, (msg, array))
        if pairs.dropped > dropped:
            self.diagnostics.count("dropped_unpaired", pairs.dropped - dropped)
        if pair is None:
            return
        (image_msg, image), (_, sparse) = pair
        if image.shape != sparse.shape:
            self.diagnostics.malformed("size", f"{ns}: image {image.shape} and sparse depth {sparse.shape} differ")
            return
        with self.condition:
            last = self.last_completed_ns.get(ns)
            if self.p["target_rate"] > 0 and last is not None and stamp > last and stamp - last < 1e9 / self.p["target_rate"]:
                self.diagnostics.count("skipped_for_rate")
                return
            if self.newest.offer(ns, (stamp, image_msg, image, sparse)):
                self.diagnostics.count("dropped")
            self.condition.notify()

    def next_frame(self):
        """(ns, pair) of the next camera in turn that holds a pair (None once stopped); marks it taken up."""
        with self.condition:
            while self.running:
                taken = self.newest.pop()
                if taken is not None:
                    ns, (stamp, *_) = taken
                    self.last_completed_ns[ns] = stamp
                    return taken
                self.condition.wait(timeout=0.05)
        return None

    def complete_loop(self):
        from ..completion.inference import use_inference_threads

        use_inference_threads(self.p["threads"])  # numba's threads are this thread's own
        while self.running:
            taken = self.next_frame()
            if taken is None:
                continue
            try:
                self.complete_and_publish(*taken)
            finally:
                with self.condition:
                    self.newest.done(taken[0])
                    self.condition.notify_all()

    def complete_and_publish(self, ns: str, pair: tuple):
        stamp, image_msg, image, sparse = pair
        t0 = time.perf_counter()
        try:
            depth, sigma = self.completer.complete(image, sparse)
        except (ValueError, RuntimeError) as exc:  # the network refusing a frame must not stop the node
            self.diagnostics.malformed("frame", exc)
            return
        if not self.context.ok():
            return
        depth, sigma = completion_for_map(depth, sigma, sparse, self.p["fuse_untrusted"])
        frame = image_msg.header.frame_id
        depth_pub, sigma_pub = self.publishers_[ns]
        depth_pub.publish(array_to_image(depth, "32FC1", frame, stamp, self.types))
        sigma_pub.publish(array_to_image(sigma, "32FC1", frame, stamp, self.types))
        self.diagnostics.count("completed")
        self.diagnostics.latency(time.perf_counter() - t0)

    def destroy_node(self):
        with self.condition:
            self.running = False
            self.condition.notify_all()
        for worker in self.workers:
            worker.join(timeout=10)
        return super().destroy_node()


def main(args=None):
    spin(DepthCompletion, args)


if __name__ == "__main__":
    main()
