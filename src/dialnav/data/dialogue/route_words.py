"""Route-bearing words: the spoken words a plan step rests on (the one list the noise channel uses).

A word is route-bearing when dropping it, or making it up, can change the plan a listener takes
from the transcript: sides and turns ("left", "hang", "u"), places where the hall changes ("end",
"t" of "T-junction", "dead", "wall", "hit"), hallway words, counts and ordinals (as words or
digits), floor changes and goals ("elevator", "up", "door", "front"), and negations ("not", "skip").
The groups follow the route phrases of :mod:`route_phrases` and the words :mod:`names` fills in,
all in :func:`dialnav.speech.text.spoken_form` (lower case, no punctuation, numbers spelled out).
"""

from __future__ import annotations

from typing import Final

from dialnav.data.dialogue.names import COUNTS, ORDINALS

__all__ = ["ROUTE_WORDS", "carries_route"]

_SIDES_AND_TURNS: Final = (
    "left", "right", "straight", "forward", "ahead", "around", "round", "back", "behind",
    "reverse", "opposite", "other", "u", "eighty", "about", "spin", "flip", "swing", "swings",
    "veer", "bear", "hook", "hang", "cut", "jog", "duck", "turn", "turns", "turning", "take",
    "either", "way", "direction",
)  # fmt: skip
_PLACES: Final = (
    "end", "ends", "dead", "wall", "hit", "t", "junction", "intersection", "crossing",
    "crossroads", "cross", "corner", "bend", "bends", "curve", "curves", "branch", "splits",
    "fork", "opening", "openings", "opens", "stops", "meet", "reach", "till", "until",
)  # fmt: skip
_HALLWAYS: Final = (
    "hallway", "hallways", "hall", "halls", "corridor", "corridors", "passage", "passages",
    "walkway", "walkways", "aisle", "aisles",
)  # fmt: skip
_COUNTING: Final = (
    *COUNTS, *ORDINALS, "2nd", "3rd", "4th", "5th", "2", "3", "4", "5", "pass", "past", "skip",
    "miss", "ignore", "count", "next", "last", "once", "twice", "double",
)  # fmt: skip
_FLOORS: Final = (
    "elevator", "elevators", "elevator's", "lift", "lifts", "stairs", "upstairs", "downstairs",
    "floor", "up", "down", "ride", "button", "press",
)  # fmt: skip
_GOALS: Final = ("door", "doors", "room", "office", "front", "facing", "side", "hand")
_NEGATIONS: Final = ("not", "no", "don't", "can't", "never")

# Every route-bearing word, in spoken form: never deleted, never inserted, never made up by a
# substitution unless the confusion is a listed sound-alike (see :mod:`noise`).
ROUTE_WORDS: Final = frozenset(
    (*_SIDES_AND_TURNS, *_PLACES, *_HALLWAYS, *_COUNTING, *_FLOORS, *_GOALS, *_NEGATIONS)
)


def carries_route(words: str) -> bool:
    """Whether any word of ``words`` (spoken form, space-separated) is route-bearing."""
    return any(w in ROUTE_WORDS for w in words.split())
