"""`dcr bench-graph`: the node graph against `dcr map` on the same bag, on the same machine.

Lockstep: the offline pipeline's frame rate, then the graph's (`dcr launch`, every node its own
process), their ratio, and the share of the graph's time spent outside the core (conversion,
transport, waiting), from the busy time the nodes report on /diagnostics. Realtime: the graph
replays the bag in a loop at `--rate` for `--minutes`, sampling every node's resident memory, and
reports it from the end of the first pass (when the map holds the whole bag) to the end, with the
drops and the mapper's fused-scan rate over that window; with completed input, the views fused a
second against half of `bench-net`'s whole completion step rate for the graph's network, measured
just before and just after the replay on this machine with nothing else running.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ..pipeline import INPUTS, PipelineConfig
from .session import GraphListener
from .launch import NODES, graph_parameters


def register(sub):
    p = sub.add_parser("bench-graph", help="the node graph's throughput (against dcr map) or memory over a long replay")
    p.add_argument("--bag", type=Path, required=True)
    p.add_argument("--config", type=Path, default=Path("config/sim_campus.yaml"))
    p.add_argument("--input", default="completed", choices=INPUTS)
    p.add_argument("--until", type=float, help="seconds of the bag to use (default: all)")
    p.add_argument("--realtime", action="store_true", help="measure memory and drops in a looping realtime replay")
    p.add_argument("--rate", type=float, default=1.0, help="realtime playback speed")
    p.add_argument("--minutes", type=float, default=3.0,
                   help="how long the realtime replay runs, from the player's first scan")
    p.add_argument("-p", "--param", action="append", default=[], metavar="NAME:=VALUE",
                   help="parameter override for the graph's nodes (as dcr launch -p)")
    p.add_argument("--json", type=Path, help="write the results here")
    p.add_argument("--plot", type=Path, help="realtime: draw every node's resident memory over the run here (PNG)")
    p.set_defaults(func=run)


def child_rss_mb(pid: int) -> dict[str, float]:
    """Resident memory of each node process the launcher `pid` started, by node name."""
    out = {}
    for task in Path(f"/proc/{pid}/task").iterdir():
        for child in (task / "children").read_text().split():
            try:
                cmdline = Path(f"/proc/{child}/cmdline").read_bytes().decode().split("\0")
                name = next(n for n in NODES if any(part.endswith(f"nodes.{n}") for part in cmdline))
                status = Path(f"/proc/{child}/status").read_text()
            except (OSError, StopIteration):
                continue
            out[name] = int(next(line.split()[1] for line in status.splitlines() if line.startswith("VmRSS:"))) / 1024
    return out


def host_cpu_ticks() -> tuple[int, int]:
    """(steal, total) CPU ticks of the host since boot (/proc/stat): on a virtual machine, the time
    its hypervisor gave the cores to someone else, which no process here can see otherwise."""
    fields = [int(v) for v in Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:]]
    return fields[7], sum(fields[:8])


def steal_share(ticks_start: tuple[int, int], ticks_end: tuple[int, int]) -> float:
    """The share of the host's CPU time its hypervisor took between two host_cpu_ticks() readings."""
    return (ticks_end[0] - ticks_start[0]) / max(1, ticks_end[1] - ticks_start[1])


def bag_seconds(bag: Path) -> float:
    from ..bagio.reader import open_bag

    with open_bag(bag) as reader:
        return reader.duration * 1e-9


def camera_size(bag: Path) -> tuple[int, int]:
    """(width, height) of the bag's first camera_info."""
    from ..bagio.reader import open_bag, read_messages

    with open_bag(bag) as reader:
        topics = [c.topic for c in reader.connections if c.msgtype == "sensor_msgs/msg/CameraInfo"]
        for _, _, _, msg in read_messages(reader, topics):
            return int(msg.width), int(msg.height)
    raise ValueError(f"{bag} holds no sensor_msgs/CameraInfo to size the completion step by")


def whole_step_peer(model: str, bag: Path):
    """bench-net's measurement of the graph's network `model` at the bag's camera size, as a call of no
    arguments (its result: that of `dcr bench-net --arch A`), or None where bench-net has no row for
    that model: the peer of the views fused a second."""
    from ..completion.benchmark import BUNDLED, benchmark_networks

    arch = {bundled: arch for arch, bundled in BUNDLED.items()}.get(model)
    if arch is None:
        return None
    width, height = camera_size(bag)
    return lambda: benchmark_networks([arch], width, height)[arch]


