"""`dcr experiments`: the paper's tables and figures, regenerated on data no model trained or was tuned on.

Every number comes from a `dcr` command run as its own process, recorded with its exact command
line, its output kept under `--work` and reused by the next run: Table I (depth completion on the
held-out campus test world and on the real KITTI frames 30-39), Table II (maps of the held-out
campus bag from raw 16, raw 64, and completed depth from one and from three cameras), the rho
ablation, the real KITTI maps (test frames, rho sweep, scored against their 64-beam map), RRT* through the narrow passage over 20 seeds per map, and runtimes. It writes
`experiments.md` (tables, figures, the paper's claims checked, the machine, the commands) and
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
HELD_OUT_BAG = ["--rig", "maths3cam", "--seed", "201", "--duration", "40", "--camera-rate", "5"]
CAMPUS_TEST = ["--rig", "ncd", "--seeds", "100", "--samples", "48"]  # the Makefile's test split
KITTI_TEST_FRAMES = "30-39"  # frames 0-19 trained the real uncertainty stage, 20-29 chose it
MAPS = {  # Table II
    "raw16": ["--input", "raw16"],
    "raw64": ["--input", "raw64"],
    "completed_mono": ["--input", "completed", "--cameras", "front"],
    "completed_3cam": ["--input", "completed", "--cameras", "all"],
}
MAP_LABELS = {"raw16": "raw 16 beams (5 Hz)", "raw64": "raw 64 beams", "completed_mono": "16 beams + completed, 1 camera",
              "completed_3cam": "16 beams + completed, 3 cameras"}
PLAN_RUNS = 20
DEPTH_COLUMNS = (("rmse", "RMSE m", "{:.3f}"), ("mae", "MAE m", "{:.3f}"), ("rel", "REL %", "{:.2f}"),
                 ("imae", "iMAE 1/km", "{:.2f}"), ("delta_1_05", "δ<1.05 %", "{:.1f}"), ("delta_1_10", "δ<1.10 %", "{:.1f}"),
                 ("delta_1_25", "δ<1.25 %", "{:.1f}"), ("l_unc", "L_unc", "{:.3f}"), ("ause", "AUSE", "{:.3f}"),
                 ("within_1sigma", "1σ %", "{:.1f}"), ("within_2sigma", "2σ %", "{:.1f}"), ("within_3sigma", "3σ %", "{:.1f}"))


def register(sub):
    p = sub.add_parser("experiments", help="regenerate the paper's tables and figures on held-out data (reports/)")
    p.add_argument("--out", type=Path, default=Path("reports"), help="experiments.md, experiments.json and figures")
    p.add_argument("--work", type=Path, default=Path("runs/experiments"),
                   help="maps, metrics and logs of every step (a step whose output is here is not run again)")
    p.add_argument("--bag", type=Path, default=Path("bags/experiments_heldout201"),
                   help="the held-out campus bag (simulated if missing)")
    p.add_argument("--campus-test", type=Path, default=Path("data/campus_test"), help="made if missing")
    p.add_argument("--kitti", type=Path, default=Path("../shared/kitti_raw_sample"), help="real KITTI (skipped if absent)")
    p.add_argument("--kitti-test", type=Path, default=Path("data/kitti_real_test"), help="made from --kitti if missing")
    p.add_argument("--kitti-bag", type=Path, default=Path("bags/kitti_real_test"),
                   help="the KITTI test frames as a bag (imported from --kitti if missing)")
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
    results["table_2"] = {key: map_step(steps, args.bag, gt, work / "maps" / key, extra) for key, extra in MAPS.items()}
    rhos = [float(r) for r in args.rhos.split(",")]
    results["rho_ablation"] = {str(rho): map_step(steps, args.bag, gt, work / "maps" / f"rho_{rho:g}",
                                                  [*MAPS["completed_3cam"], "--rho", rho])
                               for rho in rhos}
    results["kitti_maps"] = kitti_maps(args, steps, work / "kitti_maps", rhos)
    results["planning"] = {key: plan_step(steps, gt, work / "maps" / key, work / "plan" / key, args.plan_runs)
                           for key in MAPS}
    if not args.skip_runtime:
        results["runtime"] = runtime(steps, args.bag, work, results["table_2"])
    results["claims"] = claims(results)
    results["commands"] = steps.commands
    out.mkdir(parents=True, exist_ok=True)
    figures = copy_figures(work, out) + [rho_figure(results["rho_ablation"], out / "rho_ablation.png")]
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
    """Depth metrics per model on the campus test world and on real KITTI frames 30-39."""
    steps.dcr(["dataset", "--out", args.campus_test, *CAMPUS_TEST], args.campus_test / "manifest.json")
    trained = [p for p in ("runs/street_rel_campus_unc.pt", "runs/campus_rel_campus_unc.pt") if Path(p).is_file()]
    table = {"campus": {}, "kitti_real": {}}
    for model in ["linear", "ipbasic", "default", *trained]:
        name = Path(model).stem
        table["campus"][name] = read(steps.dcr(
            ["eval-depth", "--model", model, "--data", args.campus_test, "--json", work / "depth" / f"campus_{name}.json",
             "--plot", work / "depth" / f"campus_{name}.png"], work / "depth" / f"campus_{name}.json"))
    if not (args.kitti / "calib.yaml").is_file() and not (args.kitti_test / "manifest.json").is_file():
        table["kitti_real"] = {"skipped": f"no real KITTI sample at {args.kitti}"}
        return table
    steps.dcr(["dataset-kitti", "--raw", args.kitti, "--frames", KITTI_TEST_FRAMES, "--out", args.kitti_test],
              args.kitti_test / "manifest.json")
    before = ["runs/kitti_unc.pt"] if Path("runs/kitti_unc.pt").is_file() else []  # the kitti model before the real stage
    for model in ["linear", "ipbasic", "default", *before, "kitti"]:
        name = Path(model).stem
        table["kitti_real"][name] = read(steps.dcr(
            ["eval-depth", "--model", model, "--data", args.kitti_test, "--gt", "depth64",
             "--json", work / "depth" / f"kitti_{name}.json", "--plot", work / "depth" / f"kitti_{name}.png"],
            work / "depth" / f"kitti_{name}.json"))
    return table


def map_step(steps: Steps, bag: Path, gt: Path, map_dir: Path, extra: list) -> dict:
    steps.dcr(["map", "--bag", bag, *extra, "--out", map_dir], map_dir / "summary.json")
    metrics = read(steps.dcr(["eval-map", "--map", map_dir, "--gt", gt, "--json", map_dir / "evaluation.json"],
                             map_dir / "evaluation.json"))
    summary = read(map_dir / "summary.json")
    return {**metrics, "scans": summary["scans"], "camera_frames": summary["camera_frames"],
            "mean_scan_s": summary["mean_scan_s"], "mean_camera_s": summary["mean_camera_s"]}


def kitti_maps(args, steps: Steps, work: Path, rhos: list[float]) -> dict:
    """The real test frames mapped from raw 16, raw 64 and completed depth (the kitti model, each rho),
    every free-space class counted inside image_02's view against the raw 64 map (no survey exists)."""
    if not (args.kitti / "calib.yaml").is_file() and not (args.kitti_bag / "metadata.yaml").is_file():
        return {"skipped": f"no real KITTI sample at {args.kitti}"}
    steps.dcr(["import-kitti", "--raw", args.kitti, "--frames", KITTI_TEST_FRAMES, "--out", args.kitti_bag],
              args.kitti_bag / "metadata.yaml")
    runs = {"raw16": ("raw16", ["--input", "raw16"]), "raw64": ("raw64", ["--input", "raw64"])}
    runs.update({str(rho): (f"rho_{rho:g}", ["--input", "completed", "--model", "kitti", "--rho", rho]) for rho in rhos})
    for name, extra in runs.values():
        steps.dcr(["map", "--bag", args.kitti_bag, *extra, "--out", work / name], work / name / "summary.json")
    return {key: read(steps.dcr(["eval-map", "--map", work / name, "--reference", work / "raw64", "--in-view", "front",
                                 "--json", work / name / "evaluation.json"], work / name / "evaluation.json"))
            for key, (name, _) in runs.items() if key != "raw64"}


