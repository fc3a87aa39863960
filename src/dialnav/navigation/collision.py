"""Local obstacle checks: the robot's rectangular footprint swept along its next motion.

Obstacles are 2D points in the robot frame (+x forward, +y left, metres): the latest LiDAR returns
and the occupied cells of the map near the robot. A motion is a circular arc of curvature ``k``
(straight for ``k = 0``) or a rotation in place; the checks return how far the motion can go before
the footprint, padded by a margin, would touch a point.
"""

from __future__ import annotations

import math

import numpy as np

from dialnav.navigation.config import Footprint
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D

__all__ = ["FootprintChecker", "grid_points", "scan_points"]


def scan_points(scan: LaserScan, max_range: float) -> FloatArray:
    """Finite returns of ``scan`` within ``max_range`` as ``(N, 2)`` points in the sensor frame.

    ``inf`` (no return) and ``nan`` (dropout) beams carry no obstacle and are dropped, as are
    returns below ``range_min``.
    """
    ranges = scan.ranges
    keep = np.isfinite(ranges) & (ranges >= scan.range_min) & (ranges <= max_range)
    angles = scan.angles()[keep]
    r = ranges[keep]
    return np.stack((r * np.cos(angles), r * np.sin(angles)), axis=1)


def grid_points(grid: OccupancyGrid, pose: Pose2D, radius: float, threshold: int) -> FloatArray:
    """Centres of the cells of ``grid`` with occupancy ``>= threshold`` within ``radius`` of
    ``pose``, as ``(N, 2)`` points in the robot frame."""
    row, col = grid.world_to_cell(pose.x, pose.y)
    reach = math.ceil(radius / grid.resolution)
    r0, c0 = max(0, row - reach), max(0, col - reach)
    r1, c1 = min(grid.height, row + reach + 1), min(grid.width, col + reach + 1)
    if r0 >= r1 or c0 >= c1:
        return np.zeros((0, 2))
    rows, cols = np.nonzero(grid.data[r0:r1, c0:c1] >= threshold)
    x = grid.origin.x + (cols + c0 + 0.5) * grid.resolution - pose.x
    y = grid.origin.y + (rows + r0 + 0.5) * grid.resolution - pose.y
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    local: FloatArray = np.stack((c * x + s * y, -s * x + c * y), axis=1)
    near: FloatArray = local[np.hypot(local[:, 0], local[:, 1]) <= radius]
    return near


def arc_poses(curvature: float, lengths: FloatArray) -> FloatArray:
    """Poses ``(K, 3)`` reached driving arc lengths ``lengths`` (negative: reversing) from the
    origin along a circle of ``curvature`` (1/m)."""
    if abs(curvature) < 1e-6:
        return np.stack((lengths, 0.5 * curvature * lengths**2, curvature * lengths), axis=1)
    theta = curvature * lengths
    return np.stack((np.sin(theta) / curvature, (1.0 - np.cos(theta)) / curvature, theta), axis=1)


class FootprintChecker:
    """Sweeps a rectangular footprint through robot-frame obstacle points."""

    def __init__(self, footprint: Footprint) -> None:
        self.half_length = 0.5 * footprint.length
        self.half_width = 0.5 * footprint.width
        self.radius = footprint.circumscribed_radius

    def clearance(self, points: FloatArray) -> float:
        """Distance in metres from the footprint (at the origin) to the nearest point (0 inside)."""
        if points.shape[0] == 0:
            return math.inf
        dx = np.maximum(np.abs(points[:, 0]) - self.half_length, 0.0)
        dy = np.maximum(np.abs(points[:, 1]) - self.half_width, 0.0)
        return float(np.hypot(dx, dy).min())

    def hits(self, points: FloatArray, poses: FloatArray, padding: float) -> FloatArray:
        """For each pose ``(K, 3)``, whether the padded footprint there holds a point: ``(K,)``."""
        if points.shape[0] == 0:
            return np.zeros(poses.shape[0], dtype=bool)
        dx = points[None, :, 0] - poses[:, None, 0]  # (K, N)
        dy = points[None, :, 1] - poses[:, None, 1]
        c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        inside = (np.abs(lx) <= self.half_length + padding) & (
            np.abs(ly) <= self.half_width + padding
        )
        return np.asarray(inside.any(axis=1))

    def _padding_for(self, points: FloatArray, padding: float) -> float:
        """``padding``, or none when the padded footprint already touches a point here (so a robot
        that drifted close to a wall can still move, checked against its true outline)."""
        origin = np.zeros((1, 3))
        return 0.0 if bool(self.hits(points, origin, padding)[0]) else padding

    def _near(self, points: FloatArray, reach: float) -> FloatArray:
        return points[np.hypot(points[:, 0], points[:, 1]) <= reach + self.radius + 0.5]

    def free_arc(
        self, points: FloatArray, curvature: float, distance: float, padding: float, step: float
    ) -> float:
        """How far (m, up to ``|distance|``) the robot can drive along the arc before a hit;
        negative ``distance`` means reversing. 0 when even the current pose is in collision."""
        points = self._near(points, abs(distance))
        padding = self._padding_for(points, padding)
        n = max(1, math.ceil(abs(distance) / step))
        lengths = np.linspace(0.0, distance, n + 1)
        hit = self.hits(points, arc_poses(curvature, lengths), padding)
        if not hit.any():
            return abs(distance)
        first = int(np.argmax(hit))
        return abs(float(lengths[max(first - 1, 0)])) if first > 0 else 0.0

    def free_rotation(self, points: FloatArray, angle: float, padding: float, step: float) -> float:
        """How far (rad, up to ``|angle|``) the robot can rotate in place in the direction of
        ``angle`` before a hit."""
        points = self._near(points, 0.0)
        padding = self._padding_for(points, padding)
        n = max(1, math.ceil(abs(angle) / step))
        angles = np.linspace(0.0, angle, n + 1)
        poses = np.stack((np.zeros_like(angles), np.zeros_like(angles), angles), axis=1)
        hit = self.hits(points, poses, padding)
        if not hit.any():
            return abs(angle)
        first = int(np.argmax(hit))
        return abs(float(angles[max(first - 1, 0)])) if first > 0 else 0.0
