"""RuleParser: route directions as Whisper heard them (the thirteenth session's misheard small
words and inserted words, ``rules_glue`` and ``rules_asr``), with the readings a near miss keeps.

The sentences are written for these tests in the manner of the recogniser's errors; none is taken
from a corpus.
"""

from __future__ import annotations

import pytest

from dialnav.dialogue import RuleParser
from dialnav.plan import Plan

PARSER = RuleParser()

HEARD = [
    # "on" heard as more/normal/under/in, or dropped
    ("go past the hall on your left and it's more your right", "[forward, int-L, forward, goal-R]"),
    (
        "go past the hall normal your left and it's under the right",
        "[forward, int-L, forward, goal-R]",
    ),
    ("take the first walkway in your right", "[forward, int-R, right, ?]"),
    ("the room is your right", "[?, goal-R]"),
    ("go straight and the place is right and front of you", "[forward, goal-F]"),
    # small words of a correction or a phrase
    ("go left scratch have right and it's on the left", "[right, goal-L]"),
    ("go right no our left and it's on your right", "[left, goal-R]"),
    (
        "take the first left i know right from there you'll see it",
        "[forward, int-R, right, goal-F]",
    ),
    ("please about is then take a right", "[turn-around, int-R, right, ?]"),
    ("you'll do a one a d next take the first left", "[turn-around, int-L, left, ?]"),
    (
        "you're to pass two walkways on the right and it's on the left",
        "[forward, int-R, forward, int-R, forward, goal-L]",
    ),
    (
        "walk down the hall after the take the second opening on your left",
        "[forward, int-L, forward, int-L, left, ?]",
    ),
    ("go a the first right and it's on the left", "[forward, int-R, forward, goal-L]"),
    ("go alter the way down then turn left", "[forward, end, left, ?]"),
    ("once you're go the elevator go right", "[?, change-floor, right, ?]"),
    ("go up to or five", "[?, change-floor, ?]"),
    (
        "go the under direction and follow the corridor around to the right",
        "[turn-around, elbow, right, ?]",
    ),
    # route words spread over several words
    ("go down the car reward and turn left at the end or section", "[forward, int-L, left, ?]"),
    ("walk down the hall and at the men and turn left", "[forward, end, left, ?]"),
    ("turn left right away then at the dead and go ahead and turn right", "[left, end, right, ?]"),
    ("go to the far and then go right", "[forward, end, right, ?]"),
    ("and after the tea you should take a right", "[?, end, right, ?]"),
    ("the hall turns just it then it's on the left", "[?, elbow, either, goal-L]"),
    ("make a view turn and it's on your right", "[turn-around, goal-R]"),
    ("go ahead and be right and then it's on your left", "[right, goal-L]"),
    # words the recogniser inserted
    ("skip the first going left and it's on the right", "[forward, int-L, forward, goal-R]"),
]

KEPT = [  # near misses: the reading a repair must not change
    ("it'll be right there", "[?, goal-F]"),
    ("wherever you are at the left turn keep going straight", "[?, int-L, forward, ?]"),
    ("start off going left", "[left, ?]"),
    ("first going right", "[right, ?]"),
    ("next it's right in front of you", "[?, goal-F]"),
    ("go right sorry make that left and it's on your right", "[left, goal-R]"),
    (
        "when you see a hallway on the right go past it next it's on your left",
        "[?, int-R, forward, goal-L]",
    ),
    (
        "then the hall bends it around to the right and it's on your left",
        "[?, elbow, right, goal-L]",
    ),
    ("go forward and take a right next it'll be to right", "[forward, int-R, right, goal-R]"),
    ("take a left and it's the second aisle it on your left", "[left, goal-L]"),
]


@pytest.mark.parametrize(("text", "plan"), HEARD + KEPT)
def test_heard(text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.unknown(), text).plan) == plan
