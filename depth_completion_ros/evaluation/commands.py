"""`dcr map` and `dcr eval-map`: the paper's offline reconstruction experiments."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..pipeline import INPUTS
from ..results import write_json


def register(sub: argparse._SubParsersAction):
    p = sub.add_parser("map", help="build an occupancy map from a bag offline (lidar at 5 Hz, completed depth)")
    p.add_argument("--bag", type=Path, required=True, help="bag directory (with ground_truth/ beside the bag files)")
    p.add_argument("--input", choices=INPUTS, default="completed",
                   help="the robot's 360-degree protocol: raw16, raw64, completed (16 beams + completed depth); the "
                        "paper's camera-view protocol: sparse16, sparse64 (kept returns as sparse depth images), "
                        "completed_only (the completed images alone)")
    p.add_argument("--cameras", default="front", help="front | left | right | all")
    p.add_argument("--model", default="default", help="checkpoint, a bundled model (default, fast, kitti), or a baseline: linear, ipbasic, prior")
    p.add_argument("--rho", type=float, default=2.0, help="reject completed pixels with sigma > rho * sigma(d)")
    p.add_argument("--fuse-untrusted", action="store_true",
                   help="also fuse completed pixels that no kept return above and below brackets, and those on depth "
                        "edges (default: rejected, see pipeline.py)")
    p.add_argument("--calibration", type=Path, help="calibration.yaml (default BAG/ground_truth)")
    p.add_argument("--until", type=float, help="integrate only the first UNTIL seconds of scans (the map so far)")
    p.add_argument("--poses", type=Path, help="NCD registered_poses.csv to take lidar poses from instead of the "
                                              "bag's odometry (the real Newer College bags have none)")
    p.add_argument("--backend", default="auto", choices=("auto", "torch", "onnxruntime", "openvino"),
                   help="network runtime (auto: the fastest measured here that matches torch)")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=_map)

    p = sub.add_parser("eval-map", help="score a map against simulated ground truth (accuracy, completeness, free "
                                        "space) or, for real data, against a reference map of the same drive")
    p.add_argument("--map", type=Path, required=True, help="directory written by `dcr map` (holds map.npz)")
    truth = p.add_mutually_exclusive_group(required=True)
    truth.add_argument("--gt", type=Path, help="BAG/ground_truth of the simulated bag")
    truth.add_argument("--reference", type=Path,
                       help="map directory (or .npz) of the same drive to score free space against, e.g. its raw64 map")
    p.add_argument("--in-view", metavar="CAMERA",
                   help="with --reference: count only what this camera of the map's bag saw (at every pose of "
                        "its ground_truth/registered_poses.csv, within the map's max range)")
    p.add_argument("--json", type=Path, help="write the metrics here")
    p.set_defaults(func=_eval_map)


def _map(args) -> int:
    from .mapping_run import build_map

    summary = build_map(args.bag, args.out, args.input, args.cameras, args.model, args.rho, args.calibration,
                        until_s=args.until, backend=args.backend, poses=args.poses,
                        fuse_untrusted=args.fuse_untrusted)
    print(json.dumps({k: summary[k] for k in ("scans", "camera_frames", "free_volume_m3", "occupied_volume_m3", "memory_mb")}))
    print(f"wrote {args.out}/map.npz, mesh.ply, summary.json")
    return 0


def _camera_views(map_dir: Path, camera: str, max_range: float):
    """inside() of the named camera's views along the drive of the bag a `dcr map` directory was built from."""
    from ..recordings.poses import read_poses_csv
    from ..sensors.calibration import load_calibration
    from .map_metrics import in_camera_views

    summary_path = map_dir / "summary.json"
    if not summary_path.is_file():
        raise FileNotFoundError(f"{summary_path} not found: --in-view needs the map directory `dcr map` wrote")
    gt = Path(json.loads(summary_path.read_text())["bag"]) / "ground_truth"
    cameras = {c.name: c for c in load_calibration(gt).cameras}
    if camera not in cameras:
        raise ValueError(f"no camera {camera!r} in {gt / 'calibration.yaml'} (have {sorted(cameras)})")
    trajectory = read_poses_csv(gt / "registered_poses.csv")
    poses = trajectory.at(trajectory.stamps_ns) @ cameras[camera].T_lidar_cam
    return in_camera_views(cameras[camera].camera, poses, max_range)


def _eval_map(args) -> int:
    from ..mapping import OccupancyMap
    from .map_metrics import compare_to_reference, evaluate_map

    def load(path: Path) -> OccupancyMap:
        return OccupancyMap.load(path / "map.npz" if path.is_dir() else path)

    if args.reference:
        ours = load(args.map)
        inside = _camera_views(args.map, args.in_view, ours.config.max_range) if args.in_view else None
        metrics = compare_to_reference(ours, load(args.reference), inside)
    else:
        metrics = evaluate_map(load(args.map), args.gt)
    print(" ".join(f"{k}={v:.4g}" for k, v in metrics.items()))
    if args.json:
        print(f"wrote {write_json(args.json, metrics)}")
    return 0
