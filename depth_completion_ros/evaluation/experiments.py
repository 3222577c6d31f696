"""`dcr experiments`: the paper's tables and figures, regenerated on data no model trained or was tuned on.

Every number comes from a `dcr` command run as its own process, recorded with its exact command
line, its output kept under `--work` and reused by the next run: Table I (depth completion on the
held-out campus test world and on the real KITTI frames 30-39, with sigma calibrated and raw, and
sigma's calibration and rho pass share per depth band), Table II in both protocols (the paper's:
depth images in the cameras' view, sparse 16 and 64 beams and completed depth alone from one and
three cameras; the robot's: 360-degree raw 16, raw 64 and 16 beams + completed depth), the rho
ablation in the paper's protocol, the real KITTI maps (test frames, both protocols, rho sweep, scored
against their 64-beam map), RRT* through the narrow passage over 20 seeds per map, and runtimes. It
writes `experiments.md` (tables, figures, the paper's claims checked, the machine, the commands) and
`experiments.json` (every number).
"""

from __future__ import annotations

import json
import os
import platform
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

from ..machine import usable_cpus

RHOS = (1.0, 1.5, 2.0, 3.0, 4.0, 1000.0)  # 1000: no rejection (rho must stay finite in MapConfig)
# 55 s: the trajectory reaches the passage query's goal 47.5 s in (a 40 s bag ended before it).
HELD_OUT_BAG = ["--rig", "maths3cam", "--seed", "205", "--duration", "55", "--camera-rate", "5"]
CAMPUS_TEST = ["--rig", "ncd", "--seeds", "100", "--samples", "48"]  # the Makefile's test split
KITTI_TEST_FRAMES = "30-39"  # frames 0-19 trained the real uncertainty stage, 20-29 chose it
KITTI_VALIDATION_FRAMES = "20-29"
KITTI_PAPER_RUNS = {"sparse16": ["--input", "sparse16"], "sparse64": ["--input", "sparse64"]}
PAPER_MAPS = {  # Table II as the paper measures it: depth images in the cameras' view
    "sparse16": ["--input", "sparse16", "--cameras", "all"],
    "sparse64": ["--input", "sparse64", "--cameras", "all"],
    "completed_only_mono": ["--input", "completed_only", "--cameras", "front"],
    "completed_only_3cam": ["--input", "completed_only", "--cameras", "all"],
}
ROBOT_MAPS = {  # the robot's protocol: every scan fused as a 360-degree range image
    "raw16": ["--input", "raw16"],
    "raw64": ["--input", "raw64"],
    "completed_3cam": ["--input", "completed", "--cameras", "all"],
}
MAPS = {**PAPER_MAPS, **ROBOT_MAPS}
MAP_LABELS = {"sparse16": "sparse 16 beams, 3 cameras", "sparse64": "sparse 64 beams, 3 cameras",
              "completed_only_mono": "completed only, 1 camera", "completed_only_3cam": "completed only, 3 cameras",
              "raw16": "360° raw 16 beams", "raw64": "360° raw 64 beams",
              "completed_3cam": "360° raw 16 + completed, 3 cameras"}
ABLATED = "completed_only_3cam"  # the rho ablation's map (its rho = 2 map is Table II's)
# The beyond-the-paper aim at a rho of its own, chosen on the validation bag (maths3cam seed 252, 55 s)
# in a later sitting, once this bag's ablation had long been in the report: the smallest rho of RHOS at
# which completed only, 3 cameras held as much correct free space as sparse 64 at no larger incorrect
# share there (rho 3: 1580 vs 1514 m³, 3.31 vs 4.39 %; rho 2: 1433 m³, 0.95x).
RHO_BEYOND = 3.0
RAW_SIGMA = "_raw_sigma"  # Table I rows of a network scored with its uncalibrated sigma
PLAN_RUNS = 20
# The planner node's defaults: the start may move 1 m to known free space (a map in the cameras' view never
# sees the robot's own place), the goal 0.5 m (the tolerance a GetPlan request gives).
PLAN_START_TOLERANCE_M = 1.0
PLAN_GOAL_TOLERANCE_M = 0.5
DEPTH_COLUMNS = (("rmse", "RMSE m", "{:.3f}"), ("mae", "MAE m", "{:.3f}"), ("rel", "REL %", "{:.2f}"),
                 ("imae", "iMAE 1/km", "{:.2f}"), ("delta_1_05", "δ<1.05 %", "{:.1f}"), ("delta_1_10", "δ<1.10 %", "{:.1f}"),
                 ("delta_1_25", "δ<1.25 %", "{:.1f}"), ("l_unc", "L_unc", "{:.3f}"), ("ause", "AUSE", "{:.3f}"),
                 ("within_1sigma", "1σ %", "{:.1f}"), ("within_2sigma", "2σ %", "{:.1f}"), ("within_3sigma", "3σ %", "{:.1f}"))


