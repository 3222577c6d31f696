"""Newer College pose files (registered_poses.csv: sec,nsec,x,y,z,qx,qy,qz,qw)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..sensors.se3 import PoseTrajectory, pose_from_xyz_quat, pose_to_xyz_quat

POSES_HEADER = "#sec,nsec,x,y,z,qx,qy,qz,qw"


def write_poses_csv(path: Path, stamps_ns: np.ndarray, poses: np.ndarray):
    with open(path, "w") as f:
        f.write(POSES_HEADER + "\n")
        for stamp, T in zip(stamps_ns, poses):
            xyz, q = pose_to_xyz_quat(T)
            f.write(f"{stamp // 1_000_000_000},{stamp % 1_000_000_000}," + ",".join(f"{v:.9f}" for v in (*xyz, *q)) + "\n")


def read_poses_csv(path: Path) -> PoseTrajectory:
    """Poses of an NCD-format CSV as a trajectory; header or comment lines start with '#' or a letter."""
    path = Path(path)
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line[0] == "#" or line[0].isalpha():
                continue
            parts = line.split(",")
            if len(parts) != 9:
                raise ValueError(f"{path}:{number}: expected 9 comma-separated values (sec,nsec,x,y,z,qx,qy,qz,qw), got {len(parts)}")
            try:
                rows.append((int(parts[0]), int(parts[1]), *map(float, parts[2:])))
            except ValueError as exc:
                raise ValueError(f"{path}:{number}: {exc}") from exc
    if not rows:
        raise ValueError(f"{path} holds no poses")
    stamps = np.array([r[0] * 1_000_000_000 + r[1] for r in rows], dtype=np.int64)
    poses = np.array([pose_from_xyz_quat(r[2:5], r[5:9]) for r in rows])
    order = np.argsort(stamps, kind="stable")
    if np.any(np.diff(stamps[order]) <= 0):
        raise ValueError(f"{path} has repeated stamps")
    return PoseTrajectory(stamps[order], poses[order])
