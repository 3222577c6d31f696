"""The real KITTI raw sample as held-out completion frames (16 rings in, the rest scored)."""

import json

import numpy as np
import yaml

from depth_completion_ros.cli import main as dcr
from depth_completion_ros.completion.kitti_sample import KittiSample
from depth_completion_ros.sensors import beam_mask, rings_from_scan_order


def test_frames_split_rings_into_input_and_held_out_truth(kitti_sample_dir):
    sample = KittiSample(kitti_sample_dir)
    assert len(sample) == 40
    image, sparse, held_out = sample.frame(0)
    assert image.shape == sparse.shape == held_out.shape == (375, 1242) and image.dtype == np.uint8
    n_in, n_out = np.count_nonzero(sparse), np.count_nonzero(held_out)
    assert 2000 < n_in and 0.25 < n_in / n_out < 0.42, (n_in, n_out)  # 16 of 64 rings vs the other 48
    assert sparse.max() < 120 and held_out.max() < 120


def test_projection_follows_the_calibration_formula(kitti_sample_dir):
    # Brute force from calib.yaml's comment: [u w, v w, w] = P_rect_02 R_rect_00 T_cam0_velo X.
    calib = yaml.safe_load((kitti_sample_dir / "calib.yaml").read_text())
    P = np.reshape(calib["P_rect_02"], (3, 4))
    R = np.eye(4)
    R[:3, :3] = np.reshape(calib["R_rect_00"], (3, 3))
    T = np.reshape(calib["T_cam0_velo"], (4, 4))
    sample = KittiSample(kitti_sample_dir)
    points = sample.scan(0)[:, :3].astype(np.float64)
    kept = beam_mask(rings_from_scan_order(points), 4)
    _, sparse, _ = sample.frame(0)
    h = (P @ R @ T @ np.c_[points[kept], np.ones(kept.sum())].T).T
    w = h[:, 2]
    # Pixel centres at integer coordinates (the ROS convention of sensors.project_to_depth).
    u, v = np.floor(h[:, 0] / w + 0.5).astype(int), np.floor(h[:, 1] / w + 0.5).astype(int)
    inside = (w > 0.1) & (u >= 0) & (u < 1242) & (v >= 0) & (v < 375)
    # Every projected point's pixel holds a return no farther than it (nearest wins); w is the
    # rectified depth plus P's 2.7 mm stereo term.
    assert np.all(sparse[v[inside], u[inside]] > 0)
    assert np.all(sparse[v[inside], u[inside]] <= w[inside] + 1e-3)
    assert np.count_nonzero(sparse) == len(set(zip(u[inside], v[inside])))


def test_eval_depth_on_kitti_with_a_baseline(kitti_sample_dir, tmp_path):
    out = tmp_path / "kitti_linear.json"
    args = ["eval-depth", "--model", "linear", "--kitti", str(kitti_sample_dir), "--max-frames", "2", "--json", str(out)]
    assert dcr(args) == 0
    result = json.loads(out.read_text())
    assert result["n_frames"] == 2 and result["gt"] == "kitti_48_rings"
    assert 0.5 < result["mae"] < 5.0 and result["delta_1_25"] > 80, result
