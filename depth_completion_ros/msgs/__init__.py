"""numpy <-> ROS messages, for rclpy messages and rosbags dataclasses alike.

Decoders read attributes, so they accept either flavour (ROS 1 or ROS 2); encoders take a
`MessageTypes` (`RclpyTypes()` or `RosbagsTypes(typestore)`) and return that flavour.
"""

from .camera_info import camera_info_to_camera, camera_to_camera_info
from .image import ENCODINGS, array_to_image, image_to_array
from .pointcloud import (
    OUSTER_POINT_DTYPE,
    OUSTER_POINT_DTYPE_RING16,
    XYZ_DTYPE,
    array_to_cloud,
    cloud_to_array,
    cloud_xyz,
)
from .map_voxels import MAP_VOXEL_DTYPE, cloud_to_leaves, leaves_to_cloud
from .pose import matrix_to_odometry, matrix_to_pose_stamped, pose_msg_to_matrix
from .stamp import make_header, ns_to_stamp, stamp_to_ns
from .types import MessageTypes, RclpyTypes, RosbagsTypes

__all__ = [
    "ENCODINGS", "MAP_VOXEL_DTYPE", "OUSTER_POINT_DTYPE", "OUSTER_POINT_DTYPE_RING16", "XYZ_DTYPE", "MessageTypes", "RclpyTypes",
    "RosbagsTypes", "array_to_cloud", "array_to_image", "camera_info_to_camera", "camera_to_camera_info",
    "cloud_to_array", "cloud_to_leaves", "cloud_xyz", "image_to_array", "leaves_to_cloud", "make_header", "matrix_to_odometry", "matrix_to_pose_stamped",
    "ns_to_stamp", "pose_msg_to_matrix", "stamp_to_ns",
]
