"""Record a running simulation (with or without SLAM) into a ROS 2 bag, sweep by sweep."""

from __future__ import annotations

from dialnav.errors import ConfigError
from dialnav.mapping import Slam
from dialnav.record.bag import BagWriter
from dialnav.types import LaserScan, Pose2D, Twist

__all__ = ["RunRecorder"]


class RunRecorder:
    """Writes ``/scan``, ``/odom``, ``/tf`` (and ``/ground_truth``) for every sweep, and
    ``/map`` at ``map_rate_hz`` of simulated time (a full grid is large; 1 Hz as slam_toolbox
    publishes by default)."""

    def __init__(self, writer: BagWriter, map_rate_hz: float = 1.0) -> None:
        if not map_rate_hz > 0:
            raise ConfigError(f"map_rate_hz must be > 0, got {map_rate_hz!r}")
        self.writer = writer
        self.map_period = 1.0 / map_rate_hz
        self._next_map = 0.0

    def sweep(
        self,
        scan: LaserScan,
        odom: Pose2D,
        velocity: Twist,
        slam: Slam | None = None,
        truth: Pose2D | None = None,
    ) -> None:
        """Record one sweep with the odometry (and SLAM state, ground truth) at its time."""
        w, t = self.writer, scan.stamp
        w.scan(scan)
        w.odometry(t, odom, velocity)
        map_to_odom = slam.map_to_odom if slam is not None else Pose2D(0.0, 0.0, 0.0)
        w.transforms(t, map_to_odom, odom)
        if truth is not None:
            w.ground_truth(t, truth, velocity)
        if slam is not None and t >= self._next_map - 1e-9:
            w.map(slam.map())
            self._next_map = t + self.map_period

    def goal(self, stamp: float, pose: Pose2D) -> None:
        """Record a navigation goal (``/goal_pose``)."""
        self.writer.goal(stamp, pose)
