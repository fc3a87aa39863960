"""Driving a route the way the paper's operator did: along hallway centres, turning in place at
intersection centres, with the map and pose recorded at 10 Hz.

A :class:`MapSource` turns the ideal route drive into what the robot would have had at each
frame — a map and the pose estimate in that map's frame. ``true`` uses the building's true map and
true poses (no SLAM); other sources (simulated LiDAR + online SLAM) plug in through
:data:`SOURCES`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from dialnav.data.nav.scene import DriveScene
from dialnav.errors import ConfigError
from dialnav.types import FloatArray, OccupancyGrid, Pose2D, wrap_angle

__all__ = ["SOURCES", "DriveConfig", "Frame", "MapSource", "TrueMapSource", "route_poses"]


@dataclass(frozen=True, slots=True)
class DriveConfig:
    """Speeds and rate of the recording drive."""

    speed: float = 1.0  # m/s along hallways
    turn_rate: float = 1.0  # rad/s, turning in place at route corners
    rate: float = 10.0  # Hz; maps and poses are recorded this often (the paper's 10 Hz)
    corner: float = math.radians(10.0)  # a heading change above this is turned in place

    def __post_init__(self) -> None:
        if self.speed <= 0 or self.turn_rate <= 0 or self.rate <= 0:
            raise ConfigError(
                f"speed, turn_rate and rate must be > 0, got {self.speed}, {self.turn_rate}, "
                f"{self.rate}"
            )


def route_poses(route: FloatArray, cfg: DriveConfig | None = None) -> FloatArray:
    """The ideal drive along ``route`` sampled at ``cfg.rate``: ``(T, 3)`` rows ``x, y, yaw``.

    Straight legs at ``speed`` facing along the leg; at a corner the robot stops and turns in
    place at ``turn_rate``.
    """
    cfg = cfg or DriveConfig()
    pts = np.asarray(route, dtype=np.float64)
    keep = np.concatenate([[True], np.hypot(*np.diff(pts, axis=0).T) > 1e-6])
    pts = pts[keep]
    if len(pts) < 2:
        raise ConfigError("a route needs two distinct waypoints")
    # Motion as pieces: (duration, x0, y0, yaw0, vx, vy, omega).
    pieces: list[tuple[float, float, float, float, float, float, float]] = []
    yaw = math.atan2(pts[1, 1] - pts[0, 1], pts[1, 0] - pts[0, 0])
    for (x0, y0), (x1, y1) in itertools.pairwise(pts):
        heading = math.atan2(y1 - y0, x1 - x0)
        turn = wrap_angle(heading - yaw)
        if abs(turn) > cfg.corner:
            pieces.append(
                (
                    abs(turn) / cfg.turn_rate,
                    x0,
                    y0,
                    yaw,
                    0.0,
                    0.0,
                    math.copysign(cfg.turn_rate, turn),
                )
            )
        yaw = heading
        length = math.hypot(x1 - x0, y1 - y0)
        vx, vy = cfg.speed * math.cos(heading), cfg.speed * math.sin(heading)
        pieces.append((length / cfg.speed, x0, y0, heading, vx, vy, 0.0))
    starts = np.cumsum([0.0] + [p[0] for p in pieces])
    times = np.arange(0.0, starts[-1], 1.0 / cfg.rate)
    which = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(pieces) - 1)
    table = np.asarray(pieces)[which]
    dt = times - starts[which]
    x = table[:, 1] + table[:, 4] * dt
    y = table[:, 2] + table[:, 5] * dt
    yaw_t = (table[:, 3] + table[:, 6] * dt + math.pi) % (2.0 * math.pi) - math.pi
    return np.stack([x, y, yaw_t], axis=1)


@dataclass(frozen=True, slots=True, eq=False)
class Frame:
    """One recorded moment: the map, the pose estimate in its frame and the true pose."""

    stamp: float
    grid: OccupancyGrid
    pose: Pose2D  # the robot's own estimate, map frame (what labels and crops use)
    true_pose: Pose2D  # ground truth, building frame (what scoring uses)


class MapSource(Protocol):
    """Makes the frames of one recording drive of ``scene``."""

    @property
    def name(self) -> str:
        """Source name, recorded in the manifest."""
        ...

    def frames(self, scene: DriveScene, cfg: DriveConfig) -> Iterator[Frame]:
        """The frames at ``cfg.rate`` along the scene's route, in order."""
        ...


class TrueMapSource:
    """The building's true map and poses: what SLAM would give if it were perfect."""

    name = "true"

    def __init__(self, seed: int = 0) -> None:
        del seed  # nothing random

    def frames(self, scene: DriveScene, cfg: DriveConfig) -> Iterator[Frame]:
        """Every frame shares the true map."""
        for i, (x, y, yaw) in enumerate(route_poses(scene.route, cfg)):
            pose = Pose2D(float(x), float(y), float(yaw))
            yield Frame(i / cfg.rate, scene.grid, pose, pose)


def _slam(seed: int) -> MapSource:
    from dialnav.data.nav.slam import SlamSource  # imports the simulator and SLAM only if used

    return SlamSource(seed)


# Name → factory (taking a seed) of map sources (``dialnav data nav --source NAME``).
SOURCES: dict[str, Callable[[int], MapSource]] = {"true": TrueMapSource, "slam": _slam}
