"""Named start/goal queries for the planner, taken from a simulated trajectory.

Every query's start and goal are positions the rig actually passes (at its own height), so both
are free in the world, and each carries the time at which the trajectory reaches it: a bag at
least that long has mapped them. The campus has two:

- `courtyard`: from where the rig starts to the courtyard side of the narrow garden passage, in
  the open;
- `passage`: from there down the narrow passage and round its tight corner into the garden lane,
  the paper's narrow-passage experiment.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from ..sensors.se3 import PoseTrajectory

QUERIES_FILE = "planning_queries.yaml"
PASSAGE_APPROACH_M = 2.5  # start this far on the courtyard side of the passage's entrance
PAST_CORNER_M = 3.0  # goal this far along the lane beyond the passage's tight corner
REACHED_M = 0.4  # the trajectory "passes" a point when it comes this close
SAMPLE_HZ = 20.0


def _first_pass(positions: np.ndarray, times: np.ndarray, point: np.ndarray, after: float) -> float:
    """Time of the closest approach to `point` (xy) on the first pass within REACHED_M after `after`."""
    distance = np.linalg.norm(positions[:, :2] - point, axis=1)
    near = (distance <= REACHED_M) & (times >= after)
    if not near.any():
        raise ValueError(f"the trajectory never comes within {REACHED_M} m of {point.round(2).tolist()}")
    first = int(np.argmax(near))
    last = first + int(np.argmin(near[first:])) if not near[first:].all() else len(near)
    return float(times[first + np.argmin(distance[first:last])])


def campus_queries(route: np.ndarray, trajectory: PoseTrajectory) -> dict:
    """The campus queries for a world's route (make_campus: the route's points 1, 2 and 3 are the
    passage's entrance, its corner and the lane's end)."""
    entrance, corner, lane_end = route[1], route[2], route[3]
    inward = (entrance - corner) / np.linalg.norm(entrance - corner)
    along_lane = (lane_end - corner) / np.linalg.norm(lane_end - corner)
    t0 = trajectory.stamps_ns[0]
    times = np.arange(0.0, (trajectory.stamps_ns[-1] - t0) * 1e-9, 1.0 / SAMPLE_HZ)
    positions = trajectory.at(t0 + np.rint(times * 1e9).astype(np.int64))[:, :3, 3]

    def at(t: float) -> list[float]:
        return positions[int(round(t * SAMPLE_HZ))].round(3).tolist()

    t_approach = _first_pass(positions, times, entrance + PASSAGE_APPROACH_M * inward, 0.0)
    t_lane = _first_pass(positions, times, corner + PAST_CORNER_M * along_lane, t_approach)
    return {
        "courtyard": {"start": at(0.0), "goal": at(t_approach), "start_time_s": 0.0, "goal_time_s": round(t_approach, 2),
                      "description": "open courtyard: from the rig's start to the passage's entrance"},
        "passage": {"start": at(t_approach), "goal": at(t_lane), "start_time_s": round(t_approach, 2), "goal_time_s": round(t_lane, 2),
                    "description": "down the narrow garden passage and round its tight corner into the lane"},
    }


def write_queries(gt_dir: Path, queries: dict) -> Path:
    path = Path(gt_dir) / QUERIES_FILE
    with open(path, "w") as f:
        yaml.safe_dump(queries, f, sort_keys=False)
    return path


def read_query(gt_dir: Path, name: str) -> dict:
    """One named query of BAG/ground_truth/planning_queries.yaml: start, goal (x, y, z) and their times."""
    path = Path(gt_dir) / QUERIES_FILE if Path(gt_dir).is_dir() else Path(gt_dir)
    if not path.is_file():
        raise FileNotFoundError(f"no planning queries at {path} (written by `dcr simulate` for campus worlds)")
    queries = yaml.safe_load(path.read_text()) or {}
    if name not in queries:
        raise ValueError(f"{path} has no query {name!r}; it has {sorted(queries)}")
    query = queries[name]
    try:
        start, goal = np.asarray(query["start"], float), np.asarray(query["goal"], float)
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: query {name!r} is malformed ({exc})") from exc
    if start.shape != (3,) or goal.shape != (3,):
        raise ValueError(f"{path}: query {name!r} needs start and goal as [x, y, z]")
    return {**query, "start": start, "goal": goal}
