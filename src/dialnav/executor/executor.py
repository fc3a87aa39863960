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
out of a turn does not change which way is "ahead" mid-vote. A turn ends just inside the new
hallway (``turn_depth`` past the junction, where the goal's branch crosses the axis of the hallway
the robot stopped in), so a junction soon after it is not driven past unseen; the last turn stops
at least ``final_depth`` past its junction, where the goal hallway's walls begin on both sides
(the start of the goal hallway) — if that turn's goal comes first, it drives on down the goal
hallway (``final_extra`` at most) until they do — and the robot may then drive on
``finish_distance`` metres along it. A pass (a transition straight on past a branch) may end
close past its junction, where a policy still counts that branch: the robot then drives on,
reading the passed command (whose goals point ahead whether or not a branch is there), until it
is ``pass_depth`` from where the pass was decided, so the next command ("take the next right")
does not fire on the branch just passed. A turn-around ends facing back down the hallway; where the
hallway is too narrow to turn on the spot the robot travels on in reverse, reading the map
facing the way it travels (along the hallway's axis), until it has room to turn.
"""

from __future__ import annotations

import math
from collections import Counter, deque
from collections.abc import Sequence
from dataclasses import dataclass

from dialnav.errors import NavigationError
from dialnav.executor.config import ExecutorConfig
from dialnav.executor.hallway import in_goal_hallway
from dialnav.executor.result import (
    CommandLog,
    ExecPhase,
    ExecStatus,
    ExecutionFeedback,
    ExecutionResult,
)
from dialnav.executor.travel import Travel
from dialnav.executor.turns import mean_goal, turn_goal, within
from dialnav.nav import NavOutput, NavPolicy, Status, crop_grid, hallway_axis
from dialnav.navigation import Navigator, NavStatus
from dialnav.plan import Command, CommandKind
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist, wrap_angle

__all__ = ["FINISH_COMMAND", "CommandExecutor"]

# Driving on along a hallway: int-L_forward's goals point ahead whether or not a branch is there,
# and it fails only where the hallway ends.
FINISH_COMMAND = Command.from_name("int-L_forward")
TURN_AROUND = "int-B_backward"  # the turn that must end facing the other way …
_TURNED_AROUND = math.radians(30.0)  # … to within this of straight back down the hallway


@dataclass(frozen=True, slots=True)
class _Vote:
    output: NavOutput
    goal: Pose2D  # the output's goal in the map frame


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
        self._log: list[CommandLog] = []
        self._window: deque[_Vote] = deque(maxlen=self.config.window)
        self._confirm: list[_Vote] = []
        self._t0: float | None = None
        self._cmd_t0 = 0.0
        self._cmd_pose: Pose2D | None = None
        self._outputs = 0
        self._goal: Pose2D | None = None
        self._goal_t = -math.inf
        self._stuck = 0
        self._finish_from: Pose2D | None = None
        self._short_of: tuple[Pose2D, float] | None = None  # the last turn's stop line, when
        # its goal came before the goal hallway's walls did: the finish drives on to them
        self._last_pose = Pose2D(0.0, 0.0, 0.0)
        self._now = 0.0
        self._active_goal: Pose2D | None = None
        self._approached = False  # whether this vote already drove to its last forward goal
        self._turn_retries = 0  # nearer turn goals tried after the navigator found no path
        self._confirm_yaw = 0.0  # rad; the heading the robot stopped at to confirm (map frame)
        self._stop_line: tuple[Pose2D, float] | None = None  # the last turn's junction, facing
        # down the goal hallway, and how far past it to stop (m)
        self._there_t: float | None = None  # when a turn-around reached its goal (s)
        self._travel = Travel()  # reversing on after a turn it had no room for
        self._turn_heading = 0.0  # rad, map frame: the way a turn leads
        self._passed: tuple[Pose2D, Command] | None = None  # where the last pass was decided
        # and its command, until the robot has driven ``pass_depth`` on from there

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
        votes = Counter(str(v.output.status) for v in self._window)
        current = self._current()
        return ExecutionFeedback(
            self._phase, self._index, current.name if current else None, dict(votes)
        )

    @property
    def log(self) -> tuple[CommandLog, ...]:
        """Per-command log so far."""
        return tuple(self._log)

    # -- the step -------------------------------------------------------------------------------
    def step(self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float) -> Twist:
        """The velocity command for this tick; ``pose`` is the SLAM pose in ``grid``'s frame."""
        if self._phase is ExecPhase.STOPPED:
            return Twist()
        self._last_pose, self._now = pose, t
        if self._t0 is None:
            self._t0, self._cmd_t0, self._cmd_pose = t, t, pose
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

    def _observe(self, pose: Pose2D, grid: OccupancyGrid, command: Command) -> _Vote:
        pose = self._travel.view(pose)
        if self._phase is ExecPhase.CONFIRMING:
            pose = Pose2D(pose.x, pose.y, self._confirm_yaw)
        crop = crop_grid(grid, pose, self.policy.crop_config)
        if self._travel.heading is not None and self._phase is not ExecPhase.CONFIRMING:
            self._travel.follow(pose, hallway_axis(crop, self.policy.crop_config))
        out = self.policy.predict(crop, command)
        self._outputs += 1
        return _Vote(out, out.goal_pose(pose))

    def _passing(self, pose: Pose2D) -> Command | None:
        """The pass command to drive on with, while the robot is nearer than ``pass_depth``
        to where it was decided; none once it is that far."""
        if self._passed is None:
            return None
        decided, command = self._passed
        if pose.distance_to(decided) < self.config.pass_depth:
            return command
        self._passed = None
        return None

    def _passing_on(
        self, vote: _Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        """Drive on past the branch just passed; where the hallway ends first, stop: the next
        command reads the map from here."""
        if vote.output.status is Status.FAILURE:
            self._passed = None
            self.navigator.cancel()
            return Twist()
        return self._pursue(vote.goal, pose, grid, scan, t)

    def _driving(
        self, vote: _Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        self._window.append(vote)
        forward = next(
            (v for v in reversed(self._window) if v.output.status is Status.FORWARD), None
        )
        majority = _majority(self._window)
        if len(self._window) == self._window.maxlen and majority is not Status.FORWARD:
            far = forward is not None and pose.distance_to(forward.goal) > self.config.approach_min
            if majority is Status.FAILURE and far and not self._approached and forward:
                self._approached = True
                self._phase = ExecPhase.APPROACHING
                self._go(forward.goal)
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
        """Drive toward a forward goal, replacing the active one when it moved or went stale."""
        cfg = self.config
        stale = self._goal is None or t - self._goal_t >= cfg.regoal_period
        moved = self._goal is not None and self._goal.distance_to(goal) > cfg.regoal_distance
        if self.navigator.is_done() or stale or moved:
            result = self.navigator.result()
            if result is not None and result.status is NavStatus.BLOCKED:
                self._stuck += 1
            self._goal, self._goal_t = goal, t
            try:
                self._go(goal)
            except NavigationError as err:
                return self._stop(ExecStatus.BLOCKED, f"bad goal from the policy: {err}", "blocked")
        if self._stuck >= cfg.stuck_goals:
            return self._stop(
                ExecStatus.BLOCKED,
                f"{self._stuck} goals in a row could not be reached",
                "blocked",
            )
        twist = self.navigator.step(pose, grid, scan, t)
        result = self.navigator.result()
        if result is not None and result.status is NavStatus.REACHED:
            self._stuck = 0
        return twist

    def _approaching(
        self, vote: _Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        """Drive to the last forward goal while still voting; confirm once there (or on a
        transition majority, or when the navigator gives up)."""
        self._window.append(vote)
        twist = self.navigator.step(pose, grid, scan, t)
        if _majority(self._window) is Status.TRANSITION or self.navigator.is_done():
            self.navigator.cancel()
            self._start_confirming(pose)
            return Twist()
        return twist

    def _start_confirming(self, pose: Pose2D) -> None:
        """Stop and take ``confirm`` outputs, all read with the heading the robot stopped at: a
        robot still turning as it brakes must not flip which hallway is "ahead" mid-vote."""
        self._phase, self._confirm = ExecPhase.CONFIRMING, []
        self._confirm_yaw = self._travel.view(pose).yaw

    def _confirming(
        self, vote: _Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        self._confirm.append(vote)
        if len(self._confirm) < self.config.confirm:
            return Twist()
        decision = _majority(self._confirm)
        if decision is Status.FAILURE:
            command = self._current()
            name = command.name if command else FINISH_COMMAND.name
            return self._stop(
                ExecStatus.CANNOT_FOLLOW,
                f"{name}: the hallway ends without the intersection this command needs",
                "failure",
            )
        if decision is Status.TRANSITION:
            goal = mean_goal([v.goal for v in self._confirm if v.output.status is decision])
            stopped = Pose2D(pose.x, pose.y, self._confirm_yaw)
            crop = crop_grid(grid, stopped, self.policy.crop_config)
            axis = hallway_axis(crop, self.policy.crop_config)  # the hallway it stopped in
            along = Pose2D(pose.x, pose.y, wrap_angle(stopped.yaw + axis))
            last = self._index == len(self._commands) - 1
            turn = turn_goal(along, goal, self.config, last)
            self._stop_line, self._turn_heading = turn.stop_line, turn.heading
            command = self._current()
            if turn.passes and not last and command is not None:
                self._passed = (pose, command)
            self._go(turn.goal, use_yaw=self._current_is_turnaround())
            self._phase = ExecPhase.TURNING
            return self.navigator.step(pose, grid, scan, t)
        self._phase, self._approached = ExecPhase.DRIVING, False
        self._window.clear()
        self._window.extend(self._confirm)
        return self._driving(self._confirm[-1], pose, grid, scan, t)

    def _turning(
        self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        twist = self.navigator.step(pose, grid, scan, t)
        result = self.navigator.result()
        goal = self._active_goal
        if self._stop_line is not None:
            # The last turn drives on toward a goal deeper in the hallway (a wide, smooth turn)
            # and stops once it is far enough past the junction and has left the junction's
            # open square (or lobby) for the goal hallway itself: walls on both sides.
            done = self._in_goal_hallway(pose, grid, self._stop_line)
            if result is not None and not done:
                # The turn's goal came first (it is a policy goal: as deep as the policy saw):
                # drive on down the goal hallway until its walls begin (FINISHING).
                self._short_of = self._stop_line
        else:
            done = goal is not None and pose.distance_to(goal) <= self.config.turn_tolerance
            if goal is not None and self._current_is_turnaround():
                done = self._turned_around(pose, goal, t, done or result is not None)
        if done:
            # A turn goal is a mean of policy goals, not a place to hit exactly, and a navigator
            # creeping up on it in a tight corner can stall: near enough is there.
            self.navigator.cancel()
        elif result is None:
            return twist
        elif result.status is NavStatus.BLOCKED and self._turn_retries < self.config.turn_retries:
            # The turn goal may sit in space the map cannot reach yet: aim halfway there.
            self._turn_retries += 1
            self._go(within(pose, result.goal, 0.5 * pose.distance_to(result.goal)))
            return Twist()
        elif result.status is not NavStatus.REACHED and pose.distance_to(result.goal) > 1.5:
            return self._stop(
                ExecStatus.BLOCKED, f"could not drive the turn: {result.reason}", str(result.status)
            )
        self._close_command("transition", pose, t)
        self._index += 1
        self._window.clear()
        self._goal, self._approached, self._turn_retries, self._stop_line = None, False, 0, None
        self._there_t = None
        self._travel.after_turn(pose.yaw, self._turn_heading)
        self._phase = ExecPhase.DRIVING if self._current() is not None else ExecPhase.FINISHING
        return Twist()

    def _finishing(
        self, vote: _Vote, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist:
        cfg = self.config
        if self._finish_from is None:
            self._finish_from, self._cmd_t0, self._cmd_pose = pose, t, pose
        driven = pose.distance_to(self._finish_from)
        out_of_time = t - self._cmd_t0 > cfg.finish_timeout
        distance = cfg.finish_distance
        if self._short_of is not None:
            if self._in_goal_hallway(pose, grid, self._short_of):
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

    def _in_goal_hallway(
        self, pose: Pose2D, grid: OccupancyGrid, stop_line: tuple[Pose2D, float]
    ) -> bool:
        crop, walls = self.policy.crop_config, self.config.final_walls
        return in_goal_hallway(pose, grid, stop_line, crop, walls)

    # -- bookkeeping ------------------------------------------------------------------------------
    @property
    def goal(self) -> Pose2D | None:
        """The goal the navigator is driving to now (map frame), if any."""
        return None if self.navigator.is_done() else self._active_goal

    def _turned_around(self, pose: Pose2D, goal: Pose2D, t: float, there: bool) -> bool:
        """Whether a turn-around is over: facing back (within ``_TURNED_AROUND`` of ``goal``'s
        heading) once ``there``; or, where the hallway is too narrow to turn in,
        ``turnaround_wait`` s after arriving: the robot then *travels* the other way (it reads
        the map facing back, see :class:`Travel`) and turns for real once it has room."""
        if not there:
            return False
        if abs(wrap_angle(goal.yaw - pose.yaw)) <= _TURNED_AROUND:
            return True
        if self._there_t is None:
            self._there_t = t
        return t - self._there_t >= self.config.turnaround_wait

    def _current_is_turnaround(self) -> bool:
        command = self._current()
        return command is not None and command.name == TURN_AROUND

    def _go(self, goal: Pose2D, *, use_yaw: bool = False) -> None:
        self.navigator.go_to(goal, timeout=self.config.turn_timeout, use_yaw=use_yaw)
        self._active_goal = goal

    def _close_command(self, status: str, pose: Pose2D, t: float) -> None:
        command = self._current()
        self._log.append(
            CommandLog(
                name=command.name if command else "finish",
                status=status,
                start_time=self._cmd_t0,
                end_time=t,
                start_pose=self._cmd_pose or pose,
                end_pose=pose,
                outputs=self._outputs,
            )
        )
        self._cmd_t0, self._cmd_pose, self._outputs = t, pose, 0

    def _stop(self, status: ExecStatus, reason: str, log_status: str) -> Twist:
        pose = self._last_pose
        if self._current() is not None or status is ExecStatus.DONE:
            self._close_command(log_status, pose, self._now)
        self.navigator.cancel()
        self._phase = ExecPhase.STOPPED
        self._result = ExecutionResult(status, reason, tuple(self._log), pose, self._index)
        return Twist()


def _majority(votes: Sequence[_Vote] | deque[_Vote]) -> Status:
    """The most common status; ties go to ``forward`` (keep driving), then ``transition``."""
    counts = Counter(v.output.status for v in votes)
    return max((Status.FORWARD, Status.TRANSITION, Status.FAILURE), key=lambda s: counts[s])
