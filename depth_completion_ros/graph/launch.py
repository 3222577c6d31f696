"""`dcr launch CONFIG`: start a rig's node graph (no ROS launch package is on PyPI, so this is it).

Each node runs as its own process (default, at its NICENESS) or all in one process on a
MultiThreadedExecutor (`--single-process`), with the config file's sections as parameters and the command line's
overrides after them. Log lines carry the node's name. Ctrl-C, or the end of the bag with
`--exit-on-bag-end`, shuts everything down; the exit status is 1 if a node died.
"""

from __future__ import annotations

import atexit
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import yaml

# Nice level each node process starts at (a node section's `niceness` in the config overrides it),
# except in lockstep pacing. The map comes first, as ROS launch's `prefix="nice -n 10"` would
# arrange: on a machine that cannot complete every frame, completion yields the CPU and drops
# frames (counted), and so do the sync node's projections for it and the planner's checker
# rebuilds, so the mapper still fuses every scan on time. Measured on a 2-core AMD EPYC (realtime
# 1x, three cameras, completed input): with the sync node and the planner at nice 0, 51 % of the
# scans were fused within a lidar period of their arrival; at nice 10, 88-94 %, and more views.
NICENESS = {"depth_completion": 10, "lidar_camera_sync": 10, "rrt_star_planner": 10}
# glibc's allocator keeps the large buffers the mapper and the planner free (map snapshots, leaf
# clouds, checker grids) in per-thread arenas and lets its mmap threshold drift up, so their
# resident memory climbs for minutes (the mapper 527 -> 914 MB in 2 min of 2x replay, its map
# 21 MB) though nothing is held: they map and unmap buffers of 1 MB and more instead, in two arenas
# (444 -> 473 MB). Not the completion node: its network's buffers would then be faulted in afresh
# every frame (a third more time offline). Realtime only, like NICENESS: in lockstep the page faults
# cost throughput (0.80x of `dcr map` without, 0.71-0.73x with). The player too, whose buffers are
# the bag's messages, up to a few MB each: in 10 min of looped 1x replay it crept +16 % without (an
# earlier run: +1.5 %) and +8.3 % with it, for about 0.03 of a core. The environment wins.
MALLOC_SETTINGS = {"MALLOC_MMAP_THRESHOLD_": "1048576", "MALLOC_ARENA_MAX": "2"}
NODE_ENVIRONMENT = {name: MALLOC_SETTINGS for name in ("bag_player", "occupancy_mapper", "rrt_star_planner")}
NODES = ("bag_player", "lidar_camera_sync", "depth_completion", "occupancy_mapper", "rrt_star_planner")
CLASSES = {"bag_player": "BagPlayer", "lidar_camera_sync": "LidarCameraSync", "depth_completion": "DepthCompletion",
           "occupancy_mapper": "OccupancyMapper", "rrt_star_planner": "RrtStarPlanner"}


def register(sub):
    p = sub.add_parser("launch", help="start the ROS 2 node graph of a rig (config/*.yaml) on a bag or live topics")
    p.add_argument("config", type=Path, help="parameter file, e.g. config/sim_campus.yaml")
    p.add_argument("--bag", type=Path, help="replay this bag (else the graph waits for live sensor topics)")
    p.add_argument("--pacing", choices=("realtime", "lockstep"), help="bag replay pacing (default: the config's)")
    p.add_argument("--rate", type=float, help="realtime playback speed (default: the config's, else 1)")
    p.add_argument("--single-process", action="store_true", help="all nodes in one process (MultiThreadedExecutor)")
    p.add_argument("--exit-on-bag-end", action="store_true", help="shut the graph down when the bag has played")
    p.add_argument("--save-map", type=Path, help="at shutdown, save the map (map.npz, mesh.ply) into this folder")
    p.add_argument("-p", "--param", action="append", default=[], metavar="NAME:=VALUE",
                   help="parameter override for every node that has it, e.g. -p input:=raw16 (repeatable)")
    p.set_defaults(func=run)


def shared_parameters(config: Path) -> dict:
    with open(config) as f:
        data = yaml.safe_load(f) or {}
    if not isinstance(data, dict):
        raise ValueError(f"{config}: not a ROS 2 parameter file (no node sections)")
    values = {}
    for section in data.values():
        if isinstance(section, dict):
            values.update(section.get("ros__parameters", {}))
    return values


def graph_parameters(config: Path, items: list[str]) -> tuple[dict, dict]:
    """(every node's parameters from `config` with the `-p NAME:=VALUE` items over them, the items
    alone), each value read as YAML, as ROS reads `-p`."""
    if not config.is_file():
        raise FileNotFoundError(f"no parameter file at {config}")
    params, overrides = shared_parameters(config), {}
    for item in items:
        if ":=" not in item:
            raise ValueError(f"-p {item!r} must read NAME:=VALUE")
        name, value = item.split(":=", 1)
        params[name] = overrides[name] = yaml.safe_load(value)
    return params, overrides


