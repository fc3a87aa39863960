"""Automated trial scoring (paper §VII, Table VII).

- dialogue success: the robot's final plan, executed symbolically on the TRUE hallway graph from
  the start (:func:`dialnav.world.routes.execute_plan`), ends in the goal hallway;
- navigation success: the robot physically stopped in the hallway its OWN plan leads to (its
  usable prefix when the dialogue ended early) and said so, or its plan is impossible on the
  graph and it reported ``cannot_follow``; any collision or timeout is a navigation failure;
- the outcome is one of Table VII's four categories;
- navigation error: driving distance on the true free space (minimum-cost path on the truth
  grid) from where the robot stopped to the start of the goal hallway
  (:func:`hallway_start`: where the goal hallway leaves the junction it is entered at, not the
  junction's centre, which lies in the crossing hallway, up to 2 m and more away in a wide one).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from dialnav._optional import require
from dialnav.plan import CHANGE_FLOOR, GOALS, UNKNOWN, Plan
from dialnav.types import Pose2D
from dialnav.world import World
from dialnav.world.graph import HallwayGraph
from dialnav.world.routes import PlanOutcome, execute_plan

__all__ = [
    "IN_HALLWAY_MARGIN_M",
    "Outcome",
    "RunLike",
    "TrialScore",
    "crash_score",
    "driving_distance",
    "hallway_start",
    "in_hallway",
    "intended_outcome",
    "score_run",
    "usable_plan",
]

# How far outside a hallway's half width a stop still counts as in the hallway, metres.
IN_HALLWAY_MARGIN_M = 0.5
# How far past the junction it turned at the robot must be to count as in the new hallway.
PAST_JUNCTION_M = 0.5
FAILURE_REPORTS = ("collision", "timeout")
# An entry point this near a hallway's end junction is that junction, metres.
ENTRY_AT_NODE_M = 0.05
# A hallway has begun where its walls are this near its own half width, metres (raster slack).
WALLS_TOLERANCE_M = 0.1


class Outcome(enum.StrEnum):
    """Paper Table VII's four outcomes."""

    COMPLETE_SUCCESS = "complete success"
    DIALOGUE_ONLY = "dialogue success + navigation failure"
    NAVIGATION_ONLY = "dialogue failure + navigation success"
    COMPLETE_FAILURE = "complete failure"

    @classmethod
    def of(cls, dialogue: bool, navigation: bool) -> Outcome:
        """The category of a (dialogue success, navigation success) pair."""
        if dialogue:
            return cls.COMPLETE_SUCCESS if navigation else cls.DIALOGUE_ONLY
        return cls.NAVIGATION_ONLY if navigation else cls.COMPLETE_FAILURE


class RunLike(Protocol):
    """What scoring reads of an ``AgentRun`` (``dialnav.agent``)."""

    @property
    def plan(self) -> Plan: ...
    @property
    def final_pose(self) -> Pose2D: ...
    @property
    def robot_report(self) -> str: ...
    @property
    def collisions(self) -> int: ...


@dataclass(frozen=True, slots=True)
class TrialScore:
    """The scored outcome of one trial; ``reasons`` say what failed (empty on complete success).

    ``plan_edge`` is the hallway the robot's plan leads to (``None`` when it is impossible on the
    graph) and ``plan_possible`` whether it can be carried out there.
    """

    dialogue_success: bool
    navigation_success: bool
    outcome: Outcome
    nav_error_m: float | None
    collisions: int
    robot_report: str
    plan_possible: bool
    plan_edge: int | None
    reasons: tuple[str, ...] = ()

    @property
    def complete_success(self) -> bool:
        """Both the dialogue and the navigation succeeded."""
        return self.outcome is Outcome.COMPLETE_SUCCESS

    def to_json(self) -> dict[str, object]:
        """JSON-ready fields."""
        return {
            "dialogue_success": self.dialogue_success,
            "navigation_success": self.navigation_success,
            "outcome": str(self.outcome),
            "nav_error_m": self.nav_error_m,
            "collisions": self.collisions,
            "robot_report": self.robot_report,
            "plan_possible": self.plan_possible,
            "plan_edge": self.plan_edge,
            "reasons": list(self.reasons),
        }


