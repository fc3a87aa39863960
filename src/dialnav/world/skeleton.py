"""Trace a one-pixel-wide skeleton into a pixel graph: node clusters and the paths between them.

Nodes are skeleton pixels with one neighbour (ends) or three or more (junctions; touching junction
pixels form one node). Every other pixel has exactly two neighbours and lies on exactly one path.
A closed ring with no node gets one artificial node so that it is still traced.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dialnav.world.world import BoolArray

__all__ = ["PixelGraph", "trace_skeleton"]

_OFFSETS = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1))

Pixel = tuple[int, int]


@dataclass(frozen=True, slots=True)
class PixelGraph:
    """``nodes[i]`` lists the pixels of node ``i``; ``paths`` are ``(u, v, pixels)`` with the
    pixels strictly between the two nodes, ordered from ``u`` to ``v``."""

    nodes: tuple[tuple[Pixel, ...], ...]
    paths: tuple[tuple[int, int, tuple[Pixel, ...]], ...]


def _neighbours(p: Pixel, on: set[Pixel]) -> list[Pixel]:
    r, c = p
    return [(r + dr, c + dc) for dr, dc in _OFFSETS if (r + dr, c + dc) in on]


def trace_skeleton(skel: BoolArray) -> PixelGraph:
    """The pixel graph of a boolean skeleton image (8-connected)."""
    rows, cols = np.nonzero(skel)
    on: set[Pixel] = set(zip(rows.tolist(), cols.tolist(), strict=True))
    degree = {p: len(_neighbours(p, on)) for p in on}
    node_px = {p for p, d in degree.items() if d != 2 and d > 0}
    node_of: dict[Pixel, int] = {}
    nodes: list[tuple[Pixel, ...]] = []
    for p in sorted(node_px):  # group touching node pixels into clusters
        if p in node_of:
            continue
        cluster, todo = [p], [p]
        node_of[p] = len(nodes)
        while todo:
            for q in _neighbours(todo.pop(), node_px):
                if q not in node_of:
                    node_of[q] = len(nodes)
                    cluster.append(q)
                    todo.append(q)
        nodes.append(tuple(cluster))
    paths: list[tuple[int, int, tuple[Pixel, ...]]] = []
    used: set[Pixel] = set()

    def walk(u: int, first: Pixel, came: Pixel) -> None:
        # ``first`` has exactly two neighbours, ``came`` and the next one: follow them to a node.
        if first in used:
            return
        path, prev, cur = [first], came, first
        used.add(first)
        while True:
            nxt = next(q for q in _neighbours(cur, on) if q != prev)
            if nxt in node_of:
                v = node_of[nxt]
                if v != u or len(path) >= 3:  # not a pixel wedged into its own cluster
                    paths.append((u, v, tuple(path)))
                return
            if nxt in used:
                return
            used.add(nxt)
            path.append(nxt)
            prev, cur = cur, nxt

    for u, members in enumerate(nodes):
        for p in members:
            for q in _neighbours(p, on):
                if q not in node_of:
                    walk(u, q, p)
    for p in sorted(on - used - node_px):  # closed rings without any node
        if p in used or degree[p] == 0:
            continue
        u = len(nodes)
        nodes.append((p,))
        node_of[p] = u
        used.add(p)
        walk(u, _neighbours(p, on)[0], p)
    return PixelGraph(tuple(nodes), tuple(paths))
