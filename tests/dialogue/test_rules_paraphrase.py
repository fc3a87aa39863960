"""RuleParser: ordinary English said another way (``rules_normalize._PARAPHRASES`` and the phrase
table's wider word classes), with the readings a near miss must keep."""

from __future__ import annotations

import pytest

from dialnav.dialogue import RuleParser
from dialnav.dialogue.rules_normalize import normalize
from dialnav.plan import Plan

PARSER = RuleParser()

SAID_ANOTHER_WAY = [
    ("go straight, then glance left, it's there", "[forward, goal-L]"),
    (
        "go straight and then walk right by the hallway on your left, and it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    ("go straight, the hallway wraps around to the left, go with it", "[forward, elbow, left, ?]"),
    (
        "go straight, go with the bend to the left, and it's on your right",
        "[forward, elbow, left, goal-R]",
    ),
    (
        "go straight, leave the first left alone, and it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    (
        "turn off to the left and leave the first right, sorry, I meant left, alone",
        "[left, int-L, forward, ?]",
    ),
    ("turn about, and it's on your right", "[turn-around, goal-R]"),
    ("at the first left, just keep going, and it's on your right", "[?, int-L, forward, goal-R]"),
    ("go straight and it's the door facing you", "[forward, goal-F]"),
    (
        "hit the button for the fifth, when you get off go left, it's on your left",
        "[?, change-floor, left, goal-L]",
    ),
    (
        "you're gonna set off to your right. okay, then at the corner, go left.",
        "[right, elbow, left, ?]",
    ),
    (
        "stay with the hallway around the corner, then it's on your left",
        "[forward, elbow, either, goal-L]",
    ),
    (
        "go straight and on your right there's the elevator, take it up to three",
        "[forward, goal-R, change-floor, ?]",
    ),
    ("go straight, at the wall, go left, and it's on your left", "[forward, end, left, goal-L]"),
    ("go straight and you'll hit it head on", "[forward, goal-F]"),
    (
        "take the elevator to three, when you come out, go left, it's on your right",
        "[?, change-floor, left, goal-R]",
    ),
    ("it's on the third floor, so go up there first", "[?, change-floor, ?]"),
    (
        "start walking straight and let two passages on the right go by",
        "[forward, int-R, forward, int-R, forward, ?]",
    ),
    ("go straight, the hallway bends round to the left, keep on it", "[forward, elbow, left, ?]"),
    ("go straight and you'll come right up to it", "[forward, goal-F]"),
    (
        "go straight, turn left, I meant to say right, and it's on your right",
        "[forward, int-R, right, goal-R]",
    ),
    ("when you come to a junction, go left, it's on your right", "[?, int-L, left, goal-R]"),
    (
        "when you pass an opening on the left, don't take it, it's on your right",
        "[?, int-L, forward, goal-R]",
    ),
    ("go left and retrace your steps, it's on your left", "[left, turn-around, goal-L]"),
    (
        "go straight, at the bottom of the hallway, go left, it's on your right",
        "[forward, end, left, goal-R]",
    ),
    (
        "go straight, turn left, sorry, make that right, it's on your right",
        "[forward, int-R, right, goal-R]",
    ),
    (
        "go straight, the hallway bears left, follow it, it's on your right",
        "[forward, elbow, left, goal-R]",
    ),
    (
        "go straight, keep going, past the left turning, it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    (
        "swing a left, right away. take the next left. it's on your right",
        "[left, int-L, left, goal-R]",
    ),
    (
        "go straight, go by the hallway that goes left, it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    ("take the elevator to three. when you've got off, go left", "[?, change-floor, left, ?]"),
    (
        "once you've left the elevator, turn left, it's on your right",
        "[?, change-floor, left, goal-R]",
    ),
    (
        "go straight, go right to the end and turn left, it's on your right",
        "[forward, end, left, goal-R]",
    ),
    ("go straight, turn right back around, it's on your right", "[forward, turn-around, goal-R]"),
    ("go straight, turn left, hmm, right, it's on your right", "[forward, int-R, right, goal-R]"),
    (
        "go straight, turn left, whoops, right, it's on your right",
        "[forward, int-R, right, goal-R]",
    ),
    ("you'll make your way to five, i forget the rest", "[?, change-floor, ?]"),
    # the sixteenth session: new phrasings (dev sets i and j)
    (
        "it's on four, go down in the elevator, then off the elevator, walk straight",
        "[?, change-floor, forward, ?]",
    ),
    ("head up on the elevator to three, then turn left", "[?, change-floor, left, ?]"),
    ("at the junction ahead, take a right, it's on your left", "[?, int-R, right, goal-L]"),
    (
        "go straight, then take the hallway going off to the left, it's on your right",
        "[forward, int-L, left, goal-R]",
    ),
    (
        "go straight, take the hallway going off to the left, hold on, it's right",
        "[forward, int-R, right, ?]",
    ),
    ("turn left, then you'll find the elevators to your left", "[left, goal-L, change-floor, ?]"),
    ("take the next left and you'll be staring straight at it", "[forward, int-L, left, goal-F]"),
    ("go straight and duck right into the side hallway", "[forward, int-R, right, ?]"),
    ("make a right, my bad, left, and it's on your right", "[left, goal-R]"),
    ("turn right, er, left at the intersection, it's on your left", "[?, int-L, left, goal-L]"),
    ("go straight, it's on the left, sorry, other way, right", "[forward, goal-R]"),
    ("start off by turning around, it's on your left", "[turn-around, goal-L]"),
    (
        "go straight, there are two hallways on the left, go past them, it's on your right",
        "[forward, int-L, forward, int-L, forward, goal-R]",
    ),
    ("take a left, ugh, i always mix these up, right", "[right, ?]"),
    ("go straight, then there's a bend, just go along with it", "[forward, elbow, either, ?]"),
    (
        "go straight, there's a walkway on your left, go on past it, it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    ("go straight, where the hallway runs out, take the right", "[forward, end, right, ?]"),
    ("face the opposite way, it's on your left", "[turn-around, goal-L]"),
    ("at the first cross hallway, cut left, it's on your right", "[?, int-L, left, goal-R]"),
    ("turn left and that's about as far as i can get you", "[left, ?]"),
    ("swing round to the right, it's on your left", "[right, goal-L]"),
    (
        "go straight and swing round to the left with the walkway, it's on your left",
        "[forward, elbow, left, goal-L]",
    ),
    (
        "go straight, give the first right a miss, it's on your left",
        "[forward, int-R, forward, goal-L]",
    ),
    (
        "go straight and carry on past the turning on your left, it's on your right",
        "[forward, int-L, forward, goal-R]",
    ),
    ("turn right, no, my mistake, left, it's on your left", "[left, goal-L]"),
    ("go straight and spin back around, it's on your right", "[forward, turn-around, goal-R]"),
    (
        "there's gonna be two aisles on your left, just keep going past them, it's on your right",
        "[forward, int-L, forward, int-L, forward, goal-R]",
    ),
    (
        "hit the hallway in front of you and keep going straight, then hang a left when you hit "
        "the next aisle",
        "[forward, int-L, left, ?]",
    ),
    ("turn left and just follow it around where it curves", "[left, elbow, either, ?]"),
    ("head down the walkway and then it hooks right up there", "[forward, elbow, right, ?]"),
    (
        "there's a hall on your right, just walk on by it, it's on your left",
        "[forward, int-R, forward, goal-L]",
    ),
    # a formal speaker
    ("turn left, I beg your pardon, I mean right, and it's on your left", "[right, goal-L]"),
    ("turn left, no, I tell a lie, right", "[right, ?]"),
    ("bear left, oh, do forgive me, right, then it's ahead", "[right, goal-F]"),
    (
        "go straight and the corridor curves off to the right, follow it",
        "[forward, elbow, right, ?]",
    ),
    ("carry straight on down the hall, it's on your left", "[forward, goal-L]"),
    ("upon reaching the opening on your left, carry straight on", "[?, int-L, forward, ?]"),
    ("when you can go no further, turn to your left", "[?, end, left, ?]"),
    ("face right from where you're standing and it's on your left", "[right, goal-L]"),
    ("go straight, it's the third room along on the right", "[forward, goal-R]"),
    # a casual speaker
    (
        "go straight, hallway on your right, just skip it, it's on the left",
        "[forward, int-R, forward, goal-L]",
    ),
    (
        "go straight, two aisles on your left, skip those, it's on your right",
        "[forward, int-L, forward, int-L, forward, goal-R]",
    ),
    (
        "first left you see, go straight past it, then it's on your right",
        "[?, int-L, forward, goal-R]",
    ),
    ("do a u-ey and it's on your left", "[turn-around, goal-L]"),
    ("bust a right, then take the first left", "[right, int-L, left, ?]"),
    ("go round the corner left-ish, it's on the right", "[forward, elbow, left, goal-R]"),
    ("take the left, nah wait, right, and it's on the left", "[right, goal-L]"),
    (
        "it's on three, grab the elevator, and when you hop off go left",
        "[?, change-floor, left, ?]",
    ),
    # a learner of English
    (
        "go straight and take the corridor of left, the room is at your right",
        "[forward, int-L, left, goal-R]",
    ),
    ("when is finish the hall, turn right, is in front", "[?, end, right, goal-F]"),
    ("first you must turn to the back", "[turn-around, ?]"),
    ("make the half turn and go straight", "[turn-around, ?]"),
    ("go around the corner of left, then is on your right", "[forward, elbow, left, goal-R]"),
    ("take to the right, ah sorry, is left, and then I don't know", "[left, ?]"),
    ("the hallway is turning, you follow it, then it's on your left", "[?, elbow, either, goal-L]"),
    ("follow the hall in the curve, then it's on your right", "[forward, elbow, either, goal-R]"),
    ("in the next crossing you turn left", "[?, int-L, left, ?]"),
    (
        "go straight, you leave two halls of right, continue straight",
        "[forward, int-R, forward, int-R, forward, ?]",
    ),
    ("you arrive at end of the hall, turn to the left", "[?, end, left, ?]"),
    (
        "take the elevator up until five, after you go out from elevator turn right",
        "[?, change-floor, right, ?]",
    ),
    ("turn right, it's carpeted there, at the end go left", "[right, end, left, ?]"),
    ("sure, please about a's, the lights are dim, then turn left", "[turn-around, int-L, left, ?]"),
    ("walk until you hit that wall, then go left", "[forward, end, left, ?]"),
    ("turn left and the place's straight ahead", "[left, goal-F]"),
    ("go straight, the professor's office's straight ahead", "[forward, goal-F]"),
    (
        "first you go in other direction, to back, then turn right at the end",
        "[turn-around, end, right, ?]",
    ),
    (
        "go down this hall, you return in other direction, it's on your left",
        "[forward, turn-around, goal-L]",
    ),
    ("go straight, then is a corner to right, you go with the hall", "[forward, elbow, right, ?]"),
    ("once you've gone ten yards is a corner you go around", "[?, elbow, either, ?]"),
    (
        "at the opening of right, you stay straight, no turn, it's on your left",
        "[?, int-R, forward, goal-L]",
    ),
    (
        "go straight and then is two hallways on your left, you don't take them, it's on your left",
        "[forward, int-L, forward, int-L, forward, goal-L]",
    ),
    (
        "turn right, then is a passage on the left, you don't take it, it's on your right",
        "[right, int-L, forward, goal-R]",
    ),
    # South-Asian English
    ("go straight only, when the hallway finishes turn left", "[forward, end, left, ?]"),
    ("go left, then on your left side only you will see it", "[left, goal-L]"),
    ("go straight, there is one bend to the left, go along with it", "[forward, elbow, left, ?]"),
    (
        "go straight, the hallway will take one bend, go along with it",
        "[forward, elbow, either, ?]",
    ),
    (
        "go straight, the hallway itself will turn to the right, just follow it",
        "[forward, elbow, right, ?]",
    ),
    ("go straight, then it is just opposite to you", "[forward, goal-F]"),
    (
        "take the elevator up to four, after getting down from the lift, go left",
        "[?, change-floor, left, ?]",
    ),
    (
        "go straight, you will see one corridor on your right side, leave that and keep going",
        "[forward, int-R, forward, ?]",
    ),
    ("go straight, leave the right side aisle and go straight", "[forward, int-R, forward, ?]"),
    ("go to your left, i am telling wrong, right, then it'll be on the right", "[right, goal-R]"),
    (
        "turn right, the lift is there left side, then in the lift go up to three",
        "[right, goal-L, change-floor, ?]",
    ),
    (
        "go straight, on your right side itself there is the lift",
        "[forward, goal-R, change-floor, ?]",
    ),
    ("turn left, there is a turning, simply follow the walkway", "[left, elbow, either, ?]"),
    ("where the corridor comes on your left, continue straight itself", "[?, int-L, forward, ?]"),
    (
        "follow the corridor as it goes right side, you will get it at the end",
        "[forward, elbow, right, goal-F]",
    ),
    # terse, a guard's or a radio operator's
    ("then right at next aisle, then it's on the left", "[?, int-R, right, goal-L]"),
    ("go straight, kind of right into next hall", "[forward, int-R, right, ?]"),
    (
        "go straight, opening on right, skip it, then it's on the left",
        "[forward, int-R, forward, goal-L]",
    ),
    ("go straight, follow bend, then third room, left side", "[forward, elbow, either, goal-L]"),
    ("go straight, at first left opening, straight on", "[forward, int-L, forward, ?]"),
    ("turn right, negative, left at the next hallway", "[?, int-L, left, ?]"),
    (
        "go straight, okay, lift on your left, then ride lift up to four",
        "[forward, goal-L, change-floor, ?]",
    ),
    ("take the elevator up to four, out of lift, take a right", "[?, change-floor, right, ?]"),
    (
        "go straight, corner to right, only way, follow it, the door right side",
        "[forward, elbow, right, goal-R]",
    ),
    ("keep going straight. room 2263, left side.", "[forward, goal-L]"),
    ("go straight, then the place, straight ahead", "[forward, goal-F]"),
    (
        "at the corner go left and skip two on left",
        "[?, elbow, left, int-L, forward, int-L, forward, ?]",
    ),
    ("the office left i mean right side", "[?, goal-R]"),
    # hesitant, thinking aloud
    ("make a left, then the hall, um, sort of bends round to the right", "[left, elbow, right, ?]"),
    (
        "go straight, there's a bend to the right, there's no other way, you just follow it round",
        "[forward, elbow, right, ?]",
    ),
    (
        "go straight, there's a corner, I believe, you just go around it",
        "[forward, elbow, either, ?]",
    ),
    (
        "when you come to the uh the intersection turn right oh let me think no left",
        "[?, int-L, left, ?]",
    ),
    (
        "go straight and the elevator is on your left, no, wait, i believe it's right",
        "[forward, goal-R, change-floor, ?]",
    ),
    ("head off to the left, yes, the left and it's the second door on your left", "[left, goal-L]"),
    ("at the first hall you come to, um, let me think, go left", "[?, int-L, left, ?]"),
    (
        "where the first hallway comes in on your right, keep straight on past it",
        "[?, int-R, forward, ?]",
    ),
    ("go straight, the elevator is over on the right side", "[forward, goal-R, change-floor, ?]"),
    (
        "walk past the next right, no, wait, i believe it's left, uh, that's not the one",
        "[forward, int-L, forward, ?]",
    ),
    (
        "go straight, there's a corner i believe you just go around it",
        "[forward, elbow, either, ?]",
    ),
    (
        "head down the corridor, then on the left side, the third corridor, take that one",
        "[forward, int-L, forward, int-L, forward, int-L, left, ?]",
    ),
    ("keep going straight and the door in front only that is the room", "[forward, goal-F]"),
    (
        "at the crossing turn left and follow the hall as it go left side",
        "[?, int-L, left, elbow, left, ?]",
    ),
    (
        "first hall on left, straight through, and then make a left",
        "[?, int-L, forward, int-L, left, ?]",
    ),
    (
        "turn right at the next corridor, second corridor on right, take it, the office right side",
        "[?, int-R, right, int-R, forward, int-R, right, goal-R]",
    ),
]

# Near misses: words a paraphrase must not take.
KEPT = [
    (
        "go straight, follow it where it bends right by the restrooms",
        "[forward, elbow, either, ?]",
    ),
    ("start by turning around, it's on your right", "[turn-around, goal-R]"),
    ("turn left at the first walkway you come to", "[?, int-L, left, ?]"),
    (
        "take the second corridor on your right then take it all the way to the end",
        "[forward, int-R, forward, int-R, right, goal-F]",
    ),
    ("take the next right it's right there in front", "[forward, int-R, right, goal-F]"),
    (
        "go till the corridor ends then turn right the right",
        "[forward, end, right, int-R, right, ?]",
    ),
    ("you arrive at end of the corridor turn to the left", "[?, end, left, ?]"),
    (
        "go past three passages on the right then you'll find it on your left",
        "[forward, int-R, forward, int-R, forward, int-R, forward, goal-L]",
    ),
    ("on the left side you'll see it in front of you", "[?, goal-F]"),
    ("go straight, at the end turn left, straight on", "[forward, end, left, ?]"),
    (
        "go right, follow it around the corner to the left, then follow it",
        "[right, elbow, left, ?]",
    ),
    ("where the hall goes off to the right, carry on straight", "[?, int-R, forward, ?]"),
    ("go to the junction ahead and turn left", "[forward, int-L, left, ?]"),
    (
        "you're gonna turn right right away, then turn left, it's on your left",
        "[right, int-L, left, goal-L]",
    ),
    ("the corridor goes off to the right, you're gonna keep straight", "[?, int-R, forward, ?]"),
    ("the hall curves left, stay with it, it's on your right", "[?, elbow, left, goal-R]"),
    (
        "at the first left opening carry on it, then it's ahead a little ways",
        "[?, int-L, forward, goal-F]",
    ),
    (
        "go past the walkway on the left so there's an elevator to your left",
        "[forward, int-L, forward, goal-L, change-floor, ?]",
    ),
    ("start by turning right, then it's straight ahead", "[right, goal-F]"),
    ("you go straight, in front", "[forward, ?]"),  # ahead, not the goal
    ("at the first right opening carry on past the snack machine", "[?, int-R, forward, ?]"),
    ("it's right there", "[?, goal-F]"),
    ("it's over there on the left", "[?, goal-L]"),
    ("it is a corner office", "[?, goal-F]"),
    ("it goes straight ahead", "[forward, ?]"),
    ("turn right, that's about as far as i can get you", "[right, ?]"),
    ("turn right, that's about as r as i can get you", "[right, ?]"),
    (
        "hall on the left, don't take it, keep going, it's on your right",
        "[?, int-L, forward, goal-R]",
    ),
]


@pytest.mark.parametrize(("text", "plan"), SAID_ANOTHER_WAY + KEPT)
def test_paraphrase(text: str, plan: str) -> None:
    assert str(PARSER.parse(Plan.unknown(), text).plan) == plan


def test_turn_left_hmm_left_is_no_correction() -> None:
    assert "no" not in normalize("turn left, hmm, left again").split()


def test_a_paraphrase_needs_its_trigger_word() -> None:
    assert normalize("go round the corner") == "go around the corner"
    assert normalize("a round of applause") == "around of applause"  # ("a round": the old fix)