def register(sub):
    p = sub.add_parser("experiments", help="regenerate the paper's tables and figures on held-out data (reports/)")
    p.add_argument("--out", type=Path, default=Path("reports"), help="experiments.md, experiments.json and figures")
    p.add_argument("--work", type=Path, default=Path("runs/experiments"),
                   help="maps, metrics and logs of every step (a step whose output is here is not run again; what depends "
                        "on the held-out bag lies under a folder named after it)")
    p.add_argument("--bag", type=Path, default=Path("bags/experiments_heldout205_55s"),
                   help="the held-out campus bag (simulated if missing)")
    p.add_argument("--campus-test", type=Path, default=Path("data/campus_test"), help="made if missing")
    p.add_argument("--kitti", type=Path, default=Path("../shared/kitti_raw_sample"), help="real KITTI (skipped if absent)")
    p.add_argument("--kitti-test", type=Path, default=Path("data/kitti_real_test"), help="made from --kitti if missing")
    p.add_argument("--kitti-bag", type=Path, default=Path("bags/kitti_real_test"),
                   help="the KITTI test frames as a bag (imported from --kitti if missing)")
    p.add_argument("--kitti-val-bag", type=Path, default=Path("bags/kitti_real_val"),
                   help="the KITTI validation frames as a bag (imported from --kitti if missing)")
    p.add_argument("--rhos", default=",".join(f"{r:g}" for r in RHOS), help="rho values of the ablation (1000: none)")
    p.add_argument("--plan-runs", type=int, default=PLAN_RUNS, help="RRT* seeds per map")
    p.add_argument("--skip-runtime", action="store_true", help="leave out the runtime benchmarks")
    p.set_defaults(func=run)


class Steps:
    """Runs `dcr` commands in their own processes unless their output exists; remembers every command."""

    def __init__(self, log_dir: Path):
        self.log_dir = log_dir
        self.commands: list[str] = []

    def dcr(self, args: list, output: Path, exit_codes: tuple[int, ...] = (0,)) -> Path:
        """Run `dcr ARGS` unless `output` exists; `exit_codes` are the exits that still mean a result
        (`dcr plan` exits 1 when it found no path)."""
        args = [str(a) for a in args]
        self.commands.append(shlex.join(["dcr", *args]))
        if Path(output).exists():
            return Path(output)
        print(f"experiments: dcr {shlex.join(args)}", flush=True)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        log = self.log_dir / f"{len(self.commands):03d}_{args[0]}.log"
        t0 = time.monotonic()
        with open(log, "w") as f:
            done = subprocess.run([sys.executable, "-m", "depth_completion_ros.cli", *args], stdout=f,
                                  stderr=subprocess.STDOUT, env=dict(os.environ, PYTHONUNBUFFERED="1"))
        if done.returncode not in exit_codes or not Path(output).exists():
            raise ValueError(f"`dcr {shlex.join(args)}` failed (exit {done.returncode}); its log: {log}\n"
                             + "".join(log.read_text().splitlines(keepends=True)[-15:]))
        print(f"experiments:   done in {time.monotonic() - t0:.0f} s", flush=True)
        return Path(output)


def run(args) -> int:
    from ..results import write_json

    t0 = time.monotonic()
    work, out = args.work, args.out
    steps = Steps(work / "logs")
    results = {"machine": machine()}
    steps.dcr(["simulate", "--out", args.bag, *HELD_OUT_BAG, "--no-contact-sheet"], args.bag / "metadata.yaml")
    gt = args.bag / "ground_truth"
    results["table_1"] = table_1(args, steps, work)
    held_out = work / args.bag.name
    maps = {key: held_out / "maps" / key for key in MAPS}
    results["table_2"] = {key: map_step(steps, args.bag, gt, maps[key], extra) for key, extra in MAPS.items()}
    rhos = [float(r) for r in args.rhos.split(",")]
    for rho in rhos:  # the rho = 2 map of the ablation is Table II's
        maps.setdefault(f"{ABLATED}_rho_{rho:g}", maps[ABLATED] if rho == 2.0 else held_out / "maps" / f"{ABLATED}_rho_{rho:g}")
    results["rho_ablation"] = {str(rho): map_step(steps, args.bag, gt, maps[f"{ABLATED}_rho_{rho:g}"],
                                                  [*MAPS[ABLATED], "--rho", rho]) for rho in rhos}
    test_runs = {"raw16": ["--input", "raw16"], **KITTI_PAPER_RUNS, "completed": ["--input", "completed", "--model", "kitti"]}
    for rho in rhos:
        test_runs.update(kitti_completed_only(rho))
    results["kitti_maps"] = kitti_maps(args, steps, work / "kitti_maps", test_runs, KITTI_TEST_FRAMES, args.kitti_bag)
    results["kitti_validation_maps"] = kitti_maps(args, steps, work / "kitti_validation_maps",
                                                  {**KITTI_PAPER_RUNS, **kitti_completed_only(2.0)},
                                                  KITTI_VALIDATION_FRAMES, args.kitti_val_bag)
    results["planning"] = {key: plan_step(steps, gt, maps[key], held_out / "plan" / key, args.plan_runs) for key in MAPS}
    results["passage_query"] = passage_coverage(gt, float(HELD_OUT_BAG[HELD_OUT_BAG.index("--duration") + 1]))
    if not args.skip_runtime:
        results["runtime"] = runtime(steps, args.bag, held_out, maps)
    results["claims"] = claims(results)
    results["commands"] = steps.commands
    out.mkdir(parents=True, exist_ok=True)
    figures = copy_figures(work, held_out, out) + [rho_figure(results["rho_ablation"], out / "rho_ablation.png")]
    write_json(out / "experiments.json", results)
    (out / "experiments.md").write_text(markdown(results, figures, args, time.monotonic() - t0))
    print(f"experiments: {out / 'experiments.md'} and {out / 'experiments.json'} ({time.monotonic() - t0:.0f} s)")
    return 0


