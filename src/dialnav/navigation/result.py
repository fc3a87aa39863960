"""What the navigator reports: final results and feedback while driving (Nav2's action types)."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from dialnav.types import Pose2D

__all__ = ["NavFeedback", "NavPhase", "NavResult", "NavStatus"]


class NavStatus(enum.StrEnum):
    """How a goal ended."""

    REACHED = "reached"  # within the goal tolerance (position, and yaw when asked)
    BLOCKED = "blocked"  # no path, or stuck after every recovery: the goal is unreachable
    TIMED_OUT = "timed_out"  # the deadline passed first
    CANCELED = "canceled"  # cancel() was called


class NavPhase(enum.StrEnum):
    """What the navigator is doing while a goal is active."""

    PLANNING = "planning"
    DRIVING = "driving"
    ROTATING = "rotating"
    ALIGNING = "aligning"  # at the goal position, turning to the goal yaw
    WAITING = "waiting"  # the way ahead is blocked; waiting for a replan
    RECOVERING = "recovering"


@dataclass(frozen=True, slots=True)
class NavResult:
    """The outcome of one goal.

    ``distance_travelled`` is what the robot drove (m, from the poses it was stepped with),
    ``path_length`` the length of the first global path (m; 0 when none was found),
    ``elapsed`` the time (s) from the first step to the end.
    """

    status: NavStatus
    reason: str
    goal: Pose2D
    final_pose: Pose2D | None
    distance_travelled: float
    path_length: float
    elapsed: float
    replans: int
    recoveries: int

    @property
    def reached(self) -> bool:
        """Whether the goal was reached."""
        return self.status is NavStatus.REACHED


@dataclass(frozen=True, slots=True)
class NavFeedback:
    """Progress on the active goal (``distance_remaining``: along the current path, m)."""

    phase: NavPhase
    distance_remaining: float
    distance_travelled: float
    elapsed: float
    replans: int
    recoveries: int