def views_against_whole_step(views_per_s: float, before: dict, after: dict) -> dict:
    """The views fused a second against half of bench-net's whole-step rate (its `auto` row, cpu_hz)
    measured before and after the replay (their mean): issue 25's goal is at least 1."""
    half = 0.25 * (before["cpu_hz"] + after["cpu_hz"])
    return {"whole_step_runtime": f"{after['cpu_backend']}/{after['cpu_precision']}",
            "whole_step_hz_before_after": [round(before["cpu_hz"], 2), round(after["cpu_hz"], 2)],
            "views_fused_per_s": round(views_per_s, 2),
            "views_fused_over_half_whole_step": round(views_per_s / half, 3)}


def launch(args, pacing: str, extra: list[str]) -> subprocess.Popen:
    command = [sys.executable, "-m", "depth_completion_ros.cli", "launch", str(args.config), "--bag", str(args.bag),
               "--pacing", pacing, "-p", f"input:={args.input}", *(arg for item in args.param for arg in ("-p", item)), *extra]
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)


def run(args) -> int:
    from ..results import write_json
    from ..nodes.common import use_graph_transport, use_private_domain

    use_graph_transport()
    use_private_domain()
    results = realtime(args) if args.realtime else lockstep(args)
    for key, value in results.items():
        print(f"{key:>36}: {value}")
    if args.json:
        write_json(args.json, results)
    return 0


def lockstep(args) -> dict:
    from ..evaluation.mapping_run import build_map

    # The offline peer completes with the graph's network, runtime and rho where the config or -p set
    # them (build_map's defaults are the nodes' otherwise).
    params, _ = graph_parameters(args.config.resolve(), args.param)
    peer = {arg: params[name] for arg, name in (("model", "model"), ("backend", "backend"),
                                                ("rho", "rejection_ratio"), ("fuse_untrusted", "fuse_untrusted"))
            if name in params}
    with tempfile.TemporaryDirectory() as tmp:
        offline = build_map(args.bag, Path(tmp), args.input, cameras="all", until_s=args.until, **peer)
    offline_fps = offline["scans"] / offline["loop_s"]
    listener = GraphListener("dcr_bench_graph")
    extra = ["--exit-on-bag-end"] + (["-p", f"duration:={args.until + 0.05}"] if args.until else [])
    started = time.monotonic()
    proc = launch(args, "lockstep", extra)
    code = proc.wait()
    time.sleep(1.5)  # the last diagnostics
    listener.close()
    stamps, diagnostics = listener.integrated_at, listener.numbers()
    if code != 0 or len(stamps) < 2:
        raise ValueError(f"the graph failed (exit {code}, {len(stamps)} frames integrated)")
    graph_s = stamps[-1] - stamps[0]
    graph_fps = (len(stamps) - 1) / graph_s
    busy = {name: values.get("busy_s", 0.0) for name, values in diagnostics.items()}
    cpu = {name: values.get("cpu_s", 0.0) for name, values in diagnostics.items()}
    mapper = diagnostics.get("occupancy_mapper", {})
    core_nodes = ("lidar_camera_sync", "depth_completion", "occupancy_mapper")
    core_s = sum(busy.get(n, 0.0) for n in core_nodes)
    core_cpu_s = sum(cpu.get(n, 0.0) for n in core_nodes)
    return {
        "bag": str(args.bag), "input": args.input, "model": offline["model"], "offline_frames": offline["scans"],
        "offline_frames_per_s": round(offline_fps, 3), "graph_frames": len(stamps),
        "graph_frames_per_s": round(graph_fps, 3), "graph_over_offline": round(graph_fps / offline_fps, 3),
        "graph_wall_s (first to last frame)": round(graph_s, 1), "graph_start_to_exit_s": round(time.monotonic() - started, 1),
        "core_busy_s (sync+completion+mapper)": round(core_s, 1),
        "core_nodes_cpu_s": round(core_cpu_s, 1),
        # CPU the three core nodes spent outside their core calls (conversion, transport, executors,
        # map publication); the busy time is wall time inside the calls, so waits for a core count in it.
        "share_outside_core": round(max(0.0, 1.0 - core_s / core_cpu_s), 3) if core_cpu_s else None,
        "busy_s_per_node": {k: round(v, 1) for k, v in busy.items()},
        "cpu_s_per_node": {k: round(v, 1) for k, v in cpu.items()},
        # Lockstep completes and fuses every view, as dcr map does: these say the graph did (as of the
        # mapper's last diagnostics before it stopped, which can miss its last scan or two).
        "offline_camera_frames": offline["camera_frames"],
        "mapper_scans_fused": mapper.get("scans_fused", 0),
        "mapper_views_fused": mapper.get("views_fused", 0),
        "completion_dropped": diagnostics.get("depth_completion", {}).get("dropped", 0),
    }


