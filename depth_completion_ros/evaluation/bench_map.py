"""`dcr bench-map`: our octree against OctoMap on the same simulated scans."""

from __future__ import annotations

import argparse
import time
from dataclasses import astuple, fields
from pathlib import Path

from ..results import write_json


def register(subparsers):
    p = subparsers.add_parser(
        "bench-map",
        help="time and size the occupancy octree against OctoMap on simulated campus scans",
        description="Integrates the same simulated OS1-64 scans (and their 16-beam subsets) into our octree and "
                    "into OctoMap at the same resolution and range, and times completed 848x480 depth images.",
    )
    p.add_argument("--scans", type=int, default=10, help="scans (and depth images) to time our octree on")
    p.add_argument("--octomap-scans", type=int, default=1,
                   help="of those, how many OctoMap integrates (seconds each: it traces every ray)")
    p.add_argument("--seed", type=int, default=0, help="simulated world and trajectory")
    p.add_argument("--map", type=Path, help="also time what the map's consumers do with this saved map (map.npz or "
                                             "a `dcr map` folder): the mapper's map_voxels and the planner's rebuild")
    p.add_argument("--json", type=Path, help="write the results here as JSON")
    p.set_defaults(func=_bench_map)


def consumers(path: Path, robot_radius: float = 0.3) -> dict:
    """What a saved map costs its consumers, as the nodes do it: the mapper copies the map, refreshes
    every node's least and largest log-odds and walks its merged leaves into a map_voxels cloud (DDS
    then sends its one buffer); the planner reads the cloud back and builds its collision checker; a
    viewer such as RViz gets the occupied leaves as occupied_cells_vis_array markers. And 10,000
    robot-sized box queries ("known free?") around free leaves, on the tree. Wall seconds of each (the
    best of three), and the leaf counts."""
    import numpy as np

    from ..mapping.kernels import ROOT_SCALE
    from ..mapping.octree import OccupancyMap
    from ..msgs import RclpyTypes, cloud_to_leaves
    from ..msgs.map_voxels import records_to_cloud
    from ..msgs.markers import leaves_to_markers
    from ..planning.safe_space import SafeSpace

    occ_map = OccupancyMap.load(path / "map.npz" if path.is_dir() else path)
    types = RclpyTypes()
    timings: dict[str, list[float]] = {}

    def timed(name, fn):
        t0 = time.perf_counter()
        out = fn()
        timings.setdefault(name, []).append(time.perf_counter() - t0)
        return out

    for _ in range(3):
        snapshot = timed("copy_s", occ_map.copy)
        timed("subtree_bounds_s", snapshot.subtree_bounds)
        rows = timed("merged_leaves_s", lambda: snapshot.leaf_records(merge_free=True))
        cloud = timed("cloud_s", lambda: records_to_cloud(rows, "map", 0, types))
        received = timed("read_cloud_s", lambda: cloud_to_leaves(cloud))
        space = timed("checker_s", lambda: SafeSpace(*received, float(received[1].min()), robot_radius))
        occupied = rows[:, 4] > 0
        timed("markers_s", lambda: leaves_to_markers(rows[occupied, :3], rows[occupied, 3], occ_map.config.resolution,
                                                     ROOT_SCALE, "map", 0))
    free = np.flatnonzero(rows[:, 4] < 0)  # a planner asks about boxes around free space
    picked = np.random.default_rng(0).choice(free, min(10_000, len(free)), replace=False)
    centres = rows[picked, :3].astype(np.float64)
    lo, hi = centres - robot_radius, centres + robot_radius
    for _ in range(3):
        box_high = timed("box_queries_s", lambda: snapshot.box_bounds(lo, hi))[1]
    best = {name: float(min(values)) for name, values in timings.items()}
    stored = occ_map.leaves()
    result = {"leaves": len(stored[1]), "finest_leaves": int(np.sum(stored[1] <= occ_map.config.resolution * 1.001)),
              "merged_leaves": len(rows), "occupied_leaves": int(occupied.sum()),
              "map_voxels_mb": len(cloud.data) / 1e6, "safe_cells": space.safe_cells,
              "memory_mb": occ_map.memory_bytes() / 1e6, **best,
              "boxes_known_free": float(np.mean(box_high < 0)),
              "map_voxels_s": best["copy_s"] + best["subtree_bounds_s"] + best["merged_leaves_s"] + best["cloud_s"],
              "planner_rebuild_s": best["read_cloud_s"] + best["checker_s"]}
    print(f"map {path}: {result['leaves']} leaves ({result['finest_leaves']} finest), {result['merged_leaves']} merged, "
          f"{result['memory_mb']:.1f} MB; map_voxels {result['map_voxels_mb']:.1f} MB in {result['map_voxels_s']:.2f} s "
          f"(copy {best['copy_s']:.3f}, node bounds {best['subtree_bounds_s']:.3f}, leaves {best['merged_leaves_s']:.2f}, "
          f"cloud {best['cloud_s']:.2f}); planner rebuild {result['planner_rebuild_s']:.2f} s ({result['safe_cells']} safe "
          f"cells, robot radius {robot_radius} m); {len(lo)} box queries {best['box_queries_s'] * 1e3:.1f} ms "
          f"({100 * result['boxes_known_free']:.0f} % known free); occupied_cells_vis_array of its "
          f"{result['occupied_leaves']} occupied leaves {best['markers_s']:.2f} s")
    return result


