"""Value types every layer speaks: poses, scans and occupancy grids (ROS field names and semantics).

All are frozen dataclasses. Arrays inside them are treated as read-only by convention; producers
hand over fresh arrays and consumers never write into them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

__all__ = [
    "FloatArray",
    "Int8Array",
    "LaserScan",
    "OccupancyGrid",
    "Pose2D",
    "Twist",
    "wrap_angle",
]

FloatArray = npt.NDArray[np.float64]
Int8Array = npt.NDArray[np.int8]


def wrap_angle(theta: float) -> float:
    """Wrap an angle in radians to [-pi, pi)."""
    return (theta + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True, slots=True)
class Pose2D:
    """A planar pose: position in metres, heading ``yaw`` in radians (counter-clockwise from +x)."""

    x: float
    y: float
    yaw: float = 0.0

    def compose(self, other: Pose2D) -> Pose2D:
        """``self ⊕ other``: ``other`` given in this pose's frame, returned in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            wrap_angle(self.yaw + other.yaw),
        )

    def inverse(self) -> Pose2D:
        """The pose ``p`` with ``self.compose(p)`` the identity."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Pose2D(-c * self.x - s * self.y, s * self.x - c * self.y, wrap_angle(-self.yaw))

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        """A point in the parent frame expressed in this pose's frame."""
        dx, dy = x - self.x, y - self.y
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return c * dx + s * dy, -s * dx + c * dy

    def to_parent(self, x: float, y: float) -> tuple[float, float]:
        """A point in this pose's frame expressed in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * x - s * y, self.y + s * x + c * y

    def distance_to(self, other: Pose2D) -> float:
        """Euclidean distance between the positions, in metres."""
        return math.hypot(other.x - self.x, other.y - self.y)

    def as_tuple(self) -> tuple[float, float, float]:
        """``(x, y, yaw)``."""
        return (self.x, self.y, self.yaw)


@dataclass(frozen=True, slots=True)
class Twist:
    """A velocity command in the robot frame: ``linear`` m/s along +x, ``angular`` rad/s (CCW)."""

    linear: float = 0.0
    angular: float = 0.0


@dataclass(frozen=True, slots=True, eq=False)
class LaserScan:
    """One 2D LiDAR sweep, with the field names of ``sensor_msgs/LaserScan``.

    ``ranges[i]`` is the range in metres along ``angle_min + i * angle_increment`` in the sensor
    frame; like real drivers, a missing return is ``inf`` (nothing within ``range_max``) or ``nan``
    (dropout).
    """

    stamp: float
    angle_min: float
    angle_max: float
    angle_increment: float
    range_min: float
    range_max: float
    ranges: FloatArray = field(repr=False)

    def angles(self) -> FloatArray:
        """The beam angles, shape ``(N,)``."""
        return self.angle_min + self.angle_increment * np.arange(
            self.ranges.shape[0], dtype=np.float64
        )


@dataclass(frozen=True, slots=True, eq=False)
class OccupancyGrid:
    """A 2D occupancy grid with ``nav_msgs/OccupancyGrid`` semantics.

    ``data[row, col]`` is -1 for unknown and 0..100 for the occupancy probability in percent.
    Row 0 is the bottom of the map (smallest y), as in ROS: cell ``(row, col)`` covers
    ``x in origin.x + [col, col + 1) * resolution`` and
    ``y in origin.y + [row, row + 1) * resolution``
    (``origin.yaw`` is 0 for every map dialnav makes).
    """

    data: Int8Array = field(repr=False)
    resolution: float
    origin: Pose2D = Pose2D(0.0, 0.0, 0.0)
    stamp: float = 0.0

    UNKNOWN = -1
    FREE = 0
    OCCUPIED = 100

    @property
    def height(self) -> int:
        """Number of rows."""
        return int(self.data.shape[0])

    @property
    def width(self) -> int:
        """Number of columns."""
        return int(self.data.shape[1])

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` of the cell holding ``(x, y)`` (may lie outside the grid)."""
        col = math.floor((x - self.origin.x) / self.resolution)
        row = math.floor((y - self.origin.y) / self.resolution)
        return row, col

    def cell_to_world(self, row: int, col: int) -> tuple[float, float]:
        """The centre of cell ``(row, col)`` in the map frame."""
        return (
            self.origin.x + (col + 0.5) * self.resolution,
            self.origin.y + (row + 0.5) * self.resolution,
        )

    def contains(self, row: int, col: int) -> bool:
        """Whether ``(row, col)`` is inside the grid."""
        return 0 <= row < self.height and 0 <= col < self.width
