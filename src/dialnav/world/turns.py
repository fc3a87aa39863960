"""What a robot sees at a junction: available directions and Table VI's intersection types.

Directions are relative to the heading the robot arrives with. A branch within ±45° of straight
on is ``forward``; the others are ``left`` or ``right`` by side; when two branches fall on one
side (a hub), the one nearest square to the heading counts. The branch the robot came in by is
``back`` and is always available (paper Table VI, rows with backward = yes).
"""

from __future__ import annotations

import math

from dialnav.plan.concepts import ELBOW, END, FORWARD, INT_L, INT_R, LEFT, RIGHT
from dialnav.types import wrap_angle
from dialnav.world.graph import Node

__all__ = ["BACK", "TABLE_VI", "branch_directions", "intersection_types"]

BACK = "backward"
INT_B = "int-B"
HALLWAY = "hallway"

# Paper Table VI: available directions → intersection types (every row; ``back`` spelled BACK).
TABLE_VI: dict[frozenset[str], frozenset[str]] = {
    frozenset(k): frozenset(v)
    for k, v in (
        ((RIGHT,), (INT_R,)),
        ((LEFT,), (INT_L,)),
        ((LEFT, RIGHT), (HALLWAY, INT_L, INT_R)),
        ((BACK,), (END, INT_B)),
        ((BACK, RIGHT), (INT_R, END, INT_B, ELBOW)),
        ((BACK, LEFT), (INT_L, END, INT_B, ELBOW)),
        ((BACK, LEFT, RIGHT), (INT_L, INT_R, END, INT_B)),
        ((FORWARD,), (HALLWAY,)),
        ((FORWARD, RIGHT), (INT_R,)),
        ((FORWARD, LEFT), (INT_L,)),
        ((FORWARD, LEFT, RIGHT), (INT_L, INT_R)),
        ((FORWARD, BACK), (HALLWAY, INT_B)),
        ((FORWARD, BACK, RIGHT), (INT_R, INT_B)),
        ((FORWARD, BACK, LEFT), (INT_L, INT_B)),
        ((FORWARD, BACK, LEFT, RIGHT), (INT_L, INT_R, INT_B)),
    )
}

_FORWARD_CONE = math.radians(45.0)


def branch_directions(node: Node, arrival: int | None, heading: float) -> dict[str, int]:
    """Map ``forward``/``left``/``right`` to the index (into ``node.edges``) of that branch.

    ``arrival`` is the index of the branch the robot came in by (excluded), ``heading`` its
    driving direction in radians, map frame.
    """
    rel = [(i, wrap_angle(h - heading)) for i, h in enumerate(node.headings) if i != arrival]
    out: dict[str, int] = {}
    ahead = [(abs(a), i) for i, a in rel if abs(a) < _FORWARD_CONE]
    if ahead:
        out[FORWARD] = min(ahead)[1]
    for side, sign in ((LEFT, 1.0), (RIGHT, -1.0)):
        cands = [
            (abs(abs(a) - math.pi / 2), i)
            for i, a in rel
            if i != out.get(FORWARD) and math.copysign(1.0, a) == sign and a != 0.0
        ]
        if cands:
            out[side] = min(cands)[1]
    return out


def intersection_types(
    available: set[str] | frozenset[str], arrived: bool = True
) -> frozenset[str]:
    """Table VI's intersection types for the available directions (``back`` added on arrival)."""
    key = frozenset(available) | ({BACK} if arrived else frozenset())
    return TABLE_VI.get(key, frozenset())
