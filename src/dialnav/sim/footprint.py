"""The robot's rectangular footprint and its collision test against a truth grid."""

from __future__ import annotations

import math

import numpy as np

from dialnav.sim.jit import lazy_njit
from dialnav.sim.raycast import BoolArray
from dialnav.types import FloatArray, OccupancyGrid, Pose2D

__all__ = ["Footprint", "blocked_cells"]


def blocked_cells(grid: OccupancyGrid) -> BoolArray:
    """True for every cell a robot or a ray cannot enter: occupied (> 0) or unknown (-1)."""
    return np.ascontiguousarray(grid.data != OccupancyGrid.FREE)


class Footprint:
    """A ``length × width`` rectangle centred on the robot's origin, sampled densely.

    The samples form a lattice of spacing ``resolution / 2`` over the whole rectangle, edges
    included, so every grid cell that overlaps the body by more than a sliver holds a sample.
    """

    def __init__(self, length: float, width: float, resolution: float) -> None:
        spacing = resolution / 2.0
        nx = max(2, math.ceil(length / spacing) + 1)
        ny = max(2, math.ceil(width / spacing) + 1)
        xs = np.linspace(-length / 2.0, length / 2.0, nx)
        ys = np.linspace(-width / 2.0, width / 2.0, ny)
        gx, gy = np.meshgrid(xs, ys)
        self.points: FloatArray = np.stack([gx.ravel(), gy.ravel()], axis=1)  # (N, 2) robot frame

    def collides(self, pose: Pose2D, grid: OccupancyGrid, blocked: BoolArray) -> bool:
        """Whether the footprint at ``pose`` touches a blocked cell or leaves the grid."""
        return bool(
            _any_blocked(
                self.points,
                pose.x - grid.origin.x,
                pose.y - grid.origin.y,
                math.cos(pose.yaw),
                math.sin(pose.yaw),
                1.0 / grid.resolution,
                blocked,
            )
        )


@lazy_njit
def _any_blocked(  # noqa: PLR0917 - a numba kernel takes its arguments positionally
    points: FloatArray, x: float, y: float, c: float, s: float, inv_res: float, blocked: BoolArray
) -> bool:
    rows, cols = blocked.shape
    for k in range(points.shape[0]):
        px = points[k, 0]
        py = points[k, 1]
        col = math.floor((x + c * px - s * py) * inv_res)
        row = math.floor((y + s * px + c * py) * inv_res)
        if row < 0 or col < 0 or row >= rows or col >= cols or blocked[row, col]:
            return True
    return False
