"""Normalisation: homophones, numbers, fillers, tags, intensifiers, self-corrections."""

from __future__ import annotations

import pytest

from dialnav.dialogue.rules_normalize import normalize


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("Turn WRITE, then left.", "turn right | left"),
        ("um so uh <pause .5> go [noise] straight", "go straight"),
        ("take the lift up", "take the elevator up"),
        ("take a lift at the end", "take a left at the end"),
        ("pass to hallways", "pass n2 hallways"),
        ("up to for", "up to n4"),
        ("the 3rd door, the second door, room 210", "the o3 door | the o2 door | room n210"),
        ("do a one eighty", "do a n180"),
        ("it's right in front of you", "its in front of you"),
        ("turn right at the end", "turn right at the end"),
        ("go left, no sorry, right", "go right"),
        ("take a right, no wait, a left", "take a left"),
        ("it's on the lift", "its on the left"),
        ("get on the lift", "get on the elevator"),
        ("turn left not right", "turn left fix"),  # "fix" marks a correction
        ("you're gonna take the elevator", "take the elevator"),
        ("the T-junction", "the t junction"),
        ("🙂 \x00\x07 ", ""),
        ("walk about fifteen feet, room three nineteen", "walk about n15 feet | room n3 n19"),
        ("it's ahead of you right by the fountain", "its ahead of you by the fountain"),
        ("it's ahead of you right the fountain", "its ahead of you the fountain"),  # "by" lost
        ("follow the curve right the lights are dim", "follow the curve right the lights are dim"),
        ("and right then go ahead", "head right | go ahead"),
        ("step out and to the left", "step out head to the left"),
        ("so to your left", "go to your left"),
        ("take the next left and right at the end", "take the next left | right at the end"),
        ("ghost straight down the isle", "go straight down the aisle"),
        ("right right, so, turn right", "turn right"),
        (
            "go all the way down, then right, go past the opening",
            "go all the way down | right | go past the opening",
        ),
        ("getting to the elevator, go right", "go right"),
        # an acknowledging "right" opening a reply
        ("right so, turn around", "turn around"),
        ("Right, I've no idea", "ive no idea"),
        ("right and take the next left", "right | take the next left"),
        # "head" heard as "and" where no verb can be, "right" heard as "light" after a verb
        ("you've got to and to the right", "youve head to the right"),
        ("from here and to the left", "from here head to the left"),
        ("walk here and to the left", "walk here head to the left"),
        ("head light at the end", "head right at the end"),
        ("then turned light", "turned right"),
        ("turn the light on", "turn the light on"),
        ("go alright from here", "go right from here"),
        ("go okay, at the end", "at the end"),
        ("go to start, head left", "to start | head left"),
        ("um come you're going to turn right", "turn right"),
        ("come this way", "come this way"),
        ("you know so by the next right", "go by the next right"),
        ("when you get to to the hall", "when you get to the hall"),
        ("you're gonna gonna pass the hall", "pass the hall"),
    ],
)
def test_normalize(text: str, words: str) -> None:
    assert normalize(text) == words
