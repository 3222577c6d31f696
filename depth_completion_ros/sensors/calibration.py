"""The calibration.yaml beside a bag's ground truth (`dcr simulate`, `dcr import-kitti`): read and write."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from ..sensors.camera import PinholeCamera
from ..sensors.lidar import LIDARS, SphericalLidar


@dataclass
class CalibratedCamera:
    name: str
    image_topic: str
    info_topic: str
    camera: PinholeCamera
    T_lidar_cam: np.ndarray


@dataclass
class Calibration:
    rig: str
    lidar: SphericalLidar
    lidar_topic: str
    odometry_topic: str
    cameras: list


def load_calibration(path: Path) -> Calibration:
    path = Path(path)
    if path.is_dir():
        path = path / "calibration.yaml"
    with open(path) as f:
        data = yaml.safe_load(f)
    try:
        cams = [
            CalibratedCamera(
                name, c["image_topic"], c["info_topic"],
                PinholeCamera(c["width"], c["height"], np.reshape(c["K"], (3, 3)), np.asarray(c["D"]),
                              np.reshape(c["P"], (3, 4)), c["frame_id"]),
                np.reshape(c["T_lidar_cam"], (4, 4)),
            )
            for name, c in data["cameras"].items()
        ]
        return Calibration(data["rig"], LIDARS[data["lidar"]["model"]], data["lidar"]["topic"], data["odometry_topic"], cams)
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: malformed calibration ({exc})") from exc


def write_calibration(path: Path, calibration: Calibration, **extra) -> Path:
    """Write what load_calibration reads back, then any `extra` top-level entries (seed, dense depth...)."""
    lidar = calibration.lidar
    data = {
        "rig": calibration.rig,
        "lidar": {"model": lidar.name, "frame_id": lidar.frame_id, "topic": calibration.lidar_topic,
                  "rings": lidar.rings, "columns": lidar.columns},
        "odometry_topic": calibration.odometry_topic,
        "cameras": {
            c.name: {
                "frame_id": c.camera.frame_id, "image_topic": c.image_topic, "info_topic": c.info_topic,
                "width": c.camera.width, "height": c.camera.height,
                "K": c.camera.K.ravel().tolist(), "D": c.camera.D.tolist(), "P": c.camera.P.ravel().tolist(),
                "T_lidar_cam": np.asarray(c.T_lidar_cam).ravel().tolist(),
            }
            for c in calibration.cameras
        },
        **extra,
    }
    with open(path, "w") as f:
        yaml.safe_dump(data, f, sort_keys=False)
    return Path(path)
