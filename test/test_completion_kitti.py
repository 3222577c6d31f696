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


def test_import_kitti_writes_a_bag_with_the_kitti_rig_topics_that_dcr_map_reads(kitti_sample_dir, tmp_path):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    from depth_completion_ros.bagio.poses import read_poses_csv
    from depth_completion_ros.sensors.calibration import load_calibration
    from depth_completion_ros.sim.rigs import get_rig

    out = tmp_path / "kitti_real"
    assert dcr(["import-kitti", "--raw", str(kitti_sample_dir), "--out", str(out)]) == 0
    rig = get_rig("kitti")
    mount = rig.cameras[0]
    expected = {rig.lidar_topic: "sensor_msgs/msg/PointCloud2", mount.image_topic: "sensor_msgs/msg/Image",
                mount.info_topic: "sensor_msgs/msg/CameraInfo", "/ground_truth/odom": "nav_msgs/msg/Odometry"}
    with AnyReader([out], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == expected
        assert {c.topic: c.msgcount for c in reader.connections} == dict.fromkeys(expected, 40)
        first = {}
        for connection, _, raw in reader.messages():
            first.setdefault(connection.topic, reader.deserialize(raw, connection.msgtype))
    image, info, cloud = first[mount.image_topic], first[mount.info_topic], first[rig.lidar_topic]
    assert (image.width, image.height, image.encoding) == (1242, 375, "mono8") and (info.width, info.height) == (1242, 375)
    # The scan read back with an independent reader of the fields equals the .bin file's points.
    offsets = {f.name: f.offset for f in cloud.fields}
    records = np.frombuffer(cloud.data, np.uint8).reshape(-1, cloud.point_step)
    xyz = np.stack([records[:, offsets[k]:offsets[k] + 4].copy().view("<f4")[:, 0] for k in "xyz"], axis=1)
    rings = records[:, offsets["ring"]:offsets["ring"] + 2].copy().view("<u2")[:, 0]
    points = np.fromfile(kitti_sample_dir / "velodyne_points" / "0000000000.bin", np.float32).reshape(-1, 4)
    np.testing.assert_array_equal(xyz, points[:, :3])
    np.testing.assert_array_equal(rings, rings_from_scan_order(points[:, :3]))
    # Ground truth beside the bag: the drive's calibration and its poses.
    calibration = load_calibration(out / "ground_truth")
    sample = KittiSample(kitti_sample_dir)
    np.testing.assert_allclose(calibration.cameras[0].T_lidar_cam @ sample.T_cam_lidar, np.eye(4), atol=1e-8)
    np.testing.assert_array_equal(calibration.cameras[0].camera.P, sample.camera.P)
    poses = read_poses_csv(out / "ground_truth" / "registered_poses.csv")
    assert len(poses.stamps_ns) == 40 and np.all(np.diff(poses.stamps_ns) == 100_000_000)
    row = np.loadtxt(kitti_sample_dir / "poses_kissicp.csv", delimiter=",", comments="#")[39]
    np.testing.assert_allclose(poses.at(poses.stamps_ns[39])[:3, 3], row[1:4], atol=1e-6)
    # dcr map runs on it unchanged (every second scan: 5 Hz), from its odometry or from the poses file.
    maps = {}
    for name, extra in (("raw16", []), ("raw16_csv", ["--poses", str(out / "ground_truth" / "registered_poses.csv")]),
                        ("raw64", [])):
        assert dcr(["map", "--bag", str(out), "--input", name[:5], "--out", str(tmp_path / name), *extra]) == 0
        maps[name] = json.loads((tmp_path / name / "summary.json").read_text())
    assert maps["raw16"]["scans"] == 20 and maps["raw16"]["free_volume_m3"] > 500
    assert maps["raw16_csv"]["free_volume_m3"] == maps["raw16"]["free_volume_m3"]
    assert maps["raw64"]["free_volume_m3"] > 1.5 * maps["raw16"]["free_volume_m3"]
    # Scored against the 64-beam map of the same drive, inside the camera's view.
    scores = tmp_path / "scores.json"
    assert dcr(["eval-map", "--map", str(tmp_path / "raw16"), "--reference", str(tmp_path / "raw64"),
                "--in-view", "front", "--json", str(scores)]) == 0
    scored = json.loads(scores.read_text())
    assert 0 < scored["free_m3"] < maps["raw16"]["free_volume_m3"]
    assert scored["free_confirmed_m3"] > 0.9 * scored["free_m3"]  # 64 beams see what 16 of them see


def test_real_dataset_holds_held_out_and_accumulated_truth_inside_its_split(kitti_sample_dir, tmp_path):
    from depth_completion_ros.completion.dataset import CompletionDataset

    alone = tmp_path / "alone"
    assert dcr(["dataset-kitti", "--raw", str(kitti_sample_dir), "--frames", "12-12", "--out", str(alone)]) == 0
    image, sparse, depth64 = CompletionDataset(alone, gt="depth64").frame(0)
    _, sparse_again, accumulated = CompletionDataset(alone, gt="accumulated").frame(0)
    sample_image, sample_sparse, held_out = KittiSample(kitti_sample_dir).frame(12)
    np.testing.assert_array_equal(image, sample_image)
    np.testing.assert_array_equal(sparse, sample_sparse)
    np.testing.assert_array_equal(depth64, held_out)
    # A one-frame split accumulates nothing else (up to the round trip through the world frame).
    assert np.mean((accumulated > 0) == (held_out > 0)) > 0.9999
    same = (accumulated > 0) & (held_out > 0)
    np.testing.assert_allclose(accumulated[same], held_out[same], atol=1e-4)

    split = tmp_path / "split"
    assert dcr(["dataset-kitti", "--raw", str(kitti_sample_dir), "--frames", "10-14", "--out", str(split)]) == 0
    frames = CompletionDataset(split, gt="accumulated")
    assert len(frames) == 5
    _, _, accumulated = frames.frame(2)
    assert np.count_nonzero(accumulated) > 1.5 * np.count_nonzero(held_out)  # neighbours fill in more pixels
    both = (accumulated > 0) & (held_out > 0)
    assert np.all(accumulated[both] <= held_out[both] + 1e-4)  # the nearest return wins each pixel
    assert np.median(np.abs(accumulated[both] - held_out[both])) < 0.05  # the poses register the scans
