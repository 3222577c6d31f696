"""KITTI raw drives as the devkit lays them out (or as the sample in ../shared keeps them):
calibration, velodyne scans, grey images and poses (OXTS, poses_kissicp.csv or an NCD pose file)."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import yaml

from ..sensors import PinholeCamera, check_rigid, invert
from ..sensors.se3 import pose_from_xyz_quat
from .poses import read_poses_csv

CAMERA_FRAME = "camera_color_left"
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
