"""Animated replays of a drive: the SLAM map growing over the faint true map, the robot, its LiDAR,
the goal it drives to, the current command and phase, and the dialogue that made the plan.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav._atomic import atomic_file
from dialnav._optional import require
from dialnav.agent import DriveTick
from dialnav.types import OccupancyGrid, Pose2D

__all__ = ["ReplayStyle", "render_replay", "save_gif"]

RGB = npt.NDArray[np.uint8]


class ReplayStyle:
    """Colours (RGB) and sizes of a replay."""

    truth_wall = (205, 205, 215)
    unknown = (238, 238, 242)
    slam_free = (255, 255, 255)
    slam_wall = (30, 30, 40)
    lidar = (230, 60, 60)
    robot = (20, 110, 220)
    goal = (240, 170, 0)
    path = (120, 170, 240)
    text = (20, 20, 20)
    panel = (248, 248, 250)
    width = 720  # px of the map part
    margin = 12.0  # m of map shown around the robot's path
    panel_lines = 7


def _bounds(truth: OccupancyGrid, ticks: Sequence[DriveTick], margin: float) -> tuple[float, ...]:
    poses = [t.true_pose or t.slam_pose for t in ticks]
    xs = [p.x for p in poses]
    ys = [p.y for p in poses]
    x0 = max(min(xs) - margin, truth.origin.x)
    x1 = min(max(xs) + margin, truth.origin.x + truth.width * truth.resolution)
    y0 = max(min(ys) - margin, truth.origin.y)
    y1 = min(max(ys) + margin, truth.origin.y + truth.height * truth.resolution)
    return x0, x1, y0, y1


def _sample(grid: OccupancyGrid, xs: npt.NDArray[np.float64], ys: npt.NDArray[np.float64]) -> Any:
    """Grid values at the pixel centres (``-2`` off the grid)."""
    col = np.floor((xs - grid.origin.x) / grid.resolution).astype(np.intp)
    row = np.floor((ys - grid.origin.y) / grid.resolution).astype(np.intp)
    inside = (row >= 0) & (row < grid.height) & (col >= 0) & (col < grid.width)
    out = np.full(xs.shape, -2, dtype=np.int16)
    out[inside] = grid.data[row[inside], col[inside]]
    return out


def render_replay(
    truth: OccupancyGrid,
    ticks: Sequence[DriveTick],
    dialogue: Sequence[tuple[str, str]] = (),
    *,
    every: int = 5,
    style: ReplayStyle | None = None,
) -> list[Any]:
    """Frames (Pillow images) of a drive, one every ``every`` ticks plus the last one."""
    pil_image = require("PIL.Image", "sim")
    pil_draw = require("PIL.ImageDraw", "sim")
    st = style or ReplayStyle()
    if not ticks:
        return []
    x0, x1, y0, y1 = _bounds(truth, ticks, st.margin)
    mpp = (x1 - x0) / st.width  # metres per pixel
    height = max(1, round((y1 - y0) / mpp))
    xs = x0 + (np.arange(st.width) + 0.5) * mpp
    ys = y1 - (np.arange(height) + 0.5) * mpp
    gx, gy = np.meshgrid(xs, ys)
    base = np.empty((height, st.width, 3), dtype=np.uint8)
    base[:] = st.unknown
    base[_sample(truth, gx, gy) >= 50] = st.truth_wall

    def px(x: float, y: float) -> tuple[float, float]:
        return (x - x0) / mpp, (y1 - y) / mpp

    panel_h = 16 * st.panel_lines + 8
    frames: list[Any] = []
    grid_img = base.copy()
    trail: list[tuple[float, float]] = []
    picks = list(range(0, len(ticks), every))
    if picks[-1] != len(ticks) - 1:
        picks.append(len(ticks) - 1)
    for i, tick in enumerate(ticks):
        pose = tick.true_pose or tick.slam_pose
        trail.append(px(pose.x, pose.y))
        if tick.grid is not None:
            values = _sample(tick.grid, gx, gy)
            grid_img = base.copy()
            grid_img[(values >= 0) & (values < 50)] = st.slam_free
            grid_img[values >= 50] = st.slam_wall
        if i not in picks:
            continue
        canvas = pil_image.new("RGB", (st.width, height + panel_h), st.panel)
        canvas.paste(pil_image.fromarray(grid_img), (0, 0))
        draw = pil_draw.Draw(canvas)
        if len(trail) > 1:
            draw.line(trail, fill=st.path, width=2)
        _draw_scan(draw, tick, px, st, height)
        if tick.goal is not None:
            gx0, gy0 = px(tick.goal.x, tick.goal.y)
            draw.ellipse((gx0 - 5, gy0 - 5, gx0 + 5, gy0 + 5), outline=st.goal, width=3)
        _draw_robot(draw, pose, px, mpp, st)
        lines = [
            f"t = {tick.time:5.1f} s   command: {tick.command or '(drive on)'}   {tick.phase}",
            *[f"{who}: {text}" for who, text in dialogue][-(st.panel_lines - 1) :],
        ]
        for n, line in enumerate(lines):
            draw.text((6, height + 4 + 16 * n), line[:110], fill=st.text)
        frames.append(canvas)
    return frames


def _draw_scan(draw: Any, tick: DriveTick, px: Any, st: ReplayStyle, height: int) -> None:
    scan = tick.scan
    if scan is None:
        return
    pose = tick.true_pose or tick.slam_pose
    ranges = scan.ranges
    ok = np.isfinite(ranges)
    angles = scan.angles()[ok][::4]
    r = ranges[ok][::4]
    for a, d in zip(angles, r, strict=True):
        x, y = pose.to_parent(d * math.cos(a), d * math.sin(a))
        u, v = px(x, y)
        if 1 <= v < height - 1:  # keep off the text panel below the map
            draw.rectangle((u - 1, v - 1, u + 1, v + 1), fill=st.lidar)


def _draw_robot(draw: Any, pose: Pose2D, px: Any, mpp: float, st: ReplayStyle) -> None:
    # Husky-like footprint 1.0 x 0.7 m, drawn as an arrow-shaped pentagon.
    corners = [(0.5, 0.0), (0.25, 0.35), (-0.5, 0.35), (-0.5, -0.35), (0.25, -0.35)]
    pts = [px(*pose.to_parent(cx, cy)) for cx, cy in corners]
    draw.polygon(pts, fill=st.robot)
    del mpp


def save_gif(frames: Sequence[Any], path: Path, *, frame_ms: int = 100) -> Path:
    """Write ``frames`` as a looping GIF, atomically (temp file + rename)."""
    if not frames:
        raise ValueError("no frames to write")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_file(path) as fh:
        frames[0].save(
            fh,
            format="GIF",
            save_all=True,
            append_images=list(frames[1:]),
            duration=frame_ms,
            loop=0,
        )
    return path
