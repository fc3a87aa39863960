"""Partial-plan categories (paper Table II) and their follow-up questions (Table IV).

Questions are generated from the plan, so they are relevant by construction, and they name what
is already understood ("What do I do after turning right at the end of the hallway?").
"""

from __future__ import annotations

import enum
from collections.abc import Sequence

from dialnav.plan.concepts import CHANGE_FLOOR, TURN_AROUND, UNKNOWN
from dialnav.plan.plan import Plan, Segment

__all__ = [
    "COMPLETE_REPLY",
    "Category",
    "category",
    "describe_step",
    "follow_up",
    "question_category",
]

COMPLETE_REPLY = "Got it. Thanks!"
DEFAULT_DESTINATION = "the destination"


class Category(enum.StrEnum):
    """The category of a plan: complete, or which part is missing."""

    EMPTY = "empty"
    NEED_ELEVATOR = "need-elevator"
    NEED_FIRST = "need-first"
    NEED_LAST = "need-last"
    COMPLETE = "complete"


def category(plan: Plan) -> Category:
    """The plan's category; with several ``?`` the first one decides (start before end)."""
    first = plan.first_unknown()
    if first is None:
        return Category.COMPLETE
    if plan.tokens == (UNKNOWN,):
        return Category.EMPTY
    seg = _segment_at(plan, first)
    if seg.is_unknown:
        is_last = seg.offset + len(seg.tokens) == len(plan.tokens)
        return Category.NEED_LAST if is_last and seg.offset > 0 else Category.NEED_ELEVATOR
    if first == seg.offset:
        return Category.NEED_FIRST
    return Category.NEED_LAST


def _segment_at(plan: Plan, index: int) -> Segment:
    for seg in plan.segments:
        if seg.offset <= index < seg.offset + len(seg.tokens):
            return seg
    raise IndexError(index)  # unreachable for indices of non-change-floor tokens


_PLACE = {
    "int-L": "the hallway on the left",
    "int-R": "the hallway on the right",
    "end": "the end of the hallway",
    "elbow": "the corner",
}
_START = {
    "forward": "going straight",
    "turn-around": "turning around",
    "left": "turning left",
    "right": "turning right",
}


def describe_step(step: Sequence[str]) -> str:
    """A gerund phrase for a step: ("end", "right") → "turning right at the end of the hallway"."""
    if tuple(step) == (TURN_AROUND,):
        return "turning around"
    where, direction = step
    if direction == "forward":
        return f"passing {_PLACE[where]}"
    if direction == "either":
        return "going around the corner"
    return f"turning {direction} at {_PLACE[where]}"


def _last_known(seg: Segment) -> str:
    steps = seg.steps
    if steps:
        return describe_step(steps[-1])
    return _START.get(seg.start, "going straight")


def _next_known(seg: Segment) -> str:
    steps = seg.steps
    if steps:
        where = steps[0][0]
        return "start turning around" if where == TURN_AROUND else f"get to {_PLACE[where]}"
    side = {"goal-F": "ahead of me", "goal-L": "on my left", "goal-R": "on my right"}
    return f"have it {side.get(seg.tail, 'in sight')}"


def follow_up(plan: Plan, destination: str = DEFAULT_DESTINATION) -> str:
    """The follow-up question for ``plan`` (Table IV), naming what is already understood."""
    cat = category(plan)
    if cat is Category.COMPLETE:
        return COMPLETE_REPLY
    if cat is Category.EMPTY:
        return f"How do I get to {destination}?"
    first = plan.first_unknown()
    assert first is not None
    seg = _segment_at(plan, first)
    if cat is Category.NEED_ELEVATOR:
        if seg.offset == 0:
            return "How do I get to the elevator from here?"
        return "How do I get to the next elevator after that?"
    if cat is Category.NEED_FIRST:
        after_elevator = " when I get off the elevator" if seg.offset > 0 else ""
        return f"Which way do I start out going{after_elevator} to {_next_known(seg)}?"
    # NEED_LAST: the hole follows a known step, or is a whole segment after an elevator ride.
    if seg.is_unknown:
        return "What do I do after taking the elevator?"
    ending = ", to get to the elevator" if _before_change_floor(plan, seg) else ""
    return f"What do I do after {_last_known(seg)}{ending}?"


def _before_change_floor(plan: Plan, seg: Segment) -> bool:
    end = seg.offset + len(seg.tokens)
    return end < len(plan.tokens) and plan.tokens[end] == CHANGE_FLOOR


_STEMS = (
    (COMPLETE_REPLY, Category.COMPLETE),
    ("How do I get to the elevator from here?", Category.NEED_ELEVATOR),
    ("How do I get to the next elevator", Category.NEED_ELEVATOR),
    ("Which way do I start out going", Category.NEED_FIRST),
    ("What do I do after", Category.NEED_LAST),
    ("How do I get to", Category.EMPTY),
)


def question_category(question: str) -> Category | None:
    """The category a follow-up question asks about, or ``None`` for an unrelated question.

    Used to score follow-up relevance the way the paper did (by matching question text).
    """
    for stem, cat in _STEMS:
        if question.startswith(stem):
            return cat
    return None
