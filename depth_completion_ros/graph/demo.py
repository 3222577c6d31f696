"""`dcr demo`: the product as a robot runs it, on the built-in default.

It simulates a three-camera campus bag (maths3cam, a fixed seed, long enough to walk the narrow
garden passage) and runs the ROS graph on it (every node its own process, real DDS, `dcr launch`
against bag replay in lockstep pacing, the bundled model) three times: raw 16-beam lidar, raw
64-beam lidar, and 16 beams + depth completed from three cameras. On each final map it asks the
planner for the `passage` query through `plan_path`, as robot software would, and saves the map
through `~/save_map`. Then it scores the maps against the simulator's ground truth and writes
`report.md`, `report.json`, top-down plots with the paths, Fig. 5 of the paper from the recorded
topics, the completed map's mesh and file, and the MCAP recording of the graph's output topics.
A second run reuses the bag and every finished graph run.
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

import numpy as np

INPUTS = ("raw16", "raw64", "completed")
LABELS = {"raw16": "raw 16 beams", "raw64": "raw 64 beams", "completed": "16 beams + completed depth, 3 cameras"}
MAP_KEYS = ("accuracy_m", "completeness_m3", "correct_free_m3", "incorrect_free_pct", "free_m3", "gt_free_m3",
            "gt_occupied_m3", "map_memory_mb")
Z_BAND_M = (-0.25, 0.15)  # the robot's centre from below the lower to above the higher of start and goal


def register(sub):
    p = sub.add_parser("demo", help="simulate the campus, run the ROS graph on it for raw 16, raw 64 and completed "
                                    "depth, plan through the passage, score and report (out/demo)")
    p.add_argument("--out", type=Path, default=Path("out/demo"))
    p.add_argument("--bag", type=Path, default=Path("bags/demo_maths3cam"), help="simulated here unless it exists")
    p.add_argument("--seed", type=int, default=301, help="the campus world (a seed no model was trained or tuned on)")
    p.add_argument("--duration", type=float, default=40.0, help="seconds of bag: 40 s walks the passage")
    p.add_argument("--config", type=Path, default=Path("config/sim_campus.yaml"))
    p.add_argument("--inputs", default=",".join(INPUTS), help="comma-separated subset of " + ",".join(INPUTS))
    p.add_argument("--query", default="passage", help="the planning query of the bag's ground truth")
    p.add_argument("--robot-radius", type=float, default=0.3)
    p.add_argument("--time-budget", type=float, default=5.0, help="seconds of RRT* for the query")
    p.add_argument("--fresh", action="store_true", help="run the graph again even where a run is saved")
    p.set_defaults(func=run)


def run(args) -> int:
    from ..sim.planning_queries import read_query

    inputs = [i for i in args.inputs.split(",") if i]
    if not inputs or any(i not in INPUTS for i in inputs):
        raise ValueError(f"--inputs must be a comma-separated subset of {','.join(INPUTS)}, got {args.inputs!r}")
    if not args.config.is_file():
        raise FileNotFoundError(f"no parameter file at {args.config}")
    t0 = time.monotonic()
    gt_dir = ensure_bag(args)
    query = read_query(gt_dir, args.query)
    args.out.mkdir(parents=True, exist_ok=True)
    runs = {}
    for kind in inputs:
        runs[kind] = graph_run(args, kind, query)
    report = score_and_plot(args, gt_dir, query, runs)
    if "completed" in runs:
        for name in ("mesh.ply", "map.npz"):
            shutil.copy2(args.out / "completed" / name, args.out / f"completed_{name}")
        frames_figure(args, gt_dir)
    write_report(args, report, time.monotonic() - t0)
    print(f"demo: {args.out / 'report.md'} ({time.monotonic() - t0:.0f} s)", flush=True)
    return 0


def ensure_bag(args) -> Path:
    from ..bagio.contact_sheet import write_contact_sheet
    from ..sensors.calibration import load_calibration
    from ..sim.rigs import get_rig
    from ..sim.simulate import simulate

    gt_dir = args.bag / "ground_truth"
    if (args.bag / "metadata.yaml").is_file() and (gt_dir / "planning_queries.yaml").is_file():
        print(f"demo: reusing {args.bag}", flush=True)
        return gt_dir
    if args.bag.exists():  # an interrupted simulation
        shutil.rmtree(args.bag)
    print(f"demo: simulating {args.duration:.0f} s of the maths3cam campus, seed {args.seed}, cameras at 5 Hz", flush=True)
    bag = simulate(args.bag, get_rig("maths3cam"), args.seed, args.duration, "mcap", camera_rate=5.0)
    write_contact_sheet(bag, load_calibration(gt_dir), args.out / "contact_sheet.png")
    return gt_dir


def z_band(query: dict) -> tuple[float, float]:
    heights = (query["start"][2], query["goal"][2])
    return min(heights) + Z_BAND_M[0], max(heights) + Z_BAND_M[1]


def graph_run(args, kind: str, query: dict) -> dict:
    """The graph on the bag for one input, with the query planned through the service; saved in
    OUT/KIND/run.json and reused unless --fresh."""
    from tqdm import tqdm

    from ..bagio.reader import open_bag
    from .session import GraphSession
    from .launch import shared_parameters

    run_dir = args.out / kind
    saved = run_dir / "run.json"
    if saved.is_file() and (run_dir / "map.npz").is_file() and not args.fresh:
        print(f"demo: reusing the {kind} graph run in {run_dir}", flush=True)
        return json.loads(saved.read_text())
    if run_dir.exists():
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    record = args.out / "graph_completed" if kind == "completed" else None
    if record is not None and record.exists():
        shutil.rmtree(record)
    shared = shared_parameters(args.config)
    with open_bag(args.bag) as reader:
        lidar = sum(c.msgcount for c in reader.connections if c.topic == shared["lidar_topic"])
    scans = -(-lidar // int(shared.get("every_nth_scan", 1)))
    start, goal = np.asarray(query["start"]), np.asarray(query["goal"])
    z_min, z_max = z_band(query)
    params = (f"robot_radius:={args.robot_radius}", f"time_budget:={args.time_budget}", "use_z_band:=true",
              f"z_min:={z_min:.3f}", f"z_max:={z_max:.3f}")
    t0 = time.monotonic()
    with tqdm(total=scans, desc=f"graph {kind}", unit="scan") as bar, \
            GraphSession(args.config, args.bag, kind, run_dir, record=record, params=params,
                         log=run_dir / "graph.log") as graph:
        graph.wait_until_mapped(progress=lambda g: bar.update(g.integrated - bar.n))
        bar.update(graph.integrated - bar.n)
        mapped_s = time.monotonic() - t0
        waypoints = graph.plan(start, goal)
        graph.save_map()
        frames = graph.integrated
        timeouts = graph.value("bag_player", "lockstep_timeouts") or 0  # each: a frame lost on its way to the map
        diagnostics = graph.listener.numbers()  # every node's counters as the map was final
    length = float(np.linalg.norm(np.diff(waypoints, axis=0), axis=1).sum()) if len(waypoints) > 1 else None
    said = [line.split("plan_path: ", 1)[1] for line in (run_dir / "graph.log").read_text().splitlines() if "plan_path: " in line]
    result = {"input": kind, "frames_integrated": frames, "lockstep_timeouts": timeouts, "graph_s": round(mapped_s, 1),
              "graph_frames_per_s": round(frames / mapped_s, 3), "plan_found": bool(len(waypoints)),
              "plan_length_m": length, "planner_said": said[-1] if said else "", "waypoints": waypoints.round(4).tolist(),
              "recorded": getattr(graph, "recorded", {}), "diagnostics": diagnostics}
    saved.write_text(json.dumps(result, indent=1))
    print(f"demo: {kind}: {frames} scans in {mapped_s:.0f} s; passage "
          f"{'found, %.2f m' % length if length else 'not found'}", flush=True)
    if timeouts:
        print(f"demo: warning: {kind}: lockstep waited out its timeout {timeouts} time(s), for frames that never "
              f"reached the map; see {run_dir / 'graph.log'}", flush=True)
    return result


def score_and_plot(args, gt_dir: Path, query: dict, runs: dict) -> dict:
    from ..evaluation.map_metrics import evaluate_map, ground_truth_occupancy
    from ..mapping import OccupancyMap
    from ..planning import SafeSpace
    from ..planning.plot import plot_plan
    from ..planning.rrt_star import PlanResult

    maps = {kind: OccupancyMap.load(args.out / kind / "map.npz") for kind in runs}
    gt = None
    report = {}
    start, goal = np.asarray(query["start"]), np.asarray(query["goal"])
    for kind, occ_map in maps.items():
        cached = args.out / kind / "evaluation.json"
        if cached.is_file() and cached.stat().st_mtime >= (args.out / kind / "map.npz").stat().st_mtime:
            metrics = json.loads(cached.read_text())
        else:
            if gt is None:
                print("demo: the dense ground-truth map (once for all maps)", flush=True)
                gt = ground_truth_occupancy(gt_dir, occ_map.config)
            metrics = evaluate_map(occ_map, gt_dir, gt=gt)
            cached.write_text(json.dumps(metrics, indent=1))
        run = runs[kind]
        report[kind] = {**{k: metrics[k] for k in MAP_KEYS}, "plan_found": run["plan_found"],
                        "plan_length_m": run["plan_length_m"], "planner_outcome": run.get("planner_said", "").split(":", 1)[0],
                        "graph_frames_per_s": run["graph_frames_per_s"]}
        space = SafeSpace.from_map(occ_map, args.robot_radius, z_range=z_band(query))
        waypoints = np.asarray(run["waypoints"]).reshape(-1, 3)
        said = run.get("planner_said", "")
        outcome = "found" if run["plan_found"] else said.split(":", 1)[0] or "no_path"
        plot_plan(space, PlanResult(outcome, f"plan_path: {said}", waypoints, start=list(start), goal=list(goal)),
                  args.out / f"topdown_{kind}.png", f"{LABELS[kind]}: the {args.query} query through plan_path")
    return report


def frames_figure(args, gt_dir: Path):
    """Fig. 5 from the recording: the front camera's frames with input, depth, sigma and error."""
    from ..bagio.reader import open_bag, read_messages
    from ..completion.figure import write_frames_figure
    from ..msgs import image_to_array, stamp_to_ns
    from .session import CAMERA_TOPICS

    topics = {topic: topic.rsplit("/", 1)[1] for topic in CAMERA_TOPICS}  # the front camera's, as recorded
    by_stamp: dict[int, dict] = {}
    with open_bag(args.out / "graph_completed") as reader:
        for topic, _, _, msg in read_messages(reader, list(topics)):
            by_stamp.setdefault(stamp_to_ns(msg.header.stamp), {})[topics[topic]] = image_to_array(msg)
    complete = sorted(s for s, f in by_stamp.items() if len(f) == len(topics))
    if not complete:
        print("demo: the recording holds no complete camera frame; no Fig. 5", flush=True)
        return
    stamps = np.load(gt_dir / "depth" / "stamps_ns.npy")
    gt_depth = np.load(gt_dir / "depth" / "front.npy", mmap_mode="r")
    frames = []
    for stamp in [complete[i] for i in np.linspace(0, len(complete) - 1, min(3, len(complete))).round().astype(int)]:
        f = by_stamp[stamp]
        index = int(np.argmin(np.abs(stamps - stamp)))
        frames.append({"image": f["image_sync"], "sparse": f["sparse_depth"], "depth": f["depth"],
                       "sigma": f["depth_uncertainty"], "gt": np.asarray(gt_depth[index]),
                       "label": f"t = {(stamp - complete[0]) * 1e-9:.1f} s"})
    write_frames_figure(args.out / "fig5_frames.png", "completed depth from the graph (front camera, bundled model)", frames)


