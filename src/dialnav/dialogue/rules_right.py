"""Reading the word "right": a direction, an intensifier, a discourse marker or a stray word.

"right" is the most overloaded word in spoken directions: "turn right" and "the first right" (a
direction), "right in front of you" and "right by the fountain" (an intensifier), "right, take a
left" (a discourse marker opening a reply), "that's right" (agreement), and a word the recogniser
inserts ("at the t right take a right"). Which one it is depends on the words around it.
"""

from __future__ import annotations

from dialnav.dialogue.rules_cues import BOUNDARY, wordset

__all__ = ["CORRECTING", "DIRECTION_LEAD", "LANDMARK_NEXT", "opening_acknowledgement", "read_right"]


# Words before "right" that make it a direction ("turn right", "your right", "first right").
DIRECTION_LEAD = wordset(
    "turn turning heading take make hang hook swing bear veer cut duck go head keep stay stick a"
    " the your to first that next another hard sharp quick immediate immediately slight slightly"
    " back face"
)
# Words that take back what was just said ("left, no, right"): the word after them is meant.
CORRECTING = wordset("mean meant no nope sorry actually rather wait oops whoops")
LANDMARK_NEXT = wordset("the a an some")  # what opens a landmark: "right by the fountain"
_BENDING = wordset("bends curves hooks veers swings jogs bears")  # "it hooks right up there"
_PLACING = wordset("by next past beside near before after at")
# Words after "right" that make it an intensifier ("right in front", "right at the end").
_INTENSIFIED = wordset(
    "in there here away next beside behind outside inside across by past after before when as be "
    "around at into through on off near ahead opposite up down over now from"
)
# A bare "right" between a place or a distance and a new instruction is not a turn of its own.
_NEW_INSTRUCTION = wordset("take follow pass skip swing go turn hook hang head youll keep walk")
_STRAY_AFTER = wordset("t intersection junction crossing corner meters yards feet steps straight")
# "… of you right (by) the fountain": a place said, then "right" before a landmark (not after a
# bend: "follow the curve right, the lights are dim there").
_BY_LEAD = wordset("you left hallway hall corridor passage walkway aisle office room door")
# Words after "right the": a route, so "right" is a turn ("then right the next hallway").
_ROUTE_NOUN = wordset(
    "hall hallway corridor passage walkway aisle opening intersection junction end corner bend t"
    " elevator elevators lift stairs next o1 o2 o3 o4 o5 way other side door doors room office"
)
_DISCOURSE_VERB = wordset(
    "take make go head hang so you ok okay well i youre just now walk stroll keep continue follow"
    " walked proceed face"
)
_DISCOURSE_AFTER = _DISCOURSE_VERB | wordset("skip its youll you pass")
_DISCOURSE_NEXT = _DISCOURSE_VERB | wordset(
    f"{BOUNDARY} then first theyre there they sorry is its once next start to back straight look"
    " starting hook swing bear veer it here youll you will itll"
)


# "right" as heard: the word and its homophones, before normalisation maps them
_RIGHT_HEARD = wordset("right rite write wright")
# Hesitations and connectives after which an opening "right" acknowledges the question.
_ACK_NEXT = wordset("so well okay ok alright yeah um umm uh uhm hum hmm er erm")
# A clause with its own subject after "right and (then)": "right, and then it's on the left".
_CLAUSE_OPENER = wordset(
    "when once it its itll theres there i im ive id ill you youll right rite write wright"
)
# An aside after the opening "right": "right, I've never been there", "right, if I remember …"
_ASIDE = wordset("i im ive id ill if not")
_OH = wordset("oh ah ahh")
# Subjects opening their own clause after "right": "right, it's the double doors ahead".
_SUBJECT = wordset("it its itll youll theres")
_SIDES_HEARD = _RIGHT_HEARD | wordset("left lift")
_STRAIGHT_ON = wordset("straight forward ahead forwards")  # (not "down": "right down the hall")
# After "right and (then)": a hesitation, an aside or a place ("right and then at the corner …")
_AND_NEXT = _ACK_NEXT | _ASIDE | wordset("as at room")


