"""`dcr dataset`: training samples from simulated sequences, in memory-mappable shards.

Each sample: grey image, sparse 16-beam depth (every 4th ring, the paper's sparse lidar),
64-beam depth, exact dense depth (sky = 256 m) and the accumulated ground truth NCD and KITTI use
(11 consecutive 64-beam scans projected into the frame).
"""

from __future__ import annotations

import json
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from numpy.lib.format import open_memmap
from tqdm import tqdm

from ..machine import in_order, usable_cpus
from ..sensors.lidar import beam_mask
from ..sensors.projection import project_to_depth
from ..sensors.se3 import invert
from .rigs import Rig
from .sequence import LIDAR_HZ, START_NS, Sequence

DATASET_VERSION = 1
KEYS = ("image", "sparse16", "depth64", "dense", "accumulated")
ACCUMULATED_SCANS = 11
SAMPLE_SPACING_S = 0.5
SHARD_SIZE = 64


def _scan_points(seq: Sequence, stamp_ns: int) -> tuple[np.ndarray, np.ndarray]:
    scan = seq.lidar_scan(stamp_ns)
    valid = scan["range"] > 0
    return scan["xyz"][valid], scan["ring"][valid]


def export_dataset(out: Path, rig: Rig, seeds: list[int], samples: int, style: str | None = None) -> Path:
    out = Path(out)
    if (out / "manifest.json").exists():
        raise ValueError(f"{out} already holds a dataset; remove it or choose another --out")
    if samples < 1 or not seeds:
        raise ValueError("need at least one seed and one sample")
    per_seed = np.full(len(seeds), samples // len(seeds))
    per_seed[: samples % len(seeds)] += 1
    camera = rig.cameras[0].camera
    shards, shard, filled = [], None, 0
    half = ACCUMULATED_SCANS // 2
    scan_period = int(1e9 / LIDAR_HZ)
    progress = tqdm(total=samples, desc=f"dataset {rig.name}", unit="sample")
    with ThreadPoolExecutor(usable_cpus()) as pool:  # samples render independently, on every core
        for seed, count in zip(seeds, per_seed):
            duration = (count + 1) * SAMPLE_SPACING_S + 0.1 * ACCUMULATED_SCANS
            seq = Sequence(rig, int(seed), duration, style)
            stamps = [START_NS + int((half * 0.1 + k * SAMPLE_SPACING_S) * 1e9) for k in range(int(count))]
            mounts = [rig.cameras[k % len(rig.cameras)] for k in range(int(count))]
            windows = [range(t - half * scan_period, t + half * scan_period + 1, scan_period) for t in stamps]
            # Each sample renders its camera frame and the scans of its window that no earlier window holds.
            new_scans = [[s for s in w if k == 0 or s > windows[k - 1][-1]] for k, w in enumerate(windows)]

            def render(mount, stamp, scan_stamps):
                return seq.camera_frame(mount, stamp), {s: _scan_points(seq, s) for s in scan_stamps}

            scans: dict[int, tuple] = {}
            rendered = in_order(pool, render, zip(mounts, stamps, new_scans), ahead=2 * usable_cpus())
            for stamp, mount, window, ((image, dense), fresh) in zip(stamps, mounts, windows, rendered):
                if shard is None or filled == SHARD_SIZE:
                    shard = _open_shard(out, len(shards), min(SHARD_SIZE, samples - sum(s["count"] for s in shards)), camera.shape)
                    shards.append({"dir": shard["dir"], "count": 0})
                    filled = 0
                scans = {s: scans[s] if s in scans else fresh[s] for s in window}
                T_cam_world = invert(seq.trajectory.at(stamp) @ mount.T_lidar_cam)
                points, rings = scans[stamp]
                T_cam_lidar = T_cam_world @ seq.trajectory.at(stamp)
                accumulated = np.vstack([
                    (seq.trajectory.at(s)[:3, :3] @ scans[s][0].T).T + seq.trajectory.at(s)[:3, 3] for s in window
                ])
                row = {
                    "image": image,
                    "sparse16": project_to_depth(points[beam_mask(rings, 4)], T_cam_lidar, mount.camera),
                    "depth64": project_to_depth(points, T_cam_lidar, mount.camera),
                    "dense": dense,
                    "accumulated": project_to_depth(accumulated, T_cam_world, mount.camera),
                }
                for key in KEYS:
                    shard["arrays"][key][filled] = row[key]
                filled += 1
                shards[-1]["count"] = filled
                progress.update(1)
    progress.close()
    manifest = {
        "version": DATASET_VERSION, "rig": rig.name, "style": style or rig.world_style,
        "camera": {"width": camera.width, "height": camera.height, "K": camera.K.ravel().tolist()},
        "seeds": [int(s) for s in seeds], "samples": int(samples), "keys": list(KEYS),
        "sparse_beams": f"every 4th of {rig.lidar.rings} rings", "sky_depth_m": 256.0,
        "accumulated_scans": ACCUMULATED_SCANS, "shards": shards,
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2))
    return out


def _open_shard(out: Path, index: int, count: int, shape: tuple) -> dict:
    name = f"shard_{index:03d}"
    (out / name).mkdir(parents=True, exist_ok=True)
    dtypes = {"image": np.uint8}
    arrays = {k: open_memmap(out / name / f"{k}.npy", "w+", dtypes.get(k, np.float32), (count, *shape)) for k in KEYS}
    return {"dir": name, "arrays": arrays}