# How long the launch may take before the player's first scan: the player itself waits up to its
# wait_for_graph (120 s) for the graph's subscribers, then plays anyway.
PLAYER_START_S = 240.0


def realtime(args) -> dict:
    from ..nodes.common import RIG_PARAMETERS

    params, _ = graph_parameters(args.config.resolve(), args.param)
    peer = whole_step_peer(str(params.get("model", "default")), args.bag) \
        if PipelineConfig(args.input).completes else None
    peer_before = peer() if peer else None
    listener_topic = params.get("lidar_topic", RIG_PARAMETERS["lidar_topic"][0])
    listener = GraphListener("dcr_bench_graph", listener_topic)
    launched = time.monotonic()
    proc = launch(args, "realtime", ["-p", f"rate:={args.rate}", "-p", "loop:=true"])
    samples = []
    try:
        # The replay is timed from the player's first scan: a node that starts slowly holds the player
        # back (with an empty numba cache, after an install or a kernel's change, the mapper's warm-up
        # compiles for 39 s on the AMD EPYC's two cores), and timed from the launch such a start-up fell
        # inside the measured window: 4.19 scans fused a second of 5, every rate too low.
        while proc.poll() is None and time.monotonic() < (listener.first_scan_at or math.inf) + args.minutes * 60:
            if listener.first_scan_at is None and time.monotonic() - launched > PLAYER_START_S:
                raise ValueError(f"the player sent no scan on {listener_topic} within {PLAYER_START_S:.0f} s of the launch")
            time.sleep(5.0)
            samples.append((time.monotonic(), child_rss_mb(proc.pid), listener.numbers(), host_cpu_ticks()))
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
        proc.wait(timeout=60)
        listener.close()
    peer_after = peer() if peer else None
    if listener.first_scan_at is None:
        raise ValueError("the graph stopped before the player sent a scan")
    # Memory from the end of the first pass through the bag (the map then holds the whole bag) to the end.
    first_pass_s = bag_seconds(args.bag) / args.rate + 15.0
    steady = [sample for sample in samples if sample[0] - listener.first_scan_at >= first_pass_s]
    if len(steady) < 4:
        raise ValueError(f"the graph stopped before the measurement was done (run longer than {first_pass_s:.0f} s)")
    (t_start, _, d_start, ticks_start), (t_end, _, d_end, ticks_end) = steady[0], steady[-1]
    start, end, peak = steady_memory([(t, rss) for t, rss, _, _ in steady])
    # The second half alone: a leak grows there too, where the first minutes' settling (DDS
    # histories, allocator arenas reaching their high-water marks) does not.
    half_start, half_end, _ = steady_memory([(t, rss) for t, rss, _, _ in steady if t >= (t_start + t_end) / 2])
    if args.plot:
        plot_memory([(t - launched, rss) for t, rss, _, _ in samples], listener.first_scan_at - launched + first_pass_s,
                    args.plot)
    span = t_end - t_start
    in_span = [t for t in listener.integrated_at if t_start <= t <= t_end]
    d = listener.numbers()
    mapper = d.get("occupancy_mapper", {})
    kept_per_s = 5.0 * args.rate  # the kept scans of the 10 Hz lidar, in wall time
    views_by_camera = {k.removeprefix("views_fused_"): (v - d_start.get("occupancy_mapper", {}).get(k, 0)) / span
                       for k, v in d_end.get("occupancy_mapper", {}).items()
                       if k.startswith("views_fused_") and k != "views_fused_alone"}  # in the window
    return {
        "bag": str(args.bag), "input": args.input, "rate": args.rate, "minutes": args.minutes,
        "player_started_s": round(listener.first_scan_at - launched, 1),  # from the launch to the first scan
        "memory_window_s": [round(t_start - launched), round(t_end - launched)],
        # Medians over the window's first and last minute: a single sample can land inside a map
        # publication or a checker rebuild, which holds a few hundred MB for a moment.
        "rss_mb_start": {k: round(v) for k, v in start.items()}, "rss_mb_end": {k: round(v) for k, v in end.items()},
        "rss_mb_peak": {k: round(v) for k, v in peak.items()},
        "rss_growth_pct": {k: round(100.0 * (end[k] / start[k] - 1.0), 1) for k in start if k in end and start[k]},
        "rss_growth_pct_second_half": {k: round(100.0 * (half_end[k] / half_start[k] - 1.0), 1)
                                       for k in half_start if k in half_end and half_start[k]},
        "host_cpu_steal_share": round(steal_share(ticks_start, ticks_end), 4),
        # The 5 s intervals in which scans were fused late: (seconds since launch, late scans, the
        # host's steal share then), the worst first.
        "late_scan_intervals": late_scan_intervals(steady, launched),
        # The map itself grows while later passes fuse views the first pass missed; the rest of the
        # mapper's growth is the process's.
        "mapper_map_mb_start": d_start.get("occupancy_mapper", {}).get("map_mb"),
        "mapper_map_mb_end": d_end.get("occupancy_mapper", {}).get("map_mb"),
        "cores_per_node": {k: round((v.get("cpu_s", 0.0) - d_start.get(k, {}).get("cpu_s", 0.0)) / span, 2)
                           for k, v in d_end.items()},
        # Share of the window the mapper spent fusing: near 1 means it cannot take more.
        "mapper_busy_share": round((d_end.get("occupancy_mapper", {}).get("busy_s", 0.0)
                                    - d_start.get("occupancy_mapper", {}).get("busy_s", 0.0)) / span, 2),
        "fused_scans_per_s": round(len(in_span) / span, 2), "kept_scans_per_s": round(kept_per_s, 2),
        # Of the scans fused in the window, the share fused within a lidar period of their arrival, and the mean wait.
        **scan_waits(d_start.get("occupancy_mapper", {}), d_end.get("occupancy_mapper", {})),
        # And from the player to the map: what the sync node and transport add before the mapper's arrival.
        **scan_latencies([s for t, s in listener.scan_latency_s if t_start <= t <= t_end], 1.0 / kept_per_s),
        "completion_dropped": d.get("depth_completion", {}).get("dropped", 0),
        "completion_completed": d.get("depth_completion", {}).get("completed", 0),
        "sync_pairs_projected": d.get("lidar_camera_sync", {}).get("pairs_out", 0),
        "mapper_scans_dropped": d.get("occupancy_mapper", {}).get("scans_dropped", 0),
        "mapper_scans_without_cameras": d.get("occupancy_mapper", {}).get("scans_without_cameras", 0),
        "mapper_views_fused_alone": mapper.get("views_fused_alone", 0),
        "mapper_views_too_old": mapper.get("views_too_old", 0),
        "mapper_views_fused": mapper.get("views_fused", 0),
        # Views fused per second by camera in the window, and their lag behind the newest scan (sensor time).
        "views_fused_per_s_by_camera": {k: round(v, 2) for k, v in views_by_camera.items()},
        **(views_against_whole_step(sum(views_by_camera.values()), peer_before, peer_after) if peer else {}),
        "view_lag_ms_mean": round(mapper.get("view_lag_ms_total", 0) / mapper["views_fused"]) if mapper.get("views_fused") else None,
        "view_lag_ms_max": mapper.get("view_lag_ms_max"),
        "mapper_scans_fused": d.get("occupancy_mapper", {}).get("scans_fused", 0),
        # How fresh the published map stays: maps sent a second in the window, and what the last one took.
        "maps_published_per_s": round((d_end.get("occupancy_mapper", {}).get("maps_out", 0)
                                       - d_start.get("occupancy_mapper", {}).get("maps_out", 0)) / span, 2),
        "map_publish_ms_last": d_end.get("occupancy_mapper", {}).get("last_map_publish_ms"),
    }


