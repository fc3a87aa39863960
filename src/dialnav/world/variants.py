"""Variants of a world: the same floor turned, or with ragged walls (development suites, data).

Both are deterministic: the rotation is exact geometry, the speckle is seeded by the building's
name, so a trial suite and a training-data suite that name the same variant get the same map.
"""

from __future__ import annotations

import math

import numpy as np

from dialnav._optional import require
from dialnav.errors import ConfigError
from dialnav.types import OccupancyGrid
from dialnav.world.generator import rotate_grid
from dialnav.world.world import Junction, World

__all__ = ["rotated", "speckled"]


def speckled(world: World, fraction: float) -> World:
    """``world`` with ragged walls: in two passes, each free cell touching an occupied one turns
    occupied with probability ``fraction`` (seeded by the building's name)."""
    if not 0.0 < fraction < 1.0:
        raise ConfigError(f"speckle must be a fraction in (0, 1), got {fraction}")
    ndimage = require("scipy.ndimage", "sim")
    gen = np.random.default_rng(list(f"{world.name}/speckle".encode()))
    data = world.grid.data.copy()
    for _ in range(2):
        occupied = data >= 65
        edge = ndimage.binary_dilation(occupied) & (data == OccupancyGrid.FREE)
        data[edge & (gen.random(data.shape) < fraction)] = 100
    meta = {**world.meta, "speckle": fraction}
    name = f"{world.name}-speckle{fraction:g}"
    grid = OccupancyGrid(data, world.grid.resolution, world.grid.origin)
    return World(name, grid, meta, world.junctions)


def rotated(world: World, degrees: float) -> World:
    """``world`` turned counter-clockwise about its centre (the grid grows; new cells unknown)."""
    grid = world.grid
    if grid.origin.yaw != 0.0:
        raise ConfigError(f"{world.name}: cannot rotate a map whose origin has a yaw")
    pts = [(j.x - grid.origin.x, j.y - grid.origin.y) for j in world.junctions]
    data, moved = rotate_grid(grid.data, math.radians(degrees), pts, grid.resolution)
    junctions = tuple(
        Junction(x + grid.origin.x, y + grid.origin.y, j.kind)
        for (x, y), j in zip(moved, world.junctions, strict=True)
    )
    meta = {**world.meta, "rotated_deg": degrees}
    name = f"{world.name}-rot{degrees:+g}"
    return World(name, OccupancyGrid(data, grid.resolution, grid.origin), meta, junctions)
