"""`import_kitti` writes a KITTI raw drive as a bag with the topics and types of the simulated
`kitti` rig (as kitti2bag does for ROS 1), so `dcr map`, `dcr launch` and the planner run on real
data unchanged."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from tqdm import tqdm

from ..msgs import array_to_cloud, array_to_image, camera_to_camera_info, matrix_to_odometry
from ..recordings.kitti_raw import CAMERA_FRAME, KittiDrive
from ..recordings.poses import write_poses_csv
from ..sensors import invert, rings_from_scan_order
from ..sensors.lidar import HDL_64E
from ..sensors.calibration import CalibratedCamera, Calibration, write_calibration
from .writer import BagWriter

LIDAR_TOPIC = "/kitti/velo/pointcloud"  # the simulated kitti rig's topics (sim/rigs.py)
IMAGE_TOPIC = "/kitti/camera_color_left/image_rect_raw"
INFO_TOPIC = "/kitti/camera_color_left/camera_info"
ODOMETRY_TOPIC = "/ground_truth/odom"
SCAN_RATE_HZ = 10.0
START_NS = 1_317_000_000_000_000_000  # 2011-09-26, the sample's drive date; frames follow at 10 Hz
KITTI_POINT_DTYPE = np.dtype({"names": ["x", "y", "z", "intensity", "ring"],
                              "formats": ["<f4", "<f4", "<f4", "<f4", "<u2"],
                              "offsets": [0, 4, 8, 12, 16], "itemsize": 20})


def import_kitti(raw: Path, out: Path, poses_csv: Path | None = None, fmt: str = "mcap",
                 frames: range | None = None) -> Path:
    """Write the drive at `raw` (its `frames`, default all) as a bag at `out` plus `out/ground_truth`
    (calibration.yaml, registered_poses.csv), with lidar poses from `poses_csv`, the drive's
    poses_kissicp.csv or its OXTS (KittiDrive.lidar_poses). Returns the bag path."""
    drive = KittiDrive(raw)
    poses = drive.lidar_poses(poses_csv)
    frames = range(len(drive)) if frames is None else range(frames.start, min(frames.stop, len(drive)))
    if len(frames) == 0:
        raise ValueError(f"no frames of {raw} in the range asked for (it has {len(drive)})")
    out = Path(out)
    if out.exists():
        raise ValueError(f"{out} already exists; remove it or choose another --out")
    stamps = (drive.stamps_ns[frames.start:frames.stop] if drive.stamps_ns is not None
              else START_NS + np.rint(np.asarray(frames) * 1e9 / SCAN_RATE_HZ).astype(np.int64))
    bag_dir = out if fmt != "ros1" else out / f"{out.name}.bag"
    gt = out / "ground_truth"
    if fmt == "ros1":
        out.mkdir(parents=True)
    with BagWriter(bag_dir, fmt) as bag:
        gt.mkdir(parents=True)
        types = bag.types
        for i, stamp in zip(frames, tqdm(stamps, desc=f"import {drive.root.name}", unit="frame")):
            scan = drive.scan(i)
            points = np.zeros(len(scan), KITTI_POINT_DTYPE)
            points["x"], points["y"], points["z"], points["intensity"] = scan.T
            points["ring"] = rings_from_scan_order(scan[:, :3])
            bag.write(LIDAR_TOPIC, "sensor_msgs/msg/PointCloud2",
                      array_to_cloud(points, HDL_64E.frame_id, int(stamp), types), int(stamp))
            bag.write(IMAGE_TOPIC, "sensor_msgs/msg/Image",
                      array_to_image(drive.grey_image(i), "mono8", CAMERA_FRAME, int(stamp), types), int(stamp))
            bag.write(INFO_TOPIC, "sensor_msgs/msg/CameraInfo",
                      camera_to_camera_info(drive.camera, int(stamp), types), int(stamp))
            bag.write(ODOMETRY_TOPIC, "nav_msgs/msg/Odometry",
                      matrix_to_odometry(poses[i], "map", HDL_64E.frame_id, int(stamp), types), int(stamp))
    write_poses_csv(gt / "registered_poses.csv", stamps, poses[frames.start:frames.stop])
    camera = CalibratedCamera("front", IMAGE_TOPIC, INFO_TOPIC, drive.camera,
                              invert(drive.T_cam_lidar))
    write_calibration(gt / "calibration.yaml", Calibration("kitti", HDL_64E, LIDAR_TOPIC, ODOMETRY_TOPIC, [camera]),
                      source=f"KITTI raw drive {drive.root.resolve()}, poses "
                             f"{Path(poses_csv).resolve() if poses_csv else 'of the drive (poses_kissicp.csv or OXTS)'}")
    return bag_dir
