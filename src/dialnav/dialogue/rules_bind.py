"""Which place a turn happens at: binding the rule parser's turn cues to place cues.

A turn is bound to a place said after it in the same phrase ("turn right at the end"), or to one
said before it ("at the end, turn right"; "when you come to the end swing left"). A phrase ends at a
clause break, a movement, a landmark passed on the way ("you pass the kiosk") or another step; a
turn said just after a clause that drove to the end ("go to the end of the hall, and turn left")
is at that end, whatever landmark is said after it ("… it's after the quiet room").
"""

from __future__ import annotations

from dialnav.dialogue.rules_cues import Cue, CueKind

__all__ = ["STEPISH", "bind"]

STEPISH = frozenset(
    {
        CueKind.TURN,
        CueKind.BACK,
        CueKind.PASS,
        CueKind.ELBOW,
        CueKind.RIDE,
        CueKind.OFF_ELEVATOR,
        CueKind.GOAL,
        CueKind.ELEVATOR_AT,
    }
)
_BARRIER = frozenset({CueKind.BOUNDARY, CueKind.MOVE, CueKind.IGNORE})


def bind(cues: list[Cue]) -> dict[int, int]:
    """Turn index → index of the place it happens at (see the module docstring)."""
    binds: dict[int, int] = {}
    used: set[int] = set()
    for i, cue in enumerate(cues):
        if cue.kind is not CueKind.TURN or cue.flag == "complement":
            continue
        found = None
        before = cues[i - 1] if i else Cue(CueKind.BOUNDARY)
        if before.kind is CueKind.PLACE and before.flag.endswith(":reach") and i - 1 not in used:
            binds[i] = i - 1  # "when you come to the end swing left": the place just said
            used.add(i - 1)
            continue
        for j in range(i + 1, len(cues)):
            kind = cues[j].kind
            if kind in _BARRIER or kind in STEPISH:
                break  # (a landmark passed on the way, "you pass the kiosk", is driving on too)
            if kind is CueKind.PLACE and j not in used:
                following = cues[j + 1] if j + 1 < len(cues) else None
                later_turn = (  # (a counted turn, "take the first left", has its own place)
                    following
                    and following.kind is CueKind.TURN
                    and following.side
                    and following.n is None
                )
                own_bend = cues[j].flag.startswith("around") and cues[j].side is not None
                if not (later_turn or own_bend):
                    found = j  # (not "… at the end turn right", "… follow the bend to the right")
                break
        reached = _reached_before(cues, i)
        if (
            reached is not None
            and reached not in used
            and (found is None or cues[found].flag == "landmark")
        ):
            found = reached  # "go to the end of the hall and turn left, it's after the kiosk"
        if found is None:
            for j in range(i - 1, -1, -1):
                kind = cues[j].kind
                if kind in STEPISH or (kind is CueKind.MOVE and cues[j].flag == "pass"):
                    break  # (a place one "keeps going straight" at is passed, not turned at)
                if kind is CueKind.PLACE:
                    if j not in used and not cues[j].flag.startswith("around"):
                        found = j  # (an "around the corner" behind a turn is its own step)
                    break
        if found is not None:
            binds[i] = found
            used.add(found)
    return binds


def _reached_before(cues: list[Cue], i: int) -> int | None:
    """The place the clause just before turn ``i`` drove to ("go to the end of the hall, and turn
    left"), if nothing but the clause break stands between them."""
    j = i - 1
    while j >= 0 and cues[j].kind is CueKind.BOUNDARY:
        j -= 1
    if j < 0 or j == i - 1 or cues[j].kind is not CueKind.PLACE:
        return None
    what, _, how = cues[j].flag.partition(":")
    return j if what in {"end", "elbow"} and how in {"to", "reach"} else None
