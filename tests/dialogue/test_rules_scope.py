"""How far a word reaches: a correction's markers, a copula's "right", a hedge's "right".

Three mechanisms that decide which words a route word belongs to, each a source of spurious or
lost steps on speakers the rules were not written on:

- markers said *after* a correction's new word ("turn right, no, left, sorry, at the end") belong
  to the correction, so the phrase the correction was said in ("turn … at the end") stays whole;
- a "right" after a copula and before a clause break is an intensifier ("it'll be right, and in
  front of you"), not a turn;
- "remember right" is the idiom wherever it is said ("and I remember right, …", "if I right").
"""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_normalize import normalize
from dialnav.plan import Plan

PARSER = RuleParser()
_OTHER = {"left": "right", "right": "left"}


def _read(text: str, plan_in: str = "[?]") -> str:
    return str(PARSER.parse(Plan.parse(plan_in), text).plan)


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        ("then turn right, no, left, sorry at the end of the hall", "[?, end, left, ?]"),
        (
            "turn left no right sorry at the second intersection",
            "[forward, int-R, forward, int-R, right, ?]",
        ),
        ("go to your left, no, right, sorry. turn left at the end", "[right, end, left, ?]"),
        # the markers go, a clause break after them stays
        ("turn right no left sorry and it's on your right", "[left, goal-R]"),
        # "I (mean)" between two sides corrects the first
        ("go straight and it's the third room on the right i left", "[forward, goal-L]"),
        # a plural side survives the correction
        (
            "don't take the first three left no sorry rights",
            "[forward, int-R, forward, int-R, forward, int-R, forward, ?]",
        ),
    ],
)
def test_markers_after_a_correction_stay_in_it(text: str, plan: str) -> None:
    assert _read(text) == plan


@given(
    side=st.sampled_from(["left", "right"]),
    marker=st.sampled_from(["no", "sorry", "wait", "no sorry", "oops", "i mean"]),
    after=st.sampled_from(["sorry", "oops", ""]),
    comma=st.sampled_from([",", ""]),  # (not after the last marker: "sorry, at the t" is
    # as often the start of a new instruction, "at the t, take a right")
    place=st.sampled_from(
        [
            ("at the end of the hall", "end, {side}"),
            ("at the t", "end, {side}"),
            ("at the next intersection", "int-{s}, {side}"),
        ]
    ),
)
def test_a_corrected_turn_keeps_its_place(
    side: str, marker: str, after: str, comma: str, place: tuple[str, str]
) -> None:
    # "turn <wrong>, <marker>, <side>, <after> <place>" reads as "turn <side> <place>"
    words, steps = place
    said = f"go straight and turn {_OTHER[side]}{comma} {marker}{comma} {side}"
    said += f"{comma} {after} {words}" if after else f" {words}"
    expected = f"[forward, {steps.format(side=side, s=side[0].upper())}, ?]"
    assert _read(said) == expected == _read(f"go straight and turn {side} {words}")


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        (
            "turn left at the first aisle then it'll be right and in front of you",
            "[?, int-L, left, goal-F]",
        ),
        ("hook a right and it is right and in front of you", "[right, goal-F]"),
        ("the room is right, in front of you", "[?, goal-F]"),
        # a side said after the copula is still the goal's side, and "it's right, not left" a side
        ("go straight and it's on the right", "[forward, goal-R]"),
        ("go left and then right", "[left, int-R, right, ?]"),
    ],
)
def test_a_copulas_right_before_a_break_is_an_intensifier(text: str, plan: str) -> None:
    assert _read(text) == plan


