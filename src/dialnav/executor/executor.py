"""The command executor (paper §VI-C): policy outputs voted over a window drive the navigator.

Stepped by the caller at the policy rate (10 Hz of simulated time), pure: no threads, no sleeps,
and every wait has a deadline. Per tick the policy reads a crop of the current SLAM map with the
current command; the last ``window`` outputs are voted on:

- majority ``forward``: drive to the newest forward goal;
- majority ``failure`` while the newest forward goal is still ahead: drive there first (the paper
  decides failure when the robot "reaches the end of the hallway"), then confirm;
- majority ``transition`` or ``failure``: stop and take ``confirm`` more outputs, then
  ``transition`` → drive to the mean of their transition goals and advance to the next command,
  ``failure`` → stop: the plan cannot be executed here, ``forward`` → drive on.

The confirming outputs are read at the heading the robot stopped at, so a robot still braking
out of a turn does not change which way is "ahead" mid-vote. Where a turn ends is
:class:`~dialnav.executor.turning.Turn`'s; if the last turn's goal comes before the goal
hallway's walls begin, the robot drives on down the goal hallway (``final_extra`` at most) until
they do, and may then drive on ``finish_distance`` metres along it; after a pass the robot drives
on reading the passed command (:class:`~dialnav.executor.turning.Pass`). Forward goals reach the
navigator through a :class:`~dialnav.executor.pursuit.GoalPursuit`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from dialnav.executor.config import ExecutorConfig
from dialnav.executor.hallway import in_goal_hallway
from dialnav.executor.pursuit import GoalPursuit
from dialnav.executor.record import CommandRecord
from dialnav.executor.result import (
    CommandLog,
    ExecPhase,
    ExecStatus,
    ExecutionFeedback,
    ExecutionResult,
)
from dialnav.executor.travel import Travel
from dialnav.executor.turning import TURN_AROUND, Pass, Turn, plan_turn
from dialnav.executor.turns import within
from dialnav.executor.votes import Ballot, Vote, majority_of
from dialnav.nav import NavPolicy, Status, crop_grid, hallway_axis
from dialnav.navigation import Navigator, NavStatus
from dialnav.plan import Command, CommandKind
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["FINISH_COMMAND", "CommandExecutor"]

# Driving on along a hallway: int-L_forward's goals point ahead whether or not a branch is there,
# and it fails only where the hallway ends.
FINISH_COMMAND = Command.from_name("int-L_forward")


class CommandExecutor:
    """Executes a sequence of commands with a :class:`NavPolicy` and a :class:`Navigator`."""

    def __init__(
        self,
        policy: NavPolicy,
        navigator: Navigator | None = None,
        config: ExecutorConfig | None = None,
    ) -> None:
        self.policy = policy
        self.navigator = navigator or Navigator()
        self.config = config or ExecutorConfig()
        self._commands: tuple[Command, ...] = ()
        self._result: ExecutionResult | None = None
        self._phase = ExecPhase.STOPPED
        self._reset_run()

    def _reset_run(self) -> None:
        self._index = 0
        self._record = CommandRecord()
        self._ballot = Ballot(self.config.window, self.config.confirm)
        self._t0: float | None = None
        self._pursuit = GoalPursuit(self.navigator, self.config)
        self._finish_from: Pose2D | None = None
        self._short_of: tuple[Pose2D, float] | None = None  # the last turn's stop line, when
        # its goal came before the goal hallway's walls did: the finish drives on to them
        self._last_pose = Pose2D(0.0, 0.0, 0.0)
        self._now = 0.0
        self._approached = False  # whether this vote already drove to its last forward goal
        self._confirm_yaw = 0.0  # rad; the heading the robot stopped at to confirm (map frame)
        self._turn: Turn | None = None  # the turn being driven (TURNING)
        self._travel = Travel()  # reversing on after a turn it had no room for
        self._passed: Pass | None = None  # the last pass, until ``pass_depth`` on from it

    # -- Nav2-style verbs ------------------------------------------------------------------------
    def execute(self, commands: Sequence[Command]) -> None:
        """Start executing ``commands`` (turn commands and change-floor) from the next step."""
        self.navigator.cancel()
        self._commands = tuple(commands)
        self._result = None
        self._reset_run()
        self._phase = ExecPhase.DRIVING if self._commands else ExecPhase.FINISHING

    def cancel(self) -> None:
        """Stop now; the result becomes ``canceled``."""
        if self._result is None and self._phase is not ExecPhase.STOPPED:
            self._stop(ExecStatus.CANCELED, "canceled by the caller", "canceled")

    def is_done(self) -> bool:
        """Whether nothing is being executed."""
        return self._phase is ExecPhase.STOPPED

    def result(self) -> ExecutionResult | None:
        """The outcome, once done."""
        return self._result

    def feedback(self) -> ExecutionFeedback:
        """Which command runs and how the vote stands."""
        current = self._current()
        name = current.name if current else None
        return ExecutionFeedback(self._phase, self._index, name, self._ballot.tally())

    @property
    def log(self) -> tuple[CommandLog, ...]:
        """Per-command log so far."""
        return tuple(self._record.entries)

    # -- the step -------------------------------------------------------------------------------
    def step(self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float) -> Twist:
        """The velocity command for this tick; ``pose`` is the SLAM pose in ``grid``'s frame."""
        if self._phase is ExecPhase.STOPPED:
            return Twist()
        self._last_pose, self._now = pose, t
        if self._t0 is None:
            self._t0 = t
            self._record.start(t, pose)
        if t - self._t0 > self.config.deadline:
            return self._stop(ExecStatus.TIMEOUT, "the plan's deadline passed", "timeout")
        if self._phase is ExecPhase.TURNING:
            return self._turning(pose, grid, scan, t)
        command = self._current()
        if command is not None and command.kind is CommandKind.CHANGE_FLOOR:
            return self._stop(
                ExecStatus.NEEDS_ELEVATOR,
                f"reached the elevator ({command.goal}); this robot cannot change floors",
                "needs_elevator",
            )
        passing = self._passing(pose)
        vote = self._observe(pose, grid, passing or command or FINISH_COMMAND)
        if passing is not None:
            return self._passing_on(vote, pose, grid, scan, t)
        if self._phase is ExecPhase.FINISHING:
            return self._finishing(vote, pose, grid, scan, t)
        if self._phase is ExecPhase.CONFIRMING:
            return self._confirming(vote, pose, grid, scan, t)
        if self._phase is ExecPhase.APPROACHING:
            return self._approaching(vote, pose, grid, scan, t)
        return self._driving(vote, pose, grid, scan, t)

    def _current(self) -> Command | None:
        return self._commands[self._index] if self._index < len(self._commands) else None

    def _observe(self, pose: Pose2D, grid: OccupancyGrid, command: Command) -> Vote:
        pose = self._travel.view(pose)
        if self._phase is ExecPhase.CONFIRMING:
            pose = Pose2D(pose.x, pose.y, self._confirm_yaw)
        crop = crop_grid(grid, pose, self.policy.crop_config)
        if self._travel.heading is not None and self._phase is not ExecPhase.CONFIRMING:
            self._travel.follow(pose, hallway_axis(crop, self.policy.crop_config))
        out = self.policy.predict(crop, command)
        self._record.outputs += 1
        return Vote(out, out.goal_pose(pose))

    def _passing(self, pose: Pose2D) -> Command | None:
        """The pass command to drive on with (:meth:`Pass.command_near`); none once past it."""
        command = self._passed.command_near(pose, self.config.pass_depth) if self._passed else None
        if command is None:
            self._passed = None
        return command

    def _passing_on(
        self, vote: Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        """Drive on past the branch just passed; where the hallway ends first, stop: the next
        command reads the map from here."""
        if vote.output.status is Status.FAILURE:
            self._passed = None
            self.navigator.cancel()
            return Twist()
        return self._pursue(vote.goal, pose, grid, scan, t)

    def _driving(
        self, vote: Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        self._ballot.window.append(vote)
        forward = self._ballot.newest_forward()
        majority = majority_of(self._ballot.window)
        if self._ballot.full and majority is not Status.FORWARD:
            far = forward is not None and pose.distance_to(forward.goal) > self.config.approach_min
            if majority is Status.FAILURE and far and not self._approached and forward:
                self._approached = True
                self._phase = ExecPhase.APPROACHING
                self._pursuit.go(forward.goal)
                return self.navigator.step(pose, grid, scan, t)
            self.navigator.cancel()
            self._start_confirming(pose)
            return Twist()
        if forward is None:
            return Twist()
        return self._pursue(forward.goal, pose, grid, scan, t)

    def _pursue(
        self, goal: Pose2D, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        """Drive toward a forward goal (:meth:`GoalPursuit.pursue`); stop where it cannot."""
        twist = self._pursuit.pursue(goal, pose, grid, scan, t)
        return (
            twist if isinstance(twist, Twist) else self._stop(ExecStatus.BLOCKED, twist, "blocked")
        )

    def _approaching(
        self, vote: Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        """Drive to the last forward goal while still voting; confirm once there (or on a
        transition majority, or when the navigator gives up)."""
        self._ballot.window.append(vote)
        twist = self.navigator.step(pose, grid, scan, t)
        if majority_of(self._ballot.window) is Status.TRANSITION or self.navigator.is_done():
            self.navigator.cancel()
            self._start_confirming(pose)
            return Twist()
        return twist

    def _start_confirming(self, pose: Pose2D) -> None:
        """Stop and take ``confirm`` outputs, all read with the heading the robot stopped at: a
        robot still turning as it brakes must not flip which hallway is "ahead" mid-vote."""
        self._phase, self._ballot.confirming = ExecPhase.CONFIRMING, []
        self._confirm_yaw = self._travel.view(pose).yaw

    def _confirming(
        self, vote: Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        decision = self._ballot.confirm(vote)
        if decision is None:
            return Twist()
        if decision is Status.FAILURE:
            command = self._current()
            name = command.name if command else FINISH_COMMAND.name
            return self._stop(
                ExecStatus.CANNOT_FOLLOW,
                f"{name}: the hallway ends without the intersection this command needs",
                "failure",
            )
        if decision is Status.TRANSITION:
            last = self._index == len(self._commands) - 1
            crop, cfg, votes = self.policy.crop_config, self.config, self._ballot.confirming
            turn = plan_turn(votes, pose, self._confirm_yaw, grid, crop=crop, config=cfg, last=last)
            command = self._current()
            around = command is not None and command.name == TURN_AROUND
            self._turn = Turn(turn.heading, turn.stop_line, around)
            if turn.passes and not last and command is not None:
                self._passed = Pass(pose, command)
            self._pursuit.go(turn.goal, use_yaw=around)
            self._phase = ExecPhase.TURNING
            return self.navigator.step(pose, grid, scan, t)
        self._phase, self._approached = ExecPhase.DRIVING, False
        return self._driving(self._ballot.resume(), pose, grid, scan, t)

    def _turning(
        self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        twist = self.navigator.step(pose, grid, scan, t)
        result = self.navigator.result()
        turn = self._turn
        assert turn is not None  # TURNING starts with a confirmed transition
        crop = self.policy.crop_config
        arrived = result is not None
        done = turn.over(
            pose, grid, self._pursuit.active, arrived=arrived, t=t, config=self.config, crop=crop
        )
        if turn.stop_line is not None and result is not None and not done:
            # The turn's goal came first (it is a policy goal: as deep as the policy saw):
            # drive on down the goal hallway until its walls begin (FINISHING).
            self._short_of = turn.stop_line
        if done:
            # A turn goal is a mean of policy goals, not a place to hit exactly, and a navigator
            # creeping up on it in a tight corner can stall: near enough is there.
            self.navigator.cancel()
        elif result is None:
            return twist
        elif result.status is NavStatus.BLOCKED and turn.retries < self.config.turn_retries:
            # The turn goal may sit in space the map cannot reach yet: aim halfway there.
            turn.retries += 1
            self._pursuit.go(within(pose, result.goal, 0.5 * pose.distance_to(result.goal)))
            return Twist()
        elif (
            result.status is not NavStatus.REACHED
            and pose.distance_to(result.goal) > self.config.turn_near
        ):
            return self._stop(
                ExecStatus.BLOCKED, f"could not drive the turn: {result.reason}", str(result.status)
            )
        self._close_command("transition", pose, t)
        self._index += 1
        self._ballot.window.clear()
        self._pursuit.goal, self._approached, self._turn = None, False, None
        self._travel.after_turn(pose.yaw, turn.heading)
        self._phase = ExecPhase.DRIVING if self._current() is not None else ExecPhase.FINISHING
        return Twist()

    def _finishing(
        self, vote: Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        cfg = self.config
        if self._finish_from is None:
            self._finish_from = pose
            self._record.start(t, pose)
        driven = pose.distance_to(self._finish_from)
        out_of_time = t - self._record.start_time > cfg.finish_timeout
        distance = cfg.finish_distance
        if self._short_of is not None:
            crop, walls = self.policy.crop_config, cfg.final_walls
            if in_goal_hallway(pose, grid, self._short_of, crop, walls):
                self._short_of = None
            else:
                distance = max(distance, cfg.final_extra)
        if driven >= distance or vote.output.status is Status.FAILURE or out_of_time:
            return self._stop(ExecStatus.DONE, "in the goal hallway", "finish")
        # Aim ahead along the hallway, no further than the distance still to drive.
        remaining = distance - driven
        gx, gy = vote.output.goal
        scale = min(1.0, remaining / max(math.hypot(gx, gy), 1e-6))
        aim = self._travel.view(pose).to_parent(gx * scale, gy * scale)
        return self._pursue(Pose2D(*aim, vote.goal.yaw), pose, grid, scan, t)

    # -- bookkeeping ------------------------------------------------------------------------------
    @property
    def goal(self) -> Pose2D | None:
        """The goal the navigator is driving to now (map frame), if any."""
        return None if self.navigator.is_done() else self._pursuit.active

    def _close_command(self, status: str, pose: Pose2D, t: float) -> None:
        command = self._current()
        self._record.close(command.name if command else "finish", status, pose, t)

    def _stop(self, status: ExecStatus, reason: str, log_status: str) -> Twist:
        pose = self._last_pose
        if self._current() is not None or status is ExecStatus.DONE:
            self._close_command(log_status, pose, self._now)
        self.navigator.cancel()
        self._phase = ExecPhase.STOPPED
        self._result = ExecutionResult(status, reason, self.log, pose, self._index)
        return Twist()
