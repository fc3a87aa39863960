"""The agent: dialogue → commands → executor → robot (SPEC §1).

The front door::

    agent = Agent.default()
    run = agent.follow(["go straight and turn left at the end", "it's on your right"], world, start)
    run.robot_report, run.final_pose, run.plan
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from dialnav.agent.run import AgentRun, Person, RobotReport
from dialnav.dialogue import (
    DialogueConfig,
    DialogueManager,
    Parser,
    default_parser,
    make_parser,
)
from dialnav.executor import CommandExecutor, CommandLog, ExecStatus, ExecutorConfig
from dialnav.mapping import Slam, SlamConfig
from dialnav.nav import NavPolicy, make_policy
from dialnav.navigation import Navigator, NavigatorConfig
from dialnav.plan import UNKNOWN, Command, plan_to_commands
from dialnav.robots import Robot, SimRobot
from dialnav.sim import SimConfig
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["Agent", "AgentConfig", "Drive", "DriveTick", "ScriptedPerson"]

_EXEC_REPORT = {
    ExecStatus.DONE: RobotReport.DONE,
    ExecStatus.CANNOT_FOLLOW: RobotReport.CANNOT_FOLLOW,
    ExecStatus.NEEDS_ELEVATOR: RobotReport.NEEDS_ELEVATOR,
    ExecStatus.BLOCKED: RobotReport.BLOCKED,
    ExecStatus.TIMEOUT: RobotReport.TIMEOUT,
    ExecStatus.CANCELED: RobotReport.TIMEOUT,
}


@dataclass(frozen=True, slots=True)
class AgentConfig:
    """How the agent is put together; every part has working defaults."""

    # A name of dialnav.dialogue.PARSERS: neural where its weights are installed, else rule.
    parser: str = field(default_factory=default_parser)
    policy: str = "geometric"  # a name of dialnav.nav.POLICIES
    tick: float = 0.1  # s; policy, SLAM and control rate (10 Hz, as in the paper)
    deadline: float = 600.0  # s of robot time for the drive
    seed: int = 0  # simulator noise
    dialogue: DialogueConfig = field(default_factory=DialogueConfig)
    executor: ExecutorConfig = field(default_factory=ExecutorConfig)
    navigator: NavigatorConfig = field(default_factory=NavigatorConfig)
    slam: SlamConfig = field(default_factory=SlamConfig)
    sim: SimConfig = field(default_factory=SimConfig)


@dataclass(frozen=True, slots=True)
class DriveTick:
    """One tick of a drive, for replays: where the robot is, what it sees and decides.

    ``grid`` (the SLAM map) is kept only on some ticks to bound memory; it is ``None`` otherwise.
    """

    time: float
    true_pose: Pose2D | None
    slam_pose: Pose2D
    scan: LaserScan | None
    grid: OccupancyGrid | None
    command: str | None
    phase: str
    goal: Pose2D | None


@dataclass(frozen=True, slots=True, eq=False)
class Drive:
    """How a drive ended, with true and SLAM trajectories ``(N, 3)``."""

    report: RobotReport
    reason: str
    log: tuple[CommandLog, ...]
    trajectory: FloatArray = field(repr=False)
    slam_trajectory: FloatArray = field(repr=False)


class ScriptedPerson:
    """A person who says the given lines in order, then nothing (silence)."""

    def __init__(self, lines: Iterable[str]) -> None:
        self._lines: Iterator[str] = iter(lines)

    def reply(self, robot_says: str) -> str | None:
        """The next line, whatever the robot said."""
        del robot_says
        return next(self._lines, None)


TickHook = Callable[[DriveTick], None]


class Agent:
    """Asks a person the way, then drives a robot there on its own SLAM map."""

    def __init__(self, parser: Parser, policy: NavPolicy, config: AgentConfig | None = None):
        self.parser = parser
        self.policy = policy
        self.config = config or AgentConfig()

    @classmethod
    def default(
        cls, parser: str | None = None, policy: str | None = None, config: AgentConfig | None = None
    ) -> Agent:
        """An agent with the named parser and policy (else those of ``config`` or its defaults)."""
        base = config or AgentConfig()
        cfg = replace(base, parser=parser or base.parser, policy=policy or base.policy)
        return cls(make_parser(cfg.parser), make_policy(cfg.policy), cfg)

    # -- the whole job ----------------------------------------------------------------------------
    def run(
        self,
        truth: OccupancyGrid,
        start: Pose2D,
        person: Person,
        destination: str = "the destination",
        *,
        on_tick: TickHook | None = None,
    ) -> AgentRun:
        """Ask ``person`` the way to ``destination``, then drive a simulated robot in ``truth``."""
        wall0 = time.perf_counter()
        manager = self.converse(person, destination)
        robot = SimRobot(truth, start, self.config.sim, self.config.seed)
        plan = manager.plan
        commands = plan_to_commands(plan)
        if commands or plan.segments[0].start != UNKNOWN:
            drive = self.drive(robot, commands, on_tick=on_tick)
        else:
            drive = Drive(
                RobotReport.INCOMPLETE_PLAN,
                "no usable part of the plan to drive",
                (),
                np.array([start.as_tuple()]),
                np.array([start.as_tuple()]),
            )
        report, reason = drive.report, drive.reason
        if report is RobotReport.DONE and not plan.is_complete:
            report, reason = (
                RobotReport.INCOMPLETE_PLAN,
                "drove the usable part of an incomplete plan",
            )
        return AgentRun(
            transcript=tuple(manager.transcript),
            plan=plan,
            commands=commands,
            log=drive.log,
            final_pose=robot.ground_truth(),
            robot_report=report,
            reason=reason,
            collisions=robot.collisions,
            trajectory=drive.trajectory,
            slam_trajectory=drive.slam_trajectory,
            sim_time=robot.time,
            wall_time=time.perf_counter() - wall0,
        )

    def follow(
        self,
        directions: str | Iterable[str],
        truth: OccupancyGrid,
        start: Pose2D,
        destination: str = "the destination",
    ) -> AgentRun:
        """Take scripted replies (one string or several, in order) and drive."""
        lines = [directions] if isinstance(directions, str) else list(directions)
        return self.run(truth, start, ScriptedPerson(lines), destination)

    # -- the parts --------------------------------------------------------------------------------
    def converse(self, person: Person, destination: str = "the destination") -> DialogueManager:
        """Ask ``person`` until the plan is complete or the dialogue gives up."""
        manager = DialogueManager(self.parser, destination, self.config.dialogue)
        said = manager.opening()
        while not manager.done:
            said = manager.reply(person.reply(said)).say
        return manager

    def drive(
        self,
        robot: Robot,
        commands: tuple[Command, ...],
        *,
        on_tick: TickHook | None = None,
        map_every: int = 5,
    ) -> Drive:
        """Execute ``commands`` on ``robot`` with online SLAM, until done or the deadline."""
        cfg = self.config
        slam = Slam(cfg.slam)
        executor = CommandExecutor(self.policy, Navigator(cfg.navigator), cfg.executor)
        executor.execute(commands)
        scan: LaserScan | None = None
        for scan in robot.drive(Twist(), cfg.tick):
            slam.update(scan, robot.odometry())
        true_poses: list[tuple[float, float, float]] = []
        slam_poses: list[tuple[float, float, float]] = []
        report, reason = RobotReport.TIMEOUT, f"the drive's {cfg.deadline:.0f} s deadline passed"
        t0, ticks = robot.time, 0
        while robot.time - t0 < cfg.deadline:
            grid = slam.map()
            twist = executor.step(slam.pose, grid, scan, robot.time)
            truth = robot.ground_truth()
            true_poses.append((truth or slam.pose).as_tuple())
            slam_poses.append(slam.pose.as_tuple())
            if on_tick is not None:
                fb = executor.feedback()
                keep = grid if ticks % map_every == 0 else None
                on_tick(
                    DriveTick(
                        robot.time,
                        truth,
                        slam.pose,
                        scan,
                        keep,
                        fb.command,
                        fb.phase,
                        executor.goal,
                    )
                )
            result = executor.result()
            if result is not None:
                report, reason = _EXEC_REPORT[result.status], result.reason
                break
            for scan in robot.drive(twist, cfg.tick):
                slam.update(scan, robot.odometry())
            ticks += 1
            if robot.collisions:
                report, reason = RobotReport.COLLISION, f"touched an obstacle at {robot.time:.1f} s"
                break
        executor.cancel()
        return Drive(report, reason, executor.log, np.array(true_poses), np.array(slam_poses))
