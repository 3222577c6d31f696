"""Pinhole camera with plumb_bob distortion, as described by sensor_msgs/CameraInfo."""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np


@dataclass
class PinholeCamera:
    """Camera intrinsics. Optical frame: x right, y down, z forward.

    `K` is the 3x3 intrinsic matrix of the raw image, `D` the plumb_bob coefficients
    (k1, k2, t1, t2, k3), `P` the 3x4 projection of the rectified image (defaults to [K | 0]).
    Projection uses P when D is zero (rectified image), else K plus distortion.
    """

    width: int
    height: int
    K: np.ndarray
    D: np.ndarray = field(default_factory=lambda: np.zeros(5))
    P: np.ndarray | None = None
    frame_id: str = "camera"

    def __post_init__(self):
        self.K = np.asarray(self.K, dtype=float).reshape(3, 3)
        self.D = np.asarray(self.D, dtype=float).ravel()
        if self.D.size == 0:
            self.D = np.zeros(5)
        if self.D.size not in (4, 5, 8, 12, 14):
            raise ValueError(f"plumb_bob/rational distortion needs 4, 5, 8, 12 or 14 coefficients, got {self.D.size}")
        self.P = np.hstack([self.K, np.zeros((3, 1))]) if self.P is None else np.asarray(self.P, float).reshape(3, 4)
        if self.width <= 0 or self.height <= 0:
            raise ValueError(f"camera size must be positive, got {self.width}x{self.height}")
        if self.K[0, 0] <= 0 or self.K[1, 1] <= 0:
            raise ValueError(f"camera focal lengths must be positive, got fx={self.K[0, 0]}, fy={self.K[1, 1]}")

    @classmethod
    def from_intrinsics(cls, width, height, fx, fy, cx, cy, frame_id="camera") -> "PinholeCamera":
        return cls(int(width), int(height), np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1.0]]), frame_id=frame_id)

    @property
    def shape(self) -> tuple[int, int]:
        return self.height, self.width

    @property
    def is_distorted(self) -> bool:
        return bool(np.any(self.D != 0))

    def project(self, points_cam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates (N x 2, u right, v down) and depth z of N x 3 optical-frame points.

        Points with z <= 0 get NaN pixels. For a rectified camera P is used (its 4th column holds
        the stereo baseline term); otherwise K with the plumb_bob model.
        """
        pts = np.asarray(points_cam, dtype=np.float64)
        z = pts[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            if self.is_distorted:
                x, y = pts[:, 0] / z, pts[:, 1] / z
                x, y = self._distort(x, y)
                u = self.K[0, 0] * x + self.K[0, 1] * y + self.K[0, 2]
                v = self.K[1, 1] * y + self.K[1, 2]
            else:
                h = pts @ self.P[:, :3].T + self.P[:, 3]
                u, v = h[:, 0] / h[:, 2], h[:, 1] / h[:, 2]
        uv = np.stack([u, v], axis=1)
        uv[z <= 0] = np.nan
        return uv, z

    def _distort(self, x, y):
        k1, k2, p1, p2 = self.D[:4]
        k3 = self.D[4] if self.D.size > 4 else 0.0
        r2 = x * x + y * y
        radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
        yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
        return xd, yd

    def undistort_pixels(self, uv: np.ndarray) -> np.ndarray:
        """Map distorted pixel coordinates to the ideal pinhole pixels of K (OpenCV's iterative inverse).

        OpenCV's default of 5 iterations leaves errors of ~0.2 px at the corners of a wide-angle
        lens, so iterate until the step is below 1e-10 (normalised coordinates).
        """
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 1, 2)
        if not self.is_distorted:
            return uv.reshape(-1, 2).copy()
        criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-10)
        return cv2.undistortPoints(uv, self.K, self.D, R=None, P=self.K, criteria=criteria).reshape(-1, 2)

    def pixel_rays(self) -> np.ndarray:
        """Unit-z ray directions (H x W x 3, z = 1) through every pixel centre of the rectified image."""
        u, v = np.meshgrid(np.arange(self.width) + 0.0, np.arange(self.height) + 0.0)
        fx, fy, cx, cy = self.P[0, 0], self.P[1, 1], self.P[0, 2], self.P[1, 2]
        return np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u)], axis=-1)

    def cropped(self, top: int, left: int, height: int, width: int) -> "PinholeCamera":
        """Camera of a crop of this image (principal point shifted)."""
        K, P = self.K.copy(), self.P.copy()
        K[0, 2] -= left
        K[1, 2] -= top
        P[0, 2] -= left
        P[1, 2] -= top
        return PinholeCamera(width, height, K, self.D.copy(), P, self.frame_id)
