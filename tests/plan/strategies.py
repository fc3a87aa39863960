"""Hypothesis strategies that build valid plans by construction from the grammar."""

from __future__ import annotations

from hypothesis import strategies as st

from dialnav.plan import CHANGE_FLOOR, GOALS, PAIRS, START_DIRECTIONS, TURN_AROUND, UNKNOWN

steps = st.one_of(st.sampled_from(sorted(PAIRS)), st.just((TURN_AROUND,)))


@st.composite
def segments(draw: st.DrawFn) -> tuple[str, ...]:
    """One valid segment: whole ``?``, or head + steps + tail."""
    if draw(st.integers(0, 9)) == 0:
        return (UNKNOWN,)
    head = draw(st.sampled_from((*START_DIRECTIONS, UNKNOWN)))
    body = tuple(tok for step in draw(st.lists(steps, max_size=5)) for tok in step)
    tail = draw(st.sampled_from((*GOALS, UNKNOWN)))
    if head == UNKNOWN and tail == UNKNOWN and not body:
        tail = GOALS[0]
    return (head, *body, tail)


@st.composite
def plans(draw: st.DrawFn) -> tuple[str, ...]:
    """A valid plan of one to three segments."""
    segs = draw(st.lists(segments(), min_size=1, max_size=3))
    out: list[str] = []
    for i, seg in enumerate(segs):
        if i:
            out.append(CHANGE_FLOOR)
        out.extend(seg)
    return tuple(out)
