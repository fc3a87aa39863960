"""A fast 2D simulator of a differential-drive robot with a LiDAR, on its own clock."""

from __future__ import annotations

import math

import numpy as np

from dialnav.errors import RobotError
from dialnav.sim.config import SimConfig
from dialnav.sim.footprint import Footprint, blocked_cells
from dialnav.sim.lidar import Lidar
from dialnav.sim.odometry import WheelOdometry
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist, wrap_angle

__all__ = ["Simulator"]

_BISECTIONS = 5  # halvings used to bring a blocked robot up to the obstacle


def _approach(current: float, target: float, max_change: float) -> float:
    return current + min(max(target - current, -max_change), max_change)


class Simulator:
    """One robot in one truth world; all state is the instance's own.

    ``truth`` is the world: cells that are not free (occupied or unknown) are walls for the
    LiDAR and for collisions. Time is simulated: :meth:`step` advances it by ``dt`` seconds,
    however long that takes on the wall clock. The LiDAR sweeps every ``1 / lidar.rate_hz``
    simulated seconds; :meth:`step` returns the sweeps that came due during it.

    A robot that would enter a wall stops at the wall instead (its velocity drops to zero) and
    :attr:`collisions` counts each new contact.
    """

    def __init__(
        self,
        truth: OccupancyGrid,
        start: Pose2D,
        config: SimConfig | None = None,
        seed: int | None = 0,
    ) -> None:
        self.config = config if config is not None else SimConfig()
        if truth.data.ndim != 2 or truth.data.size == 0 or not truth.resolution > 0:
            raise RobotError(
                f"truth grid must be a non-empty 2D grid with resolution > 0, got shape "
                f"{truth.data.shape} and resolution {truth.resolution!r}"
            )
        self.truth = truth
        self._blocked = blocked_cells(truth)
        robot = self.config.robot
        self._footprint = Footprint(robot.length, robot.width, truth.resolution)
        if not all(math.isfinite(v) for v in start.as_tuple()):
            raise RobotError(f"start pose must be finite, got {start}")
        start = Pose2D(start.x, start.y, wrap_angle(start.yaw))
        if self._footprint.collides(start, truth, self._blocked):
            raise RobotError(
                f"start pose {start} puts the {robot.length} × {robot.width} m footprint on a "
                "wall, unknown space or off the map; expected a pose in free space"
            )
        odom_rng, lidar_rng = (
            np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2)
        )
        self._odometry = WheelOdometry(self.config.odometry, robot.track_width, start, odom_rng)
        self._lidar = Lidar(self.config.lidar, lidar_rng)
        self._pose = start
        self._v = 0.0  # m/s, actual forward speed
        self._w = 0.0  # rad/s, actual turn rate
        self._time = 0.0  # s, simulated
        self._ticks = 0  # sweeps taken on schedule
        self._in_contact = False
        self.collisions = 0  # number of times the robot ran into something
        self.distance = 0.0  # m, true distance driven

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self._time

    @property
    def true_pose(self) -> Pose2D:
        """The robot's true pose in the world frame."""
        return self._pose

    @property
    def velocity(self) -> Twist:
        """The robot's actual velocity (after limits and collisions)."""
        return Twist(self._v, self._w)

    @property
    def in_contact(self) -> bool:
        """Whether the last motion was stopped by an obstacle."""
        return self._in_contact

    def odometry(self) -> Pose2D:
        """The wheel-odometry pose in the ``odom`` frame (equal to the world frame at start)."""
        return self._odometry.pose

    def scan(self) -> LaserScan:
        """A LiDAR sweep taken now, off the regular schedule."""
        return self._lidar.sweep(self._pose, self.truth, self._blocked, self._time)

    def step(self, twist: Twist, dt: float) -> tuple[LaserScan, ...]:
        """Drive with velocity command ``twist`` for ``dt`` simulated seconds.

        The command is clipped to the velocity limits and reached under the acceleration
        limits. Returns the LiDAR sweeps that came due during the step, oldest first (one per
        ``1 / rate_hz`` seconds; none for a short step).
        """
        if not (math.isfinite(dt) and dt > 0):
            raise RobotError(f"step dt must be a finite number of seconds > 0, got {dt!r}")
        if not (math.isfinite(twist.linear) and math.isfinite(twist.angular)):
            raise RobotError(f"velocity command must be finite, got {twist}")
        robot = self.config.robot
        v_cmd = min(max(twist.linear, -robot.max_linear), robot.max_linear)
        w_cmd = min(max(twist.angular, -robot.max_angular), robot.max_angular)
        substeps = max(1, math.ceil(dt / self.config.max_substep - 1e-9))
        h = dt / substeps
        period = 1.0 / self.config.lidar.rate_hz
        sweeps: list[LaserScan] = []
        start_time = self._time
        for i in range(1, substeps + 1):
            self._v = _approach(self._v, v_cmd, robot.max_linear_accel * h)
            self._w = _approach(self._w, w_cmd, robot.max_angular_accel * h)
            self._move(self._v * h, self._w * h)
            self._time = start_time + i * h
            while self._time >= (self._ticks + 1) * period - 1e-9:
                self._ticks += 1
                sweeps.append(self.scan())
        return tuple(sweeps)

    def _move(self, ds: float, dyaw: float) -> None:
        if ds == 0.0 and dyaw == 0.0:
            return
        target = self._advance(self._pose, ds, dyaw)
        if not self._footprint.collides(target, self.truth, self._blocked):
            self._in_contact = False
            self._commit(target, ds, dyaw)
            return
        # Blocked: find the largest free fraction of the motion, then stop.
        lo, hi = 0.0, 1.0
        for _ in range(_BISECTIONS):
            mid = (lo + hi) / 2.0
            if self._footprint.collides(
                self._advance(self._pose, ds * mid, dyaw * mid), self.truth, self._blocked
            ):
                hi = mid
            else:
                lo = mid
        if lo > 0.0:
            self._commit(self._advance(self._pose, ds * lo, dyaw * lo), ds * lo, dyaw * lo)
        if not self._in_contact:
            self.collisions += 1
        self._in_contact = True
        self._v = self._w = 0.0

    def _commit(self, pose: Pose2D, ds: float, dyaw: float) -> None:
        self._pose = pose
        self._odometry.advance(ds, dyaw)
        self.distance += abs(ds)

    @staticmethod
    def _advance(pose: Pose2D, ds: float, dyaw: float) -> Pose2D:
        mid = pose.yaw + dyaw / 2.0
        return Pose2D(
            pose.x + ds * math.cos(mid), pose.y + ds * math.sin(mid), wrap_angle(pose.yaw + dyaw)
        )
