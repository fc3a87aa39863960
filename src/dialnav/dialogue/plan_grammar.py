"""The plan grammar (SPEC §2) as an incremental state machine, for constrained decoding.

:func:`dialnav.plan.validate` checks a whole plan; a decoder writing a plan one concept at a time
needs the other view: after this prefix, which concepts may come next so that the plan can still
be finished? :func:`allowed_next` answers that (same grammar, read left to right), so greedy
decoding with every other concept masked always ends in a valid :class:`~dialnav.plan.Plan`.

States inside one segment (``head step* tail``, or the whole segment ``?``)::

    START   nothing of the segment yet          → ? | start direction
    OPEN    head ? (may also be the whole ``?``) → end | change-floor | step | goal
    HEAD    head is a start direction           → step | tail
    STEPS   after ≥ 1 complete step             → step | tail
    PAIR    after an intersection               → a direction it pairs with (SPEC §3)
    DONE    after the tail (or a lone ``?``)    → end | change-floor
"""

from __future__ import annotations

from collections.abc import Sequence
from enum import Enum

from dialnav.errors import PlanError
from dialnav.plan import (
    CHANGE_FLOOR,
    DIRECTIONS,
    GOALS,
    INTERSECTIONS,
    PAIRS,
    START_DIRECTIONS,
    TURN_AROUND,
    UNKNOWN,
)

__all__ = ["END_OF_PLAN", "GrammarState", "advance", "allowed_next", "state_of"]

# The pseudo-token that ends a plan (a decoder's EOS).
END_OF_PLAN = "<eos>"


class GrammarState(Enum):
    """Where a plan prefix stands inside its last segment (see the module docstring)."""

    START = "start"
    OPEN = "open"
    HEAD = "head"
    STEPS = "steps"
    PAIR = "pair"
    DONE = "done"


# Fewest tokens that still finish a plan from each state (0: it may end here).
_TO_FINISH = {
    GrammarState.START: 1,
    GrammarState.OPEN: 0,
    GrammarState.HEAD: 1,
    GrammarState.STEPS: 1,
    GrammarState.PAIR: 2,
    GrammarState.DONE: 0,
}
_STEP_STARTS = (*INTERSECTIONS, TURN_AROUND)


def _successors(state: GrammarState, last: str | None) -> dict[str, GrammarState]:
    """Token → state after it, for every token the grammar allows after ``state``."""
    if state is GrammarState.START:
        return {UNKNOWN: GrammarState.OPEN} | dict.fromkeys(START_DIRECTIONS, GrammarState.HEAD)
    if state is GrammarState.PAIR:
        return {d: GrammarState.STEPS for d in DIRECTIONS if (last, d) in PAIRS}
    if state is GrammarState.DONE:
        return {CHANGE_FLOOR: GrammarState.START}
    steps = dict.fromkeys(INTERSECTIONS, GrammarState.PAIR) | {TURN_AROUND: GrammarState.STEPS}
    tails = dict.fromkeys(GOALS, GrammarState.DONE)
    if state is GrammarState.OPEN:  # [?, ?] says nothing: a ? head takes no ? tail at once
        return {CHANGE_FLOOR: GrammarState.START} | steps | tails
    return steps | tails | {UNKNOWN: GrammarState.DONE}


def advance(state: GrammarState, last: str | None, token: str) -> GrammarState:
    """The state after ``token`` (``last`` is the token before it); :class:`PlanError` if barred."""
    nxt = _successors(state, last).get(token)
    if nxt is None:
        raise PlanError(f"{token!r} cannot follow {last!r} in a plan", token=token)
    return nxt


def state_of(prefix: Sequence[str]) -> GrammarState:
    """The state after the plan prefix ``prefix`` (:class:`PlanError` if it is no prefix)."""
    state, last = GrammarState.START, None
    for i, token in enumerate(prefix):
        try:
            state = advance(state, last, token)
        except PlanError as err:
            raise PlanError(f"position {i}: {err}", position=i, token=token) from None
        last = token
    return state


def allowed_next(prefix: Sequence[str], room: int) -> tuple[str, ...]:
    """Tokens (or :data:`END_OF_PLAN`) that may follow ``prefix`` with ``room`` tokens left.

    A token is offered only if the plan can still be finished within ``room`` tokens after it,
    so decoding under a length limit always ends in a valid plan; ``room`` counts this token.
    """
    state = state_of(prefix)
    last = prefix[-1] if prefix else None
    options = [tok for tok, nxt in _successors(state, last).items() if 1 + _TO_FINISH[nxt] <= room]
    if _TO_FINISH[state] == 0:
        options.append(END_OF_PLAN)
    return tuple(options)
