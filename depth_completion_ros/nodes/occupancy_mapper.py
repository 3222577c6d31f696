"""occupancy_mapper: the multi-resolution occupancy map, fused from kept scans and completed depth.

Fuses every `every_nth_scan`-th scan of `lidar_topic`, of it the beams the input keeps, as a
360-degree scan (raw16, raw64, completed) or, in the paper's
camera-view protocol (sparse16, sparse64), projected into every camera of `<ns>/camera_info` as a
sparse depth image; for the completing inputs (completed, completed_only) it fuses the `<ns>/depth`
and `<ns>/depth_uncertainty` of every camera for it (rho rejection in the map). Each is fused at the
pose interpolated from the odometry and the static extrinsics. A scan and its views are fused together,
in stamp order, on a worker thread (the map is not thread-safe, so one fuses at a time); after each
the stamp goes out on `integrated`; a scan that cannot be fused, or is fused without any of its
cameras' views, goes out on `not_integrated` (DiagnosticArray: the scan's stamp and the reason), so
lockstep replay can stop with the cause instead of waiting. Every `publish_period` seconds, if the map changed and someone
listens (at once for a listener that has just come, such as a planner that listens only while it wants
a map), a publisher thread takes a copy of the map (the only moment it holds up fusion) and
publishes latched: `occupied_cells` (PointCloud2 of occupied voxel centres),
`occupied_cells_vis_array` (MarkerArray, one CUBE_LIST per octree depth), optionally
`free_cells_vis_array`, and `map_voxels` (every known leaf, all-free cubes merged, for planners); and,
not latched (the last 10 kept for late joiners), `map_voxels_updates`: the whole content of every
`update_tile`-voxel tile that changed since the previous publication (msgs.map_voxels says how to
apply them; MapVoxelsAssembler does it). Services: `~/save_map`
(map file and mesh into `map_dir`) and `~/reset`. With `map_file`, the map saved there is loaded at
start (and published) and, every `autosave_period` seconds when it changed, saved there atomically
with the stamp of the last scan fused, so a mapper that is killed and started again on the same
file goes on from its last save: scans up to that stamp (a bag replayed again) are acked as
already in the map, not fused twice. Before it subscribes, every map kernel runs once on a throwaway
map, so that numba compiles (or loads) none of them mid-run, holding up fusion.
"""

from __future__ import annotations

import math
import sys
import threading
import time
from collections import deque
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from std_msgs.msg import Header
from std_srvs.srv import Empty, Trigger
from visualization_msgs.msg import MarkerArray

from ..bagio.frames import scan_arrays
from ..mapping import MapConfig, OccupancyMap
from ..mapping.kernels import ROOT_SCALE
from ..mapping.octree import finest_voxels
from ..msgs import (XYZ_DTYPE, RclpyTypes, array_to_cloud, camera_info_to_camera, image_to_array, leaves_to_cloud,
                    make_header, pose_msg_to_matrix, stamp_to_ns)
from ..msgs.map_voxels import MapVoxelsDiff, records_to_cloud
from ..msgs.markers import leaves_to_markers
from ..msgs.sync import EveryNthScan, ExactPairs, ScanAssembler
from ..pipeline import BODY_RADIUS_M, PipelineConfig, ReconstructionPipeline
from ..sensors.lidar import LIDARS
from ..sensors.se3 import PoseBuffer
from .common import (LATCHED_QOS, POSE_QOS, RELAY_QOS, RIG_PARAMETERS, SENSOR_QOS, Diagnostics, camera_extrinsics,
                     cloud_from_cdr, declare_parameters, realtime_while, run_in_background, run_in_realtime, spin)

MAX_BACKLOG = 3  # ready scans beyond which the older are fused without their views (above lockstep's window)
GIL_SWITCH_S = 0.0005  # the interpreter's switch interval in the mapper's process (Python's default: 0.005)
PUBLISH_POLL_S = 0.05  # how often the publisher thread looks for a due map topic
MAX_BACKLOG_SCANS = 40  # ready scans beyond which the oldest are dropped (8 s of the 5 Hz lidar)

