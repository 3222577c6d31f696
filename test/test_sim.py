"""The simulator and its bags: read back with independent readers (rosbags' AnyReader, the mcap
library, trimesh, plain CSV parsing), ground truth checked against the world mesh and the lidar,
and the properties of the simulated campus, trajectories and sensors."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
import yaml
from mcap.reader import make_reader
from rosbags.highlevel import AnyReader
from scipy.spatial import cKDTree

from depth_completion_ros.cli import main as dcr
from depth_completion_ros.msgs import camera_info_to_camera, cloud_to_array, pose_msg_to_matrix, stamp_to_ns
from depth_completion_ros.sensors import OS1_64, PoseTrajectory, beam_mask, invert, project_to_depth
from depth_completion_ros.sensors.calibration import load_calibration
from depth_completion_ros.sim.render import SKY_DEPTH, Raycaster, render_range_image
from depth_completion_ros.sim.rigs import get_rig
from depth_completion_ros.sim.sequence import START_NS, Sequence
from depth_completion_ros.sim.simulate import ouster_points, simulate
from depth_completion_ros.sim.trajectory import make_trajectory
from depth_completion_ros.sim.world import make_world

REPO = Path(__file__).resolve().parents[1]
LIDAR_TOPIC = "/os1_cloud_node/points"
ODOM_TOPIC = "/ground_truth/odom"
CAMERA_NS = {
    "ncd": ["/camera/infra1"],
    "maths3cam": ["/camera/infra1", "/camera_left/infra1", "/camera_right/infra1"],
}
# Ouster OS1-64, NCD-era driver: name -> (offset, PointField datatype).
OUSTER_FIELDS = {"x": (0, 7), "y": (4, 7), "z": (8, 7), "intensity": (16, 7), "t": (20, 6),
                 "reflectivity": (24, 4), "ring": (26, 2), "ambient": (28, 4), "range": (32, 6)}
FORMATS = ("mcap", "sqlite3", "ros1")


@pytest.fixture(scope="module")
def bag_messages(simulated_bags):
    """format -> topic -> [(log time ns, msgtype, message)], read with rosbags' AnyReader."""
    cache = {}

    def read(fmt):
        if fmt not in cache:
            topics = {}
            with AnyReader([simulated_bags[fmt].bag]) as reader:
                for conn, t_ns, raw in reader.messages():
                    message = reader.deserialize(raw, conn.msgtype)
                    topics.setdefault(conn.topic, []).append((t_ns, conn.msgtype, message))
            cache[fmt] = topics
        return cache[fmt]

    return read


def _expected_topics(rig: str) -> dict[str, str]:
    topics = {LIDAR_TOPIC: "sensor_msgs/msg/PointCloud2", ODOM_TOPIC: "nav_msgs/msg/Odometry"}
    for ns in CAMERA_NS[rig]:
        topics[f"{ns}/image_rect_raw"] = "sensor_msgs/msg/Image"
        topics[f"{ns}/camera_info"] = "sensor_msgs/msg/CameraInfo"
    return topics


def _stamps(messages) -> np.ndarray:
    return np.array([stamp_to_ns(msg.header.stamp) for _, _, msg in messages], dtype=np.int64)


# ---------------------------------------------------------------- the bags


