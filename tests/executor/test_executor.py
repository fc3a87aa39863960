"""The executor's voting (paper §VI-C) on a simulated robot with scripted policy outputs."""

from __future__ import annotations

import numpy as np
import pytest
from tests.executor.conftest import FAILURE, FORWARD, ScriptedPolicy

from dialnav.agent import Agent, AgentConfig, Drive, DriveTick, RobotReport
from dialnav.dialogue import RuleParser
from dialnav.errors import ConfigError
from dialnav.executor import ExecPhase, ExecStatus, ExecutorConfig
from dialnav.nav import CHANNELS, NavOutput, Status, local_to_crop
from dialnav.plan import Command, Plan, plan_to_commands
from dialnav.robots import SimRobot
from dialnav.types import OccupancyGrid, Pose2D

START = Pose2D(1.0, 0.0, 0.0)


def drive(
    world: OccupancyGrid, policy: ScriptedPolicy, plan: str, **cfg: float
) -> tuple[Drive, SimRobot, list[DriveTick]]:
    """Drive ``plan`` in ``world`` with ``policy``; executor config fields as keywords."""
    config = AgentConfig(executor=ExecutorConfig(**cfg), deadline=120.0)  # type: ignore[arg-type]
    agent = Agent(RuleParser(), policy, config)
    robot = SimRobot(world, START, seed=3)
    ticks: list[DriveTick] = []
    result = agent.drive(robot, plan_to_commands(Plan.parse(plan)), on_tick=ticks.append)
    return result, robot, ticks


class LeftBranchPolicy(ScriptedPolicy):
    """Transition (goal 3 m to the left) when the crop shows free space 3 m to the left."""

    def __init__(self) -> None:
        super().__init__(lambda i, c: FORWARD)

    def predict(self, crop: np.ndarray, command: Command) -> NavOutput:
        self.calls += 1
        self.commands.append(command.name)
        row, col = local_to_crop(0.0, 3.0, self.crop_config)
        free = crop[CHANNELS.index("free"), int(row), int(col)] > 0.5
        if command.name == "int-L_left" and free:
            return NavOutput(0.0, 3.0, Status.TRANSITION)
        return FORWARD


def test_transition_turns_and_advances(world: OccupancyGrid) -> None:
    policy = LeftBranchPolicy()
    result, robot, ticks = drive(
        world, policy, "[forward, int-L, left, goal-F]", finish_distance=0.5, final_depth=2.0
    )
    assert result.report is RobotReport.DONE
    assert [e.name for e in result.log] == ["int-L_left", "finish"]
    assert result.log[0].status == "transition"
    assert robot.collisions == 0
    # The robot drove forward, stopped to confirm, then drove to the mean transition goal.
    phases = [t.phase for t in ticks]
    assert ExecPhase.CONFIRMING in phases
    assert ExecPhase.TURNING in phases
    turned = result.log[0].end_pose
    assert turned.y > START.y + 1.5  # went left, into the branch
    # Driving on after the last command used the hallway-following command.
    assert policy.commands[-1] == "int-L_forward"


def test_failure_stops_without_moving_far(world: OccupancyGrid) -> None:
    policy = ScriptedPolicy(lambda i, c: FAILURE)
    result, robot, _ = drive(world, policy, "[forward, end, left, goal-F]")
    assert result.report is RobotReport.CANNOT_FOLLOW
    assert "end_left" in result.reason
    # window (10) + confirm (10) outputs, then stop; it never drove anywhere
    assert policy.calls == 20
    assert robot.ground_truth().distance_to(START) < 0.05


def test_single_spurious_output_does_not_stop_the_robot(world: OccupancyGrid) -> None:
    def script(i: int, command: Command) -> NavOutput:
        del command
        return FAILURE if i in (15, 40) else FORWARD

    policy = ScriptedPolicy(script)
    result, _, ticks = drive(world, policy, "[forward, end, left, goal-F]", deadline=8.0)
    assert result.report is RobotReport.TIMEOUT
    assert ExecPhase.CONFIRMING not in [t.phase for t in ticks]
    assert ticks[-1].true_pose is not None
    assert ticks[-1].true_pose.x > START.x + 3.0  # kept driving forward


