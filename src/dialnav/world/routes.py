"""True plans on a hallway graph and symbolic execution of plans (for placing and scoring trials).

``route_plan(graph, start, goal)`` is the plan (SPEC §2) a person who knows the way would give:
which way to set off, an (intersection, direction) pair at every junction the route passes, and
the side of the goal hallway the goal lies on. ``execute_plan(graph, start, plan)`` drives a plan
through the graph the way the navigation policy would (paper §VI, Table VI): each command waits
for the first junction whose types include its intersection, driving straight on through the
others, and fails where the hallway ends first.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from dialnav.errors import NavigationError, PlanError
from dialnav.plan import Plan
from dialnav.plan.concepts import (
    CHANGE_FLOOR,
    EITHER,
    ELBOW,
    END,
    FORWARD,
    GOAL_F,
    GOAL_L,
    GOAL_R,
    INT_L,
    INT_R,
    LEFT,
    RIGHT,
    TURN_AROUND,
)
from dialnav.types import Pose2D, wrap_angle
from dialnav.world.coverage import sample_goal, sample_start
from dialnav.world.graph import HallwayGraph, Projection
from dialnav.world.turns import branch_directions, intersection_types

__all__ = [
    "Leg",
    "PlanOutcome",
    "Trial",
    "execute_plan",
    "route_plan",
    "sample_trial",
    "start_direction",
]


@dataclass(frozen=True, slots=True)
class Leg:
    """Driving along ``edge`` towards node ``toward``."""

    edge: int
    toward: int


@dataclass(frozen=True, slots=True)
class PlanOutcome:
    """Where a plan leaves the robot.

    ``edge``/``toward``: the hallway it ends in and the junction it drives towards; ``entry``:
    where it entered that hallway (the start, or the junction it turned at); ``ahead``: the
    hallways it would drive through going straight on from there (the goal hallway of a
    shorter plan may lie further along). ``failed_step`` is the 0-based index of the command
    (start direction counts as 0) that could not be carried out, with ``reason``.
    """

    ok: bool
    edge: int
    toward: int
    entry: tuple[float, float]
    ahead: tuple[int, ...]
    junctions: tuple[int, ...]  # nodes passed or turned at, in order
    failed_step: int | None = None
    reason: str = ""
    change_floor: bool = False  # the plan goes on on another floor after this

    def reaches(self, edge: int) -> bool:
        """Whether driving on straight ahead from the end of the plan reaches ``edge``."""
        return self.ok and edge in self.ahead


# -- geometry -----------------------------------------------------------------------------------
def _leg_heading(graph: HallwayGraph, leg: Leg, s: float) -> float:
    """Driving direction at arclength ``s`` of a leg (map frame)."""
    e = graph.edges[leg.edge]
    h = e.heading_at(s)
    return h if leg.toward == e.b else wrap_angle(h + math.pi)


def _arrival(graph: HallwayGraph, leg: Leg) -> tuple[int, float]:
    """Index of the leg's edge in its end node's branches, and the arrival heading there."""
    node = graph.nodes[leg.toward]
    e = graph.edges[leg.edge]
    # For a parallel pair the branch is found by edge id; loops never reach here (no self-loops).
    idx = node.edges.index(leg.edge)
    if e.a == e.b:
        raise NavigationError(f"edge {e.id} is a self-loop; the graph should have none")
    return idx, wrap_angle(node.headings[idx] + math.pi)


def _turn(graph: HallwayGraph, leg: Leg) -> dict[str, Leg]:
    """The legs each available direction leads to from the end of ``leg``."""
    idx, heading = _arrival(graph, leg)
    node = graph.nodes[leg.toward]
    out = {}
    for direction, i in branch_directions(node, idx, heading).items():
        e = graph.edges[node.edges[i]]
        out[direction] = Leg(e.id, e.other(node.id))
    return out


def _start_legs(graph: HallwayGraph, at: Projection) -> tuple[Leg, Leg]:
    e = graph.edges[at.edge]
    return Leg(e.id, e.b), Leg(e.id, e.a)


def start_direction(graph: HallwayGraph, start: Pose2D, leg: Leg, s: float) -> str:
    """``forward``/``turn-around``/``left``/``right``: how ``leg`` lies relative to the heading."""
    rel = wrap_angle(_leg_heading(graph, leg, s) - start.yaw)
    if abs(rel) <= math.pi / 4:
        return FORWARD
    if abs(rel) >= 3 * math.pi / 4:
        return TURN_AROUND
    return LEFT if rel > 0 else RIGHT


def _pair(avail: dict[str, Leg], taken: str, next_side: str | None) -> tuple[str, str] | None:
    """The (intersection, direction) a person names for taking ``taken`` at this junction, or
    ``None`` where the hallway just goes on (no branch to either side)."""
    if taken == FORWARD:
        has_l, has_r = LEFT in avail, RIGHT in avail
        if not (has_l or has_r):
            return None
        if has_l and (not has_r or next_side != RIGHT):
            return INT_L, FORWARD
        return INT_R, FORWARD
    other = RIGHT if taken == LEFT else LEFT
    if FORWARD in avail:
        return (INT_L if taken == LEFT else INT_R), taken
    if other in avail:
        return END, taken
    return ELBOW, taken


def _goal_side(graph: HallwayGraph, leg: Leg, goal: tuple[float, float]) -> str:
    e = graph.edges[leg.edge]
    s, _, lateral = e.project(*goal)
    if leg.toward == e.a:
        lateral = -lateral
    x, y = e.point_at(s)
    along = (goal[0] - x) * math.cos(_leg_heading(graph, leg, s)) + (goal[1] - y) * math.sin(
        _leg_heading(graph, leg, s)
    )
    if abs(lateral) < max(0.3, 0.25 * e.width) or along > abs(lateral):
        return GOAL_F
    return GOAL_L if lateral > 0 else GOAL_R


# -- planning -----------------------------------------------------------------------------------
def _search(graph: HallwayGraph, at: Projection, goal: Projection) -> list[Leg]:
    """Shortest sequence of legs from the start point to the goal point, using only the turns a
    plan can express (forward/left/right at junctions, no U-turns on the way)."""
    se, ge = graph.edges[at.edge], graph.edges[goal.edge]
    fwd, back = _start_legs(graph, at)
    best: dict[Leg, float] = {fwd: se.length - at.s, back: at.s}
    prev: dict[Leg, Leg | None] = {fwd: None, back: None}
    heap = [(best[fwd], 0, fwd), (best[back], 1, back)]
    tie = 2
    done: tuple[float, Leg | None, Leg | None] = (math.inf, None, None)  # cost, last, before
    if at.edge == goal.edge:  # straight along the start hallway
        done = (abs(goal.s - at.s), fwd if goal.s >= at.s else back, None)
    while heap:
        cost, _, leg = heapq.heappop(heap)
        if cost >= done[0]:
            break
        if cost > best[leg]:
            continue
        for nxt in _turn(graph, leg).values():
            e = graph.edges[nxt.edge]
            if nxt.edge == goal.edge:
                total = cost + (goal.s if nxt.toward == ge.b else ge.length - goal.s)
                if total < done[0]:
                    done = (total, nxt, leg)
            c = cost + e.length
            if c < best.get(nxt, math.inf):
                best[nxt], prev[nxt] = c, leg
                heapq.heappush(heap, (c, tie, nxt))
                tie += 1
    if done[1] is None:
        raise NavigationError(
            f"no route from hallway {at.edge} to hallway {goal.edge} that a plan can describe"
        )
    legs, cur = [done[1]], done[2]
    while cur is not None:
        legs.append(cur)
        cur = prev[cur]
    return legs[::-1]


def route_plan(
    graph: HallwayGraph, start: Pose2D, goal: tuple[float, float], *, minimal: bool = False
) -> Plan:
    """The true plan from ``start`` to the goal place ``goal`` (metres, map frame).

    By default every junction passed gets a pair (``int-L, forward`` for a branch on the left
    the robot drives past; at a crossing the side of the next turn is named). With ``minimal``
    only the passes needed to count to the right turn are kept ("take the second left"); either
    plan executes to the goal hallway (:func:`execute_plan`).
    """
    at, to = graph.project(start.x, start.y), graph.project(*goal)
    legs = _search(graph, at, to)
    moves = []  # (available directions, direction taken) at each junction on the way
    for here, nxt in pairwise(legs):
        avail = _turn(graph, here)
        moves.append((avail, next(d for d, leg in avail.items() if leg == nxt)))
    sides = [taken for _, taken in moves]
    pairs: list[tuple[str, str] | None] = []
    for i, (avail, taken) in enumerate(moves):
        next_side = next((d for d in sides[i + 1 :] if d != FORWARD), None)
        pairs.append(_pair(avail, taken, next_side))
    if minimal:
        pairs = _minimal(pairs, [set(avail) for avail, _ in moves])
    tokens = [start_direction(graph, start, legs[0], at.s)]
    for pair in pairs:
        if pair is not None:
            tokens += pair
    tokens.append(_goal_side(graph, legs[-1], goal))
    return Plan(tuple(tokens))


def _minimal(
    pairs: list[tuple[str, str] | None], avail: list[set[str]]
) -> list[tuple[str, str] | None]:
    """Keep every turn, and a pass only where the next command would otherwise fire early (a
    left passed while looking for a left), named after that command's intersection."""
    out: list[tuple[str, str] | None] = [None] * len(pairs)
    nxt: str | None = None
    for i in range(len(pairs) - 1, -1, -1):
        pair = pairs[i]
        if pair is not None and pair[1] != FORWARD:
            out[i], nxt = pair, pair[0]
        elif pair is not None and nxt is not None and nxt in intersection_types(avail[i]):
            out[i] = (nxt, FORWARD)
    return out


