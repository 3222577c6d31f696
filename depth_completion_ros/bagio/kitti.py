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


EARTH_RADIUS_M = 6378137.0  # the KITTI devkit's Mercator projection of the OXTS fixes


def _calib_txt(path: Path) -> dict[str, np.ndarray]:
    """A KITTI calibration file: `key: numbers` per line (non-numeric lines such as calib_time skipped)."""
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found (KITTI raw keeps it beside the drive folder)")
    values = {}
    for line in path.read_text().splitlines():
        key, _, rest = line.partition(":")
        try:
            values[key.strip()] = np.array(rest.split(), dtype=float)
        except ValueError:
            continue
    return values


def _rigid(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R.reshape(3, 3), t.reshape(3)
    return T


def oxts_to_poses(oxts: np.ndarray) -> np.ndarray:
    """IMU poses (N x 4 x 4) from OXTS rows (lat, lon, alt, roll, pitch, yaw, ...), relative to the
    first, as the KITTI devkit's convertOxtsToPose: Mercator at the first fix's latitude, R = Rz Ry Rx."""
    from scipy.spatial.transform import Rotation

    lat, lon, alt = oxts[:, 0], oxts[:, 1], oxts[:, 2]
    scale = np.cos(np.deg2rad(lat[0]))
    t = np.stack([scale * EARTH_RADIUS_M * np.deg2rad(lon),
                  scale * EARTH_RADIUS_M * np.log(np.tan(np.deg2rad(90.0 + lat) / 2.0)), alt], axis=1)
    poses = np.tile(np.eye(4), (len(oxts), 1, 1))
    poses[:, :3, :3] = Rotation.from_euler("ZYX", oxts[:, [5, 4, 3]]).as_matrix()
    poses[:, :3, 3] = t
    return invert(poses[0]) @ poses


class KittiDrive:
    """A KITTI raw drive, in either of two layouts:

    - as the sample in ../shared keeps it: calib.yaml (P_rect_02, R_rect_00, T_cam0_velo,
      image_size), image_02/*.png and velodyne_points/*.bin, one per frame;
    - as KITTI publishes it (a `*_sync` drive folder): image_02/data/*.png,
      velodyne_points/data/*.bin with velodyne_points/timestamps.txt, oxts/data/*.txt when present,
      and calib_cam_to_cam.txt, calib_velo_to_cam.txt and calib_imu_to_velo.txt in the drive folder
      or the date folder above it.
    """

    def __init__(self, root):
        self.root = Path(root)
        self.stamps_ns: np.ndarray | None = None  # per frame, when the drive has timestamps
        self.oxts: list[Path] = []
        if (self.root / "calib.yaml").is_file():
            width, height, P, R_rect, T_cam0_velo = self._sample_calibration(self.root / "calib.yaml")
            data = ""
        elif (self.root / "image_02" / "data").is_dir():
            width, height, P, R_rect, T_cam0_velo = self._official_calibration()
            data = "data"
        else:
            raise FileNotFoundError(f"{self.root}: not a KITTI drive directory (no calib.yaml, no image_02/data/)")
        # P_rect_02 maps rectified cam-0 coordinates to image_02 pixels (its 4th column is the
        # stereo offset), so the extrinsic is rectification after the velodyne-to-cam-0 transform.
        self.camera = PinholeCamera(int(width), int(height), P[:, :3], P=P, frame_id=CAMERA_FRAME)
        self.T_cam_lidar = check_rigid(R_rect @ T_cam0_velo, "R_rect_00 @ T_cam0_velo")
        self.images = sorted((self.root / "image_02" / data).glob("*.png"))
        self.scans = sorted((self.root / "velodyne_points" / data).glob("*.bin"))
        if not self.images or [p.stem for p in self.images] != [p.stem for p in self.scans]:
            raise ValueError(f"{self.root}: image_02 and velodyne_points must list the same frames (png, bin)")
        if data:
            self._read_timestamps(self.root / "velodyne_points" / "timestamps.txt")
            self.oxts = sorted((self.root / "oxts" / "data").glob("*.txt"))

    @staticmethod
    def _sample_calibration(calib_path: Path):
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
        return width, height, P, R_rect, T_cam0_velo

    def _calib_file(self, name: str) -> Path:
        return next((d / name for d in (self.root, self.root.parent) if (d / name).is_file()), self.root.parent / name)

    def _official_calibration(self):
        cam, velo = _calib_txt(self._calib_file("calib_cam_to_cam.txt")), _calib_txt(self._calib_file("calib_velo_to_cam.txt"))
        try:
            width, height = cam["S_rect_02"]
            P = cam["P_rect_02"].reshape(3, 4)
            R_rect = _rigid(cam["R_rect_00"], np.zeros(3))
            T_cam0_velo = _rigid(velo["R"], velo["T"])
        except (KeyError, ValueError) as exc:
            raise ValueError(f"{self.root}: calib_cam_to_cam.txt needs S_rect_02, P_rect_02, R_rect_00 and "
                             f"calib_velo_to_cam.txt R and T: {exc}") from exc
        return width, height, P, R_rect, T_cam0_velo

    def _read_timestamps(self, path: Path):
        if not path.is_file():
            return
        lines = [line.strip() for line in path.read_text().splitlines() if line.strip()]
        try:
            stamps = np.array([np.datetime64(line.replace(" ", "T"), "ns").astype(np.int64) for line in lines])
        except ValueError as exc:
            raise ValueError(f"{path}: not KITTI timestamps (YYYY-MM-DD hh:mm:ss.fffffffff per line): {exc}") from exc
        if len(stamps) != len(self.scans):
            raise ValueError(f"{path}: {len(stamps)} timestamps for {len(self.scans)} scans")
        if np.any(np.diff(stamps) <= 0):
            raise ValueError(f"{path}: timestamps must increase")
        self.stamps_ns = stamps

    def oxts_lidar_poses(self) -> np.ndarray:
        """Velodyne poses (N x 4 x 4, the first frame's velodyne frame as the origin) from the OXTS
        fixes and calib_imu_to_velo.txt."""
        if len(self.oxts) != len(self.scans):
            raise ValueError(f"{self.root}: {len(self.oxts)} OXTS files for {len(self.scans)} scans")
        rows = []
        for path in self.oxts:
            values = np.array(path.read_text().split(), dtype=float)
            if len(values) < 6 or not np.all(np.isfinite(values[:6])):
                raise ValueError(f"{path}: not an OXTS record (lat lon alt roll pitch yaw ...)")
            rows.append(values[:6])
        imu = _calib_txt(self._calib_file("calib_imu_to_velo.txt"))
        try:
            T_velo_imu = check_rigid(_rigid(imu["R"], imu["T"]), "calib_imu_to_velo.txt")
        except KeyError as exc:
            raise ValueError(f"{self._calib_file('calib_imu_to_velo.txt')}: needs R and T") from exc
        return T_velo_imu @ oxts_to_poses(np.array(rows)) @ invert(T_velo_imu)

    def lidar_poses(self, poses_csv: Path | None = None) -> np.ndarray:
        """Per-frame lidar poses: from `poses_csv` if given, else the drive's poses_kissicp.csv, else OXTS."""
        csv = Path(poses_csv) if poses_csv else self.root / "poses_kissicp.csv"
        if poses_csv or csv.is_file():
            return read_frame_poses(csv, len(self))
        if self.oxts:
            return self.oxts_lidar_poses()
        raise FileNotFoundError(f"{self.root} has no poses_kissicp.csv and no oxts/data/: give lidar poses with --poses")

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
