"""Sensor geometry: SE(3) poses, pinhole cameras, spherical lidars, projection to sparse depth."""

from .camera import PinholeCamera
from .lidar import (
    HDL_64E,
    LIDARS,
    OS1_64,
    SphericalLidar,
    beam_mask,
    points_from_range_image,
    range_image_from_organised,
    range_image_from_points,
    rings_from_scan_order,
)
from .projection import project_to_depth
from .se3 import PoseTrajectory, check_rigid, invert, make_pose, pose_from_xyz_quat, pose_to_xyz_quat, transform_points

__all__ = [
    "HDL_64E", "LIDARS", "OS1_64", "PinholeCamera", "PoseTrajectory", "SphericalLidar", "beam_mask",
    "check_rigid", "invert", "make_pose", "points_from_range_image", "pose_from_xyz_quat",
    "pose_to_xyz_quat", "project_to_depth", "range_image_from_organised", "range_image_from_points",
    "rings_from_scan_order", "transform_points",
]
