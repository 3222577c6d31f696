"""`dcr map` and `dcr eval-map`: the paper's offline reconstruction experiments."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..results import write_json


def register(sub: argparse._SubParsersAction):
    p = sub.add_parser("map", help="build an occupancy map from a bag offline (lidar at 5 Hz, completed depth)")
    p.add_argument("--bag", type=Path, required=True, help="bag directory (with ground_truth/ beside the bag files)")
    p.add_argument("--input", choices=("raw16", "raw64", "completed"), default="completed")
    p.add_argument("--cameras", default="front", help="front | left | right | all")
    p.add_argument("--model", default="default", help="checkpoint, default, kitti, or a baseline: linear, ipbasic, prior")
    p.add_argument("--rho", type=float, default=2.0, help="reject completed pixels with sigma > rho * sigma(d)")
    p.add_argument("--calibration", type=Path, help="calibration.yaml (default BAG/ground_truth)")
    p.add_argument("--until", type=float, help="integrate only the first UNTIL seconds of scans (the map so far)")
    p.add_argument("--backend", default="auto", choices=("auto", "torch", "onnxruntime", "openvino"),
                   help="network runtime (auto: the fastest measured here that matches torch)")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=_map)

    p = sub.add_parser("eval-map", help="score a map against simulated ground truth (accuracy, completeness, free space)")
    p.add_argument("--map", type=Path, required=True, help="directory written by `dcr map` (holds map.npz)")
    p.add_argument("--gt", type=Path, required=True, help="BAG/ground_truth of the simulated bag")
    p.add_argument("--json", type=Path, help="write the metrics here")
    p.set_defaults(func=_eval_map)


def _map(args) -> int:
    from .mapping_run import build_map

    summary = build_map(args.bag, args.out, args.input, args.cameras, args.model, args.rho, args.calibration,
                        until_s=args.until, backend=args.backend)
    print(json.dumps({k: summary[k] for k in ("scans", "camera_frames", "free_volume_m3", "occupied_volume_m3", "memory_mb")}))
    print(f"wrote {args.out}/map.npz, mesh.ply, summary.json")
    return 0


def _eval_map(args) -> int:
    from ..mapping import OccupancyMap
    from .map_metrics import evaluate_map

    path = args.map / "map.npz" if args.map.is_dir() else args.map
    metrics = evaluate_map(OccupancyMap.load(path), args.gt)
    print(" ".join(f"{k}={v:.4g}" for k, v in metrics.items()))
    if args.json:
        print(f"wrote {write_json(args.json, metrics)}")
    return 0
