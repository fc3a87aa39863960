"""Wheel odometry with per-robot calibration bias and distance-proportional slip noise."""

from __future__ import annotations

import math

import numpy as np

from dialnav.sim.config import OdometryConfig
from dialnav.types import Pose2D

__all__ = ["WheelOdometry"]


class WheelOdometry:
    """Integrates noisy wheel travel into a pose in the ``odom`` frame.

    The ``odom`` frame coincides with the world frame at the start (the robot is told where it
    starts); the estimate then drifts away as a real robot's does.
    """

    def __init__(
        self, config: OdometryConfig, track_width: float, start: Pose2D, rng: np.random.Generator
    ) -> None:
        self._config = config
        self._track = track_width
        self._rng = rng
        # Per-robot calibration errors, fixed for the robot's life.
        self._bias_left = 1.0 + float(rng.normal(0.0, config.wheel_bias_std))
        self._bias_right = 1.0 + float(rng.normal(0.0, config.wheel_bias_std))
        self._track_estimate = track_width * (1.0 + float(rng.normal(0.0, config.track_bias_std)))
        self._x, self._y, self._yaw = start.x, start.y, start.yaw
        self.distance = 0.0  # m the odometry believes it has rolled (for statistics)

    def advance(self, ds: float, dyaw: float) -> None:
        """Account for a true body motion of ``ds`` metres forward and ``dyaw`` radians."""
        half = dyaw * self._track / 2.0
        left, right = ds - half, ds + half  # true wheel travel, m
        noise = self._config.wheel_noise
        if noise > 0.0:
            sl, sr = (float(v) for v in self._rng.normal(0.0, 1.0, 2))
            left = left * self._bias_left + noise * math.sqrt(abs(left)) * sl
            right = right * self._bias_right + noise * math.sqrt(abs(right)) * sr
        else:
            left, right = left * self._bias_left, right * self._bias_right
        ds_m = (left + right) / 2.0
        dyaw_m = (right - left) / self._track_estimate
        mid = self._yaw + dyaw_m / 2.0
        self._x += ds_m * math.cos(mid)
        self._y += ds_m * math.sin(mid)
        self._yaw += dyaw_m
        self.distance += abs(ds_m)

    @property
    def pose(self) -> Pose2D:
        """The odometry pose in the ``odom`` frame (yaw wrapped to [-pi, pi))."""
        return Pose2D(self._x, self._y, (self._yaw + math.pi) % (2.0 * math.pi) - math.pi)
