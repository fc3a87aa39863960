"""Automatic labels (paper §VI-B): available directions, goals, statuses from positions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dialnav.data.nav import (
    LABEL_RULES,
    LabelConfig,
    available_goals,
    drawn_scene,
    label_commands,
    label_drive,
    route_poses,
)
from dialnav.errors import ConfigError
from dialnav.nav import STATUSES, Direction, Status
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.types import Pose2D

F, B, L, R = Direction.FORWARD, Direction.BACKWARD, Direction.LEFT, Direction.RIGHT
PAPER = LabelConfig.paper()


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
def test_paper_directions_on_the_tee(x: float, available: set[Direction]) -> None:
    goals = available_goals(positions("tee"), Pose2D(x, 0.0, 0.0), PAPER)
    assert set(goals) == available


@pytest.mark.parametrize(
    ("x", "available"),
    [
        (5.0, {F, B}),
        (12.0, {F, B}),  # the bar is 2 m ahead: still forward (≥ 1.5 m ahead), not beside yet
        (12.4, {F, B}),  # 1.6 m ahead
        (12.6, {B, L, R}),  # 1.4 m ahead: the way ahead ends, the bar's arms count from here
        (14.0, {B, L, R}),
        (1.2, {F}),
    ],
)
def test_executor_directions_on_the_tee(x: float, available: set[Direction]) -> None:
    goals = available_goals(positions("tee"), Pose2D(x, 0.0, 0.0))
    assert set(goals) == available


@pytest.mark.parametrize(
    ("x", "rule", "status"),
    [
        # The cross's side hallway (centre x = 10) from the west, the main hall going on.
        (6.5, "paper", Status.TRANSITION),  # 3.5 m before: the paper's 45° sector sees it
        (6.5, "executor", Status.FORWARD),
        (8.8, "executor", Status.FORWARD),  # 1.2 m before: not beside yet (side_ahead 1 m)
        (9.2, "executor", Status.TRANSITION),  # 0.8 m before: beside the robot
        (11.0, "executor", Status.TRANSITION),  # just past it, still beside
    ],
)
def test_side_branch_turns_when_beside_the_robot(x: float, rule: str, status: Status) -> None:
    goals = available_goals(positions("cross"), Pose2D(x, 0.0, 0.0), LABEL_RULES[rule])
    assert status_of(goals, "int-L_left") is status
    assert status_of(goals, "int-L_forward") is status


@pytest.mark.parametrize(
    ("x", "rule", "status"),
    [
        (10.5, "paper", Status.FORWARD),  # 1.5 m before the elbow: positions still ahead
        (10.5, "executor", Status.FORWARD),
        (10.7, "executor", Status.TRANSITION),  # 1.3 m before: nothing 1.5 m ahead any more
        (11.0, "paper", Status.FORWARD),  # the paper's corner waits for its last metre
        (11.0, "executor", Status.TRANSITION),
        (11.5, "paper", Status.TRANSITION),
    ],
)
def test_corner_turns_a_bit_before_it(x: float, rule: str, status: Status) -> None:
    goals = available_goals(positions("elbow"), Pose2D(x, 0.0, 0.0), LABEL_RULES[rule])
    assert status_of(goals, "elbow_left") is status


def test_label_drive_labels_every_frame_with_every_command() -> None:
    pose = route_poses(drawn_scene("tee").route)[::20]
    ticks: list[int] = []
    goals, status = label_drive(pose, PAPER, tick=lambda: ticks.append(1))
    assert goals.shape == (len(pose), 10, 2)
    assert status.shape == (len(pose), 10)
    assert len(ticks) == len(pose)
    positions = pose[:, :2]
    for i in (0, len(pose) // 2):
        want = label_commands(available_goals(positions, Pose2D(*pose[i]), PAPER))
        np.testing.assert_array_equal(status[i], want[1])


def test_label_config_round_trips_and_old_manifests_read_as_the_paper() -> None:
    cfg = LabelConfig(side_ahead=0.5, forward_min=2.0)
    assert LabelConfig.from_dict(cfg.to_dict()) == cfg
    old = {k: v for k, v in cfg.to_dict().items() if k not in ("side_ahead", "forward_min")}
    assert LabelConfig.from_dict(old) == PAPER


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
def test_paper_statuses_on_the_tee(x: float, command: str, status: Status) -> None:
    goals = available_goals(positions("tee"), Pose2D(x, 0.0, 0.0), PAPER)
    assert status_of(goals, command) is status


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


@pytest.mark.parametrize(
    "kwargs",
    [
        {"min_dist": 6.0},
        {"link": 0.0},
        {"radius": -1.0},
        {"forward_min": -0.5},
        {"forward_min": 5.0},
        {"side_ahead": 7.0},
    ],
)
def test_bad_label_config_is_a_typed_error(kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        LabelConfig(**kwargs)
