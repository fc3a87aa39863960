"""A scripted driver that follows waypoints using the TRUE pose.

It is for measurement and data generation (drive a loop to test SLAM, drive along hallway
centres to record training maps), not the product's controller: it sees the ground truth and
knows nothing of obstacles between waypoints.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from dialnav.errors import RobotError
from dialnav.types import Pose2D, Twist, wrap_angle

__all__ = ["WaypointFollower"]


class WaypointFollower:
    """Proportional heading control towards each waypoint in turn, optionally looping.

    Speed falls off as ``cos²`` of the heading error, so the robot turns on the spot at corners
    and drives straight between them.
    """

    def __init__(
        self,
        waypoints: Sequence[tuple[float, float]],
        *,
        loop: bool = True,
        speed: float = 1.0,  # m/s on straight stretches
        turn_gain: float = 2.0,  # rad/s per rad of heading error
        tolerance: float = 0.4,  # m, a waypoint counts as reached this close
    ) -> None:
        if len(waypoints) < 1:
            raise RobotError("WaypointFollower needs at least one waypoint, got none")
        self.waypoints = [(float(x), float(y)) for x, y in waypoints]
        self.loop = loop
        self.speed = speed
        self.turn_gain = turn_gain
        self.tolerance = tolerance
        self.index = 0  # the waypoint being driven to
        self.laps = 0

    @property
    def done(self) -> bool:
        """Whether the last waypoint was reached (never, when looping)."""
        return self.index >= len(self.waypoints)

    def command(self, pose: Pose2D) -> Twist:
        """The velocity command for the robot at ``pose`` (zero once done)."""
        while not self.done:
            gx, gy = self.waypoints[self.index]
            if math.hypot(gx - pose.x, gy - pose.y) >= self.tolerance:
                error = wrap_angle(math.atan2(gy - pose.y, gx - pose.x) - pose.yaw)
                forward = max(0.0, math.cos(error)) ** 2
                return Twist(self.speed * forward, self.turn_gain * error)
            self.index += 1
            if self.loop and self.done:
                self.index, self.laps = 0, self.laps + 1
        return Twist(0.0, 0.0)
