"""The ``World`` value type: a named ground-truth occupancy grid plus where it came from.

A world's grid is the truth the simulator ray-casts against: 0 = free, 100 = occupied (walls,
clutter), -1 = unknown (exterior, closed rooms, unexplored parts of a real map). Unknown is never
free: a robot may only stand on and drive through free cells.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from dialnav.types import OccupancyGrid

__all__ = ["BoolArray", "Junction", "World"]

BoolArray = npt.NDArray[np.bool_]


@dataclass(frozen=True, slots=True)
class Junction:
    """A hallway node a generator placed on purpose (ground truth for testing topology).

    ``kind`` is one of ``dead-end``, ``elbow``, ``T``, ``4-way``; ``x, y`` in metres (map frame).
    """

    x: float
    y: float
    kind: str


@dataclass(frozen=True, slots=True, eq=False)
class World:
    """A building floor: ``grid`` is the truth map, ``meta`` says how it was made or loaded.

    ``meta`` holds plain JSON-ready values (suite id, index, seed, generator parameters, source
    file). ``junctions`` is the generator's own list of hallway nodes; empty for loaded maps.
    """

    name: str
    grid: OccupancyGrid
    meta: dict[str, object] = field(default_factory=dict)
    junctions: tuple[Junction, ...] = ()

    @property
    def resolution(self) -> float:
        """Metres per cell."""
        return self.grid.resolution

    @property
    def size_m(self) -> tuple[float, float]:
        """``(width, height)`` of the grid in metres."""
        return self.grid.width * self.resolution, self.grid.height * self.resolution

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """``(x_min, y_min, x_max, y_max)`` of the grid in the map frame, metres."""
        w, h = self.size_m
        ox, oy = self.grid.origin.x, self.grid.origin.y
        return ox, oy, ox + w, oy + h

    def free_mask(self) -> BoolArray:
        """``(H, W)`` mask of free cells (value 0), row 0 at the bottom."""
        mask: BoolArray = self.grid.data == OccupancyGrid.FREE
        return mask

    def occupied_mask(self) -> BoolArray:
        """``(H, W)`` mask of occupied cells (value >= 65, the map_server occupied threshold)."""
        return self.grid.data >= 65

    def unknown_mask(self) -> BoolArray:
        """``(H, W)`` mask of unknown cells (value -1)."""
        return self.grid.data < 0

    @property
    def free_area_m2(self) -> float:
        """Area of free space in square metres."""
        return float(np.count_nonzero(self.free_mask())) * self.resolution**2

    def is_free(self, x: float, y: float) -> bool:
        """Whether the point ``(x, y)`` (metres, map frame) lies in a free cell; off-map is not."""
        if not (math.isfinite(x) and math.isfinite(y)):
            return False
        row, col = self.grid.world_to_cell(x, y)
        return self.grid.contains(row, col) and int(self.grid.data[row, col]) == 0

    def is_free_many(self, xy: npt.NDArray[np.float64]) -> BoolArray:
        """Vectorised :meth:`is_free` for points of shape ``(N, 2)``."""
        pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        col = np.floor((pts[:, 0] - self.grid.origin.x) / self.resolution)
        row = np.floor((pts[:, 1] - self.grid.origin.y) / self.resolution)
        ok = np.isfinite(col) & np.isfinite(row)
        ok &= (col >= 0) & (col < self.grid.width) & (row >= 0) & (row < self.grid.height)
        out = np.zeros(pts.shape[0], dtype=bool)
        r, c = row[ok].astype(np.intp), col[ok].astype(np.intp)
        out[ok] = self.grid.data[r, c] == 0
        return out
