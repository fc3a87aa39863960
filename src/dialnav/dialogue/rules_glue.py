"""Misheard small words that glue a route phrase together, repaired before the rule parser reads.

:mod:`rules_asr` repairs the route words themselves ("trade" → straight, "hull" → hall); this
module repairs the short words around them, which the recogniser confuses with sound-alikes far
more often: "to" heard as "after"/"tired" ("head after the right"), "the" as
"a"/"these"/"its"/"with"/"for" ("on a left", "around these corner", "at for t"), "you" as "the"
("until the hit the wall"), "follow" as "of"/"load"/"go" ("so of the hallway", "go the curve"),
"sorry" as "are" ("left, no, are right"), "it" as "at"/"for" ("ignore at"), "about" as "out"
("out face"), "turn" as "turned", "second" as "seconds". Each is repaired only between the
neighbours that make the glue word the one that fits; elsewhere the word is kept.
"""

from __future__ import annotations

from typing import Final

from dialnav.dialogue.rules_cues import (
    BOUNDARY,
    ELEVATOR_WORDS,
    HALL_WORDS,
    ORDINAL_WORDS,
    PASSING,
    wordset,
)
from dialnav.dialogue.rules_numbers import is_counted

__all__ = ["glue"]


_SIDES = wordset("left right")
_YOUR = wordset("the your you")
# Words a direction follows ("head to the right", "the bend to your left", "look to your left").
_TO_SIDE = wordset(
    "head heading go going turn turning look corner bend curve around be off out swing hang veer"
    " bear it hall hallway corridor walkway passage aisle step"
)
# Singular route nouns a "the" names: "around these corner", "at its first", "on with right".
_THE_NOUN = wordset(
    "t end corner bend curve first second third fourth fifth next left right opening hall hallway"
    " corridor passage walkway aisle elevator lift wall other way dead intersection junction"
)
_THE_HEARD: Final = {
    "these": wordset("around to past at on into down take follow"),
    "its": wordset("take to at on past into"),
    "with": wordset("on past take at"),
    "for": wordset("at past pass on around round into skip take to"),
    "a": wordset("on to at off hit face into"),  # ("take a left" stays)
    "that": wordset("to at on past all"),  # ("take that right" stays)
    "to": wordset(
        "past pass passing skip by on at to all around"
    ),  # "go past to opening", "at to t"
    "are": wordset("at past pass skip by take on"),  # "at are t"
    "and": wordset("on past pass at around"),  # "on and right side", "at and end"
    "little": wordset("past pass skip into take"),  # "pass little hall on your left"
    "it": wordset("at around"),  # "at it t", "around it corner" ("go past it, next …" stays)
}
# Verbs "you" comes before: "until the hit", "the way the came".
_YOU_VERBS = wordset("hit came reach cant can will should need have arrive")
_FOLLOWED = wordset("curve corner bend hall hallway corridor passage walkway aisle")
_FOLLOW_LEAD = wordset(
    f"{BOUNDARY} just please then and to should turns bends curves so that there here steps feet"
    " meters yards know"
)
_BENDING = wordset("bends curves turns")
_BENDING_ENDING = _BENDING | wordset("stops ends splits")
_DESTINATION = wordset("place room office lab door destination")
_TURNED_NEXT = wordset("back around round")
_PLURAL_ORDINALS: Final = {"seconds": "second", "thirds": "third", "firsts": "first"}
# What "on" is heard as before "your/the left/right", and the words such a side follows.
_ON_HEARD = wordset("more normal under along in an and long")
_PLACED = wordset(
    "is its be are hall hallway walkway corridor opening passage aisle door doors office room one"
    " place elevator elevators lifts there closet lab first second third next by halls hallways"
    " walkways corridors openings table"
)
# Verbs "going to"/"gonna" comes before: "you're to pass", "you're going can pass".
_GOING_VERBS = wordset(
    "pass go take turn make keep see skip walk head need have hit run find reach come get stay"
    " follow hang want"
)
_AFTER_THAT_NEXT = wordset(
    "take turn go head hang hook make swing bear veer keep walk i im its youll you theres branch"
    " follow at duck stay"
)
_FACE_NEXT = wordset(f"{BOUNDARY} then and i ive past right left so go turn take once after when")
_RIGHT_IN_FRONT = wordset("and then person it an at on under")
_SCRATCH_HEARD = wordset("the have head it than at night")
_OFF_LEAD = wordset("are get gets step stepping getting")
_TO_HEARD = wordset("can counter adopt")
# Words the recogniser inserts between a determiner and its route noun: "the going hall".
_STRAY_AFTER_THE = wordset("going there it are get you and to make in car hundred all")
_STRAY_NOUN = _THE_NOUN | wordset("dead door doors office room halls hallways corridors")
_NUMBER_WORDS = wordset("one two three four five six seven eight nine ten")
# Where "your left" is "on your left": "the room is your right" (not "down the passage your right").
_PLACED_NOT_HALL = _PLACED - HALL_WORDS - wordset("halls hallways walkways corridors openings")
_GOING_NOT_MOVE = _GOING_VERBS - {"go", "turn"}  # "gonna the pass" (but "to the go", "to the turn")


