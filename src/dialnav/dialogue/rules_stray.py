"""Words a speech recogniser inserts into a route phrase, dropped where the phrase cannot take them.

Whisper on synthetic speech inserts short words that carry no route information ("it", "and",
"the", "i'll", "got", "with", "car", "light", …) into the middle of tight phrases: "past the it
opening", "the corridor swings it left", "at and the end", "the hall i'll opens", "no car sorry
right". Such a word splits the phrase the parser reads, or (for "and") breaks the clause in two.
Each tight phrase is a pair of word classes that stand next to each other with nothing between
them in speech — a determiner and the noun it names, a preposition and its determiner, a verb of
moving and its direction, a hallway and what it does, two correction markers — so a stray word
found between such a pair is dropped; everywhere else it is kept ("follow it around", "turn left
and at the end", "the room with the red door").
"""

from __future__ import annotations

from typing import Final

from dialnav.dialogue.rules_cues import wordset
from dialnav.dialogue.rules_numbers import CARDINALS

__all__ = ["drop_strays"]


# Words the recogniser inserts (apostrophes are already gone: "i'll" is "ill").
_LIGHT_IS_RIGHT = wordset("the a your to on swing hang hook make take bear veer turn")
_STRAY: Final = wordset(
    "it and the a to for in with i im ill you them my got want car whole light"
    " there going are all on that now or out were key hundred make"
)
_DETERMINER = wordset("the a an your this these")  # not "that", "its": "after that it (it's) right"
_HALL = wordset(
    "hall halls hallway hallways corridor corridors passage passages walkway walkways aisle aisles"
    " opening openings"
)
# What a determiner names on a route: "the [it] opening", "the [whole] t", "the [it] second".
_NAMED = _HALL | wordset(
    "intersection junction crossing corner bend curve end t elevator elevators lift stairs first"
    " second third fourth fifth next last left right other way door doors room office far very"
)
_PREPOSITION = wordset(
    "on at to past pass around round by into onto through toward towards passing skip"
)
_SIDES = wordset("left right")
_MOVING = wordset(
    "go going goes turn turning stay keep bear veer swing swings bend bends curves jogs come coming"
    " hang head heading get back take make look pass past ignore skip flip spin branch step"
    " stepping walk walking duck"
)  # not "follow": "follow it around" is the phrase itself
_DIRECTION = _SIDES | wordset("straight forward around round back ahead to")
_HALL_DOES = wordset(
    "turns bends curves swings opens goes jogs veers splits ends meet meets cross around on to"
)
_BEND = wordset("corner bend curve")
# What a verb takes after "the": "take it the second left", "take and the lift".
_ORDINAL = wordset("first second third fourth fifth sixth next last other")
_TAKEN = _SIDES | _ORDINAL
_RIDDEN = wordset("elevator lift stairs")
_COUNT = wordset("two three four five couple few")
_COUNTED = wordset(
    "halls hallways corridors passages walkways aisles openings lefts rights doors intersections"
)
_UNITS = wordset("feet foot meters metres yards steps")
_TAKES_IT = wordset("take ride follow bring")  # "take it to two": "it" is the elevator
_LIGHT_NEXT = _DIRECTION | _DETERMINER | wordset("direction on")
_PASSING = wordset("pass past passing skip skipping by ignore")
_BRANCHING = _PASSING | wordset("take taking")
_MOVING_THROUGH = wordset("past by into through off")  # "walk [it] past the lockers"
_PLACES = wordset("elevator elevators lift lifts office room place door")
_THERE_AFTER = wordset("to from right left over out be is its")  # "right there", "go to there"
_MARKER = wordset("no sorry wait oops actually nope")
# Fixed compounds: "t junction", "u turn", "in front of", "be facing", "turn around".
_COMPOUND: Final = {
    "t": wordset("junction intersection"),
    "u": wordset("turn"),
    "front": wordset("of"),
    "once": wordset("you youre your"),
    "go": wordset("any"),
    "way": wordset("left right around"),
    "after": wordset("that"),
    "turn": wordset("around round"),
    "i": wordset("mean"),
    "dont": wordset("take turn go make"),
    "get": wordset("yourself"),  # "get [it] yourself to the second"
    "yourself": wordset("to"),  # "get yourself [there] to the first"
    "never": wordset("been"),
    "will": wordset("be"),  # "it will [there] be"
    "keep": wordset("going"),  # "keep [are] going"
    "in": wordset("front"),
    "you": wordset("get reach hit come see step"),  # "when you [are] get to the end"
    "ahead": wordset("and"),  # "go ahead [you] and turn"
    "theres": _DETERMINER,  # "there's [it] the study area"
    "ignore": wordset("it that"),  # "ignore [you] it"
    "follow": wordset("the"),  # "follow [you] the curve"
    "be": wordset("facing on to in"),  # "it'll be [you] to your left"
    "make": wordset("a"),
    "all": wordset("the"),  # "go all [hundred] the way"
    "about": wordset("face"),  # "you gotta about [there] face"
    "level": frozenset(CARDINALS),  # "down to level [now] one"
    "floor": frozenset(CARDINALS),
}
# What an ordinal or a side names: "the first [or] opening", "the other [and] way".
_ORDINAL_NAMES = _HALL | _SIDES | wordset("way turn door doors one room office")


