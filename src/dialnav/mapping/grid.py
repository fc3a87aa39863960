"""The SLAM map's storage: log-odds, the ROS int8 grid and the likelihood field, grown in chunks."""

from __future__ import annotations

import math
from typing import Any, TypeVar, cast

import numpy as np
import numpy.typing as npt

from dialnav.mapping.integrate import F32Array
from dialnav.types import OccupancyGrid, Pose2D

__all__ = ["GrowingGrid"]

ArrayT = TypeVar("ArrayT", bound=np.ndarray[Any, Any])


class GrowingGrid:
    """Arrays over a rectangle of the map frame that only ever grows, by whole chunks.

    Cell ``(row, col)`` covers ``origin + [col, col+1) × [row, row+1)`` cells. The rectangle's
    corners sit on multiples of the chunk size, so growth is bounded by the explored area.
    """

    def __init__(self, resolution: float, chunk: float) -> None:
        self.resolution = resolution
        self._chunk_cells = max(1, round(chunk / resolution))
        # Chunk-index bounds, inclusive low, exclusive high; empty until the first scan.
        self._c0 = self._r0 = 0
        self._c1 = self._r1 = 0
        self.logodds: F32Array = np.zeros((0, 0), np.float32)
        self.grid: npt.NDArray[np.int8] = np.zeros((0, 0), np.int8)
        self.field: F32Array = np.zeros((0, 0), np.float32)
        self.stamp: npt.NDArray[np.int32] = np.zeros((0, 0), np.int32)
        self.hit_sum: F32Array = np.zeros((0, 0, 2), np.float32)  # hit offsets within cells
        self.hit_count: npt.NDArray[np.int32] = np.zeros((0, 0), np.int32)

    @property
    def origin_xy(self) -> tuple[float, float]:
        """Map-frame position of the corner of cell (0, 0), metres."""
        size = self._chunk_cells * self.resolution
        return self._c0 * size, self._r0 * size

    def ensure(self, x_min: float, y_min: float, x_max: float, y_max: float) -> None:
        """Grow (never shrink) so that the box ``[x_min, x_max] × [y_min, y_max]`` m is inside."""
        size = self._chunk_cells * self.resolution
        c0, r0 = math.floor(x_min / size), math.floor(y_min / size)
        c1, r1 = math.floor(x_max / size) + 1, math.floor(y_max / size) + 1
        if self.logodds.size:
            if c0 >= self._c0 and r0 >= self._r0 and c1 <= self._c1 and r1 <= self._r1:
                return
            c0, r0 = min(c0, self._c0), min(r0, self._r0)
            c1, r1 = max(c1, self._c1), max(r1, self._r1)
        n = self._chunk_cells
        shape = ((r1 - r0) * n, (c1 - c0) * n)
        at = ((self._r0 - r0) * n, (self._c0 - c0) * n)
        self.logodds = self._grown(self.logodds, shape, at, 0.0)
        self.grid = self._grown(self.grid, shape, at, OccupancyGrid.UNKNOWN)
        self.field = self._grown(self.field, shape, at, 0.0)
        self.stamp = self._grown(self.stamp, shape, at, -1)
        self.hit_sum = self._grown(self.hit_sum, (*shape, 2), at, 0.0)
        self.hit_count = self._grown(self.hit_count, shape, at, 0)
        self._c0, self._r0, self._c1, self._r1 = c0, r0, c1, r1

    @staticmethod
    def _grown(old: ArrayT, shape: tuple[int, ...], at: tuple[int, int], fill: float) -> ArrayT:
        new = cast(ArrayT, np.full(shape, fill, dtype=old.dtype))
        if old.size:
            new[at[0] : at[0] + old.shape[0], at[1] : at[1] + old.shape[1]] = old
        return new

    def snapshot(self, stamp: float) -> OccupancyGrid:
        """A copy of the map as a ROS-semantics :class:`~dialnav.types.OccupancyGrid`."""
        ox, oy = self.origin_xy
        return OccupancyGrid(self.grid.copy(), self.resolution, Pose2D(ox, oy, 0.0), stamp)
