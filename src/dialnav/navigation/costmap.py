"""An inflated planning costmap of a SLAM occupancy grid (move_base's global costmap).

The grid is cropped to what matters (known space plus the points the caller names) and pooled to
the planning resolution (a block with an obstacle cell is an obstacle block), clearance is measured
from each block's centre to the near edge of the nearest obstacle block, and every cell gets a
cost: impassable (``inf``) on obstacles and near them (closer than the least clearance a path may
have), a steep premium in the rest of the lethal zone (within the robot's inscribed radius plus a
margin: a tight passage, taken only when there is no cheaper way), a decaying inflation cost beyond
that (so paths keep to hallway centres), and a base cost that is higher for unknown space than for
free space (paths may cross unknown space, at a premium).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.navigation.config import CostmapConfig, Footprint
from dialnav.types import FloatArray, Int8Array, OccupancyGrid

__all__ = ["BoolArray", "Costmap", "IntArray", "build_costmap", "penalize"]

BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.intp]


@dataclass(frozen=True, slots=True, eq=False)
class Costmap:
    """Planning costs on a regular grid; row 0 is the smallest y, as in :class:`OccupancyGrid`.

    ``cost[r, c]`` is the cost per metre of crossing the cell (``inf``: impassable),
    ``distance[r, c]`` the clearance in metres from the cell's centre to the nearest obstacle
    block's edge (``inf`` when there is no obstacle; 0 on one),
    ``obstacle`` the cells that hold an obstacle.
    """

    cost: FloatArray = field(repr=False)
    distance: FloatArray = field(repr=False)
    obstacle: BoolArray = field(repr=False)
    resolution: float
    origin_x: float
    origin_y: float
    lethal_radius: float  # clearance (m) below which a cell is tight (costly) or impassable
    passable_radius: float  # clearance (m) below which a cell is impassable
    inscribed_radius: float  # the robot's: a centre nearer an obstacle than this is a collision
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


def _window(
    grid: OccupancyGrid, factor: int, margin: int, points: Iterable[tuple[float, float]]
) -> tuple[int, int, int, int]:
    """Rows ``[r0, r1)`` and cols ``[c0, c1)`` of the planning window in ``grid``'s cells.

    The window holds the known part of the grid and every point, ``margin`` cells around them; it
    leaves the grid only to hold points beyond its edges (a goal in space not mapped yet). Its
    corner and size are multiples of ``factor``.
    """
    known_rows = np.flatnonzero((grid.data >= 0).any(axis=1))
    known_cols = np.flatnonzero((grid.data >= 0).any(axis=0))
    cells = [grid.world_to_cell(x, y) for x, y in points]
    rows = [r for r, _ in cells] + [int(r) for r in known_rows[[0, -1]]] * bool(known_rows.size)
    cols = [c for _, c in cells] + [int(c) for c in known_cols[[0, -1]]] * bool(known_cols.size)
    if not rows:
        rows, cols = [0, grid.height - 1], [0, grid.width - 1]
    # Beyond the grid only as far as a point needs.
    lo_r = min([0, *(r - margin for r, _ in cells)])
    lo_c = min([0, *(c - margin for _, c in cells)])
    hi_r = max([grid.height, *(r + margin + 1 for r, _ in cells)])
    hi_c = max([grid.width, *(c + margin + 1 for _, c in cells)])
    r0 = max(min(rows) - margin, lo_r) // factor * factor
    c0 = max(min(cols) - margin, lo_c) // factor * factor
    r1 = min(max(rows) + margin + 1, hi_r)
    c1 = min(max(cols) + margin + 1, hi_c)
    return r0, r0 + -(-(r1 - r0) // factor) * factor, c0, c0 + -(-(c1 - c0) // factor) * factor


def _extract(grid: OccupancyGrid, r0: int, r1: int, c0: int, c1: int) -> Int8Array:
    """``grid.data[r0:r1, c0:c1]``, with unknown cells wherever the window leaves the grid."""
    out = np.full((r1 - r0, c1 - c0), OccupancyGrid.UNKNOWN, dtype=np.int8)
    gr0, gr1 = max(r0, 0), min(r1, grid.height)
    gc0, gc1 = max(c0, 0), min(c1, grid.width)
    if gr0 < gr1 and gc0 < gc1:
        out[gr0 - r0 : gr1 - r0, gc0 - c0 : gc1 - c0] = grid.data[gr0:gr1, gc0:gc1]
    return out


def _pool(values: npt.NDArray[Any], factor: int, reduce: np.ufunc) -> npt.NDArray[Any]:
    """Block-wise ``reduce`` (``np.minimum``, ``np.logical_or``, …) over ``factor`` × ``factor``
    blocks of an array whose sides are multiples of ``factor``."""
    out = values[::factor, ::factor].copy()
    for i in range(factor):
        for j in range(factor):
            if i or j:
                reduce(out, values[i::factor, j::factor], out=out)
    return out


def build_costmap(
    grid: OccupancyGrid,
    footprint: Footprint,
    config: CostmapConfig,
    *,
    include: Iterable[tuple[float, float]] = (),
) -> Costmap:
    """The inflated costmap of ``grid``, covering its known part and every point in ``include``
    (points off the grid are covered too, in unknown space)."""
    ndimage = require("scipy.ndimage", "sim")
    factor = max(1, round(config.resolution / grid.resolution))
    margin = math.ceil(config.crop_margin / grid.resolution)
    r0, r1, c0, c1 = _window(grid, factor, margin, include)
    sub = _extract(grid, r0, r1, c0, c1)
    res = grid.resolution * factor
    obstacle = _pool(sub >= config.occupied_threshold, factor, np.logical_or)
    unknown = _pool(sub < 0, factor, np.logical_and)
    if obstacle.any():
        # Centre-to-centre distance to the nearest obstacle block, less half a block: the
        # clearance to the obstacle's near edge (conservative by at most a block's half-diagonal).
        centres = np.asarray(ndimage.distance_transform_edt(~obstacle), dtype=np.float64)
        distance = np.maximum(centres - 0.5, 0.0) * res
    else:
        distance = np.full(obstacle.shape, np.inf)
    lethal = footprint.inscribed_radius + config.lethal_margin
    cost = np.where(unknown, config.unknown_cost, config.free_cost)
    inflated = distance < config.inflation_radius
    cost[inflated] += config.inflation_weight * np.exp(
        -config.inflation_decay * np.maximum(distance[inflated] - lethal, 0.0)
    )
    cost[distance < lethal] += config.tight_cost
    passable = min(config.tight_clearance, lethal)
    cost[distance < passable] = np.inf
    return Costmap(
        cost=cost,
        distance=distance,
        obstacle=obstacle,
        resolution=res,
        origin_x=grid.origin.x + c0 * grid.resolution,
        origin_y=grid.origin.y + r0 * grid.resolution,
        lethal_radius=lethal,
        passable_radius=passable,
        inscribed_radius=footprint.inscribed_radius,
        escape_cost=config.unknown_cost + 2.0 * config.inflation_weight + config.tight_cost,
    )


def penalize(costmap: Costmap, points: FloatArray, radius: float, extra: float) -> Costmap:
    """``costmap`` with ``extra`` added to the cost of every passable cell within ``radius`` (m)
    of any of the ``(N, 2)`` map-frame ``points`` (a soft keep-out: still passable, at a price)."""
    if points.shape[0] == 0 or extra == 0:
        return costmap
    reach = math.ceil(radius / costmap.resolution)
    rows, cols = costmap.shape
    cost = costmap.cost.copy()
    for x, y in points:
        row, col = costmap.world_to_cell(float(x), float(y))
        r0, r1 = max(row - reach, 0), min(row + reach + 1, rows)
        c0, c1 = max(col - reach, 0), min(col + reach + 1, cols)
        if r0 >= r1 or c0 >= c1:
            continue
        rr, cc = np.mgrid[r0:r1, c0:c1]
        near = (
            np.hypot(
                costmap.origin_x + (cc + 0.5) * costmap.resolution - x,
                costmap.origin_y + (rr + 0.5) * costmap.resolution - y,
            )
            <= radius
        )
        window = cost[r0:r1, c0:c1]
        window[near & np.isfinite(window)] += extra
    return replace(costmap, cost=cost)
