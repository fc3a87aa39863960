"""Tiny hand-drawn worlds for topology and route tests (0.05 m cells, walls around free space)."""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from dialnav.types import OccupancyGrid
from dialnav.world import World

RES = 0.05


def corridor_world(rects: list[tuple[float, float, float, float]], size: float = 30.0) -> World:
    """Free rectangles ``(x0, y0, x1, y1)`` in metres, walled in, unknown outside."""
    n = round(size / RES)
    free = np.zeros((n, n), dtype=bool)
    for x0, y0, x1, y1 in rects:
        free[round(y0 / RES) : round(y1 / RES), round(x0 / RES) : round(x1 / RES)] = True
    walls = ndimage.binary_dilation(free, structure=np.ones((7, 7), bool)) & ~free
    data = np.full((n, n), -1, dtype=np.int8)
    data[walls] = 100
    data[free] = 0
    return World("shape", OccupancyGrid(data, RES))


# Hallways 2 m wide, centrelines at x = 15 and y = 15.
PLUS = [(14.0, 3.0, 16.0, 27.0), (3.0, 14.0, 27.0, 16.0)]
TEE = [(14.0, 3.0, 16.0, 16.0), (3.0, 14.0, 27.0, 16.0)]  # stem from the south
ELL = [(14.0, 3.0, 16.0, 16.0), (14.0, 14.0, 27.0, 16.0)]  # north, then east
# A north-south hallway with two branches off to the west (at y = 10 and y = 20).
TWO_LEFTS = [(14.0, 3.0, 16.0, 27.0), (3.0, 9.0, 15.0, 11.0), (3.0, 19.0, 15.0, 21.0)]
