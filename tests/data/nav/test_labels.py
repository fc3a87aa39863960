"""Automatic labels (paper §VI-B): available directions, goals, statuses from positions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dialnav.data.nav import LabelConfig, available_goals, drawn_scene, label_commands, route_poses
from dialnav.errors import ConfigError
from dialnav.nav import STATUSES, Direction, Status
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.types import Pose2D

F, B, L, R = Direction.FORWARD, Direction.BACKWARD, Direction.LEFT, Direction.RIGHT


def positions(name: str) -> np.ndarray:
    return route_poses(drawn_scene(name).route)[:, :2]


def status_of(goals: dict[Direction, tuple[float, float]], command: str) -> Status:
    _, status = label_commands(goals)
    return STATUSES[status[COMMAND_NAMES.index(command)]]


@pytest.mark.parametrize(
    ("x", "available"),
    [
        (5.0, {F, B}),  # mid-hallway
        (12.0, {F, B, L, R}),  # 2 m before the T's centre: the bar is seen ahead and beside
        (14.0, {B, L, R}),  # at the centre of the T's end
        (1.2, {F}),  # at the start of the route, before anything was driven behind
    ],
)
def test_available_directions_on_the_tee(x: float, available: set[Direction]) -> None:
    goals = available_goals(positions("tee"), Pose2D(x, 0.0, 0.0))
    assert set(goals) == available


def test_goals_lie_on_the_route_near_the_radius_along_their_direction() -> None:
    goals = available_goals(positions("tee"), Pose2D(14.0, 0.0, 0.0))
    assert goals[L] == pytest.approx((0.0, 4.9), abs=0.15)
    assert goals[R] == pytest.approx((0.0, -4.9), abs=0.15)
    assert goals[B] == pytest.approx((-4.9, 0.0), abs=0.15)


def test_the_robots_heading_turns_the_labels() -> None:
    goals = available_goals(positions("tee"), Pose2D(14.0, 0.0, math.pi / 2))  # facing +y
    assert set(goals) == {F, B, L}  # the stem, to the west, is now on the left
    assert goals[F] == pytest.approx((4.9, 0.0), abs=0.15)


@pytest.mark.parametrize(
    ("x", "command", "status"),
    [
        (14.0, "end_left", Status.TRANSITION),
        (14.0, "elbow_either", Status.FAILURE),  # a T-end is not an elbow
        (5.0, "end_left", Status.FORWARD),
        (5.0, "int-B_backward", Status.TRANSITION),
        (12.0, "int-L_left", Status.TRANSITION),
        (12.0, "end_left", Status.FORWARD),  # the end is 2 m away yet
    ],
)
def test_statuses_on_the_tee(x: float, command: str, status: Status) -> None:
    assert status_of(available_goals(positions("tee"), Pose2D(x, 0.0, 0.0)), command) is status


def test_dead_end_gives_failure_and_zero_goal() -> None:
    # The elbow floor's route turns back 1 m before its far end.
    goals = available_goals(positions("elbow"), Pose2D(12.0, 8.8, math.pi / 2))
    assert set(goals) == {B}
    out_goals, out_status = label_commands(goals)
    i = COMMAND_NAMES.index("elbow_left")
    assert STATUSES[out_status[i]] is Status.FAILURE
    assert tuple(out_goals[i]) == (0.0, 0.0)


def test_positions_behind_a_wall_are_no_opening() -> None:
    # Two parallel hallways 4 m apart, joined only 20 m away: from the first, the second is
    # within 5 m to the left but not reachable within the disc.
    first = np.stack([np.linspace(0, 20, 201), np.zeros(201)], axis=1)
    second = np.stack([np.linspace(20, 0, 201), np.full(201, 4.0)], axis=1)
    link = np.stack([np.full(41, 20.0), np.linspace(0, 4, 41)], axis=1)
    pts = np.concatenate([first, link, second])
    assert set(available_goals(pts, Pose2D(5.0, 0.0, 0.0))) == {F, B}
    assert L in available_goals(pts, Pose2D(19.0, 0.0, 0.0))


def test_far_from_every_position_nothing_is_available() -> None:
    assert available_goals(positions("tee"), Pose2D(100.0, 100.0, 0.0)) == {}


@pytest.mark.parametrize("kwargs", [{"min_dist": 6.0}, {"link": 0.0}, {"radius": -1.0}])
def test_bad_label_config_is_a_typed_error(kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        LabelConfig(**kwargs)