# After these "going" is the verb itself: "keep going right by the lockers".
_GOING_AFTER = wordset("keep keeps kept key get start started continue just on want")
# What a stray "going" is followed by, words a moving "going" never is: "let [going] me think",
# "sorry [going] i don't know", "when you [going] get to" (misheard route words are not listed:
# "going laughed" is "going left").
_NOT_GOING = wordset(
    "i me my mine you we he she they him her them get gets got turn take make have has had let see"
    " head go goes keep think know mean im ive id ill youll youre its is was were be at so when"
    " once should dont swing hang hook ends"
)


def drop_strays(words: list[str]) -> list[str]:
    """``words`` (lower-case, fillers gone) without the stray words inside tight phrases."""
    out: list[str] = []
    n = len(words)
    for i, w in enumerate(words):
        if w in _DETERMINER and out and out[-1] in _DETERMINER:
            continue  # "to the an end", "the a aisle": one of them is a stray
        if w == "going" and _going_nowhere(out[-1] if out else "", words[i + 1 :]):
            continue
        if w in _STRAY and out and i + 1 < n and _may_stray(w, out[-1], words[i + 1 :]):
            after = words[i + 2] if i + 2 < n else ""
            if _tight(
                w, out[-1], words[i + 1], after, branch=bool(_BRANCHING.intersection(out[-4:]))
            ):
                continue
        out.append(w)
    return out


def _may_stray(w: str, prev: str, following: list[str]) -> bool:
    """Whether ``w`` may be a stray at all after ``prev``, before ``following``: "all the way",
    "from there", "right there", "keep going", "a hallway going left", "make that left", "the hall
    that turns" are phrases of their own."""
    if w in {"it", "that"} and following[:1] == [w]:
        return False  # "ignore it it": one of the two is said, the repeat is dropped later
    if w == "all":
        return following[:2] != ["the", "way"]
    if w == "there":  # (but "right there", "over there"; "go right [there] no, sorry, left")
        marked = following[0] in _MARKER and bool(_SIDES.intersection(following[1:3]))
        return marked or prev not in _THERE_AFTER
    if w == "make":  # "turn [make] left", "a right [make] no", "two [make] halls", "the other
        # [make] way" (but "you're going to make a left", "make two lefts")
        return (
            (prev in {"turn", "go", "going"} and following[:1] in (["left"], ["right"]))
            or (prev in _SIDES and following[0] in _MARKER)
            or (prev in _COUNT and following[0] in _COUNTED)
            or (prev == "other" and following[0] == "way")
            or (prev == "dont" and following[0] == "take")
            or (prev in _DETERMINER and following[0] in _SIDES)  # "to the [make] left"
            or following[0] in {"opens", "turns", "bends"}  # "when a corridor [make] opens"
        )
    if w == "hundred":  # "two hundred", "room to [two] hundred"
        return prev not in CARDINALS and prev not in {"a", "to", "too", "for"}
    if w == "that":  # "make that left" (a correction), "the hallway that goes left"
        return prev != "make" and prev not in _HALL and prev not in _BEND
    return w != "going" or not _going_verb(prev)


