"""Online 2D SLAM: correlative scan-to-map matching plus log-odds occupancy mapping."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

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
        self._inserted: tuple[Pose2D, float] | None = None  # pose and time of the last insert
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
        if self._due(pose, scan.stamp):
            self._insert(pose, points, open_angles)
            self._inserted = (pose, scan.stamp)
        self._pose, self._last_odom, self._stamp = pose, odom, scan.stamp
        return pose

    def match(self, scan: LaserScan, guess: Pose2D, window: Window | None = None) -> Match:
        """Match ``scan`` against the current map around ``guess`` (nothing is inserted).

        The scan alone decides (no pull towards ``guess``) within ``window`` (default: the
        configured search window). A scan with too few returns on mapped cells scores 0.
        """
        found = self._match(scan_points(scan)[0], guess, window, 0.0, 0.0)
        return found if found is not None else Match(guess, 0.0)

    def map(self) -> OccupancyGrid:
        """The map so far (-1 unknown, 0..100 occupancy percent), a fresh copy."""
        return self._store.snapshot(self._stamp)

    def _correct(self, points: FloatArray, predicted: Pose2D) -> Pose2D:
        self.last_match = None
        if not self.config.scan_matching or self._occupied < self.config.min_map_cells:
            return predicted
        cfg = self.config
        found = self._match(points, predicted, None, cfg.odometry_weight, cfg.odometry_yaw_weight)
        if found is None or found.score < self.config.min_score:
            return predicted
        self.last_match = found
        return found.pose

    def _match(
        self,
        points: FloatArray,
        guess: Pose2D,
        window: Window | None,
        prior: float,
        prior_yaw: float,
    ) -> Match | None:
        near = np.einsum("ij,ij->i", points, points) <= self.config.match_range**2
        points = points[near]
        points = points[self._known(points, guess)]
        if points.shape[0] < 10:
            return None
        stride = math.ceil(points.shape[0] / self.config.match_points)
        store = self._store
        return self.matcher.match(
            store.field,
            store.resolution,
            store.origin_xy,
            points[::stride],
            guess,
            window=window,
            prior_weight=prior,
            prior_weight_yaw=prior_yaw,
        )

    def _known(self, points: FloatArray, pose: Pose2D) -> npt.NDArray[np.bool_]:
        """Which points land, seen from ``pose``, on cells the map has observed.

        Returns beyond the map's frontier (a wall first seen at the edge of the LiDAR's reach)
        are left out of matching: against the field they would pull the pose back towards
        what is mapped, a bias that builds up along every hallway the robot explores.
        """
        store = self._store
        ox, oy = store.origin_xy
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        inv = 1.0 / store.resolution
        cols = np.floor((pose.x + c * points[:, 0] - s * points[:, 1] - ox) * inv).astype(np.intp)
        rows = np.floor((pose.y + s * points[:, 0] + c * points[:, 1] - oy) * inv).astype(np.intp)
        h, w = store.grid.shape
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        known = np.zeros(points.shape[0], dtype=np.bool_)
        known[inside] = store.grid[rows[inside], cols[inside]] != OccupancyGrid.UNKNOWN
        return known

    def _due(self, pose: Pose2D, stamp: float) -> bool:
        """The motion filter: whether this scan should be written into the map."""
        if self._inserted is None:
            return True
        last, when = self._inserted
        cfg = self.config
        return (
            pose.distance_to(last) >= cfg.insert_distance
            or abs(math.remainder(pose.yaw - last.yaw, math.tau)) >= cfg.insert_angle
            or stamp - when >= cfg.insert_interval
        )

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
