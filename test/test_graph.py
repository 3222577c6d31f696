"""The bag player and the whole node graph over the real DDS: bags replayed as stored, the graph in
lockstep against `dcr map` on the same bag, and `dcr launch` as users start it."""

import subprocess
import sys
import threading
import time

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")


def test_player_replays_ros1_messages_as_stored_with_poses_remaps_and_a_window(ros, spin_until, simulated_bags):
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rclpy.serialization import deserialize_message
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import PointCloud2

    from depth_completion_ros.recordings.poses import read_poses_csv
    from depth_completion_ros.bagio.reader import open_bag, read_messages
    from depth_completion_ros.msgs import pose_msg_to_matrix, stamp_to_ns
    from depth_completion_ros.nodes.bag_player import BagPlayer

    bag = simulated_bags["ros1"]
    with open_bag(bag.bag) as reader:
        start_ns = reader.start_time
        stored = [(t, m) for _, _, t, m in read_messages(reader, ["/os1_cloud_node/points"])]
    window = (start_ns + 100_000_000, start_ns + 350_000_000)
    expected = [m for t, m in stored if window[0] <= t < window[1]]
    poses = read_poses_csv(bag.ground_truth / "registered_poses.csv")
    tester = rclpy.create_node("player_tester", context=ros)
    clouds, odoms, remapped, clock = [], [], [], []
    tester.create_subscription(PointCloud2, "/os1_cloud_node/points", clouds.append, 100, raw=True)
    tester.create_subscription(Odometry, "/csv_odom", odoms.append, 100)
    tester.create_subscription(Odometry, "/remapped_odom", remapped.append, 100)
    tester.create_subscription(Clock, "/clock", clock.append, 100)
    executor = SingleThreadedExecutor(context=ros)
    executor.add_node(tester)
    player = BagPlayer(context=ros, parameter_overrides=[
        Parameter("bag", value=str(bag.bag)), Parameter("rate", value=5.0), Parameter("start", value=0.1),
        Parameter("duration", value=0.25), Parameter("poses_csv", value=str(bag.ground_truth / "registered_poses.csv")),
        Parameter("odometry_topic", value="/csv_odom"), Parameter("remap", value=["/ground_truth/odom:=/remapped_odom"]),
        Parameter("wait_for_topics", value=["/csv_odom", "/remapped_odom"])])
    executor.add_node(player)
    try:
        spin_until(executor, lambda: player.finished.is_set() and len(clouds) == len(expected) and len(odoms) > 0)
        assert player.failed is None and len(expected) == 3
        for raw, original in zip(clouds, expected):  # the ROS 1 bytes, converted to CDR, decode to the same cloud
            cloud = deserialize_message(raw, PointCloud2)
            assert stamp_to_ns(cloud.header.stamp) == stamp_to_ns(original.header.stamp)
            assert (cloud.height, cloud.width, cloud.point_step) == (original.height, original.width, original.point_step)
            assert bytes(cloud.data) == original.data.tobytes() and [f.name for f in cloud.fields] == [f.name for f in original.fields]
        csv_inside = [s for s in poses.stamps_ns if window[0] <= s < window[1]]
        spin_until(executor, lambda: len(odoms) == len(csv_inside))
        for msg in odoms:
            np.testing.assert_allclose(pose_msg_to_matrix(msg), poses.at(stamp_to_ns(msg.header.stamp)), atol=1e-9)
        assert len(remapped) > 0 and all(window[0] <= stamp_to_ns(c.clock) < window[1] for c in clock)
    finally:
        executor.shutdown()
        player.destroy_node()
        tester.destroy_node()


def test_player_refuses_an_unreadable_bag_with_the_reason(ros, tmp_path):
    from rclpy.parameter import Parameter

    from depth_completion_ros.nodes.bag_player import BagPlayer

    corrupt = tmp_path / "corrupt.bag"
    corrupt.write_bytes(b"#ROSBAG V2.0\n" + bytes(range(256)) * 4)
    with pytest.raises(ValueError, match="cannot read bag .*corrupt.bag"):
        BagPlayer(context=ros, parameter_overrides=[Parameter("bag", value=str(corrupt))])
    with pytest.raises(ValueError, match="pacing"):
        BagPlayer(context=ros, parameter_overrides=[Parameter("bag", value=str(corrupt)), Parameter("pacing", value="fast")])


