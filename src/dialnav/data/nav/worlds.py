"""Buildings from ``dialnav.world`` as drive scenes: a suite's generated floors or any map_server
map, with a route covering every hallway of the extracted hallway graph."""

from __future__ import annotations

import math
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.data.nav.scene import DriveScene
from dialnav.types import FloatArray
from dialnav.world import HallwayGraph, World, load_map, make_world
from dialnav.world.suites import SUITES
from dialnav.world.topology import extract_topology

__all__ = ["coverage_route", "map_scene", "scene_from_world", "suite_specs"]


def coverage_route(graph: HallwayGraph, start: int | None = None) -> FloatArray:
    """A route ``(K, 2)`` along the hallway centres that drives every hallway.

    Depth-first from ``start`` (a dead end by default): each hallway is driven out and back, so
    the robot turns in junction centres and at the ends of dead ends, like the paper's operator.
    """
    if not graph.edges:
        return np.asarray([[n.x, n.y] for n in graph.nodes[:1]] * 2, dtype=np.float64)
    dead = [n.id for n in graph.nodes if n.kind == "dead-end"]
    first = start if start is not None else (dead[0] if dead else graph.nodes[0].id)
    by_id = {n.id: n for n in graph.nodes}
    edges = {e.id: e for e in graph.edges}
    used: set[int] = set()
    seen = {first}
    legs: list[FloatArray] = []

    def leg(edge_id: int, frm: int) -> FloatArray:
        e = edges[edge_id]
        return e.polyline if e.a == frm else e.polyline[::-1]

    def visit(node: int) -> None:
        for edge_id in by_id[node].edges:
            if edge_id in used:
                continue
            used.add(edge_id)
            out = leg(edge_id, node)
            legs.append(out)
            other = edges[edge_id].other(node)
            if other not in seen:
                seen.add(other)
                visit(other)
            legs.append(out[::-1])

    visit(first)
    pts = np.concatenate(legs)
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])
    return np.asarray(pts[keep], dtype=np.float64)


def scene_from_world(world: World, graph: HallwayGraph | None = None) -> DriveScene:
    """A scene that covers every hallway of ``world`` (graph extracted unless given)."""
    graph = graph if graph is not None else extract_topology(world)
    nodes = graph.nodes
    return DriveScene(
        world.name,
        world.grid,
        coverage_route(graph),
        np.asarray([[n.x, n.y] for n in nodes], dtype=np.float64).reshape(-1, 2),
        tuple(n.kind for n in nodes),
        {"world": world.name, **{k: v for k, v in world.meta.items() if _plain(v)}},
    )


def map_scene(yaml_path: str | Path) -> DriveScene:
    """A scene of any map_server map (YAML + PGM/PNG)."""
    return scene_from_world(load_map(yaml_path))


def _plain(value: Any) -> bool:
    return isinstance(value, str | int | float | bool) and not (
        isinstance(value, float) and not math.isfinite(value)
    )


def _world_scene(suite: str, index: int) -> DriveScene:
    return scene_from_world(make_world(suite, index))


def suite_specs(suite: str, n: int, seed: int) -> list[tuple[str, dict[str, Any], Any]]:
    """``n`` buildings of a ``dialnav.world`` suite, chosen by ``seed`` (distinct indices)."""
    size = SUITES[suite].size
    indices = np.random.default_rng(seed).choice(size, size=min(n, size), replace=False)
    return [
        (
            f"{suite}-{int(i):04d}",
            {"suite": suite, "index": int(i)},
            partial(_world_scene, suite, int(i)),
        )
        for i in sorted(indices)
    ]
