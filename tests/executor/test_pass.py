"""Passing a branch, then taking the next one on the same side: the next command must not fire
on the branch just passed. A pass whose goal is short (free space seen ahead ends soon, as on
real maps) ends close past its junction, still inside the window a policy counts a branch in."""

from __future__ import annotations

import numpy as np
import pytest
from tests.executor.conftest import FORWARD, ScriptedPolicy

from dialnav.agent import Agent, AgentConfig, RobotReport
from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.dialogue import RuleParser
from dialnav.nav import CHANNELS, NavOutput, Status, local_to_crop
from dialnav.plan import Command, Plan, plan_to_commands
from dialnav.robots import SimRobot
from dialnav.types import Pose2D

_US = np.arange(-3.0, 3.0, 0.1)  # m ahead of the robot probed for a branch


class BranchPolicy(ScriptedPolicy):
    """Like the geometric policy, on one side: a branch counts while its centre is between
    ``behind`` behind and ``ahead`` ahead of the robot; a pass's goals are ``reach`` ahead."""

    def __init__(self, sign: float, behind: float = 0.8, ahead: float = 1.5) -> None:
        super().__init__(lambda i, c: FORWARD)
        self.sign, self.behind, self.ahead, self.reach = sign, behind, ahead, 1.0

    def predict(self, crop: np.ndarray, command: Command) -> NavOutput:
        self.calls += 1
        self.commands.append(command.name)
        free = [
            u
            for u in _US
            if crop[
                CHANNELS.index("free"),
                *map(int, local_to_crop(u, 2.0 * self.sign, self.crop_config)),
            ]
            > 0.5
        ]
        centre = float(np.mean(free)) if free else None
        here = centre is not None and -self.behind <= centre <= self.ahead
        if not here or command.name.startswith("int-L" if self.sign < 0 else "int-R"):
            return FORWARD
        if command.name.endswith("_forward"):
            return NavOutput(self.reach, 0.0, Status.TRANSITION)
        return NavOutput(float(centre or 0.0), 3.0 * self.sign, Status.TRANSITION)


@pytest.mark.parametrize(("side", "sign"), [("R", -1.0), ("L", 1.0)])
def test_pass_a_branch_then_take_the_next_one(side: str, sign: float) -> None:
    # A hallway along +x, 2 m wide, with two branches on one side, at x = 6 and x = 11. "Pass
    # the first branch, take the next one" ends in the second.
    grid = draw_halls(
        [Hall(0, 0, 22, 0, 2.0), Hall(6, 0, 6, sign * 8, 1.6), Hall(11, 0, 11, sign * 8, 1.6)]
    )
    agent = Agent(RuleParser(), BranchPolicy(sign), AgentConfig(deadline=200.0))
    robot = SimRobot(grid, Pose2D(1.0, 0.0, 0.0), seed=1)
    turn = "right" if side == "R" else "left"
    plan = Plan.parse(f"[forward, int-{side}, forward, int-{side}, {turn}, goal-F]")
    drive = agent.drive(robot, plan_to_commands(plan))
    end = robot.ground_truth()
    assert drive.report is RobotReport.DONE
    assert [e.name for e in drive.log] == [f"int-{side}_forward", f"int-{side}_{turn}", "finish"]
    assert abs(end.x - 11.0) < 0.8  # in the second branch, not the first
    assert sign * end.y > 1.0
    assert robot.collisions == 0