def plan_step(steps: Steps, gt: Path, map_dir: Path, out: Path, runs: int) -> dict:
    report = read(steps.dcr(["plan", "--map", map_dir, "--query", "passage", "--gt", gt, "--z-band=-0.25,0.15",
                             "--runs", runs, "--json", f"{out}.json", "--plot", f"{out}.png"], Path(f"{out}.json"),
                            exit_codes=(0, 1)))
    return {k: report.get(k) for k in ("success_rate", "runs", "mean_length_m", "outcome", "message", "checker_build_s")}


def runtime(steps: Steps, bag: Path, work: Path, maps: dict) -> dict:
    net = read(steps.dcr(["bench-net", "--arch", "all", "--json", work / "runtime" / "bench_net.json"],
                         work / "runtime" / "bench_net.json"))
    graph = read(steps.dcr(["bench-graph", "--bag", bag, "--json", work / "runtime" / "bench_graph.json"],
                           work / "runtime" / "bench_graph.json"))
    return {"completion": {arch: {"whole_step_hz": r["cpu_hz"], "backend": f"{r['cpu_backend']}/{r['cpu_precision']}",
                                  "per_backend_hz": r["backends"]} for arch, r in net.items()},
            "mapping_s_per_scan_raw16": maps["raw16"]["mean_scan_s"],
            "mapping_s_per_scan_raw64": maps["raw64"]["mean_scan_s"],
            "mapping_s_per_completed_image": maps["completed_3cam"]["mean_camera_s"],
            "lockstep_graph": {k: graph[k] for k in ("offline_frames_per_s", "graph_frames_per_s", "graph_over_offline",
                                                     "share_outside_core")}}