def machine() -> dict:
    model = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                  if line.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").is_file() else platform.processor()
    memory_gb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30 if hasattr(os, "sysconf") else None
    return {"cpu": model, "cores": usable_cpus(),
            "memory_gb": round(memory_gb, 1) if memory_gb else None, "python": platform.python_version(),
            "platform": platform.platform(), "gpu": "none used"}


def table_1(args, steps: Steps, work: Path) -> dict:
    """Depth metrics per model on the campus test world and on real KITTI frames 30-39; the networks
    with their calibrated sigma and, as `NAME_raw_sigma`, with the sigma the network predicts."""
    steps.dcr(["dataset", "--out", args.campus_test, *CAMPUS_TEST], args.campus_test / "manifest.json")
    trained = [p for p in ("runs/street_rel_campus_unc.pt", "runs/campus_rel_campus_unc.pt") if Path(p).is_file()]
    table = {"campus": {}, "kitti_real": {}}
    for model, raw in [("linear", False), ("ipbasic", False), ("default", False), ("default", True), *((m, False) for m in trained)]:
        name = Path(model).stem + (RAW_SIGMA if raw else "")
        table["campus"][name] = read(steps.dcr(
            ["eval-depth", "--model", model, "--data", args.campus_test, "--json", work / "depth" / f"campus_{name}.json",
             "--plot", work / "depth" / f"campus_{name}.png", *(["--uncalibrated"] if raw else [])],
            work / "depth" / f"campus_{name}.json"))
    if not (args.kitti / "calib.yaml").is_file() and not (args.kitti_test / "manifest.json").is_file():
        table["kitti_real"] = {"skipped": f"no real KITTI sample at {args.kitti}"}
        return table
    steps.dcr(["dataset-kitti", "--raw", args.kitti, "--frames", KITTI_TEST_FRAMES, "--out", args.kitti_test],
              args.kitti_test / "manifest.json")
    before = [("runs/kitti_unc.pt", False)] if Path("runs/kitti_unc.pt").is_file() else []  # before the real stage
    for model, raw in [("linear", False), ("ipbasic", False), ("default", False), *before, ("kitti", False), ("kitti", True)]:
        name = Path(model).stem + (RAW_SIGMA if raw else "")
        table["kitti_real"][name] = read(steps.dcr(
            ["eval-depth", "--model", model, "--data", args.kitti_test, "--gt", "depth64",
             "--json", work / "depth" / f"kitti_{name}.json", "--plot", work / "depth" / f"kitti_{name}.png",
             *(["--uncalibrated"] if raw else [])], work / "depth" / f"kitti_{name}.json"))
    return table


def map_step(steps: Steps, bag: Path, gt: Path, map_dir: Path, extra: list) -> dict:
    steps.dcr(["map", "--bag", bag, *extra, "--out", map_dir], map_dir / "summary.json")
    metrics = read(steps.dcr(["eval-map", "--map", map_dir, "--gt", gt, "--json", map_dir / "evaluation.json"],
                             map_dir / "evaluation.json"))
    summary = read(map_dir / "summary.json")
    return {**metrics, "scans": summary["scans"], "camera_frames": summary["camera_frames"],
            "mean_scan_s": summary["mean_scan_s"],
            "completed_pixels_by_band": summary.get("completed_pixels_by_band")}


def kitti_completed_only(rho: float) -> dict:
    """The `dcr map` run of completed depth alone at `rho` on a KITTI bag, by the name its map goes under."""
    return {f"completed_only_rho_{rho:g}": ["--input", "completed_only", "--model", "kitti", "--rho", rho]}


