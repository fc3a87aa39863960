"""A simulated 360° 2D LiDAR: exact ranges from the truth grid, then a driver's imperfections."""

from __future__ import annotations

import math

import numpy as np

from dialnav.sim.config import LidarConfig
from dialnav.sim.raycast import BoolArray, cast_rays
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D

__all__ = ["Lidar"]


class Lidar:
    """Produces :class:`~dialnav.types.LaserScan` sweeps as a real driver emits them.

    Ranges get Gaussian noise; a beam drops out (``nan``) with probability ``dropout`` and reads
    ``nan`` closer than ``range_min``; nothing within ``range_max`` reads ``inf``.
    """

    def __init__(self, config: LidarConfig, rng: np.random.Generator) -> None:
        self.config = config
        self._rng = rng
        self._angle_min = -math.pi
        self._beam_angles: FloatArray = self._angle_min + config.angle_increment * np.arange(
            config.beams, dtype=np.float64
        )

    def sweep(
        self, pose: Pose2D, grid: OccupancyGrid, blocked: BoolArray, stamp: float
    ) -> LaserScan:
        """One sweep from ``pose`` (the sensor sits at the robot origin, facing +x)."""
        cfg = self.config
        ranges = cast_rays(
            blocked,
            grid.resolution,
            (grid.origin.x, grid.origin.y),
            (pose.x, pose.y),
            self._beam_angles + pose.yaw,
            range_max=cfg.range_max,
        )
        finite = np.isfinite(ranges)
        if cfg.range_noise > 0.0:
            ranges[finite] += self._rng.normal(0.0, cfg.range_noise, int(finite.sum()))
        ranges[finite & (ranges > cfg.range_max)] = np.inf
        ranges[finite & (ranges < cfg.range_min)] = np.nan
        if cfg.dropout > 0.0:
            ranges[self._rng.random(cfg.beams) < cfg.dropout] = np.nan
        return LaserScan(
            stamp=stamp,
            angle_min=self._angle_min,
            angle_max=float(self._beam_angles[-1]),
            angle_increment=cfg.angle_increment,
            range_min=cfg.range_min,
            range_max=cfg.range_max,
            ranges=ranges,
        )