# -- execution ----------------------------------------------------------------------------------
def _straight_on(graph: HallwayGraph, leg: Leg) -> tuple[int, ...]:
    ahead, seen = [leg.edge], {leg}
    while True:
        avail = _turn(graph, leg)
        if FORWARD not in avail or avail[FORWARD] in seen:
            return tuple(ahead)
        leg = avail[FORWARD]
        seen.add(leg)
        ahead.append(leg.edge)


def _closest_leg(graph: HallwayGraph, legs: tuple[Leg, Leg], s: float, heading: float) -> Leg:
    return min(legs, key=lambda lg: abs(wrap_angle(_leg_heading(graph, lg, s) - heading)))


def execute_plan(graph: HallwayGraph, start: Pose2D, plan: Plan) -> PlanOutcome:
    """Drive ``plan`` (its first floor) through the graph from ``start``; see the module doc."""
    if not plan.is_complete:
        raise PlanError(f"only complete plans can be executed, got {plan}")
    seg = plan.segments[0]
    at = graph.project(start.x, start.y)
    legs = _start_legs(graph, at)
    by_dir = {start_direction(graph, start, lg, at.s): lg for lg in legs}
    entry = graph.edges[at.edge].point_at(at.s)
    steps: list[tuple[int, tuple[str, ...]]] = [(k + 1, st) for k, st in enumerate(seg.steps)]
    want = seg.start
    if want in by_dir:
        leg = by_dir[want]
    elif want == TURN_AROUND:
        leg = _closest_leg(graph, legs, at.s, start.yaw + math.pi)
    else:  # forward, or a side while facing along the hallway: take the first branch that way
        leg = _closest_leg(graph, legs, at.s, start.yaw)
        if want != FORWARD:
            steps.insert(0, (0, (INT_L if want == LEFT else INT_R, want)))
    visited: list[int] = []

    def outcome(ok: bool, step: int | None = None, reason: str = "") -> PlanOutcome:
        return PlanOutcome(
            ok,
            leg.edge,
            leg.toward,
            entry,
            _straight_on(graph, leg),
            tuple(visited),
            step,
            reason,
            CHANGE_FLOOR in plan.tokens,
        )

    limit = 2 * len(graph.edges) + 2
    for number, step in steps:
        if step == (TURN_AROUND,):
            leg = Leg(leg.edge, graph.edges[leg.edge].other(leg.toward))
            continue
        inter, direction = step
        for _ in range(limit):
            avail = _turn(graph, leg)
            node = graph.nodes[leg.toward]
            visited.append(node.id)
            if inter in intersection_types(set(avail)):
                if direction == EITHER:
                    sides = [d for d in (LEFT, RIGHT) if d in avail]
                    direction = sides[0] if len(sides) == 1 else direction
                if direction not in avail:
                    return outcome(
                        False, number, f"{inter} at junction {node.id} has no way {direction}"
                    )
                entry = (node.x, node.y)
                leg = avail[direction]
                break
            if FORWARD not in avail:
                return outcome(
                    False, number, f"the hallway ended at junction {node.id} before any {inter}"
                )
            leg = avail[FORWARD]
        else:
            return outcome(False, number, f"drove in a loop without finding {inter}")
    return outcome(True)