def test_vote_that_ends_forward_resumes_driving(world: OccupancyGrid) -> None:
    def script(i: int, command: Command) -> NavOutput:
        del command
        return FAILURE if 10 <= i < 20 else FORWARD  # a burst, then forward again while stopped

    policy = ScriptedPolicy(script)
    result, _, ticks = drive(world, policy, "[forward, end, left, goal-F]", deadline=10.0)
    assert result.report is RobotReport.TIMEOUT
    phases = [t.phase for t in ticks]
    last_confirm = max(i for i, p in enumerate(phases) if p == ExecPhase.CONFIRMING)
    assert ExecPhase.DRIVING in phases[last_confirm:]


def test_change_floor_reports_needs_elevator(world: OccupancyGrid) -> None:
    policy = LeftBranchPolicy()
    result, _, _ = drive(world, policy, "[forward, goal-L, change-floor, right, goal-L]")
    assert result.report is RobotReport.NEEDS_ELEVATOR


def test_deadline_gives_timeout(world: OccupancyGrid) -> None:
    policy = ScriptedPolicy(lambda i, c: FORWARD)
    result, robot, _ = drive(world, policy, "[forward, end, left, goal-F]", deadline=3.0)
    assert result.report is RobotReport.TIMEOUT
    assert robot.time < 5.0


@pytest.mark.parametrize("bad", [{"window": 0}, {"deadline": 0.0}, {"finish_distance": -1.0}])
def test_bad_config_is_rejected(bad: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        ExecutorConfig(**bad)  # type: ignore[arg-type]


def test_exec_status_values_cover_robot_reports() -> None:
    assert {str(s) for s in ExecStatus} - {"canceled"} <= {str(r) for r in RobotReport}


def test_failure_vote_first_drives_to_the_last_forward_goal(world: OccupancyGrid) -> None:
    def script(i: int, command: Command) -> NavOutput:
        return FORWARD if i <= 12 else FAILURE

    policy = ScriptedPolicy(script)
    result, robot, ticks = drive(world, policy, "[forward, end, left, goal-F]")
    assert result.report is RobotReport.CANNOT_FOLLOW
    phases = [t.phase for t in ticks]
    assert ExecPhase.APPROACHING in phases
    voted_at = next(t for t in ticks if t.phase == ExecPhase.APPROACHING).slam_pose
    # It drove on toward the last forward goal (2 m ahead) before deciding.
    assert robot.ground_truth().x > voted_at.x + 1.0


@pytest.mark.parametrize(("depth", "stop_y"), [(0.5, 1.45), (0.9, 1.45), (2.0, 2.0)])
def test_last_turn_ends_where_the_goal_hallway_starts(
    world: OccupancyGrid, depth: float, stop_y: float
) -> None:
    # The branch's goal is 3 m to the left: the junction is where its line crosses the hallway
    # (y = 0). The last turn stops at least ``final_depth`` past it, and not before the branch's
    # walls begin on both sides (its mouth is the hallway's wall line, y = 1.25): the start of
    # the goal hallway.
    result, robot, _ = drive(
        world, LeftBranchPolicy(), "[forward, int-L, left, goal-F]", final_depth=depth
    )
    assert result.report is RobotReport.DONE
    turned = result.log[0].end_pose
    assert robot.ground_truth().y == pytest.approx(stop_y, abs=0.35)
    assert 8.75 < turned.x < 11.25  # within the branch's mouth, not past it


def test_turn_around_turns_on_the_spot(world: OccupancyGrid) -> None:
    # The backward goal is 4.9 m behind, but a turn-around ends within turnaround_reach.
    def script(i: int, command: Command) -> NavOutput:
        del i
        if command.name == "int-B_backward":
            return NavOutput(-4.9, 0.0, Status.TRANSITION)
        return FORWARD

    result, robot, _ = drive(world, ScriptedPolicy(script), "[turn-around, goal-F]")
    assert result.report is RobotReport.DONE
    end = robot.ground_truth()
    assert end.distance_to(START) < 1.0 + 0.35
    assert abs(end.yaw) > 2.4  # facing back down the hallway
