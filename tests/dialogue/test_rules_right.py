"""An opening "right": agreement with the question, or the first turn of the route."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_right import opening_acknowledgement
from dialnav.plan import Plan

PARSER = RuleParser()


@pytest.mark.parametrize(
    ("plan_in", "text", "plan"),
    [
        # a hesitation or connective after it: agreement
        ("[?]", "right so turn around and it's on the left", "[turn-around, goal-L]"),
        ("[?]", "right, right, so go to the end and turn left", "[forward, end, left, ?]"),
        ("[?]", "rite um take the second left", "[forward, int-L, forward, int-L, left, ?]"),
        ("[?]", "right okay reverse direction", "[turn-around, ?]"),
        # an aside or a clause with its own subject
        ("[?]", "right, I've never been to that room", "[?]"),
        (
            "[?]",
            "right I'm not sure which way you face but at the end go left",
            "[?, end, left, ?]",
        ),
        ("[forward, ?]", "right the office is on your left", "[forward, goal-L]"),
        # "and (then)" before a clause with a subject, a place or a hesitation
        ("[forward, ?]", "right and then it's on the left", "[forward, goal-L]"),
        ("[left, ?]", "right and when you reach the end go left", "[left, end, left, ?]"),
        (
            "[turn-around, ?]",
            "right and then at the corner go left",
            "[turn-around, elbow, left, ?]",
        ),
        # a turn of its own right after it
        ("[?]", "right turn around first", "[turn-around, ?]"),
        # still a turn: a verb, a place or a next step follows
        ("[?]", "right and take the hall on your left", "[right, int-L, left, ?]"),
        ("[?]", "right at the end, then left", "[?, end, left, ?]"),
        ("[?]", "right", "[right, ?]"),
        # a hesitation before it does not make it a turn
        ("[forward, ?]", "oh right and it's there on the left", "[forward, goal-L]"),
        ("[forward, ?]", "so right and probably it's ahead of you", "[forward, goal-F]"),
        # a subject of its own after it, also after "and"
        ("[forward, ?]", "right and the power lab is on your right", "[forward, goal-R]"),
        ("[forward, ?]", "right it's the double doors ahead", "[forward, goal-F]"),
        # the route then sets off straight of its own: agreement
        ("[?, end, left, goal-R]", "right right carry on straight", "[forward, end, left, goal-R]"),
        (
            "[?, int-L, left, goal-L]",
            "right and from here like walk straight about fifty steps",
            "[forward, int-L, left, goal-L]",
        ),
        # ... but not where a side comes first ("right and take the hall on your left, go straight")
        ("[?]", "right and take the hall on your left, go straight", "[right, int-L, left, ?]"),
    ],
)
def test_opening_right(plan_in: str, text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.parse(plan_in), text).plan) == plan


@pytest.mark.parametrize(
    ("words", "skipped"),
    [
        ("right so go", 1),
        ("right | right | so go", 3),
        ("write and then its there", 1),
        ("right", 0),
        ("right right", 0),
        ("go right so", 0),
        ("right and take a left", 0),
        ("oh right | and its there", 2),
        ("so right the room is here", 2),
        ("right walk straight", 1),
        ("", 0),
    ],
)
def test_opening_acknowledgement_counts_the_words_it_drops(words: str, skipped: int) -> None:
    assert opening_acknowledgement(words.split()) == skipped


@given(st.lists(st.sampled_from(["right", "rite", "|", "so", "and", "then", "its", "take", "i"])))
def test_opening_acknowledgement_drops_only_opening_rights(raw: list[str]) -> None:
    n = opening_acknowledgement(raw)
    assert 0 <= n <= len(raw)
    assert all(w in {"right", "rite", "|", "so"} for w in raw[:n])  # (and hesitations before)
    assert n == 0 or raw[n - 1] in {"right", "rite"}