def test_player_refuses_poses_csv_on_a_topic_the_bag_carries_unless_told_which_wins(ros, simulated_bags):
    from rclpy.parameter import Parameter

    from depth_completion_ros.nodes.bag_player import BagPlayer

    bag = simulated_bags["ros1"]  # it carries /ground_truth/odom, and its registered_poses.csv holds the same poses
    both = [Parameter("bag", value=str(bag.bag)), Parameter("odometry_topic", value="/ground_truth/odom"),
            Parameter("poses_csv", value=str(bag.ground_truth / "registered_poses.csv")), Parameter("exit_on_end", value=False),
            Parameter("wait_for_graph", value=0.0)]
    with pytest.raises(ValueError, match="would publish on /ground_truth/odom, which the bag carries too"):
        BagPlayer(context=ros, parameter_overrides=both)
    with pytest.raises(ValueError, match="odometry_source must be"):
        BagPlayer(context=ros, parameter_overrides=[*both, Parameter("odometry_source", value="both")])
    csv = BagPlayer(context=ros, parameter_overrides=[*both, Parameter("odometry_source", value="csv")])
    bag_wins = BagPlayer(context=ros, parameter_overrides=[*both, Parameter("odometry_source", value="bag")])
    try:
        assert csv.poses is not None and "/ground_truth/odom" not in csv.publishers_
        assert bag_wins.poses is None and "/ground_truth/odom" in bag_wins.publishers_
    finally:
        for player in (csv, bag_wins):
            player.finished.wait(30)
            player.destroy_node()


def test_lockstep_stops_with_the_cause_when_scans_in_a_row_cannot_be_integrated(ros, spin_until, simulated_bags):
    """The graph listens for poses where none come: the mapper says why each scan was not integrated,
    and the player stops after lockstep_max_failures of them, seconds in, instead of a timeout per scan."""
    import time

    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter

    from depth_completion_ros.nodes.bag_player import BagPlayer
    from depth_completion_ros.nodes.occupancy_mapper import OccupancyMapper

    bag = simulated_bags["ros1"]
    rig = [Parameter("input", value="raw16"), Parameter("odometry_topic", value="/no_odometry_here")]
    nodes = [OccupancyMapper(context=ros, parameter_overrides=[*rig, Parameter("camera_timeout", value=0.3)])]
    executor = SingleThreadedExecutor(context=ros)
    for node in nodes:
        executor.add_node(node)
    player = BagPlayer(context=ros, parameter_overrides=[
        Parameter("bag", value=str(bag.bag)), Parameter("pacing", value="lockstep"), *rig[1:],
        Parameter("lockstep_max_failures", value=2), Parameter("lockstep_timeout", value=60.0)])
    executor.add_node(player)
    t0 = time.monotonic()
    try:
        spin_until(executor, player.finished.is_set, timeout_s=40)
        assert time.monotonic() - t0 < 30
        assert player.failed.startswith("lockstep stopped: 2 scans in a row were not integrated; the last: no_pose: "
                                        "no odometry on /no_odometry_here"), player.failed
        assert nodes[0].diagnostics.counts["malformed_no_pose"] >= 2 and nodes[0].diagnostics.counts["scans_fused"] == 0
        assert player.diagnostics.counts["lockstep_timeouts"] == 0
    finally:
        executor.shutdown()
        for node in (*nodes, player):
            node.destroy_node()


def launch_args(config, bag, *params, pacing="lockstep", single_process=True):
    from argparse import Namespace

    return Namespace(config=config, bag=bag, pacing=pacing, rate=None, single_process=single_process,
                     exit_on_bag_end=True, save_map=None, param=list(params))


def brute_force_clear(occupancy, waypoints, radius):
    """Every map voxel within `radius` of the path (sampled every 2 cm) is known free."""
    offsets = np.stack(np.meshgrid(*[np.arange(-radius, radius + 1e-9, 0.03)] * 3, indexing="ij"), -1).reshape(-1, 3)
    offsets = offsets[np.linalg.norm(offsets, axis=1) <= radius]
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        for t in np.linspace(0, 1, max(2, int(np.linalg.norm(b - a) / 0.02) + 1)):
            if np.any(occupancy.classify(a + t * (b - a) + offsets) != -1):
                return False
    return True


