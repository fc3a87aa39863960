"""Automatic labels from recorded positions, as the paper does it (§VI-B, Fig. 3, Table VI).

A direction is available in a map if a position the robot recorded lies in that direction within
``radius`` of the crop centre; that direction's goal is the best such position (far along the
direction, near its axis: :func:`~dialnav.nav.semantics.goal_score`). Two refinements make the
labels a function of the map rather than of the drive: positions nearer than ``min_dist`` are the
robot's own spot and count for no direction, and only positions joined to the robot by recorded
positions inside the disc count — a parallel hallway behind a wall is not an opening.

Two more make the labels say ``transition`` where the executor turns, not where the paper's sectors
first see an opening. The paper's side sectors reach 45° ahead, so a side branch is available once
its recorded centre line is ~3.5 m ahead; with ``side_ahead`` a side position counts only when it
is at most that far ahead along the heading, i.e. when the branch is about beside the robot. And a
corner (the way ahead ends) is a corner only once nothing recorded lies ahead, i.e. in its last
metre; with ``forward_min`` forward is available only while a forward position lies at least that
far ahead, so a corner says ``transition`` that far before its centre. Where forward is not
available the side sectors keep the paper's reach (the corner's branch lies ahead of the robot).
:meth:`LabelConfig.paper` is the paper's rule alone.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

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

__all__ = ["LABEL_RULES", "LabelConfig", "available_goals", "label_commands", "label_drive"]

_COMMANDS = tuple(Command.from_name(n) for n in COMMAND_NAMES)
_FORWARD, _LEFT, _RIGHT = (
    DIRECTIONS.index(d) for d in (Direction.FORWARD, Direction.LEFT, Direction.RIGHT)
)
_NONE = -1  # sector index of a position that counts for no direction


@dataclass(frozen=True, slots=True)
class LabelConfig:
    """How positions become labels."""

    radius: float = 5.0  # metres; positions this near the crop centre count (the paper's 5 m)
    min_dist: float = 1.0  # metres; nearer positions are the robot's own spot
    forward_half_angle: float = FORWARD_HALF_ANGLE  # radians; forward sector ±45°
    side_limit: float = SIDE_LIMIT  # radians; left/right sectors reach ±110°, backward beyond
    link: float = 0.25  # metres; raster cell for joining positions (≥ spacing of positions)
    # metres along the heading; while forward is available, a left/right position counts only
    # this far ahead (None: the paper's sectors alone)
    side_ahead: float | None = 1.0
    # metres along the heading; forward is available only if a forward position lies this far
    # ahead (0: the paper's rule, any forward position)
    forward_min: float = 1.5

    def __post_init__(self) -> None:
        if not 0.0 < self.min_dist < self.radius:
            raise ConfigError(f"need 0 < min_dist < radius, got {self.min_dist}, {self.radius}")
        if not 0.0 < self.link < self.min_dist:
            raise ConfigError(f"link must be in (0, min_dist), got {self.link}")
        if self.side_ahead is not None and not -self.radius < self.side_ahead < self.radius:
            raise ConfigError(
                f"side_ahead must be None or in (-radius, radius), got {self.side_ahead}"
            )
        if not 0.0 <= self.forward_min < self.radius:
            raise ConfigError(f"forward_min must be in [0, radius), got {self.forward_min}")

    @classmethod
    def paper(cls) -> LabelConfig:
        """The paper's rule (§VI-B) alone: nav-cnn-v2's labels (v3 learnt the default)."""
        return cls(side_ahead=None, forward_min=0.0)

    def to_dict(self) -> dict[str, float | None]:
        """JSON-ready fields (stored in the manifest)."""
        return {
            "radius": self.radius,
            "min_dist": self.min_dist,
            "forward_half_angle": self.forward_half_angle,
            "side_limit": self.side_limit,
            "link": self.link,
            "side_ahead": self.side_ahead,
            "forward_min": self.forward_min,
        }

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any]) -> LabelConfig:
        """Inverse of :meth:`to_dict`; a manifest older than a field gets the paper's value."""
        known = {k: doc[k] for k in ("radius", "min_dist", "forward_half_angle", "side_limit")}
        return cls(
            **known,
            link=doc.get("link", 0.25),
            side_ahead=doc.get("side_ahead"),
            forward_min=doc.get("forward_min", 0.0),
        )


# Named labelling rules (``--labels``): the default, timed for the executor, and the paper's alone.
LABEL_RULES: dict[str, LabelConfig] = {"executor": LabelConfig(), "paper": LabelConfig.paper()}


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
    ahead = sector == _FORWARD
    if not np.any(local[ahead, 0] >= cfg.forward_min):
        sector[ahead] = _NONE  # nothing far enough ahead: the way ahead ends here
    elif cfg.side_ahead is not None:
        side = (sector == _LEFT) | (sector == _RIGHT)
        sector[side & (local[:, 0] > cfg.side_ahead)] = _NONE  # a branch still ahead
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


def label_drive(
    pose: npt.ArrayLike,
    cfg: LabelConfig | None = None,
    tick: Callable[[], None] | None = None,
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.int8]]:
    """Every frame of one drive with every command: goals ``(T, 10, 2)``, status ``(T, 10)``.

    ``pose`` ``(T, 3)`` x, y, yaw in the map frame; the positions that make directions available
    are the same drive's ``pose[:, :2]`` (positions recorded later count too); ``tick`` is called
    once per frame labelled (progress).
    """
    pose = np.asarray(pose, dtype=np.float64)
    positions = pose[:, :2]
    goals = np.zeros((len(pose), len(_COMMANDS), 2), dtype=np.float32)
    status = np.zeros((len(pose), len(_COMMANDS)), dtype=np.int8)
    for i, (x, y, yaw) in enumerate(pose):
        goals[i], status[i] = label_commands(
            available_goals(positions, Pose2D(float(x), float(y), float(yaw)), cfg)
        )
        if tick is not None:
            tick()
    return goals, status
