"""`dcr import-kitti` (a real KITTI raw drive as a bag the whole package reads like a simulated one) and
`dcr dataset-kitti` (its frames as a training and evaluation dataset with real ground truth)."""

from __future__ import annotations

import argparse
from pathlib import Path

from .writer import BAG_FORMATS


def _frames(text: str) -> range:
    lo, _, hi = text.partition("-")
    try:
        return range(int(lo), int(hi or lo) + 1)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected frames like 20-39, got {text!r}") from None


def register(sub: argparse._SubParsersAction):
    p = sub.add_parser("import-kitti", help="write a KITTI raw drive (velodyne_points, image_02, calibration) as a bag",
                       description="Writes the drive with the topics and types of the simulated kitti rig: a "
                                   "ring-tagged PointCloud2 (x, y, z, intensity, ring), mono8 Image and CameraInfo "
                                   "of image_02, and Odometry of the lidar from a poses file or OXTS, plus ground_truth/ "
                                   "(calibration.yaml, registered_poses.csv), at the drive's timestamps (else 10 Hz).")
    p.add_argument("--raw", type=Path, required=True,
                   help="drive directory: the sample's layout (calib.yaml, image_02/, velodyne_points/) or KITTI's "
                        "own (a *_sync folder: image_02/data/, velodyne_points/data/ and timestamps.txt, oxts/data/, "
                        "calib_*.txt beside it or in the date folder)")
    p.add_argument("--out", type=Path, required=True, help="bag directory to create, e.g. bags/kitti_real")
    p.add_argument("--poses", type=Path,
                   help="lidar poses: frame,x,y,z,qx,qy,qz,qw rows or an NCD registered_poses.csv "
                        "(default RAW/poses_kissicp.csv, else the drive's OXTS)")
    p.add_argument("--frames", type=_frames, help="first-last frame to import, e.g. 20-39 (default all)")
    p.add_argument("--format", default="mcap", choices=BAG_FORMATS)
    p.set_defaults(func=_import_kitti)

    p = sub.add_parser(
        "dataset-kitti", help="export real KITTI frames as a dataset (16 rings in; held-out and accumulated real truth)",
        description="Writes image, sparse16, depth64 (the 48 held-out rings) and accumulated (those plus the scans "
        "within 5 frames, moved with the poses) for the frames asked for, for `dcr train --gt accumulated` and "
        "`dcr eval-depth --gt depth64`. Accumulation stays inside the range, so splits share no returns.",
    )
    p.add_argument("--raw", type=Path, required=True, help="KITTI drive directory (calib.yaml, image_02/, velodyne_points/)")
    p.add_argument("--frames", type=_frames, required=True, help="first-last frame, e.g. 0-19")
    p.add_argument("--poses", type=Path, help="lidar poses (default RAW/poses_kissicp.csv, else the drive's OXTS)")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=_dataset_kitti)


def _import_kitti(args) -> int:
    from .kitti import import_kitti

    print(f"wrote {import_kitti(args.raw, args.out, args.poses, args.format, args.frames)}")
    return 0


def _dataset_kitti(args) -> int:
    from ..completion.kitti_sample import export_kitti_dataset

    out = export_kitti_dataset(args.raw, args.out, args.frames, args.poses)
    print(f"wrote {out / 'manifest.json'}")
    return 0
