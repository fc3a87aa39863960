from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.errors import NavigationError
from dialnav.world.graph import Edge, HallwayGraph, Node, kind_of
from dialnav.world.turns import BACK, TABLE_VI, branch_directions, intersection_types

coords = st.floats(-20.0, 20.0, allow_nan=False)
polylines = st.lists(st.tuples(coords, coords), min_size=2, max_size=6).filter(
    lambda pts: all(math.dist(a, b) > 1e-3 for a, b in itertools.pairwise(pts))
)


@settings(max_examples=200, deadline=None)
@given(polylines, coords, coords)
def test_project_finds_the_closest_centreline_point(pts, x, y):
    e = Edge(0, 0, 1, np.array(pts, dtype=float), 2.0)
    s, dist, lateral = e.project(x, y)
    assert 0.0 <= s <= e.length + 1e-9
    px, py = e.point_at(s)
    assert math.hypot(x - px, y - py) == pytest.approx(dist, abs=1e-6)
    assert abs(lateral) <= dist + 1e-9
    # no point of the polyline (sampled densely) is closer
    dense = [e.point_at(t) for t in np.linspace(0.0, e.length, 400)]
    assert dist <= min(math.hypot(x - qx, y - qy) for qx, qy in dense) + 1e-6


@given(st.floats(-math.pi, math.pi), st.floats(0.5, 10.0), st.floats(-3.0, 3.0))
def test_lateral_sign_is_left_of_travel(theta, length, offset):
    pts = np.array([[0.0, 0.0], [length * math.cos(theta), length * math.sin(theta)]])
    e = Edge(0, 0, 1, pts, 2.0)
    mid = pts.mean(axis=0)
    x, y = mid[0] - math.sin(theta) * offset, mid[1] + math.cos(theta) * offset
    _, _, lateral = e.project(x, y)
    assert lateral == pytest.approx(offset, abs=1e-9)
    assert math.cos(e.heading_at(length / 2) - theta) == pytest.approx(1.0)


def test_table_vi_has_every_row_and_back_matters():
    assert len(TABLE_VI) == 15
    assert intersection_types({"left"}) == {"int-L", "end", "int-B", "elbow"}
    assert intersection_types({"left", "right"}) == {"int-L", "int-R", "end", "int-B"}
    assert intersection_types({"forward", "left"}) == {"int-L", "int-B"}
    assert intersection_types(set()) == {"end", "int-B"}
    assert intersection_types({"left", "right"}, arrived=False) == {"hallway", "int-L", "int-R"}
    assert all(BACK not in v for v in TABLE_VI.values())


@pytest.mark.parametrize(
    ("headings", "expect"),
    [
        ((math.pi, 0.0, math.pi / 2, -math.pi / 2), {"forward": 1, "left": 2, "right": 3}),
        ((math.pi, math.pi / 2, -math.pi / 2), {"left": 1, "right": 2}),
        ((math.pi, 0.3, 2.0), {"forward": 1, "left": 2}),
        ((math.pi, 0.2, -0.3), {"forward": 1, "right": 2}),  # the Y's other arm counts as right
        ((math.pi, 1.2, 2.0, -1.6), {"left": 1, "right": 3}),  # the left nearest square wins
    ],
)
def test_branch_directions(headings, expect):
    node = Node(0, 0.0, 0.0, kind_of(len(headings)), 1.0, tuple(range(len(headings))), headings)
    # arriving through branch 0 (which leaves towards -x), so driving towards +x
    assert branch_directions(node, 0, 0.0) == expect


def test_kind_of():
    assert [kind_of(n) for n in (1, 2, 3, 4, 5, 7)] == [
        "dead-end",
        "elbow",
        "T",
        "4-way",
        "hub",
        "hub",
    ]
    assert kind_of(2, bent=False) == "pass"


def test_empty_graph_cannot_project():
    with pytest.raises(NavigationError):
        HallwayGraph((), ()).project(0.0, 0.0)