def read(path: Path) -> dict:
    return json.loads(Path(path).read_text())


def claims(results: dict) -> list[dict]:
    """The paper's claims as the issue states them, each with the numbers that decide it."""
    t2, plan = results["table_2"], results["planning"]
    c16, c3, c1 = (t2[k]["correct_free_m3"] for k in ("raw16", "completed_3cam", "completed_mono"))
    out = [
        {"claim": "completed 3-camera correct free space >= 1.4x raw 16", "value": round(c3 / c16, 3), "holds": c3 / c16 >= 1.4},
        {"claim": "completed 3-camera incorrect free space <= 2.5 %", "value": round(t2["completed_3cam"]["incorrect_free_pct"], 2),
         "holds": t2["completed_3cam"]["incorrect_free_pct"] <= 2.5},
        {"claim": "completed 3-camera accuracy < 0.2 m", "value": round(t2["completed_3cam"]["accuracy_m"], 3),
         "holds": t2["completed_3cam"]["accuracy_m"] < 0.2},
        {"claim": "three cameras >= 1.5x the correct free space of one", "value": round(c3 / c1, 3), "holds": c3 / c1 >= 1.5},
        {"claim": "RRT* through the passage in >= 90 % of seeds on the completed 3-camera map",
         "value": plan["completed_3cam"]["success_rate"], "holds": plan["completed_3cam"]["success_rate"] >= 0.9},
        {"claim": "... and clearly less often on raw 16 (at least 20 points less)", "value": plan["raw16"]["success_rate"],
         "holds": plan["raw16"]["success_rate"] <= plan["completed_3cam"]["success_rate"] - 0.2},
    ]
    kitti = results["kitti_maps"]
    if "raw16" in kitti and "2.0" in kitti:
        raw, completed = kitti["raw16"], kitti["2.0"]
        gain = completed["free_m3"] / raw["free_m3"]
        out.append({"claim": "real KITTI: completed (rho 2) holds >= 1.2x the free space of raw 16 in the camera's view, "
                             "with no larger share that raw 64 calls occupied",
                    "value": f"{gain:.2f}x ({completed['free_m3']:.1f} vs {raw['free_m3']:.1f} m³), contradicted "
                             f"{completed['free_contradicted_pct']:.2f} vs {raw['free_contradicted_pct']:.2f} %",
                    "holds": gain >= 1.2 and completed["free_contradicted_pct"] <= raw["free_contradicted_pct"]})
    for data, rows in results["table_1"].items():
        if "linear" not in rows:
            continue
        for name, r in rows.items():
            if name in ("linear", "ipbasic"):
                continue
            better = r["rel"] < rows["linear"]["rel"] and r["delta_1_05"] > rows["linear"]["delta_1_05"]
            out.append({"claim": f"{name} beats linear interpolation on REL and δ<1.05 ({data})",
                        "value": f"REL {r['rel']:.2f} vs {rows['linear']['rel']:.2f} %, δ<1.05 {r['delta_1_05']:.1f} vs "
                                 f"{rows['linear']['delta_1_05']:.1f} %", "holds": better})
    return out


def copy_figures(work: Path, out: Path) -> list[Path]:
    figures = []
    for source in [*sorted((work / "plan").glob("*.png")), *sorted((work / "depth").glob("*_default.png")),
                   *sorted((work / "depth").glob("kitti_kitti.png"))]:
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
    return save_figure(fig, path, "the ρ ablation: 16 beams + completed depth, 3 cameras, held-out campus bag")


def _table(header: list[str], rows: list[list[str]]) -> str:
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in rows])


def _rho_cell(rho: str) -> str:
    return "∞ (1000)" if float(rho) >= 1000 else rho


