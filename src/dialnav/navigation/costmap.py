"""An inflated planning costmap of a SLAM occupancy grid (move_base's global costmap).

The grid is cropped to what matters (known space plus the points the caller names), max-pooled to
the planning resolution (an obstacle anywhere in a block blocks it: conservative), and every cell
gets a cost: impassable (``inf``) on obstacles and within the robot's inscribed radius plus a margin
of them, a decaying inflation cost beyond that (so paths keep to hallway centres), and a base cost
that is higher for unknown space than for free space (paths may cross unknown space, at a premium).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.navigation.config import CostmapConfig, Footprint
from dialnav.types import FloatArray, OccupancyGrid

__all__ = ["BoolArray", "Costmap", "IntArray", "build_costmap"]

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.intp]


@dataclass(frozen=True, slots=True, eq=False)
class Costmap:
    """Planning costs on a regular grid; row 0 is the smallest y, as in :class:`OccupancyGrid`.

    ``cost[r, c]`` is the cost per metre of crossing the cell (``inf``: impassable),
    ``distance[r, c]`` the distance in metres from the cell centre to the nearest obstacle cell
    (``inf`` when there is none), ``obstacle`` the cells that are obstacles themselves.
    """

    cost: FloatArray = field(repr=False)
    distance: FloatArray = field(repr=False)
    obstacle: BoolArray = field(repr=False)
    resolution: float
    origin_x: float
    origin_y: float
    lethal_radius: float
    # Cost given to impassable inflation cells around the start, so a robot that stands too close
    # to a wall can still plan its way out (never to obstacle cells themselves).
    escape_cost: float

    @property
    def shape(self) -> tuple[int, int]:
        """``(rows, cols)``."""
        return (int(self.cost.shape[0]), int(self.cost.shape[1]))

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` holding ``(x, y)`` (may lie outside)."""
        return (
            math.floor((y - self.origin_y) / self.resolution),
            math.floor((x - self.origin_x) / self.resolution),
        )

    def cells_to_world(self, cells: IntArray) -> FloatArray:
        """Cell centres ``(N, 2)`` of ``(N, 2)`` ``(row, col)`` indices, as ``(x, y)`` rows."""
        rc = np.asarray(cells, dtype=np.float64)
        return np.stack(
            (
                self.origin_x + (rc[:, 1] + 0.5) * self.resolution,
                self.origin_y + (rc[:, 0] + 0.5) * self.resolution,
            ),
            axis=1,
        )

    def contains(self, row: int, col: int) -> bool:
        """Whether ``(row, col)`` is inside."""
        rows, cols = self.shape
        return 0 <= row < rows and 0 <= col < cols


def _crop_window(
    grid: OccupancyGrid, factor: int, margin_cells: int, points: Iterable[tuple[float, float]]
) -> tuple[int, int, int, int]:
    """Rows ``[r0, r1)`` and cols ``[c0, c1)`` of ``grid`` to keep, aligned to ``factor``."""
    known_rows = np.flatnonzero((grid.data >= 0).any(axis=1))
    known_cols = np.flatnonzero((grid.data >= 0).any(axis=0))
    rows: list[int] = []
    cols: list[int] = []
    if known_rows.size:
        rows += [int(known_rows[0]), int(known_rows[-1])]
        cols += [int(known_cols[0]), int(known_cols[-1])]
    for x, y in points:
        r, c = grid.world_to_cell(x, y)
        rows.append(r)
        cols.append(c)
    if not rows:
        return 0, grid.height, 0, grid.width
    r0 = max(0, min(rows) - margin_cells) // factor * factor
    c0 = max(0, min(cols) - margin_cells) // factor * factor
    r1 = min(grid.height, max(rows) + margin_cells + 1)
    c1 = min(grid.width, max(cols) + margin_cells + 1)
    return r0, r1, c0, c1


def _pool(mask: BoolArray, factor: int, how: str) -> BoolArray:
    """Block-wise ``any`` or ``all`` of a mask whose sides are multiples of ``factor``."""
    h, w = mask.shape[0] // factor, mask.shape[1] // factor
    blocks = mask.reshape(h, factor, w, factor)
    pooled = blocks.any(axis=(1, 3)) if how == "any" else blocks.all(axis=(1, 3))
    return np.asarray(pooled, dtype=np.bool_)


def build_costmap(
    grid: OccupancyGrid,
    footprint: Footprint,
    config: CostmapConfig,
    *,
    include: Iterable[tuple[float, float]] = (),
) -> Costmap:
    """The inflated costmap of ``grid``, covering its known part and every point in ``include``."""
    ndimage = require("scipy.ndimage", "sim")
    factor = max(1, round(config.resolution / grid.resolution))
    margin = math.ceil(config.crop_margin / grid.resolution)
    r0, r1, c0, c1 = _crop_window(grid, factor, margin, include)
    sub = grid.data[r0:r1, c0:c1]
    # Pad to whole blocks with unknown cells.
    ph, pw = -sub.shape[0] % factor, -sub.shape[1] % factor
    if ph or pw:
        sub = np.pad(sub, ((0, ph), (0, pw)), constant_values=OccupancyGrid.UNKNOWN)
    res = grid.resolution * factor
    obstacle = _pool(sub >= config.occupied_threshold, factor, "any")
    unknown = _pool(sub < 0, factor, "all")
    if obstacle.any():
        distance = np.asarray(ndimage.distance_transform_edt(~obstacle), dtype=np.float64) * res
    else:
        distance = np.full(obstacle.shape, np.inf)
    lethal = footprint.inscribed_radius + config.lethal_margin
    cost = np.where(unknown, config.unknown_cost, config.free_cost)
    inflated = distance < config.inflation_radius
    cost[inflated] += config.inflation_weight * np.exp(
        -config.inflation_decay * np.maximum(distance[inflated] - lethal, 0.0)
    )
    cost[distance < lethal] = np.inf
    return Costmap(
        cost=cost,
        distance=distance,
        obstacle=obstacle,
        resolution=res,
        origin_x=grid.origin.x + c0 * grid.resolution,
        origin_y=grid.origin.y + r0 * grid.resolution,
        lethal_radius=lethal,
        escape_cost=config.unknown_cost + 2.0 * config.inflation_weight,
    )