def _bench_map(args: argparse.Namespace) -> int:
    import numpy as np
    import octomap

    from ..pipeline import LIDAR_RATE_HZ
    from ..sensors import beam_mask, points_from_range_image, transform_points
    from ..sim.render import render_range_image
    from ..sim.rigs import get_rig
    from ..sim.sequence import Sequence
    from ..mapping.config import MapConfig
    from ..mapping.octree import IntegrationStats, OccupancyMap
    from ..mapping.sensor_model import linear_sigma

    if args.scans < 1 or not 1 <= args.octomap_scans <= args.scans:
        raise ValueError("need --scans >= 1 and 1 <= --octomap-scans <= --scans")
    config = MapConfig()
    seq = Sequence(get_rig("ncd"), args.seed, args.scans / LIDAR_RATE_HZ + 0.5)
    lidar, mount = seq.rig.lidar, seq.rig.cameras[0]
    stamps = seq.stamps(LIDAR_RATE_HZ)[: args.scans]
    poses = [seq.trajectory.at(s) for s in stamps]
    scans = [render_range_image(seq.raycaster, T, lidar) for T in poses]
    sparse = beam_mask(np.arange(lidar.rings), keep_every=4)[:, None]
    modes = {"scan64": scans, "scan16": [np.where(sparse, r, 0.0) for r in scans]}

    warm = OccupancyMap(config)  # compile (or load the cached) kernels before timing anything
    warm.integrate_scan(scans[0], lidar, poses[0])
    frames = [seq.camera_frame(mount, s)[1] for s in stamps]
    warm.integrate_depth(frames[0], linear_sigma(frames[0], config), mount.camera, poses[0] @ mount.T_lidar_cam)

    results = {}
    for mode, ranges in modes.items():
        ours = OccupancyMap(config)
        elapsed, cpu, phases = [], [], []
        for r, T in zip(ranges, poses):
            t0, c0 = time.perf_counter(), time.process_time()
            ours.integrate_scan(r, lidar, T)
            elapsed.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
            phases.append(astuple(ours.last_integration))
        phases = dict(zip((f.name for f in fields(IntegrationStats)), np.mean(phases, axis=0)))
        same = OccupancyMap(config)  # exactly the scans OctoMap gets, for memory and free space
        for r, T in zip(ranges[: args.octomap_scans], poses):
            same.integrate_scan(r, lidar, T)
        memory, free = same.memory_bytes(), same.free_volume()
        tree = octomap.OcTree(config.resolution)
        octo_elapsed = []
        for r, T in zip(ranges[: args.octomap_scans], poses):
            ok = np.isfinite(r) & (r >= lidar.min_range) & (r <= config.max_range)
            points = transform_points(T, points_from_range_image(np.where(ok, r, 0.0), lidar)[ok].astype(np.float64))
            t0 = time.perf_counter()
            tree.insertPointCloud(points, T[:3, 3].astype(np.float64), maxrange=config.max_range)
            octo_elapsed.append(time.perf_counter() - t0)
        free_leaves = np.array([(*leaf.getCoordinate(), leaf.getSize()) for leaf in tree.begin_leafs()
                                if not tree.isNodeOccupied(leaf)]).reshape(-1, 4)
        octo_volume = free_leaves[:, 3] ** 3
        octo_free = float(octo_volume.sum())
        shared = float(octo_volume[same.classify(free_leaves[:, :3]) == -1].sum())
        results.update({
            f"{mode}_s": float(np.mean(elapsed)),
            f"{mode}_cpu_s": float(np.mean(cpu)),  # all threads: what the scan costs on a busy machine
            f"{mode}_octomap_s": float(np.mean(octo_elapsed)),
            f"{mode}_speedup": float(np.mean(octo_elapsed) / np.mean(elapsed)),
            f"{mode}_memory_mb": memory / 1e6,
            f"{mode}_octomap_memory_mb": tree.memoryUsage() / 1e6,
            f"{mode}_free_volume_m3": free,
            f"{mode}_octomap_free_volume_m3": octo_free,
            f"{mode}_free_volume_ratio": free / octo_free,
            f"{mode}_octomap_free_also_ours": shared / octo_free,
            **{f"{mode}_{name}": float(value) for name, value in phases.items()},
        })
        r = {k[len(mode) + 1:]: v for k, v in results.items() if k.startswith(mode)}
        print(f"{mode}: ours {r['s']:.3f} s/scan ({r['cpu_s']:.3f} s CPU), OctoMap {r['octomap_s']:.2f} s/scan "
              f"(x{r['speedup']:.0f}); after {args.octomap_scans} scan(s): memory {r['memory_mb']:.1f} MB vs "
              f"{r['octomap_memory_mb']:.1f} MB, free {free:.0f} m^3 vs {octo_free:.0f} m^3 (ratio "
              f"{r['free_volume_ratio']:.2f}; {100 * r['octomap_free_also_ours']:.0f}% of OctoMap's free space is free "
              f"in ours)")
        print(f"  per scan: carve {1e3 * r['carve_s']:.1f} ms, cell updates {1e3 * r['update_s']:.1f} ms, release "
              f"{1e3 * r['release_s']:.1f} ms; {r['blocks']:.0f} blocks listed, {r['cells_tested'] / 1e6:.2f} M cells "
              f"tested, {r['cells_updated'] / 1e6:.2f} M updated")
    fixed = (results["scan16_carve_s"] + results["scan16_release_s"]) / results["scan64_s"]
    results["scan16_to_scan64"] = results["scan16_s"] / results["scan64_s"]
    print(f"a 16-beam scan costs {results['scan16_to_scan64']:.2f} of a 64-beam one and updates "
          f"{results['scan16_cells_updated'] / results['scan64_cells_updated']:.2f} of its cells; its carve and "
          f"release alone cost {fixed:.2f} of a 64-beam scan")

    ours = OccupancyMap(config)
    elapsed, cpu = [], []
    for depth, T in zip(frames, poses):
        sigma = linear_sigma(depth, config)  # a completed image: dense depth with a per-pixel sigma
        t0, c0 = time.perf_counter(), time.process_time()
        ours.integrate_depth(depth, sigma, mount.camera, T @ mount.T_lidar_cam)
        elapsed.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    results["depth_image_s"] = float(np.mean(elapsed))
    results["depth_image_cpu_s"] = float(np.mean(cpu))
    print(f"depth image {mount.camera.width}x{mount.camera.height}: ours {results['depth_image_s']:.3f} s/image "
          f"({results['depth_image_cpu_s']:.3f} s CPU)")
    results["memory_mb"] = results["scan64_memory_mb"]
    results["octomap_memory_mb"] = results["scan64_octomap_memory_mb"]
    results["free_volume_ratio"] = results["scan64_free_volume_ratio"]
    if args.map:
        results["consumers"] = consumers(args.map)
    results.update(scans=args.scans, octomap_scans=args.octomap_scans, seed=args.seed,
                   resolution=config.resolution, max_range=config.max_range, threads=config.threads)
    if args.json:
        write_json(args.json, results)
    return 0
