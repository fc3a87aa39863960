"""Exact ray casting through an occupancy grid (Amanatides–Woo voxel traversal, numba-compiled).

Every cell that is not free (occupied or unknown) blocks rays, and so does everything outside the
grid. A range is the distance from the ray's start to the boundary of the first blocking cell.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from dialnav.sim.jit import lazy_njit
from dialnav.types import FloatArray

__all__ = ["BoolArray", "cast_rays"]

BoolArray = npt.NDArray[np.bool_]


@lazy_njit
def _traverse(
    blocked: BoolArray, sx: float, sy: float, angles: FloatArray, max_cells: float
) -> FloatArray:
    """Ranges in cells from ``(sx, sy)`` (cell units, column/row) along ``angles``.

    Returns ``inf`` where no blocking cell starts within ``max_cells``.
    """
    rows, cols = blocked.shape
    out = np.empty(angles.shape[0], dtype=np.float64)
    ix0 = math.floor(sx)
    iy0 = math.floor(sy)
    for k in range(angles.shape[0]):
        dx = math.cos(angles[k])
        dy = math.sin(angles[k])
        ix = ix0
        iy = iy0
        step_x = 1 if dx > 0 else -1
        step_y = 1 if dy > 0 else -1
        if dx != 0.0:
            t_delta_x = abs(1.0 / dx)
            t_max_x = ((ix + 1 - sx) if dx > 0 else (sx - ix)) * t_delta_x
        else:
            t_delta_x = math.inf
            t_max_x = math.inf
        if dy != 0.0:
            t_delta_y = abs(1.0 / dy)
            t_max_y = ((iy + 1 - sy) if dy > 0 else (sy - iy)) * t_delta_y
        else:
            t_delta_y = math.inf
            t_max_y = math.inf
        t = 0.0
        hit = math.inf
        while t <= max_cells:
            if ix < 0 or iy < 0 or ix >= cols or iy >= rows or blocked[iy, ix]:
                hit = t
                break
            if t_max_x < t_max_y:
                t = t_max_x
                t_max_x += t_delta_x
                ix += step_x
            else:
                t = t_max_y
                t_max_y += t_delta_y
                iy += step_y
        out[k] = hit
    return out


def cast_rays(
    blocked: BoolArray,
    resolution: float,
    origin_xy: tuple[float, float],
    start_xy: tuple[float, float],
    angles: FloatArray,
    *,
    range_max: float,
) -> FloatArray:
    """Ranges in metres from ``start_xy`` (map frame) along world ``angles`` (radians).

    ``blocked[row, col]`` is True for cells that stop a ray; ``origin_xy`` is the map frame
    position of the corner of cell ``(0, 0)``. A range is ``inf`` when no blocking cell starts
    within ``range_max``.
    """
    sx = (start_xy[0] - origin_xy[0]) / resolution
    sy = (start_xy[1] - origin_xy[1]) / resolution
    cells = _traverse(blocked, sx, sy, np.ascontiguousarray(angles), range_max / resolution)
    ranges: FloatArray = cells * resolution
    ranges[ranges > range_max] = np.inf
    return ranges
