"""Draw a sampled :class:`~dialnav.world.layout.Layout` into an occupancy grid.

Free space is painted first (hallways, junction squares, lobbies, alcoves, open offices), walls are
the band of ``wall_m`` around free space plus every office's outline, clutter is stamped against
hallway walls, and everything else stays unknown (exterior, closed offices).
"""

from __future__ import annotations

import math

import numpy as np

from dialnav._optional import require
from dialnav.types import Int8Array
from dialnav.world.config import BuildingConfig
from dialnav.world.layout import Hall, Layout, Rect
from dialnav.world.world import BoolArray

__all__ = ["Canvas", "draw_layout"]


class Canvas:
    """Masks of one floor at ``res`` metres per cell; row 0 is y = 0 (the bottom)."""

    def __init__(self, width_m: float, height_m: float, res: float):
        self.res = res
        self.shape = (math.ceil(height_m / res), math.ceil(width_m / res))
        self.free = np.zeros(self.shape, dtype=bool)
        self.walls = np.zeros(self.shape, dtype=bool)  # office outlines
        self.rooms = np.zeros(self.shape, dtype=bool)  # office interiors, open or closed
        self.doors = np.zeros(self.shape, dtype=bool)
        self.clutter = np.zeros(self.shape, dtype=bool)

    def sl(self, r: Rect, grow: float = 0.0) -> tuple[slice, slice]:
        """Row and column slices covering ``r`` grown by ``grow`` metres on every side."""
        h, w = self.shape
        c0 = min(max(round((r.x0 - grow) / self.res), 0), w)
        c1 = min(max(round((r.x1 + grow) / self.res), 0), w)
        r0 = min(max(round((r.y0 - grow) / self.res), 0), h)
        r1 = min(max(round((r.y1 + grow) / self.res), 0), h)
        return slice(r0, r1), slice(c0, c1)

    def inside(self, r: Rect, grow: float = 0.0) -> bool:
        """Whether ``r`` grown by ``grow`` lies wholly on the canvas."""
        h, w = self.shape
        return (
            r.x0 - grow >= 0
            and r.y0 - grow >= 0
            and r.x1 + grow <= w * self.res
            and r.y1 + grow <= h * self.res
        )


def _across(
    hall: Hall, side: float, across: tuple[float, float], along: tuple[float, float]
) -> Rect:
    """A rectangle beside ``hall``: ``across`` metres from its centreline on ``side``, spanning
    ``along`` (metres along the hallway's axis)."""
    a, b = sorted((side * across[0], side * across[1]))
    lo, hi = along
    if hall.horizontal:
        return Rect(lo, hall.ya + a, hi, hall.ya + b)
    return Rect(hall.xa + a, lo, hall.xa + b, hi)


def _span(hall: Hall) -> tuple[float, float]:
    if hall.horizontal:
        return min(hall.xa, hall.xb), max(hall.xa, hall.xb)
    return min(hall.ya, hall.yb), max(hall.ya, hall.yb)


def _offices(cv: Canvas, hall: Hall, cfg: BuildingConfig, rng: np.random.Generator) -> None:
    """Line both sides of ``hall`` with offices wherever they fit."""
    t, res = cfg.wall_m, cv.res
    lo, hi = _span(hall)
    for side in (1.0, -1.0):
        p = lo - hall.width / 2
        while p < hi + hall.width / 2 - cfg.room_width_m[0]:
            width = float(rng.uniform(*cfg.room_width_m))
            placed = False
            for depth in (float(rng.uniform(*cfg.room_depth_m)), cfg.room_depth_m[0], 2.5):
                near = hall.width / 2 + t
                room = _across(hall, side, (near, near + depth), (p, p + width))
                if not cv.inside(room, t) or cv.free[cv.sl(room, t - res)].any():
                    continue
                if cv.rooms[cv.sl(room, t - res)].any():
                    continue
                placed = True
                break
            if not placed:
                p += 1.0
                continue
            cv.walls[cv.sl(room, t)] = True
            cv.rooms[cv.sl(room)] = True
            dw = float(rng.uniform(*cfg.door_width_m))
            d0 = float(rng.uniform(p + 0.3, max(p + 0.3, p + width - 0.3 - dw)))
            door = _across(hall, side, (hall.width / 2 - res, near + res), (d0, d0 + dw))
            cv.doors[cv.sl(door)] = True
            if rng.random() < cfg.door_open_prob:
                cv.free[cv.sl(room)] = True
                cv.free[cv.sl(door)] = True
            p += width + t


