"""A tiny world for navigator tests: numpy walls, a ray-cast LiDAR, a unicycle robot, and a "SLAM"
map that reveals exactly what the scans have seen (no noise), so behaviour is deterministic."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from dialnav.navigation import Footprint, Navigator, NavResult
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

RES = 0.05  # m per cell
N_BEAMS = 180
RANGE_MAX = 10.0  # m


def walls(width_m: float, height_m: float) -> np.ndarray:
    """An empty ``height_m`` × ``width_m`` world (bool occupancy) with a border wall."""
    occ = np.zeros((round(height_m / RES), round(width_m / RES)), dtype=bool)
    occ[:2, :] = occ[-2:, :] = occ[:, :2] = occ[:, -2:] = True
    return occ


def block(occ: np.ndarray, x0: float, y0: float, x1: float, y1: float) -> None:
    """Fill the rectangle ``[x0, x1] × [y0, y1]`` (m) with wall."""
    occ[round(y0 / RES) : round(y1 / RES), round(x0 / RES) : round(x1 / RES)] = True


@dataclass
class FakeWorld:
    """Ground truth, a LiDAR that ray-casts it, and the map revealed by the scans so far."""

    occ: np.ndarray
    reveal: bool = True
    known: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        truth = np.where(self.occ, 100, 0).astype(np.int8)
        self.known = np.full_like(truth, -1) if self.reveal else truth

    def grid(self, t: float) -> OccupancyGrid:
        """The map so far, cropped to what has been seen (a SLAM map grows as it explores)."""
        rows = np.flatnonzero((self.known >= 0).any(axis=1))
        cols = np.flatnonzero((self.known >= 0).any(axis=0))
        if not rows.size:
            return OccupancyGrid(np.zeros((0, 0), np.int8), RES, Pose2D(0.0, 0.0), stamp=t)
        crop = self.known[rows[0] : rows[-1] + 1, cols[0] : cols[-1] + 1].copy()
        return OccupancyGrid(crop, RES, Pose2D(cols[0] * RES, rows[0] * RES), stamp=t)

    def scan(self, pose: Pose2D, t: float) -> LaserScan:
        angles = -math.pi + 2 * math.pi / N_BEAMS * np.arange(N_BEAMS)
        steps = np.arange(0.0, RANGE_MAX, RES / 2)
        gx = pose.x + np.cos(pose.yaw + angles)[:, None] * steps  # (B, S)
        gy = pose.y + np.sin(pose.yaw + angles)[:, None] * steps
        cols = np.clip((gx / RES).astype(int), 0, self.occ.shape[1] - 1)
        rows = np.clip((gy / RES).astype(int), 0, self.occ.shape[0] - 1)
        hit = self.occ[rows, cols]
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), steps.size)
        ranges = np.where(first < steps.size, steps[np.minimum(first, steps.size - 1)], np.inf)
        if self.reveal:
            seen = np.arange(steps.size)[None, :] < first[:, None]
            self.known[rows[seen], cols[seen]] = 0
            b = np.flatnonzero(first < steps.size)
            self.known[rows[b, first[b]], cols[b, first[b]]] = 100
        return LaserScan(t, -math.pi, math.pi, 2 * math.pi / N_BEAMS, 0.1, RANGE_MAX, ranges)

    def collides(self, pose: Pose2D, footprint: Footprint) -> bool:
        u, v = np.meshgrid(
            np.linspace(-footprint.length / 2, footprint.length / 2, 21),
            np.linspace(-footprint.width / 2, footprint.width / 2, 15),
        )
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        x, y = pose.x + c * u - s * v, pose.y + s * u + c * v
        rows, cols = (y / RES).astype(int), (x / RES).astype(int)
        outside = (
            (rows < 0) | (cols < 0) | (rows >= self.occ.shape[0]) | (cols >= self.occ.shape[1])
        )
        if outside.any():
            return True
        return bool(self.occ[rows, cols].any())


@dataclass
class Drive:
    """What a test drive did."""

    result: NavResult | None
    collisions: int
    poses: list[Pose2D]
    commands: list[Twist]


def unicycle(pose: Pose2D, vel: Twist, cmd: Twist, dt: float) -> tuple[Pose2D, Twist]:
    """One step of a unicycle with velocity and acceleration limits (1 m/s², 3 rad/s²)."""
    dv = float(np.clip(cmd.linear - vel.linear, -1.0 * dt, 1.0 * dt))
    dw = float(np.clip(cmd.angular - vel.angular, -3.0 * dt, 3.0 * dt))
    v = float(np.clip(vel.linear + dv, -1.0, 1.0))
    w = float(np.clip(vel.angular + dw, -1.5, 1.5))
    yaw = pose.yaw + w * dt
    return Pose2D(pose.x + v * math.cos(yaw) * dt, pose.y + v * math.sin(yaw) * dt, yaw), Twist(
        v, w
    )


def run_drive(
    world: FakeWorld,
    start: Pose2D,
    goal: Pose2D,
    *,
    navigator: Navigator | None = None,
    timeout: float = 120.0,
    use_yaw: bool = False,
    until: Callable[[float], bool] | None = None,
) -> Drive:
    """Drive ``start`` → ``goal`` at 10 Hz control (5 integration substeps) until done."""
    nav = navigator or Navigator()
    nav.go_to(goal, use_yaw=use_yaw, timeout=timeout)
    pose, vel, t = start, Twist(), 0.0
    poses, commands, collisions = [start], [], 0
    for _ in range(int(timeout * 10) + 20):
        scan = world.scan(pose, t)
        cmd = nav.step(pose, world.grid(t), scan, t)
        commands.append(cmd)
        if nav.is_done() or (until is not None and until(t)):
            break
        for _ in range(5):
            pose, vel = unicycle(pose, vel, cmd, 0.02)
            collisions += world.collides(pose, nav.config.footprint)
        t += 0.1
        poses.append(pose)
    return Drive(nav.result(), collisions, poses, commands)