PARAMETERS = {
    **RIG_PARAMETERS,
    "lidar_model": ("os1-64", f"the lidar's beam layout: {sorted(LIDARS)}"),
    "voxel_size": (0.065, "metres: the finest voxel (the paper's 0.065 m)"),
    "rejection_ratio": (2.0, "rho: completed depth with sigma_p > rho * sigma(d) is not fused"),
    "map_threads": (2, "threads for one frame's voxel updates"),
    "fusion_priority": (1, "SCHED_FIFO priority of the fusion thread and its voxel-update threads, and of the "
                           "publisher's copy of the map (Linux, 1-99; 0: ordinary scheduling): a scan then waits for "
                           "no other process's CPU time, only for the fusion before it; refused without an rtprio "
                           "limit, which is logged, and fusion goes on"),
    "publish_period": (1.0, "seconds between a map topic's publications (when the map changed and someone listens; "
                            "a listener that has just come gets a changed map at once)"),
    "publish_free_cells": (False, "also publish free_cells_vis_array"),
    "update_tile": (32, "voxels: the edge of the tiles map_voxels_updates replaces whole (a power of two)"),
    "colour_by_height": (True, "colour the markers by height (else one colour)"),
    "camera_timeout": (0.0, "seconds a scan waits for its cameras' completed depth (0: every scan is fused as soon "
                            "as its pose is known and each view when it comes; lockstep sets lockstep_timeout, so a "
                            "scan and its views are fused together as dcr map does)"),
    "max_view_age": (1.0, "seconds of sensor time a completed view may lag the newest scan and still be fused"),
    "map_dir": ("map", "folder ~/save_map writes map.npz and mesh.ply into"),
    "body_radius": (BODY_RADIUS_M, "metres: the ball around the lidar the robot's body fills, fused free with every "
                                   "360-degree scan so the robot's own pose can start a plan (0: off)"),
    "map_file": ("", "a map file (.npz) loaded at start if it exists, and saved into every autosave_period"),
    "autosave_period": (0.0, "seconds between atomic saves of a changed map into map_file (0: never)"),
}
# The fields a loaded map's cells were fused with: they must match this node's to go on fusing into it.
MAP_FILE_FIELDS = ("resolution", "l_min", "weight_cap")


