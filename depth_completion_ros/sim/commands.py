"""`dcr simulate` and `dcr dataset`."""

from __future__ import annotations

import argparse
from pathlib import Path


def _seeds(text: str) -> list[int]:
    """'1,2,5-8' -> [1, 2, 5, 6, 7, 8]"""
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def register(sub: argparse._SubParsersAction):
    from .rigs import RIGS
    from .sequence import CAMERA_HZ
    from .world import WORLD_STYLES

    p = sub.add_parser("simulate", help="write an NCD-style bag of a procedural world, with exact ground truth")
    p.add_argument("--out", type=Path, required=True, help="bag directory to create, e.g. bags/campus")
    p.add_argument("--rig", choices=sorted(RIGS), default="ncd")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--duration", type=float, default=20.0, help="seconds of data")
    p.add_argument("--format", choices=("mcap", "sqlite3", "ros1"), default="mcap")
    p.add_argument("--style", choices=sorted(WORLD_STYLES), help="world style (default: the rig's)")
    p.add_argument("--survey-radius", type=float, default=50.0, help="survey surfaces within this range of the path (m)")
    p.add_argument("--camera-rate", type=float, default=CAMERA_HZ,
                   help=f"camera frames per second (at most the RealSense's {CAMERA_HZ:g}; the pipeline uses 5)")
    p.add_argument("--no-contact-sheet", action="store_true", help="skip OUT/contact_sheet.png")
    p.set_defaults(func=_simulate)

    p = sub.add_parser("dataset", help="export training samples (image, sparse 16-beam, 64-beam, dense, accumulated)")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--rig", choices=sorted(RIGS), default="ncd")
    p.add_argument("--seeds", type=_seeds, required=True, help="e.g. 1-8 or 1,3,5")
    p.add_argument("--samples", type=int, required=True, help="total samples, split evenly over the seeds")
    p.add_argument("--style", choices=sorted(WORLD_STYLES), help="world style (default: the rig's)")
    p.set_defaults(func=_dataset)

    p = sub.add_parser("bench-sim", help="time one simulated frame: a lidar scan plus every camera's image and dense depth")
    p.add_argument("--rig", choices=sorted(RIGS), default="maths3cam")
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(func=_bench_sim)


def _simulate(args) -> int:
    from ..bagio.contact_sheet import write_contact_sheet
    from ..sensors.calibration import load_calibration
    from .rigs import get_rig
    from .simulate import simulate

    if args.duration <= 0:
        raise ValueError(f"--duration must be positive, got {args.duration}")
    bag = simulate(args.out, get_rig(args.rig), args.seed, args.duration, args.format, args.style, args.survey_radius,
                   args.camera_rate)
    print(f"wrote {bag} and {args.out / 'ground_truth'}")
    if not args.no_contact_sheet:
        png = write_contact_sheet(bag, load_calibration(args.out / "ground_truth"), args.out / "contact_sheet.png")
        print(f"wrote {png}")
    return 0


def _dataset(args) -> int:
    from .dataset import export_dataset
    from .rigs import get_rig

    out = export_dataset(args.out, get_rig(args.rig), args.seeds, args.samples, args.style)
    print(f"wrote {out / 'manifest.json'}")
    return 0


FRAME_TARGET_S = 1.5  # issue target on 2 cores: lidar scan + three camera images with dense depth


def _bench_sim(args) -> int:
    import time

    import numpy as np

    from .rigs import get_rig
    from .sequence import LIDAR_HZ, Sequence

    rig = get_rig(args.rig)
    seq = Sequence(rig, args.seed, args.frames / LIDAR_HZ + 1.0)
    times = {"lidar": [], "cameras": []}
    for stamp in seq.stamps(LIDAR_HZ)[: args.frames]:
        t0 = time.perf_counter()
        seq.lidar_scan(stamp)
        t1 = time.perf_counter()
        for mount in rig.cameras:
            seq.camera_frame(mount, stamp)
        times["lidar"].append(t1 - t0)
        times["cameras"].append(time.perf_counter() - t1)
    frame = np.median(np.add(times["lidar"], times["cameras"]))
    print(f"{rig.name}: lidar {np.median(times['lidar']):.3f} s + {len(rig.cameras)} cameras "
          f"{np.median(times['cameras']):.3f} s = {frame:.3f} s per frame (median of {args.frames}); "
          f"target {FRAME_TARGET_S} s: {FRAME_TARGET_S / frame:.2f}x faster than needed")
    return 0
