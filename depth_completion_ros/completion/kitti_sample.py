"""The real KITTI raw sample (forty HDL-64E scans + left colour camera) as completion frames.

Held-out evaluation on real data: the sparse input is every 4th ring of the scan (a 16-beam
lidar), the ground truth is the projection of the remaining rings. Frames have the same
`frame(i)` interface as CompletionDataset.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import yaml

from ..sensors import PinholeCamera, beam_mask, check_rigid, project_to_depth, rings_from_scan_order

KEEP_EVERY = 4


class KittiSample:
    def __init__(self, root):
        self.root = Path(root)
        calib_path = self.root / "calib.yaml"
        if not calib_path.is_file():
            raise FileNotFoundError(f"{calib_path} not found: not a KITTI sample directory")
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
        self.camera = PinholeCamera(int(width), int(height), P[:, :3], P=P, frame_id="camera_02")
        self.T_cam_lidar = check_rigid(R_rect @ T_cam0_velo, "R_rect_00 @ T_cam0_velo")
        self.images = sorted((self.root / "image_02").glob("*.png"))
        self.scans = sorted((self.root / "velodyne_points").glob("*.bin"))
        if not self.images or [p.stem for p in self.images] != [p.stem for p in self.scans]:
            raise ValueError(f"{self.root}: image_02/*.png and velodyne_points/*.bin must list the same frames")

    def __len__(self) -> int:
        return len(self.images)

    def scan(self, i: int) -> np.ndarray:
        """N x 4 float32 (x, y, z, reflectance) in the velodyne frame, stored ring by ring."""
        return np.fromfile(self.scans[i], dtype=np.float32).reshape(-1, 4)

    def frame(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(grey image uint8, 16-beam sparse depth, held-out 48-beam depth), float32 metres."""
        image = cv2.imread(str(self.images[i]), cv2.IMREAD_GRAYSCALE)
        if image is None or image.shape != self.camera.shape:
            raise ValueError(f"{self.images[i]}: cannot read a {self.camera.width}x{self.camera.height} image")
        points = self.scan(i)[:, :3]
        kept = beam_mask(rings_from_scan_order(points), KEEP_EVERY)
        sparse = project_to_depth(points[kept], self.T_cam_lidar, self.camera)
        held_out = project_to_depth(points[~kept], self.T_cam_lidar, self.camera)
        return image, sparse, held_out
