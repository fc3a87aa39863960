"""Corrections: a reply that changes one step of the plan the robot already has (paper §IV-B).

A correction is said with a marker ("wait, sorry", "I got that wrong", "let me correct that", "not
the left") and names one thing: the start ("turn around first", "you set off to the right, not
the left"), the turn at the end of a hallway ("at the T it's a left") or the goal's side ("the
room is on the right"). What it names decides which step changes; the side it gives is the first
side left in the normalised words once the side it takes back is gone ("not the left", "I said
left" and "left, no, right" are removed by normalisation or here).
"""

from __future__ import annotations

import re

from dialnav.dialogue.rules_cues import Cue, CueKind
from dialnav.plan import UNKNOWN, Plan

__all__ = ["correct"]

# Markers that only a correction uses; "sorry" and "I forgot" also open ordinary answers.
_STRONG = re.compile(
    r"\b(?:fix|mistake|wrong|correction|correct|meant|oops|instead|make that|my bad|hold on"
    r"|wait|actually|mixed|i said|shouldve said|should have said|got that|was front|got it front"
    r"|not (?:on )?(?:the |a |your )?(?:left|right))\b"
)
_WEAK = re.compile(r"\b(?:sorry|forgot|forget)\b")
# Words that say the start is meant: "first", "to start", "set off", "before all that".
_START = re.compile(
    r"\b(?:o1|start|starting|begin|beginning|set off|wrong way|front way|facing|before all that"
    r"|behind you|pointed|other way)\b"
)
# "not the left"; "at the left" after a side or "wrong" is a misheard "not" ("left at right").
_TAKEN_BACK = re.compile(
    r"\b(?:not|(?<=left )at|(?<=right )at|(?<=wrong )at) (?:on |to )?(?:the |a |your |that )?"
    r"(?:left|right)\b"
)
_SIDE = re.compile(r"\b(left|right)\b")
_AT_END = re.compile(r"\b(?:end|t)\b")
# A side said against the other one: "right, not left", "I said left, I meant right" (both "fix"
# once normalised), "not on the left".
_CONTRAST = re.compile(r"\b(?:fix|not)\b")
_ROUTE = frozenset({CueKind.TURN, CueKind.PLACE, CueKind.PASS, CueKind.GOAL, CueKind.RIDE})
_GOAL_SIDE = {"left": "goal-L", "right": "goal-R"}


def correct(current: Plan, words: str, cues: list[Cue]) -> Plan | None:
    """``current`` with the step a correction in ``words`` names changed; ``None`` if it is none.

    ``cues`` are the cues of ``words`` (:func:`rules_scan.scan`). A plan with a hole takes only a
    correction said with a strong marker, or "sorry … turn around first"; a complete one takes
    "sorry" too.
    """
    tokens = list(current.tokens)
    kinds = {cue.kind for cue in cues}
    weak = _WEAK.search(words) is not None
    first_around = (  # "sorry, turn around first" and nothing more: not an answer filling a hole
        (weak or current.is_complete)  # (a complete plan takes no answer: it is a correction)
        and CueKind.BACK in kinds
        and not kinds & _ROUTE
        and _START.search(words) is not None
    )
    if tokens == [UNKNOWN] or not (
        _STRONG.search(words) or (current.is_complete and weak) or first_around
    ):
        return None
    side = _new_side(words)
    if CueKind.BACK in kinds and tokens[0] not in {UNKNOWN, "turn-around"}:
        return Plan(("turn-around", *tokens[1:]))  # "you need to turn around first"
    ends = [i for i, t in enumerate(tokens[:-1]) if t == "end"]
    at_end = _AT_END.search(words) is not None  # (also where "it's left at the end" read as a goal)
    if at_end and side is not None and ends:
        if tokens[ends[-1] + 1] == side:
            return None
        tokens[ends[-1] + 1] = side  # "at the end it's a left"
        return Plan(tuple(tokens))
    if side is not None and _START.search(words) and tokens[0] in {"left", "right"}:
        return None if tokens[0] == side else Plan((side, *tokens[1:]))  # "first go left"
    goal = _GOAL_SIDE.get(side or "")
    if goal is not None and tokens[-1] in {"goal-L", "goal-R"} and tokens[-1] != goal:
        return Plan((*tokens[:-1], goal))  # "the room is on the right, not the left"
    if side is not None and _CONTRAST.search(words):
        return _the_one_other_side(tokens, side)  # "you're going right, not left"
    return None


def _the_one_other_side(tokens: list[str], side: str) -> Plan | None:
    """``tokens`` with the one side step that says the other side than ``side`` changed to it.

    A correction that names no step but sets one side against the other ("wait, sorry, you're
    going right, not left") takes that side back, so it means the step that has it. Where a single
    step of the plan does (the start, the turn at an end or a bend, the goal's side) that step is
    meant; where several do, which one is not said, and nothing changes.
    """
    old = "left" if side == "right" else "right"
    spots = [
        i
        for i, t in enumerate(tokens)
        if (t == old and (i == 0 or tokens[i - 1] in {"end", "elbow"})) or t == _GOAL_SIDE[old]
    ]
    if len(spots) != 1:
        return None
    spot = spots[0]
    tokens[spot] = _GOAL_SIDE[side] if tokens[spot] == _GOAL_SIDE[old] else side
    return Plan(tuple(tokens))


def _new_side(words: str) -> str | None:
    """The side a correction gives: the first one left once "not the …" is taken out."""
    found = _SIDE.search(_TAKEN_BACK.sub(" ", words))
    return found.group(1) if found else None
