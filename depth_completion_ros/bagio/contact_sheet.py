"""A contact sheet of what a bag's sensors saw: camera images with the 64- and 16-beam lidar
projected over them, the lidar range image, and a top view of the scans placed by the odometry
along the trajectory."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .reader import open_bag, read_messages
from ..msgs import cloud_to_array, image_to_array, pose_msg_to_matrix, stamp_to_ns
from ..plotting import plt, save_figure
from ..sensors.lidar import beam_mask, range_image_from_organised
from ..sensors.projection import project_to_depth
from ..sensors.calibration import Calibration


def _overlay(ax, image, depth, title):
    ax.imshow(image, cmap="gray", vmin=0, vmax=255)
    v, u = np.nonzero(depth)
    ax.scatter(u, v, c=depth[v, u], s=0.3, cmap="turbo", vmin=0, vmax=30, linewidths=0)
    ax.set_title(title, fontsize=8)
    ax.axis("off")


def write_contact_sheet(bag: Path, calibration: Calibration, out_png: Path, frames: int = 3) -> Path:
    """Read the bag back (as any user would) and draw `frames` moments spread over its length."""
    cam = calibration.cameras[0]
    images, scans, poses = {}, {}, {}
    with open_bag(bag) as reader:
        topics = [cam.image_topic, calibration.lidar_topic, calibration.odometry_topic]
        for topic, _, _, msg in read_messages(reader, topics):
            stamp = stamp_to_ns(msg.header.stamp)
            if topic == cam.image_topic:
                images[stamp] = msg
            elif topic == calibration.lidar_topic:
                scans[stamp] = msg
            else:
                poses[stamp] = pose_msg_to_matrix(msg)
    if not images or not scans:
        raise ValueError(f"{bag} has no messages on {cam.image_topic} or {calibration.lidar_topic}")
    image_stamps = np.array(sorted(images))
    scan_stamps = np.array(sorted(scans))
    picks = image_stamps[np.linspace(0, len(image_stamps) - 1, frames).astype(int)]
    fig, axes = plt.subplots(frames + 1, 3, figsize=(15, 3.2 * (frames + 1)))
    T_cam_lidar = np.linalg.inv(cam.T_lidar_cam)
    for row, stamp in enumerate(picks):
        image = image_to_array(images[stamp], "mono8")
        scan_stamp = scan_stamps[np.argmin(np.abs(scan_stamps - stamp))]
        cloud = cloud_to_array(scans[scan_stamp])
        xyz = np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=-1)
        valid = np.linalg.norm(xyz, axis=-1) > 0
        pts, rings = xyz[valid], np.broadcast_to(np.arange(cloud.shape[0])[:, None], cloud.shape)[valid]
        d64 = project_to_depth(pts, T_cam_lidar, cam.camera)
        d16 = project_to_depth(pts[beam_mask(rings, 4)], T_cam_lidar, cam.camera)
        t = (stamp - image_stamps[0]) * 1e-9
        _overlay(axes[row, 0], image, d64, f"t={t:.1f} s  64 beams: {np.count_nonzero(d64)} px")
        _overlay(axes[row, 1], image, d16, f"16 beams (every 4th ring): {np.count_nonzero(d16)} px")
        axes[row, 2].imshow(range_image_from_organised(xyz), cmap="turbo", vmin=0, vmax=30, aspect="auto")
        axes[row, 2].set_title("lidar range image (rings x columns, 0-30 m)", fontsize=8)
        axes[row, 2].axis("off")
    gs = axes[frames, 0].get_gridspec()
    for ax in axes[frames]:
        ax.remove()
    top = fig.add_subplot(gs[frames, :])
    if poses:
        pose_stamps = np.array(sorted(poses))
        for stamp in scan_stamps[:: max(1, len(scan_stamps) // 20)]:
            T = poses[pose_stamps[np.argmin(np.abs(pose_stamps - stamp))]]
            cloud = cloud_to_array(scans[stamp])
            xyz = np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=-1).reshape(-1, 3)[::7]
            xyz = xyz[np.linalg.norm(xyz, axis=1) > 0] @ T[:3, :3].T + T[:3, 3]
            top.scatter(xyz[:, 0], xyz[:, 1], s=0.1, c="0.4", linewidths=0)
        path = np.array([poses[s][:3, 3] for s in pose_stamps])
        top.plot(path[:, 0], path[:, 1], "r-", lw=1.5, label="trajectory")
        top.plot(path[0, 0], path[0, 1], "go", label="start")
        top.set_aspect("equal")
        top.legend(fontsize=8, loc="upper right")
    top.set_title("scans placed by the ground-truth odometry, seen from above (map frame, m)", fontsize=8)
    return save_figure(fig, out_png, f"{Path(bag).name}: {calibration.rig} rig, {len(images)} images, {len(scans)} scans")
