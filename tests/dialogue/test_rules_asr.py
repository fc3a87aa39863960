"""Recogniser confusions of route words: repaired where the context says so, kept elsewhere."""

from __future__ import annotations

import pytest

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_asr import repair
from dialnav.plan import Plan


@pytest.mark.parametrize(
    ("heard", "meant"),
    [
        ("go trade ahead", "go straight ahead"),
        ("the rate thing", "the rate thing"),  # no route context: kept
        ("at the feet junction", "at the t junction"),
        ("about forty feet", "about forty feet"),
        ("the hallway turns just of it", "the hallway turns just follow it"),
        ("in front of it", "in front of it"),
        ("it's on your rest", "it's on your left"),
        ("i forget the rest", "i forget the rest"),
        ("i'm fuzzy on the rest", "i'm fuzzy on the rest"),
        ("hang a red at the end", "hang a left at the end"),
        ("the red door", "the red door"),
        ("take the first more on your left", "take the first corridor on your left"),
        ("it's the third more on the left", "it's the third door on the left"),
        ("after my it's ahead", "after that it's ahead"),
        ("right in front on you", "right in front of you"),
        ("it's on the want left", "it's on the left"),
        ("you want to go", "you want to go"),
        ("make a you turn", "make a u turn"),
        ("at it the corner", "at the corner"),
        ("take the left right", "take the next right"),
        ("follow the car with more around", "follow the corridor around"),
        ("it's just a head of you", "it's just ahead of you"),
        ("at the junction hangar right", "at the junction hang a right"),
        ("type or get the rest", "i forget the rest"),
        ("take the first look", "take the first left"),
        ("next look to your left", "next look to your left"),
        ("it's on the left right by the sink", "it's on the left right by the sink"),
        ("once you've done left turn right", "once you've done that turn right"),
        ("so hook a lot", "so hook a left"),
        ("it took a lot of turns", "it took a lot of turns"),  # no turn verb before "a lot"
        ("take a lot of turns", "take a lot of turns"),
        ("it's the foot door", "it's the fourth door"),
        ("at the foot of the stairs", "at the foot of the stairs"),
        ("at the key take a left", "at the t take a left"),
        ("the key is on the desk", "the key is on the desk"),
        ("pass two holes on your left", "pass two halls on your left"),
        ("go past the open on your left", "go past the opening on your left"),
        ("pass the first open into the left", "pass the first opening to the left"),
        ("the door is open on your left", "the door is open on your left"),
        ("it's the worst rate ahead", "it's the door straight ahead"),
        ("at the dead turn left", "at the dead end turn left"),
        ("it ends go with it", "it bends go with it"),
        ("where it ends go left", "where it ends go left"),
        ("spend around", "spin around"),
        ("follow the curb right", "follow the curve right"),
    ],
)
def test_repair(heard: str, meant: str) -> None:
    assert " ".join(repair(heard.split())) == meant


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        ("go trade ahead and it's on your rest", "[forward, goal-L]"),
        ("at the feet junction hang a right", "[?, end, right, ?]"),
        ("the hallway events to the left just of it", "[?, elbow, left, ?]"),
        ("find to elevator and go to floor one", "[?, change-floor, ?]"),
        (
            "go straight, the hall turns, of it, it's on the left",
            "[forward, elbow, either, goal-L]",
        ),
        ("ride it up tired rammel prima", "[?, change-floor, ?]"),
        ("go past the swing on the left, it's on your light", "[forward, int-L, forward, goal-R]"),
        ("go straight, at the take the right", "[forward, end, right, ?]"),
        ("turn left, it's head of you", "[left, goal-F]"),
        ("go down to the ground floor, off the elevator turn left", "[?, change-floor, left, ?]"),
        ("get to the before, stepping half turn left", "[?, change-floor, left, ?]"),
        ("turn left, it's the fourth floor on your right", "[left, goal-R]"),  # door, misheard
        ("turn right, go till you a cant straight anymore, turn left", "[right, end, left, ?]"),
        ("hook a left, at its t take the left", "[left, end, left, ?]"),
        ("go straight, continue past the rest", "[forward, int-L, forward, ?]"),
        ("go straight, pass the on your left", "[forward, int-L, forward, ?]"),
        ("ghost raid", "[forward, ?]"),
        ("turn left at the intersection, it the door straight ahead", "[?, int-L, left, goal-F]"),
        ("go down this hall, room 347 is on, your right", "[forward, goal-R]"),
        ("hook a right, it's on the red, no, the other way, right side", "[right, goal-R]"),
        ("turn left, the study room is the last most head", "[left, goal-F]"),
        ("keep going straight, go all the we down, right", "[forward, end, right, ?]"),
        ("go straight, when you cant any turn right", "[forward, end, right, ?]"),
        ("at the ill t take a right", "[?, end, right, ?]"),
        ("turn right, then end left at the next opening", "[right, int-L, left, ?]"),
        ("go to you left, by the first left", "[left, int-L, forward, ?]"),
        ("go to two the left, take the first right", "[left, int-R, right, ?]"),
        ("to you're left, at the end of the corridor turn right", "[left, end, right, ?]"),
        ("you'll want to start by left", "[left, ?]"),
        ("end straight down the hallway, at the corner go left", "[forward, elbow, left, ?]"),
        ("go straight, follow the we around to the right", "[forward, elbow, right, ?]"),
        ("turn left, it's, straight ahead", "[left, goal-F]"),
        ("go straight, when you can't go further turn right", "[forward, end, right, ?]"),
        ("where the hallway goes in to the right keep straight", "[?, int-R, forward, ?]"),
        ("at the corner follow that around", "[?, elbow, either, ?]"),
        ("go straight, the or turns, follow it", "[forward, elbow, either, ?]"),
        ("turn left, it's the door straight with ahead", "[left, goal-F]"),
        ("go straight, it's just ahead of you", "[forward, goal-F]"),
        ("turn right at the end, you'll be your it", "[?, end, right, goal-F]"),
        ("go down the hall, conference room c the last door ahead", "[forward, goal-F]"),
        ("hook a right, it the straight ahead", "[right, goal-F]"),
        ("turn left, it'll be in, front of you", "[left, goal-F]"),
        ("turn around, where it starts turn left", "[turn-around, end, left, ?]"),
        ("go down the hallway, at the you take the left", "[forward, end, left, ?]"),
        ("take a right, if the take a left", "[right, end, left, ?]"),
        ("go right, when you go any further turn left", "[right, end, left, ?]"),
        ("go straight, make the you turn", "[forward, turn-around, ?]"),
        ("at the first passage on doctor your left keep going straight", "[?, int-L, forward, ?]"),
        ("go straight, keep on past the opening on the left", "[forward, int-L, forward, ?]"),
        ("turn left, the elevators are ride in front of you", "[left, goal-F, change-floor, ?]"),
        (
            "you walked straight, you got a skip too always on your right",
            "[forward, int-R, forward, int-R, forward, ?]",
        ),
        ("at the tea turn left", "[?, end, left, ?]"),
        ("go right, the lounge is my your right, then turn left", "[right, int-L, left, ?]"),
        ("turn left, if night remember right it's on the left", "[left, goal-L]"),
        ("go straight, where that stops turn right", "[forward, end, right, ?]"),
        ("turn right, it's down there head of you", "[right, goal-F]"),
        ("turn left and you'll see it in for front of you", "[left, goal-F]"),
        (
            "at the corner go left, walk past memory the first right",
            "[?, elbow, left, int-R, forward, ?]",
        ),
        ("at the first hallway on your right keep point straight", "[?, int-R, forward, ?]"),
        ("when you get tired the end go left", "[?, end, left, ?]"),
        (
            "depending on where you are, at the first hall on the left turn left",
            "[?, int-L, left, ?]",
        ),
        ("at the first eye on your left turn left", "[?, int-L, left, ?]"),
        ("go straight and will jog right, it's on your left", "[forward, elbow, right, goal-L]"),
        ("turn right, then skip assing first left", "[right, int-L, forward, ?]"),
        ("turn left at the end clean take the next right", "[?, end, left, int-R, right, ?]"),
        ("turn left so them it's on the right", "[left, goal-R]"),
        ("find an elevator and go down to floor too", "[?, change-floor, ?]"),
        ("hook a right, there's to elevator to your left", "[right, goal-L, change-floor, ?]"),
        ("the hallway bends, i'll it around, it's on the left", "[?, elbow, either, goal-L]"),
        ("hang a right, go past the opening on new right", "[right, int-R, forward, ?]"),
        ("turn left, go the first right, it's straight ahead", "[left, int-R, forward, goal-F]"),
        ("turn right then skip the first it left", "[right, int-L, forward, ?]"),
        ("walk straight, it's had a little ways", "[forward, goal-F]"),
        ("when you get to a walkway on a right stay straight", "[?, int-R, forward, ?]"),
        ("go to flow four and when you get off turn left", "[?, change-floor, left, ?]"),
        ("turn left eye mean right at the intersection", "[?, int-R, right, ?]"),
        ("go down the hall after turn right at the next passage", "[forward, int-R, right, ?]"),
        ("go okay um at the end of the hall turn right", "[?, end, right, ?]"),
        ("when you get after the hall on the left stay straight", "[?, int-L, forward, ?]"),
        ("go straight, the hallway turns, i just follow it", "[forward, elbow, either, ?]"),
        ("go straight ahead right like the mailboxes, it's on the left", "[forward, goal-L]"),
        ("keep going and you'll run right into at", "[forward, goal-F]"),
        (
            "go to the end of the hall, turn left, it's after the trophy case",
            "[forward, end, left, ?]",
        ),
        ("at the end of the hall turn i'll left", "[?, end, left, ?]"),
        ("at the intersection take the ride", "[?, int-R, right, ?]"),
        ("oh sorry right away go down this hall", "[forward, ?]"),
        ("go to the end and turn right i and mean left", "[forward, end, left, ?]"),
        ("at the t take it right go no left", "[?, end, left, ?]"),
        ("you can take a lot you know", "[left, ?]"),  # real Whisper hearing "take a left"
        ("i think it's a had a little ways", "[?, goal-F]"),
        ("at the team take a left", "[?, end, left, ?]"),
        ("ok so it ends go with it then so it's on your right", "[?, elbow, either, goal-R]"),
        ("then at the dead turn left", "[?, end, left, ?]"),
    ],
)
def test_misheard_routes(text: str, plan: str) -> None:
    assert RuleParser().parse(Plan.unknown(), text).plan == Plan.parse(plan)


@pytest.mark.parametrize(
    ("text", "plan"),
    [
        ("it's next to a potted palm", "[?]"),
        ("i wish i knew the way to the reading room", "[?]"),
        ("go straight from here, then turn back", "[forward, turn-around, ?]"),
        ("go turn around", "[turn-around, ?]"),
        ("if memory serves turn left", "[left, ?]"),
        ("it's more than fifty feet, then turn left", "[left, ?]"),
        ("take them down to the lobby", "[?, change-floor, ?]"),
        ("turn right like the sign says", "[right, ?]"),
        ("take the ride up to five", "[?, change-floor, ?]"),
    ],
)
def test_what_is_no_route(text: str, plan: str) -> None:
    assert RuleParser().parse(Plan.unknown(), text).plan == Plan.parse(plan)
