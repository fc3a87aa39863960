"""PNG previews of a world's map, optionally with its hallway graph drawn on top.

Free is white, occupied black, unknown grey; hallway centrelines blue; junctions are dots coloured
by kind (dead end red, elbow orange, T green, 4-way purple, larger hubs cyan, pass grey-blue).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import numpy.typing as npt

from dialnav._atomic import atomic_file
from dialnav._optional import require
from dialnav.world.graph import HallwayGraph
from dialnav.world.world import World

__all__ = ["KIND_COLOURS", "render_map", "save_png"]

RGB = npt.NDArray[np.uint8]

KIND_COLOURS: dict[str, tuple[int, int, int]] = {
    "dead-end": (220, 30, 30),
    "elbow": (240, 150, 0),
    "T": (0, 170, 0),
    "4-way": (150, 0, 200),
    "hub": (0, 190, 220),
    "pass": (120, 120, 200),
}


def render_map(world: World, graph: HallwayGraph | None = None, scale: int = 1) -> RGB:
    """An ``(H, W, 3)`` image of the map, north up (image row 0 is the map's top row)."""
    data = world.grid.data
    img = np.full((*data.shape, 3), 160, dtype=np.uint8)
    img[data == 0] = 255
    img[data >= 65] = 0
    if graph is not None:
        _draw_graph(img, world, graph)
    img = img[::-1]
    if scale > 1:
        img = np.repeat(np.repeat(img, scale, axis=0), scale, axis=1)
    return np.ascontiguousarray(img)


def _cells(world: World, xy: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.intp], ...]:
    g = world.grid
    col = np.floor((xy[:, 0] - g.origin.x) / g.resolution).astype(np.intp)
    row = np.floor((xy[:, 1] - g.origin.y) / g.resolution).astype(np.intp)
    ok = (row >= 0) & (row < g.height) & (col >= 0) & (col < g.width)
    return row[ok], col[ok]


def _draw_graph(img: RGB, world: World, graph: HallwayGraph) -> None:
    step = world.resolution / 2
    for edge in graph.edges:
        pts = edge.polyline
        seg = np.diff(pts, axis=0)
        n = np.maximum(1, np.ceil(np.hypot(seg[:, 0], seg[:, 1]) / step)).astype(int)
        dense = np.concatenate(
            [
                pts[i] + np.outer(np.linspace(0, 1, k, endpoint=False), seg[i])
                for i, k in enumerate(n)
            ]
            + [pts[-1:]]
        )
        rows, cols = _cells(world, dense)
        img[rows, cols] = (40, 90, 255)
    radius = max(2, round(0.35 / world.resolution))
    dy, dx = np.mgrid[-radius : radius + 1, -radius : radius + 1]
    disc = np.stack([dx[dx**2 + dy**2 <= radius**2], dy[dx**2 + dy**2 <= radius**2]], axis=1)
    for node in graph.nodes:
        colour = KIND_COLOURS.get(node.kind, KIND_COLOURS["hub"])
        pts = np.array([node.x, node.y]) + disc * world.resolution
        rows, cols = _cells(world, pts)
        img[rows, cols] = colour


def save_png(image: RGB, path: Path) -> Path:
    """Write ``image`` as a PNG at ``path`` atomically (temp file + rename)."""
    pil = require("PIL.Image", "sim")
    path = Path(path)
    with atomic_file(path) as fh:
        pil.fromarray(image, mode="RGB").save(fh, format="PNG")
    return path