@pytest.mark.parametrize("fmt", FORMATS)
def test_bag_has_the_topics_types_sizes_and_rates_of_the_spec(fmt, simulated_bags, bag_messages):
    sim = simulated_bags[fmt]
    topics = bag_messages(fmt)
    assert {topic: msgs[0][1] for topic, msgs in topics.items()} == _expected_topics(sim.rig)
    for topic, msgs in topics.items():
        assert np.array_equal([t for t, _, _ in msgs], _stamps(msgs)), f"{topic}: log time != header stamp"

    scans = topics[LIDAR_TOPIC]
    assert len(scans) == int(sim.duration * 10)
    assert np.all(np.diff(_stamps(scans)) == 100_000_000)  # 10 Hz
    for _, _, cloud in scans:
        assert (cloud.height, cloud.width, cloud.point_step, cloud.row_step) == (64, 1024, 48, 48 * 1024)
        assert cloud.header.frame_id == "os1_lidar" and len(cloud.data) == 64 * 1024 * 48
        assert {f.name: (f.offset, f.datatype) for f in cloud.fields} == OUSTER_FIELDS

    rig = get_rig(sim.rig)
    for ns, mount in zip(CAMERA_NS[sim.rig], rig.cameras):
        images, infos = topics[f"{ns}/image_rect_raw"], topics[f"{ns}/camera_info"]
        assert len(images) == len(infos) == int(sim.duration * 15)
        assert np.all(np.abs(np.diff(_stamps(images)) - 1e9 / 15) <= 1)  # 15 Hz
        assert np.array_equal(_stamps(images), _stamps(infos))
        for _, _, image in images:
            assert (image.width, image.height, image.encoding, image.step) == (848, 480, "mono8", 848)
            assert image.header.frame_id == mount.camera.frame_id and len(image.data) == 848 * 480
        info = infos[0][2]
        assert info.distortion_model == "plumb_bob" and (info.width, info.height) == (848, 480)
        camera = camera_info_to_camera(info)
        assert camera.D.shape == (5,)
        np.testing.assert_array_equal(camera.K, mount.camera.K)
        np.testing.assert_array_equal(camera.P, mount.camera.P)

    odometry = topics[ODOM_TOPIC]
    assert np.all(np.diff(_stamps(odometry)) == 20_000_000)
    assert all(msg.header.frame_id == "map" and msg.child_frame_id == "os1_lidar" for _, _, msg in odometry)


