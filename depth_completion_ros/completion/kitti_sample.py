"""The real KITTI raw sample (forty HDL-64E scans + left colour camera) as completion frames.

Held-out evaluation on real data: the sparse input is every 4th ring of the scan (a 16-beam
lidar), the ground truth is the projection of the remaining rings. Frames have the same
`frame(i)` interface as CompletionDataset.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..recordings.kitti_raw import KittiDrive
from ..sensors import beam_mask, project_to_depth, rings_from_scan_order

KEEP_EVERY = 4
ACCUMULATED_HALF_WINDOW = 5  # 11 scans, as the simulated datasets accumulate
KITTI_DATASET_KEYS = ("image", "sparse16", "depth64", "accumulated")


class KittiSample(KittiDrive):
    """The drive's frames for completion: every 4th ring in, the other 48 held out."""

    def frame(self, i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(grey image uint8, 16-beam sparse depth, held-out 48-beam depth), float32 metres."""
        image = self.grey_image(i)
        points = self.scan(i)[:, :3]
        kept = beam_mask(rings_from_scan_order(points), KEEP_EVERY)
        sparse = project_to_depth(points[kept], self.T_cam_lidar, self.camera)
        held_out = project_to_depth(points[~kept], self.T_cam_lidar, self.camera)
        return image, sparse, held_out


def export_kitti_dataset(raw: Path, out: Path, frames: range, poses_csv: Path | None = None,
                         window: int = ACCUMULATED_HALF_WINDOW) -> Path:
    """A `dcr dataset` directory of real frames for training and choosing on: image, sparse16 (every
    4th ring), depth64 (the other 48 rings of the frame: held-out real returns, never the input) and
    accumulated (those plus every ring of the scans within `window` frames, moved with the poses,
    as NCD's and KITTI's own depth benchmarks accumulate). Only frames inside `frames` are
    accumulated, so a split's targets hold no return of another split's scans."""
    from ..sensors import invert, transform_points

    sample = KittiSample(raw)
    frames = range(frames.start, min(frames.stop, len(sample)))
    if len(frames) == 0:
        raise ValueError(f"no frames of {raw} in the range asked for (it has {len(sample)})")
    out = Path(out)
    if (out / "manifest.json").exists():
        raise ValueError(f"{out} already holds a dataset; remove it or choose another --out")
    poses = sample.lidar_poses(poses_csv)
    shard = out / "shard_000"
    shard.mkdir(parents=True, exist_ok=True)
    shape = (len(frames), *sample.camera.shape)
    arrays = {key: np.lib.format.open_memmap(shard / f"{key}.npy", "w+", np.uint8 if key == "image" else np.float32,
                                             shape) for key in KITTI_DATASET_KEYS}
    world: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # frame -> (its points in the world, kept rings); read once
    for row, i in enumerate(frames):
        neighbours = range(max(frames.start, i - window), min(frames.stop, i + window + 1))
        for j in [j for j in world if j not in neighbours]:
            del world[j]
        for j in neighbours:
            if j not in world:
                points = sample.scan(j)[:, :3]
                world[j] = transform_points(poses[j], points), beam_mask(rings_from_scan_order(points), KEEP_EVERY)
        image, sparse, held_out = sample.frame(i)
        T_cam_world = sample.T_cam_lidar @ invert(poses[i])
        points = [world[j][0][~world[j][1]] if j == i else world[j][0] for j in neighbours]
        arrays["image"][row], arrays["sparse16"][row], arrays["depth64"][row] = image, sparse, held_out
        arrays["accumulated"][row] = project_to_depth(np.vstack(points), T_cam_world, sample.camera)
    for a in arrays.values():
        a.flush()
    manifest = {
        "version": 1, "rig": "kitti", "source": f"real KITTI raw {Path(raw).resolve()}", "frames": [frames.start, frames.stop - 1],
        "camera": {"width": sample.camera.width, "height": sample.camera.height, "K": sample.camera.K.ravel().tolist()},
        "keys": list(KITTI_DATASET_KEYS), "sparse_beams": "every 4th of 64 rings",
        "depth64": "the 48 rings not in the input (held-out real returns)",
        "accumulated_scans": f"this frame's held-out rings and all rings of frames within {window}, inside the range",
        "shards": [{"dir": shard.name, "count": len(frames)}],
    }
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2))
    return out