def test_the_whole_graph_in_lockstep_builds_the_offline_map_and_plans_in_it(ros, spin_until, simulated_bags, tmp_path,
                                                                          torch_one_thread):
    import importlib
    from pathlib import Path

    from nav_msgs.msg import Path as PathMsg
    from nav_msgs.srv import GetPlan
    from rclpy.executors import MultiThreadedExecutor
    from sensor_msgs.msg import PointCloud2
    from visualization_msgs.msg import MarkerArray

    from depth_completion_ros.evaluation.mapping_run import build_map
    from depth_completion_ros.mapping import OccupancyMap
    from depth_completion_ros.msgs import RclpyTypes, matrix_to_pose_stamped, stamp_to_ns
    from depth_completion_ros.nodes.common import LATCHED_QOS
    from depth_completion_ros.graph.launch import CLASSES, plan_graph

    bag = simulated_bags["mcap"]  # maths3cam: three cameras
    config = Path(__file__).resolve().parents[1] / "config" / "sim_campus.yaml"
    names, ros_args, paced = plan_graph(launch_args(config, bag.root, "publish_period:=0.5", "device:=cpu", "time_budget:=10.0"))
    assert names == ["bag_player", "lidar_camera_sync", "depth_completion", "occupancy_mapper", "rrt_star_planner"] and paced
    executor = MultiThreadedExecutor(context=ros)
    tester = rclpy.create_node("graph_tester", context=ros)
    outs = {name: [] for name in ("occupied_cells", "occupied_cells_vis_array", "map_voxels", "planned_path")}
    for name, kind in (("occupied_cells", PointCloud2), ("occupied_cells_vis_array", MarkerArray),
                       ("map_voxels", PointCloud2), ("planned_path", PathMsg)):
        tester.create_subscription(kind, name, outs[name].append, LATCHED_QOS)
    nodes = {}
    try:
        for name in names:
            module = importlib.import_module(f"depth_completion_ros.nodes.{name}")
            nodes[name] = getattr(module, CLASSES[name])(context=ros, cli_args=ros_args)
            executor.add_node(nodes[name])
        executor.add_node(tester)
        player, mapper, planner = nodes["bag_player"], nodes["occupancy_mapper"], nodes["rrt_star_planner"]
        spin_until(executor, player.finished.is_set, timeout_s=240)
        assert player.failed is None and player.diagnostics.counts["lockstep_timeouts"] == 0
        assert mapper.diagnostics.counts["scans_fused"] == 3 and mapper.diagnostics.counts["views_fused"] == 9
        assert nodes["depth_completion"].diagnostics.counts["dropped"] == 0

        offline = build_map(bag.root, tmp_path / "offline", "completed", cameras="all")
        assert offline["scans"] == 3 and offline["camera_frames"] == 9
        reference = OccupancyMap.load(tmp_path / "offline" / "map.npz")
        with mapper.map_lock:
            np.testing.assert_array_equal(mapper.pipeline.map.occupied_voxels(), reference.occupied_voxels())
            assert mapper.pipeline.map.free_volume() == pytest.approx(reference.free_volume(), rel=1e-12)

        # The planner holds the checker of the map the mapper published last (its stamp, not the last one the
        # tester happens to have received: a newer map may still be on its way).
        published = mapper.diagnostics.counts
        spin_until(executor, lambda: all(outs[n] for n in ("occupied_cells", "occupied_cells_vis_array", "map_voxels"))
                   and published.get("map_voxels_version") == mapper.version
                   and planner.map_stamp_ns == published.get("map_voxels_stamp_ns")
                   and stamp_to_ns(outs["map_voxels"][-1].header.stamp) == planner.map_stamp_ns, timeout_s=120)
        # Plan between two places of the largest connected safe region of the final map, as far apart as
        # a few hundred samples of it give.
        from scipy import ndimage

        space = planner.space
        regions, _ = ndimage.label(space.dense("safe"), structure=np.ones((3, 3, 3)))
        largest = np.argmax(np.bincount(regions.ravel())[1:]) + 1
        safe = np.argwhere(regions == largest)
        rng = np.random.default_rng(0)
        centres = (space.origin_cell + safe[rng.choice(len(safe), 300, replace=False)] + 0.5) * space.resolution
        start = centres[0]
        distance = np.linalg.norm(centres - start, axis=1)
        goal = centres[np.argmax(np.where(distance <= 2.0, distance, 0))]  # far, but not a maze for a 10 s budget
        assert np.linalg.norm(goal - start) > 1.0
        types, pose = RclpyTypes(), np.eye(4)
        request = GetPlan.Request()
        pose[:3, 3] = start
        request.start = matrix_to_pose_stamped(pose, "map", 0, types)
        pose[:3, 3] = goal
        request.goal = matrix_to_pose_stamped(pose, "map", 0, types)
        client = tester.create_client(GetPlan, "plan_path")
        spin_until(executor, client.service_is_ready)
        future = client.call_async(request)
        spin_until(executor, future.done, timeout_s=60)
        waypoints = np.array([[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in future.result().plan.poses])
        assert len(waypoints) >= 2, "no path between two safe cells of the graph's map"
        np.testing.assert_allclose(waypoints[[0, -1]], [start, goal], atol=1e-6)
        assert brute_force_clear(reference, waypoints, planner.p["robot_radius"])
        spin_until(executor, lambda: len(outs["planned_path"]) == 1)
    finally:
        executor.shutdown()
        for node in nodes.values():
            node.destroy_node()
        tester.destroy_node()


def run_launch(bag, tmp_path, *extra, timeout=240):
    import os
    import random

    env = dict(os.environ, ROS_DOMAIN_ID=str(random.randint(102, 200)), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    command = [sys.executable, "-m", "depth_completion_ros.cli", "launch", "config/sim_campus.yaml", "--bag", str(bag),
               "--pacing", "lockstep", "--exit-on-bag-end", "-p", "input:=raw16", *extra]
    from pathlib import Path

    return subprocess.run(command, cwd=Path(__file__).resolve().parents[1], env=env, capture_output=True, text=True,
                          timeout=timeout)


def test_dcr_launch_runs_each_node_in_its_own_process_and_saves_the_offline_map(simulated_bags, tmp_path):
    from depth_completion_ros.evaluation.mapping_run import build_map
    from depth_completion_ros.mapping import OccupancyMap

    bag = simulated_bags["ros1"]  # the one-camera ncd rig as a ROS 1 bag
    done = run_launch(bag.root, tmp_path, "--save-map", str(tmp_path / "graph"))
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    lines = done.stdout.splitlines()
    assert all(any(line.startswith(f"[{name:<17}] ") for line in lines)
               for name in ("bag_player", "occupancy_mapper", "rrt_star_planner"))
    assert any(line.startswith("[bag_player       ] ") and "bag played" in line for line in lines)
    # raw16 needs no completion node, and so no sync node either: the mapper takes the lidar itself
    assert "depth_completion" not in lines[0] and "lidar_camera_sync" not in lines[0]
    build_map(bag.root, tmp_path / "offline", "raw16")
    np.testing.assert_array_equal(OccupancyMap.load(tmp_path / "graph" / "map.npz").occupied_voxels(),
                                  OccupancyMap.load(tmp_path / "offline" / "map.npz").occupied_voxels())


def test_dcr_launch_fails_when_a_node_dies(simulated_bags, tmp_path):
    done = run_launch(simulated_bags["ros1"].root, tmp_path, "-p", "publish_period:=-1.0", timeout=120)
    assert done.returncode == 1
    assert "publish_period must be positive" in done.stdout and "node(s) died: occupancy_mapper" in done.stderr


def test_dcr_launch_started_with_sigint_ignored_still_stops_every_node_on_sigint_and_sigterm(simulated_bags, tmp_path):
    """A launcher started in the background inherits SIGINT ignored; it must still take every node down.
    Each node process also starts at its nice level (here the planner's, set in the config)."""
    import contextlib
    import os
    import random
    import signal
    import time
    from pathlib import Path

    import yaml

    root = Path(__file__).resolve().parents[1]
    config = yaml.safe_load((root / "config" / "sim_campus.yaml").read_text())
    config["rrt_star_planner"]["ros__parameters"]["niceness"] = 7
    (tmp_path / "niced.yaml").write_text(yaml.safe_dump(config))
    for sent in (signal.SIGINT, signal.SIGTERM):
        env = dict(os.environ, ROS_DOMAIN_ID=str(random.randint(102, 200)), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
        command = [sys.executable, "-m", "depth_completion_ros.cli", "launch", str(tmp_path / "niced.yaml"), "--bag",
                   str(simulated_bags["ros1"].root), "-p", "input:=raw16", "-p", "loop:=true"]
        proc = subprocess.Popen(command, cwd=Path(__file__).resolve().parents[1], env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
        node_names = {}  # pid -> node module, once the forked child has exec'd it (before that, cmdline is the launcher's)
        try:
            deadline = time.monotonic() + 60
            while len(node_names) < 3 and time.monotonic() < deadline:
                time.sleep(0.5)
                children = [int(c) for t in Path(f"/proc/{proc.pid}/task").iterdir() for c in (t / "children").read_text().split()]
                node_names = {pid: module.rsplit(".", 1)[1] for pid in children
                              for module in Path(f"/proc/{pid}/cmdline").read_text().split("\0")
                              if module.startswith("depth_completion_ros.nodes.")}
            nodes = list(node_names)
            assert len(nodes) == 3, node_names  # player, mapper, planner (raw16: no completion, no sync)
            niceness = {name: os.getpriority(os.PRIO_PROCESS, pid) - os.getpriority(os.PRIO_PROCESS, 0)
                        for pid, name in node_names.items()}
            assert niceness == {"bag_player": 0, "occupancy_mapper": 0, "rrt_star_planner": 7}
            for pid, name in node_names.items():  # with autogroup scheduling, each node's session carries its nice level too
                autogroup = Path(f"/proc/{pid}/autogroup")
                if autogroup.exists():
                    assert autogroup.read_text().split()[-1] == str(niceness[name]), autogroup.read_text()
            time.sleep(3.0)
            proc.send_signal(sent)
            proc.wait(timeout=60)
            assert all(not Path(f"/proc/{pid}").exists() or "Z" in Path(f"/proc/{pid}/stat").read_text().split()[2]
                       for pid in nodes), f"nodes left running after {sent.name}: {nodes}"
        finally:  # a failed check must not leave the graph running (it would load every later test)
            if proc.poll() is None:
                proc.terminate()
                proc.wait(timeout=60)
            for pid in node_names:
                with contextlib.suppress(OSError):  # only if that pid is still one of this graph's nodes
                    if "depth_completion_ros.nodes." in Path(f"/proc/{pid}/cmdline").read_text():
                        os.kill(pid, signal.SIGKILL)


def test_dcr_demo_runs_the_graph_plans_through_the_service_records_and_reuses(simulated_bags, tmp_path):
    """`dcr demo` on a short three-camera bag: every input through the graph, the report's keys, the
    pictures, an MCAP that rosbags and the mcap library both read, and a second run that reuses."""
    import json

    from mcap.reader import make_reader

    from depth_completion_ros.bagio.reader import open_bag
    from depth_completion_ros.cli import main as dcr
    from depth_completion_ros.mapping import OccupancyMap

    sim = simulated_bags["mcap"]
    out = tmp_path / "demo"
    args = ["demo", "--bag", str(sim.root), "--out", str(out), "--inputs", "raw16,completed", "--query", "courtyard",
            "--time-budget", "1"]
    assert dcr(args) == 0
    report = json.loads((out / "report.json").read_text())
    assert set(report) == {"raw16", "completed"}
    for kind, row in report.items():
        assert {"accuracy_m", "completeness_m3", "correct_free_m3", "incorrect_free_pct", "plan_found",
                "plan_length_m"} <= set(row)
        assert isinstance(row["plan_found"], bool) and (row["plan_length_m"] is None) == (not row["plan_found"])
        assert row["correct_free_m3"] > 0 and (out / f"topdown_{kind}.png").stat().st_size > 10_000
        run = json.loads((out / kind / "run.json").read_text())
        assert run["frames_integrated"] == 3 and run["lockstep_timeouts"] == 0 and run["graph_frames_per_s"] > 0, run
        assert run["diagnostics"]["occupancy_mapper"]["scans_fused"] == 3
    assert (out / "fig5_frames.png").stat().st_size > 10_000 and "correct free" in (out / "report.md").read_text()
    assert OccupancyMap.load(out / "completed_map.npz").free_volume() > OccupancyMap.load(out / "raw16" / "map.npz").free_volume()
    with open_bag(out / "graph_completed") as reader:
        topics = {c.topic for c in reader.connections}
    assert {"/integrated", "/occupied_cells", "/camera/infra1/depth", "/camera/infra1/depth_uncertainty"} <= topics
    mcap_file = next((out / "graph_completed").glob("*.mcap"))
    with open(mcap_file, "rb") as f:
        summary = make_reader(f).get_summary()
    assert {c.topic for c in summary.channels.values()} == topics
    recorded = json.loads((out / "completed" / "run.json").read_text())["recorded"]
    assert summary.statistics.message_count == sum(recorded.values()) and recorded["/occupied_cells"] == 1
    log_mtime = (out / "completed" / "graph.log").stat().st_mtime
    assert dcr(args) == 0  # reuses both graph runs and their scores
    assert (out / "completed" / "graph.log").stat().st_mtime == log_mtime


def test_launch_niceness_defaults_to_the_launcher_table_and_refuses_bad_values(tmp_path):
    import pytest

    from depth_completion_ros.graph.launch import NICENESS, node_niceness

    config = tmp_path / "rig.yaml"
    config.write_text("occupancy_mapper:\n  ros__parameters:\n    niceness: 3\n")
    assert node_niceness(config, "occupancy_mapper") == 3
    assert node_niceness(config, "depth_completion") == NICENESS["depth_completion"] == 10
    assert node_niceness(config, "bag_player") == 0
    assert node_niceness(config, "lidar_camera_sync") == node_niceness(config, "rrt_star_planner") == 10
    for bad in ("-1", "20", "2.5", "high"):
        config.write_text(f"occupancy_mapper:\n  ros__parameters:\n    niceness: {bad}\n")
        with pytest.raises(ValueError, match="occupancy_mapper.niceness must be an integer in"):
            node_niceness(config, "occupancy_mapper")


def test_graph_parameters_put_the_command_lines_over_the_configs_as_yaml(tmp_path):
    """What the nodes get, and so what bench-graph's offline peer completes with (`-p model:=fast`
    must not time `fast` in the graph against `default` offline)."""
    import pytest

    from depth_completion_ros.graph.launch import graph_parameters

    config = tmp_path / "rig.yaml"
    config.write_text("depth_completion:\n  ros__parameters:\n    model: default\n"
                      "occupancy_mapper:\n  ros__parameters:\n    rejection_ratio: 2.0\n")
    params, overrides = graph_parameters(config, ["model:=fast", "workers:=2", "fuse_untrusted:=true"])
    assert params == {"model": "fast", "rejection_ratio": 2.0, "workers": 2, "fuse_untrusted": True}
    assert overrides == {"model": "fast", "workers": 2, "fuse_untrusted": True}
    with pytest.raises(ValueError, match="must read NAME:=VALUE"):
        graph_parameters(config, ["model=fast"])
    with pytest.raises(FileNotFoundError, match="no parameter file"):
        graph_parameters(tmp_path / "missing.yaml", [])


def test_realtime_memory_is_the_median_of_the_first_and_last_minute_and_plotted(tmp_path):
    from depth_completion_ros.graph.benchmark import plot_memory, steady_memory

    # One sample in each minute lands inside a publication (+300 MB); the medians ignore it, the peak does not.
    samples = [(float(t), {"mapper": (400.0 if t < 90 else 420.0) + (300.0 if t in (10, 170) else 0.0),
                           "planner": 300.0}) for t in range(0, 185, 5)]
    start, end, peak = steady_memory(samples)
    assert start == {"mapper": 400.0, "planner": 300.0}
    assert end == {"mapper": 420.0, "planner": 300.0}
    assert peak == {"mapper": 720.0, "planner": 300.0}
    png = plot_memory(samples, 30.0, tmp_path / "memory.png")
    assert png.stat().st_size > 10_000


def test_late_scans_are_told_by_interval_with_the_hosts_steal_share():
    """Hand-computed: the mapper's late count goes 0, 0, 3, 4, 9 over five 5 s samples, while the
    host's steal ticks go 0, 0, 50, 50, 60 of 1000 a sample; the intervals with late scans come worst first."""
    from depth_completion_ros.graph.benchmark import host_cpu_ticks, late_scan_intervals

    late, steal = (0, 0, 3, 4, 9), (0, 0, 50, 50, 60)
    samples = [(100.0 + 5 * i, {}, {"occupancy_mapper": {"scans_fused_late": n}}, (s, 1000 * i)) for i, (n, s) in
               enumerate(zip(late, steal))]
    assert late_scan_intervals(samples, launched=100.0) == [[20, 5, 0.01], [10, 3, 0.05], [15, 1, 0.0]]
    assert late_scan_intervals(samples, launched=100.0, most=1) == [[20, 5, 0.01]]
    stolen, total = host_cpu_ticks()
    assert 0 <= stolen <= total and total > 0


def test_a_scans_latency_runs_from_the_player_sending_it_to_its_integrated_ack():
    """Hand-timed, by the writers' source timestamps: the player's scans go out 10 ms apart; the third
    is acked 0.25 s after it went out. A looping bag starts its stamps again: an ack from the pass
    before is still matched to that pass, and an ack heard before its own scan (two topics, no order
    between them) is matched to that scan."""
    from builtin_interfaces.msg import Time
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header

    from depth_completion_ros.graph import session
    from depth_completion_ros.graph.benchmark import scan_latencies

    def stamp(bag_s):
        return Time(sec=int(bag_s), nanosec=round(bag_s % 1 * 1e9))

    listener = session.GraphListener("dcr_test_latency")
    try:
        sent = [100.0]

        def tick(bag_s):  # the player sends a scan stamped bag_s
            cloud = PointCloud2(header=Header(stamp=stamp(bag_s), frame_id="os1_lidar"))
            listener._on_scan(serialize_message(cloud), {"source_timestamp": round(sent[0] * 1e9)})
            sent[0] += 0.01

        def ack(bag_s, at):
            listener._on_integrated(Header(stamp=stamp(bag_s)), {"source_timestamp": round(at * 1e9)})

        assert listener.first_scan_at is None
        before = time.monotonic()
        for k in range(10):
            tick(5.0 + 0.01 * k)  # bag time 5.00 .. 5.09 sent at 100.00 .. 100.09
            if k == 0:
                first = listener.first_scan_at
                assert before <= first <= time.monotonic()  # bench-graph's replay is timed from here
        ack(5.02, 100.27)
        sent[0] = 100.27
        for k in range(3):
            tick(5.0 + 0.01 * k)  # the loop starts again: 5.00 .. 5.02 sent at 100.27 .. 100.29
        ack(5.08, 100.50)  # a scan of the first pass, acked late
        ack(5.01, 100.31)
        ack(5.03, 100.36)  # heard before its scan, which went out at 100.30
        tick(5.03)
        latencies = [round(s, 6) for _, s in listener.scan_latency_s]
        assert latencies == [0.25, round(100.50 - 100.08, 6), round(100.31 - 100.28, 6), round(100.36 - 100.30, 6)]
        assert [heard for heard, _ in listener.scan_latency_s] == listener.integrated_at
        assert listener.first_scan_at == first  # the loop's second pass does not move it
    finally:
        listener.close()
    assert scan_latencies([0.1, 0.15, 0.3, 0.05, 0.2], 0.2) == {
        "scans_integrated_within_period_of_playback_share": 0.8, "scan_latency_ms_p50": 150, "scan_latency_ms_p99": 296}


def test_bench_graph_sizes_its_peer_by_the_bags_camera_and_weighs_views_against_half_its_rate(simulated_bags):
    """The camera size from the bag against the rig that made it; bench-net's row for the graph's
    model (none for a network bench-net does not time); the ratio hand-computed: 9 views a second
    against half the mean of 20 and 16 Hz is 1."""
    from depth_completion_ros.graph.benchmark import camera_size, views_against_whole_step, whole_step_peer
    from depth_completion_ros.sim.rigs import get_rig

    bag = simulated_bags["mcap"]
    camera = get_rig(bag.rig).cameras[0].camera
    assert camera_size(bag.root) == (camera.width, camera.height)
    assert whole_step_peer("kitti", bag.root) is None
    assert whole_step_peer("default", bag.root) is not None
    before = {"cpu_hz": 20.0, "cpu_backend": "openvino", "cpu_precision": "float32"}
    after = {"cpu_hz": 16.0, "cpu_backend": "onnxruntime", "cpu_precision": "float32"}
    assert views_against_whole_step(9.0, before, after) == {
        "whole_step_runtime": "onnxruntime/float32", "whole_step_hz_before_after": [20.0, 16.0],
        "views_fused_per_s": 9.0, "views_fused_over_half_whole_step": 1.0}
