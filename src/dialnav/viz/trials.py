"""A trial's path on the true map: where the robot drove, where it started and stopped, the goal.

Drawn over :func:`dialnav.viz.maps.render_map` (free white, walls black, unknown grey): the true
path red, the start green with a tick for its heading, the goal blue, the start of the goal
hallway orange, and the stop magenta.
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np
import numpy.typing as npt

from dialnav.types import FloatArray, Pose2D
from dialnav.viz.maps import RGB, render_map, save_png
from dialnav.world.world import World

__all__ = ["TrialMarks", "render_trial", "save_png"]

PATH = (220, 0, 0)
START = (0, 170, 0)
GOAL = (0, 80, 255)
ENTRY = (255, 140, 0)
STOP = (200, 0, 200)


class TrialMarks(Protocol):
    """What of a trial is marked on the picture (a ``TrialSpec`` has these)."""

    @property
    def start(self) -> Pose2D: ...
    @property
    def goal(self) -> tuple[float, float]: ...
    @property
    def goal_entry(self) -> tuple[float, float]: ...


def _pixels(world: World, xy: FloatArray) -> tuple[npt.NDArray[np.intp], npt.NDArray[np.intp]]:
    """Image ``(row, col)`` of map points, row 0 at the top; points off the map dropped."""
    g = world.grid
    col = np.floor((xy[:, 0] - g.origin.x) / g.resolution).astype(np.intp)
    row = np.floor((xy[:, 1] - g.origin.y) / g.resolution).astype(np.intp)
    ok = (row >= 0) & (row < g.height) & (col >= 0) & (col < g.width)
    return g.height - 1 - row[ok], col[ok]


def _densify(points: FloatArray, step: float) -> FloatArray:
    if points.shape[0] < 2:
        return points
    seg = np.diff(points, axis=0)
    n = np.maximum(1, np.ceil(np.hypot(seg[:, 0], seg[:, 1]) / step)).astype(int)
    parts = [
        points[i] + np.outer(np.linspace(0, 1, k, endpoint=False), seg[i]) for i, k in enumerate(n)
    ]
    return np.concatenate([*parts, points[-1:]])


def _disc(
    img: RGB, world: World, xy: tuple[float, float], radius_m: float, colour: tuple[int, ...]
) -> None:
    r = max(2, round(radius_m / world.resolution))
    dy, dx = np.mgrid[-r : r + 1, -r : r + 1]
    keep = dx**2 + dy**2 <= r**2
    pts = np.stack([dx[keep], dy[keep]], axis=1) * world.resolution + np.array(xy)
    rows, cols = _pixels(world, pts)
    img[rows, cols] = colour


def _line(
    img: RGB, world: World, points: FloatArray, colour: tuple[int, ...], width_m: float
) -> None:
    dense = _densify(points, world.resolution / 2)
    rows, cols = _pixels(world, dense)
    k = max(0, round(width_m / world.resolution / 2))
    for dr in range(-k, k + 1):
        for dc in range(-k, k + 1):
            r, c = rows + dr, cols + dc
            ok = (r >= 0) & (r < img.shape[0]) & (c >= 0) & (c < img.shape[1])
            img[r[ok], c[ok]] = colour


def render_trial(
    world: World, trial: TrialMarks, trajectory: FloatArray, final_pose: Pose2D | None
) -> RGB:
    """An ``(H, W, 3)`` picture of one trial; ``trajectory`` is ``(N, 3)`` true ``x, y, yaw``.

    Coarse maps are drawn enlarged so that a picture has about 5 cm per pixel.
    """
    img = render_map(world)
    path = np.asarray(trajectory, dtype=np.float64).reshape(-1, 3)[:, :2]
    if path.shape[0]:
        _line(img, world, path, PATH, 0.15)
    s = trial.start
    heading = np.array([[s.x, s.y], [s.x + 1.2 * math.cos(s.yaw), s.y + 1.2 * math.sin(s.yaw)]])
    _disc(img, world, (s.x, s.y), 0.45, START)
    _line(img, world, heading, START, 0.15)
    _disc(img, world, trial.goal, 0.45, GOAL)
    _disc(img, world, trial.goal_entry, 0.3, ENTRY)
    if final_pose is not None:
        _disc(img, world, (final_pose.x, final_pose.y), 0.35, STOP)
    scale = max(1, round(world.resolution / 0.05))
    if scale > 1:
        img = np.repeat(np.repeat(img, scale, axis=0), scale, axis=1)
    return np.ascontiguousarray(img)
