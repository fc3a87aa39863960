"""The hallway graph: junction nodes and hallway edges with centreline polylines (metres).

Node kinds: ``dead-end`` (1 branch), ``elbow`` (2 branches at an angle), ``T`` (3), ``4-way`` (4),
``hub`` (5 or more, e.g. a lobby), and rarely ``pass`` (2 branches in line, kept only to split a
hallway that loops back to its own junction). An edge's polyline runs from node ``a`` to node
``b``; its ``heading`` at arclength ``s`` points from ``a`` towards ``b``; ``lateral`` offsets are
positive to the left of that direction.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from dialnav.errors import NavigationError
from dialnav.types import FloatArray

__all__ = ["NODE_KINDS", "Edge", "HallwayGraph", "Node", "Projection", "kind_of"]

NODE_KINDS = ("dead-end", "elbow", "T", "4-way", "hub", "pass")


def kind_of(branches: int, bent: bool = True) -> str:
    """Node kind from the number of hallway branches (and, for two, whether they bend)."""
    if branches == 2 and not bent:
        return "pass"
    return NODE_KINDS[min(max(branches, 1), 5) - 1]


@dataclass(frozen=True, slots=True)
class Node:
    """A junction: ``headings[i]`` (radians, map frame) is the way ``edges[i]`` leaves it."""

    id: int
    x: float
    y: float
    kind: str
    clearance: float  # distance to the nearest obstacle at the node, metres
    edges: tuple[int, ...]
    headings: tuple[float, ...]

    def heading_of(self, edge: int) -> float:
        """The direction in which ``edge`` leaves this node (first occurrence for a loop)."""
        return self.headings[self.edges.index(edge)]


@dataclass(frozen=True, slots=True, eq=False)
class Edge:
    """A hallway segment from node ``a`` to node ``b``; ``polyline`` has shape ``(N, 2)``."""

    id: int
    a: int
    b: int
    polyline: FloatArray = field(repr=False)
    width: float  # typical free width (twice the median clearance), metres
    cum: FloatArray = field(init=False, repr=False)  # arclength at each vertex, shape (N,)

    def __post_init__(self) -> None:
        seg = np.hypot(*np.diff(self.polyline, axis=0).T)
        object.__setattr__(self, "cum", np.concatenate([[0.0], np.cumsum(seg)]))

    @property
    def length(self) -> float:
        """Centreline length in metres."""
        return float(self.cum[-1])

    def other(self, node: int) -> int:
        """The node at the other end from ``node``."""
        return self.b if node == self.a else self.a

    def point_at(self, s: float) -> tuple[float, float]:
        """The centreline point at arclength ``s`` (clamped to the edge)."""
        s = min(max(s, 0.0), self.length)
        return (
            float(np.interp(s, self.cum, self.polyline[:, 0])),
            float(np.interp(s, self.cum, self.polyline[:, 1])),
        )

    def heading_at(self, s: float, window: float = 1.0) -> float:
        """Direction a→b of the centreline around arclength ``s``, smoothed over ``window`` m."""
        lo = max(0.0, min(s - window / 2, self.length - window))
        hi = min(self.length, lo + window)
        (x0, y0), (x1, y1) = self.point_at(lo), self.point_at(hi)
        return math.atan2(y1 - y0, x1 - x0)

    def project(self, x: float, y: float) -> tuple[float, float, float]:
        """``(s, distance, lateral)`` of the centreline point closest to ``(x, y)``; ``lateral`` is
        the signed sideways offset (left of a→b positive, ``|lateral| <= distance``)."""
        p0, p1 = self.polyline[:-1], self.polyline[1:]
        d = p1 - p0
        dd = np.maximum((d * d).sum(axis=1), 1e-12)
        t = np.clip(((x - p0[:, 0]) * d[:, 0] + (y - p0[:, 1]) * d[:, 1]) / dd, 0.0, 1.0)
        qx, qy = p0[:, 0] + t * d[:, 0], p0[:, 1] + t * d[:, 1]
        dist = np.hypot(x - qx, y - qy)
        i = int(np.argmin(dist))
        # Signed offset across the closest segment's direction (left positive); past an end of
        # the polyline only the sideways part counts.
        lateral = float((d[i, 0] * (y - qy[i]) - d[i, 1] * (x - qx[i])) / math.sqrt(dd[i]))
        return float(self.cum[i] + t[i] * math.sqrt(dd[i])), float(dist[i]), lateral


@dataclass(frozen=True, slots=True)
class Projection:
    """Where a point lies on the graph: ``edge``, arclength ``s``, ``distance`` off the centreline
    and signed ``lateral`` offset (left of the edge's a→b direction is positive)."""

    edge: int
    s: float
    distance: float
    lateral: float


@dataclass(frozen=True, slots=True, eq=False)
class HallwayGraph:
    """Junctions and the hallways between them, extracted from one map."""

    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]

    def kind_counts(self) -> dict[str, int]:
        """How many nodes of each kind (every kind listed, zeros included)."""
        counts = Counter(n.kind for n in self.nodes)
        return {k: counts.get(k, 0) for k in NODE_KINDS}

    @property
    def total_length(self) -> float:
        """Summed centreline length of all hallways, metres."""
        return float(sum(e.length for e in self.edges))

    def project(self, x: float, y: float) -> Projection:
        """The closest hallway centreline point to ``(x, y)``."""
        if not self.edges:
            raise NavigationError("the hallway graph has no hallways to project onto")
        best: Projection | None = None
        for e in self.edges:
            s, dist, lat = e.project(x, y)
            if best is None or dist < best.distance:
                best = Projection(e.id, s, dist, lat)
        assert best is not None
        return best
