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


def test_varied_floors_are_training_floors_turned_ragged_or_wide() -> None:
    from dialnav.data.nav.worlds import WIDE_TRAIN, Variation, varied_specs

    specs = varied_specs(40, seed=3)
    assert varied_specs(40, seed=3)[0][0] == specs[0][0]  # deterministic
    facts = [f for _, f, _ in specs]
    assert {f["suite"] for f in facts} == {"office-train-v0", WIDE_TRAIN.id}
    assert all(f["index"] >= Variation().skip_below for f in facts)  # not the dev trial floors
    assert all(abs(f["rotate_deg"]) <= 45.0 for f in facts)
    assert any(f["rotate_deg"] == 0.0 for f in facts)
    assert any(f["speckle"] > 0 for f in facts)
    pairs = [(f["suite"], f["index"]) for f in facts]
    assert len(set(pairs)) == len(pairs)
    assert WIDE_TRAIN.config.hall_width_m == (1.5, 4.0)


def test_a_turned_ragged_floor_is_a_drivable_scene() -> None:
    from dialnav.data.nav.worlds import _varied_scene

    upright = _varied_scene("office-train-v0", 20, 0.0, 0.0)
    turned = _varied_scene("office-train-v0", 20, 30.0, 0.3)
    assert turned.grid.data.shape != upright.grid.data.shape  # the grid grew to hold the turn
    assert len(turned.kinds) == len(upright.kinds)
    length = [np.hypot(*np.diff(s.route, axis=0).T).sum() for s in (upright, turned)]
    assert length[1] == pytest.approx(length[0], rel=0.15)
    # The turned route runs at ±30° to the grid: its longest legs are not axis-aligned.
    legs = np.diff(turned.route, axis=0)
    heading = np.degrees(np.arctan2(legs[:, 1], legs[:, 0])) % 90.0
    assert np.median(heading) == pytest.approx(30.0, abs=3.0)


def test_training_suites_refuse_test_buildings() -> None:
    from dialnav.data.nav.build import NavDataConfig, scene_specs

    names = [n for n, _, _ in scene_specs(NavDataConfig("office-train-varied-v0", 6))]
    assert len(names) == 6
    assert not any("test" in n for n in names)