def node_niceness(config: Path, name: str) -> int:
    """The nice level to start node `name` at: its config section's `niceness`, else NICENESS's."""
    with open(config) as f:
        section = (yaml.safe_load(f) or {}).get(name) or {}
    value = (section.get("ros__parameters") or {}).get("niceness", NICENESS.get(name, 0))
    if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value <= 19:
        raise ValueError(f"{config}: {name}.niceness must be an integer in [0, 19], got {value!r}")
    return value


def lower_priority(niceness: int):
    """Nice the calling process, and its session's autogroup: with Linux's autogroup scheduling (on by
    default) each session gets an equal share of the CPU whatever its processes' nice levels, and
    every node runs in a session of its own."""
    os.nice(niceness)
    try:
        Path("/proc/self/autogroup").write_text(str(niceness))
    except OSError:  # no autogroup scheduling here: the process's nice level is what counts
        pass


def plan_graph(args) -> tuple[list[str], list[str], bool]:
    """The nodes to start, the ROS arguments every one of them gets, and whether a bag is replayed
    in lockstep pacing (the command line's pacing or `-p`, else the config's)."""
    config = args.config.resolve()
    params, overrides = graph_parameters(config, args.param)
    from ..pipeline import PipelineConfig

    pipeline = PipelineConfig(input=params.get("input", "completed"))
    # The sync node and the completion node serve only the completing inputs.
    nodes = [n for n in NODES if (n != "bag_player" or args.bag)
             and (n not in ("lidar_camera_sync", "depth_completion") or pipeline.completes)]
    paced = bool(args.bag) and (args.pacing or params.get("pacing")) == "lockstep"
    if args.bag:
        overrides.update(bag=str(args.bag.resolve()), exit_on_end=bool(args.exit_on_bag_end))
        if args.pacing:
            overrides["pacing"] = args.pacing
        if paced:  # every frame waits for its cameras, however slow, and none is dropped
            overrides["camera_timeout"] = params.get("lockstep_timeout", 60.0)
            overrides["pending_per_camera"] = params.get("lockstep_window", 2)
        if args.rate:
            overrides["rate"] = args.rate
        from_bag = calibration_overrides(args.bag.resolve() / "ground_truth" / "calibration.yaml", params)
        params.update(from_bag)
        overrides.update(from_bag)
        cameras = params.get("camera_namespaces", []) if "depth_completion" in nodes else []
        wait = [ns + topic for ns in cameras for topic in ("/image_rect_raw", "/camera_info", "/image_sync")]
        if pipeline.projects_scan:  # the mapper projects each scan with the cameras' camera_info
            wait += [ns + "/camera_info" for ns in params.get("camera_namespaces", [])]
        if wait:  # and the network has loaded
            overrides["wait_for_topics"] = wait
    if args.save_map:
        overrides["map_dir"] = str(args.save_map.resolve())
    return nodes, ["--ros-args", "--params-file", str(config), "--params-file", str(override_file(nodes, overrides))], paced


class _NoAliases(yaml.SafeDumper):
    """rcl's parameter parser refuses YAML anchors and aliases."""

    def ignore_aliases(self, data):
        return True


def override_file(nodes: list[str], values: dict) -> Path:
    """The overrides as a second parameter file with a section per node: a node's own section in the
    config would win over `-p` (which applies to all nodes), but not over a later file's section."""
    fd, path = tempfile.mkstemp(prefix="dcr_launch_", suffix=".yaml")
    atexit.register(os.unlink, path)
    with os.fdopen(fd, "w") as f:
        yaml.dump({name: {"ros__parameters": values} for name in nodes}, f, Dumper=_NoAliases)
    return Path(path)


def calibration_overrides(calibration: Path, params: dict) -> dict:
    """A simulated bag's calibration.yaml gives the extrinsics the config leaves out, and says which
    of the config's cameras the bag has (the ncd rig has only the front one)."""
    if not calibration.is_file() or params.get("calibration_file") or params.get("camera_extrinsics"):
        return {}
    from ..sensors.calibration import load_calibration

    present = {c.image_topic.rsplit("/", 1)[0] for c in load_calibration(calibration).cameras}
    wanted = params.get("camera_namespaces", [])
    kept = [ns for ns in wanted if ns in present]
    overrides = {"calibration_file": str(calibration)}
    if kept != wanted:
        print(f"dcr launch: the bag has cameras {kept} of the config's {wanted}", flush=True)
        overrides["camera_namespaces"] = kept
    return overrides


