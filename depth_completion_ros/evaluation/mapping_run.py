"""`dcr map`: run the reconstruction pipeline offline over a bag (no DDS), as the paper's experiments."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ..bagio.frames import read_odometry, scan_frames
from ..recordings.poses import read_poses_csv
from ..results import write_json
from ..mapping import MapConfig, OccupancyMap
from ..mapping.sensor_model import linear_sigma
from ..pipeline import LIDAR_RATE_HZ, PipelineConfig, ReconstructionPipeline
from ..sensors.calibration import load_calibration

SCAN_RATE_HZ = 10.0  # the Ouster and Velodyne spin rate of NCD, KITTI and the simulator


def build_map(bag: Path, out: Path, input_kind: str, cameras: str = "front", model: str = "default",
              rho: float = 2.0, calibration: Path | None = None, map_config: MapConfig | None = None,
              until_s: float | None = None, backend: str = "auto", poses: Path | None = None,
              fuse_untrusted: bool = False) -> dict:
    """Integrate every selected frame of `bag` (up to `until_s` seconds after its first scan) and write
    OUT/map.npz, OUT/mesh.ply and OUT/summary.json. Lidar poses come from the bag's odometry topic,
    or from `poses`, an NCD registered_poses.csv (the real Newer College bags carry no odometry)."""
    bag = Path(bag)
    calib = load_calibration(calibration or bag / "ground_truth")
    selected = calib.cameras if cameras == "all" else [c for c in calib.cameras if c.name == cameras]
    if not selected:
        raise ValueError(f"no camera {cameras!r} in the calibration (have {[c.name for c in calib.cameras]})")
    config = PipelineConfig(input=input_kind, fuse_untrusted=fuse_untrusted)
    completer, gate = None, None
    if config.completes:
        from ..completion.inference import make_completer, use_inference_threads

        use_inference_threads()  # as the completion node: the same runtime, so lockstep builds this map
        completer = make_completer(model, backend=backend)
    occupancy = OccupancyMap(map_config or MapConfig(rejection_ratio=rho))
    if config.completes:
        from ..completion.calibration import BandStats

        gate = BandStats(occupancy.config.rejection_ratio, occupancy.config.max_range,
                         sigma_model=lambda d: linear_sigma(d, occupancy.config))
    pipeline = ReconstructionPipeline(occupancy, calib.lidar, config, completer)
    trajectory = read_poses_csv(poses) if poses else read_odometry(bag, calib.odometry_topic)
    camera_topics = {c.name: (c.image_topic, c.info_topic) for c in selected} if config.completes else {}
    projected = [(c.camera, c.T_lidar_cam) for c in selected] if config.projects_scan else []
    extrinsics = {c.name: c.T_lidar_cam for c in selected}
    every = max(1, round(SCAN_RATE_HZ / LIDAR_RATE_HZ))
    timings = {"scan_s": [], "completion_s": [], "fusion_s": [], "camera_frames": 0}
    frames = 0
    first_ns = None
    loop_start = time.perf_counter()
    for frame in tqdm(scan_frames(bag, calib.lidar_topic, camera_topics, every), desc=f"map {input_kind}", unit="scan"):
        first_ns = frame.stamp_ns if first_ns is None else first_ns
        if until_s is not None and frame.stamp_ns - first_ns > until_s * 1e9:
            break
        if not trajectory.covers(frame.stamp_ns):
            continue
        T_world_lidar = trajectory.at(frame.stamp_ns)
        t0 = time.perf_counter()
        pipeline.integrate_scan(frame.xyz, frame.rings, T_world_lidar, projected)
        timings["scan_s"].append(time.perf_counter() - t0)
        timings["camera_frames"] += len(projected)
        views = [(image, camera, trajectory.at(stamp) @ extrinsics[name])
                 for name, (stamp, image, camera) in frame.images.items() if trajectory.covers(stamp)]
        if views:
            t0 = time.perf_counter()
            completed = pipeline.complete_views(views, frame.xyz, frame.rings, T_world_lidar)
            t1 = time.perf_counter()
            for (_, camera, T_world_cam), (_, depth, sigma) in zip(views, completed):
                pipeline.fuse_completion(depth, sigma, camera, T_world_cam)
                gate.add(depth, sigma)
            timings["completion_s"].append((t1 - t0) / len(views))
            timings["fusion_s"].append((time.perf_counter() - t1) / len(views))
            timings["camera_frames"] += len(views)
        frames += 1
    loop_s = time.perf_counter() - loop_start
    if frames == 0:
        raise ValueError(f"{bag}: no scans inside the pose trajectory")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    occupancy.save(out / "map.npz")
    occupancy.write_mesh(out / "mesh.ply")
    summary = {
        "bag": str(bag), "poses": str(poses) if poses else calib.odometry_topic, "input": input_kind, "cameras": [c.name for c in selected] if pipeline.uses_cameras else [],
        "model": model if config.completes else None,
        "runtime": getattr(completer, "chosen", None), "rho": rho, "fuse_untrusted": fuse_untrusted, "until_s": until_s, "scans": frames,
        "camera_frames": timings["camera_frames"], "loop_s": loop_s,
        "mean_scan_s": float(np.mean(timings["scan_s"])),
        **{f"mean_{step}_s": float(np.mean(timings[f"{step}_s"])) if timings[f"{step}_s"] else None
           for step in ("completion", "fusion")},
        "free_volume_m3": occupancy.free_volume(), "occupied_volume_m3": occupancy.occupied_volume(),
        "memory_mb": occupancy.memory_bytes() / 2**20, "map_config": occupancy.config.to_dict(),
        "completed_pixels_by_band": gate.result() if gate else None,
    }
    write_json(out / "summary.json", summary)
    return summary
