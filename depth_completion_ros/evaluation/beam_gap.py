"""`dcr beam-gap`: where the free space of 16 beams falls short of 64, against time and distance.

The same scans go into two maps, all 64 rings and every fourth ring (the paper's sparse lidar), at
the 5 Hz the paper integrates. Along the way it records each map's free volume by distance from
the path travelled so far (0-10, 10-20, 20-50 m), with the distance travelled. The scans come from
the simulator (any rig, seed, speed and duration, rendered on the fly: no bag, no cameras) or
from a real KITTI raw drive with its lidar poses, so the two can be compared on the same motion.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..results import write_json

BANDS_M = (0.0, 10.0, 20.0, 50.0)
VOXEL_M = 0.065  # MapConfig's default resolution
INPUTS = {"raw16": 4, "raw64": 1}  # input: keep every n-th ring


def register(sub: argparse._SubParsersAction):
    p = sub.add_parser("beam-gap", help="free space of 16 against 64 beams over time and by distance, on simulated "
                                        "or real KITTI scans")
    source = p.add_mutually_exclusive_group()
    source.add_argument("--rig", default="ncd", help="simulated rig: ncd | maths3cam | kitti (default ncd)")
    source.add_argument("--kitti-raw", type=Path, help="a real KITTI raw drive (the sample's layout or *_sync)")
    p.add_argument("--poses", type=Path, help="with --kitti-raw: lidar poses CSV (default: the drive's own)")
    p.add_argument("--seed", type=int, default=0, help="simulated world and trajectory")
    p.add_argument("--style", help="simulated world style: campus | park | street (default: the rig's)")
    p.add_argument("--duration", type=float, default=12.0, help="seconds of the simulated sequence")
    p.add_argument("--speed", type=float, help="simulated platform speed in m/s (default: the rig's)")
    p.add_argument("--still", action="store_true", help="no bob and no wobble on the simulated platform")
    p.add_argument("--every", type=int, default=2, help="integrate every n-th scan of the 10 Hz lidar (2: 5 Hz)")
    p.add_argument("--voxel", type=float, default=VOXEL_M, help="map resolution in metres")
    p.add_argument("--checkpoints", type=int, default=12, help="how many times along the way to measure (and at the end)")
    p.add_argument("--json", type=Path, help="write the curves here")
    p.add_argument("--plot", type=Path, help="draw the curves (free volume per band against time) here")
    p.set_defaults(func=_beam_gap)


def free_volume_by_distance(occ_map, positions: np.ndarray, edges=BANDS_M) -> np.ndarray:
    """Free m^3 of the map in each band [edges[i], edges[i+1]) of distance from the nearest position.

    Leaves larger than a voxel block are tiled into blocks first (8 voxels a side), so a big free
    node is split across the bands it spans to within half a block's diagonal.
    """
    from scipy.spatial import cKDTree

    from ..mapping.kernels import BLOCK_SCALE
    from ..mapping.octree import finest_voxels

    centres, sizes, log_odds = occ_map.leaves()
    free = log_odds < 0
    centres, sizes = centres[free], sizes[free]
    block = occ_map.config.resolution * (1 << BLOCK_SCALE)
    big = sizes > block
    tiles = np.concatenate([np.empty((0, 3)), *finest_voxels(centres[big], sizes[big], block)])
    points = np.concatenate([centres[~big], tiles])
    volume = np.concatenate([sizes[~big] ** 3, np.full(len(tiles), block ** 3)])
    distance = cKDTree(positions).query(points)[0]
    band = np.digitize(distance, edges) - 1
    inside = (band >= 0) & (band < len(edges) - 1)
    return np.bincount(band[inside], weights=volume[inside], minlength=len(edges) - 1)


def simulated_scans(rig_name: str, seed: int, duration: float, speed: float | None, still: bool, every: int,
                    style: str | None = None):
    """(lidar, frame count, (range image, T_world_lidar) per frame) of a simulated sequence, every
    `every`-th 10 Hz scan, with the bag's noise and dropouts."""
    from ..sim.rigs import get_rig
    from ..sim.sequence import LIDAR_HZ, Sequence

    rig = get_rig(rig_name)
    platform = rig.platform
    if speed is not None:
        platform = replace(platform, speed=(speed, speed))
    if still:
        platform = replace(platform, bob=0.0, tilt_deg=0.0)
    seq = Sequence(replace(rig, platform=platform), seed, duration, style)
    stamps = seq.stamps(LIDAR_HZ)[::every]

    def frames():
        for stamp in stamps:
            yield seq.lidar_scan(stamp)["range"], seq.trajectory.at(stamp)

    return rig.lidar, len(stamps), frames()


def kitti_scans(raw: Path, poses: Path | None, every: int):
    """(lidar, frame count, (range image, T_world_lidar) per frame) of a real KITTI drive, every
    `every`-th frame."""
    from ..recordings.kitti_raw import KittiDrive
    from ..sensors import HDL_64E, range_image_from_points, rings_from_scan_order

    drive = KittiDrive(raw)
    T = drive.lidar_poses(poses)
    frames_idx = range(0, len(drive), every)

    def frames():
        for i in frames_idx:
            points = drive.scan(i)[:, :3].astype(np.float64)
            yield range_image_from_points(points, HDL_64E, rings_from_scan_order(points, HDL_64E.rings)), T[i]

    return HDL_64E, len(frames_idx), frames()


