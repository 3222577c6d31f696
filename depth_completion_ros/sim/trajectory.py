"""Sensor trajectories along a world's route: walking with bob and sway, a legged robot, a car."""

from __future__ import annotations

import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.spatial.transform import Rotation

from ..sensors.se3 import PoseTrajectory
from .rigs import Platform

POSE_RATE_HZ = 200.0


def _resample_polyline(points: np.ndarray, closed: bool, step: float) -> np.ndarray:
    pts = np.vstack([points, points[:1]]) if closed else points
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0], np.cumsum(seg)])
    samples = np.arange(0, s[-1], step)
    return np.c_[np.interp(samples, s, pts[:, 0]), np.interp(samples, s, pts[:, 1])]


def make_trajectory(world, platform: Platform, seed: int, duration: float, start_ns: int) -> PoseTrajectory:
    """T_world_lidar poses at 200 Hz for `duration` seconds; closed routes loop, open ones stop at the end."""
    rng = np.random.default_rng(seed + 202)
    closed = world.style == "campus"
    step = 0.05
    path = _resample_polyline(world.route, closed, step)
    # Round the polyline's corners a little (stays inside a 1.2 m passage: sigma 0.25 m of arc).
    path = gaussian_filter1d(path, 5.0, axis=0, mode="wrap" if closed else "nearest")
    speed = rng.uniform(*platform.speed)
    height = rng.uniform(*platform.height)
    t = np.arange(0.0, duration + 1.0 / POSE_RATE_HZ, 1.0 / POSE_RATE_HZ)
    s_idx = speed * t / step
    if closed:
        s_idx = s_idx % len(path)
    else:
        s_idx = np.minimum(s_idx, len(path) - 1)
    idx_path = np.arange(len(path) + (1 if closed else 0))
    ext = np.vstack([path, path[:1]]) if closed else path
    xy = np.c_[np.interp(s_idx, idx_path, ext[:, 0]), np.interp(s_idx, idx_path, ext[:, 1])]
    tangent = np.gradient(ext, axis=0)
    heading_path = np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0]))
    heading = gaussian_filter1d(np.interp(s_idx, idx_path, heading_path), 0.15 * POSE_RATE_HZ, mode="nearest")

    phase = rng.uniform(0, 2 * np.pi, 4)
    w = 2 * np.pi * platform.step_hz
    z = world.ground_height(xy) + height + platform.bob * np.sin(w * t + phase[0])
    sway = 0.6 * platform.bob * np.sin(0.5 * w * t + phase[1])
    xy = xy + sway[:, None] * np.c_[-np.sin(heading), np.cos(heading)]
    tilt = np.deg2rad(platform.tilt_deg)
    roll = tilt * np.sin(0.5 * w * t + phase[2])
    pitch = tilt * np.sin(0.37 * w * t + phase[3])
    yaw = heading + 0.5 * tilt * np.sin(0.23 * w * t + phase[1])
    poses = np.tile(np.eye(4), (len(t), 1, 1))
    poses[:, :3, :3] = Rotation.from_euler("ZYX", np.c_[yaw, pitch, roll]).as_matrix()
    poses[:, :3, 3] = np.c_[xy, z]
    stamps = start_ns + np.rint(t * 1e9).astype(np.int64)
    return PoseTrajectory(stamps, poses)
