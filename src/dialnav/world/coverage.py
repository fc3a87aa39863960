"""Coverage drives and trial placement on a hallway graph.

``coverage_route`` is the drive used to collect navigation training data (paper §VI-B): along
hallway centres, through every hallway at least once, turning in the centres of junctions and
turning around at dead ends. ``sample_start``/``sample_goal`` place trials in hallways.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from dialnav.errors import NavigationError
from dialnav.types import Pose2D, wrap_angle
from dialnav.world.graph import HallwayGraph

__all__ = ["coverage_route", "sample_goal", "sample_start"]


def _walk(graph: HallwayGraph, edge: int, frm: int) -> list[tuple[float, float]]:
    e = graph.edges[edge]
    pts = e.polyline if frm == e.a else e.polyline[::-1]
    return [(float(x), float(y)) for x, y in pts]


def _nearest_unvisited(
    graph: HallwayGraph, start: int, todo: set[int]
) -> tuple[list[tuple[int, int]], int] | None:
    """Shortest path (list of (edge, from-node)) from ``start`` to a node with an unvisited edge."""
    dist, prev = {start: 0.0}, {start: (-1, -1)}
    heap = [(0.0, start)]
    while heap:
        d, n = heapq.heappop(heap)
        if d > dist[n]:
            continue
        if any(e in todo for e in graph.nodes[n].edges):
            target, path = n, []
            while n != start:
                e, p = prev[n]
                path.append((e, p))
                n = p
            return path[::-1], target
        for e in graph.nodes[n].edges:
            m = graph.edges[e].other(n)
            nd = d + graph.edges[e].length
            if nd < dist.get(m, math.inf):
                dist[m], prev[m] = nd, (e, n)
                heapq.heappush(heap, (nd, m))
    return None


def coverage_route(graph: HallwayGraph, start: Pose2D, spacing: float = 0.5) -> list[Pose2D]:
    """Poses every ``spacing`` metres along hallway centres that drive through every hallway of
    ``start``'s connected part of the graph, beginning at ``start``'s projection.

    Each pose's yaw is the driving direction; at junctions and dead ends an extra pose at the
    node centre carries the new direction (the robot turns on the spot there).
    """
    if spacing <= 0:
        raise NavigationError(f"spacing must be > 0 m, got {spacing}")
    at = graph.project(start.x, start.y)
    e0 = graph.edges[at.edge]
    h = e0.heading_at(at.s)
    node = e0.b if abs(wrap_angle(h - start.yaw)) <= math.pi / 2 else e0.a
    first = _walk(graph, e0.id, e0.a if node == e0.b else e0.b)
    cut = at.s if node == e0.b else e0.length - at.s
    route: list[tuple[float, float]] = [e0.point_at(at.s)]
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(np.array(first), axis=0).T))])
    route += [p for p, c in zip(first, cum, strict=True) if c > cut]
    todo = {e.id for e in graph.edges}
    stops = [len(route) - 1]  # indices of node centres (turn on the spot there)
    while todo:
        found = _nearest_unvisited(graph, node, todo)
        if found is None:
            break
        path, node = found
        node_edges = graph.nodes[node].edges
        nxt = next(e for e in node_edges if e in todo)
        for e, frm in [*path, (nxt, node)]:
            route += _walk(graph, e, frm)[1:]
            todo.discard(e)
            stops.append(len(route) - 1)
        node = graph.edges[nxt].other(node)
    return _poses(route, set(stops), spacing)


def _poses(points: list[tuple[float, float]], stops: set[int], spacing: float) -> list[Pose2D]:
    """Resample a polyline route every ``spacing`` m or less, with driving headings; at a stop
    the robot arrives facing the way it came and turns on the spot to face the way it goes."""
    out: list[Pose2D] = []
    for i in range(len(points) - 1):
        (x0, y0), (x1, y1) = points[i], points[i + 1]
        length = math.hypot(x1 - x0, y1 - y0)
        if length < 1e-9:
            continue
        yaw = math.atan2(y1 - y0, x1 - x0)
        if i in stops and out:
            out.append(Pose2D(x0, y0, out[-1].yaw))
        k = max(1, math.ceil(length / spacing))
        out += [Pose2D(x0 + (x1 - x0) * j / k, y0 + (y1 - y0) * j / k, yaw) for j in range(k)]
    if points:
        x, y = points[-1]
        out.append(Pose2D(x, y, out[-1].yaw if out else 0.0))
    return out


def sample_start(
    graph: HallwayGraph, rng: np.random.Generator, margin: float = 1.5, yaw_jitter: float = 0.0
) -> Pose2D:
    """A pose on a hallway centreline, at least ``margin`` m plus the junction's clearance from
    either end, facing along the hallway (one way or the other, ± ``yaw_jitter`` rad)."""
    edges = [
        e
        for e in graph.edges
        if e.length > 2 * margin + graph.nodes[e.a].clearance + graph.nodes[e.b].clearance
    ]
    if not edges:
        raise NavigationError(f"no hallway is long enough to start in (margin {margin} m)")
    weights = np.array([e.length for e in edges])
    e = edges[int(rng.choice(len(edges), p=weights / weights.sum()))]
    lo, hi = margin + graph.nodes[e.a].clearance, e.length - margin - graph.nodes[e.b].clearance
    s = float(rng.uniform(lo, hi))
    x, y = e.point_at(s)
    yaw = e.heading_at(s) + (math.pi if rng.random() < 0.5 else 0.0)
    return Pose2D(x, y, wrap_angle(yaw + float(rng.uniform(-yaw_jitter, yaw_jitter))))


def sample_goal(
    graph: HallwayGraph, rng: np.random.Generator, margin: float = 1.5, wall_gap: float = 0.4
) -> tuple[float, float]:
    """A goal place beside a hallway: on a random side, ``wall_gap`` m in from the wall."""
    start = sample_start(graph, rng, margin)
    e = graph.edges[graph.project(start.x, start.y).edge]
    side = 1.0 if rng.random() < 0.5 else -1.0
    off = max(0.0, e.width / 2 - wall_gap) * side
    return start.x - math.sin(start.yaw) * off, start.y + math.cos(start.yaw) * off
