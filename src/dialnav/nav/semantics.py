"""Directions, intersection types (paper Table VI) and what a command means at an intersection.

Both the automatic labeller of training data and the geometric policy decide a status from the
same facts — which directions are available and where each one's goal is — so the rule lives here
once: :func:`decide`.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.errors import NavigationError
from dialnav.nav.output import NavOutput, Status
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

__all__ = [
    "COMMAND_NEEDS",
    "DIRECTIONS",
    "FORWARD_HALF_ANGLE",
    "SIDE_LIMIT",
    "Direction",
    "decide",
    "direction_index",
    "direction_of",
    "goal_score",
    "intersection_types",
    "turn_command",
]


class Direction(enum.StrEnum):
    """A way out of the robot's position, relative to its heading."""

    FORWARD = "forward"
    BACKWARD = "backward"
    LEFT = "left"
    RIGHT = "right"


DIRECTIONS = (Direction.FORWARD, Direction.BACKWARD, Direction.LEFT, Direction.RIGHT)

# Axis angle of each direction in the robot frame (radians, counter-clockwise from +x).
_AXIS = {
    Direction.FORWARD: 0.0,
    Direction.LEFT: 0.5 * math.pi,
    Direction.BACKWARD: math.pi,
    Direction.RIGHT: -0.5 * math.pi,
}

F, B, L, R = DIRECTIONS
# Table VI: available directions → intersection types ("hallway" is a plain stretch of hallway).
_TABLE_VI: dict[frozenset[Direction], frozenset[str]] = {
    frozenset(k): frozenset(v)
    for k, v in [
        ((R,), ("int-R",)),
        ((L,), ("int-L",)),
        ((L, R), ("hallway", "int-L", "int-R")),
        ((B,), ("end", "int-B")),
        ((B, R), ("int-R", "end", "int-B", "elbow")),
        ((B, L), ("int-L", "end", "int-B", "elbow")),
        ((B, L, R), ("int-L", "int-R", "end", "int-B")),
        ((F,), ("hallway",)),
        ((F, R), ("int-R",)),
        ((F, L), ("int-L",)),
        ((F, L, R), ("int-L", "int-R")),
        ((F, B), ("hallway", "int-B")),
        ((F, B, R), ("int-R", "int-B")),
        ((F, B, L), ("int-L", "int-B")),
        ((F, B, L, R), ("int-L", "int-R", "int-B")),
        ((), ()),
    ]
}

# Each turn command: the intersection type it waits for and the direction(s) it takes there.
COMMAND_NEEDS: dict[str, tuple[str, tuple[Direction, ...]]] = {
    "end_left": ("end", (L,)),
    "end_right": ("end", (R,)),
    "int-L_forward": ("int-L", (F,)),
    "int-L_left": ("int-L", (L,)),
    "int-R_forward": ("int-R", (F,)),
    "int-R_right": ("int-R", (R,)),
    "int-B_backward": ("int-B", (B,)),
    "elbow_left": ("elbow", (L,)),
    "elbow_right": ("elbow", (R,)),
    "elbow_either": ("elbow", (L, R)),
}


def intersection_types(available: frozenset[Direction] | set[Direction]) -> frozenset[str]:
    """The intersection types of Table VI for a set of available directions."""
    return _TABLE_VI[frozenset(available)]


# Default sectors: forward within ±45° of the heading; left/right from there to ±110°; backward
# beyond. The side sectors lean forward so that a branch the robot has just passed (behind its
# shoulder) no longer counts as "on the left".
FORWARD_HALF_ANGLE = math.radians(45.0)
SIDE_LIMIT = math.radians(110.0)


def direction_index(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    forward_half_angle: float = FORWARD_HALF_ANGLE,
    side_limit: float = SIDE_LIMIT,
) -> npt.NDArray[np.intp]:
    """Index into :data:`DIRECTIONS` of the direction each robot-frame point lies in.

    Bearing ``b`` (radians from +x): ``|b| ≤ forward_half_angle`` forward, up to ``side_limit``
    left (``b > 0``) or right, beyond that backward.
    """
    bearing = np.arctan2(y, x)
    off = np.abs(bearing)
    out = np.full(np.shape(bearing), DIRECTIONS.index(Direction.BACKWARD), dtype=np.intp)
    side = (off > forward_half_angle) & (off <= side_limit)
    out[side & (bearing > 0)] = DIRECTIONS.index(Direction.LEFT)
    out[side & (bearing < 0)] = DIRECTIONS.index(Direction.RIGHT)
    out[off <= forward_half_angle] = DIRECTIONS.index(Direction.FORWARD)
    return out


def direction_of(
    x: float,
    y: float,
    forward_half_angle: float = FORWARD_HALF_ANGLE,
    side_limit: float = SIDE_LIMIT,
) -> Direction:
    """The direction a robot-frame point lies in (see :func:`direction_index`)."""
    return DIRECTIONS[int(direction_index(x, y, forward_half_angle, side_limit))]


def turn_command(command: Command) -> tuple[str, tuple[Direction, ...]]:
    """The (intersection type, directions) a turn command needs; typed error for any other."""
    need = COMMAND_NEEDS.get(command.name)
    if need is None:
        raise NavigationError(
            f"the navigation policy runs turn commands only ({', '.join(COMMAND_NAMES)}), "
            f"not {command.name!r}"
        )
    return need


def decide(command: Command, goals: Mapping[Direction, tuple[float, float]]) -> NavOutput:
    """The paper's rule (§VI-B) given the goal of each available direction.

    If the map has the command's intersection type and the command's direction is available: a
    ``transition`` to that direction's goal. Otherwise, if forward is available: ``forward`` to
    its goal. Otherwise ``failure`` with goal ``(0, 0)``.
    """
    kind, wanted = turn_command(command)
    if kind in intersection_types(frozenset(goals)):
        for direction in wanted:
            if direction in goals:
                return NavOutput(*goals[direction], Status.TRANSITION)
    if F in goals:
        return NavOutput(*goals[F], Status.FORWARD)
    return NavOutput(0.0, 0.0, Status.FAILURE)


def goal_score(direction: Direction, x: Any, y: Any) -> Any:
    """How good ``(x, y)`` is as the goal of ``direction``: far along its axis, near the axis.

    The labeller picks each direction's goal among recorded positions with this score, and the
    geometric policy among hallway-centre points, so both aim at the same place.
    """
    axis = _AXIS[direction]
    along = x * math.cos(axis) + y * math.sin(axis)
    across = -x * math.sin(axis) + y * math.cos(axis)
    return along - 0.5 * np.abs(across)
