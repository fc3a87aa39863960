from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest
from tests.world.shapes import ELL, PLUS, TEE, TWO_LEFTS, corridor_world

from dialnav.errors import NavigationError, PlanError
from dialnav.plan import Plan
from dialnav.types import Pose2D
from dialnav.world import load_map, make_world
from dialnav.world.coverage import coverage_route, sample_goal, sample_start
from dialnav.world.routes import execute_plan, route_plan, sample_trial
from dialnav.world.topology import extract_topology

NORTH, SOUTH, EAST, WEST = math.pi / 2, -math.pi / 2, 0.0, math.pi


@pytest.fixture(scope="module")
def graphs():
    shapes = {"plus": PLUS, "tee": TEE, "ell": ELL, "two_lefts": TWO_LEFTS}
    return {k: extract_topology(corridor_world(v)) for k, v in shapes.items()}


@pytest.mark.parametrize(
    "case",
    [
        ("plus", (15, 6, NORTH), (24, 14.4), "[forward, int-R, right, goal-R]", None),
        (
            "plus",
            (15, 6, NORTH),
            (15, 24),
            "[forward, int-L, forward, goal-F]",
            "[forward, goal-F]",
        ),
        ("plus", (15, 6, SOUTH), (6, 15.6), "[turn-around, int-L, left, goal-R]", None),
        ("tee", (15, 6, NORTH), (6, 15.6), "[forward, end, left, goal-R]", None),
        ("tee", (6, 15, EAST), (24, 15), "[forward, int-R, forward, goal-F]", "[forward, goal-F]"),
        ("tee", (6, 15, SOUTH), (24, 15), "[left, int-R, forward, goal-F]", "[left, goal-F]"),
        ("ell", (15, 6, NORTH), (24, 15.6), "[forward, elbow, right, goal-L]", None),
        (
            "two_lefts",
            (15, 5, NORTH),
            (6, 20.6),
            "[forward, int-L, forward, int-L, left, goal-R]",
            "[forward, int-L, forward, int-L, left, goal-R]",
        ),
        ("two_lefts", (15, 5, NORTH), (6, 10.6), "[forward, int-L, left, goal-R]", None),
    ],
)
def test_true_plans(graphs, case):
    shape, start, goal, plan, minimal = case
    g = graphs[shape]
    pose = Pose2D(*start)
    assert str(route_plan(g, pose, goal)) == plan
    assert str(route_plan(g, pose, goal, minimal=True)) == (minimal or plan)
    goal_edge = g.project(*goal).edge
    for text in {plan, minimal or plan}:
        out = execute_plan(g, pose, Plan.parse(text))
        assert out.ok
        assert out.reaches(goal_edge)


@pytest.mark.parametrize(
    ("plan", "step", "reason"),
    [
        ("[forward, elbow, left, goal-F]", 1, "ended at junction"),
        ("[forward, int-L, forward, goal-F]", 1, "no way forward"),
        ("[forward, end, right, int-L, left, goal-F]", 2, "ended at junction"),
        ("[turn-around, end, left, goal-F]", 1, "no way left"),
    ],
)
def test_execute_plan_failures(graphs, plan, step, reason):
    out = execute_plan(graphs["tee"], Pose2D(15, 6, NORTH), Plan.parse(plan))
    assert not out.ok
    assert out.failed_step == step
    assert reason in out.reason
    assert not out.reaches(out.edge)


def test_execute_turn_around_and_either(graphs):
    g = graphs["ell"]
    out = execute_plan(
        g, Pose2D(15, 6, SOUTH), Plan.parse("[forward, turn-around, elbow, either, goal-F]")
    )
    assert out.ok
    assert out.reaches(g.project(24, 15).edge)
    assert out.entry == pytest.approx((g.nodes[out.junctions[-1]].x, g.nodes[out.junctions[-1]].y))