def markdown(results: dict, figures: list[Path], args, took_s: float) -> str:
    m = results["machine"]
    parts = [f"# Experiments: the paper's tables on held-out data\n\nWritten by `dcr experiments --out {args.out}`; this "
             f"run took {took_s / 60:.0f} min, reusing every step whose output was already in `{args.work}` (each step's "
             f"own log, with its time, is in `{args.work / 'logs'}`). Machine: {m['cpu']}, {m['cores']} cores, "
             f"{m['memory_gb']} GiB, Python {m['python']}, {m['gpu']}.\n\nHeld-out data: the campus bag `{args.bag}` "
             f"(`dcr simulate {shlex.join(HELD_OUT_BAG)}`; seed 201 was never used for training, tuning or tests), the campus "
             f"test world (seed 100, `dcr dataset {shlex.join(CAMPUS_TEST)}`) and the real KITTI frames {KITTI_TEST_FRAMES} "
             "(16 rings in, the other 48 scored; the real uncertainty stage trained on frames 0-19 and was chosen on 20-29)."]
    parts.append("## The paper's claims\n\n" + _table(["claim", "measured", "holds"], [
        [c["claim"], str(c["value"]), "yes" if c["holds"] else "**no**"] for c in results["claims"]]))
    for data, rows in results["table_1"].items():
        title = {"campus": "campus test world (simulated, dense truth within 80 m)",
                 "kitti_real": f"real KITTI frames {KITTI_TEST_FRAMES} (truth: the 48 held-out rings)"}[data]
        if "skipped" in rows:
            parts.append(f"## Table I: {title}\n\nSkipped: {rows['skipped']}.")
            continue
        parts.append(f"## Table I: {title}\n\n" + _table(["model", *(t for _, t, _ in DEPTH_COLUMNS)], [
            [name, *("-" if r.get(k) is None else f.format(r[k]) for k, _, f in DEPTH_COLUMNS)] for name, r in rows.items()]))
    t2 = results["table_2"]
    parts.append("## Table II: maps of the held-out campus bag (ρ = 2)\n\n" + _table(
        ["map", "accuracy m", "completeness m³", "correct free m³", "incorrect free %", "x raw 16"],
        [[MAP_LABELS[k], f"{r['accuracy_m']:.3f}", f"{r['completeness_m3']:.1f}", f"{r['correct_free_m3']:.1f}",
          f"{r['incorrect_free_pct']:.2f}", f"{r['correct_free_m3'] / t2['raw16']['correct_free_m3']:.2f}"] for k, r in t2.items()]))
    parts.append("## The ρ ablation (3 cameras)\n\n" + _table(["ρ", "accuracy m", "correct free m³", "incorrect free %"], [
        [_rho_cell(rho), f"{r['accuracy_m']:.3f}", f"{r['correct_free_m3']:.1f}",
         f"{r['incorrect_free_pct']:.2f}"] for rho, r in results["rho_ablation"].items()]) + "\n\n![rho](rho_ablation.png)")
    kitti = results["kitti_maps"]
    if "skipped" in kitti:
        parts.append(f"## Real KITTI maps\n\nSkipped: {kitti['skipped']}.")
    else:
        parts.append(f"## Real KITTI maps: frames {KITTI_TEST_FRAMES} at 5 Hz, inside image_02's view, against the raw 64 map\n\n"
                     "No survey exists for real data: `dcr eval-map --reference` counts the free space the 64-beam map of the "
                     "same frames confirms, calls occupied (certainly wrong) and never saw.\n\n" + _table(
                         ["map", "free m³", "x raw 16", "confirmed m³", "raw 64 calls occupied", "raw 64 never saw m³"],
                         [["raw 16 beams" if key == "raw16" else f"completed, kitti, ρ {_rho_cell(key)}",
                           f"{r['free_m3']:.1f}", f"{r['free_m3'] / kitti['raw16']['free_m3']:.2f}", f"{r['free_confirmed_m3']:.1f}",
                           f"{r['free_contradicted_m3']:.2f} m³ ({r['free_contradicted_pct']:.2f} %)", f"{r['free_unseen_m3']:.1f}"]
                          for key, r in kitti.items()]))
    parts.append(f"## Planning: RRT* through the narrow passage, {args.plan_runs} seeds per map (robot radius 0.3 m, 5 s)\n\n" + _table(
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
                 ["mapping, one completed image", f"{rt['mapping_s_per_completed_image'] * 1e3:.0f} ms"]]
        g = rt["lockstep_graph"]
        rows += [["lockstep graph (completed, 3 cameras)", f"{g['graph_frames_per_s']:.2f} frames/s against {g['offline_frames_per_s']:.2f} "
                  f"offline ({g['graph_over_offline']:.2f}x), {100 * (g['share_outside_core'] or 0):.1f} % of core CPU outside the core"]]
        parts.append("## Runtime (this machine, measured in this run)\n\n" + _table(["what", "measured"], rows))
    parts.append("## Figures\n\n" + "\n".join(f"- `{f.name}`" for f in figures))
    parts.append("## Commands (in order; each one's log is in `" + str(args.work / "logs") + "`)\n\n"
                 + "\n".join(f"    {c}" for c in results["commands"]))
    return "\n\n".join(parts) + "\n"
