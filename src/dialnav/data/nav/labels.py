"""Automatic labels from recorded positions, as the paper does it (§VI-B, Fig. 3, Table VI).

A direction is available in a map if a position the robot recorded lies in that direction within
``radius`` of the crop centre; that direction's goal is the best such position (far along the
direction, near its axis: :func:`~dialnav.nav.semantics.goal_score`). Two refinements make the
labels a function of the map rather than of the drive: positions nearer than ``min_dist`` are the
robot's own spot and count for no direction, and only positions joined to the robot by recorded
positions inside the disc count — a parallel hallway behind a wall is not an opening.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.errors import ConfigError
from dialnav.nav.output import STATUSES
from dialnav.nav.semantics import (
    DIRECTIONS,
    FORWARD_HALF_ANGLE,
    SIDE_LIMIT,
    Direction,
    decide,
    direction_index,
    goal_score,
)
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.types import FloatArray, Pose2D

__all__ = ["LabelConfig", "available_goals", "label_commands"]

_COMMANDS = tuple(Command.from_name(n) for n in COMMAND_NAMES)


@dataclass(frozen=True, slots=True)
class LabelConfig:
    """How positions become labels."""

    radius: float = 5.0  # metres; positions this near the crop centre count (the paper's 5 m)
    min_dist: float = 1.0  # metres; nearer positions are the robot's own spot
    forward_half_angle: float = FORWARD_HALF_ANGLE  # radians; forward sector ±45°
    side_limit: float = SIDE_LIMIT  # radians; left/right sectors reach ±110°, backward beyond
    link: float = 0.25  # metres; raster cell for joining positions (≥ spacing of positions)

    def __post_init__(self) -> None:
        if not 0.0 < self.min_dist < self.radius:
            raise ConfigError(f"need 0 < min_dist < radius, got {self.min_dist}, {self.radius}")
        if not 0.0 < self.link < self.min_dist:
            raise ConfigError(f"link must be in (0, min_dist), got {self.link}")

    def to_dict(self) -> dict[str, float]:
        """JSON-ready fields (stored in the manifest)."""
        return {
            "radius": self.radius,
            "min_dist": self.min_dist,
            "forward_half_angle": self.forward_half_angle,
            "side_limit": self.side_limit,
            "link": self.link,
        }


def _joined(local: FloatArray, cfg: LabelConfig) -> npt.NDArray[np.bool_]:
    """Which of the positions (robot frame, inside the disc) are joined to the robot."""
    ndimage = require("scipy.ndimage", "sim")
    n = math.ceil(cfg.radius / cfg.link)
    idx = np.clip(np.floor(local / cfg.link).astype(np.intp) + n, 0, 2 * n)
    mask = np.zeros((2 * n + 1, 2 * n + 1), dtype=bool)
    mask[idx[:, 0], idx[:, 1]] = True
    mask = ndimage.binary_dilation(mask, iterations=1)  # close gaps between raster cells
    labels, _ = ndimage.label(mask, structure=np.ones((3, 3), dtype=bool))
    centre = labels[n, n]
    if centre == 0:  # the robot is off every recorded path: nothing is reachable
        return np.zeros(len(local), dtype=bool)
    return np.asarray(labels[idx[:, 0], idx[:, 1]] == centre)


def available_goals(
    positions: FloatArray, pose: Pose2D, cfg: LabelConfig | None = None
) -> dict[Direction, tuple[float, float]]:
    """Each available direction's goal (robot frame, metres) for a crop centred on ``pose``.

    ``positions`` ``(N, 2)`` are all positions recorded in the map's frame.
    """
    cfg = cfg or LabelConfig()
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    dx, dy = positions[:, 0] - pose.x, positions[:, 1] - pose.y
    local = np.stack([c * dx + s * dy, -s * dx + c * dy], axis=1)
    dist = np.hypot(local[:, 0], local[:, 1])
    local = local[dist <= cfg.radius]
    dist = dist[dist <= cfg.radius]
    if not len(local):
        return {}
    keep = _joined(local, cfg) & (dist >= cfg.min_dist)
    local = local[keep]
    sector = direction_index(local[:, 0], local[:, 1], cfg.forward_half_angle, cfg.side_limit)
    goals: dict[Direction, tuple[float, float]] = {}
    for i, direction in enumerate(DIRECTIONS):
        pts = local[sector == i]
        if len(pts):
            best = int(np.argmax(goal_score(direction, pts[:, 0], pts[:, 1])))
            goals[direction] = (float(pts[best, 0]), float(pts[best, 1]))
    return goals


def label_commands(
    goals: dict[Direction, tuple[float, float]],
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.int8]]:
    """Every command paired with one map: goals ``(10, 2)`` and status indices ``(10,)``.

    Status indices follow :data:`~dialnav.nav.output.STATUSES`; commands :data:`COMMAND_NAMES`.
    """
    out_goals = np.zeros((len(_COMMANDS), 2), dtype=np.float32)
    out_status = np.zeros(len(_COMMANDS), dtype=np.int8)
    for i, command in enumerate(_COMMANDS):
        out = decide(command, goals)
        out_goals[i] = out.goal
        out_status[i] = STATUSES.index(out.status)
    return out_goals, out_status
