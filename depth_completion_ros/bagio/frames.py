"""Offline frames from a bag: each lidar scan with the nearest image of every camera, and the poses.

The offline twin of the live graph (approximate sync of cameras and lidar), used by `dcr map` and the
evaluations so experiments run the same core code as the nodes, without DDS.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..msgs import camera_info_to_camera, cloud_to_array, image_to_array, pose_msg_to_matrix, stamp_to_ns
from ..sensors.se3 import PoseTrajectory
from .reader import open_bag, read_messages


@dataclass
class ScanFrame:
    stamp_ns: int
    xyz: np.ndarray  # N x 3 (or rings x columns x 3), lidar frame
    rings: np.ndarray  # ring of every point, same leading shape
    images: dict = field(default_factory=dict)  # camera name -> (stamp_ns, mono8 image, PinholeCamera)


def scan_arrays(msg) -> tuple[np.ndarray, np.ndarray]:
    """xyz and ring per point of a PointCloud2; organised rows are rings when there is no ring field."""
    cloud = cloud_to_array(msg)
    names = cloud.dtype.names or ()
    if not {"x", "y", "z"} <= set(names):
        raise ValueError(f"point cloud has no x/y/z fields (fields: {names})")
    xyz = np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=-1).astype(np.float32)
    if "ring" in names:
        rings = cloud["ring"].astype(np.int64)
    elif cloud.ndim == 2:
        rings = np.broadcast_to(np.arange(cloud.shape[0])[:, None], cloud.shape).astype(np.int64)
    else:
        raise ValueError("unorganised point cloud without a ring field: rings cannot be recovered")
    return xyz, rings


def read_odometry(bag: Path, topic: str) -> PoseTrajectory:
    stamps, poses = [], []
    with open_bag(bag) as reader:
        for _, _, _, msg in read_messages(reader, [topic]):
            stamps.append(stamp_to_ns(msg.header.stamp))
            poses.append(pose_msg_to_matrix(msg))
    if not stamps:
        raise ValueError(f"{bag} has no messages on {topic}")
    order = np.argsort(stamps, kind="stable")
    return PoseTrajectory(np.asarray(stamps)[order], np.asarray(poses)[order])


def scan_frames(bag: Path, lidar_topic: str, cameras: dict, every_nth_scan: int = 1,
                max_offset_ns: int = 50_000_000) -> Iterator[ScanFrame]:
    """Yield every n-th scan with, per camera {name: (image_topic, info_topic)}, the image nearest in
    stamp within `max_offset_ns` (cameras without one are left out of that frame)."""
    image_topic_of = {topics[0]: name for name, topics in cameras.items()}
    info_topic_of = {topics[1]: name for name, topics in cameras.items()}
    recent = {name: deque(maxlen=6) for name in cameras}
    intrinsics: dict = {}
    pending: deque = deque()
    count = 0

    def ready(frame_stamp: int) -> bool:
        return all(q and q[-1][0] >= frame_stamp + max_offset_ns for q in recent.values())

    def complete(frame: ScanFrame) -> ScanFrame:
        for name, q in recent.items():
            best = min(q, key=lambda item: abs(item[0] - frame.stamp_ns), default=None)
            if best is not None and abs(best[0] - frame.stamp_ns) <= max_offset_ns and name in intrinsics:
                frame.images[name] = (best[0], best[1], intrinsics[name])
        return frame

    with open_bag(bag) as reader:
        topics = [lidar_topic, *image_topic_of, *info_topic_of]
        for topic, _, _, msg in read_messages(reader, topics):
            if topic == lidar_topic:
                if count % every_nth_scan == 0:
                    xyz, rings = scan_arrays(msg)
                    pending.append(ScanFrame(stamp_to_ns(msg.header.stamp), xyz, rings))
                count += 1
            elif topic in image_topic_of:
                recent[image_topic_of[topic]].append((stamp_to_ns(msg.header.stamp), image_to_array(msg, "mono8")))
            else:
                intrinsics.setdefault(info_topic_of[topic], camera_info_to_camera(msg))
            while pending and ready(pending[0].stamp_ns):
                yield complete(pending.popleft())
        while pending:
            yield complete(pending.popleft())