def beam_gap(lidar, n_frames: int, frames, voxel: float, checkpoints: int = 12, edges=BANDS_M) -> dict:
    """Integrate each frame into one map per input; record free volume per band after the first
    frame, at `checkpoints` evenly spaced frames and after the last."""
    from tqdm import tqdm

    from ..mapping import MapConfig, OccupancyMap
    from ..sensors import beam_mask

    maps = {name: OccupancyMap(MapConfig(resolution=voxel)) for name in INPUTS}
    masks = {name: beam_mask(np.arange(lidar.rings), keep_every=k)[:, None] for name, k in INPUTS.items()}
    curves = {name: [] for name in INPUTS}
    measured_at = set(np.linspace(0, n_frames - 1, checkpoints + 1).round().astype(int).tolist()) | {0}
    positions, travelled, scans_at, travelled_at = [], 0.0, [], []
    for i, (ranges, T) in enumerate(tqdm(frames, total=n_frames, desc="beam gap", unit="scan")):
        if positions:
            travelled += float(np.linalg.norm(T[:3, 3] - positions[-1]))
        positions.append(T[:3, 3])
        for name, occ_map in maps.items():
            occ_map.integrate_scan(np.where(masks[name], ranges, 0.0), lidar, T)
        if i in measured_at:
            scans_at.append(i + 1)
            travelled_at.append(travelled)
            for name, occ_map in maps.items():
                curves[name].append(free_volume_by_distance(occ_map, np.array(positions), edges).tolist())
    final = {name: np.array(curves[name][-1]) for name in INPUTS}
    return {
        "bands_m": list(edges), "scans": len(positions), "scans_at": scans_at, "travelled_m": travelled_at,
        "free_m3": curves,
        "final_free_m3": {name: final[name].tolist() for name in INPUTS},
        "final_ratio_raw64_over_raw16": (final["raw64"].sum() / max(final["raw16"].sum(), 1e-9)),
        "final_ratio_per_band": (final["raw64"] / np.maximum(final["raw16"], 1e-9)).tolist(),
        "first_scan_ratio": float(np.sum(curves["raw64"][0]) / max(np.sum(curves["raw16"][0]), 1e-9)),
    }


def plot_beam_gap(result: dict, title: str, path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    edges = result["bands_m"]
    fig, axes = plt.subplots(1, len(edges) - 1, figsize=(4.2 * (len(edges) - 1), 3.4), sharex=True)
    x = np.array(result["travelled_m"])
    for b, ax in enumerate(np.atleast_1d(axes)):
        for name, style in (("raw64", "-"), ("raw16", "--")):
            ax.plot(x, [row[b] for row in result["free_m3"][name]], style, label=name)
        ax.set_title(f"{edges[b]:g}-{edges[b + 1]:g} m from the path")
        ax.set_xlabel("distance travelled (m)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("free volume (m$^3$)")
    np.atleast_1d(axes)[0].legend()
    fig.suptitle(f"{title}: raw64 / raw16 = {result['final_ratio_raw64_over_raw16']:.2f} after "
                 f"{result['scans']} scans, {result['travelled_m'][-1]:.1f} m")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _beam_gap(args) -> int:
    if args.every < 1:
        raise ValueError(f"--every must be at least 1, got {args.every}")
    if args.kitti_raw:
        lidar, n, frames = kitti_scans(args.kitti_raw, args.poses, args.every)
        title = f"KITTI {args.kitti_raw.name}"
    else:
        from ..sim.rigs import get_rig

        style = args.style or get_rig(args.rig).world_style
        lidar, n, frames = simulated_scans(args.rig, args.seed, args.duration, args.speed, args.still, args.every, style)
        title = f"simulated {args.rig}, {style} seed {args.seed}" + (f", {args.speed:g} m/s" if args.speed is not None else "")
    result = beam_gap(lidar, n, frames, args.voxel, args.checkpoints)
    result["source"] = title
    bands = result["bands_m"]
    print(f"{title}: {result['scans']} scans over {result['travelled_m'][-1]:.1f} m")
    print(f"{'band':>10} {'raw16 m^3':>10} {'raw64 m^3':>10} {'64/16':>6}")
    for b in range(len(bands) - 1):
        f16, f64 = result["final_free_m3"]["raw16"][b], result["final_free_m3"]["raw64"][b]
        print(f"{bands[b]:>4g}-{bands[b + 1]:<4g} m {f16:10.0f} {f64:10.0f} {f64 / max(f16, 1e-9):6.2f}")
    print(f"all: raw64 / raw16 = {result['final_ratio_raw64_over_raw16']:.2f} (after the first scan "
          f"{result['first_scan_ratio']:.2f})")
    if args.json:
        write_json(args.json, result)
    if args.plot:
        plot_beam_gap(result, title, args.plot)
    return 0
