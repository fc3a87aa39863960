"""Turning around where the hallway is too narrow for the robot to turn on the spot: it travels
on in reverse, reading the map facing the way it goes, and still finds the next junction."""

from __future__ import annotations

import pytest

from dialnav.agent import Agent, AgentConfig, RobotReport
from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.executor import ExecutorConfig
from dialnav.plan import Plan, plan_to_commands
from dialnav.robots import SimRobot
from dialnav.types import Pose2D


@pytest.mark.parametrize("width", [1.4, 2.0])
def test_turn_around_then_the_branch_behind_the_robot(width: float) -> None:
    # A hallway along +x, ``width`` wide (1.4 m: no room for a Husky to turn on the spot),
    # with a branch at x = 5 to +y. Facing +x at x = 12, "turn around, take the next right"
    # means that branch.
    grid = draw_halls([Hall(0, 0, 20, 0, width), Hall(5, 0, 5, 8, 1.6)])
    agent = Agent.default("rule", "geometric", AgentConfig(deadline=200.0))
    robot = SimRobot(grid, Pose2D(12.0, 0.0, 0.0), seed=1)
    plan = Plan.parse("[turn-around, int-R, right, goal-F]")
    drive = agent.drive(robot, plan_to_commands(plan))
    end = robot.ground_truth()
    assert drive.report is RobotReport.DONE
    assert [e.name for e in drive.log] == ["int-B_backward", "int-R_right", "finish"]
    assert abs(end.x - 5.0) < 0.8
    assert end.y > 0.5
    assert robot.collisions == 0


def test_turnaround_wait_must_be_positive() -> None:
    with pytest.raises(Exception, match="turnaround_wait"):
        ExecutorConfig(turnaround_wait=0.0)
