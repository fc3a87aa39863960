"""Words the recogniser inserts: dropped inside tight phrases, kept where the phrase takes them."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_stray import drop_strays
from dialnav.plan import Plan


@pytest.mark.parametrize(
    ("heard", "meant"),
    [
        ("go past the it opening on your left", "go past the opening on your left"),
        ("the corridor swings it left", "the corridor swings left"),
        ("turn left at and the end", "turn left at the end"),
        ("the hall ill opens on the right", "the hall opens on the right"),
        ("pass the hallway it on your left", "pass the hallway on your left"),
        ("left a no right", "left no right"),
        ("no car sorry right", "no sorry right"),
        ("take it the second left", "take the second left"),
        ("pass it two halls", "pass two halls"),
        ("go to the an end", "go to the end"),
        ("about fifty the feet", "about fifty feet"),
        ("at the t to junction", "at the t junction"),
        ("make a u and turn", "make a u turn"),
        ("follow the corner and to the right", "follow the corner to the right"),
        ("go around going the bend", "go around the bend"),
        ("reach the there crossing", "reach the crossing"),
        ("skip the on first left", "skip the first left"),
        ("pass the first or opening", "pass the first opening"),
        ("take the second are right", "take the second right"),
        ("at the first left it opening", "at the first left opening"),
        ("let two walkways on go by", "let two walkways go by"),
        ("the hallway bends all to the left", "the hallway bends to the left"),
        ("left i it mean right", "left i mean right"),
        ("uh no there left", "uh no left"),
        ("when you are get to the end", "when you get to the end"),
        ("dont it take the next right", "dont take the next right"),
        ("go down to level now one", "go down to level one"),
        ("round it the corner", "round the corner"),
        ("go by now the first left", "go by the first left"),
        ("go ahead you and go left", "go ahead and go left"),
        ("ignore you it and take a left", "ignore it and take a left"),
        ("follow you the curve", "follow the curve"),
        ("itll be you to your left", "itll be to your left"),
        ("make to a u turn", "make a u turn"),
        ("go all hundred the way down", "go all the way down"),
        ("turn key around", "turn around"),
        ("past two are left turns", "past two left turns"),
        ("the going farmer cleaned it", "the farmer cleaned it"),
        ("right so going at the t", "right so at the t"),
        ("turn it all the way around", "turn all the way around"),
        ("flip it around", "flip around"),
        ("youll walk it past the lockers", "youll walk past the lockers"),
        ("branch it off to the left", "branch off to the left"),
        ("branch off it to the left", "branch off to the left"),
        ("walk until you hit it the wall", "walk until you hit the wall"),
        ("left no it the other way", "left no the other way"),
        ("take the fourth it no the third", "take the fourth no the third"),
        ("count it two halls", "count two halls"),
        ("theres it the study area", "theres the study area"),
        ("take it an elevator", "take an elevator"),
        ("get it yourself to the second", "get yourself to the second"),
        ("ive never it been there", "ive never been there"),
        ("duck there into the corridor", "duck into the corridor"),
        ("dont take on the first right", "dont take the first right"),
        ("turn make left", "turn left"),
        ("go back to the way you came", "go back the way you came"),
        ("take to the elevator up", "take the elevator up"),
        ("the elevators are right you in front of you", "the elevators are right in front of you"),
        ("walk past the right the turn", "walk past the right turn"),
        ("take on the second right", "take the second right"),
        ("it will there be on your right", "it will be on your right"),
        ("make a right make no sorry left", "make a right no sorry left"),
        ("take on the hallway on your left", "take the hallway on your left"),
        ("keep are going straight", "keep going straight"),
        ("take the corridor to on your right", "take the corridor on your right"),
        ("let going me think", "let me think"),
        ("sorry going i dont know", "sorry i dont know"),
        # kept: the phrase takes the word
        ("go all the way down", "go all the way down"),
        ("from there the hallway turns", "from there the hallway turns"),
        ("right there no idea", "right there no idea"),
        ("keep going right by the lockers", "keep going right by the lockers"),
        ("a hallway going right", "a hallway going right"),
        ("next the hall swings right", "next the hall swings right"),
        ("next that hallway turns", "next that hallway turns"),
        ("ignore the first to walkways", "ignore the first to walkways"),
        ("the fourth and right when you get off", "the fourth and right when you get off"),
        ("first going right", "first going right"),
        ("keep going turn left", "keep going turn left"),
        ("ignore it past the copy room", "ignore it past the copy room"),
        ("take the second turn on the right", "take the second turn on the right"),
        ("youre going to make a left", "youre going to make a left"),
        ("go right it turns left", "go right it turns left"),
        ("head back to the elevator", "head back to the elevator"),
        ("round the corner to on left", "round the corner to on left"),
        ("go past it past a cork board", "go past it past a cork board"),
        ("close to room two hundred the seven", "close to room two hundred the seven"),
        ("close to room to hundred the seven", "close to room to hundred the seven"),
        ("ignore it the lights are dim", "ignore it the lights are dim"),
        ("its the third room all on the right", "its the third room all on the right"),
        ("around the corner two the left", "around the corner two the left"),
        ("itll be there on your left", "itll be there on your left"),
        ("go down in the elevator", "go down in the elevator"),
        ("ignore it it be on the right", "ignore it it be on the right"),
        ("going down the hall", "going down the hall"),
        ("a hallway going lift", "a hallway going lift"),
        ("go past on your left", "go past on your left"),
        ("follow it around", "follow it around"),
        ("go it around the corner", "go it around the corner"),
        ("take it to two", "take it to two"),
        ("at the next hallway it on the left", "at the next hallway it on the left"),
        (
            "into the walkway and on your right is the door",
            "into the walkway and on your right is the door",
        ),
        ("follow the bend to the left", "follow the bend to the left"),
        ("at the feet junction", "at the feet junction"),
        ("to your light next", "to your light next"),
        ("after that it right there", "after that it right there"),
        ("turn left and at the end go right", "turn left and at the end go right"),
        ("you wanna going swing right", "you wanna swing right"),
        ("when the corridor dead going ends", "when the corridor dead ends"),
        ("i going dont know the way", "i dont know the way"),
        ("when you get going off go to your right", "when you get off go to your right"),
        ("get going down the hall", "get going down the hall"),
        ("take the hallway it on your right", "take the hallway on your right"),
        ("when a passage opens it on your left", "when a passage opens on your left"),
        ("go down there the aisle in front of you", "go down the aisle in front of you"),
        ("the elevator there is on your left", "the elevator is on your left"),
        ("the office there is the fourth door", "the office is the fourth door"),
        ("get yourself there to the first", "get yourself to the first"),
        ("go to the right there i mean left", "go to the right there i mean left"),
        ("pass two make halls on your left", "pass two halls on your left"),
        ("turn and face the other make way", "turn and face the other way"),
        ("dont make take the first right", "dont take the first right"),
        ("make two lefts", "make two lefts"),
        ("no the other the way right", "no the other way right"),
        ("turn the back around", "turn back around"),
        ("where the corridors and meet", "where the corridors meet"),
        ("follow the curve it left", "follow the curve left"),
        ("around the corner the right", "around the corner the right"),
        ("follow it where it and bends", "follow it where it bends"),
        ("take it to ends", "take it to ends"),
        ("go around to the corner", "go around the corner"),
        ("go to ahead and hang a right", "go ahead and hang a right"),
        ("its on going the right", "its on the right"),
        ("do a one going eighty", "do a one eighty"),
        ("when you get going", "when you get going"),
        ("go right there no sorry left", "go right no sorry left"),
        ("turn to the make left", "turn to the left"),
        ("when a corridor make opens on your right", "when a corridor opens on your right"),
        ("you gotta about there face", "you gotta about face"),
    ],
)
def test_drop_strays(heard: str, meant: str) -> None:
    assert " ".join(drop_strays(heard.split())) == meant


_WORDS = st.sampled_from(
    [
        *("it", "and", "the", "a", "to", "left", "right", "go", "turn", "past", "pass", "on"),
        *("at", "hall", "corridor", "opens", "two", "halls", "no", "sorry", "follow", "feet"),
        *("get", "going", "one", "eighty", "off", "there", "make", "curve", "bends"),
    ]
)


@given(st.lists(_WORDS, max_size=30))
def test_drop_strays_only_drops(words: list[str]) -> None:
    kept = drop_strays(words)
    rest = iter(words)
    assert all(w in rest for w in kept)  # a subsequence: nothing added, nothing reordered


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        (
            "go straight and keep on past the it opening on your left, it's on the right",
            "[forward, int-L, forward, goal-R]",
        ),
        ("the hallway swings it left, follow it", "[?, elbow, left, ?]"),
        ("turn right at and the end of the hall", "[?, end, right, ?]"),
        (
            "walk down the hall then take it the second right",
            "[forward, int-R, forward, int-R, right, ?]",
        ),
        ("turn left i it mean right at the end", "[?, end, right, ?]"),
        ("go past two there aisles on the left", "[forward, int-L, forward, int-L, forward, ?]"),
    ],
)
def test_parse_with_strays(text: str, plan: str) -> None:
    assert str(RuleParser().parse(Plan.unknown(), text).plan) == plan
