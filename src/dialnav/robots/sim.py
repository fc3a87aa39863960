"""The simulated robot behind the :class:`Robot` protocol."""

from __future__ import annotations

from dialnav.sim import SimConfig, Simulator
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["SimRobot"]


class SimRobot:
    """A :class:`dialnav.sim.Simulator` seen through the :class:`Robot` protocol."""

    def __init__(
        self,
        truth: OccupancyGrid,
        start: Pose2D,
        config: SimConfig | None = None,
        seed: int | None = 0,
    ) -> None:
        self.sim = Simulator(truth, start, config, seed)

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self.sim.time

    @property
    def collisions(self) -> int:
        """Contacts with walls so far."""
        return self.sim.collisions

    def drive(self, twist: Twist, dt: float) -> tuple[LaserScan, ...]:
        """Drive for ``dt`` simulated seconds."""
        return self.sim.step(twist, dt)

    def odometry(self) -> Pose2D:
        """The drifting wheel-odometry pose."""
        return self.sim.odometry()

    def ground_truth(self) -> Pose2D:
        """The true pose."""
        return self.sim.true_pose
