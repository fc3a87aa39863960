"""What the command executor reports: its result, per-command log and feedback."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from dialnav.types import Pose2D

__all__ = ["CommandLog", "ExecPhase", "ExecStatus", "ExecutionFeedback", "ExecutionResult"]


class ExecStatus(enum.StrEnum):
    """How executing a plan's commands ended."""

    DONE = "done"  # every command transitioned; the robot drove on into the goal hallway
    CANNOT_FOLLOW = "cannot_follow"  # the policy voted failure: a command cannot be executed here
    NEEDS_ELEVATOR = "needs_elevator"  # reached a change-floor on a single-floor robot
    BLOCKED = "blocked"  # the navigator could not reach the goals the policy gave
    TIMEOUT = "timeout"  # the deadline passed
    CANCELED = "canceled"


class ExecPhase(enum.StrEnum):
    """What the executor is doing."""

    DRIVING = "driving"  # voting over outputs, driving to the newest forward goal
    APPROACHING = "approaching"  # a failure vote: first drive to the last forward goal
    CONFIRMING = "confirming"  # stopped, taking more outputs before deciding
    TURNING = "turning"  # driving to the mean transition goal
    FINISHING = "finishing"  # driving on along the goal hallway
    STOPPED = "stopped"


@dataclass(frozen=True, slots=True)
class CommandLog:
    """How one command went: its name, outcome, and when and where it started and ended."""

    name: str
    status: str  # "transition", "failure", "blocked", "timeout", "needs_elevator", "finish"
    start_time: float
    end_time: float
    start_pose: Pose2D
    end_pose: Pose2D
    outputs: int  # policy outputs taken during the command


@dataclass(frozen=True, slots=True)
class ExecutionFeedback:
    """Progress: which command is running and how the vote stands."""

    phase: ExecPhase
    command_index: int
    command: str | None
    votes: dict[str, int]


@dataclass(frozen=True, slots=True)
class ExecutionResult:
    """The outcome of executing a command sequence."""

    status: ExecStatus
    reason: str
    log: tuple[CommandLog, ...]
    final_pose: Pose2D  # the SLAM pose where the robot stopped (map frame)
    commands_done: int
