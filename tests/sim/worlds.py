"""Tiny truth worlds drawn with numpy for the simulator and SLAM tests."""

from __future__ import annotations

import numpy as np

from dialnav.types import OccupancyGrid, Pose2D

RES = 0.05


def room(width: float, height: float, wall: float = 0.2, res: float = RES) -> OccupancyGrid:
    """A free ``width × height`` m rectangle whose inner corner sits at (0, 0), walled around."""
    w = round(width / res)
    h = round(height / res)
    t = round(wall / res)
    data = np.full((h + 2 * t, w + 2 * t), OccupancyGrid.OCCUPIED, dtype=np.int8)
    data[t : t + h, t : t + w] = OccupancyGrid.FREE
    return OccupancyGrid(data, res, Pose2D(-t * res, -t * res, 0.0))


def hallway_loop(size: float = 20.0, corridor: float = 2.4, res: float = RES) -> OccupancyGrid:
    """A square ring of hallways (outer side ``size`` m) with a cross hallway and a few alcoves.

    Exterior cells are unknown (-1), walls occupied, hallways free; the inner corner of the ring
    is at (0, 0).
    """
    margin = 1.0
    n = round((size + 2 * margin) / res)
    data = np.full((n, n), OccupancyGrid.UNKNOWN, dtype=np.int8)

    def cells(v: float) -> int:
        return round((v + margin) / res)

    def fill(x0: float, y0: float, x1: float, y1: float, value: int) -> None:
        data[cells(y0) : cells(y1), cells(x0) : cells(x1)] = value

    wall = 0.2
    fill(-wall, -wall, size + wall, size + wall, OccupancyGrid.OCCUPIED)
    fill(0, 0, size, size, OccupancyGrid.FREE)
    c = corridor
    fill(c, c, size - c, size - c, OccupancyGrid.OCCUPIED)  # the block inside the ring
    mid = size / 2
    fill(c, mid - c / 2, size - c, mid + c / 2, OccupancyGrid.FREE)  # cross hallway
    fill(mid - 1.0, c, mid + 1.0, c + 1.2, OccupancyGrid.FREE)  # alcoves off the ring
    fill(mid + 3.0, size - c - 1.5, mid + 4.5, size - c, OccupancyGrid.FREE)
    fill(size - c - 1.0, 3.0, size - c, 4.0, OccupancyGrid.FREE)
    fill(3.0, mid + 3.0, 3.4, mid + 3.4, OccupancyGrid.OCCUPIED)  # a bin in the cross hall
    return OccupancyGrid(data, res, Pose2D(-margin, -margin, 0.0))


# The hallway centres of :func:`hallway_loop` (default size): round the ring, then the cross hall.
LOOP_ROUTE = [
    (18.8, 1.2),
    (18.8, 18.8),
    (1.2, 18.8),
    (1.2, 10.0),
    (18.8, 10.0),
    (18.8, 1.2),
    (1.2, 1.2),
]
LOOP_START = Pose2D(1.2, 1.2, 0.0)