def crash_score(reason: str) -> TrialScore:
    """The score of a trial that could not be run or scored: a complete failure with its reason."""
    return TrialScore(
        False, False, Outcome.COMPLETE_FAILURE, None, 0, "crash", False, None, (reason,)
    )


def usable_plan(plan: Plan) -> Plan | None:
    """What the robot executes of ``plan`` on this floor, as a complete single-floor plan.

    The usable prefix (everything before the first ``?`` or ``change-floor``) closed with
    ``goal-F`` (driving on along the last hallway); ``None`` when not even the start is known.
    """
    seg = plan.segments[0]
    if seg.is_unknown or seg.start == UNKNOWN:
        return None
    tokens = [t for step in seg.steps for t in step]
    tail = seg.tail if seg.tail in GOALS else "goal-F"
    return Plan((seg.start, *tokens, tail))


def intended_outcome(graph: HallwayGraph, start: Pose2D, plan: Plan) -> PlanOutcome | None:
    """Where the robot's plan (its usable part) leads on the graph; ``None``: it stays put."""
    usable = usable_plan(plan)
    return None if usable is None else execute_plan(graph, start, usable)


def in_hallway(graph: HallwayGraph, outcome: PlanOutcome, pose: Pose2D) -> bool:
    """Whether ``pose`` lies in the hallway ``outcome`` ends in (or straight on along it),
    past the junction the robot turned at."""
    for i, edge_id in enumerate(outcome.ahead):
        edge = graph.edges[edge_id]
        s, dist, _ = edge.project(pose.x, pose.y)
        if dist > edge.width / 2 + IN_HALLWAY_MARGIN_M:
            continue
        if i == 0 and outcome.junctions:
            # The hallway runs towards ``toward``; its entry junction is at the other end.
            from_entry = s if outcome.toward == edge.b else edge.length - s
            if from_entry < PAST_JUNCTION_M:
                continue
        return True
    return False


def _start_hallway(graph: HallwayGraph, start: Pose2D, pose: Pose2D) -> bool:
    edge = graph.edges[graph.project(start.x, start.y).edge]
    _, dist, _ = edge.project(pose.x, pose.y)
    return dist <= edge.width / 2 + IN_HALLWAY_MARGIN_M


def driving_distance(world: World, a: tuple[float, float], b: tuple[float, float]) -> float:
    """Shortest 8-connected path length in metres from ``a`` to ``b`` through free cells of the
    truth grid; a point in a non-free cell starts from the nearest free cell; ``inf`` when no
    path exists."""
    free = world.free_mask()
    cells = [_nearest_free(world, free, p) for p in (a, b)]
    if cells[0] is None or cells[1] is None:
        return math.inf
    graph_mod = require("skimage.graph", "sim")
    costs = np.where(free, world.resolution, np.inf)
    mcp = graph_mod.MCP_Geometric(costs, fully_connected=True)
    cum, _ = mcp.find_costs([cells[0]], [cells[1]])
    return float(cum[cells[1]])


def hallway_start(
    graph: HallwayGraph, world: World, edge_id: int, entry: tuple[float, float]
) -> tuple[float, float]:
    """Where hallway ``edge_id`` starts for a robot entering it at ``entry`` (map frame, m).

    ``entry`` at one of the hallway's end junctions: the first point along its centreline, going
    away from that junction, with a wall on both sides within the hallway's half width (plus
    :data:`WALLS_TOLERANCE_M`), i.e. where it leaves the junction's open square (or lobby).
    ``entry`` anywhere else (a route that starts in the goal hallway): ``entry`` itself."""
    edge = graph.edges[edge_id]
    ends = [(graph.nodes[edge.a], False), (graph.nodes[edge.b], True)]
    node, reverse = min(ends, key=lambda e: math.hypot(e[0].x - entry[0], e[0].y - entry[1]))
    if math.hypot(node.x - entry[0], node.y - entry[1]) > ENTRY_AT_NODE_M:
        return entry
    free = world.free_mask()
    reach = edge.width / 2 + WALLS_TOLERANCE_M
    across = np.arange(0.0, reach + 1e-9, 0.5 * world.resolution)
    for s in np.arange(0.0, edge.length, world.resolution):
        at = edge.length - s if reverse else s
        x, y = edge.point_at(at)
        h = edge.heading_at(at)
        walled = True
        for side in (1.0, -1.0):
            px = x - side * math.sin(h) * across
            py = y + side * math.cos(h) * across
            grid = world.grid  # cells as in OccupancyGrid.world_to_cell, for arrays
            rows = np.floor((py - grid.origin.y) / grid.resolution).astype(np.intp)
            cols = np.floor((px - grid.origin.x) / grid.resolution).astype(np.intp)
            inside = (rows >= 0) & (rows < free.shape[0]) & (cols >= 0) & (cols < free.shape[1])
            hit = ~inside | ~free[np.where(inside, rows, 0), np.where(inside, cols, 0)]
            walled = walled and bool(hit.any())
        if walled:
            return float(x), float(y)
    return entry


