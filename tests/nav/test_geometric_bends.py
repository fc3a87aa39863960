"""The geometric policy where a hallway bends (real buildings have 30-45° bends, no junction
there): the hallway goes on round the bend; a square corner, a dead end with a door beside
its end and a T stay what they are."""

from __future__ import annotations

import math

import pytest
from tests.nav.test_geometric_junctions import crops

from dialnav.agent import Agent, AgentConfig, RobotReport
from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import GeometricPolicy, Status
from dialnav.plan import Command, Plan, plan_to_commands
from dialnav.robots import SimRobot
from dialnav.types import Pose2D


def bend(deg: float, width: float = 2.0, side: float = 1.0) -> list[Hall]:
    """A hallway along +x to x = 15 that bends ``deg`` degrees (to the left for ``side`` +1)
    into a 7 m slanted stretch, then runs on parallel to its start."""
    a = math.radians(deg)
    end = (15 + 7 * math.cos(a), side * 7 * math.sin(a))
    return [
        Hall(0, 0, 15, 0, width),
        Hall(15, 0, *end, width),
        Hall(*end, end[0] + 12, end[1], width),
    ]


@pytest.mark.parametrize("deg", [25.0, 35.0, 45.0])
@pytest.mark.parametrize("side", [1.0, -1.0])
@pytest.mark.parametrize("width", [1.6, 2.0])
@pytest.mark.parametrize("x", [13.0, 14.0, 15.0])
def test_the_hallway_goes_on_round_a_bend(deg: float, side: float, width: float, x: float):
    # Up to the bend's outer wall (where the straight probe is blocked) the hallway goes on:
    # forward, for a command whose intersection is not there, never back toward the start.
    for crop in crops(bend(deg, width, side), Pose2D(x, 0.0, 0.0)):
        out = GeometricPolicy().predict(crop, Command.from_name("int-R_right"))
        assert out.status is Status.FORWARD
        assert out.goal_x > 0.9
        assert out.goal_y * side > -0.6  # straight on or round the bend, not the other way


@pytest.mark.parametrize(("deg", "side"), [(45.0, 1.0), (30.0, -1.0)])
def test_a_robot_drives_round_a_bend_to_the_junction_after_it(deg: float, side: float):
    # "Take the next right": the next right is after the bend, not at it.
    halls = bend(deg, 2.0, side)
    far = halls[-1]
    branch_x = far.x0 + 7.0
    grid = draw_halls([*halls, Hall(branch_x, far.y0, branch_x, far.y0 - 8.0, 2.0)])
    agent = Agent.default("rule", "geometric", AgentConfig(deadline=200.0))
    robot = SimRobot(grid, Pose2D(4.0, 0.0, 0.0), seed=1)
    drive = agent.drive(robot, plan_to_commands(Plan.parse("[forward, int-R, right, goal-F]")))
    end = robot.ground_truth()
    assert drive.report is RobotReport.DONE
    assert abs(end.x - branch_x) < 0.8
    assert end.y < far.y0 - 0.5
    assert robot.collisions == 0


@pytest.mark.parametrize("x", [14.2, 14.6, 15.0])
@pytest.mark.parametrize("view", [0, 1])
def test_a_square_corner_is_no_bend(x: float, view: int):
    halls = [Hall(0, 0, 15, 0, 2.0), Hall(15, 0, 15, -10, 2.0)]
    policy = GeometricPolicy()
    crop = crops(halls, Pose2D(x, 0.0, 0.0))[view]
    assert "forward" not in {str(d) for d in policy.goals(crop)}
    assert policy.predict(crop, Command.from_name("int-L_left")).status is not Status.FORWARD


@pytest.mark.parametrize("view", [0, 1])
@pytest.mark.parametrize("width", [1.6, 2.0, 3.0])
def test_a_dead_end_with_a_door_beside_its_end_still_ends(view: int, width: float):
    # A 0.9 m door in the side wall just before the end wall, an office behind it: seen
    # obliquely it is no passage, so the hallway ends (failure for a turn that is not there).
    half = width / 2
    halls = [
        Hall(0, 0, 15, 0, width),
        Hall(14.0, half, 14.0, half + 0.4, 0.9),
        Hall(14.0, half + 2.5, 14.0, half + 2.5, 4.0),
    ]
    crop = crops(halls, Pose2D(13.5 + half, 0.0, 0.0))[view]  # 1.5 m short of the end
    out = GeometricPolicy().predict(crop, Command.from_name("int-R_right"))
    assert out.status is Status.FAILURE


@pytest.mark.parametrize("view", [0, 1])
def test_a_t_end_is_no_bend(view: int):
    halls = [Hall(0, 0, 15, 0, 2.0), Hall(15, -10, 15, 10, 3.0)]
    crop = crops(halls, Pose2D(15.0, 0.0, 0.0))[view]
    out = GeometricPolicy().predict(crop, Command.from_name("int-R_forward"))
    assert out.status is Status.FAILURE


@pytest.mark.parametrize(("deg", "turns"), [(45.0, True), (35.0, True), (20.0, False)])
@pytest.mark.parametrize("side", [1.0, -1.0])
def test_a_sharp_bend_is_the_elbow_an_elbow_command_asks_for(deg: float, turns: bool, side: float):
    # "At the corner, turn left": a 35-45° bend to the left is that corner (it turns there, on
    # the way up to the bend), a 20° one is not; the other elbow command drives on round it.
    name, other = ("elbow_left", "elbow_right") if side > 0 else ("elbow_right", "elbow_left")
    policy = GeometricPolicy()
    seen = []
    for x in (14.0, 14.5, 15.0, 15.3):
        for crop in crops(bend(deg, 2.0, side), Pose2D(x, 0.0, 0.0)):
            out = policy.predict(crop, Command.from_name(name))
            seen.append(out.status)
            if out.status is Status.TRANSITION:
                assert out.goal_y * side > 0.5
            assert policy.predict(crop, Command.from_name(other)).status is Status.FORWARD
    assert (Status.TRANSITION in seen) is turns
