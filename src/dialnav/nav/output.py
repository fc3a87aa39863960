"""What the navigation policy says about one crop and command: a goal and a feedback status."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from dialnav.errors import ConfigError
from dialnav.types import Pose2D

__all__ = ["STATUSES", "NavOutput", "Status"]


class Status(enum.StrEnum):
    """Feedback status of the paper (§VI): keep driving, advance to the next command, or give up."""

    FORWARD = "forward"  # the command's intersection is not here yet: drive on down the hallway
    TRANSITION = "transition"  # the intersection is here: the goal executes the turn
    FAILURE = "failure"  # the hallway ends without the intersection: the command cannot be done


# Class order of the status head of every learned policy.
STATUSES = (Status.FORWARD, Status.TRANSITION, Status.FAILURE)


@dataclass(frozen=True, slots=True)
class NavOutput:
    """A driving goal in the robot frame (metres, +x ahead, +y left) and a feedback status.

    ``probs`` holds the status probabilities in :data:`STATUSES` order when the policy has them.
    A ``failure`` output's goal is ``(0, 0)``: stay where you are.
    """

    goal_x: float
    goal_y: float
    status: Status
    probs: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.goal_x) and math.isfinite(self.goal_y)):
            raise ConfigError(f"NavOutput goal must be finite, got ({self.goal_x}, {self.goal_y})")
        if not isinstance(self.status, Status):
            object.__setattr__(self, "status", Status(self.status))

    @property
    def goal(self) -> tuple[float, float]:
        """``(x, y)`` in metres, robot frame."""
        return (self.goal_x, self.goal_y)

    def goal_pose(self, robot: Pose2D) -> Pose2D:
        """The goal in the map frame, heading along the direction from the robot to the goal."""
        x, y = robot.to_parent(self.goal_x, self.goal_y)
        heading = math.atan2(self.goal_y, self.goal_x) if self.goal != (0.0, 0.0) else 0.0
        return Pose2D(x, y, robot.compose(Pose2D(0.0, 0.0, heading)).yaw)
