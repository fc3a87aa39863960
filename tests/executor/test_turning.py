"""Where a turn ends: near its goal, a turn-around once facing back (or after waiting), and a
pass's command kept until the robot is far enough on."""

from __future__ import annotations

import math

import pytest
from tests.executor.conftest import t_world

from dialnav.executor import ExecutorConfig
from dialnav.executor.turning import Pass, Turn
from dialnav.nav import CropConfig
from dialnav.plan import Command
from dialnav.types import Pose2D

CFG = ExecutorConfig()
GRID = t_world()


def over(turn: Turn, pose: Pose2D, goal: Pose2D, *, arrived: bool = False, t: float = 0.0) -> bool:
    return turn.over(pose, GRID, goal, arrived=arrived, t=t, config=CFG, crop=CropConfig())


@pytest.mark.parametrize(("gap", "done"), [(0.3, True), (0.5, True), (0.8, False)])
def test_a_turn_ends_within_turn_tolerance_of_its_goal(gap: float, done: bool) -> None:
    turn = Turn(heading=0.0, stop_line=None, around=False)
    assert over(turn, Pose2D(5.0 - gap, 0.0, 0.0), Pose2D(5.0, 0.0, 0.0)) is done


def test_a_turn_around_ends_facing_back_or_after_waiting_there() -> None:
    goal = Pose2D(4.0, 0.0, math.pi)
    turn = Turn(heading=math.pi, stop_line=None, around=True)
    assert not over(turn, Pose2D(9.0, 0.0, 0.0), goal, t=0.0)  # not there yet
    assert over(Turn(math.pi, None, True), Pose2D(4.0, 0.0, 2.8), goal, t=1.0)  # faces back
    there = Pose2D(4.0, 0.0, 0.5)  # there, still facing the way it came
    assert not over(turn, there, goal, t=10.0)
    assert not over(turn, there, goal, t=10.0 + CFG.turnaround_wait - 0.1)
    assert over(turn, there, goal, t=10.0 + CFG.turnaround_wait)


def test_a_pass_keeps_its_command_until_pass_depth_on() -> None:
    command = Command.from_name("int-L_forward")
    passed = Pass(Pose2D(10.0, 0.0, 0.0), command)
    assert passed.command_near(Pose2D(10.0 + CFG.pass_depth - 0.1, 0.0, 0.0), CFG.pass_depth)
    assert passed.command_near(Pose2D(10.0 + CFG.pass_depth, 0.0, 0.0), CFG.pass_depth) is None
