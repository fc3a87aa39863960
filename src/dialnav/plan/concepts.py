"""The plan concepts of SPEC §2 (paper Table I), spelled exactly as in files and model outputs."""

from __future__ import annotations

from typing import Final

__all__ = [
    "ALL_CONCEPTS",
    "CHANGE_FLOOR",
    "DIRECTIONS",
    "GOALS",
    "INTERSECTIONS",
    "PAIRS",
    "START_DIRECTIONS",
    "TURN_AROUND",
    "UNKNOWN",
]

INT_L: Final = "int-L"
INT_R: Final = "int-R"
END: Final = "end"
ELBOW: Final = "elbow"
INTERSECTIONS: Final = (INT_L, INT_R, END, ELBOW)

TURN_AROUND: Final = "turn-around"
FORWARD: Final = "forward"
LEFT: Final = "left"
RIGHT: Final = "right"
EITHER: Final = "either"
DIRECTIONS: Final = (TURN_AROUND, FORWARD, LEFT, RIGHT, EITHER)

GOAL_F: Final = "goal-F"
GOAL_L: Final = "goal-L"
GOAL_R: Final = "goal-R"
GOALS: Final = (GOAL_F, GOAL_L, GOAL_R)

UNKNOWN: Final = "?"
CHANGE_FLOOR: Final = "change-floor"

ALL_CONCEPTS: Final = frozenset((*INTERSECTIONS, *DIRECTIONS, *GOALS, UNKNOWN, CHANGE_FLOOR))

# Directions a segment may set off in (SPEC §2).
START_DIRECTIONS: Final = (FORWARD, TURN_AROUND, LEFT, RIGHT)

# The (intersection, direction) pairs that have a command (SPEC §3, paper Table V).
PAIRS: Final = frozenset(
    {
        (END, LEFT),
        (END, RIGHT),
        (INT_L, FORWARD),
        (INT_L, LEFT),
        (INT_R, FORWARD),
        (INT_R, RIGHT),
        (ELBOW, LEFT),
        (ELBOW, RIGHT),
        (ELBOW, EITHER),
    }
)