def test_incomplete_plan_is_rejected(graphs):
    with pytest.raises(PlanError, match="complete"):
        execute_plan(graphs["tee"], Pose2D(15, 6, NORTH), Plan.parse("[forward, end, left, ?]"))


def random_pairs(g, rng, n):
    for _ in range(n):
        start = sample_start(g, rng, margin=0.5, yaw_jitter=math.pi)
        yield start, sample_goal(g, rng, margin=0.5)


@pytest.mark.parametrize(
    "case",
    [("office-train-v0", 0), ("office-train-v0", 1), ("office-test-v0", 0), ("office-test-v0", 2)],
)
def test_route_then_execute_reaches_goal_hallway(case):
    w = make_world(*case)
    g = extract_topology(w)
    rng = np.random.default_rng(case[1])
    for start, goal in random_pairs(g, rng, 40):
        goal_edge = g.project(*goal).edge
        full = route_plan(g, start, goal)
        short = route_plan(g, start, goal, minimal=True)
        assert len(short) <= len(full)
        for plan in (full, short):
            out = execute_plan(g, start, plan)
            assert out.ok, (plan, out.reason)
            assert out.reaches(goal_edge), plan


def test_real_map_routes(real_map_path):
    w = load_map(real_map_path)
    g = extract_topology(w)
    rng = np.random.default_rng(1)
    planned = 0
    for start, goal in random_pairs(g, rng, 30):
        try:
            plan = route_plan(g, start, goal)
        except NavigationError:  # a hub can hide a branch from every plan
            continue
        planned += 1
        out = execute_plan(g, start, plan)
        assert out.reaches(g.project(*goal).edge), plan
    assert planned >= (28 if w.name == "gdc2" else 18)


@pytest.mark.parametrize("case", [("office-train-v0", 2), ("office-test-v0", 1)])
def test_coverage_route_drives_every_hallway(case):
    w = make_world(*case)
    g = extract_topology(w)
    start = sample_start(g, np.random.default_rng(0))
    poses = coverage_route(g, start, spacing=0.5)
    xy = np.array([(p.x, p.y) for p in poses])
    assert np.hypot(*np.diff(xy, axis=0).T).max() <= 0.5 + 1e-9
    assert w.is_free_many(xy).all()
    assert math.hypot(xy[0, 0] - start.x, xy[0, 1] - start.y) < 1e-6
    for e in g.edges:
        for s in np.linspace(0, e.length, 7):
            x, y = e.point_at(s)
            assert np.hypot(xy[:, 0] - x, xy[:, 1] - y).min() < 0.3
    # headings follow the drive: each step points along the yaw of the pose it leaves
    for p, q in pairwise(poses):
        d = math.hypot(q.x - p.x, q.y - p.y)
        if d > 1e-6:
            assert math.cos(math.atan2(q.y - p.y, q.x - p.x) - p.yaw) > 0.99


def test_placement_is_in_hallways():
    w = make_world("office-test-v0", 4)
    g = extract_topology(w)
    rng = np.random.default_rng(3)
    for _ in range(30):
        start, goal = sample_start(g, rng), sample_goal(g, rng)
        assert w.is_free(start.x, start.y)
        assert w.is_free(*goal)
        assert g.project(*goal).distance > 0.2


@pytest.mark.parametrize("min_turns", [0, 2])
def test_sample_trial(min_turns):
    g = extract_topology(make_world("office-test-v0", 5))
    rng = np.random.default_rng(min_turns)
    for _ in range(5):
        trial = sample_trial(g, rng, min_turns=min_turns, yaw_jitter=0.3)
        turns = [s for s in trial.plan.segments[0].steps if s[-1] != "forward"]
        assert len(turns) >= min_turns
        assert execute_plan(g, trial.start, trial.plan).reaches(trial.goal_edge)


def test_sample_trial_gives_up_with_a_typed_error():
    g = extract_topology(corridor_world(ELL))
    with pytest.raises(NavigationError, match="at least 3 turn"):
        sample_trial(g, np.random.default_rng(0), min_turns=3, tries=20)