def kitti_maps(args, steps: Steps, work: Path, runs: dict, frames: str, bag: Path) -> dict:
    """The real `frames` mapped as `runs` says (the kitti model), every free-space class counted inside
    image_02's view against the 360-degree raw 64 map of the same frames (no survey exists)."""
    if not (args.kitti / "calib.yaml").is_file() and not (bag / "metadata.yaml").is_file():
        return {"skipped": f"no real KITTI sample at {args.kitti}"}
    steps.dcr(["import-kitti", "--raw", args.kitti, "--frames", frames, "--out", bag], bag / "metadata.yaml")
    for name, extra in {"raw64": ["--input", "raw64"], **runs}.items():
        steps.dcr(["map", "--bag", bag, *extra, "--out", work / name], work / name / "summary.json")
    return {name: read(steps.dcr(["eval-map", "--map", work / name, "--reference", work / "raw64", "--in-view", "front",
                                  "--json", work / name / "evaluation.json"], work / name / "evaluation.json"))
            for name in runs}


def _validation_contradictions(validation: dict) -> str:
    """The contradicted shares of the validation frames' maps, in words: where the reference lidar itself,
    projected into the camera, stands against sparse 16 (nothing is chosen on them here)."""
    if "skipped" in validation:
        return ""
    names = {"sparse64": "sparse 64 (the reference lidar itself, in the cameras' view)", "sparse16": "sparse 16",
             "completed_only_rho_2": "completed only (ρ 2)"}
    shares = [f"{names[key]} {r['free_contradicted_pct']:.2f} % "
              f"({100 * (1 - r['free_contradicted_inside_m3'] / r['free_contradicted_m3']):.0f} % of it on the boundary; "
              f"away from it {r['free_contradicted_inside_pct']:.2f} %)"
              for key, r in validation.items() if r["free_contradicted_m3"] > 0]
    return (f"On the validation frames {KITTI_VALIDATION_FRAMES}, mapped the same way, raw 64 calls occupied: "
            + ", ".join(shares) + ".")


def passage_coverage(gt: Path, bag_duration_s: float) -> dict:
    """When the trajectory passes the passage query's goal, against the bag's length: a goal the robot
    reaches after the bag ends is seen by no map, so the planning experiment cannot tell them apart."""
    import yaml

    query = yaml.safe_load((gt / "planning_queries.yaml").read_text())["passage"]
    return {"goal_time_s": float(query["goal_time_s"]), "bag_duration_s": bag_duration_s,
            "goal_inside_bag": float(query["goal_time_s"]) <= bag_duration_s}


def plan_step(steps: Steps, gt: Path, map_dir: Path, out: Path, runs: int) -> dict:
    report = read(steps.dcr(["plan", "--map", map_dir, "--query", "passage", "--gt", gt, "--z-band=-0.25,0.15",
                             "--runs", runs, "--start-tolerance", PLAN_START_TOLERANCE_M,
                             "--goal-tolerance", PLAN_GOAL_TOLERANCE_M, "--json", f"{out}.json", "--plot", f"{out}.png"], Path(f"{out}.json"),
                            exit_codes=(0, 1)))
    return {k: report.get(k) for k in ("success_rate", "runs", "mean_length_m", "outcome", "message", "checker_build_s")}


def runtime(steps: Steps, bag: Path, work: Path, maps: dict) -> dict:
    """The networks' and the lockstep graph's rates, and the mean costs timed while the maps (their
    directories: `maps`) were built."""
    net = read(steps.dcr(["bench-net", "--arch", "all", "--json", work / "runtime" / "bench_net.json"],
                         work / "runtime" / "bench_net.json"))
    graph = read(steps.dcr(["bench-graph", "--bag", bag, "--json", work / "runtime" / "bench_graph.json"],
                           work / "runtime" / "bench_graph.json"))
    summaries = {key: read(maps[key] / "summary.json") for key in ("raw16", "raw64", "completed_3cam")}
    return {"completion": {arch: {"whole_step_hz": r["cpu_hz"], "backend": f"{r['cpu_backend']}/{r['cpu_precision']}",
                                  "per_backend_hz": r["backends"]} for arch, r in net.items()},
            "mapping_s_per_scan_raw16": summaries["raw16"]["mean_scan_s"],
            "mapping_s_per_scan_raw64": summaries["raw64"]["mean_scan_s"],
            "completion_s_per_completed_image": summaries["completed_3cam"]["mean_completion_s"],
            "fusion_s_per_completed_image": summaries["completed_3cam"]["mean_fusion_s"],
            "lockstep_graph": {k: graph[k] for k in ("offline_frames_per_s", "graph_frames_per_s", "graph_over_offline",
                                                     "share_outside_core")}}


def read(path: Path) -> dict:
    return json.loads(Path(path).read_text())


