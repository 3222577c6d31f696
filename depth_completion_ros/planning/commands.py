"""`dcr plan`: RRT* on a saved map, for a start/goal or a named query of the simulator's ground truth."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..results import write_json


def _xyz(text: str) -> tuple[float, float, float]:
    values = tuple(float(v) for v in text.split(","))
    if len(values) != 3:
        raise argparse.ArgumentTypeError(f"expected x,y,z, got {text!r}")
    return values


def _band(text: str) -> tuple[float, float]:
    values = tuple(float(v) for v in text.split(","))
    if len(values) != 2 or not values[0] < values[1]:
        raise argparse.ArgumentTypeError(f"expected LOW,HIGH with LOW < HIGH, got {text!r}")
    return values


def register(sub: argparse._SubParsersAction):
    p = sub.add_parser("plan", help="plan an RRT* path through the known free space of a saved map",
                       description="OMPL RRT* for a spherical robot that may only enter known free space. Several "
                                   "--runs use seeds SEED, SEED+1, ... on one collision checker and report the "
                                   "success rate.")
    p.add_argument("--map", type=Path, required=True, help="map.npz or the directory `dcr map` wrote")
    p.add_argument("--start", type=_xyz, help="x,y,z in the map frame")
    p.add_argument("--goal", type=_xyz, help="x,y,z in the map frame")
    p.add_argument("--query", help="a named query of --gt's planning_queries.yaml (e.g. passage, courtyard)")
    p.add_argument("--gt", type=Path, help="BAG/ground_truth holding planning_queries.yaml")
    p.add_argument("--robot-radius", type=float, default=0.3, help="metres")
    p.add_argument("--time", type=float, default=5.0, help="RRT* time budget per run, seconds")
    p.add_argument("--iterations", type=int, help="stop after this many iterations (reproducible for a seed)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--runs", type=int, default=1, help="plans with seeds SEED..SEED+RUNS-1")
    p.add_argument("--range", type=float, help="RRT* range (longest edge), metres; default 5%% of the space")
    p.add_argument("--goal-tolerance", type=float, default=0.0, help="move an invalid goal up to this far")
    p.add_argument("--start-tolerance", type=float, default=0.0, help="move an invalid start up to this far")
    p.add_argument("--z-band", type=_band, help="LOW,HIGH: the robot's centre stays within this band of heights "
                                                "from LOW below the lower to HIGH above the higher of start and goal "
                                                "(ground robots), e.g. -0.3,0.5")
    p.add_argument("--resolution", type=float, help="planning cell (a multiple of the map's voxel; default the voxel)")
    p.add_argument("--unknown-is-free", action="store_true", help="treat unknown space as free (for comparison)")
    p.add_argument("--json", type=Path, help="write the result here")
    p.add_argument("--plot", type=Path, help="PNG: top-down view of the robot's height band with the path")
    p.set_defaults(func=_plan)


def _plan(args) -> int:
    import time

    import numpy as np

    from ..mapping import OccupancyMap
    from ..sim.planning_queries import read_query
    from .plot import plot_plan
    from .rrt_star import plan
    from .safe_space import SafeSpace

    if args.query:
        if args.gt is None:
            raise ValueError("--query needs --gt BAG/ground_truth")
        query = read_query(args.gt, args.query)
        start, goal = query["start"], query["goal"]
    elif args.start is None or args.goal is None:
        raise ValueError("give --start and --goal, or --query with --gt")
    else:
        start, goal = np.array(args.start), np.array(args.goal)
    if args.runs < 1:
        raise ValueError(f"--runs must be >= 1, got {args.runs}")
    occ_map = OccupancyMap.load(args.map / "map.npz" if args.map.is_dir() else args.map)
    t0 = time.perf_counter()
    z_range = None if args.z_band is None else (min(start[2], goal[2]) + args.z_band[0],
                                                max(start[2], goal[2]) + args.z_band[1])
    space = SafeSpace.from_map(occ_map, args.robot_radius, resolution=args.resolution,
                               unknown_is_free=args.unknown_is_free, z_range=z_range)
    build_s = time.perf_counter() - t0
    results = []
    for seed in range(args.seed, args.seed + args.runs):
        result = plan(space, start, goal, time_budget=args.time, seed=seed, range_m=args.range,
                      goal_tolerance=args.goal_tolerance, start_tolerance=args.start_tolerance,
                      iterations=args.iterations)
        result.checker_build_s = build_s
        print(f"seed {seed}: {result.outcome}: {result.message}")
        results.append(result)
    first = results[0]
    found = [r for r in results if r.found]
    report = {**first.to_dict(), "query": args.query, "robot_radius": args.robot_radius, "map": str(args.map),
              "runs": len(results), "success_rate": len(found) / len(results),
              "mean_length_m": float(np.mean([r.length_m for r in found])) if found else None,
              "mean_planning_s": float(np.mean([r.planning_s for r in results])),
              "outcomes": [r.outcome for r in results]}
    print(f"checker built in {build_s:.2f} s ({space.safe_cells} of {np.prod(space.shape)} cells safe); "
          f"success {len(found)}/{len(results)}"
          + (f", mean length {report['mean_length_m']:.2f} m" if found else ""))
    if args.json:
        print(f"wrote {write_json(args.json, report)}")
    if args.plot:
        shown = found[0] if found else first
        title = f"{args.query or 'plan'}: {len(found)}/{len(results)} found, r = {args.robot_radius} m ({args.map})"
        print(f"wrote {plot_plan(space, shown, args.plot, title)}")
    return 0 if found else 1
