"""Sensor rigs: which lidar, which cameras, where they sit, which platform carries them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from ..sensors.camera import PinholeCamera
from ..sensors.lidar import HDL_64E, OS1_64, SphericalLidar
from ..sensors.se3 import make_pose

# Optical frame (x right, y down, z forward) looking along the lidar's +x.
_R_LIDAR_OPTICAL = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])


@dataclass(frozen=True)
class CameraMount:
    name: str  # front | left | right
    topic_ns: str  # e.g. /camera/infra1
    camera: PinholeCamera
    T_lidar_cam: np.ndarray

    @property
    def image_topic(self) -> str:
        return f"{self.topic_ns}/image_rect_raw"

    @property
    def info_topic(self) -> str:
        return f"{self.topic_ns}/camera_info"


@dataclass(frozen=True)
class Platform:
    name: str
    speed: tuple  # m/s range
    height: tuple  # sensor height range above ground, m
    bob: float  # vertical bob amplitude, m
    step_hz: float
    tilt_deg: float  # roll/pitch wobble amplitude


HANDHELD = Platform("handheld", (1.2, 1.5), (1.2, 1.6), 0.03, 1.8, 2.0)
LEGGED = Platform("legged", (0.55, 0.65), (0.68, 0.72), 0.01, 2.5, 1.0)
# The car's wobble as the real KITTI sample's lidar poses show it (../shared/kitti_raw_sample,
# KISS-ICP, 4 s): pitch and roll stay within +-0.013 deg and height within +-4 mm of a smooth trend
# (test_sim checks it). A larger wobble sweeps the 16 kept rings over the gaps between them.
CAR = Platform("car", (5.0, 8.0), (1.73, 1.73), 0.004, 1.0, 0.013)


@dataclass(frozen=True)
class Rig:
    name: str
    lidar: SphericalLidar
    cameras: tuple
    platform: Platform
    world_style: str
    lidar_topic: str = "/os1_cloud_node/points"


def _realsense(frame_id: str) -> PinholeCamera:
    return PinholeCamera.from_intrinsics(848, 480, 425.0, 425.0, 423.5, 239.5, frame_id=frame_id)


def _mount(name, topic_ns, camera, yaw_deg, translation) -> CameraMount:
    R = Rotation.from_euler("z", yaw_deg, degrees=True).as_matrix() @ _R_LIDAR_OPTICAL
    return CameraMount(name, topic_ns, camera, make_pose(R, translation))


_FRONT = _mount("front", "/camera/infra1", _realsense("camera_infra1_optical_frame"), 0.0, (0.06, 0.0, -0.11))
_LEFT = _mount("left", "/camera_left/infra1", _realsense("camera_left_infra1_optical_frame"), 90.0, (0.0, 0.06, -0.11))
_RIGHT = _mount("right", "/camera_right/infra1", _realsense("camera_right_infra1_optical_frame"), -90.0, (0.0, -0.06, -0.11))
# KITTI's colour camera 2: intrinsics of P_rect_02 (2011_09_26), ~0.27 m ahead of and 0.08 m below the Velodyne.
_KITTI_CAM = PinholeCamera.from_intrinsics(1242, 375, 721.5377, 721.5377, 609.5593, 172.854, frame_id="camera_color_left")
_KITTI = _mount("front", "/kitti/camera_color_left", _KITTI_CAM, 0.0, (0.27, 0.06, -0.08))

RIGS = {
    "ncd": Rig("ncd", OS1_64, (_FRONT,), HANDHELD, "campus"),
    "maths3cam": Rig("maths3cam", OS1_64, (_FRONT, _LEFT, _RIGHT), LEGGED, "campus"),
    "kitti": Rig("kitti", HDL_64E, (_KITTI,), CAR, "street", lidar_topic="/kitti/velo/pointcloud"),
}


def get_rig(name: str) -> Rig:
    if name not in RIGS:
        raise ValueError(f"unknown rig {name!r}; choose from {sorted(RIGS)}")
    return RIGS[name]
