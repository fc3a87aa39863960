"""RuleParser: the brief's and SPEC's examples as a table, follow-on context, and properties."""

from __future__ import annotations

import logging

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.check import check_parser
from dialnav.plan import Category, Plan, follow_up

PARSER = RuleParser()

FIRST_TURN = [
    # start directions
    ("go straight", "[forward, ?]"),
    ("head down the hall", "[forward, ?]"),
    ("turn around", "[turn-around, ?]"),
    ("make a u-turn", "[turn-around, ?]"),
    ("go back the way you came", "[turn-around, ?]"),
    ("turn left out of here", "[left, ?]"),
    ("do a one eighty", "[turn-around, ?]"),
    ("do the one eighty, take the first right", "[turn-around, int-R, right, ?]"),
    ("back the other way, at the t take a right", "[turn-around, end, right, ?]"),
    ("go take an elevator to the fifth floor", "[?, change-floor, ?]"),  # a bare "go": no route
    ("go straight, you'll pass a couple of couches on the left side", "[forward, ?]"),  # landmark
    (
        "go straight, you'll pass two corridors on your left",
        "[forward, int-L, forward, int-L, forward, ?]",
    ),
    ("the biology office is across from the shredder", "[?]"),
    ("I'm not sure where it is, someone upstairs might know", "[?]"),
    ("is it going to rain today", "[?]"),
    ("to get to the elevator, head left, it bends, go with it", "[left, elbow, either, ?]"),
    ("get to the ground floor, stepping off, turn left", "[?, change-floor, left, ?]"),
    ("going down to level two, when you get out turn left", "[?, change-floor, left, ?]"),
    ("head downstairs to the third, when you get out take a left", "[?, change-floor, left, ?]"),
    # intersections and turns
    ("yeah go straight and then make a right", "[forward, int-R, right, ?]"),
    ("turn right at the end of the hall", "[?, end, right, ?]"),
    ("at the end of the hall turn right", "[?, end, right, ?]"),
    (  # a place passed ("keep going straight") is not the place of the next turn
        "at the first hall on your right, keep going straight, take the next right, on the left",
        "[?, int-R, forward, int-R, right, goal-L]",
    ),
    ("at the first right opening carry on, it's on your left", "[?, int-R, forward, goal-L]"),
    ("look right and there's the elevator, take it up to three", "[?, goal-R, change-floor, ?]"),
    (
        "when there's a passage going left turn into it, it's on your left",
        "[?, int-L, left, goal-L]",
    ),
    ("turn left at the end of the aisle take the first left", "[?, end, left, int-L, left, ?]"),
    (  # a place said as a time ("when you come to …") belongs to the turn right after it
        "go straight, when you come to the end swing left, when you come to the end, swing right",
        "[forward, end, left, end, right, ?]",
    ),
    ("go straight, it's in front of you, somewhere around the donation box", "[forward, goal-F]"),
    ("go left, and right, skip the first right", "[left, int-R, forward, ?]"),  # "and right,"
    ("take a left, no, the other way, right", "[right, ?]"),
    (
        "it's the second room on the right, there's a cork board full of flyers on your left",
        "[?, goal-R]",
    ),
    ("go straight and at the end of the hall turn right", "[forward, end, right, ?]"),
    ("take the second left", "[forward, int-L, forward, int-L, left, ?]"),
    ("pass two hallways on your right", "[forward, int-R, forward, int-R, forward, ?]"),
    ("go around the corner", "[forward, elbow, either, ?]"),
    ("go down the hall, the hallway bends left", "[forward, elbow, left, ?]"),
    ("go straight, at the T go left", "[forward, end, left, ?]"),
    (
        "go straight, skip the first right and take the second",
        "[forward, int-R, forward, int-R, right, ?]",
    ),
    # counting drives on (SPEC §2: "take the second left" → [forward, int-L, forward, …])
    ("turn left at the second hallway", "[forward, int-L, forward, int-L, left, ?]"),
    # goals
    ("go straight and it's the third door on your right", "[forward, goal-R]"),
    ("it's the third door on your right", "[?, goal-R]"),
    ("go straight, it's right in front of you", "[forward, goal-F]"),
    ("go straight to the end of the hall", "[forward, goal-F]"),
    ("turn left and it's at the end", "[left, goal-F]"),
    ("turn right then stop", "[right, goal-F]"),
    # elevators
    ("take the elevator up to three", "[?, change-floor, ?]"),
    (
        "the elevator is down the hall on the left, take it to 2, then go right, "
        "it's the third office on your left",
        "[forward, goal-L, change-floor, right, goal-L]",
    ),
    ("go up the stairs and when you get off turn right", "[?, change-floor, right, ?]"),
    # self-corrections, partial knowledge, nothing usable
    ("turn left, no sorry, right, and it's on your left", "[right, goal-L]"),
    ("take a right, no wait, a left", "[left, ?]"),
    ("go straight, turn left at the end, after that I'm not sure", "[forward, end, left, ?]"),
    ("go to the end of the hall and then I don't know", "[forward, ?]"),
    ("I don't know", "[?]"),
    ("the cafeteria has great tacos", "[?]"),
    ("", "[?]"),
    # homophones and speech-recogniser output
    ("go straight and make a write at the end its on your lift", "[forward, end, right, goal-L]"),
    ("turn rite then take the first lift", "[right, int-L, left, ?]"),
    ("take the lift to the second floor", "[?, change-floor, ?]"),
    ("pass to hallways on your left", "[forward, int-L, forward, int-L, forward, ?]"),
    ("uh <pause .5> turn um left <disfl> at the end", "[?, end, left, ?]"),
    ("GO STRAIGHT!!! TURN LEFT AT THE END", "[forward, end, left, ?]"),
    # "right" as an intensifier or a discourse marker, not a direction
    ("it's right there at the end of the hall", "[?, goal-F]"),
    ("go left and it's right at the end", "[left, goal-F]"),
    ("right, so take a left", "[left, ?]"),
    ("go straight, if I remember right it's on the left", "[forward, goal-L]"),
    # passing a branch at a place, landmarks, the end said many ways
    ("at the first hallway on your left keep going straight", "[?, int-L, forward, ?]"),
    (
        "go straight, don't turn at the first right, it's on your left",
        "[forward, int-R, forward, goal-L]",
    ),
    ("go straight, there's a fountain on your left, then turn right", "[forward, int-R, right, ?]"),
    ("walk until you hit the wall and go left", "[forward, end, left, ?]"),
    ("go as far as you can, then right", "[forward, end, right, ?]"),
    ("the hallway swings left, follow it around", "[?, elbow, left, ?]"),
    ("I don't know how to get to the lab", "[?]"),
    # one ride, however it is said
    (
        "go up to level 3, you'll go by a bench, off the elevator head left",
        "[?, change-floor, left, ?]",
    ),
    ("the teacher laughed at an old guitar", "[?]"),
]