def _nearest_free(
    world: World, free: np.ndarray, point: tuple[float, float], radius_m: float = 1.0
) -> tuple[int, int] | None:
    row, col = world.grid.world_to_cell(*point)
    if world.grid.contains(row, col) and free[row, col]:
        return row, col
    r = max(1, round(radius_m / world.resolution))
    r0, c0 = max(0, row - r), max(0, col - r)
    window = free[r0 : row + r + 1, c0 : col + r + 1]
    hits = np.argwhere(window)
    if hits.size == 0:
        return None
    d = (hits[:, 0] + r0 - row) ** 2 + (hits[:, 1] + c0 - col) ** 2
    hr, hc = hits[int(np.argmin(d))]
    return int(hr + r0), int(hc + c0)


def score_run(
    graph: HallwayGraph,
    world: World,
    start: Pose2D,
    *,
    goal_edge: int,
    goal_entry: tuple[float, float],
    run: RunLike,
) -> TrialScore:
    """Score one run of a trial whose goal hallway is ``goal_edge``, entered at ``goal_entry``."""
    reasons: list[str] = []
    plan, pose, report = run.plan, run.final_pose, str(run.robot_report)
    # -- dialogue: does the robot's plan lead to the goal hallway on the true graph?
    dialogue = False
    if not plan.is_complete:
        reasons.append(f"dialogue: the final plan {plan} is incomplete")
    elif CHANGE_FLOOR in plan.tokens:
        reasons.append(f"dialogue: the final plan {plan} changes floor; the goal is on this one")
    else:
        truth = execute_plan(graph, start, plan)
        dialogue = truth.reaches(goal_edge)
        if not truth.ok:
            reasons.append(f"dialogue: the final plan {plan} cannot be followed ({truth.reason})")
        elif not dialogue:
            reasons.append(
                f"dialogue: the final plan {plan} ends in hallway {truth.edge}, "
                f"the goal is in hallway {goal_edge}"
            )
    # -- navigation: did the robot end where its own plan leads (or say it cannot)?
    intended = intended_outcome(graph, start, plan)
    possible = intended is None or intended.ok
    plan_edge = None if intended is None else intended.edge if intended.ok else None
    expected = "done" if plan.is_complete and CHANGE_FLOOR not in plan.tokens else "incomplete_plan"
    if run.collisions > 0 or report in FAILURE_REPORTS:
        navigation = False
        reasons.append(f"navigation: {report}, {run.collisions} collision(s)")
    elif not possible:
        navigation = report == "cannot_follow"
        if not navigation:
            assert intended is not None
            reasons.append(
                f"navigation: the plan is impossible here ({intended.reason}) "
                f"but the robot reported {report!r}, not 'cannot_follow'"
            )
    else:
        there = (
            _start_hallway(graph, start, pose)
            if intended is None
            else in_hallway(graph, intended, pose)
        )
        navigation = there and report == expected
        if not there:
            reasons.append(
                f"navigation: stopped at ({pose.x:.1f}, {pose.y:.1f}), not in hallway {plan_edge} "
                "where its plan leads"
            )
        if report != expected:
            reasons.append(f"navigation: the robot reported {report!r}, expected {expected!r}")
    error = driving_distance(
        world, (pose.x, pose.y), hallway_start(graph, world, goal_edge, goal_entry)
    )
    return TrialScore(
        dialogue_success=dialogue,
        navigation_success=navigation,
        outcome=Outcome.of(dialogue, navigation),
        nav_error_m=error if math.isfinite(error) else None,
        collisions=run.collisions,
        robot_report=report,
        plan_possible=possible,
        plan_edge=plan_edge,
        reasons=tuple(reasons),
    )
