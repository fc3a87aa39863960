"""RuleParser: small words a speech recogniser dropped (``rules_dropped``) or heard as others
("northern the right"), and the look-alikes that must keep their reading."""

from __future__ import annotations

import pytest

from dialnav.dialogue import RuleParser
from dialnav.plan import Plan

PARSER = RuleParser()

HEARD = [
    (
        "go straight and take the third corridor your right then it's on your left",
        "[forward, int-R, forward, int-R, forward, int-R, right, goal-L]",
    ),
    ("go around the corner to left and it's right front of you", "[forward, elbow, left, goal-F]"),
    ("follow this all way down and go left", "[forward, end, left, ?]"),
    ("take it the end and make a left", "[?, end, left, ?]"),
    ("take a right and keep following around, it's on your left", "[right, elbow, either, goal-L]"),
    ("ton around, the walkway curve right, go with it", "[turn-around, elbow, right, ?]"),
    ("make a u ton and it's the door on right", "[turn-around, goal-R]"),
    ("you're going to takes the next right", "[forward, int-R, right, ?]"),
    ("go straight and you'll run straight it", "[forward, goal-F]"),
    ("take the elevator up to three, off that elevator go left", "[?, change-floor, left, ?]"),
    ("go left and that's as far as know", "[left, ?]"),
    ("where the hallway meet turn left", "[?, int-L, left, ?]"),
    ("skip the first on left and it's on your right", "[forward, int-L, forward, goal-R]"),
    ("go right then branch to the left", "[right, int-L, left, ?]"),
    ("when you run of hallway go right", "[?, end, right, ?]"),
    ("the walkway swings alright, follow it around", "[?, elbow, right, ?]"),
    (
        "follow the hallway around to the left, it will be northern the right",
        "[forward, elbow, left, goal-R]",
    ),
    ("about a's, after that take the next right", "[turn-around, int-R, right, ?]"),
    ("go straight, then it's the first office true your left", "[forward, goal-L]"),
    ("go straight, it's the fourth room always the right", "[forward, goal-R]"),
    (
        "turn left, you'll go despite the printer, it will be right handed front of you",
        "[left, goal-F]",
    ),
    ("follow it around the corner drop the right", "[forward, elbow, right, ?]"),
    ("i a's right and go, after that take the next left", "[right, int-L, left, ?]"),
    (
        "take a left and pass the lift side hallway, it's on your right",
        "[left, int-L, forward, goal-R]",
    ),
]

KEPT = [
    ("turn right in front of the lab, it's on your left", "[right, goal-L]"),
    ("go straight, the hallways on your left are closed, it's on your right", "[forward, goal-R]"),
    ("go down the hall swing left and it's on your right", "[forward, int-L, left, goal-R]"),
    (
        "take the lift to four, out of the lift turn around, it's on your right",
        "[?, change-floor, turn-around, goal-R]",
    ),
    ("it's about as far as the kitchen, on your left", "[?, goal-L]"),
    ("go straight and enter room 120, it's on your left", "[forward, goal-L]"),
]


@pytest.mark.parametrize(("text", "plan"), HEARD + KEPT)
def test_dropped_words(text: str, plan: str) -> None:
    assert PARSER.parse(Plan.unknown(), text).plan == Plan.parse(plan)