@pytest.mark.parametrize(
    "hedge",
    [
        "if i remember right",
        "if i my remember right",
        "and i remember right",
        "i've remember right",
        "if i right",
        "if i recall right",
        "if i remember correctly",
    ],
)
@pytest.mark.parametrize(
    ("route", "goal", "plan"),
    [
        ("go straight", "it's on the left", "[forward, goal-L]"),
        ("turn around", "it's the third door on your right", "[turn-around, goal-R]"),
        ("take the first left", "you'll see it in front of you", "[forward, int-L, left, goal-F]"),
    ],
)
def test_remember_right_is_no_turn(hedge: str, route: str, goal: str, plan: str) -> None:
    assert "right" not in normalize(hedge).split() or "remember" in normalize(hedge)
    assert _read(f"{route} and {hedge} {goal}") == plan


@pytest.mark.parametrize(
    ("plan_in", "text", "plan"),
    [
        # "S at the end, not S'": the end's turn, also where "it's S at the end" reads as a goal
        (
            "[right, elbow, either, end, right, goal-L]",
            "sorry, it's left at the end, not right",
            "[right, elbow, either, end, left, goal-L]",
        ),
        (
            "[forward, int-R, forward, goal-F, change-floor, forward, end, right, goal-F]",
            "wait sorry it's left at the end not right then the rest stays",
            "[forward, int-R, forward, goal-F, change-floor, forward, end, left, goal-F]",
        ),
        # no step named: the one step with the side taken back (here the start)
        (
            "[left, int-L, forward, int-L, forward, goal-F]",
            "wait sorry you're going right not left",
            "[right, int-L, forward, int-L, forward, goal-F]",
        ),
        # ... or the goal's side, "not that left" too
        (
            "[forward, int-L, left, goal-L]",
            "sorry i was wrong it's on the right not that left",
            "[forward, int-L, left, goal-R]",
        ),
        # ... or the goal's side
        (
            "[forward, int-L, left, goal-R]",
            "sorry, left, not right",
            "[forward, int-L, left, goal-L]",
        ),
        # two steps have it: which one is not said, so nothing changes
        (
            "[left, end, left, goal-F]",
            "wait sorry you're going right not left",
            "[left, end, left, goal-F]",
        ),
        # a side without a contrast fills the hole as an answer, it takes nothing back
        (
            "[?, end, right, goal-L]",
            "right, sorry, from here, turn around first, you'll pass a coffee machine on your left",
            "[turn-around, end, right, goal-L]",
        ),
    ],
)
def test_a_side_set_against_the_other_changes_the_step_that_has_it(
    plan_in: str, text: str, plan: str
) -> None:
    assert _read(text, plan_in) == plan


@given(
    side=st.sampled_from(["left", "right"]),
    opener=st.sampled_from(["wait sorry", "actually", "oops", "my mistake"]),
    said=st.sampled_from(["you're going {s} not {o}", "it's {s}, not {o}", "{s}, not {o}"]),
)
def test_a_contrast_with_one_candidate_always_changes_it(side: str, opener: str, said: str) -> None:
    other = _OTHER[side]
    plan_in = f"[{other}, int-L, forward, goal-F]"
    text = f"{opener} {said.format(s=side, o=other)}"
    assert _read(text, plan_in) == f"[{side}, int-L, forward, goal-F]"


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        # a turn said just after driving to the end is at the end, whatever landmark follows it
        (
            "go to the end of the hall and turn left it's after the quiet room",
            "[forward, end, left, ?]",
        ),
        (
            "go all the way to the end, then turn right, it's after the kitchen",
            "[forward, end, right, ?]",
        ),
        ("walk until you hit the wall and go right", "[forward, end, right, ?]"),
        # a turn with a place of its own keeps it
        (
            "go to the end of the hall and turn left at the next intersection",
            "[forward, int-L, left, ?]",
        ),
    ],
)
def test_a_turn_after_reaching_the_end_is_at_the_end(text: str, plan: str) -> None:
    assert _read(text) == plan


