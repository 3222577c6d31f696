"""RRT* (OMPL) through known free space: the paper's planning experiment, arrays in and out.

OMPL's RRT* plans in R^3 for a path-length objective; its motion checks go to SafeSpace in one
call per motion (an exact traversal of the grid cells, never a Python call per interpolated
state). The solution is simplified, interpolated and every segment re-checked before it is
returned.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field

import numpy as np

from .safe_space import SafeSpace

OUTCOMES = ("found", "invalid_start", "invalid_goal", "no_path")
WAYPOINT_SPACING_M = 0.25  # the returned path has a waypoint at least every this many metres


@dataclass
class PlanResult:
    outcome: str  # one of OUTCOMES
    message: str
    waypoints: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    length_m: float = float("nan")
    planning_s: float = 0.0
    checker_build_s: float = 0.0
    start: list = field(default_factory=list)  # the start planned from (moved within its tolerance if it had to be)
    start_moved_m: float = 0.0
    goal: list = field(default_factory=list)  # the goal planned to (moved within the tolerance if it had to be)
    goal_moved_m: float = 0.0
    iterations: int = 0
    seed: int = 0

    @property
    def found(self) -> bool:
        return self.outcome == "found"

    def to_dict(self) -> dict:
        d = asdict(self)
        d["waypoints"] = np.asarray(self.waypoints).round(4).tolist()
        d["found"] = self.found
        d["length_m"] = None if not np.isfinite(self.length_m) else float(self.length_m)
        return d


def _xyz(state) -> np.ndarray:
    return np.array([state[0], state[1], state[2]])


def _ompl():
    from ompl import base as ob, geometric as og, util as ou

    if ou.getLogLevel().value < ou.LOG_WARN.value:
        ou.setLogLevel(ou.LOG_WARN)  # OMPL's progress lines are noise here: results go in PlanResult
    return ob, og, ou


def _seed_ompl(ou, seed: int):
    """Seed every OMPL random generator made from now on. OMPL logs an error when a process seeds
    it twice (each plan does, deliberately, so that each is reproducible): hush that one line."""
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(int(seed) + 1)  # OMPL ignores a seed of 0
    ou.setLogLevel(level)


def plan(space, start, goal, robot_radius: float = 0.3, time_budget: float = 5.0, seed: int = 0,
         range_m: float | None = None, goal_tolerance: float = 0.0, z_band: tuple[float, float] | None = None,
         iterations: int | None = None, start_tolerance: float = 0.0, **space_options) -> PlanResult:
    """Plan a collision-free path from `start` to `goal` (world xyz) with OMPL's RRT*.

    `space` is a SafeSpace or an OccupancyMap (then a SafeSpace is built for `robot_radius`, with
    `z_band` = (low, high) metres relative to the start's height and `space_options`). RRT* runs
    for `time_budget` seconds, or stops after `iterations` if that comes first: a run that ends by
    iterations is reproducible for its seed. `goal_tolerance` lets an invalid goal move to the
    nearest valid state within that distance; `start_tolerance` does the same for the start (a robot
    planning from its own pose stands in the lidar's blind zone, which the map cannot know is free).
    """
    start, goal = np.asarray(start, np.float64).reshape(3), np.asarray(goal, np.float64).reshape(3)
    if not (np.all(np.isfinite(start)) and np.all(np.isfinite(goal))):
        raise ValueError("start and goal must be finite x, y, z")
    if not time_budget > 0 or (iterations is not None and iterations < 1):
        raise ValueError(f"need a positive time budget and iteration count, got {time_budget} s, {iterations}")
    build_s = 0.0
    if not isinstance(space, SafeSpace):
        t0 = time.perf_counter()
        z_range = None if z_band is None else (start[2] + z_band[0], start[2] + z_band[1])
        space = SafeSpace.from_map(space, robot_radius, z_range=z_range, **space_options)
        build_s = time.perf_counter() - t0
    result = PlanResult("no_path", "", start=start.tolist(), goal=goal.tolist(), checker_build_s=build_s, seed=seed)
    box = f"[{', '.join(f'{v:.2f}' for v in space.bounds[0])}] .. [{', '.join(f'{v:.2f}' for v in space.bounds[1])}]"
    for name, tolerance in (("start", start_tolerance), ("goal", goal_tolerance)):
        point = start if name == "start" else goal
        if space.in_bounds(point)[0] and space.is_valid(point)[0]:
            continue
        moved = space.nearest_valid(point, tolerance) if tolerance > 0 else None
        if moved is None:
            where = "lies outside the known space " + box if not space.in_bounds(point)[0] else \
                f"is within {space.robot_radius} m of occupied or unknown space"
            result.outcome = f"invalid_{name}"
            result.message = f"{name} {point.round(2).tolist()} {where}" + (
                f", and no valid state lies within the tolerance of {tolerance} m" if tolerance > 0 else "")
            return result
        setattr(result, f"{name}_moved_m", float(np.linalg.norm(moved - point)))
        setattr(result, name, moved.tolist())
    start, goal = np.asarray(result.start), np.asarray(result.goal)

    ob, og, ou = _ompl()
    _seed_ompl(ou, seed)
    state_space = ob.RealVectorStateSpace(3)
    bounds = ob.RealVectorBounds(3)
    for axis in range(3):
        bounds.setLow(axis, float(space.bounds[0, axis]))
        bounds.setHigh(axis, float(space.bounds[1, axis]))
    state_space.setBounds(bounds)
    si = ob.SpaceInformation(state_space)
    si.setStateValidityChecker(lambda state: bool(space.is_valid(_xyz(state))[0]))

    class SafeMotion(ob.MotionValidator):
        def checkMotion(self, a, b, *last_valid):
            return bool(space.segments_valid(_xyz(a), _xyz(b))[0])

    motion_validator = SafeMotion(si)
    si.setMotionValidator(motion_validator)
    si.setup()
    problem = ob.ProblemDefinition(si)
    ompl_start, ompl_goal = si.allocState(), si.allocState()
    for axis in range(3):
        ompl_start[axis], ompl_goal[axis] = float(start[axis]), float(goal[axis])
    problem.setStartAndGoalStates(ompl_start, ompl_goal, 0.5 * space.resolution)
    problem.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = og.RRTstar(si)
    planner.setRange(float(range_m) if range_m else max(1.0, 0.05 * si.getMaximumExtent()))
    planner.setProblemDefinition(problem)
    planner.setup()
    condition = ob.timedPlannerTerminationCondition(float(time_budget))
    if iterations is not None:
        counted = [0]

        def enough() -> bool:
            counted[0] += 1
            return counted[0] > iterations

        condition = ob.plannerOrTerminationCondition(condition, ob.PlannerTerminationCondition(enough))
    t0 = time.perf_counter()
    planner.solve(condition)
    result.iterations = int(planner.numIterations())
    exact = problem.hasExactSolution()
    if exact:
        path = problem.getSolutionPath()
        og.PathSimplifier(si).simplifyMax(path)
        vertices = np.array([_xyz(s) for s in path.getStates()])
        path.interpolate(max(path.getStateCount(), int(np.ceil(path.length() / WAYPOINT_SPACING_M)) + 1))
        waypoints = np.array([_xyz(s) for s in path.getStates()])
    result.planning_s = time.perf_counter() - t0
    if not exact:
        result.message = (f"no path within {time_budget} s ({result.iterations} RRT* iterations) through known free "
                          f"space for a robot of radius {space.robot_radius} m")
        return result
    if not np.all(space.segments_valid(waypoints[:-1], waypoints[1:])):
        # Interpolated states land a rounding error off the checked segments, which can tip one onto
        # a cell boundary: return the checked vertices themselves.
        waypoints = vertices
    if not np.all(space.segments_valid(waypoints[:-1], waypoints[1:])):
        raise RuntimeError("OMPL returned a path whose segments fail the collision check")
    result.outcome, result.waypoints = "found", waypoints
    result.length_m = float(np.sum(np.linalg.norm(np.diff(waypoints, axis=0), axis=1)))
    result.message = f"found a {result.length_m:.2f} m path in {result.planning_s:.2f} s ({result.iterations} iterations)"
    for name in ("start", "goal"):
        if getattr(result, f"{name}_moved_m") > 0:
            result.message += f"; {name} moved {getattr(result, f'{name}_moved_m'):.2f} m to the nearest valid state"
    return result