def run(args) -> int:
    from ..nodes.common import use_graph_transport

    # Ctrl-C, and SIGTERM from a supervisor, stop the graph cleanly; a launcher started in the
    # background inherits SIGINT ignored, so the handler is set, not assumed.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    use_graph_transport()  # for the node processes and this one alike
    nodes, ros_args, paced = plan_graph(args)
    if args.single_process:
        print(f"dcr launch: {', '.join(nodes)} (one process)", flush=True)
        return run_single_process(nodes, ros_args, args)
    # In lockstep every node waits for the slowest one (completion), so none yields to the others.
    niceness = {name: 0 if paced else node_niceness(args.config.resolve(), name) for name in nodes}
    niced = "".join(f"; {name} at nice {n}" for name, n in niceness.items() if n)
    print(f"dcr launch: {', '.join(nodes)} (one process each{niced})", flush=True)
    return run_processes(nodes, ros_args, niceness, paced, args)


def call_save_map(context=None) -> str:
    """Ask the mapper to save its map; returns its answer."""
    import rclpy
    from std_srvs.srv import Trigger

    node = rclpy.create_node("dcr_launch_save_map", context=context)
    try:
        client = node.create_client(Trigger, "/occupancy_mapper/save_map")
        if not client.wait_for_service(timeout_sec=10.0):
            return "the mapper's save_map service did not appear"
        future = client.call_async(Trigger.Request())
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        executor.spin_until_future_complete(future, timeout_sec=120.0)
        return future.result().message if future.done() else "save_map timed out"
    finally:
        node.destroy_node()


def _relay(name: str, stream, width: int):
    for line in iter(stream.readline, ""):
        sys.stdout.write(f"[{name:<{width}}] {line}")
        sys.stdout.flush()


def run_processes(nodes: list[str], ros_args: list[str], niceness: dict[str, int], paced: bool, args) -> int:
    width = max(map(len, NODES))  # the same prefixes whichever nodes an input starts
    procs = {}
    for name in nodes:
        env = {**({} if paced else NODE_ENVIRONMENT.get(name, {})), **os.environ, "PYTHONUNBUFFERED": "1"}
        procs[name] = subprocess.Popen([sys.executable, "-m", f"depth_completion_ros.nodes.{name}", *ros_args],
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                       start_new_session=True, preexec_fn=lambda n=niceness[name]: lower_priority(n))
        threading.Thread(target=_relay, args=(name, procs[name].stdout, width), daemon=True).start()
    died = []
    interrupted = False
    try:
        while True:
            time.sleep(0.2)
            ended = {n: p.poll() for n, p in procs.items() if p.poll() is not None}
            # Only the player ends by itself (with the bag); any other node that stops has died.
            died = [n for n, code in ended.items() if code != 0 or n != "bag_player"]
            if died or ("bag_player" in ended and args.exit_on_bag_end):
                break
    except KeyboardInterrupt:
        interrupted = True
    if args.save_map and not died:
        import rclpy

        rclpy.init(args=[])  # not the launcher's command line, whose -p NAME:=VALUE rcl takes for remaps
        print(f"dcr launch: {call_save_map()}", flush=True)
        rclpy.try_shutdown()
    for p in procs.values():
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
    for name, p in procs.items():
        try:
            code = p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            code = p.wait()
        if code not in (0, -signal.SIGINT) and name not in died:
            died.append(name)
    if died:
        print(f"dcr launch: node(s) died: {', '.join(died)}", file=sys.stderr, flush=True)
        return 1
    return 130 if interrupted else 0


def run_single_process(nodes: list[str], ros_args: list[str], args) -> int:
    import importlib

    import rclpy
    from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor

    rclpy.init(args=[])
    instances = []
    try:
        for name in nodes:
            cls = getattr(importlib.import_module(f"depth_completion_ros.nodes.{name}"), CLASSES[name])
            instances.append(cls(cli_args=ros_args))
        executor = MultiThreadedExecutor()
        for node in instances:
            executor.add_node(node)
        player = next((n for n in instances if n.get_name() == "bag_player"), None)
        try:
            while rclpy.ok() and not (player is not None and args.exit_on_bag_end and player.finished.is_set()):
                executor.spin_once(timeout_sec=0.1)
        except (KeyboardInterrupt, ExternalShutdownException):
            pass
        if args.save_map:
            print(f"dcr launch: {call_save_map_in(executor, instances)}", flush=True)
        return 1 if player is not None and player.failed else 0
    finally:
        for node in instances:
            node.destroy_node()
        rclpy.try_shutdown()


def call_save_map_in(executor, instances) -> str:
    mapper = next((n for n in instances if n.get_name() == "occupancy_mapper"), None)
    if mapper is None:
        return "no mapper to save"
    from std_srvs.srv import Trigger

    return mapper.on_save(Trigger.Request(), Trigger.Response()).message
