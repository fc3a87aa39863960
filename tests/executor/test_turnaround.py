"""Turns in tight places: turning around where the hallway is too narrow for the robot to turn on
the spot (it travels on in reverse, reading the map facing the way it goes, and still finds the
next junction), and a last turn whose goal lies short of the goal hallway."""

from __future__ import annotations

import numpy as np
import pytest
from tests.executor.conftest import FORWARD, ScriptedPolicy

from dialnav.agent import Agent, AgentConfig, RobotReport
from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.dialogue import RuleParser
from dialnav.executor import ExecutorConfig
from dialnav.nav import CHANNELS, NavOutput, Status, local_to_crop
from dialnav.plan import Command, Plan, plan_to_commands
from dialnav.robots import SimRobot
from dialnav.types import OccupancyGrid, Pose2D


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


class ShortTurnPolicy(ScriptedPolicy):
    """A left turn whose goal lies only 1 m to the left (a policy that sees little of the
    branch); straight on otherwise."""

    def __init__(self) -> None:
        super().__init__(lambda i, c: FORWARD)

    def predict(self, crop: np.ndarray, command: Command) -> NavOutput:
        self.calls += 1
        row, col = local_to_crop(0.0, 3.0, self.crop_config)
        free = crop[CHANNELS.index("free"), int(row), int(col)] > 0.5
        if command.name == "int-L_left" and free:
            return NavOutput(0.0, 1.0, Status.TRANSITION)
        return FORWARD


def test_a_last_turn_whose_goal_is_short_drives_on_into_the_goal_hallway(
    world: OccupancyGrid,
) -> None:
    # The branch (x 8.75-11.25) leaves the 2.5 m hallway at y = 1.25: a goal 1 m to the left
    # is still in the junction; the robot drives on until the branch's walls are both beside it.
    config = AgentConfig(executor=ExecutorConfig(), deadline=120.0)
    agent = Agent(RuleParser(), ShortTurnPolicy(), config)
    robot = SimRobot(world, Pose2D(1.0, 0.0, 0.0), seed=3)
    drive = agent.drive(robot, plan_to_commands(Plan.parse("[forward, int-L, left, goal-F]")))
    end = robot.ground_truth()
    assert drive.report is RobotReport.DONE
    assert 8.75 < end.x < 11.25
    assert 1.4 < end.y < 4.0  # past the branch mouth, not far down it
