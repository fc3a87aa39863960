from __future__ import annotations

import math

import pytest
from tests.eval.trials.conftest import NORTH, Building, FakeRun
from tests.world.shapes import corridor_world

from dialnav.eval.trials.scoring import (
    Outcome,
    crash_score,
    driving_distance,
    hallway_start,
    score_run,
    usable_plan,
)
from dialnav.plan import Plan
from dialnav.types import Pose2D
from dialnav.world import execute_plan, extract_topology

START = Pose2D(15.0, 6.0, NORTH)  # in the T's stem, facing the crossing
GOAL = (6.0, 15.6)  # a door in the west arm
TRUE = "[forward, end, left, goal-R]"
WEST = Pose2D(12.5, 15.0, math.pi)  # 2.5 m into the west arm
EAST = Pose2D(17.5, 15.0, 0.0)
JUNCTION = Pose2D(15.0, 15.0, math.pi)


def score(tee: Building, plan: str, pose: Pose2D, report: str = "done", collisions: int = 0):
    goal_edge = tee.graph.project(*GOAL).edge
    entry = execute_plan(tee.graph, START, Plan.parse(TRUE)).entry
    run = FakeRun(Plan.parse(plan), pose, report, collisions)
    return score_run(tee.graph, tee.world, START, goal_edge=goal_edge, goal_entry=entry, run=run)


@pytest.mark.parametrize(
    ("plan", "pose", "report", "outcome"),
    [
        (TRUE, WEST, "done", Outcome.COMPLETE_SUCCESS),
        ("[forward, int-L, left, goal-F]", WEST, "done", Outcome.COMPLETE_SUCCESS),
        (TRUE, START, "done", Outcome.DIALOGUE_ONLY),
        (TRUE, EAST, "done", Outcome.DIALOGUE_ONLY),
        (TRUE, WEST, "cannot_follow", Outcome.DIALOGUE_ONLY),
        ("[forward, end, right, goal-F]", EAST, "done", Outcome.NAVIGATION_ONLY),
        ("[forward, end, right, goal-F]", WEST, "done", Outcome.COMPLETE_FAILURE),
        # Impossible here: at the T there is no way straight on. Saying so is navigation success.
        ("[forward, int-L, forward, goal-F]", JUNCTION, "cannot_follow", Outcome.NAVIGATION_ONLY),
        ("[forward, int-L, forward, goal-F]", WEST, "done", Outcome.COMPLETE_FAILURE),
        # The dialogue gave up: the robot drives the usable prefix (or nothing) and says so.
        ("[?]", START, "incomplete_plan", Outcome.NAVIGATION_ONLY),
        ("[?]", WEST, "incomplete_plan", Outcome.COMPLETE_FAILURE),
        ("[forward, end, left, ?]", WEST, "incomplete_plan", Outcome.NAVIGATION_ONLY),
        ("[forward, end, left, ?]", WEST, "done", Outcome.COMPLETE_FAILURE),
    ],
)
def test_table_vii_outcomes(tee: Building, plan: str, pose: Pose2D, report: str, outcome: Outcome):
    result = score(tee, plan, pose, report)
    assert result.outcome is outcome
    assert result.complete_success == (outcome is Outcome.COMPLETE_SUCCESS)
    assert (result.reasons == ()) == (outcome is Outcome.COMPLETE_SUCCESS)


def test_navigation_error_is_the_driving_distance_to_the_goal_hallway_start(tee: Building):
    # The west arm starts where it leaves the T's 2 m square, 1 m west of the junction centre.
    result = score(tee, TRUE, WEST)
    assert result.nav_error_m == pytest.approx(1.5, abs=0.2)
    assert score(tee, TRUE, Pose2D(14.0, 15.0, math.pi)).nav_error_m == pytest.approx(0, abs=0.2)
    far = score(tee, TRUE, START)
    assert far.nav_error_m is not None
    assert far.nav_error_m == pytest.approx(math.hypot(1.0, 9.0), abs=0.4)


@pytest.mark.parametrize(
    ("width", "start_x"),
    [(2.0, 14.0), (4.0, 13.0)],
)
def test_the_goal_hallway_starts_where_the_crossing_hallway_ends(width: float, start_x: float):
    # A 2 m west arm off a north-south hallway ``width`` m wide: it starts at that hallway's
    # west wall, not at the junction centre (x = 15).
    w = width / 2
    world = corridor_world([(15 - w, 3.0, 15 + w, 27.0), (3.0, 14.0, 15.0, 16.0)])
    graph = extract_topology(world)
    arm = graph.project(6.0, 15.0).edge
    node = next(n for n in graph.nodes if math.hypot(n.x - 15.0, n.y - 15.0) < 1.0)
    x, y = hallway_start(graph, world, arm, (node.x, node.y))
    assert x == pytest.approx(start_x, abs=0.3)
    assert y == pytest.approx(15.0, abs=0.3)
    # An entry inside the hallway (a route with no turn starts there) is its own start.
    assert hallway_start(graph, world, arm, (8.0, 15.0)) == (8.0, 15.0)


@pytest.mark.parametrize(("report", "collisions"), [("done", 1), ("collision", 1), ("timeout", 0)])
def test_collisions_and_timeouts_fail_navigation(tee: Building, report: str, collisions: int):
    result = score(tee, TRUE, WEST, report, collisions)
    assert result.dialogue_success
    assert not result.navigation_success
    assert result.outcome is Outcome.DIALOGUE_ONLY
    assert any(report in r for r in result.reasons)


def test_stopping_in_the_junction_is_not_being_in_the_new_hallway(tee: Building):
    assert not score(tee, TRUE, JUNCTION).navigation_success


def test_reasons_name_what_failed(tee: Building):
    result = score(tee, "[forward, end, right, goal-F]", WEST)
    assert any("dialogue" in r and "hallway" in r for r in result.reasons)
    assert any(r.startswith("navigation: stopped") for r in result.reasons)
    assert score(tee, "[forward, int-L, forward, goal-F]", WEST).plan_possible is False


def test_crash_is_a_complete_failure():
    result = crash_score("crash: boom")
    assert result.outcome is Outcome.COMPLETE_FAILURE
    assert result.reasons == ("crash: boom",)
    assert result.to_json()["outcome"] == "complete failure"


@pytest.mark.parametrize(
    ("plan", "usable"),
    [
        ("[?]", None),
        ("[?, end, left, goal-R]", None),
        ("[forward, end, left, ?]", "[forward, end, left, goal-F]"),
        ("[forward, end, left, goal-R]", "[forward, end, left, goal-R]"),
        ("[forward, goal-L, change-floor, right, goal-R]", "[forward, goal-L]"),
    ],
)
def test_usable_plan(plan: str, usable: str | None):
    got = usable_plan(Plan.parse(plan))
    assert (None if got is None else str(got)) == usable


def test_driving_distance_goes_around_corners(tee: Building):
    straight = driving_distance(tee.world, (15.0, 5.0), (15.0, 12.0))
    assert straight == pytest.approx(7.0, abs=0.1)
    corner = driving_distance(tee.world, (15.0, 6.0), (6.0, 15.0))
    assert math.hypot(9, 9) + 2.0 < corner < 18.5
    # A stop in a wall cell starts from the nearest free cell; off the building is unreachable.
    assert driving_distance(tee.world, (13.9, 8.0), (15.0, 8.0)) < 1.5
    assert driving_distance(tee.world, (1.0, 1.0), (15.0, 8.0)) == math.inf
