"""The ``Robot`` contract: what the agent needs of a robot, simulated or real."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from dialnav.types import LaserScan, Pose2D, Twist

__all__ = ["Robot"]


@runtime_checkable
class Robot(Protocol):
    """A differential-drive robot with a 2D LiDAR and wheel odometry.

    The agent drives it in ticks: :meth:`drive` applies a velocity command for ``dt`` seconds of
    the robot's clock and returns the LiDAR sweeps taken meanwhile (oldest first). For a real
    robot the clock is wall time and ``drive`` blocks for ``dt``; for a simulator it is simulated
    time and ``drive`` returns as fast as it can compute.

    :meth:`odometry` is the wheel-odometry pose in the ``odom`` frame, which equals the map frame
    at the start. :meth:`ground_truth` is the true pose in the map frame where the robot knows it
    (a simulator), ``None`` otherwise; it is used for scoring only, never for driving.
    :attr:`collisions` counts contacts with obstacles (bumper events on a real robot).
    """

    @property
    def time(self) -> float:
        """Seconds on the robot's clock since it started."""
        ...

    @property
    def collisions(self) -> int:
        """Contacts with obstacles so far."""
        ...

    def drive(self, twist: Twist, dt: float) -> tuple[LaserScan, ...]:
        """Apply ``twist`` for ``dt`` seconds; the sweeps taken meanwhile."""
        ...

    def odometry(self) -> Pose2D:
        """The wheel-odometry pose now."""
        ...

    def ground_truth(self) -> Pose2D | None:
        """The true pose, where known (simulation); ``None`` on a real robot."""
        ...