def glue(w: str, prev: str, nxt: str, after: str) -> str | None:
    """The repaired glue word ``w`` between ``prev`` (already repaired), ``nxt`` and ``after``.

    ``None`` when ``w`` is not a misheard glue word here (the caller then tries the route words).
    """
    if w in {"tired", "after"} and nxt in _YOUR and after in _SIDES and prev in _TO_SIDE:
        return "to"  # "head after the right", "go around the bend tired your left"
    if w in _THE_HEARD and prev in _THE_HEARD[w] and nxt in _THE_NOUN:
        return "the"  # "around these corner", "on a left", "at for t", "take with lift"
    if w == "the" and nxt in _YOU_VERBS:
        return "you"  # "until the hit the wall"
    if w in {"of", "load", "go", "ouch", "aro"} and nxt in {"the", "this"} and after in _FOLLOWED:
        if w != "go" and prev in _FOLLOW_LEAD:
            return "follow"  # "so of the hallway around", "then load the curve"
        if w == "go" and nxt == "the":
            return "follow"  # "go the curve": "follow" misheard ("go down the hall" keeps "down")
    if w == "the" and nxt in _BENDING_ENDING and prev in {"where", "that", "as", "till", "until"}:
        return "it"  # "where the bends"
    if w == "it" and nxt == "be":
        return "itll"  # "then it be on the left"
    if w == "or" and prev == "as" and nxt == "know":
        return "i"  # "that's as far as or know"
    if w == "me" and prev in {"after", "scratch"}:
        return "that"  # "after me turn left", "scratch me"
    if w == "go" and prev in {"follow", "following"} and nxt in {"around", "round"}:
        return "it"  # "follow go around"
    if w == "are" and prev in {"no", "wait"} and nxt in _SIDES | {"i"}:
        return "sorry"  # "left no are right"
    if w in {"at", "for"} and (prev == "ignore" or (prev == "ride" and nxt in {"up", "down"})):
        return "it"  # "ignore at", "ride at down"
    if w == "for" and prev == "it" and nxt in _BENDING:
        return "where it"  # "follow it for bends"
    if (
        w == "in"
        and prev in _DESTINATION
        and (nxt in {"my", "right", "left"} or (after in _SIDES and nxt not in {"the", "your"}))
    ):
        return "is"  # "the place in my new left", "the lab in right by the stairs"
    if w == "out" and nxt == "face" and prev in {BOUNDARY, "to", "an", "a", "do"}:
        return "about"  # "do an out face"
    if w == "turned" and (prev == "u" or nxt in _TURNED_NEXT):
        return "turn"  # "make a u turned", "turned back"
    if w in _PLURAL_ORDINALS and prev == "the":
        return _PLURAL_ORDINALS[w]  # "the seconds right"
    return _misheard(w, prev, nxt, after)