@pytest.mark.parametrize(
    "landmark",
    [
        "there's the restrooms on your {s}",
        "you'll pass a fish tank on the {s} side",
        "you walk past a bench on your {s}",
        "you'll walk past a bulletin board on the {s}",
    ],
)
@pytest.mark.parametrize("side", ["left", "right"])
def test_a_landmark_after_the_goal_does_not_move_it(landmark: str, side: str) -> None:
    # the side belongs to the landmark's own clause, not to the goal said before it
    said = f"take the first left, it's the door straight ahead {landmark.format(s=side)}"
    assert _read(said) == "[forward, int-L, left, goal-F]"


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        # a landmark passed between a turn and a place: the place is the next instruction's
        (
            "turn left you pass the whiteboard on the right at the end of the corridor turn right",
            "[left, end, right, ?]",
        ),
        ("turn left you'll go by some lockers at the end go right", "[left, end, right, ?]"),
        # ... but a place right after the turn is still its own
        ("turn left at the end of the corridor", "[?, end, left, ?]"),
    ],
)
def test_a_landmark_passed_ends_a_turns_phrase(text: str, plan: str) -> None:
    assert _read(text) == plan


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        # "one" (a door word) before an instruction is no goal: "I know that one, go to your right"
        (
            "oh i know that one go to your right and the corridor curves left",
            "[right, elbow, left, ?]",
        ),
        ("i know that one go to the right then it is on your left", "[right, goal-L]"),
        # a goal phrase still spans ordinary words
        ("go straight and it's the one just there on your left", "[forward, goal-L]"),
        # "around" split by the recogniser
        ("follow the hall a round to the right", "[forward, elbow, right, ?]"),
        ("flip a round and it's the second door on the left", "[turn-around, goal-L]"),
        # a single moving word just before a bare side is that turn's verb
        ("head here left, it'll be on the right", "[left, goal-R]"),
        ("yeah go to to your left", "[left, ?]"),
        # ... not a "go straight" nor a turn with a verb of its own
        ("go straight, left at the end", "[forward, end, left, ?]"),
        ("walk down the hall, turn left at the next hallway", "[forward, int-L, left, ?]"),
        # "go ahead and …" only joins
        ("go ahead and and take a left", "[left, ?]"),
        # "run right into it", with "it" misheard: the destination ahead
        ("turn left and keep going and you'll run fright into it's", "[left, goal-F]"),
        ("keep going and you'll run right into for, it's not far", "[forward, goal-F]"),
        # ahead a little ways: the destination, unless it says how far to go
        ("take the next left, it's ahead a little ways", "[forward, int-L, left, goal-F]"),
        ("go straight ahead a little ways", "[forward, ?]"),
        # a side slot that ends its clause holds a side, whatever it was heard as
        ("go straight and it's the third office on you're ride", "[forward, goal-R]"),
        ("go straight, it's the third room on that light", "[forward, goal-R]"),
        ("go straight and probably it's the fifth office on alright", "[forward, goal-R]"),
        # ... but "the light" elsewhere is a light
        ("go straight past the light on the left", "[forward, ?]"),
        # "turning right", "heading right": a direction
        ("start turning right then at the end turn left", "[right, end, left, ?]"),
        # a distance "down the hall" before the hall bends leaves the bend to it
        (
            "go straight, about twenty steps down the hall bends to the right, follow it",
            "[forward, elbow, right, ?]",
        ),
    ],
)
def test_instructions_and_their_words(text: str, plan: str) -> None:
    assert _read(text) == plan


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        # a ride said in words the rules cannot read, then getting out of it: a ride was taken
        (
            "go go up to level for first, when you get out move forward down the hall",
            "[?, change-floor, forward, ?]",
        ),
        (
            "find an elevator and go to floor it five, when you step out go left",
            "[?, change-floor, left, ?]",
        ),
        # a ride that was read is not taken twice
        ("take the elevator to the fifth, when you step out go left", "[?, change-floor, left, ?]"),
        # a route before it: "when you get out" only says when
        ("turn left at the end, when you step out go left", "[?, end, left, int-L, left, ?]"),
    ],
)
def test_getting_out_says_a_ride_was_taken(text: str, plan: str) -> None:
    assert _read(text) == plan
