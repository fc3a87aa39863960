"""Buildings from ``dialnav.world`` as drive scenes: a suite's generated floors or any map_server
map, with a route covering every hallway of the extracted hallway graph.

``varied_specs`` draws training-family floors the way the runtime may meet them: turned by any
angle against the map grid (a wall at 30° is a staircase of cells, unlike an axis-aligned one),
some with ragged walls, some with the training generator's hallway-width range widened — the
variation the development trial suites (rotated, ragged) test the runtime against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.data.nav.scene import DriveScene
from dialnav.errors import ConfigError
from dialnav.types import FloatArray, Pose2D
from dialnav.world import HallwayGraph, World, coverage_route, load_map, make_world
from dialnav.world.suites import SUITES, Suite
from dialnav.world.topology import extract_topology
from dialnav.world.variants import rotated, speckled

__all__ = [
    "WIDE_TRAIN",
    "Variation",
    "map_scene",
    "route_of",
    "scene_from_world",
    "suite_specs",
    "varied_specs",
]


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


# The training family with the hallway-width range widened to 1.5-4.0 m and up to two lobbies
# (its own family key: none of its floors is an office-train-v0 or office-test-v0 floor).
WIDE_TRAIN = Suite(
    "office-train-wide-v0",
    replace(SUITES["office-train-v0"].config, hall_width_m=(1.5, 4.0), lobbies=(0, 2)),
    key=0x7241_71DE,
    description="training floors, widths 1.5-4.0 m, up to two lobbies",
)
if WIDE_TRAIN.key in {s.key for s in SUITES.values()}:
    raise RuntimeError("the wide training family shares a key with a registered suite")


@dataclass(frozen=True, slots=True)
class Variation:
    """How :func:`varied_specs` varies training floors (shares are per building)."""

    max_rotation_deg: float = 45.0  # turned uniformly in ±this (90° turns look axis-aligned)
    upright_share: float = 0.2  # left unturned
    speckle_share: float = 0.35  # given ragged walls …
    speckle: tuple[float, float] = (0.15, 0.35)  # … with this fraction of wall-side cells
    wide_share: float = 0.35  # drawn from WIDE_TRAIN instead of office-train-v0
    skip_below: int = 12  # indices below this are the development trial suites' floors


def _varied_scene(suite: str, index: int, rotate_deg: float, speckle: float) -> DriveScene:
    world = WIDE_TRAIN.world(index) if suite == WIDE_TRAIN.id else make_world(suite, index)
    if rotate_deg:
        world = rotated(world, rotate_deg)
    return scene_from_world(speckled(world, speckle) if speckle else world)


def varied_specs(
    n: int, seed: int, variation: Variation | None = None
) -> list[tuple[str, dict[str, Any], Any]]:
    """``n`` training floors, each drawn (by ``seed``) from office-train-v0 or WIDE_TRAIN, then
    turned and given ragged walls as ``variation`` says; indices are distinct per family, and the
    order is shuffled so a build interrupted early still holds every kind of floor."""
    var = variation or Variation()
    gen = np.random.default_rng([seed, 0x5A7])
    wide = gen.random(n) < var.wide_share
    specs = []
    for family, count in (
        ("office-train-v0", int((~wide).sum())),
        (WIDE_TRAIN.id, int(wide.sum())),
    ):
        pool = np.arange(var.skip_below, SUITES["office-train-v0"].size)
        for index in sorted(gen.choice(pool, size=min(count, len(pool)), replace=False)):
            turn = (
                0.0
                if gen.random() < var.upright_share
                else float(np.round(gen.uniform(-1, 1) * var.max_rotation_deg, 1))
            )
            rough = (
                float(np.round(gen.uniform(*var.speckle), 2))
                if gen.random() < var.speckle_share
                else 0.0
            )
            name = (
                f"{family}-{int(index):04d}"
                + (f"-rot{turn:+g}" if turn else "")
                + (f"-speckle{rough:g}" if rough else "")
            )
            facts = {"suite": family, "index": int(index), "rotate_deg": turn, "speckle": rough}
            specs.append((name, facts, partial(_varied_scene, family, int(index), turn, rough)))
    return [specs[i] for i in gen.permutation(len(specs))]  # families mixed: a cut build is too