def _misheard(w: str, prev: str, nxt: str, after: str) -> str | None:
    """The rest of :func:`glue`: small words as Whisper mishears them with dialnav's directions
    prompt ("on" as "more", "that" as "the", "by" as "know"; real pairs of folds 0-3)."""
    if w in _ON_HEARD and nxt in {"your", "the"} and after in _SIDES and prev in _PLACED:
        return "on"  # "it's more your right", "the walkway normal your left", "under the left"
    if w == "under" and nxt in _SIDES and prev in _PLACED | {"on"}:
        return "your" if prev == "on" else "on your"  # "the room is under left", "on under left"
    if w == "around" and nxt == "your" and after in _SIDES and prev in _PLACED:
        return "on"  # "pass the hallway around your right" (but "around the corner")
    if w in _RIGHT_IN_FRONT and prev == "right" and nxt == "front":
        return "in"  # "it's right and front of you"
    if w in _SCRATCH_HEARD and prev == "scratch":
        return "that"  # "left, scratch have, right"
    if w in {"is", "phase", "a"} and prev == "about" and nxt in _FACE_NEXT:
        return "face"  # "do an about is"
    if w == "to" and prev == "are" and nxt in _GOING_VERBS:
        return "going to"  # "you're to pass two halls": "gonna" heard as "to"
    if (
        w in {"can", "the", "a", "after", "counter", "adopt"}
        and prev == "going"
        and (nxt in _GOING_VERBS)
    ):
        return "to"  # "you're going can pass the first opening"
    if w == "the" and prev == "after" and nxt in _AFTER_THAT_NEXT:
        return "that"  # "after the take the second opening"
    if w == "a" and prev == "go" and nxt in {"the", "first", "second", "third", "next"}:
        return "by"  # "go a the first right"
    if w in {"alter", "own", "old"} and nxt == "the" and after == "way":
        return "all"  # "go alter the way down"
    if w in {"go", "of", "up"} and prev in _OFF_LEAD and nxt == "the" and after in ELEVATOR_WORDS:
        return "off"  # "once you're go the elevator"
    if w in {"our", "we"} and prev in {"no", "wait"} and nxt in _SIDES:
        return "sorry"  # "go right, no, our left"
    if w in {"on", "ive"} and prev in _SIDES and nxt == "no":
        return ""  # "uh" heard: "turn left on no right"
    if w == "or" and prev in {"to", "up", "down"} and (nxt in _NUMBER_WORDS or is_counted(nxt)):
        return "level"  # "go up to or five"
    if w in _TO_HEARD and nxt in {"your", "the"} and after in _SIDES:
        return "to"  # "there's an elevator can your left", "look counter your left"
    if w == "to" and prev == "on" and nxt in {"the", "your"} and after in _SIDES:
        return ""  # inserted: "it'll be on to the left"
    if w in _STRAY_AFTER_THE and prev in {"the", "a"} and nxt in _STRAY_NOUN:
        return ""  # inserted: "the going hall bends", "at the it dead end"
    if w == "it" and prev == "around" and nxt == "to":
        return ""  # inserted: "follow the hall around it to the right"
    if (w == "you" and prev == "mean" and nxt in _SIDES) or (
        w == "and" and prev in {"take", "pass", "past", "skip", "into"} and nxt in {"the", "a"}
    ):
        return ""  # inserted: "i mean you right", "take and the corridor on your right"
    if w in {"ice", "my"} and nxt == "mean":
        return "i"  # "go left, my mean right"
    if w == "your" and nxt in _SIDES and prev in _PLACED_NOT_HALL:
        return "on your"  # "on" dropped: "the room is your right", "the first corridor your left"
    if (
        w == "at"
        and prev in {"around", "corner", "bend", "curve"}
        and nxt in _YOUR
        and (after in _SIDES)
    ):
        return "to"  # "follow the hall around at the right"
    if w == "after" and nxt == "the" and after in {"t", "dead", "end", "tea", "tee", "ti", "teeth"}:
        return "at"  # "after the t take a left": you cannot go past a t or a dead end
    if w == "scratch" and nxt in _SIDES:
        return "scratch that"  # "that" dropped: "on the right, scratch, left"
    if w == "all" and prev in _SIDES and nxt in _SIDES:
        return "actually"  # "it's on your right, all, left"
    if w == "its" and (prev == "follow" or nxt in _BENDING_ENDING):
        return "it"  # "follow it's around the corner", "then it's bends, go with it"
    if w == "ends" and prev == "the" and nxt == "of":
        return "end"  # "at the ends of the walkway"
    if w == "must" and prev == "right" and nxt in {"a", "the"}:
        return "by"  # "the next left, right must a bulletin board"
    if w in {"know", "must"} and prev == "go" and nxt in {"the", "two", "three", "on", "a"}:
        return "by"  # "go know the first left", "let two halls go must on your left"
    if (
        w == "are"
        and prev in {"then", "to", "and", "just", "so"}
        and nxt in {"the", "it"}
        and (after in _FOLLOWED or after == "around")
    ):
        return "follow"  # "then are the hall around to the right"
    if w == "so" and prev in {"youll", "to"} and nxt in _SIDES | {"through", "by", "past"}:
        return "go"  # "you're going to so left", "you'll so through a set of doors"
    if w == "a" and prev == "no" and nxt == "other":
        return "the"  # "left, no, a other way"
    if w == "under" and prev == "the" and nxt in {"direction", "way"}:
        return "other"  # "go the under direction"
    if w == "there" and ((nxt == "far" and after == "as") or (prev == "far" and nxt == "i")):
        return "as"  # "that's there far as i know"
    if w == "looked" and nxt in {"to", "at", "left", "right"}:
        return "look"  # "then looked to your left"
    if w == "hallways" and nxt in _BENDING_ENDING:
        return "hallway"  # "the hallways turns"
    return _stray(w, prev, nxt, after)


