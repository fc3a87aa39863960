"""Misheard glue words of a route phrase: repaired between the words that make them fit."""

from __future__ import annotations

import pytest

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_asr import repair
from dialnav.dialogue.rules_glue import glue
from dialnav.plan import Plan


@pytest.mark.parametrize(
    ("heard", "meant"),
    [
        ("head after the right", "head to the right"),
        ("go around the bend tired your left", "go around the bend to your left"),
        ("right after the elevator", "right after the elevator"),  # no side follows: kept
        ("turn around these corner", "turn around the corner"),
        ("it's on a left", "it's on the left"),
        ("make a left", "make a left"),
        ("stop at for t", "stop at the t"),
        ("walk until the hit the wall", "walk until you hit the wall"),
        ("take the turn", "take the turn"),
        ("so of the hallway around", "so follow the hallway around"),
        ("the end of the hallway", "the end of the hallway"),
        ("go the curve", "follow the curve"),
        ("go the other way", "go the other way"),
        ("left no are right", "left no sorry right"),
        ("ignore at", "ignore it"),
        ("do an out face", "do an about face"),
        ("get out face left", "get out face left"),
        ("make a u turned", "make a u turn"),
        ("the seconds right", "the second right"),
        ("follow it for bends", "follow it where it bends"),
        ("the place in my new left", "the place is on your left"),
        ("where the bends", "where it bends"),
        ("then it be on the left", "then itll be on the left"),
        ("as far as or know", "as far as i know"),
    ],
)
def test_repair_glue(heard: str, meant: str) -> None:
    assert " ".join(repair(heard.split())) == meant


@pytest.mark.parametrize(
    ("w", "prev", "nxt", "after"),
    [("the", "on", "left", "|"), ("after", "it", "that", "|"), ("of", "end", "the", "hall")],
)
def test_glue_leaves_other_words(w: str, prev: str, nxt: str, after: str) -> None:
    assert glue(w, prev, nxt, after) is None


@pytest.mark.parametrize(
    ("plan_in", "text", "plan"),
    [
        ("[?]", "head after the right and it's on a left", "[right, goal-L]"),
        ("[?]", "you're going to round the corner to the left", "[?, elbow, left, ?]"),
        ("[?]", "make a right and follow the hall around the light", "[right, elbow, right, ?]"),
        (
            "[?]",
            "go down the hall and then so of the hallway around",
            "[forward, elbow, either, ?]",
        ),
        (
            "[forward, int-L, left, goal-L]",
            "you're facing the wrong way turn around first",
            "[turn-around, int-L, left, goal-L]",
        ),
        (
            "[forward, int-L, left, goal-L]",
            "turn around first",
            "[turn-around, int-L, left, goal-L]",
        ),
    ],
)
def test_parse_with_glue(plan_in: str, text: str, plan: str) -> None:
    assert str(RuleParser().parse(Plan.parse(plan_in), text).plan) == plan
