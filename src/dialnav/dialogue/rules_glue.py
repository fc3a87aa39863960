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

from dialnav.dialogue.rules_cues import BOUNDARY, wordset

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
    " corridor passage walkway aisle elevator lift wall other way"
)
_THE_HEARD: Final = {
    "these": wordset("around to past at on into down take follow"),
    "its": wordset("take to at on past into"),
    "with": wordset("on past take at"),
    "for": wordset("at past pass on around round into skip take to"),
    "a": wordset("on to at off hit face into"),  # ("take a left" stays)
    "that": wordset("to at on past all"),  # ("take that right" stays)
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
    if w in {"of", "load", "go"} and nxt in {"the", "this"} and after in _FOLLOWED:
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
    if w == "in" and prev in _DESTINATION and (nxt in {"my", "right", "left"} or after in _SIDES):
        return "is"  # "the place in my new left", "the lab in right by the stairs"
    if w == "out" and nxt == "face" and prev in {BOUNDARY, "to", "an", "a", "do"}:
        return "about"  # "do an out face"
    if w == "turned" and (prev == "u" or nxt in _TURNED_NEXT):
        return "turn"  # "make a u turned", "turned back"
    if w in _PLURAL_ORDINALS and prev == "the":
        return _PLURAL_ORDINALS[w]  # "the seconds right"
    return None
