"""Buildings from ``dialnav.world`` as drive scenes: a suite's generated floors or any map_server
map, with a route covering every hallway of the extracted hallway graph."""

from __future__ import annotations

import math
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.data.nav.scene import DriveScene
from dialnav.errors import ConfigError
from dialnav.types import FloatArray, Pose2D
from dialnav.world import HallwayGraph, World, coverage_route, load_map, make_world
from dialnav.world.suites import SUITES
from dialnav.world.topology import extract_topology

__all__ = ["map_scene", "route_of", "scene_from_world", "suite_specs"]


def route_of(graph: HallwayGraph) -> FloatArray:
    """Waypoints ``(K, 2)`` of the world's coverage drive, from a dead end when there is one
    (the largest connected part of the graph when it has several)."""
    if not graph.edges:
        raise ConfigError("the map's hallway graph has no hallways to drive")
    starts = [n for n in graph.nodes if n.kind == "dead-end" and n.edges] or [
        n for n in graph.nodes if n.edges
    ]
    best: FloatArray | None = None
    for node in starts[:8]:  # a few candidates: the route covers the start's connected part
        e = graph.edges[node.edges[0]]
        heading = node.heading_of(e.id)
        poses = coverage_route(graph, Pose2D(node.x, node.y, heading))
        pts = np.asarray([(p.x, p.y) for p in poses], dtype=np.float64)
        if best is None or _length(pts) > _length(best):
            best = pts
    assert best is not None
    keep = np.concatenate([[True], np.hypot(*np.diff(best, axis=0).T) > 1e-6])
    return np.asarray(best[keep], dtype=np.float64)


def _length(pts: FloatArray) -> float:
    return float(np.hypot(*np.diff(pts, axis=0).T).sum())


def scene_from_world(world: World, graph: HallwayGraph | None = None) -> DriveScene:
    """A scene that covers every hallway of ``world`` (graph extracted unless given)."""
    graph = graph if graph is not None else extract_topology(world)
    nodes = graph.nodes
    return DriveScene(
        world.name,
        world.grid,
        route_of(graph),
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
