"""Plans to robot commands (SPEC §3, paper Table V)."""

from __future__ import annotations

import enum
from collections.abc import Iterable
from dataclasses import dataclass

from dialnav.errors import PlanError
from dialnav.plan.concepts import INT_L, INT_R, LEFT, RIGHT, TURN_AROUND, UNKNOWN
from dialnav.plan.plan import Plan

__all__ = ["COMMAND_NAMES", "Command", "CommandKind", "plan_to_commands"]


class CommandKind(enum.StrEnum):
    """What a command asks of the robot."""

    TURN = "turn"  # wait for an intersection, then take a direction (Table V)
    CHANGE_FLOOR = "change-floor"  # drive to the elevator; ride it or report it is needed


# Intersection a command waits for: int-L, int-R, end, elbow, or int-B (any way back).
INT_B = "int-B"
BACKWARD = "backward"

COMMAND_NAMES = (
    "end_left",
    "end_right",
    "int-L_forward",
    "int-L_left",
    "int-R_forward",
    "int-R_right",
    "int-B_backward",
    "elbow_left",
    "elbow_right",
    "elbow_either",
)


@dataclass(frozen=True, slots=True)
class Command:
    """One robot command: the intersection it waits for and the direction it takes there.

    ``name`` is Table V's spelling (``end_left``, ``int-B_backward``, …) or ``change-floor``;
    ``goal`` is set on a change-floor command to the side the elevator is on (``goal-L``, …).
    """

    name: str
    intersection: str | None = None
    direction: str | None = None
    goal: str | None = None

    @property
    def kind(self) -> CommandKind:
        """Turn command or floor change."""
        return CommandKind.CHANGE_FLOOR if self.name == "change-floor" else CommandKind.TURN

    @property
    def index(self) -> int:
        """Position of the command in :data:`COMMAND_NAMES` (for one-hot encodings)."""
        return COMMAND_NAMES.index(self.name)

    @classmethod
    def turn(cls, intersection: str, direction: str) -> Command:
        """The Table V command for waiting at ``intersection`` and taking ``direction``."""
        name = f"{intersection}_{direction}"
        if name not in COMMAND_NAMES:
            raise PlanError(
                f"no command for the pair ({intersection}, {direction}); "
                f"commands are: {', '.join(COMMAND_NAMES)}",
                token=f"{intersection}, {direction}",
            )
        return cls(name, intersection, direction)

    @classmethod
    def from_name(cls, name: str) -> Command:
        """Parse a command name such as ``int-L_left``."""
        if name not in COMMAND_NAMES:
            raise PlanError(f"unknown command {name!r}; commands are: {', '.join(COMMAND_NAMES)}")
        intersection, direction = name.split("_")
        return cls(name, intersection, direction)


_TURN_AROUND = Command(f"{INT_B}_{BACKWARD}", INT_B, BACKWARD)
_START = {
    LEFT: Command.turn(INT_L, LEFT),
    RIGHT: Command.turn(INT_R, RIGHT),
    TURN_AROUND: _TURN_AROUND,
}


def plan_to_commands(plan: Plan | Iterable[str]) -> tuple[Command, ...]:
    """The commands of a plan, up to its first ``?`` (the usable prefix).

    A start of ``forward`` adds nothing (driving forward is the default); ``left``/``right`` take
    the first branch on that side; ``turn-around`` is ``int-B_backward``. Each segment before a
    ``change-floor`` ends in a change-floor command carrying the side the elevator is on. The
    final goal adds no command: after the last one the robot is in the goal hallway.

    A raw token sequence is validated first, so an unsupported pair such as ``int-L, right``
    raises :class:`PlanError` naming it.
    """
    if not isinstance(plan, Plan):
        plan = Plan(tuple(plan))
    out: list[Command] = []
    segments = plan.segments
    for n, seg in enumerate(segments):
        if seg.is_unknown or seg.start == UNKNOWN:
            break
        start = _START.get(seg.start)
        if start is not None:
            out.append(start)
        for step in seg.steps:
            out.append(_TURN_AROUND if step == (TURN_AROUND,) else Command.turn(*step))
        if seg.tail == UNKNOWN:
            break
        if n + 1 < len(segments):
            out.append(Command("change-floor", goal=seg.tail))
    return tuple(out)