def claims(results: dict) -> list[dict]:
    """The paper's claims as the issues state them, each with the numbers that decide it: in the paper's
    protocol (depth images in the cameras' view), then the robot's 360-degree one."""
    t2, plan = results["table_2"], results["planning"]
    passage = results["passage_query"]
    unreached = "" if passage["goal_inside_bag"] else (f" (not measurable here: the robot reaches the goal "
                                                       f"{passage['goal_time_s']:.1f} s in, after the {passage['bag_duration_s']:g} s "
                                                       "bag ends, so no map knows it)")
    free = {k: r["correct_free_m3"] for k, r in t2.items()}
    c3 = t2["completed_only_3cam"]
    beyond = results["rho_ablation"].get(str(RHO_BEYOND))  # (an ablation run without it leaves its row out)
    out = [
        {"claim": "completed only, 3 cameras: correct free space >= 1.4x sparse 16",
         "value": f"{free['completed_only_3cam'] / free['sparse16']:.2f}x ({free['completed_only_3cam']:.0f} vs {free['sparse16']:.0f} m³)",
         "holds": free["completed_only_3cam"] / free["sparse16"] >= 1.4},
        {"claim": "completed only, 3 cameras: incorrect free space <= 2.5 %", "value": f"{c3['incorrect_free_pct']:.2f} %",
         "holds": c3["incorrect_free_pct"] <= 2.5},
        {"claim": "completed only, 3 cameras: accuracy < 0.2 m", "value": f"{c3['accuracy_m']:.3f} m", "holds": c3["accuracy_m"] < 0.2},
        {"claim": "beyond the paper: completed only, 3 cameras holds as much correct free space as sparse 64",
         "value": f"{free['completed_only_3cam'] / free['sparse64']:.2f}x sparse 64",
         "holds": free["completed_only_3cam"] >= free["sparse64"]},
        *([{"claim": f"... at ρ {RHO_BEYOND:g} (chosen on the validation bag), with no larger incorrect share than sparse 64",
            "value": f"{beyond['correct_free_m3'] / free['sparse64']:.2f}x sparse 64, {beyond['incorrect_free_pct']:.2f} "
                     f"vs {t2['sparse64']['incorrect_free_pct']:.2f} %",
            "holds": beyond["correct_free_m3"] >= free["sparse64"]
            and beyond["incorrect_free_pct"] <= t2["sparse64"]["incorrect_free_pct"]}] if beyond is not None else []),
        {"claim": "three cameras >= 1.5x the correct free space of one (completed only)",
         "value": f"{free['completed_only_3cam'] / free['completed_only_mono']:.2f}x",
         "holds": free["completed_only_3cam"] / free["completed_only_mono"] >= 1.5},
        {"claim": "RRT* through the passage in >= 90 % of seeds on completed only, 3 cameras",
         "value": f"{plan['completed_only_3cam']['success_rate']:.0%}{unreached}",
         "holds": plan["completed_only_3cam"]["success_rate"] >= 0.9},
        {"claim": "... and in at least 20 points fewer on sparse 16", "value": f"{plan['sparse16']['success_rate']:.0%}{unreached}",
         "holds": plan["sparse16"]["success_rate"] <= plan["completed_only_3cam"]["success_rate"] - 0.2},
    ]
    kitti = results["kitti_maps"]
    if "sparse16" in kitti and "completed_only_rho_2" in kitti:
        sparse, completed = kitti["sparse16"], kitti["completed_only_rho_2"]
        gain = completed["free_confirmed_m3"] / max(sparse["free_confirmed_m3"], 1e-9)
        out.append({"claim": "real KITTI: completed only (ρ 2) >= 1.5x the free space of sparse 16 that raw 64 confirms, "
                             "with no larger share that raw 64 calls occupied",
                    "value": f"{gain:.2f}x ({completed['free_confirmed_m3']:.1f} vs {sparse['free_confirmed_m3']:.1f} m³), contradicted "
                             f"{completed['free_contradicted_pct']:.2f} vs {sparse['free_contradicted_pct']:.2f} % (sparse 64: "
                             f"{kitti['sparse64']['free_contradicted_pct']:.2f} %); away from raw 64's surface boundary "
                             f"{completed['free_contradicted_inside_pct']:.2f} vs {sparse['free_contradicted_inside_pct']:.2f} %",
                    "holds": gain >= 1.5 and completed["free_contradicted_pct"] <= sparse["free_contradicted_pct"]})
    robot = t2["completed_3cam"]
    out.append({"claim": "robot's protocol: 360° raw 16 + completed holds >= 1.1x the correct free space of raw 16, "
                         "incorrect free space <= 2.5 %",
                "value": f"{free['completed_3cam'] / free['raw16']:.2f}x, {robot['incorrect_free_pct']:.2f} % "
                         f"(raw 16: {t2['raw16']['incorrect_free_pct']:.2f} %)",
                "holds": free["completed_3cam"] / free["raw16"] >= 1.1 and robot["incorrect_free_pct"] <= 2.5})
    for data, rows in results["table_1"].items():
        for name in ("default", "kitti"):
            if name not in rows or name + RAW_SIGMA not in rows:
                continue
            r, raw = rows[name], rows[name + RAW_SIGMA]
            crowded = {band: b["within_1sigma"] for band, b in r["bands"].items() if b["share_pct"] >= 1 and b["within_1sigma"] is not None}
            out.append({"claim": f"{name}'s calibrated sigma ({data}): 60-76 % of the errors within 1σ in every band with >= 1 % "
                                 "of the pixels, AUSE no worse than the raw sigma's",
                        "value": ", ".join(f"{band} {v:.1f} %" for band, v in crowded.items())
                                 + f"; AUSE {r['ause']:.3f} vs {raw['ause']:.3f}",
                        "holds": all(60 <= v <= 76 for v in crowded.values()) and r["ause"] <= raw["ause"] + 0.005})
    for data, rows in results["table_1"].items():
        if "linear" not in rows:
            continue
        for name, r in rows.items():
            if name in ("linear", "ipbasic") or name.endswith(RAW_SIGMA):
                continue
            better = r["rel"] < rows["linear"]["rel"] and r["delta_1_05"] > rows["linear"]["delta_1_05"]
            out.append({"claim": f"{name} beats linear interpolation on REL and δ<1.05 ({data})",
                        "value": f"REL {r['rel']:.2f} vs {rows['linear']['rel']:.2f} %, δ<1.05 {r['delta_1_05']:.1f} vs "
                                 f"{rows['linear']['delta_1_05']:.1f} %", "holds": better})
    return out


