"""KITTI raw drives: reading the files, and `import_kitti`, which writes a drive as a bag with the
topics and types of the simulated `kitti` rig (as kitti2bag does for ROS 1), so `dcr map`,
`dcr launch` and the planner run on real data unchanged."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import yaml
from tqdm import tqdm

from ..msgs import array_to_cloud, array_to_image, camera_to_camera_info, matrix_to_odometry
from ..sensors import PinholeCamera, check_rigid, invert, rings_from_scan_order
from ..sensors.lidar import HDL_64E
from ..sensors.calibration import CalibratedCamera, Calibration, write_calibration
from ..sensors.se3 import pose_from_xyz_quat
from .poses import read_poses_csv, write_poses_csv
from .writer import BagWriter

LIDAR_TOPIC = "/kitti/velo/pointcloud"  # the simulated kitti rig's topics (sim/rigs.py)
IMAGE_TOPIC = "/kitti/camera_color_left/image_rect_raw"
INFO_TOPIC = "/kitti/camera_color_left/camera_info"
ODOMETRY_TOPIC = "/ground_truth/odom"
CAMERA_FRAME = "camera_color_left"
SCAN_RATE_HZ = 10.0
START_NS = 1_317_000_000_000_000_000  # 2011-09-26, the sample's drive date; frames follow at 10 Hz
KITTI_POINT_DTYPE = np.dtype({"names": ["x", "y", "z", "intensity", "ring"],
                              "formats": ["<f4", "<f4", "<f4", "<f4", "<u2"],
                              "offsets": [0, 4, 8, 12, 16], "itemsize": 20})


class KittiDrive:
    """A KITTI raw drive as the sample in ../shared keeps it: calib.yaml (P_rect_02, R_rect_00,
    T_cam0_velo, image_size), image_02/*.png and velodyne_points/*.bin, one per frame."""

    def __init__(self, root):
        self.root = Path(root)
        calib_path = self.root / "calib.yaml"
        if not calib_path.is_file():
            raise FileNotFoundError(f"{calib_path} not found: not a KITTI drive directory")
        calib = yaml.safe_load(calib_path.read_text())
        try:
            width, height = calib["image_size"]
            P = np.asarray(calib["P_rect_02"], dtype=float).reshape(3, 4)
            R_rect = np.eye(4)
            R_rect[:3, :3] = np.asarray(calib["R_rect_00"], dtype=float).reshape(3, 3)
            T_cam0_velo = np.asarray(calib["T_cam0_velo"], dtype=float).reshape(4, 4)
        except (KeyError, ValueError, TypeError) as exc:
            raise ValueError(
                f"{calib_path}: needs image_size, P_rect_02 (3x4), R_rect_00 (3x3), T_cam0_velo (4x4): {exc}"
            ) from exc
        # P_rect_02 maps rectified cam-0 coordinates to image_02 pixels (its 4th column is the
        # stereo offset), so the extrinsic is rectification after the velodyne-to-cam-0 transform.
        self.camera = PinholeCamera(int(width), int(height), P[:, :3], P=P, frame_id=CAMERA_FRAME)
        self.T_cam_lidar = check_rigid(R_rect @ T_cam0_velo, "R_rect_00 @ T_cam0_velo")
        self.images = sorted((self.root / "image_02").glob("*.png"))
        self.scans = sorted((self.root / "velodyne_points").glob("*.bin"))
        if not self.images or [p.stem for p in self.images] != [p.stem for p in self.scans]:
            raise ValueError(f"{self.root}: image_02/*.png and velodyne_points/*.bin must list the same frames")

    def __len__(self) -> int:
        return len(self.images)

    def scan(self, i: int) -> np.ndarray:
        """N x 4 float32 (x, y, z, reflectance) in the velodyne frame, stored ring by ring."""
        raw = np.fromfile(self.scans[i], dtype=np.float32)
        if raw.size == 0 or raw.size % 4:
            raise ValueError(f"{self.scans[i]}: not a KITTI scan (float32 x, y, z, reflectance records)")
        return raw.reshape(-1, 4)

    def grey_image(self, i: int) -> np.ndarray:
        image = cv2.imread(str(self.images[i]), cv2.IMREAD_GRAYSCALE)
        if image is None or image.shape != self.camera.shape:
            raise ValueError(f"{self.images[i]}: cannot read a {self.camera.width}x{self.camera.height} image")
        return image


def read_frame_poses(path: Path, n_frames: int) -> np.ndarray:
    """n_frames x 4 x 4 lidar poses from a CSV: frame-indexed rows `frame,x,y,z,qx,qy,qz,qw` (as
    poses_kissicp.csv), or an NCD registered_poses.csv whose rows are taken in order."""
    path = Path(path)
    rows = [line.split(",") for line in path.read_text().splitlines() if line.strip() and line.strip()[0] != "#"]
    if rows and len(rows[0]) == 9:
        trajectory = read_poses_csv(path)
        poses = trajectory.at(trajectory.stamps_ns)
    else:
        try:
            table = {int(r[0]): pose_from_xyz_quat(np.array(r[1:4], float), np.array(r[4:8], float))
                     for r in rows if len(r) == 8}
        except ValueError as exc:
            raise ValueError(f"{path}: bad pose row ({exc})") from exc
        if len(table) != len(rows):
            raise ValueError(f"{path}: expected rows frame,x,y,z,qx,qy,qz,qw or sec,nsec,x,y,z,qx,qy,qz,qw")
        missing = [i for i in range(n_frames) if i not in table]
        if missing:
            raise ValueError(f"{path}: no pose for frame(s) {missing[:5]}{'...' if len(missing) > 5 else ''}")
        poses = np.stack([table[i] for i in range(n_frames)])
    if len(poses) < n_frames:
        raise ValueError(f"{path}: {len(poses)} poses for {n_frames} frames")
    return poses[:n_frames]


def import_kitti(raw: Path, out: Path, poses_csv: Path, fmt: str = "mcap", frames: range | None = None) -> Path:
    """Write the drive at `raw` (its `frames`, default all) as a bag at `out` plus `out/ground_truth`
    (calibration.yaml, registered_poses.csv), with lidar poses from `poses_csv`. Returns the bag path."""
    drive = KittiDrive(raw)
    poses = read_frame_poses(poses_csv, len(drive))
    frames = range(len(drive)) if frames is None else range(frames.start, min(frames.stop, len(drive)))
    if len(frames) == 0:
        raise ValueError(f"no frames of {raw} in the range asked for (it has {len(drive)})")
    out = Path(out)
    if out.exists():
        raise ValueError(f"{out} already exists; remove it or choose another --out")
    stamps = START_NS + np.rint(np.asarray(frames) * 1e9 / SCAN_RATE_HZ).astype(np.int64)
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
                      source=f"KITTI raw drive {drive.root.resolve()}, poses {Path(poses_csv).resolve()}")
    return bag_dir