def _clutter(
    cv: Canvas, hall: Hall, clear: float, cfg: BuildingConfig, rng: np.random.Generator
) -> None:
    """Fountains, bins and chairs against the walls of ``hall``, leaving min_passage_m free."""
    lo, hi = _span(hall)
    reach = hall.width - cfg.min_passage_m  # how far clutter may stick out from a wall
    if reach < 0.25 or hi - lo < 2 * clear + 1.0:
        return
    for _ in range(int(rng.poisson(hall.length * cfg.clutter_per_m))):
        side = 1.0 if rng.random() < 0.5 else -1.0
        kind = int(rng.integers(3))  # 0 fountain (box), 1 bin (disc), 2 chair (square)
        along = (float(rng.uniform(0.5, 0.8)), 0.45, float(rng.uniform(0.45, 0.55)))[kind]
        depth = min(reach, (0.4, 0.45, along)[kind])
        s = float(rng.uniform(lo + clear, hi - clear - along))
        box = _across(hall, side, (hall.width / 2 - depth, hall.width / 2), (s, s + along))
        behind = _across(
            hall, side, (hall.width / 2 + cv.res, hall.width / 2 + 0.3), (s, s + along)
        )
        if cv.doors[cv.sl(box, 0.4)].any() or cv.free[cv.sl(behind)].any():
            continue  # never in front of a door, never floating in an alcove's mouth
        rows, cols = cv.sl(box)
        patch = np.ones((rows.stop - rows.start, cols.stop - cols.start), dtype=bool)
        if kind == 1:  # a round bin inscribed in its box
            yy, xx = np.mgrid[0 : patch.shape[0], 0 : patch.shape[1]]
            cy, cx = (patch.shape[0] - 1) / 2, (patch.shape[1] - 1) / 2
            r = min(patch.shape) / 2
            patch = (yy - cy) ** 2 + (xx - cx) ** 2 <= r * r
        cv.clutter[rows, cols] |= patch


def draw_layout(layout: Layout, cfg: BuildingConfig, rng: np.random.Generator) -> Int8Array:
    """The floor as an int8 grid (0 free, 100 occupied, -1 unknown), row 0 at the bottom."""
    ndimage = require("scipy.ndimage", "sim")
    cv = Canvas(layout.width, layout.height, cfg.resolution)
    for r in (
        *(h.rect() for h in layout.halls),
        *layout.squares,
        *layout.lobbies,
        *layout.alcoves,
    ):
        cv.free[cv.sl(r)] = True
    for hall in layout.halls[: layout.n_lattice]:
        _offices(cv, hall, cfg, rng)
    clear = max((s.x1 - s.x0) for s in layout.squares) / 2 + 0.5
    for hall in layout.halls[: layout.n_lattice]:
        _clutter(cv, hall, clear, cfg, rng)
    k = max(1, round(cfg.wall_m / cv.res))
    band: BoolArray = ndimage.binary_dilation(cv.free, structure=np.ones((2 * k + 1,) * 2, bool))
    free = cv.free & ~cv.clutter
    grid = np.full(cv.shape, -1, dtype=np.int8)
    grid[(band | (cv.walls & ~cv.rooms)) & ~cv.free] = 100
    grid[cv.clutter] = 100
    grid[free] = 0
    return grid