class OccupancyMapper(Node):
    def __init__(self, **node_options):
        super().__init__("occupancy_mapper", **node_options)
        self.p = p = declare_parameters(self, PARAMETERS)
        if p["lidar_model"] not in LIDARS:
            raise ValueError(f"lidar_model must be one of {sorted(LIDARS)}, got {p['lidar_model']!r}")
        if p["update_tile"] < 1 or p["update_tile"] & (p["update_tile"] - 1) or p["update_tile"] > 1 << ROOT_SCALE:
            raise ValueError(f"update_tile must be a power of two from 1 to {1 << ROOT_SCALE} voxels, got {p['update_tile']}")
        if not 0 <= p["fusion_priority"] <= 99:
            raise ValueError(f"fusion_priority must lie in 0..99 (0: ordinary scheduling), got {p['fusion_priority']}")
        if not p["publish_period"] > 0:
            raise ValueError(f"publish_period must be positive, got {p['publish_period']}")
        if p["autosave_period"] < 0 or (p["autosave_period"] > 0 and not p["map_file"]):
            raise ValueError(f"autosave_period must be >= 0 and needs map_file, got {p['autosave_period']} and "
                             f"{p['map_file']!r}")
        config = MapConfig(resolution=p["voxel_size"], max_range=p["max_range"], rejection_ratio=p["rejection_ratio"],
                           threads=p["map_threads"])
        self.pipeline = ReconstructionPipeline(self.initial_map(config), LIDARS[p["lidar_model"]],
                                               PipelineConfig(p["input"], p["keep_every_nth_ring"], p["body_radius"]))
        self.namespaces = list(p["camera_namespaces"]) if self.pipeline.uses_cameras else []
        self.view_namespaces = self.namespaces if self.pipeline.config.completes else []  # completed depth comes in
        self.T_lidar_cam = camera_extrinsics(self.namespaces, p["camera_extrinsics"], p["calibration_file"]) \
            if self.namespaces else {}
        self.types = RclpyTypes()
        self.diagnostics = Diagnostics(self)
        self.lock = threading.Condition()  # inputs: poses, assembler, camera models
        self.map_lock = threading.Lock()  # the map: one integrate, reset, save or snapshot at a time
        self.poses = PoseBuffer()
        self.assembler = ScanAssembler(self.view_namespaces, p["sync_slop"], p["camera_timeout"])
        self.cameras = {}
        self.pairs = {ns: ExactPairs() for ns in self.view_namespaces}  # depth + depth_uncertainty
        self.loose_views: deque = deque()  # (ns, stamp, (depth, sigma, camera)) that came after their scan went
        self.last_scan_ns: int | None = None
        self.last_fused_ns: int | None = self.pipeline.map.meta.get("last_scan_ns")  # saved with the map
        self.resume_after_ns = self.last_fused_ns  # scans up to here are in the loaded map already
        self.version = 0 if self.pipeline.map.num_blocks == 0 else 1  # a loaded map is published like a fused one
        self.saved_version = self.version
        self.published = {}  # topic -> map version it last carried (none until the first frame)
        self.published_at = {}  # topic -> monotonic time it last went out
        self.publishing = (0.0, 0.0)  # monotonic start and end (inf while it runs) of the latest publication
        self.running = True
        self.stopping = threading.Event()

        self.integrated_publisher = self.create_publisher(Header, "integrated", RELAY_QOS)
        self.not_integrated_publisher = self.create_publisher(DiagnosticArray, "not_integrated", RELAY_QOS)
        self.map_publishers = {name: self.create_publisher(kind, name, LATCHED_QOS) for name, kind in (
            ("occupied_cells", PointCloud2), ("occupied_cells_vis_array", MarkerArray), ("map_voxels", PointCloud2),
            *((("free_cells_vis_array", MarkerArray),) if p["publish_free_cells"] else ()))}
        self.map_publishers["map_voxels_updates"] = self.create_publisher(PointCloud2, "map_voxels_updates", RELAY_QOS)
        self.map_diff = MapVoxelsDiff(p["update_tile"] * config.resolution)
        self.diff_current = False  # whether map_diff holds the last map published (else the next update is whole)
        self.warm_up_kernels(config)
        # The lidar itself, not a node's relay of it: a scan's way to the map passes no other process.
        self.kept_scans = EveryNthScan(p["every_nth_scan"])
        self.create_subscription(PointCloud2, p["lidar_topic"], self.on_scan, SENSOR_QOS, raw=True)
        self.create_subscription(Odometry, p["odometry_topic"], self.on_odom, POSE_QOS)
        for ns in self.view_namespaces:
            self.create_subscription(Image, f"{ns}/depth", lambda m, ns=ns: self.on_half(ns, 0, m), RELAY_QOS)
            self.create_subscription(Image, f"{ns}/depth_uncertainty", lambda m, ns=ns: self.on_half(ns, 1, m), RELAY_QOS)
        for ns in self.namespaces:
            self.create_subscription(CameraInfo, f"{ns}/camera_info", lambda m, ns=ns: self.on_info(ns, m), SENSOR_QOS)
        self.create_service(Trigger, "~/save_map", self.on_save)
        self.create_service(Empty, "~/reset", self.on_reset)
        self.worker = threading.Thread(target=self.integrate_loop, name="occupancy_mapper", daemon=True)
        self.publisher_thread = threading.Thread(target=self.publish_loop, name="map_publisher", daemon=True)
        self.worker.start()
        self.publisher_thread.start()
        if p["autosave_period"] > 0:
            self.autosave_thread = threading.Thread(target=self.autosave_loop, name="map_autosave", daemon=True)
            self.autosave_thread.start()
        self.get_logger().info(f"mapping {p['input']} at {config.resolution} m, rho {config.rejection_ratio}, "
                               f"cameras {self.namespaces or 'none'}")

    def initial_map(self, config: MapConfig) -> OccupancyMap:
        """An empty map, or the one saved in map_file (if it exists), to go on fusing into."""
        path = Path(self.p["map_file"]) if self.p["map_file"] else None
        if path is None or not path.exists():
            return OccupancyMap(config)
        try:
            occupancy = OccupancyMap.load(path)
        except ValueError as exc:
            raise ValueError(f"map_file: {exc} (move it away to start an empty map)") from exc
        stored = occupancy.config.to_dict()
        differ = [f"{k} {stored[k]} (this node: {getattr(config, k)})" for k in MAP_FILE_FIELDS if stored[k] != getattr(config, k)]
        if differ:
            raise ValueError(f"map_file {path} was built with {', '.join(differ)}: it cannot be fused into")
        occupancy.config = config
        self.get_logger().info(f"loaded {path}: {occupancy.num_blocks} blocks, {occupancy.free_volume():.1f} m³ free, "
                               f"{occupancy.occupied_volume():.1f} m³ occupied")
        return occupancy

    def warm_up_kernels(self, config: MapConfig):
        """Every numba kernel fusion, publication and saving run, compiled or loaded from numba's cache
        before the first scan (OccupancyMap.warm_up): one compiled mid-run holds the interpreter lock for
        seconds, and fusion with it."""
        t0 = time.perf_counter()
        rows = OccupancyMap.warm_up(config)
        MapVoxelsDiff(self.map_diff.tile).changes(rows[:, :3], rows[:, 3], rows[:, 4])
        self.get_logger().info(f"map kernels ready in {time.perf_counter() - t0:.1f} s")

    def autosave_loop(self):
        """Save a changed map into map_file every autosave_period (atomically: never half a file)."""
        run_in_background()
        while not self.stopping.wait(self.p["autosave_period"]):
            self.autosave()

    def autosave(self):
        if self.version == self.saved_version:
            return
        t0 = time.perf_counter()
        version, occupancy = self.snapshot()
        try:
            occupancy.save(self.p["map_file"])
        except (OSError, ValueError) as exc:
            self.diagnostics.malformed("autosave", f"could not save the map into {self.p['map_file']}: {exc}")
            return
        self.saved_version = version
        self.diagnostics.count("autosaves")
        self.diagnostics.gauge("autosaved_version", version)
        self.diagnostics.gauge("last_autosave_ms", round(1e3 * (time.perf_counter() - t0)))

    # ------------------------------------------------------------------ inputs (executor thread)
    def on_odom(self, msg: Odometry):
        try:
            stamp, pose = stamp_to_ns(msg.header.stamp), pose_msg_to_matrix(msg)
            with self.lock:
                latest = self.poses.latest_ns
                outcome = self.poses.offer(stamp, pose)
                if outcome == "duplicate":
                    self.diagnostics.count("odometry_duplicates")
                    return
                if outcome == "restarted":
                    self.diagnostics.malformed("odometry_backwards", f"pose stamp {stamp} ns after {latest} ns; poses restart")
                self.lock.notify()
        except ValueError as exc:
            self.diagnostics.malformed("odometry", exc)

    def on_scan(self, cdr: bytes):
        self.diagnostics.count("scans_in")
        try:
            msg = cloud_from_cdr(cdr)
        except ValueError as exc:
            self.diagnostics.malformed("cloud", exc)
            return
        stamp = stamp_to_ns(msg.header.stamp)
        if not self.kept_scans.keep(stamp):
            return
        try:
            xyz, rings = self.pipeline.config.kept_returns(*scan_arrays(msg))
            if len(xyz) == 0:
                raise ValueError("no finite returns on the kept beams")
        except ValueError as exc:
            self.diagnostics.malformed("cloud", exc)
            return
        if self.resume_after_ns is not None:
            if stamp <= self.resume_after_ns:
                self.diagnostics.count("scans_already_in_map")
                self.integrated_publisher.publish(make_header(self.p["map_frame"], stamp, self.types))
                return
            self.resume_after_ns = None  # past the loaded map: from here on, scans as they come
        with self.lock:
            if self.last_scan_ns is not None and stamp <= self.last_scan_ns:
                self.diagnostics.malformed("stamp_backwards", f"scan stamp {stamp} ns after {self.last_scan_ns} ns; "
                                                              "waiting scans dropped, the map is kept")
                self.assembler.forget_after(stamp)
            self.last_scan_ns = stamp
            self.assembler.add_scan(stamp, (xyz, rings), time.monotonic())
            self.lock.notify()

    def on_info(self, ns: str, msg: CameraInfo):
        try:
            camera = camera_info_to_camera(msg)
        except ValueError as exc:
            self.diagnostics.malformed("camera_info", exc)
            return
        with self.lock:
            self.cameras[ns] = camera

    def on_half(self, ns: str, which: int, msg: Image):
        stamp = stamp_to_ns(msg.header.stamp)
        try:
            array = image_to_array(msg, "32FC1")
            if array.size == 0:
                raise ValueError("the image is empty")
        except ValueError as exc:
            self.diagnostics.malformed(("depth", "depth_uncertainty")[which], exc)
            return
        pair = self.pairs[ns].add(which, stamp, array)
        if pair is None:
            return
        depth, sigma = pair
        with self.lock:
            camera = self.cameras.get(ns)
            if camera is None or camera.shape != depth.shape or sigma.shape != depth.shape:
                why = f"no camera_info on {ns}/camera_info yet" if camera is None else \
                    f"{ns}: depth {depth.shape}, sigma {sigma.shape} and camera_info {camera.shape} disagree"
                self.diagnostics.malformed("depth", why)
                return
            if not self.assembler.add_view(ns, stamp, (depth, sigma, camera)):
                self.loose_views.append((ns, stamp, (depth, sigma, camera)))
            self.lock.notify()

    # ------------------------------------------------------------------ fusion (worker thread)
    def integrate_loop(self):
        """Fuse ready scans in stamp order, and a view that came on its own only when no scan is ready
        (one at a time, looking for scans between them), so a view delays a scan by at most its own
        fusion. Behind by more than MAX_BACKLOG scans (realtime input faster than this computer maps),
        the older ones are fused from the lidar alone, which is cheap, and beyond MAX_BACKLOG_SCANS the
        oldest are dropped: the map keeps up with the lidar first. The thread runs at fusion_priority
        (its voxel-update threads, started from it, too), so the other processes of a small computer
        take the CPU only between fusions."""
        # Between its kernels fusion needs the interpreter lock, which the executor and the publisher
        # hand over only every switch interval (5 ms by default): a scan's few dozen hand-overs then
        # cost tens of ms.
        sys.setswitchinterval(GIL_SWITCH_S)
        refused = run_in_realtime(self.p["fusion_priority"])
        if refused:
            self.get_logger().warning(f"fusion at ordinary priority: {refused}; scans may wait for the CPU behind "
                                      "other processes (fusion_priority:=0 silences this)")
        self.diagnostics.gauge("fusion_realtime", int(self.p["fusion_priority"] > 0 and not refused))
        while self.running:
            with self.lock:
                frames = self.assembler.pop_ready(self.poses.covers, time.monotonic())
                view = None if frames else self.next_loose_view()
                if not frames and view is None:
                    self.lock.wait(timeout=0.05)
                    continue
                posed = [self.pose_frame(frame) for frame in frames]
            if view is not None:
                self.fuse_view(*view)
            if len(frames) > MAX_BACKLOG_SCANS:
                self.diagnostics.count("scans_dropped", len(frames) - MAX_BACKLOG_SCANS)
                frames, posed = frames[-MAX_BACKLOG_SCANS:], posed[-MAX_BACKLOG_SCANS:]
            for i, (frame, poses) in enumerate(zip(frames, posed)):
                if poses is None:
                    self.report_not_integrated(frame.stamp_ns, f"no_pose: no odometry on {self.p['odometry_topic']} "
                                                               f"around scan stamp {frame.stamp_ns} ns ({self.poses.span()})")
                    continue
                T_world_lidar, T_world_cams = poses
                if len(frames) - i > MAX_BACKLOG and T_world_cams:
                    self.diagnostics.count("views_skipped_behind", len(T_world_cams))
                    T_world_cams = {}
                self.fuse(frame, T_world_lidar, T_world_cams)

    def next_loose_view(self):
        """(ns, stamp, view, T_world_cam) of the oldest view that came after its scan and whose pose is
        now known, or None; views lagging the newest scan by more than max_view_age are dropped and
        counted (caller holds the lock)."""
        taken, waiting = None, deque()
        for ns, stamp, view in self.loose_views:
            if self.last_scan_ns is not None and self.last_scan_ns - stamp > self.p["max_view_age"] * 1e9:
                self.diagnostics.count("views_too_old")
            elif taken is None and self.poses.covers(stamp):
                taken = (ns, stamp, view, self.poses.at(stamp) @ self.T_lidar_cam[ns])
            else:
                waiting.append((ns, stamp, view))
        self.loose_views = waiting
        return taken

    def fuse_view(self, ns: str, stamp: int, view, T_world_cam):
        """A completed view on its own, at its own stamp's pose."""
        depth, sigma, camera = view
        try:
            with self.map_lock:
                self.pipeline.fuse_completion(depth, sigma, camera, T_world_cam)
                self.version += 1
        except ValueError as exc:
            self.diagnostics.malformed("view", exc)
            return
        self.count_view(ns, stamp)
        self.diagnostics.count("views_fused_alone")

    def count_view(self, ns: str, stamp: int):
        """Views fused, per camera, and how far (sensor time) each lagged the newest scan when fused."""
        self.diagnostics.count("views_fused")
        self.diagnostics.count(f"views_fused{ns.replace('/', '_')}")
        lag_ms = max(0, round(((self.last_scan_ns or stamp) - stamp) / 1e6))
        self.diagnostics.count("view_lag_ms_total", lag_ms)
        self.diagnostics.gauge("view_lag_ms_max", max(lag_ms, self.diagnostics.counts["view_lag_ms_max"]))

    def pose_frame(self, frame):
        """(T_world_lidar, {ns: T_world_cam}) of a frame, or None (counted) if the odometry misses it."""
        if not self.poses.covers(frame.stamp_ns):
            self.diagnostics.malformed("no_pose", f"no odometry around scan stamp {frame.stamp_ns} ns")
            return None
        cams = {}
        for ns, (stamp, _) in frame.views.items():
            if self.poses.covers(stamp):
                cams[ns] = self.poses.at(stamp) @ self.T_lidar_cam[ns]
            else:
                self.diagnostics.malformed("no_pose", f"no odometry around {ns} image stamp {stamp} ns")
        return self.poses.at(frame.stamp_ns), cams

    def fuse(self, frame, T_world_lidar, T_world_cams):
        t0 = time.perf_counter()
        queued_ms = 1e3 * (time.monotonic() - frame.arrived_s)  # for its pose, its views, the fusions before it
        xyz, rings = frame.scan
        projected = self.projected_cameras() if self.pipeline.config.projects_scan else []
        try:
            with self.map_lock:
                locked_ms = 1e3 * (time.perf_counter() - t0)  # the map held by a view's fusion or a snapshot
                self.pipeline.integrate_scan(xyz, rings, T_world_lidar, projected)
                for ns in self.view_namespaces:
                    if ns in T_world_cams:
                        depth, sigma, camera = frame.views[ns][1]
                        self.pipeline.fuse_completion(depth, sigma, camera, T_world_cams[ns])
                self.version += 1
                previous_ns, self.last_fused_ns = self.last_fused_ns, frame.stamp_ns
                self.diagnostics.gauge("map_version", self.version)
                self.diagnostics.gauge("map_mb", round(self.pipeline.map.memory_bytes() / 1e6))
        except ValueError as exc:
            self.diagnostics.malformed("frame", exc)
            self.report_not_integrated(frame.stamp_ns, f"frame: {exc}")
            return
        if self.view_namespaces and not T_world_cams and self.p["camera_timeout"] > 0:
            self.report_not_integrated(frame.stamp_ns, f"no_camera: no completed depth on {', '.join(self.view_namespaces)} "
                                                       f"within camera_timeout ({self.p['camera_timeout']} s) of the scan")
        self.diagnostics.count("scans_fused")
        # From its arrival here to the map, against the lidar period (the stamps of this kept scan and
        # the one fused before it; wall time in 1x replay and live): more than that is late.
        wait_ms = 1e3 * (time.monotonic() - frame.arrived_s)
        self.diagnostics.count("scan_wait_ms_total", round(wait_ms))
        if previous_ns is not None and 0 < frame.stamp_ns - previous_ns < 1e9 and wait_ms > (frame.stamp_ns - previous_ns) / 1e6:
            self.diagnostics.count("scans_fused_late")  # and where their wait went
            self.diagnostics.count("late_scan_queued_ms_total", round(queued_ms))
            self.diagnostics.count("late_scan_locked_ms_total", round(locked_ms))
            started, ended = self.publishing
            self.diagnostics.count("late_scans_beside_publication", int(started < time.monotonic() and ended > frame.arrived_s))
        for ns in T_world_cams:
            self.count_view(ns, frame.views[ns][0])
        self.diagnostics.count("views_projected", len(projected))
        self.diagnostics.count("scans_without_cameras", int(bool(self.namespaces) and not (T_world_cams or projected)))
        self.diagnostics.latency(time.perf_counter() - t0)
        if self.context.ok():
            self.integrated_publisher.publish(make_header(self.p["map_frame"], frame.stamp_ns, self.types))

    def report_not_integrated(self, stamp_ns: int, reason: str):
        if not self.context.ok():
            return
        status = DiagnosticStatus(level=DiagnosticStatus.WARN, name=self.get_fully_qualified_name(), message=reason,
                                  hardware_id="depth_completion_ros")
        msg = DiagnosticArray(header=make_header(self.p["map_frame"], stamp_ns, self.types), status=[status])
        self.not_integrated_publisher.publish(msg)

    def projected_cameras(self) -> list:
        """[(camera, T_lidar_cam)] of the cameras a scan is projected into; one without camera_info yet is
        left out and counted."""
        with self.lock:
            cameras = dict(self.cameras)
        missing = [ns for ns in self.namespaces if ns not in cameras]
        if missing:
            self.diagnostics.malformed("no_camera_info", f"no camera_info on {', '.join(missing)} yet; the scan is "
                                                         "projected into the other cameras")
        return [(cameras[ns], self.T_lidar_cam[ns]) for ns in self.namespaces if ns in cameras]

    # ------------------------------------------------------------------ outputs (publisher thread)
    def snapshot(self) -> tuple[int, OccupancyMap]:
        """(version, a copy of the map): taken at fusion's priority, so that a publisher thread at nice
        10 holding the map is not preempted while fusion waits for it."""
        with realtime_while(self.p["fusion_priority"]), self.map_lock:
            occupancy = self.pipeline.map.copy()
            occupancy.meta = {"last_scan_ns": self.last_fused_ns}
            return self.version, occupancy

    def publish_loop(self):
        """Publish once a topic is due (stale_listened_topics), then idle at least twice as long as the
        publication took: a large map then costs fusion at most a third of a core, at a lower priority
        than fusion."""
        run_in_background()
        rest_until = 0.0
        while not self.stopping.wait(PUBLISH_POLL_S):
            t0 = time.monotonic()
            if t0 < rest_until or not self.stale_listened_topics(due_at=t0):
                continue
            self.publishing = (t0, math.inf)
            self.publish_map()
            t1 = time.monotonic()
            self.publishing = (t0, t1)
            rest_until = t1 + 2.0 * (t1 - t0)

    def stale_listened_topics(self, due_at: float | None = None) -> list[str]:
        """The map topics someone listens to that do not carry the map's version; with `due_at` (monotonic
        time), those of them that last went out publish_period before it or earlier: a listener that comes
        (a planner listens only while it wants a map) gets a changed map at once, the others one every
        publish_period."""
        return [name for name, pub in self.map_publishers.items()
                if pub.get_subscription_count() > 0 and self.published.get(name, 0) != self.version
                and (due_at is None or due_at - self.published_at.get(name, -math.inf) >= self.p["publish_period"])]

    def publish_map(self):
        wanted = self.stale_listened_topics()
        if "map_voxels_updates" not in wanted and self.published.get("map_voxels_updates", 0) != self.version:
            self.diff_current = False  # changes go out unseen: the next update must carry every tile
        if not wanted:
            return
        t0 = time.perf_counter()
        version, occupancy = self.snapshot()
        rows = occupancy.leaf_records(merge_free=True)
        centres, sizes, log_odds = rows[:, :3], rows[:, 3], rows[:, 4]
        stamp = self.get_clock().now().nanoseconds
        frame, res = self.p["map_frame"], self.pipeline.map.config.resolution
        occupied = log_odds > 0
        for name in wanted:
            if not self.context.ok():
                return
            if name == "map_voxels":
                msg = records_to_cloud(rows, frame, stamp, self.types)
            elif name == "map_voxels_updates":
                changed = self.map_diff.changes(centres, sizes, log_odds, everything=not self.diff_current)
                self.diff_current = True
                self.diagnostics.gauge("last_update_leaves", len(changed[1]))
                msg = leaves_to_cloud(*changed, frame, stamp, self.types, tile=self.map_diff.tile)
            elif name == "occupied_cells":
                voxels = np.concatenate([np.empty((0, 3)), *finest_voxels(centres[occupied], sizes[occupied], res)])
                points = np.empty(len(voxels), XYZ_DTYPE)
                points["x"], points["y"], points["z"] = voxels.T
                msg = array_to_cloud(points, frame, stamp, self.types)
            else:
                keep = occupied if name == "occupied_cells_vis_array" else log_odds < 0
                colour = (0.0, 0.0, 1.0, 1.0) if name == "occupied_cells_vis_array" else (0.0, 1.0, 0.0, 0.3)
                msg = leaves_to_markers(centres[keep], sizes[keep], res, ROOT_SCALE, frame, stamp, colour,
                                        self.p["colour_by_height"] and name == "occupied_cells_vis_array")
            self.map_publishers[name].publish(msg)
            self.published[name] = version
            self.published_at[name] = time.monotonic()
            if name == "map_voxels":  # so a client can tell when the planner holds the newest map
                self.diagnostics.gauge("map_voxels_stamp_ns", stamp)
                self.diagnostics.gauge("map_voxels_version", version)
        self.diagnostics.count("maps_out")
        self.diagnostics.gauge("last_map_publish_ms", round(1e3 * (time.perf_counter() - t0)))

    def on_save(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        folder = Path(self.p["map_dir"])
        try:
            folder.mkdir(parents=True, exist_ok=True)
            _, occupancy = self.snapshot()
            occupancy.save(folder / "map.npz")
            occupancy.write_mesh(folder / "mesh.ply")
        except (OSError, ValueError) as exc:
            response.success, response.message = False, f"could not save the map into {folder}: {exc}"
            self.get_logger().error(response.message)
            return response
        response.success, response.message = True, f"saved {folder / 'map.npz'} and {folder / 'mesh.ply'}"
        self.get_logger().info(response.message)
        return response

    def on_reset(self, request: Empty.Request, response: Empty.Response) -> Empty.Response:
        with self.lock:
            self.assembler.clear()
        with self.map_lock:
            self.pipeline.map.reset()
            self.version += 1
            self.last_fused_ns = self.resume_after_ns = None
        self.get_logger().info("map reset")
        return response

    def destroy_node(self):
        self.running = False
        self.stopping.set()
        self.worker.join(timeout=10)
        self.publisher_thread.join(timeout=30)
        if self.p["autosave_period"] > 0:  # a clean stop saves what the last period fused
            self.autosave_thread.join(timeout=30)
            self.autosave()
        return super().destroy_node()


def main(args=None):
    spin(OccupancyMapper, args)


if __name__ == "__main__":
    main()
