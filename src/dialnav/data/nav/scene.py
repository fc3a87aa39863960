"""What the data generator drives through: a true map, a route along hallway centres, junctions.

``DriveScene`` is the generator's only view of a building, so buildings from ``dialnav.world``
suites, real map_server maps and the small hand-drawn floors below (for tests and smoke runs) all
feed the same pipeline.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from dialnav.errors import ConfigError
from dialnav.types import FloatArray, OccupancyGrid, Pose2D

__all__ = ["DRAWN", "DriveScene", "Hall", "draw_halls", "drawn_scene"]


@dataclass(frozen=True, slots=True, eq=False)
class DriveScene:
    """A building to record: ``route`` ``(K, 2)`` waypoints (m, map frame) along hallway centres,
    turning in intersection centres; ``junctions`` ``(J, 2)`` the centres of intersections,
    elbows and dead ends, with their ``kinds``."""

    name: str
    grid: OccupancyGrid
    route: FloatArray = field(repr=False)
    junctions: FloatArray = field(repr=False)
    kinds: tuple[str, ...] = ()
    meta: dict[str, object] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.route.ndim != 2 or self.route.shape[1] != 2 or len(self.route) < 2:
            raise ConfigError(f"a route needs (K ≥ 2, 2) waypoints, got shape {self.route.shape}")
        if self.junctions.reshape(-1, 2).shape[0] != len(self.kinds):
            raise ConfigError(f"{len(self.junctions)} junctions but {len(self.kinds)} kinds")

    @property
    def start(self) -> Pose2D:
        """The first route point, facing the second."""
        (x0, y0), (x1, y1) = self.route[0], self.route[1]
        return Pose2D(float(x0), float(y0), math.atan2(y1 - y0, x1 - x0))


@dataclass(frozen=True, slots=True)
class Hall:
    """A straight hallway from ``(x0, y0)`` to ``(x1, y1)`` (its centreline), ``width`` metres."""

    x0: float
    y0: float
    x1: float
    y1: float
    width: float


def draw_halls(
    halls: Sequence[Hall], resolution: float = 0.05, margin: float = 3.0
) -> OccupancyGrid:
    """A map of ``halls``: free inside, a wall two cells thick around, unknown beyond.

    Each hall's free rectangle reaches half its width past both ends, so ends and corners are
    square, as in buildings.
    """
    pts = np.array([[h.x0, h.y0, h.x1, h.y1] for h in halls], dtype=np.float64).reshape(-1, 2)
    lo = pts.min(axis=0) - margin
    hi = pts.max(axis=0) + margin
    w, h = (np.ceil((hi - lo) / resolution)).astype(int)
    xs = lo[0] + (np.arange(w) + 0.5) * resolution
    ys = lo[1] + (np.arange(h) + 0.5) * resolution
    gx, gy = np.meshgrid(xs, ys)  # (H, W), row 0 at the bottom
    free = np.zeros((h, w), dtype=bool)
    for hall in halls:
        dx, dy = hall.x1 - hall.x0, hall.y1 - hall.y0
        length = math.hypot(dx, dy)
        ux, uy = (dx / length, dy / length) if length else (1.0, 0.0)
        along = (gx - hall.x0) * ux + (gy - hall.y0) * uy
        across = -(gx - hall.x0) * uy + (gy - hall.y0) * ux
        half = 0.5 * hall.width
        free |= (along >= -half) & (along <= length + half) & (np.abs(across) <= half)
    near = free.copy()
    for _ in range(2):  # grow by two cells: the walls
        grown = near.copy()
        grown[1:] |= near[:-1]
        grown[:-1] |= near[1:]
        grown[:, 1:] |= near[:, :-1]
        grown[:, :-1] |= near[:, 1:]
        near = grown
    data = np.full((h, w), OccupancyGrid.UNKNOWN, dtype=np.int8)
    data[near] = OccupancyGrid.OCCUPIED
    data[free] = OccupancyGrid.FREE
    return OccupancyGrid(data, resolution, Pose2D(float(lo[0]), float(lo[1]), 0.0))


def _scene(
    name: str,
    halls: Sequence[Hall],
    route: Sequence[tuple[float, float]],
    junctions: Sequence[tuple[float, float, str]],
) -> DriveScene:
    return DriveScene(
        name,
        draw_halls(halls),
        np.asarray(route, dtype=np.float64),
        np.asarray([(x, y) for x, y, _ in junctions], dtype=np.float64).reshape(-1, 2),
        tuple(k for _, _, k in junctions),
        {"source": "drawn", "name": name},
    )


# Small hand-drawn floors: every junction kind, hallway widths 1.6-3 m, routes covering all halls.
DRAWN = {
    "tee": lambda: _scene(
        "tee",
        [Hall(0, 0, 14, 0, 2.0), Hall(14, -8, 14, 8, 2.4)],
        [(1, 0), (14, 0), (14, 7), (14, -7), (14, 0), (1, 0)],
        [(0, 0, "dead-end"), (14, 0, "T"), (14, 8, "dead-end"), (14, -8, "dead-end")],
    ),
    "elbow": lambda: _scene(
        "elbow",
        [Hall(0, 0, 12, 0, 1.8), Hall(12, 0, 12, 10, 1.8)],
        [(1, 0), (12, 0), (12, 9), (12, 0), (1, 0)],
        [(0, 0, "dead-end"), (12, 0, "elbow"), (12, 10, "dead-end")],
    ),
    "cross": lambda: _scene(
        "cross",
        [Hall(0, 0, 20, 0, 2.6), Hall(10, -9, 10, 9, 1.6)],
        [(1, 0), (10, 0), (10, 8), (10, -8), (10, 0), (19, 0), (1, 0)],
        [
            (0, 0, "dead-end"),
            (10, 0, "4-way"),
            (10, 9, "dead-end"),
            (10, -9, "dead-end"),
            (20, 0, "dead-end"),
        ],
    ),
    "loop": lambda: _scene(
        "loop",
        [
            Hall(0, 0, 16, 0, 2.0),
            Hall(16, 0, 16, 12, 2.0),
            Hall(16, 12, 0, 12, 2.0),
            Hall(0, 12, 0, 0, 2.0),
            Hall(8, 0, 8, -6, 3.0),
        ],
        [(0, 0), (16, 0), (16, 12), (0, 12), (0, 0), (8, 0), (8, -5), (8, 0), (16, 0)],
        [
            (0, 0, "elbow"),
            (16, 0, "elbow"),
            (16, 12, "elbow"),
            (0, 12, "elbow"),
            (8, 0, "T"),
            (8, -6, "dead-end"),
        ],
    ),
}


def drawn_scene(name: str) -> DriveScene:
    """One of the :data:`DRAWN` floors by name."""
    try:
        return DRAWN[name]()
    except KeyError:
        raise ConfigError(f"unknown drawn floor {name!r}; known: {', '.join(DRAWN)}") from None
