"""World buildings and map_server maps as drive scenes with a route covering every hallway."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest

from dialnav.data.nav.worlds import map_scene, route_of, scene_from_world
from dialnav.world import make_world
from dialnav.world.topology import extract_topology

MAPS = Path(__file__).resolve().parents[3] / "../shared/maps"


def _covered(route: np.ndarray, polyline: np.ndarray, tol: float = 0.3) -> bool:
    d = np.hypot(polyline[:, None, 0] - route[None, :, 0], polyline[:, None, 1] - route[None, :, 1])
    return bool((d.min(axis=1) < tol).all())


def test_route_drives_every_hallway_and_starts_at_a_dead_end() -> None:
    world = make_world("office-train-v0", 1)
    graph = extract_topology(world)
    route = route_of(graph)
    dense = np.concatenate(
        [
            np.linspace(a, b, max(2, int(np.hypot(*(b - a)) / 0.1)))
            for a, b in itertools.pairwise(route)
        ]
    )
    assert all(_covered(dense, e.polyline) for e in graph.edges)
    first = min(graph.nodes, key=lambda n: np.hypot(n.x - route[0, 0], n.y - route[0, 1]))
    assert first.kind == "dead-end"
    length = np.hypot(*np.diff(route, axis=0).T).sum()
    assert graph.total_length <= length <= 2.5 * graph.total_length


def test_scene_from_world_carries_junctions() -> None:
    scene = scene_from_world(make_world("office-train-v0", 1))
    assert len(scene.kinds) == len(scene.junctions) > 3
    assert "dead-end" in scene.kinds


@pytest.mark.parametrize("path", ["willow_garage/willow.yaml", "ut_gdc_floor2/gdc2.yaml"])
def test_real_maps_become_scenes(path: str) -> None:
    yaml_path = MAPS / path
    if not yaml_path.is_file():
        pytest.skip(f"real map {yaml_path} not present")
    scene = map_scene(yaml_path)
    assert len(scene.route) > 10
    assert len(scene.kinds) > 5
