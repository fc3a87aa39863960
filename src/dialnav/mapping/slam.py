"""Online 2D SLAM: correlative scan-to-map matching plus log-odds occupancy mapping."""

from __future__ import annotations

import math

import numpy as np

from dialnav.errors import RobotError
from dialnav.mapping.config import SlamConfig
from dialnav.mapping.grid import GrowingGrid
from dialnav.mapping.integrate import field_radius, integrate_scan
from dialnav.mapping.matcher import Match, ScanMatcher, Window
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D

__all__ = ["Slam", "scan_points"]


def scan_points(scan: LaserScan) -> tuple[FloatArray, FloatArray]:
    """The scan's returns as points in the sensor frame, shape ``(N, 2)``, and the angles of
    the beams that returned nothing (``inf``), shape ``(M,)``. Dropouts (``nan``) are ignored.
    """
    ranges = np.asarray(scan.ranges, dtype=np.float64)
    angles = scan.angles()
    valid = np.isfinite(ranges) & (ranges >= scan.range_min) & (ranges <= scan.range_max)
    r, a = ranges[valid], angles[valid]
    points = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
    return points, angles[np.isposinf(ranges)]


class Slam:
    """Builds an occupancy grid online and tracks the robot in it.

    Feed every LiDAR sweep with the odometry pose at the same time to :meth:`update`. The map
    frame is the odometry frame of the first update; afterwards each sweep's pose is predicted
    from the odometry increment and corrected by matching the sweep against the map so far, so
    odometry drift does not accumulate while the robot sees mapped walls. The sensor is taken to
    sit at the robot's origin (the simulator's LiDAR does).
    """

    def __init__(self, config: SlamConfig | None = None) -> None:
        self.config = cfg = config if config is not None else SlamConfig()
        self._store = GrowingGrid(cfg.resolution, cfg.grow_chunk)
        sigma_cells = cfg.field_sigma / cfg.resolution
        self._radius = field_radius(sigma_cells)
        self._params = np.array(
            [
                cfg.miss_logodds,
                cfg.hit_logodds,
                cfg.min_logodds,
                cfg.max_logodds,
                cfg.occupied_logodds,
                sigma_cells,
                self._radius,
            ]
        )
        self.matcher = ScanMatcher(
            Window(
                cfg.search_linear,
                cfg.search_angular,
                cfg.coarse_linear_step,
                cfg.coarse_angular_step,
                cfg.fine_angular_step,
            ),
            cfg.refine_iterations,
        )
        self._pose: Pose2D | None = None
        self._last_odom: Pose2D | None = None
        self._scans = 0
        self._occupied = 0  # cells hit at least once (a cheap "is there a map yet" count)
        self._stamp = 0.0
        self.last_match: Match | None = None  # the latest accepted match (None: odometry used)

    @property
    def pose(self) -> Pose2D:
        """The latest corrected pose in the map frame (the origin before the first update)."""
        return self._pose if self._pose is not None else Pose2D(0.0, 0.0, 0.0)

    @property
    def map_to_odom(self) -> Pose2D:
        """The ``map → odom`` transform: what SLAM has corrected of the odometry so far."""
        if self._pose is None or self._last_odom is None:
            return Pose2D(0.0, 0.0, 0.0)
        return self._pose.compose(self._last_odom.inverse())

    def update(self, scan: LaserScan, odom: Pose2D) -> Pose2D:
        """Take one sweep and the odometry pose at its time; returns the corrected pose."""
        if not all(math.isfinite(v) for v in odom.as_tuple()):
            raise RobotError(f"odometry pose must be finite, got {odom}")
        points, open_angles = scan_points(scan)
        if self._pose is None or self._last_odom is None:
            pose = odom
        else:
            predicted = self._pose.compose(self._last_odom.inverse().compose(odom))
            pose = self._correct(points, predicted)
        self._insert(pose, points, open_angles)
        self._pose, self._last_odom, self._stamp = pose, odom, scan.stamp
        return pose

    def match(self, scan: LaserScan, guess: Pose2D, window: Window | None = None) -> Match:
        """Match ``scan`` against the current map around ``guess`` (nothing is inserted)."""
        points, _ = scan_points(scan)
        store = self._store
        return self.matcher.match(
            store.field, store.resolution, store.origin_xy, points, guess, window=window
        )

    def map(self) -> OccupancyGrid:
        """The map so far (-1 unknown, 0..100 occupancy percent), a fresh copy."""
        return self._store.snapshot(self._stamp)

    def _correct(self, points: FloatArray, predicted: Pose2D) -> Pose2D:
        self.last_match = None
        if not self.config.scan_matching or self._occupied < self.config.min_map_cells:
            return predicted
        if points.shape[0] < 10:
            return predicted
        store = self._store
        found = self.matcher.match(
            store.field, store.resolution, store.origin_xy, points, predicted
        )
        if found.score < self.config.min_score:
            return predicted
        self.last_match = found
        return found.pose

    def _insert(self, pose: Pose2D, points: FloatArray, open_angles: FloatArray) -> None:
        cfg = self.config
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        free = min(cfg.free_range, 1e6)
        ends = np.concatenate(
            [points, free * np.stack([np.cos(open_angles), np.sin(open_angles)], axis=1)]
        )
        wx = pose.x + c * ends[:, 0] - s * ends[:, 1]
        wy = pose.y + s * ends[:, 0] + c * ends[:, 1]
        hit = np.zeros(wx.shape[0], dtype=np.bool_)
        hit[: points.shape[0]] = True
        store = self._store
        margin = (self._radius + 2) * cfg.resolution
        store.ensure(
            min(float(wx.min(initial=pose.x)), pose.x) - margin,
            min(float(wy.min(initial=pose.y)), pose.y) - margin,
            max(float(wx.max(initial=pose.x)), pose.x) + margin,
            max(float(wy.max(initial=pose.y)), pose.y) + margin,
        )
        ox, oy = store.origin_xy
        inv = 1.0 / cfg.resolution
        integrate_scan(
            store.logodds,
            store.grid,
            store.field,
            store.stamp,
            self._scans,
            (pose.x - ox) * inv,
            (pose.y - oy) * inv,
            (wx - ox) * inv,
            (wy - oy) * inv,
            hit,
            store.hit_sum,
            store.hit_count,
            self._params,
        )
        self._scans += 1
        self._occupied += points.shape[0]
