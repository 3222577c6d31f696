"""The real KITTI raw sample as held-out completion frames (16 rings in, the rest scored)."""

import json

import numpy as np
import pytest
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

    from depth_completion_ros.recordings.poses import read_poses_csv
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


def test_import_kitti_reads_kittis_own_layout_with_its_timestamps_and_oxts_poses(kitti_sample_dir, tmp_path):
    """The sample laid out as KITTI publishes a drive, with OXTS fixes made from the KISS-ICP poses by
    inverting the devkit's Mercator projection here: the imported bag has those poses and stamps."""
    from scipy.spatial.transform import Rotation

    from depth_completion_ros.recordings.kitti_raw import EARTH_RADIUS_M, KittiDrive
    from depth_completion_ros.recordings.poses import read_poses_csv

    n = 6
    calib = yaml.safe_load((kitti_sample_dir / "calib.yaml").read_text())
    date = tmp_path / "2011_09_26"
    drive = date / "2011_09_26_drive_0001_sync"
    for sub, ext in (("image_02", "png"), ("velodyne_points", "bin")):
        (drive / sub / "data").mkdir(parents=True)
        for i in range(n):
            (drive / sub / "data" / f"{i:010d}.{ext}").symlink_to(kitti_sample_dir / sub / f"{i:010d}.{ext}")

    def numbers(a):
        return " ".join(f"{v:.17g}" for v in np.ravel(a))

    T_cam0_velo = np.asarray(calib["T_cam0_velo"], float).reshape(4, 4)
    (date / "calib_cam_to_cam.txt").write_text(
        f"calib_time: 09-Jan-2012 13:57:47\nS_rect_02: {numbers(calib['image_size'])}\n"
        f"R_rect_00: {numbers(calib['R_rect_00'])}\nP_rect_02: {numbers(calib['P_rect_02'])}\n")
    (date / "calib_velo_to_cam.txt").write_text(f"calib_time: 15-Mar-2012 11:37:16\nR: {numbers(T_cam0_velo[:3, :3])}\n"
                                                f"T: {numbers(T_cam0_velo[:3, 3])}\n")
    T_velo_imu = np.eye(4)
    T_velo_imu[:3, :3] = Rotation.from_euler("xyz", [0.01, -0.02, 0.015]).as_matrix()
    T_velo_imu[:3, 3] = [-0.81, 0.32, -0.80]
    (date / "calib_imu_to_velo.txt").write_text(f"R: {numbers(T_velo_imu[:3, :3])}\nT: {numbers(T_velo_imu[:3, 3])}\n")
    stamps = np.datetime64("2011-09-26T13:02:25.964389445", "ns").astype(np.int64) + np.arange(n) * 103_700_000
    (drive / "velodyne_points" / "timestamps.txt").write_text(
        "\n".join(str(np.datetime64(int(s), "ns")).replace("T", " ") for s in stamps) + "\n")

    rows = np.loadtxt(kitti_sample_dir / "poses_kissicp.csv", delimiter=",", comments="#")[:n]
    lidar = np.tile(np.eye(4), (n, 1, 1))
    lidar[:, :3, :3] = Rotation.from_quat(rows[:, 4:8]).as_matrix()
    lidar[:, :3, 3] = rows[:, 1:4]
    lidar = np.linalg.inv(lidar[0]) @ lidar
    imu = np.linalg.inv(T_velo_imu) @ lidar @ T_velo_imu  # IMU poses relative to the first
    lat0, lon0, alt0 = 49.011, 8.4227, 112.0
    scale = np.cos(np.deg2rad(lat0))
    world0 = np.eye(4)
    world0[:3, :3] = Rotation.from_euler("ZYX", [0.7, 0.01, -0.02]).as_matrix()
    world0[:3, 3] = [scale * EARTH_RADIUS_M * np.deg2rad(lon0),
                     scale * EARTH_RADIUS_M * np.log(np.tan(np.deg2rad(90 + lat0) / 2)), alt0]
    (drive / "oxts" / "data").mkdir(parents=True)
    for i, T in enumerate(world0 @ imu):
        lon = np.rad2deg(T[0, 3] / (scale * EARTH_RADIUS_M))
        lat = np.rad2deg(2 * np.arctan(np.exp(T[1, 3] / (scale * EARTH_RADIUS_M)))) - 90
        yaw, pitch, roll = Rotation.from_matrix(T[:3, :3]).as_euler("ZYX")
        (drive / "oxts" / "data" / f"{i:010d}.txt").write_text(numbers([lat, lon, T[2, 3], roll, pitch, yaw] + [0.0] * 24))

    official, sample = KittiDrive(drive), KittiSample(kitti_sample_dir)
    assert len(official) == n
    np.testing.assert_array_equal(official.camera.P, sample.camera.P)
    np.testing.assert_allclose(official.T_cam_lidar, sample.T_cam_lidar, atol=1e-12)
    assert dcr(["import-kitti", "--raw", str(drive), "--out", str(tmp_path / "bag")]) == 0
    poses = read_poses_csv(tmp_path / "bag" / "ground_truth" / "registered_poses.csv")
    np.testing.assert_array_equal(poses.stamps_ns, stamps)
    np.testing.assert_allclose(poses.at(stamps), lidar, atol=1e-6)
    (drive / "velodyne_points" / "timestamps.txt").write_text("2011-09-26 13:02:25.9\n")
    with pytest.raises(ValueError, match="1 timestamps for 6 scans"):
        KittiDrive(drive)
