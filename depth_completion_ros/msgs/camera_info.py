"""sensor_msgs/CameraInfo <-> PinholeCamera (plumb_bob), for ROS 2 (d, k, r, p) and ROS 1 (D, K, R, P)."""

from __future__ import annotations

import numpy as np

from ..sensors import PinholeCamera
from .stamp import make_header
from .types import MessageTypes


def _field(msg, name: str):
    """ROS 2 lower-case matrix field, or its ROS 1 upper-case spelling."""
    return getattr(msg, name) if hasattr(msg, name) else getattr(msg, name.upper())


def camera_info_to_camera(msg) -> PinholeCamera:
    """PinholeCamera of a CameraInfo; raises for what PinholeCamera cannot model.

    PinholeCamera has no rectification rotation, so R must be identity (or all zero, as uncalibrated
    drivers leave it), and only plumb_bob distortion is modelled (another model is accepted when all
    its coefficients are zero, i.e. a rectified image).
    """
    D = np.asarray(_field(msg, "d"), dtype=float)
    R = np.asarray(_field(msg, "r"), dtype=float).reshape(3, 3)
    if msg.distortion_model != "plumb_bob" and np.any(D != 0):
        raise ValueError(f"distortion model {msg.distortion_model!r} is not supported (only plumb_bob)")
    if np.any(R != 0) and not np.allclose(R, np.eye(3), atol=1e-9):
        raise ValueError(f"CameraInfo R is not identity ({R.tolist()}); PinholeCamera has no rectification rotation")
    return PinholeCamera(
        width=int(msg.width),
        height=int(msg.height),
        K=np.asarray(_field(msg, "k"), dtype=float).reshape(3, 3),
        D=D if np.any(D != 0) else np.zeros(5),
        P=np.asarray(_field(msg, "p"), dtype=float).reshape(3, 4),
        frame_id=msg.header.frame_id,
    )


def camera_to_camera_info(camera: PinholeCamera, stamp_ns: int, types: MessageTypes):
    """CameraInfo (plumb_bob, 5 coefficients, R = identity) stamped `stamp_ns` in camera.frame_id."""
    if np.any(camera.D[5:] != 0):
        raise ValueError(f"plumb_bob has 5 coefficients, the camera has {camera.D.size} with non-zero ones beyond k3")
    D = np.zeros(5)
    D[: min(camera.D.size, 5)] = camera.D[:5]
    return types.new(
        "sensor_msgs/msg/CameraInfo",
        header=make_header(camera.frame_id, stamp_ns, types),
        height=int(camera.height),
        width=int(camera.width),
        distortion_model="plumb_bob",
        d=D,
        k=camera.K.reshape(-1).astype(np.float64),
        r=np.eye(3).reshape(-1),
        p=camera.P.reshape(-1).astype(np.float64),
    )