def copy_figures(work: Path, held_out: Path, out: Path) -> list[Path]:
    figures = []
    for source in [*sorted((held_out / "plan").glob("*.png")), *sorted((work / "depth").glob("*_default*.png")),
                   *sorted((work / "depth").glob("kitti_kitti*.png"))]:
        target = out / f"{source.parent.name}_{source.name}"
        shutil.copy2(source, target)
        figures.append(target)
    return figures


def rho_figure(ablation: dict, path: Path) -> Path:
    from ..plotting import plt, save_figure

    rhos = [float(r) for r in ablation]
    labels = ["∞" if r >= 1000 else f"{r:g}" for r in rhos]
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    for ax, (key, title) in zip(axes, (("accuracy_m", "accuracy (m)"), ("correct_free_m3", "correct free (m³)"),
                                       ("incorrect_free_pct", "incorrect free (%)"))):
        ax.plot(range(len(rhos)), [ablation[str(r)][key] for r in rhos], "o-")
        ax.set_xticks(range(len(rhos)), labels)
        ax.set_xlabel("ρ (reject sigma_p > ρ sigma(d))")
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    return save_figure(fig, path, "the ρ ablation: completed depth alone, 3 cameras (the paper's protocol), held-out campus bag")


def _table(header: list[str], rows: list[list[str]]) -> str:
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in rows])


def _rho_cell(rho: str) -> str:
    return "∞ (1000)" if float(rho) >= 1000 else rho


def _band_rows(label: str, bands: dict) -> list[list[str]]:
    cell = (lambda v: "-" if v is None else f"{v:.1f}")
    return [[label, band, f"{b['share_pct']:.1f}", cell(b.get("within_1sigma")), cell(b.get("within_2sigma")),
             cell(b.get("within_3sigma")), cell(b["pass_rho"])] for band, b in bands.items()]


