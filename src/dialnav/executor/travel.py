"""The way the robot travels, when that is not the way it faces.

After a turn with no room to face the new way (a turn-around in a hallway too narrow to turn on
the spot), the robot travels on in reverse. It then reads the map facing the way it travels,
along the hallway's axis (its own heading swings as it reverses), until it has turned.
"""

from __future__ import annotations

import math

from dialnav.types import Pose2D, wrap_angle

__all__ = ["FACES", "Travel"]

FACES = math.radians(45.0)  # a robot heading within this of the way it travels faces that way


class Travel:
    """The heading (map frame, rad) the robot travels while it faces another way, or none."""

    def __init__(self) -> None:
        self.heading: float | None = None

    def after_turn(self, yaw: float, heading: float) -> None:
        """A turn that leads ``heading`` ended with the robot facing ``yaw``."""
        self.heading = heading if abs(wrap_angle(yaw - heading)) > FACES else None

    def view(self, pose: Pose2D) -> Pose2D:
        """The pose the map is read at: the robot's, or facing the way it travels."""
        if self.heading is None:
            return pose
        if abs(wrap_angle(pose.yaw - self.heading)) <= FACES:
            self.heading = None  # it has turned the way it travels
            return pose
        return Pose2D(pose.x, pose.y, self.heading)

    def follow(self, view: Pose2D, axis: float) -> None:
        """Keep travelling along the hallway axis ``axis`` (rad, relative to ``view``'s yaw)."""
        if self.heading is not None:
            self.heading = wrap_angle(view.yaw + axis)
