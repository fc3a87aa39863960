from __future__ import annotations

import math

import numpy as np
import pytest
from tests.world.shapes import ELL, PLUS, TEE, corridor_world

from dialnav.errors import MapFormatError
from dialnav.world import load_map, make_world
from dialnav.world.topology import TopologyConfig, extract_topology

BUILDINGS = [(s, i) for s in ("office-train-v0", "office-test-v0") for i in range(3)]


@pytest.mark.parametrize(
    ("rects", "kinds"),
    [
        (PLUS, {"4-way": 1, "dead-end": 4}),
        (TEE, {"T": 1, "dead-end": 3}),
        (ELL, {"elbow": 1, "dead-end": 2}),
    ],
)
def test_simple_shapes(rects, kinds):
    g = extract_topology(corridor_world(rects))
    counts = {k: v for k, v in g.kind_counts().items() if v}
    assert counts == kinds
    hub = next(n for n in g.nodes if n.kind != "dead-end")
    assert math.hypot(hub.x - 15.0, hub.y - 15.0) < 0.5
    for e in g.edges:
        assert 1.7 < e.width < 2.2


def test_speckle_and_alcoves_do_not_change_the_graph():
    w = corridor_world([*PLUS, (6.0, 16.0, 8.0, 17.0)])  # a 1 m deep alcove off the west arm
    data = w.grid.data.copy()
    rng = np.random.default_rng(0)
    rows, cols = np.nonzero(data == 0)
    pick = rng.choice(len(rows), 60, replace=False)
    data[rows[pick], cols[pick]] = 100  # single-cell SLAM specks
    noisy = type(w)("noisy", type(w.grid)(data, w.resolution))
    g = extract_topology(noisy)
    assert {k: v for k, v in g.kind_counts().items() if v} == {"4-way": 1, "dead-end": 4}


@pytest.mark.parametrize("case", BUILDINGS)
def test_generated_junctions_are_found(case):
    w = make_world(*case)
    g = extract_topology(w)
    matched = set()
    for j in w.junctions:
        n = min(g.nodes, key=lambda n: math.hypot(n.x - j.x, n.y - j.y))
        assert math.hypot(n.x - j.x, n.y - j.y) < 1.5, j
        assert n.kind == j.kind, j
        matched.add(n.id)
    assert len(g.nodes) - len(matched) <= 2


@pytest.mark.parametrize("case", BUILDINGS[:2] + BUILDINGS[3:5])
def test_graph_is_consistent(case):
    w = make_world(*case)
    g = extract_topology(w)
    for n in g.nodes:
        assert n.id == g.nodes.index(n)
        assert len(n.edges) == len(n.headings)
        assert w.is_free(n.x, n.y)
        for e in n.edges:
            assert n.id in (g.edges[e].a, g.edges[e].b)
    for e in g.edges:
        a, b = g.nodes[e.a], g.nodes[e.b]
        assert np.allclose(e.polyline[0], (a.x, a.y))
        assert np.allclose(e.polyline[-1], (b.x, b.y))
        assert e.id in a.edges
        assert e.id in b.edges
        assert w.is_free_many(e.polyline).all()
        assert e.width >= 2 * 0.45


def test_nothing_wide_enough_raises():
    w = corridor_world([(5.0, 5.0, 5.6, 20.0)])  # a 0.6 m slot: too narrow for the robot
    with pytest.raises(MapFormatError, match="wider than the robot"):
        extract_topology(w)


def test_config_validation():
    with pytest.raises(ValueError, match="robot_radius_m"):
        TopologyConfig(robot_radius_m=0.0)


REAL_BOUNDS = {"willow": (20, 90), "gdc2": (10, 50)}  # junctions (all but dead ends)


def test_real_maps_have_a_sensible_graph(real_map_path):
    w = load_map(real_map_path)
    g = extract_topology(w)
    counts = g.kind_counts()
    junctions = sum(v for k, v in counts.items() if k != "dead-end")
    lo, hi = REAL_BOUNDS[w.name]
    assert lo <= junctions <= hi, counts
    assert counts["dead-end"] >= 5
    assert g.total_length > 200.0
    assert all(w.is_free(n.x, n.y) for n in g.nodes)
