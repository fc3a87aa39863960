"""Seeded office-floor generator: ``generate_building(cfg, seed)`` → :class:`World`.

Same config and seed give the identical grid on every machine (numpy's PCG64 via SeedSequence).
"""

from __future__ import annotations

import math

import numpy as np

from dialnav._optional import require
from dialnav.types import Int8Array, OccupancyGrid
from dialnav.world.config import BuildingConfig
from dialnav.world.layout import sample_layout
from dialnav.world.raster import draw_layout
from dialnav.world.world import Junction, World

__all__ = ["generate_building", "rotate_grid"]


def rotate_grid(
    grid: Int8Array, angle: float, points: list[tuple[float, float]], res: float
) -> tuple[Int8Array, list[tuple[float, float]]]:
    """Rotate a grid counter-clockwise by ``angle`` radians about its centre (nearest cell).

    The output grows to hold the whole rotated floor; new cells are unknown. ``points`` (metres,
    origin at the grid's bottom-left corner) are mapped into the new grid's frame.
    """
    if angle == 0.0:
        return grid, points
    h, w = grid.shape
    c, s = math.cos(angle), math.sin(angle)
    nw = math.ceil(abs(w * c) + abs(h * s))
    nh = math.ceil(abs(w * s) + abs(h * c))
    # Output cell (r', c') samples input cell (row, col) = M @ (r', c') + offset, the inverse
    # rotation about the two grids' centres (nearest cell).
    cx, cy = nw / 2 - 0.5, nh / 2 - 0.5
    matrix = np.array([[c, -s], [s, c]])
    offset = np.array([s * cx - c * cy + h / 2 - 0.5, -c * cx - s * cy + w / 2 - 0.5])
    ndimage = require("scipy.ndimage", "sim")
    out: Int8Array = ndimage.affine_transform(
        grid, matrix, offset, output_shape=(nh, nw), order=0, mode="constant", cval=-1
    )
    moved = []
    for x, y in points:
        dx, dy = x - w * res / 2, y - h * res / 2
        moved.append((c * dx - s * dy + nw * res / 2, s * dx + c * dy + nh * res / 2))
    return out, moved


def generate_building(
    cfg: BuildingConfig, seed: int | np.random.SeedSequence, name: str = "office"
) -> World:
    """One office floor drawn from ``cfg`` with randomness from ``seed``."""
    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    rng = np.random.Generator(np.random.PCG64(seq))
    layout = sample_layout(cfg, rng)
    grid = draw_layout(layout, cfg, rng)
    angle = math.radians(float(rng.uniform(-cfg.max_rotation_deg, cfg.max_rotation_deg)))
    grid, pts = rotate_grid(grid, angle, [(j.x, j.y) for j in layout.junctions], cfg.resolution)
    junctions = tuple(
        Junction(round(x, 3), round(y, 3), j.kind)
        for (x, y), j in zip(pts, layout.junctions, strict=True)
    )
    meta: dict[str, object] = {
        "generator": "office",
        "entropy": [int(e) for e in np.atleast_1d(seq.entropy)] if seq.entropy is not None else [],
        "rotation_deg": round(math.degrees(angle), 4),
        "config": cfg.to_dict(),
    }
    return World(name, OccupancyGrid(grid, cfg.resolution), meta, junctions)
