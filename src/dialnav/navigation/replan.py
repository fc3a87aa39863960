"""Replanning with a memory of routes (the navigator's global-path choice).

Each plan is made on the latest map's costmap, with the routes seen closed so far penalised. The
path in use is kept unless a new one is much cheaper (``switch_ratio``, raised by ``dither_ratio``
for each switch in a row made near the one before: a robot does not dither between two routes);
where the path in use comes too near an obstacle ahead of the robot, that spot is remembered as
closed (see :class:`~dialnav.navigation.config.PlannerConfig`).
"""

from __future__ import annotations

import math

import numpy as np

from dialnav.navigation.config import NavigatorConfig
from dialnav.navigation.controller import PurePursuit
from dialnav.navigation.costmap import Costmap, build_costmap, penalize
from dialnav.navigation.goal_run import GoalRun
from dialnav.navigation.planner import Planner, path_cost
from dialnav.navigation.result import NavPhase
from dialnav.types import FloatArray, OccupancyGrid, Pose2D

__all__ = ["remember_closed", "replan"]


def replan(
    run: GoalRun,
    pose: Pose2D,
    grid: OccupancyGrid,
    t: float,
    *,
    config: NavigatorConfig,
    path_planner: Planner,
    controller: PurePursuit,
) -> bool:
    """Plan on the latest map; ``False`` (and the old path dropped) when there is no path."""
    forced = run.force_replan  # after a recovery or a blocked arc: take the new path
    run.phase, run.last_plan_t, run.force_replan = NavPhase.PLANNING, t, False
    run.replans += 1
    costmap = build_costmap(
        grid,
        config.footprint,
        config.costmap,
        include=((pose.x, pose.y), (run.goal.x, run.goal.y)),
    )
    run.costmap = costmap
    remember_closed(
        run,
        pose,
        costmap,
        costmap.passable_radius,
        config=config,
        reached_index=controller.reached_index,
    )
    if run.closed:
        planner = config.planner
        costmap = penalize(
            costmap, np.asarray(run.closed), planner.closed_radius, planner.closed_cost
        )
    path = path_planner.plan(costmap, (pose.x, pose.y), (run.goal.x, run.goal.y))
    if path is None:
        run.plan_failures += 1
        run.path = None
        run.failure = (
            "the goal is inside or too close to an obstacle"
            if math.isinf(costmap.cost[costmap.world_to_cell(run.goal.x, run.goal.y)])
            else "no path to the goal on the map"
        )
        return False
    if run.path is None and run.first_path_length == 0.0:
        run.first_path_length = path.length
    run.plan_failures = 0
    run.inexact_plans = 0 if path.exact_goal else run.inexact_plans + 1
    planner = config.planner
    if run.path is not None:
        rest = run.path.points[controller.reached_index :]
        if not forced and run.path.exact_goal == path.exact_goal:
            current = path_cost(costmap, np.vstack(([pose.x, pose.y], rest)))
            ratio = planner.switch_ratio * planner.dither_ratio**run.dithers
            if path_cost(costmap, path.points) > ratio * current:
                return True  # keep the current path: it is still passable and not much worse
        if _leaves(path.points, rest, planner.route_probe, planner.route_gap):
            near = (
                run.route_pose is not None
                and pose.distance_to(run.route_pose) < planner.dither_distance
            )
            run.dithers = run.dithers + 1 if near else 0
            run.route_pose = pose
    run.path = path
    controller.reset()
    return True


def remember_closed(
    run: GoalRun,
    pose: Pose2D,
    costmap: Costmap,
    below: float,
    *,
    config: NavigatorConfig,
    reached_index: int,
) -> None:
    """Note where the path in use comes nearer an obstacle than ``below`` (m) in front of
    the robot, near enough there to trust what it sees (see
    :class:`~dialnav.navigation.config.PlannerConfig`).

    While planning, a path that now crosses impassable cells counts (``below`` the least
    clearance a path may have: a wall across it, or a gap narrower than the robot that looked
    wider from afar), not one that has merely narrowed to a tight passage: a doorway about as
    wide as the robot flickers between wide and tight, and is not closed. A tight passage
    (below the lethal clearance) counts once the robot has stuck in front of it.
    """
    if run.path is None:
        return
    rest = run.path.points[reached_index:]
    far = np.hypot(rest[:, 0] - pose.x, rest[:, 1] - pose.y)
    # Beyond the robot's own footprint: a robot brushing a wall has no closed route.
    ahead = rest[
        (far > config.footprint.circumscribed_radius) & (far <= config.planner.closed_range)
    ]
    if not ahead.shape[0]:
        return
    rows = np.floor((ahead[:, 1] - costmap.origin_y) / costmap.resolution).astype(np.intp)
    cols = np.floor((ahead[:, 0] - costmap.origin_x) / costmap.resolution).astype(np.intp)
    height, width = costmap.shape
    inside = (rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)
    clearance = np.full(rows.shape, np.inf)
    clearance[inside] = costmap.distance[rows[inside], cols[inside]]
    closest = int(np.argmin(clearance))
    if clearance[closest] < below:
        x, y = ahead[closest]
        run.closed.append((float(x), float(y)))


def _leaves(new: FloatArray, old: FloatArray, probe: float, gap: float) -> bool:
    """Whether the polyline ``new`` (``(N, 2)``) strays from ``old`` by more than ``gap`` m on
    average over its first ``probe`` m: another route, not the same one replanned."""
    steps = np.hypot(*np.diff(new, axis=0).T)
    head = new[: 1 + int(np.searchsorted(np.cumsum(steps), probe))]
    if not old.shape[0]:
        return True
    stride = max(1, old.shape[0] // 400)  # a few hundred points of the old path are plenty
    ref = old[::stride]
    near = np.hypot(head[:, None, 0] - ref[None, :, 0], head[:, None, 1] - ref[None, :, 1])
    return float(near.min(axis=1).mean()) > gap
