"""geometry_msgs/Pose (bare, stamped, with covariance, in nav_msgs/Odometry) <-> 4x4 matrices."""

from __future__ import annotations

import numpy as np

from ..sensors import check_rigid, pose_from_xyz_quat, pose_to_xyz_quat
from .stamp import make_header
from .types import MessageTypes


def pose_msg_to_matrix(msg) -> np.ndarray:
    """4x4 pose of a Pose, or of a message wrapping one in `.pose` (PoseStamped, PoseWithCovariance, Odometry)."""
    pose = msg
    while not hasattr(pose, "position"):
        if not hasattr(pose, "pose"):
            raise ValueError(f"{type(msg).__name__} carries no geometry_msgs/Pose")
        pose = pose.pose
    p, q = pose.position, pose.orientation
    quat = np.array([q.x, q.y, q.z, q.w], dtype=float)
    norm = np.linalg.norm(quat)
    if not np.isfinite(norm) or abs(norm - 1) > 1e-2:
        raise ValueError(f"orientation quaternion has norm {norm}, expected 1")
    return pose_from_xyz_quat([p.x, p.y, p.z], quat)


def _pose(T: np.ndarray, types: MessageTypes):
    xyz, quat = pose_to_xyz_quat(check_rigid(T))
    return types.new(
        "geometry_msgs/msg/Pose",
        position=types.new("geometry_msgs/msg/Point", x=float(xyz[0]), y=float(xyz[1]), z=float(xyz[2])),
        orientation=types.new(
            "geometry_msgs/msg/Quaternion", x=float(quat[0]), y=float(quat[1]), z=float(quat[2]), w=float(quat[3])
        ),
    )


def matrix_to_pose_stamped(T: np.ndarray, frame_id: str, stamp_ns: int, types: MessageTypes):
    header = make_header(frame_id, stamp_ns, types)
    return types.new("geometry_msgs/msg/PoseStamped", header=header, pose=_pose(T, types))


def matrix_to_odometry(T: np.ndarray, frame_id: str, child_frame_id: str, stamp_ns: int, types: MessageTypes):
    """Odometry of pose T (child frame in frame_id); twist and covariances left zero (unknown)."""
    return types.new(
        "nav_msgs/msg/Odometry",
        header=make_header(frame_id, stamp_ns, types),
        child_frame_id=str(child_frame_id),
        pose=types.new("geometry_msgs/msg/PoseWithCovariance", pose=_pose(T, types)),
    )
