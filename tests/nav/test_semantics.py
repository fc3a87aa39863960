"""Table VI, sectors and the paper's status rule."""

from __future__ import annotations

import math

import pytest

from dialnav.nav import Direction, Status, decide, direction_of, intersection_types
from dialnav.nav.semantics import COMMAND_NEEDS, goal_score
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

F, B, L, R = Direction.FORWARD, Direction.BACKWARD, Direction.LEFT, Direction.RIGHT


def test_command_table_follows_the_one_hot_order() -> None:
    assert tuple(COMMAND_NEEDS) == COMMAND_NAMES


@pytest.mark.parametrize(
    ("available", "types"),
    [
        ({R}, {"int-R"}),
        ({B}, {"end", "int-B"}),
        ({B, R}, {"int-R", "end", "int-B", "elbow"}),
        ({B, L, R}, {"int-L", "int-R", "end", "int-B"}),
        ({F}, {"hallway"}),
        ({F, B}, {"hallway", "int-B"}),
        ({F, B, L, R}, {"int-L", "int-R", "int-B"}),
        (set(), set()),
    ],
)
def test_table_vi(available: set[Direction], types: set[str]) -> None:
    assert intersection_types(available) == types


@pytest.mark.parametrize(
    ("point", "direction"),
    [
        ((5.0, 0.0), F),
        ((3.0, 2.9), F),
        ((1.0, 3.0), L),
        ((-1.0, 3.0), L),  # a branch just passed, still beside the robot
        ((-3.0, 3.0), B),  # well behind the shoulder: no longer "left"
        ((0.0, -4.0), R),
        ((-5.0, 0.1), B),
    ],
)
def test_sectors(point: tuple[float, float], direction: Direction) -> None:
    assert direction_of(*point) is direction


G = {F: (5.0, 0.0), B: (-5.0, 0.0), L: (0.0, 5.0), R: (0.0, -5.0)}


@pytest.mark.parametrize(
    ("command", "available", "status", "goal"),
    [
        ("int-L_left", {F, B, L}, Status.TRANSITION, G[L]),
        ("int-L_left", {F, B, R}, Status.FORWARD, G[F]),
        ("int-L_forward", {F, B, L}, Status.TRANSITION, G[F]),
        ("end_left", {B, L, R}, Status.TRANSITION, G[L]),
        ("end_left", {F, B, L}, Status.FORWARD, G[F]),  # a branch, not the end yet
        ("end_left", {B}, Status.FAILURE, (0.0, 0.0)),  # dead end: cannot turn left
        ("end_right", {B, L}, Status.FAILURE, (0.0, 0.0)),
        ("elbow_either", {B, R}, Status.TRANSITION, G[R]),
        ("elbow_either", {B, L, R}, Status.FAILURE, (0.0, 0.0)),  # a T, not an elbow
        ("int-B_backward", {F, B}, Status.TRANSITION, G[B]),
        ("int-R_right", {B}, Status.FAILURE, (0.0, 0.0)),
    ],
)
def test_decide(
    command: str,
    available: set[Direction],
    status: Status,
    goal: tuple[float, float],
) -> None:
    out = decide(Command.from_name(command), {d: G[d] for d in available})
    assert out.status is status
    assert out.goal == goal


def test_goal_score_prefers_far_along_the_axis_and_near_it() -> None:
    assert goal_score(F, 5.0, 0.0) > goal_score(F, 4.0, 0.0)
    assert goal_score(F, 3.0, 0.0) > goal_score(F, 3.0, 2.0)
    assert goal_score(L, 0.0, 4.0) == pytest.approx(4.0)
    assert goal_score(B, -4.0, 1.0) == pytest.approx(3.5)
    assert math.isfinite(goal_score(R, 1.0, -1.0))
