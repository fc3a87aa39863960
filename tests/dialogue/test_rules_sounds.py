"""Sound-alikes of route words: read as the route word in its slot, kept everywhere else."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_normalize import normalize
from dialnav.dialogue.rules_sounds import resound
from dialnav.plan import Plan


@pytest.mark.parametrize(
    ("heard", "meant"),
    [
        # a side's slot holds a side, whatever it rhymed with
        ("take a night at the end", "take a right at the end"),
        ("hang a bright and then", "hang a right and then"),
        ("it's on your red", "it's on your left"),
        ("skip the second lest", "skip the second left"),
        ("turn laughed at the corner", "turn left at the corner"),
        ("the red door is yours", "the red door is yours"),  # no slot: kept
        ("take a ride up to three", "take a ride up to three"),  # riding: kept
        ("go ride it down to level one", "go ride it down to level one"),
        ("make a white you turn", "make a white you turn"),  # a u-turn, not a side
        ("i forget the rest", "i forget the rest"),
        ("after that hook the light and", "after that hook the right and"),
        # "straight" after a verb of moving on, "turn" before where it turns
        ("keep going strain down the hall", "keep going straight down the hall"),
        ("go grade ahead", "go straight ahead"),
        ("go wait here", "go wait here"),
        ("the gate down the hall", "the gate down the hall"),
        ("when you cant go further term right", "when you cant go further turn right"),
        ("term around first", "turn around first"),
        ("the term paper", "the term paper"),
        # "head" before a side that ends its phrase
        ("you gotta have left at the end", "you gotta head left at the end"),
        ("off the elevator add right after ten feet", "off the elevator head right after ten feet"),
        ("the ahead left", "the ahead left"),
        # "by" after a verb of moving on
        ("you'll go my the water cooler", "you'll go by the water cooler"),
        ("go my way", "go my way"),
        ("walk my down the hall", "walk my down the hall"),
        ("go my other direction", "go my other direction"),
        ("take your left left", "take your next left"),
        ("take a left left", "take a left left"),  # a stutter
        ("make a left right by the lounge", "make a left right by the lounge"),
        ("cord or mean left", "cord or mean left"),
        # clause joiners and correction markers
        ("after and it's on the left", "after that it's on the left"),
        ("afternet take a right", "after that take a right"),
        ("take the next right air left", "take the next right err left"),
        ("on the left no way right", "on the left no wait right"),
        ("on the right crash at left", "on the right scratch that left"),
        # phrases
        ("it's just ahead on you", "it's just ahead of you"),
        ("the hall ends to the left", "the hall bends to the left"),
        ("the hall ends here", "the hall ends here"),
        ("keep falling straight", "keep going straight"),
        ("it's straight to add", "it's straight ahead"),
        ("walk until you get the wall", "walk until you hit the wall"),
        ("at the seat take a left", "at the t take a left"),
        ("when a cord or opens on your right", "when a corridor opens on your right"),
        ("and end it's on your left", "and then it's on your left"),
        ("at the and end go left", "at the and end go left"),
        # a count of branches split into short words
        ("skip to walk way on your left", "skip to walkways on your left"),
        ("walk past two open in on your right", "walk past two openings on your right"),
        ("pass to all the way on your right", "pass to hallways on your right"),
        ("all the way to the end", "all the way to the end"),
        ("pass to hall on your left", "pass two halls on your left"),
        ("skip to walk away on your right", "skip to walkways on your right"),
        ("walk to the hall on your left", "walk to the hall on your left"),
        ("at the first pass it on your right", "at the first passage on your right"),
        ("pass it on your right", "pass it on your right"),
        ("hang a let at the end", "hang a left at the end"),
        ("let me think", "let me think"),
        ("next lets go", "next lets go"),
        # an opening that names the destination ("oh, the office") is no step
        ("go the office turn left", "turn left"),
        ("go the end turn left", "go the end turn left"),
        ("ghost two passages on the right", "go past two passages on the right"),
        ("ghost to your left", "ghost to your left"),
        ("in front of you as right at the end", "in front of you its right at the end"),
        ("as far as i know", "as far as i know"),
        ("go past two halls on right from there", "go past two halls on the right from there"),
        ("get on right away", "get on right away"),
        ("you have to right", "you have to right"),
        ("you're gonna goes past two hallways", "you're gonna go past two hallways"),
        ("it goes past the hall", "it goes past the hall"),
        ("the hallway mans to the left", "the hallway bends to the left"),
        ("follow the men to the left", "follow the bend to the left"),
        ("go around the end of your right", "go around the bend to your right"),
        ("the men to the left", "the men to the left"),
        ("when you get off hand straight down", "when you get off head straight down"),
        ("on the left hand straight ahead", "on the left hand straight ahead"),
        ("after you get off making you turn", "after you get off make a u turn"),
        ("please take straight", "please keep straight"),
        ("you need to be on the first take the left", "you need to be on the first take the lift"),
        ("take the left and then the first right", "take the left and then the first right"),
        ("at the team take a right", "at the t take a right"),
        (
            "past the corridor on the rest once you're there",
            "past the corridor on the left once you're there",
        ),
        ("when you cant go in further turn left", "when you cant go any further turn left"),
        ("turn left and the next opening", "turn left at the next opening"),
        ("take a left and the next right", "take a left and the next right"),
        (
            "go left and the next hallway is on your right",
            "go left and the next hallway is on your right",
        ),
        ("where a walkway goes after the left", "where a walkway goes off to the left"),
        ("after the left turn", "after the left turn"),
        # a floor that no ride is talked of is a door
        ("it's the floor at the very end", "it's the door at the very end"),
        ("the second floor on your left", "the second door on your left"),
        (
            "ride it up to the second floor on your left",
            "ride it up to the second floor on your left",
        ),
    ],
)
def test_resound(heard: str, meant: str) -> None:
    assert " ".join(resound(heard.replace("'", "").split())) == meant.replace("'", "")


@pytest.mark.parametrize(
    ("plan_in", "text", "plan_out"),
    [
        (["?"], "take a night at the end of the hall", ["?", "end", "right", "?"]),
        (
            ["?"],
            "go straight you will go my the water cooler it is on your red",
            ["forward", "goal-L"],
        ),
        (
            ["?"],
            "skip to walk way on your left",
            ["forward", "int-L", "forward", "int-L", "forward", "?"],
        ),
        (["?"], "walk until you get the wall then go left", ["forward", "end", "left", "?"]),
        (["?"], "take the next right air left", ["forward", "int-L", "left", "?"]),
        (["?"], "next the hall ends to the left follow it", ["?", "elbow", "left", "?"]),
        (["?"], "and then turn back its the floor at the very end", ["turn-around", "goal-F"]),
        (
            ["?"],
            "keep going past the next right next right next right next right",
            ["forward", "int-R", "forward", "?"],
        ),
        (["?"], "the author laughed at a pile of leaves", ["?"]),
        (
            ["?"],
            "head down this way and take a right it at the end of the hall",
            ["forward", "int-R", "right", "goal-F"],
        ),
        (
            ["?"],
            "turn right it at the end of the hall right by the desk",
            ["?", "end", "right", "?"],
        ),
    ],
)
def test_parser_reads_sound_alikes(plan_in: list[str], text: str, plan_out: list[str]) -> None:
    assert RuleParser().parse(Plan.of(plan_in), text).plan == Plan.of(plan_out)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("left turn left turn left turn left it ends", "left turn left it ends"),
        ("turn left turn left at the next one", "turn left turn left at the next one"),
        ("room one one one zero", "room n1 one n1 n0"),
    ],
)
def test_phrase_loops_read_once(text: str, words: str) -> None:
    assert normalize(text) == words


_SLOT_WORDS = ("take", "a", "the", "on", "your", "night", "red", "rest", "ride", "go", "my", "up")


@given(st.lists(st.sampled_from(_SLOT_WORDS)))
def test_resound_only_rewrites_words(words: list[str]) -> None:
    out = resound(words)
    assert all(w and " " not in w for w in out)
    assert len(out) == len(words)  # one word for one word in these slots