def _stray(w: str, prev: str, nxt: str, after: str) -> str | None:
    """``""`` for a word the recogniser inserted between these neighbours, else ``None``."""
    if w in {"it", "all", "after"} and prev in ORDINAL_WORDS and nxt in _SIDES | {"opening"}:
        return ""  # "at the first it opening", "the second all right" (but "first, going left")
    if w == "going" and ((prev == "off" and nxt == "the") or (prev == "turn" and nxt in _SIDES)):
        return ""  # "off going the elevator", "you're gonna turn going left"
    if w in {"it", "after"} and prev in {"back", "turn"} and nxt in {"around", "back"}:
        return ""  # "turn back it around", "turn after back around"
    if w == "it" and prev == "other" and nxt == "way":
        return ""  # "the other it way"
    if w == "there" and (
        (prev in HALL_WORDS and nxt == "on")
        or (prev == "no" and nxt in {"sorry", "i", "wait"})
        or (prev == "go" and nxt == "ahead")
    ):
        return ""  # "go past the hallway there on the right", "no there sorry", "go there ahead"
    if w == "the" and prev == "level":
        return ""  # "go down to level the one"
    if w == "and" and (
        (prev == "dead" and nxt == "end") or (prev == "right" and nxt == "in" and after == "front")
    ):
        return ""  # "at the dead and end", "the elevators are right and in front of you"
    if w == "a" and ((nxt == "i" and after == "mean") or prev in {"level", "remember"}):
        return ""  # "on the right a i mean left", "get to level a one", "if i remember a right"
    if w == "make" and (nxt in {"on", "facing"} or (prev in PASSING and nxt == "the")):
        return ""  # "it's make on your right", "go past make the opening" ("make that left" stays)
    if w == "the" and prev == "to" and nxt in _GOING_NOT_MOVE:
        return ""  # "you're gonna the pass the hall"
    if w == "there" and nxt in {"the", "your"} and prev in {"on", "take", "pass", "past"}:
        return ""  # "at the opening on there the right"
    if w == "im" and prev == "one" and nxt == "eighty":
        return ""  # "do a one i'm eighty"
    return None
