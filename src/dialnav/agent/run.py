"""The record of one agent run: the dialogue, the plan, the drive, and how it ended."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from dialnav.executor import CommandLog
from dialnav.plan import Command, Plan
from dialnav.types import FloatArray, Pose2D

__all__ = ["AgentRun", "Person", "RobotReport"]


class Person(Protocol):
    """Someone who answers the robot: a simulated person, a script, a microphone."""

    def reply(self, robot_says: str) -> str | None:
        """The answer to what the robot just said; ``None`` is silence."""
        ...


class RobotReport(enum.StrEnum):
    """What the robot believes happened (the trial JSON's ``robot_report``)."""

    DONE = "done"  # it reached the goal hallway
    CANNOT_FOLLOW = "cannot_follow"  # it stopped on a failure status: the plan is impossible here
    INCOMPLETE_PLAN = "incomplete_plan"  # the dialogue ended without a complete plan
    NEEDS_ELEVATOR = "needs_elevator"  # it reached the elevator; it cannot change floors
    BLOCKED = "blocked"  # the navigator could not reach the policy's goals
    COLLISION = "collision"  # it touched an obstacle (a trial needing intervention)
    TIMEOUT = "timeout"  # the deadline passed


@dataclass(frozen=True, slots=True, eq=False)
class AgentRun:
    """Everything one run produced. ``final_pose`` is the TRUE pose (map frame) where it stopped;
    ``trajectory`` holds true ``(x, y, yaw)`` and ``slam_trajectory`` the SLAM estimates, 10 Hz.
    """

    transcript: tuple[tuple[str, str], ...]
    plan: Plan
    commands: tuple[Command, ...]
    log: tuple[CommandLog, ...]
    final_pose: Pose2D
    robot_report: RobotReport
    reason: str
    collisions: int
    trajectory: FloatArray = field(repr=False)
    slam_trajectory: FloatArray = field(repr=False)
    sim_time: float = 0.0
    wall_time: float = 0.0

    @property
    def distance(self) -> float:
        """True distance driven, m."""
        steps = np.diff(self.trajectory[:, :2], axis=0)
        return float(np.hypot(steps[:, 0], steps[:, 1]).sum()) if len(steps) else 0.0

    @property
    def ate(self) -> float:
        """RMSE between true and SLAM positions over the run, m (map frame = start frame)."""
        if not len(self.trajectory):
            return 0.0
        d = self.trajectory[:, :2] - self.slam_trajectory[:, :2]
        return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))

    def to_json(self) -> dict[str, Any]:
        """The JSON-ready record (``dialnav trial --out``)."""
        return {
            "dialogue": [{"speaker": s, "text": t} for s, t in self.transcript],
            "final_plan": self.plan.to_json(),
            "commands": [c.name for c in self.commands],
            "execution_log": [
                {
                    "command": e.name,
                    "status": e.status,
                    "start_time": round(e.start_time, 2),
                    "end_time": round(e.end_time, 2),
                    "start_pose": _pose(e.start_pose),
                    "end_pose": _pose(e.end_pose),
                    "policy_outputs": e.outputs,
                }
                for e in self.log
            ],
            "final_pose": _pose(self.final_pose),
            "robot_report": str(self.robot_report),
            "reason": self.reason,
            "collisions": self.collisions,
            "distance_m": round(self.distance, 3),
            "ate_m": round(self.ate, 4),
            "sim_time_s": round(self.sim_time, 2),
            "wall_time_s": round(self.wall_time, 3),
        }


def _pose(p: Pose2D) -> list[float]:
    return [round(p.x, 3), round(p.y, 3), round(p.yaw, 4)]
