"""Merging an answer into the current plan's first ``?`` (the follow-on rule of paper §IV-B).

The answer is the plan of the reply on its own (as parsed from ``[?]``). What of it fills the hole
depends on the hole:

- the whole plan ``[?]``: the answer replaces it;
- an unknown start (``[?, end, left, goal-R]``): the answer's known head and steps go in front,
  its own unknown or goal tail is dropped (the current plan already says how it ends);
- an unknown tail (``[forward, end, right, ?]``): the answer's steps and tail go at the end; its
  start becomes a step (``left`` → ``int-L, left``; ``forward`` adds nothing);
- a whole unknown segment (``[?, change-floor, …]``): the answer's first segment takes its place,
  and a later answer segment fills the next segment when that is unknown too.

The result is always a valid plan; an answer that adds nothing (``[?]``) leaves the plan as it is.
"""

from __future__ import annotations

from dialnav.plan.concepts import CHANGE_FLOOR, FORWARD, INT_L, INT_R, LEFT, RIGHT, UNKNOWN
from dialnav.plan.plan import Plan, Segment

__all__ = ["merge"]

_START_AS_STEP: dict[str, tuple[str, ...]] = {
    FORWARD: (),
    LEFT: (INT_L, LEFT),
    RIGHT: (INT_R, RIGHT),
    UNKNOWN: (),
}


def merge(current: Plan, answer: Plan) -> Plan:
    """Fill the first ``?`` of ``current`` with ``answer``; a complete plan is returned as is."""
    hole = current.first_unknown()
    if hole is None or answer.tokens == (UNKNOWN,):
        return current
    if current.tokens == (UNKNOWN,):
        return answer
    segments = list(current.segments)
    index = next(i for i, s in enumerate(segments) if s.offset <= hole < s.offset + len(s.tokens))
    seg = segments[index]
    first, *rest = answer.segments
    new: list[tuple[str, ...]] = [s.tokens for s in segments]
    if seg.is_unknown:
        new[index] = first.tokens
        if rest and index + 1 < len(new) and segments[index + 1].is_unknown:
            new[index + 1] = rest[0].tokens
    elif hole == seg.offset:
        new[index] = _fill_start(seg, first)
    else:
        new[index] = _fill_tail(seg, first)
        if rest and index == len(new) - 1:
            new.extend(s.tokens for s in rest)
    return Plan(_join(new))


def _fill_start(seg: Segment, answer: Segment) -> tuple[str, ...]:
    if answer.is_unknown:
        return seg.tokens
    known = answer.tokens[:-1]  # drop the answer's tail: the current plan knows how it ends
    if known == (UNKNOWN,) and not answer.steps:
        return seg.tokens
    return known + seg.tokens[1:]


def _fill_tail(seg: Segment, answer: Segment) -> tuple[str, ...]:
    if answer.is_unknown:
        return seg.tokens
    head = _START_AS_STEP.get(answer.start, (answer.start,))  # turn-around stays a step
    return seg.tokens[:-1] + head + answer.tokens[1:]


def _join(segments: list[tuple[str, ...]]) -> tuple[str, ...]:
    out: list[str] = []
    for i, toks in enumerate(segments):
        if i:
            out.append(CHANGE_FLOOR)
        out.extend(toks)
    return tuple(out)
