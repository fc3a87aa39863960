"""World benchmark: building generation and hallway-graph extraction, per building.

Baseline (same process): loading the real UT GDC floor-2 map (1800 × 1400 cells) from
``../shared/maps`` when present, else saving and reloading a generated floor — the cost of
getting any map into memory, which a generated building should not dwarf.

It also prints the topology's quality: on generated floors, the share of the generator's own
junctions found at the right place (< 1.5 m) with the right kind, and extra nodes per floor; on
every floor, how often a random trial's true plan executes to the goal hallway.
"""

from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.common import report_ratio
from dialnav.errors import NavigationError
from dialnav.world import (
    HallwayGraph,
    World,
    execute_plan,
    extract_topology,
    load_map,
    make_world,
    route_plan,
    sample_goal,
    sample_start,
    save_map,
)

MAPS = Path(__file__).resolve().parents[1] / "../shared/maps"
REAL = MAPS / "ut_gdc_floor2/gdc2.yaml"
BUILDINGS = 10
TRIALS = 40  # random start/goal pairs per floor


def _mean_seconds(fn: object, args: list[tuple[object, ...]]) -> float:
    start = time.perf_counter()
    for a in args:
        fn(*a)  # type: ignore[operator]
    return (time.perf_counter() - start) / len(args)


def main() -> None:
    """Print per-building times (ms) and their ratio to loading one map."""
    with tempfile.TemporaryDirectory() as tmp:
        if REAL.is_file():
            base_name, path = "load gdc2 (real map)", REAL
        else:
            base_name = "load a saved office-test-v0 floor"
            path = save_map(make_world("office-test-v0", 0), tmp, "floor")
        load_map(path)  # warm the caches once
        baseline = _mean_seconds(load_map, [(path,)] * 3) * 1e3
    print(f"baseline: {base_name}: {baseline:.1f} ms")
    for suite in ("office-train-v0", "office-test-v0"):
        idx = [(suite, i) for i in range(BUILDINGS)]
        gen = _mean_seconds(make_world, idx) * 1e3
        worlds = [(make_world(*a),) for a in idx]
        topo = _mean_seconds(extract_topology, worlds) * 1e3
        report_ratio(f"{suite} generate (ms/building, lower is better)", gen, baseline, "ms")
        report_ratio(f"{suite} topology (ms/building, lower is better)", topo, baseline, "ms")
    if REAL.is_file():
        real = load_map(REAL)
        topo = _mean_seconds(extract_topology, [(real,)] * 2) * 1e3
        report_ratio("gdc2 topology (ms, lower is better)", topo, baseline, "ms")
    _quality()


def _junction_match(world: World, graph: HallwayGraph) -> tuple[int, int]:
    """(truth junctions found with the right kind within 1.5 m, graph nodes not matched)."""
    found: set[int] = set()
    for j in world.junctions:
        n = min(graph.nodes, key=lambda n: math.hypot(n.x - j.x, n.y - j.y))
        if math.hypot(n.x - j.x, n.y - j.y) < 1.5 and n.kind == j.kind:
            found.add(n.id)
    return len(found), len(graph.nodes) - len(found)


def _routes(graph: HallwayGraph, seed: int) -> tuple[int, int]:
    """(trials a plan can describe, of those the ones whose plan executes to the goal hallway)."""
    rng = np.random.default_rng(seed)
    planned = reached = 0
    for _ in range(TRIALS):
        start = sample_start(graph, rng, yaw_jitter=math.pi)
        goal = sample_goal(graph, rng)
        try:
            plan = route_plan(graph, start, goal)
        except NavigationError:
            continue
        planned += 1
        reached += execute_plan(graph, start, plan).reaches(graph.project(*goal).edge)
    return planned, reached


def _quality() -> None:
    for suite in ("office-train-v0", "office-test-v0"):
        truth = found = extra = planned = reached = 0
        for i in range(BUILDINGS):
            world = make_world(suite, i)
            graph = extract_topology(world)
            f, x = _junction_match(world, graph)
            p, r = _routes(graph, i)
            truth, found, extra = truth + len(world.junctions), found + f, extra + x
            planned, reached = planned + p, reached + r
        print(
            f"{suite} topology: {found}/{truth} junctions found, {extra / BUILDINGS:.1f} extra "
            f"nodes per floor; routes: {planned}/{BUILDINGS * TRIALS} describable, "
            f"{reached}/{planned} executed to the goal hallway"
        )
    for path in sorted(MAPS.glob("*/*.yaml")):
        world = load_map(path)
        graph = extract_topology(world)
        planned, reached = _routes(graph, 0)
        counts = ", ".join(f"{k} {v}" for k, v in graph.kind_counts().items() if v)
        print(
            f"{world.name}: {counts}; {len(graph.edges)} hallways, {graph.total_length:.0f} m; "
            f"routes: {planned}/{TRIALS} describable, {reached}/{planned} executed to the goal "
            "hallway"
        )


if __name__ == "__main__":
    main()