@pytest.mark.parametrize(("text", "plan"), FIRST_TURN)
def test_first_turn(text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.unknown(), text).plan) == plan


FOLLOW_ON = [
    (
        "[?, end, left, goal-R]",
        "think you might have to turn around",
        "[turn-around, end, left, goal-R]",
    ),
    ("[?, end, left, goal-R]", "just go straight", "[forward, end, left, goal-R]"),
    ("[forward, end, right, ?]", "then it's on your left", "[forward, end, right, goal-L]"),
    ("[forward, end, right, ?]", "take the first left", "[forward, end, right, int-L, left, ?]"),
    (
        "[?, change-floor, right, goal-L]",
        "it's down the hall on the left",
        "[forward, goal-L, change-floor, right, goal-L]",
    ),
    (
        "[forward, goal-L, change-floor, ?]",
        "when you get off go left, it's on the right",
        "[forward, goal-L, change-floor, left, goal-R]",
    ),
    (
        "[?, int-R, right, goal-L]",
        "go straight, take the first right and it's on the left",  # restates the route
        "[forward, int-R, right, goal-L]",
    ),
    (
        "[?, int-L, left, goal-F]",
        "head right and take the next left",  # may add a step: merged as it is
        "[right, int-L, left, int-L, left, goal-F]",
    ),
    ("[forward, end, left, ?]", "what?", "[forward, end, left, ?]"),
    ("[forward, end, left, goal-F]", "turn around", "[forward, end, left, goal-F]"),
    # corrections change the step they name, with or without a hole left
    (
        "[forward, end, left, goal-F]",
        "sorry, turn around first",
        "[turn-around, end, left, goal-F]",
    ),
    (
        "[forward, end, right, goal-R]",
        "my mistake, at the end it's a left",
        "[forward, end, left, goal-R]",
    ),
    (
        "[forward, end, right, goal-R]",
        "actually it's on the left, not the right",
        "[forward, end, right, goal-L]",
    ),
    (
        "[forward, end, left, ?]",
        "I said left at the end, I meant right",
        "[forward, end, right, ?]",
    ),
    (
        "[right, int-L, left, goal-L]",
        "wait, go left first, not right",
        "[left, int-L, left, goal-L]",
    ),
    (  # no hole left, so "sorry" is enough; the start is the first thing
        "[right, int-L, left, goal-L]",
        "sorry, you set off to the left, not the right",
        "[left, int-L, left, goal-L]",
    ),
    (
        "[forward, end, left, goal-R]",
        "hold on, you need to turn around first",
        "[turn-around, end, left, goal-R]",
    ),
    (  # a hole is left: "sorry … turn around first" alone is a correction
        "[forward, end, left, ?]",
        "sorry, turn around first, the rest is the same",
        "[turn-around, end, left, ?]",
    ),
    (
        "[forward, end, right, goal-L]",
        "I got that wrong, at the T it's left, not right",
        "[forward, end, left, goal-L]",
    ),
    (  # "not" misheard as "at"
        "[turn-around, elbow, either, goal-L]",
        "sorry I was wrong, the room is on the right at on the left",
        "[turn-around, elbow, either, goal-R]",
    ),
    (
        "[right, elbow, right, ?]",
        "right, it's the second room on the right",
        "[right, elbow, right, goal-R]",
    ),
    ("[forward, ?]", "right, next, at the end turn left", "[forward, end, left, ?]"),  # discourse
    ("[right, elbow, either, ?]", "right, will be on the left", "[right, elbow, either, goal-L]"),
    (  # "when you step out" says when: the new floor's start is what follows
        "[left, end, left, goal-F, change-floor, ?]",
        "when you step out, turn back around, and it's on your left",
        "[left, end, left, goal-F, change-floor, turn-around, goal-L]",
    ),
    (  # an answer that opens with "sorry" fills the hole
        "[forward, ?]",
        "sorry, then take the first right and it's on the left",
        "[forward, int-R, right, goal-L]",
    ),
]