def scan_latencies(latencies_s: list[float], period_s: float) -> dict:
    """Integrated scans' latency from the player's sending them (its /clock) to the mapper's ack: the
    share within one lidar period, the median and the 99th percentile."""
    if not latencies_s:
        return {"scans_integrated_within_period_of_playback_share": None, "scan_latency_ms_p50": None,
                "scan_latency_ms_p99": None}
    x = np.asarray(latencies_s)
    return {"scans_integrated_within_period_of_playback_share": round(float(np.mean(x <= period_s)), 4),
            "scan_latency_ms_p50": round(1e3 * float(np.median(x))), "scan_latency_ms_p99": round(1e3 * float(np.quantile(x, 0.99)))}


def scan_waits(start: dict, end: dict) -> dict:
    """Of the scans the mapper fused between two diagnostics snapshots, the share it fused within a
    lidar period of their arrival, and their mean wait from arrival to the map (its scans_fused,
    scans_fused_late and scan_wait_ms_total counters)."""
    keys = ("scans_fused", "scans_fused_late", "scan_wait_ms_total", "late_scan_queued_ms_total", "late_scan_locked_ms_total",
            "late_scans_beside_publication")
    fused, late, wait, queued, locked, beside = (end.get(k, 0) - start.get(k, 0) for k in keys)
    return {"scans_on_time_share": round(1.0 - late / fused, 4) if fused else None,
            "scan_wait_ms_mean": round(wait / fused) if fused else None,
            # A late scan's wait: in the queue (its pose, the fusions before it), then for the map lock.
            "late_scans": late, "late_scan_queued_ms_mean": round(queued / late) if late else None,
            "late_scan_locked_ms_mean": round(locked / late) if late else None,
            "late_scans_beside_publication": beside}  # while the map was being published