@dataclass(frozen=True, slots=True)
class Trial:
    """A start pose, a goal place beside a hallway, its hallway and the true plan there."""

    start: Pose2D
    goal: tuple[float, float]
    goal_edge: int
    plan: Plan


def sample_trial(
    graph: HallwayGraph,
    rng: np.random.Generator,
    *,
    min_turns: int = 0,
    yaw_jitter: float = 0.0,
    minimal: bool = False,
    tries: int = 200,
) -> Trial:
    """A random trial whose goal a plan can describe, with at least ``min_turns`` turns.

    Start and goal are drawn with :func:`sample_start`/:func:`sample_goal` until
    :func:`route_plan` finds a describable route (a hub can hide some hallways from every plan).
    """
    for _ in range(tries):
        start = sample_start(graph, rng, yaw_jitter=yaw_jitter)
        goal = sample_goal(graph, rng)
        try:
            plan = route_plan(graph, start, goal, minimal=minimal)
        except NavigationError:
            continue
        turns = sum(1 for step in plan.segments[0].steps if step[-1] != FORWARD)
        if turns >= min_turns:
            return Trial(start, goal, graph.project(*goal).edge, plan)
    raise NavigationError(
        f"no trial with at least {min_turns} turn(s) found in {tries} tries on this graph"
    )