@pytest.mark.parametrize(("plan_in", "text", "plan"), FOLLOW_ON)
def test_follow_on_fills_the_first_hole(plan_in: str, text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.parse(plan_in), text).plan) == plan


def test_result_carries_category_and_relevant_question() -> None:
    result = PARSER.parse(Plan.unknown(), "go straight and turn left at the end")
    assert result.category is Category.NEED_LAST
    assert result.question == "What do I do after turning left at the end of the hallway?"
    assert result.question == follow_up(result.plan)


def test_long_text_is_truncated_with_a_warning(caplog: pytest.LogCaptureFixture) -> None:
    text = "turn left " + "and keep going " * 100 + "and it's on your right"
    with caplog.at_level(logging.WARNING, logger="dialnav.dialogue"):
        plan = PARSER.parse(Plan.unknown(), text).plan
    assert str(plan) == "[left, ?]"  # the goal lies past token 200
    assert "200 tokens" in caplog.text


def test_rule_parser_conforms() -> None:
    check_parser(PARSER)


_VOCABULARY = (
    "go turn left right straight around the end of hall at take second first third door on your "
    "it's elevator up to stairs no sorry not sure then and pass two hallways corner bends T lift "
    "write for too u-turn back way came get off <pause> . , ! ? 🙂 \x00"
)
_WORDS = st.sampled_from(_VOCABULARY.split(" "))


@settings(max_examples=300, deadline=None)
@given(
    words=st.lists(_WORDS, max_size=40),
    plan_in=st.sampled_from(
        [
            "[?]",
            "[?, end, left, goal-R]",
            "[forward, ?]",
            "[?, change-floor, ?]",
            "[forward, goal-L, change-floor, ?]",
            "[?, change-floor, right, goal-L]",
        ]
    ),
)
def test_route_word_salad_always_gives_a_valid_plan(words: list[str], plan_in: str) -> None:
    current = Plan.parse(plan_in)
    result = PARSER.parse(current, " ".join(words))
    assert isinstance(result.plan, Plan)  # valid by construction: Plan validates itself
    assert result.question == follow_up(result.plan)
    if current.is_complete:
        assert result.plan == current


@settings(max_examples=200, deadline=None)
@given(text=st.text(max_size=300))
def test_arbitrary_text_never_crashes(text: str) -> None:
    result = PARSER.parse(Plan.unknown(), text)
    assert result.category == Category(result.category)


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        ("a stranger counted the ends twice", "[?]"),  # a hallway has one end
        ("go straight, it's at the ends", "[forward, goal-F]"),
        ("the hall bends right, follow it around", "[?, elbow, right, ?]"),
        ("the hall bends right, follow it where it bends", "[?, elbow, right, elbow, either, ?]"),
        ("hook a left turn around, it's on the right", "[left, turn-around, goal-R]"),
        (
            "head forward, skip the first left on your left is the room",
            "[forward, int-L, forward, goal-L]",
        ),
        (
            "go past the opening on your right is the door straight ahead",
            "[forward, int-R, forward, goal-F]",
        ),
    ],
)
def test_unpunctuated_phrasing(text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.unknown(), text).plan) == plan