def _going_verb(prev: str) -> bool:
    """Whether "going" after ``prev`` is the verb itself: "keep going", "a hallway going left"."""
    return prev in _GOING_AFTER or prev in _HALL or prev == "way"


def _going_nowhere(prev: str, following: list[str]) -> bool:
    """Whether a "going" after ``prev`` is a stray by what follows it: "let [going] me think"."""
    if not following:
        return False
    if (prev == "get" and following[0] in {"off", "out"}) or (
        (prev, following[0]) == ("one", "eighty")
    ):
        return True  # "when you get [going] off", "do a one [going] eighty"
    if prev == "on" and following[0] == "the" and following[1:2] and following[1] in _SIDES:
        return True  # "it's on [going] the right"
    if _going_verb(prev):
        return False
    if prev in _DETERMINER:
        return True  # "the [going] farmer"
    return following[0] in _NOT_GOING


def _tight(w: str, prev: str, nxt: str, after: str, *, branch: bool) -> bool:
    """Whether ``prev`` and ``nxt`` (then ``after``) form a phrase that takes no word ``w``.

    ``branch``: a verb of passing or taking a branch came just before ("pass the hallway [it] on
    …", "take the corridor [it] on your right").
    """
    if nxt in _COMPOUND.get(prev, ()):
        if prev == "all":
            return after == "way" and w != "and"  # (but "the third room all on the right")
        return prev != "way" or w != "and"  # (but "on the way and left at the next opening")
    if w == "light":  # a stray before a direction or a phrase ("go light around", "follow light
        # the hall"); "right" misheard after a side's lead or elsewhere ("to your light next")
        return nxt in _LIGHT_NEXT and prev not in _LIGHT_IS_RIGHT
    if nxt in _UNITS and prev not in _DETERMINER and prev not in _PREPOSITION:
        return True  # "fifty the feet" (but "at the feet junction": the "t")
    if w in {"it", "that"} and (
        (nxt in {"around", "round"} and prev not in {"turn", "look", "flip", "spin"})
        or (nxt == "to" and prev in _TAKES_IT)
    ):
        return False  # "(follow) it around", "take it to two"
    if prev in _DETERMINER and nxt in _NAMED:
        return True  # "past the it opening"
    if prev in _SIDES and nxt in {"turn", "turns"} and w in _DETERMINER:
        return True  # "walk past the right [the] turn"
    if prev == "back" and nxt == "the" and after == "way":
        return True  # "go back [to] the way you came"
    if w == "the" and (
        (prev == "other" and nxt in {"way", "direction", "side"})
        or (prev == "turn" and nxt == "back" and after in {"around", "round"})
    ):
        return True  # "no, the other [the] way", "turn [the] back around"
    if w == "there" and (
        (prev in {"down", "up"} and nxt in _DETERMINER and after in _HALL)
        or (nxt == "is" and (prev in _HALL or prev in _PLACES))
    ):
        return True  # "go down [there] the aisle", "the elevator [there] is on your left"
    if w == "it" and prev == "opens" and nxt == "on":
        return True  # "when a passage opens [it] on your left"
    if prev in _BEND and nxt in _SIDES and w not in {"to", "and"} and w not in _DETERMINER:
        return True  # "follow the curve [it] left", "the curve [you] right"
    if (
        prev == "it"
        and nxt in _HALL_DOES
        and nxt not in {"on", "to", "around"}
        and w in {"and", "on"}
    ):
        return True  # "follow it where it [and] bends", "where it [on] stops"
    if w == "to" and (
        (prev in {"around", "round"} and nxt == "the" and after in _BEND)
        or (prev == "go" and nxt == "ahead")
    ):
        return True  # "go around [to] the corner", "go [to] ahead and hang a right"
    if prev == "take" and w == "on" and nxt in {"the", "a"}:
        return True  # "take [on] the hallway on your left"
    phrase_word = w in _DETERMINER or w in {"to", "on"}  # "around to the left", "go the end" (to)
    named = (prev in _ORDINAL and nxt in _ORDINAL_NAMES) or (prev in _SIDES and nxt in _HALL)
    if named and w not in _DETERMINER and w not in {"to", "that", "and", "going"}:
        # (but "next, the hall turns", "next, that hallway", "the first two halls", "first,
        # going right")
        return True  # "the first [or] opening", "the second [are] right", "the left [it] opening"
    if (
        prev in _PREPOSITION
        and (nxt in _DETERMINER or nxt in {"level", "floor"})
        and not phrase_word
    ):
        return True  # "at and the end", "on i'll the left", "down to and level four"
    if (
        prev in _MOVING
        and (
            not phrase_word
            or (w == "on" and nxt in {"a", "the"} and after in _ORDINAL)
            or (w == "to" and prev == "take" and after in _RIDDEN)
        )
        and (
            nxt in _DIRECTION
            or (
                nxt in {"a", "an", "the"}
                and (after in _TAKEN or (prev == "take" and after in _RIDDEN))
            )
        )
    ):
        return True  # "the corridor swings it left", "stay i straight", "take it the first left"
    if (
        prev in _MOVING
        and not phrase_word
        and ((nxt == "all" and after == "the") or nxt in _MOVING_THROUGH)
        and (w != "it" or (prev not in _TAKES_IT and prev not in _PASSING))
    ):  # (but "ignore it past the copy room", "take it by the stairs")
        return True  # "turn [it] all the way around", "you'll walk [it] past", "branch [it] off"
    if not phrase_word and (
        (prev == "off" and nxt == "to" and after in {"the", "your"})
        or (prev in {"hit", "reach"} and nxt in _DETERMINER)
        or (prev in _MARKER and nxt == "the" and after == "other")
        or (prev in _ORDINAL and nxt in _MARKER)
        or (prev == "right" and (nxt == "into" or (nxt == "in" and after == "front")))
    ):
        return True  # "branch off [it] to the left", "hit [it] the wall", "no [it] the other way"
    counting = prev in _PASSING or prev in _COUNT or prev in {"count", "let"}
    if counting and (nxt in _COUNT or nxt in _COUNTED) and w != "to":
        return True  # "pass it two halls", "two it lefts"
    if prev in _COUNT and nxt in _SIDES and w not in _DETERMINER and w not in {"to", "and"}:
        return True  # "past two [are] left turns" (but "around the corner two [to] the left")
    if prev in _COUNTED and nxt in {"on", "go", "to"} and w != "and" and (w, nxt) != ("it", "on"):
        return True  # "two walkways [on] go by", "two corridors [all] on your left"
    bending = prev in _HALL_DOES and prev not in {"on", "to", "around"}
    if bending and (nxt in _SIDES or nxt in {"to", "around", "round"}) and w != "and":
        return True  # "the hallway bends [all] to the left", "it'll jog [you] right"
    if (prev in _HALL or prev in _BEND) and nxt in _HALL_DOES:
        # "the hall i'll opens", "the corner and to the right"; before "on" a hallway's "it" and
        # "and" are strays only for a branch passed: "at the next hallway it (it's) on the left",
        # "into the walkway and on your right is the door"
        if w == "to" and nxt == "on":  # "the hallway [to] on your left" (not "corner to on left")
            return after not in _SIDES
        return branch or nxt != "on" or w not in {"it", "and"}
    if prev in _SIDES and nxt in _MARKER:
        return True  # "left a no right" ("uh" heard as "a")
    return prev in _MARKER and (nxt in _MARKER or nxt in _SIDES)  # "no car sorry right"