def write_report(args, report: dict, took_s: float):
    from ..results import write_json

    write_json(args.out / "report.json", report)
    rows = ["| map | accuracy (m) | completeness (m³) | correct free (m³) | incorrect free (%) | passage through plan_path | graph frames/s |",
            "|---|---|---|---|---|---|---|"]
    for kind, r in report.items():
        plan = f"found, {r['plan_length_m']:.2f} m" if r["plan_found"] else f"not found ({r['planner_outcome']})"
        rows.append(f"| {LABELS[kind]} | {r['accuracy_m']:.3f} | {r['completeness_m3']:.1f} | {r['correct_free_m3']:.1f} | "
                    f"{r['incorrect_free_pct']:.2f} | {plan} | {r['graph_frames_per_s']:.2f} |")
    ratio = ""
    if "completed" in report and "raw16" in report:
        ratio = (f"\nCompleted depth holds {report['completed']['correct_free_m3'] / report['raw16']['correct_free_m3']:.2f}x "
                 f"the correct free space of raw 16 beams.\n")
    pictures = "\n".join(f"- `{p.name}`" for p in sorted(args.out.glob("*.png")))
    text = f"""# Demo: the ROS graph on the simulated campus

Bag `{args.bag}` (maths3cam, seed {args.seed}, {args.duration:.0f} s), config `{args.config}`, every node its
own process, lockstep replay, the bundled model. The `{args.query}` query was asked of the planner
through `plan_path` (robot radius {args.robot_radius} m, {args.time_budget:.0f} s of RRT*), once per map.
Maps are scored against the simulator's exact ground truth.

{chr(10).join(rows)}
{ratio}
Pictures:
{pictures}

Files: `completed_map.npz` and `completed_mesh.ply` (the completed map), `graph_completed/` (MCAP of the
graph's output topics during the completed run; open it in Foxglove), `report.json` (every number),
and per input `KIND/graph.log` (the graph's log) and `KIND/run.json`.
This run took {took_s:.0f} s.
"""
    (args.out / "report.md").write_text(text)