def test_mcap_file_reads_with_the_mcap_library(simulated_bags, bag_messages):
    sim = simulated_bags["mcap"]
    (path,) = sim.bag.glob("*.mcap")
    counts, sizes = {}, {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        channels = {c.topic: (c.message_encoding, summary.schemas[c.schema_id].name) for c in summary.channels.values()}
        log_times = []
        for _, channel, message in reader.iter_messages(log_time_order=False):
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            sizes.setdefault(channel.topic, len(message.data))
            log_times.append(message.log_time)
    expected = _expected_topics(sim.rig)
    assert channels == {topic: ("cdr", msgtype) for topic, msgtype in expected.items()}
    assert counts == {topic: len(msgs) for topic, msgs in bag_messages("mcap").items()}
    assert summary.statistics.message_count == sum(counts.values())
    assert np.all(np.diff(log_times) >= 0)  # written in time order
    # CDR payloads hold the raw arrays: a 64 x 1024 x 48 B cloud, an 848 x 480 mono8 image.
    assert 64 * 1024 * 48 < sizes[LIDAR_TOPIC] < 64 * 1024 * 48 + 1024
    assert 848 * 480 < sizes["/camera/infra1/image_rect_raw"] < 848 * 480 + 256


def test_sixteen_beams_cover_a_quarter_of_the_64_beam_pixels(simulated_bags, bag_messages):
    sim = simulated_bags["ros1"]
    mount = get_rig(sim.rig).cameras[0]
    T_cam_lidar = invert(mount.T_lidar_cam)
    for _, _, cloud in bag_messages("ros1")[LIDAR_TOPIC]:
        points = cloud_to_array(cloud)
        valid = points["range"] > 0
        xyz = np.stack([points[k] for k in "xyz"], axis=-1)
        assert np.array_equal(points["ring"], np.repeat(np.arange(64), 1024).reshape(64, 1024))
        d64 = project_to_depth(xyz[valid], T_cam_lidar, mount.camera)
        d16 = project_to_depth(xyz[valid & beam_mask(points["ring"], 4)], T_cam_lidar, mount.camera)
        assert 0.2 < np.count_nonzero(d16) / np.count_nonzero(d64) < 0.3
        assert np.all((d16 > 0) <= (d64 > 0))


# ---------------------------------------------------------------- ground truth


def test_registered_poses_csv_matches_the_odometry(simulated_bags, bag_messages):
    sim = simulated_bags["sqlite3"]
    path = sim.ground_truth / "registered_poses.csv"
    assert path.read_text().splitlines()[0] == "#sec,nsec,x,y,z,qx,qy,qz,qw"
    rows = np.loadtxt(path, delimiter=",", comments="#", ndmin=2)
    assert rows.shape[1] == 9
    stamps = rows[:, 0].astype(np.int64) * 1_000_000_000 + rows[:, 1].astype(np.int64)
    topics = bag_messages("sqlite3")
    assert np.array_equal(stamps, _stamps(topics[LIDAR_TOPIC]))  # one pose per scan
    odometry = {stamp_to_ns(m.header.stamp): m.pose.pose for _, _, m in topics[ODOM_TOPIC]}
    for stamp, row in zip(stamps, rows):
        pose = odometry[stamp]
        q = np.array([pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w])
        np.testing.assert_allclose(row[2:5], [pose.position.x, pose.position.y, pose.position.z], atol=1e-8)
        np.testing.assert_allclose(row[5:9] * np.sign(row[5:9] @ q), q, atol=1e-8)


def test_survey_cloud_lies_on_the_world_mesh_at_2cm_spacing(simulated_bags):
    sim = simulated_bags["sqlite3"]
    world = trimesh.load(sim.ground_truth / "world.ply")
    assert isinstance(world, trimesh.Trimesh)
    assert len(world.faces) == len(make_world(sim.seed).mesh.faces)
    survey = trimesh.load(sim.ground_truth / "survey_cloud.ply")
    assert isinstance(survey, trimesh.PointCloud)
    points = np.asarray(survey.vertices)
    assert len(points) > 20_000

    sample = points[np.random.default_rng(0).choice(len(points), 40, replace=False)]
    _, distance, _ = trimesh.proximity.closest_point_naive(world, sample)
    assert distance.max() < 1e-3
    nearest, _ = cKDTree(points).query(points, k=2)
    assert nearest[:, 1].mean() <= 0.02
    # Surveyed from stations on the path: every point within the survey radius of a scan pose.
    positions = np.loadtxt(sim.ground_truth / "registered_poses.csv", delimiter=",", comments="#")[:, 2:5]
    assert cKDTree(positions).query(points)[0].max() <= sim.survey_radius + 1e-3


def test_survey_covers_every_surface_a_station_sees_near_or_far():
    """Like NCD's survey: what a scan from a survey station hits within the radius is in the survey,
    also far surfaces hidden from the stations nearest to them."""
    from depth_completion_ros.sim.simulate import FAR_STATION_STRIDE, survey_cloud, survey_stations

    radius = 30.0
    seq = Sequence(get_rig("maths3cam"), 11, 8.0)
    stamps = seq.stamps(5.0)
    survey = cKDTree(survey_cloud(seq, stamps, radius))
    directions = OS1_64.ray_directions().reshape(-1, 3)
    gaps = []
    for station in survey_stations(seq.trajectory.at(stamps)[:, :3, 3])[::FAR_STATION_STRIDE]:
        hit = seq.raycaster.distances(station, directions)
        inside = np.isfinite(hit) & (hit < radius - 0.5)
        gaps.append(survey.query(station + directions[inside] * hit[inside, None])[0])
    gaps = np.concatenate(gaps)
    assert len(gaps) > 100_000
    assert np.mean(gaps > 0.05) < 2e-4, np.mean(gaps > 0.05)


def test_calibration_yaml_describes_the_rig(simulated_bags):
    sim = simulated_bags["mcap"]
    calibration = load_calibration(sim.ground_truth)
    rig = get_rig(sim.rig)
    assert calibration.rig == "maths3cam" and calibration.lidar == OS1_64
    assert (calibration.lidar_topic, calibration.odometry_topic) == (LIDAR_TOPIC, ODOM_TOPIC)
    assert [c.name for c in calibration.cameras] == ["front", "left", "right"]
    for loaded, mount in zip(calibration.cameras, rig.cameras):
        assert (loaded.image_topic, loaded.info_topic) == (mount.image_topic, mount.info_topic)
        np.testing.assert_array_equal(loaded.T_lidar_cam, mount.T_lidar_cam)
        np.testing.assert_array_equal(loaded.camera.P, mount.camera.P)
        assert loaded.camera.frame_id == mount.camera.frame_id and loaded.camera.shape == (480, 848)


def test_dense_depth_matches_the_lidar_returns(simulated_bags, bag_messages):
    """Project every scan into every camera at the camera's own stamp (poses interpolated from the
    bag's odometry): the lidar's z agrees with the rendered dense depth within its 3 cm noise."""
    sim = simulated_bags["mcap"]
    topics = bag_messages("mcap")
    calibration = load_calibration(sim.ground_truth)
    dense_depth = yaml.safe_load((sim.ground_truth / "calibration.yaml").read_text())["dense_depth"]
    assert dense_depth["sky_m"] == SKY_DEPTH == 256.0
    files = dense_depth["files"]
    depth_stamps = np.load(sim.ground_truth / dense_depth["stamps"])
    assert np.array_equal(depth_stamps, _stamps(topics["/camera/infra1/image_rect_raw"]))
    odometry = topics[ODOM_TOPIC]
    trajectory = PoseTrajectory(_stamps(odometry), np.array([pose_msg_to_matrix(m) for _, _, m in odometry]))
    scans = [(stamp_to_ns(c.header.stamp), cloud_to_array(c)) for _, _, c in topics[LIDAR_TOPIC]]
    saw_sky, checked = False, 0
    for cam in calibration.cameras:
        dense = np.load(sim.ground_truth / files[cam.name])
        assert dense.shape == (len(depth_stamps), 480, 848) and dense.dtype == np.float32
        assert np.all((dense > 0) & (dense <= SKY_DEPTH))
        saw_sky |= bool(np.any(dense == SKY_DEPTH))
        for frame, stamp in enumerate(depth_stamps):
            if not trajectory.covers(stamp):
                continue
            scan_stamp, points = min(scans, key=lambda s: abs(s[0] - stamp))
            T_cam_lidar = invert(trajectory.at(stamp) @ cam.T_lidar_cam) @ trajectory.at(scan_stamp)
            valid = points["range"] > 0
            xyz = np.stack([points[k] for k in "xyz"], axis=-1)[valid]
            lidar = project_to_depth(xyz, T_cam_lidar, cam.camera)
            both = lidar > 0
            assert both.sum() > 5000
            error = np.abs(lidar[both] - dense[frame][both])
            assert np.median(error) < 0.03, f"{cam.name} frame {frame}"
            assert np.mean(error < 0.1) > 0.95, f"{cam.name} frame {frame}"
            checked += 1
    assert saw_sky and checked >= 3 * (len(depth_stamps) - 1)


def test_simulate_refuses_an_existing_output(tmp_path):
    with pytest.raises(ValueError, match="already exists"):
        simulate(tmp_path, get_rig("ncd"), 0, 0.5, "mcap")
    assert dcr(["simulate", "--out", str(tmp_path), "--duration", "0.5"]) == 2


def test_planning_queries_lie_on_the_route_either_side_of_the_passage(simulated_bags):
    from depth_completion_ros.sim.planning_queries import read_query

    sim = simulated_bags["mcap"]
    courtyard, passage = (read_query(sim.ground_truth, name) for name in ("courtyard", "passage"))
    np.testing.assert_array_equal(courtyard["goal"], passage["start"])
    assert courtyard["start_time_s"] == 0.0 < courtyard["goal_time_s"] == passage["start_time_s"] < passage["goal_time_s"]
    world, rig = make_world(sim.seed), get_rig(sim.rig)
    trajectory = make_trajectory(world, rig.platform, sim.seed, passage["goal_time_s"] + 5.0, START_NS)
    for query in (courtyard, passage):
        for end in ("start", "goal"):
            at = trajectory.at(START_NS + int(query[f"{end}_time_s"] * 1e9))[:3, 3]
            np.testing.assert_allclose(query[end], at, atol=2e-3)
    entrance, corner = world.route[1], world.route[2]
    # The passage starts in the courtyard before the entrance and ends in the lane past the corner.
    assert passage["start"][1] > entrance[1] + 2.0 and passage["goal"][1] == pytest.approx(corner[1], abs=0.3)
    assert passage["goal"][0] > corner[0] + 2.5
    with pytest.raises(ValueError, match="no query 'roof'"):
        read_query(sim.ground_truth, "roof")


def test_camera_rate_thins_the_images(tmp_path):
    bag = simulate(tmp_path / "thin", get_rig("ncd"), 0, 0.4, "mcap", survey_radius=2.0, camera_rate=5.0)
    with AnyReader([bag]) as reader:
        images = [t for c, t, _ in reader.messages() if c.msgtype == "sensor_msgs/msg/Image"]
    assert len(images) == 2 and np.diff(images)[0] == pytest.approx(2e8, abs=1)
    with pytest.raises(ValueError, match="camera rate"):
        simulate(tmp_path / "fast", get_rig("ncd"), 0, 0.4, "mcap", camera_rate=30.0)


# ---------------------------------------------------------------- the simulator


def test_seeds_change_the_layout():
    a, b = make_world(1), make_world(2)
    assert len(a.mesh.faces) != len(b.mesh.faces)
    assert not np.allclose(a.mesh.bounds, b.mesh.bounds)
    assert not np.allclose(a.route, b.route)
    with pytest.raises(ValueError, match="world style"):
        make_world(1, "moon")
    with pytest.raises(ValueError, match="rig"):
        get_rig("drone")


def test_park_opens_the_campus_onto_a_far_field():
    """The park is the campus's layout and route plus parkland: from the route's start, rays from
    the horizon to 10 degrees up find almost nothing beyond 30 m in the closed campus and a tenth
    of their returns 30-80 m out in the park, with most of them still hitting something."""
    azimuth, elevation = np.meshgrid(np.deg2rad(np.arange(0, 360, 1.0)), np.deg2rad(np.arange(0, 12, 2.0)))
    directions = np.c_[(np.cos(elevation) * np.cos(azimuth)).ravel(), (np.cos(elevation) * np.sin(azimuth)).ravel(),
                       np.sin(elevation).ravel()]
    for seed in (0, 5):
        campus, park = make_world(seed), make_world(seed, "park")
        assert park.style == "campus" and np.array_equal(park.route, campus.route)
        origin = np.r_[campus.route[0], campus.ground_height(campus.route[:1])[0] + 1.4]
        far = {}
        for name, world in (("campus", campus), ("park", park)):
            reach = Raycaster(world.mesh).distances(np.broadcast_to(origin, directions.shape), directions)
            far[name] = np.mean((reach > 30) & (reach < 80))
            assert np.mean(np.isfinite(reach)) > 0.95
        assert far["campus"] < 0.03 and far["park"] > 0.08


def test_car_wobbles_no_more_than_the_real_kitti_car(kitti_sample_dir):
    """The simulated car's roll/pitch wobble and bob against the real sample's lidar poses (10 Hz,
    4 s): each within a factor two of the real half-range about a smooth (quadratic) trend."""
    from scipy.spatial.transform import Rotation

    rows = np.loadtxt(kitti_sample_dir / "poses_kissicp.csv", delimiter=",", comments="#")
    t = np.arange(len(rows))

    def half_range(values):
        return np.ptp(values - np.polyval(np.polyfit(t, values, 2), t)) / 2

    zyx = Rotation.from_quat(rows[:, 4:8]).as_euler("ZYX", degrees=True)
    real_tilt, real_bob = max(half_range(zyx[:, 1]), half_range(zyx[:, 2])), half_range(rows[:, 3])
    car = get_rig("kitti").platform
    assert real_tilt / 2 <= car.tilt_deg <= 2 * real_tilt
    assert real_bob / 2 <= car.bob <= 2 * real_bob


def test_same_seed_renders_identical_bytes_and_matches_the_bag(simulated_bags, bag_messages):
    sim = simulated_bags["sqlite3"]
    first, second = (Sequence(get_rig(sim.rig), sim.seed, sim.duration) for _ in range(2))
    topics = bag_messages("sqlite3")
    _, _, cloud = topics[LIDAR_TOPIC][1]
    stamp = stamp_to_ns(cloud.header.stamp)
    scan = first.lidar_scan(stamp)
    again = second.lidar_scan(stamp)
    assert scan.keys() == again.keys() and all(np.array_equal(scan[k], again[k]) for k in scan)
    assert ouster_points(scan).tobytes() == bytes(cloud.data)

    _, _, image_msg = topics["/camera/infra1/image_rect_raw"][2]
    image_stamp = stamp_to_ns(image_msg.header.stamp)
    mount = first.rig.cameras[0]
    image, depth = first.camera_frame(mount, image_stamp)
    image_again, depth_again = second.camera_frame(mount, image_stamp)
    assert image.tobytes() == image_again.tobytes() == bytes(image_msg.data)
    assert np.array_equal(depth, depth_again)
    # The simulator renders frames on several threads: each lands in its own row of the dense depth.
    gt = sim.root / "ground_truth" / "depth"
    row = list(np.load(gt / "stamps_ns.npy")).index(image_stamp)
    assert np.array_equal(np.load(gt / f"{mount.name}.npy", mmap_mode="r")[row], depth)
    assert not np.array_equal(first.lidar_scan(stamp + 100_000_000)["range"], scan["range"])


def test_campus_has_a_narrow_passage():
    """Cast horizontal rays along +-x and +-y from the walked path: where both sides of one axis are
    within 2 m, the walker is between two walls, and that gap is 1.2-1.6 m wide."""
    world = make_world(3)
    raycaster = Raycaster(world.mesh)
    trajectory = make_trajectory(world, get_rig("ncd").platform, 3, 40.0, START_NS)
    positions = trajectory.poses[::20, :3, 3]  # every 0.1 s
    axes = np.array([[1.0, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]])
    reach = np.stack([raycaster.distances(positions, np.broadcast_to(a, positions.shape)) for a in axes], axis=1)
    width = np.minimum(reach[:, 0] + reach[:, 1], reach[:, 2] + reach[:, 3])
    inside = width < 2.0
    walked = np.linalg.norm(np.diff(positions[inside][:, :2], axis=0), axis=1)
    assert walked[walked < 0.5].sum() > 8.0  # metres of passage along the route
    assert np.all((width[inside] >= 1.2) & (width[inside] <= 1.6))


@pytest.mark.parametrize("rig_name, speed, height", [
    ("ncd", (1.2, 1.5), (1.2, 1.6)),  # handheld
    ("maths3cam", (0.55, 0.65), (0.68, 0.72)),  # legged robot
])
def test_trajectory_speed_and_height_per_platform(rig_name, speed, height):
    platform = get_rig(rig_name).platform
    assert (platform.speed, platform.height) == (speed, height)
    for seed in (0, 7):
        world = make_world(seed)
        trajectory = make_trajectory(world, platform, seed, 20.0, START_NS)
        assert np.all(np.diff(trajectory.stamps_ns) == 5_000_000)  # 200 Hz
        xyz = trajectory.poses[:, :3, 3]
        ground_speed = np.linalg.norm(np.diff(xyz[:, :2], axis=0), axis=1) * 200.0
        assert speed[0] - 0.02 <= np.median(ground_speed) <= speed[1] + 0.02
        above_ground = xyz[:, 2] - world.ground_height(xyz[:, :2])
        assert np.all((above_ground >= height[0] - platform.bob) & (above_ground <= height[1] + platform.bob))
        np.testing.assert_allclose(np.linalg.det(trajectory.poses[:, :3, :3]), 1.0, atol=1e-9)


def test_lidar_scan_has_dropouts_noise_and_per_column_time():
    seq = Sequence(get_rig("ncd"), 4, 0.5)
    stamp = START_NS + 200_000_000
    scan = seq.lidar_scan(stamp)
    exact = render_range_image(seq.raycaster, seq.trajectory.at(stamp), OS1_64)
    returned = scan["range"] > 0
    hit = np.isfinite(exact) & (exact >= OS1_64.min_range) & (exact <= OS1_64.max_range)
    assert np.all(returned <= hit)
    dropped = np.mean(hit & ~returned) / np.mean(hit)
    assert 0.001 < dropped < 0.15  # dropouts exist, most rays return
    assert returned.mean() > 0.8
    error = scan["range"][returned] - exact[returned]
    assert abs(np.mean(error)) < 0.005 and 0.025 < np.std(error) < 0.035  # 3 cm range noise
    np.testing.assert_allclose(np.linalg.norm(scan["xyz"], axis=-1), scan["range"], rtol=1e-5, atol=1e-6)
    assert np.all(scan["xyz"][~returned] == 0) and np.all(scan["intensity"][~returned] == 0)
    assert np.array_equal(scan["ring"], np.repeat(np.arange(64), 1024).reshape(64, 1024))
    t = scan["t"].astype(np.int64)
    assert np.all(np.diff(t, axis=1) > 0) and np.all(t == t[:1]) and t[0, 0] == 0 and t[0, -1] < 100_000_000


# ---------------------------------------------------------------- dcr dataset and the command line


def test_dcr_dataset_exports_two_samples(tmp_path):
    out = tmp_path / "dataset"
    assert dcr(["dataset", "--out", str(out), "--rig", "ncd", "--seeds", "5", "--samples", "2"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["samples"] == 2 and manifest["keys"] == ["image", "sparse16", "depth64", "dense", "accumulated"]
    assert manifest["shards"] == [{"dir": "shard_000", "count": 2}] and manifest["sky_depth_m"] == 256.0
    arrays = {key: np.load(out / "shard_000" / f"{key}.npy") for key in manifest["keys"]}
    for key, array in arrays.items():
        assert array.shape == (2, 480, 848), key
        assert array.dtype == (np.uint8 if key == "image" else np.float32), key
    s16, d64, acc, dense = arrays["sparse16"], arrays["depth64"], arrays["accumulated"], arrays["dense"]
    assert np.all((s16 > 0) <= (d64 > 0)) and np.all(d64[s16 > 0] <= s16[s16 > 0])  # 16 of the 64 beams
    assert 0.2 < np.count_nonzero(s16) / np.count_nonzero(d64) < 0.3
    assert np.count_nonzero(acc) > 3 * np.count_nonzero(d64)
    assert np.all((dense > 0) & (dense <= 256.0))
    for sparse in (d64, acc):  # the lidar, single or accumulated over 11 scans, agrees with the dense truth
        close = np.abs(sparse - dense)[sparse > 0] < 0.1
        assert close.mean() > 0.95
    assert arrays["image"].std() > 10
    assert dcr(["dataset", "--out", str(out), "--seeds", "5", "--samples", "2"]) == 2  # refuses to overwrite


@pytest.mark.parametrize("args, expected", [
    (["--help"], ["simulate", "dataset"]),
    (["simulate", "--help"], ["--survey-radius", "--format", "--rig"]),
])
def test_dcr_help_runs(args, expected):
    result = subprocess.run([sys.executable, "-m", "depth_completion_ros.cli", *args], cwd=REPO,
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert all(word in result.stdout for word in expected)