def opening_acknowledgement(raw: list[str]) -> int:
    """How many of the reply's first ``raw`` words (lower-case, apostrophes gone, ``|`` for
    punctuation) are an acknowledging "right" rather than a turn; ``0`` when none is.

    Replying to a question, "right" first is agreement as often as a direction. It is agreement
    when what follows is a hesitation or connective ("right so turn around first", "right right,
    um …"), an aside ("right, I've never been there", "right, if I remember …"), a clause with its
    own subject ("right, the room is on your right"), "and (then)" before such a clause or a place
    ("right and then it's on the left", "right and then at the first corridor …"), a turn of
    its own ("right, turn around") or a route that sets off straight before any side is said
    ("right, walk straight about fifty steps"). Hesitations before it ("oh right, …") are
    dropped with it. "right and take the hall on your left", "right at the end" and "right then
    left" stay turns (the reading of :func:`read_right`).
    """
    said = [w for w in raw[:10] if w != BOUNDARY]
    lead = 0  # hesitations before it: "oh right, …", "so right and …"
    while lead < len(said) and said[lead] in _ACK_NEXT | _OH:
        lead += 1
    n = lead
    while n < len(said) and said[n] in _RIGHT_HEARD:
        n += 1
    if n == lead or n == len(said):
        return 0
    nxt = said[n]
    rest = said[n + 1 :]
    if nxt == "and":
        while rest and rest[0] in {"and", "then", "them"}:
            rest = rest[1:]
        acknowledged = bool(rest) and (
            rest[0] in _CLAUSE_OPENER or rest[0] in _AND_NEXT or _has_subject(rest)
        )
    else:
        turns = nxt == "turn" and rest[:1] in (["around"], ["back"])
        subject = _has_subject(said[n:]) or nxt in _SUBJECT  # "right, the room is on your right"
        acknowledged = nxt in _ACK_NEXT or nxt in _ASIDE or turns or subject
    acknowledged = acknowledged or _sets_off_straight(said[n:])
    if not acknowledged:
        return 0
    seen = 0  # the index in ``raw`` just past the n-th word that is not ``|``
    for i, w in enumerate(raw):
        seen += w != BOUNDARY
        if seen == n:
            return i + 1
    return 0  # unreachable: ``said`` holds n words of ``raw``


def _has_subject(rest: list[str]) -> bool:
    """Whether ``rest`` opens with a noun phrase that is the subject of its own clause ("the
    room is …", "the power lab is on your right")."""
    return rest[:1] in (["the"], ["a"]) and bool({"is", "are"} & set(rest[1:5]))


def _sets_off_straight(rest: list[str]) -> bool:
    """Whether the words after an opening "right" set off straight on their own before any side
    is said ("right, walk straight about fifty steps", "right and from here carry on straight"):
    the route then starts straight, so the "right" before it was agreement, not a first turn."""
    for w in rest[:6]:
        if w in _SIDES_HEARD:
            return False
        if w in _STRAIGHT_ON:
            return True
    return False


def read_right(prev: str, nxt: str, after: str, *, reached: bool = False) -> list[str]:
    """``["right"]`` where "right" between ``prev`` (already read) and ``nxt`` ``after`` is a
    direction, ``[]`` where it is a discourse marker, an intensifier or a stray word.

    ``prev`` is ``""`` at the start of the reply and ``|`` after a clause break; ``reached``: the
    clause before the break reached a place ("go all the way down, then right": a turn).
    """
    if prev == "" and nxt == "right":
        return []  # "right right, so, turn right": agreement opening a reply
    if reached:
        return ["right"]
    if (prev == "" and nxt in _DISCOURSE_NEXT) or (prev == BOUNDARY and nxt in _DISCOURSE_VERB):
        return []  # "right, take a left": a discourse marker
    if nxt in {"at", "into"} and (after == "next" or (after[:1] == "o" and after[1:].isdigit())):
        return ["right"]  # terse: "then right at next hall", "right into next corridor"
    if prev == "" and (nxt == "at" or (nxt, after) == ("after", "that")):
        return []  # "right, at the corner go right", "right, after that, …" (a reply's opening)
    if prev in {"", BOUNDARY} and nxt == BOUNDARY and after in _DISCOURSE_AFTER:
        return []  # "… and right, skip the first right": a discourse marker between clauses
    if nxt == "away" and prev not in DIRECTION_LEAD:
        return []  # "sorry, right away go down this hall": at once
    if prev in CORRECTING or (prev[:1] == "o" and prev[1:].isdigit()):
        return ["right"]  # "I mean right there" (corrected), "the first right from there"
    if prev in DIRECTION_LEAD or (nxt, after) == ("after", "that"):
        return ["right"]  # ("scratch that, right after that": a direction)
    if nxt == "next" and after != "to":
        return ["right"]  # "skip the first right next …"; only "right next to" is emphasis
    if prev in _BENDING and nxt not in _PLACING:
        return ["right"]  # "it hooks right up there": the way it bends (not "bends right by …")
    if nxt in LANDMARK_NEXT and prev in _BY_LEAD and after not in _ROUTE_NOUN:
        return []  # "it's ahead of you right the fountain": "right by", "by" lost
    if nxt in _INTENSIFIED and not (nxt in {"at", "after", "past", "on"} and after in {"the"}):
        return []  # "right in front of you", "right there"
    if nxt in {"at", "after", "past", "on"} and prev in {"is", "its", "be", "it", "thats"}:
        return []  # "it's right at the end"
    if prev in {"thats", "is", "be"} and nxt in {BOUNDARY, "", "and"}:
        return []  # "that's right"; "it'll be right, in front of you" (an intensifier)
    if (
        prev in {"its", "was"}
        and nxt in {BOUNDARY, "and"}
        and after in _INTENSIFIED - {"after", "from"}
    ):
        return []  # "it's right, in front of you" (but "it's right, not left")
    if nxt in _NEW_INSTRUCTION and prev in _STRAY_AFTER:
        return []  # a stray "right" (the recogniser inserts it): "at the t right take a right"
    return ["right"]