def markdown(results: dict, figures: list[Path], args, took_s: float) -> str:
    m = results["machine"]
    parts = [f"# Experiments: the paper's tables on held-out data\n\nWritten by `dcr experiments --out {args.out}`; this "
             f"run took {took_s / 60:.0f} min, reusing every step whose output was already in `{args.work}` (each step's "
             f"own log, with its time, is in `{args.work / 'logs'}`). Machine: {m['cpu']}, {m['cores']} cores, "
             f"{m['memory_gb']} GiB, Python {m['python']}, {m['gpu']}.\n\nHeld-out data: the campus bag `{args.bag}` "
             f"(`dcr simulate {shlex.join(HELD_OUT_BAG)}`; seed 205 was never used for training, tuning, choosing or tests, and its first 40 s were the previous report's held-out bag, on which nothing was chosen either; seed 201, the held-out bag before, "
             f"was looked at once while the sigma calibration's first rule was made, so it is not used here), the campus "
             f"test world (seed 100, `dcr dataset {shlex.join(CAMPUS_TEST)}`) and the real KITTI frames {KITTI_TEST_FRAMES} "
             "(16 rings in, the other 48 scored; the real uncertainty stage trained on frames 0-19, and it and the sigma "
             "calibration were chosen or fitted on 20-29). The default model's sigma calibration was fitted on the campus "
             "validation world (seed 50); its rule (σ the 68.3 % quantile of |error| per depth band and lidar support) and "
             "the rule that completed pixels the lidar does not bracket, or on depth edges, are not fused were chosen on "
             "a validation bag (maths3cam, seed 252, 40 s; the README has its table), before any map of the held-out bag "
             "was built. The rule that a pixel's cell is freed only as far as its edges see was kept on a validation "
             "bag too (seed 252, 55 s); its first form was tried once on this bag's raw 16 map before that, and its form "
             "did not change after (the README says so). The ρ of the beyond-the-paper aim's second row was chosen on "
             "that validation bag, in a later sitting, when this bag's ρ ablation had long been in this report: the "
             f"smallest ρ of the ablation ({RHO_BEYOND:g}) at which completed only held as much correct free space as "
             "sparse 64 there, at no larger incorrect share.\n\n"
             "Two protocols. **The paper's** (Table II as Tao et al. measure it): depth images in the cameras' view; a "
             "voxel is updated only where a camera pixel holds depth. Sparse 16 / 64 are each scan's kept returns projected "
             "into the cameras with the linear σ model; completed only is the completed depth and its σ alone, ρ-gated. "
             "**The robot's**: every scan fused as a 360° range image, and completed adds the completed depth on top. "
             "It is the stronger baseline and the one a robot runs: the lidar sees all round, where the cameras see 270°."]
    parts.append("## The paper's claims\n\n" + _table(["claim", "measured", "holds"], [
        [c["claim"], str(c["value"]), "yes" if c["holds"] else "**no**"] for c in results["claims"]]))
    for data, rows in results["table_1"].items():
        title = {"campus": "campus test world (simulated, dense truth within 80 m)",
                 "kitti_real": f"real KITTI frames {KITTI_TEST_FRAMES} (truth: the 48 held-out rings)"}[data]
        if "skipped" in rows:
            parts.append(f"## Table I: {title}\n\nSkipped: {rows['skipped']}.")
            continue
        parts.append(f"## Table I: {title}\n\n`NAME{RAW_SIGMA}`: the same network scored with the σ it predicts, before "
                     "calibration. Runtime: what `auto` chose in that run, the fastest measured of those that match torch on one "
                     "frame, so a rerun on a busier or quieter host may score another, whose depth differs a little.\n\n" + _table(
                         ["model", *(t for _, t, _ in DEPTH_COLUMNS), "runtime"], [
                             [name, *("-" if r.get(k) is None else f.format(r[k]) for k, _, f in DEPTH_COLUMNS),
                              ", ".join((r.get("runtime") or {"": "-"}).values())] for name, r in rows.items()]))
    band_rows = [row for data, rows in results["table_1"].items() if "skipped" not in rows
                 for name in ("default", "kitti") if name in rows and name + RAW_SIGMA in rows
                 for label, key in ((f"{name}, {data}, calibrated", name), (f"{name}, {data}, raw σ", name + RAW_SIGMA))
                 for row in _band_rows(label, rows[key]["bands"])]
    t2 = results["table_2"]
    band_rows += _band_rows("completed pixels of the held-out bag, 3 cameras", t2[ABLATED]["completed_pixels_by_band"])
    parts.append("## σ by band of predicted depth, and the share that passes ρ = 2\n\nA calibrated σ holds 68.3 / 95.4 / "
                 "99.7 % of the errors within 1 / 2 / 3σ. The last rows are every completed pixel of Table II's completed-only "
                 "3-camera map (no truth per pixel there); a pixel passes there when it is one of the lidar's own returns (fused "
                 "as measured) or trusted (bracketed by the lidar, off depth edges) with σ ≤ 2 σ(d).\n\n" + _table(
                     ["σ", "band", "pixels %", "1σ %", "2σ %", "3σ %", "pass ρ = 2 %"], band_rows))

    def map_rows(keys, reference):
        return [[MAP_LABELS[k], f"{t2[k]['accuracy_m']:.3f}", f"{t2[k]['completeness_m3']:.1f}", f"{t2[k]['correct_free_m3']:.1f}",
                 f"{t2[k]['incorrect_free_pct']:.2f}", f"{t2[k]['correct_free_m3'] / t2[reference]['correct_free_m3']:.2f}"] for k in keys]

    header = ["map", "accuracy m", "completeness m³", "correct free m³", "incorrect free %"]
    parts.append("## Table II: maps of the held-out campus bag (ρ = 2)\n\n### The paper's protocol: depth images in the "
                 "cameras' view\n\n" + _table([*header, "x sparse 16"], map_rows(PAPER_MAPS, "sparse16"))
                 + "\n\n### The robot's protocol: 360° scans\n\n" + _table([*header, "x raw 16"], map_rows(ROBOT_MAPS, "raw16")))
    parts.append("## The ρ ablation (completed only, 3 cameras: the paper's protocol)\n\n" + _table(
        ["ρ", "accuracy m", "correct free m³", "incorrect free %"], [
            [_rho_cell(rho), f"{r['accuracy_m']:.3f}", f"{r['correct_free_m3']:.1f}", f"{r['incorrect_free_pct']:.2f}"]
            for rho, r in results["rho_ablation"].items()]) + "\n\n![rho](rho_ablation.png)")
    kitti = results["kitti_maps"]
    if "skipped" in kitti:
        parts.append(f"## Real KITTI maps\n\nSkipped: {kitti['skipped']}.")
    else:
        labels = {"raw16": "360° raw 16 beams", "sparse16": "sparse 16 beams (image_02's view)", "sparse64": "sparse 64 beams",
                  "completed": "360° raw 16 + completed, ρ 2"}
        parts.append(f"## Real KITTI maps: frames {KITTI_TEST_FRAMES} at 5 Hz, inside image_02's view, against the 360° raw 64 map\n\n"
                     "No survey exists for real data: `dcr eval-map --reference` counts the free space the 64-beam map of the "
                     "same frames confirms, calls occupied (certainly wrong) and never saw. The kitti model. *Away from the "
                     "boundary*: the occupied voxels none of whose faces touch raw 64's free space. Most contradicted voxels "
                     "lie on that boundary, where two maps of the same lidar already disagree by a voxel, so the share grows "
                     "with the free space carved near surfaces, whichever sensor carves it. "
                     + _validation_contradictions(results["kitti_validation_maps"]) + "\n\n" + _table(
                         ["map", "free m³", "confirmed m³", "x sparse 16 confirmed", "raw 64 calls occupied",
                          "away from the boundary", "raw 64 never saw m³"],
                         [[labels.get(key) or f"completed only, ρ {_rho_cell(key.rsplit('_', 1)[1])}",
                           f"{r['free_m3']:.1f}", f"{r['free_confirmed_m3']:.1f}",
                           f"{r['free_confirmed_m3'] / max(kitti['sparse16']['free_confirmed_m3'], 1e-9):.2f}",
                           f"{r['free_contradicted_m3']:.2f} m³ ({r['free_contradicted_pct']:.2f} %)",
                           f"{r['free_contradicted_inside_m3']:.2f} m³ ({r['free_contradicted_inside_pct']:.2f} %)",
                           f"{r['free_unseen_m3']:.1f}"]
                          for key, r in kitti.items()]))
    passage = results["passage_query"]
    coverage = "" if passage["goal_inside_bag"] else (
        f"**The robot reaches this query's goal {passage['goal_time_s']:.1f} s into its trajectory, after the "
        f"{passage['bag_duration_s']:g} s bag ends**: no map, raw 64 included, knows the goal's surroundings, so every map "
        "answers invalid_goal and the experiment tells the maps nothing on this bag.\n\n")
    parts.append(f"## Planning: RRT* through the narrow passage, {args.plan_runs} seeds per map (robot radius 0.3 m, 5 s; "
                 f"the start may move up to {PLAN_START_TOLERANCE_M:g} m and the goal up to {PLAN_GOAL_TOLERANCE_M:g} m to known free space, "
                 "the planner node's defaults)\n\n" + coverage + _table(
        ["map", "success", "mean length m", "checker build s", "first outcome"],
        [[MAP_LABELS[k], f"{r['success_rate']:.0%}", "-" if r["mean_length_m"] is None else f"{r['mean_length_m']:.2f}",
          f"{r['checker_build_s']:.2f}", r["outcome"]] for k, r in results["planning"].items()]))
    if "runtime" in results:
        rt = results["runtime"]
        rows = [[f"completion {arch}, whole step 848x480", f"{r['whole_step_hz']:.2f} Hz ({r['backend']})"]
                for arch, r in rt["completion"].items()]
        rows += [[f"  {arch} on {name}", f"{hz:.2f} Hz"] for arch, r in rt["completion"].items() for name, hz in r["per_backend_hz"].items()]
        rows += [["mapping, one raw 16 scan", f"{rt['mapping_s_per_scan_raw16'] * 1e3:.0f} ms"],
                 ["mapping, one raw 64 scan", f"{rt['mapping_s_per_scan_raw64'] * 1e3:.0f} ms"],
                 ["completion in `dcr map`, one image (half the cores, as the completion node)",
                  f"{rt['completion_s_per_completed_image'] * 1e3:.0f} ms"],
                 ["mapping, one completed image", f"{rt['fusion_s_per_completed_image'] * 1e3:.0f} ms"]]
        g = rt["lockstep_graph"]
        rows += [["lockstep graph (completed, 3 cameras)", f"{g['graph_frames_per_s']:.2f} frames/s against {g['offline_frames_per_s']:.2f} "
                  f"offline ({g['graph_over_offline']:.2f}x), {100 * (g['share_outside_core'] or 0):.1f} % of core CPU outside the core"]]
        parts.append("## Runtime (this machine)\n\nThe completion and lockstep-graph rows are what `dcr bench-net` and "
                     "`dcr bench-graph` wrote when their step last ran (a step whose output exists is not run again: "
                     "delete it to measure afresh); the mapping rows are the means of this report's maps, timed while "
                     "they were built.\n\n" + _table(["what", "measured"], rows))
    parts.append("## Figures\n\n" + "\n".join(f"- `{f.name}`" for f in figures))
    parts.append("## Commands (in order; each one's log is in `" + str(args.work / "logs") + "`)\n\n"
                 + "\n".join(f"    {c}" for c in results["commands"]))
    return "\n\n".join(parts) + "\n"
