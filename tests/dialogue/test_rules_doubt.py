"""How sure the rule parser is of a reading: the doubt signal, and that it never changes a plan."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_doubt import Doubt
from dialnav.plan import Plan

PARSER = RuleParser()


@pytest.mark.parametrize(
    ("plan_in", "text", "doubt"),
    [
        # a reply opening with "right", read as a turn: often a discourse marker
        ("[?]", "right and then the second left", Doubt.OPENING_RIGHT),
        ("[?]", "right and take the hall on your left", Doubt.OPENING_RIGHT),
        # where the rules read the opening "right" as a discourse marker, they are sure
        ("[?]", "right, then take the second left", None),
        ("[?]", "right so turn around first", None),
        ("[?]", "right right so go to the end and turn left", None),
        # a turn said with a verb, a determiner or a count is sure
        ("[?]", "turn right and it's on your left", None),
        ("[?]", "go straight then take a right at the end", None),
        ("[?]", "go straight and the next right", None),
        ("[?]", "skip the first right and it's ahead", None),
        # a bare "right" later in the reply, read as a turn: as often a discourse marker
        ("[?]", "go straight then right at the end", Doubt.BARE_RIGHT),
        ("[?]", "go left from here, and right, at the end turn left", Doubt.BARE_RIGHT),
        ("[forward, ?]", "left then right and it's ahead", Doubt.BARE_RIGHT),
        # ... but not where it is no turn at all ("right in front", "if I remember right")
        ("[?]", "go straight and it's right in front of you", None),
        ("[?]", "go left and if I remember right it's on your left", None),
        # the reply takes something back
        ("[?]", "take a left, no sorry, a right", Doubt.CORRECTION),
        ("[?]", "go left, I mean go straight", Doubt.CORRECTION),
        ("[?]", "turn left, scratch that, go straight", Doubt.CORRECTION),
        # words, but nothing the rules could use
        ("[?]", "is it going to rain today", Doubt.NO_CHANGE),
        ("[forward, int-L, left, ?]", "the weather is nice", Doubt.NO_CHANGE),
        # plain directions are sure
        ("[?]", "go straight and it's the second door on your left", None),
        ("[forward, int-L, left, ?]", "then it is on the right", None),
        # nothing to read is not doubtful: no reading could change it
        ("[?]", "", None),
        ("[?]", "🙂 …", None),
    ],
)
def test_doubt_of_a_reading(plan_in: str, text: str, doubt: Doubt | None) -> None:
    assert PARSER.judge(Plan.parse(plan_in), text)[1] is doubt


def test_a_correction_outranks_a_bare_right() -> None:
    assert PARSER.judge(Plan.unknown(), "go left, no, right, then right at the end")[1] is (
        Doubt.CORRECTION
    )


def test_opening_right_outranks_a_correction() -> None:
    # both apply; the first in Doubt's order is named
    assert PARSER.judge(Plan.unknown(), "right and no wait the first left")[1] is (
        Doubt.OPENING_RIGHT
    )


_WORDS = [
    "right",
    "left",
    "so",
    "no",
    "sorry",
    "turn",
    "take",
    "the",
    "first",
    "second",
    "end",
    "hall",
    "go",
    "straight",
    "it's",
    "on",
    "your",
    ",",
    ".",
    "i",
    "mean",
    "around",
    "elevator",
    "floor",
    "🙂",
    "\x00",
]


@settings(max_examples=200, deadline=None)
@given(
    text=st.lists(
        st.sampled_from(_WORDS),
        max_size=14,
    ).map(" ".join),
    plan_in=st.sampled_from(["[?]", "[forward, int-L, left, ?]", "[?, goal-R]"]),
)
def test_judging_never_changes_the_plan(text: str, plan_in: str) -> None:
    plan = Plan.parse(plan_in)
    result, doubt = PARSER.judge(plan, text)
    assert result == PARSER.parse(plan, text)
    assert doubt is None or isinstance(doubt, Doubt)