def late_scan_intervals(samples: list, launched: float, most: int = 10) -> list[list]:
    """[seconds since launch, scans fused late, host steal share] of each sample interval with late
    scans (samples: (time, rss, diagnostics, host ticks)), the most late first, at most `most`."""
    rows = []
    for (_, _, d0, k0), (t1, _, d1, k1) in zip(samples, samples[1:]):
        late = d1.get("occupancy_mapper", {}).get("scans_fused_late", 0) - d0.get("occupancy_mapper", {}).get("scans_fused_late", 0)
        if late > 0:
            rows.append([round(t1 - launched), int(late), round(steal_share(k0, k1), 3)])
    return sorted(rows, key=lambda r: -r[1])[:most]


def steady_memory(samples: list[tuple[float, dict[str, float]]], minute_s: float = 60.0):
    """Per node, the median resident MB over the first and over the last `minute_s` of the samples
    ((time, {node: MB}) in time order), and the largest sample."""
    import numpy as np

    t_first, t_last = samples[0][0], samples[-1][0]
    nodes = sorted({k for _, rss in samples for k in rss})

    def median(keep):
        return {k: float(np.median(v)) for k in nodes if (v := [rss[k] for t, rss in samples if keep(t) and k in rss])}

    return (median(lambda t: t <= t_first + minute_s), median(lambda t: t >= t_last - minute_s),
            {k: max(rss.get(k, 0.0) for _, rss in samples) for k in nodes})


def plot_memory(samples: list[tuple[float, dict[str, float]]], window_start_s: float, path: Path):
    """Resident MB of every node against seconds since launch, the measured window shaded."""
    from ..plotting import plt, save_figure

    fig, ax = plt.subplots(figsize=(8, 4))
    for node in sorted({k for _, rss in samples for k in rss}):
        points = [(t, rss[node]) for t, rss in samples if node in rss]
        ax.plot([t for t, _ in points], [m for _, m in points], label=node)
    ax.axvspan(window_start_s, samples[-1][0], color="0.9", zorder=0, label="measured window")
    ax.set_xlabel("seconds since launch")
    ax.set_ylabel("resident memory, MB")
    ax.legend(fontsize=8)
    return save_figure(fig, path, "dcr bench-graph --realtime: resident memory per node")
