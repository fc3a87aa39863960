"""Speech-recogniser confusions of route words, repaired in context before the rule parser reads.

Whisper on synthetic speech (the real TTS → ASR pairs the corpus channel was fitted on) mishears
route words as ordinary ones: "straight" as "trade"/"raid"/"rate", "hall" as "hull"/"hole", "t" as
"feet", "bends" as "events", "follow it" as "of it", "left" as "red"/"rest", "is" as
"ruby"/"visit", "it's" as "edit"/"let's"/"this", "of you" as "on you"; and it inserts stray
words ("on the want left"). A word that has another ordinary meaning is repaired only where its
neighbours leave the route word as the one that fits ("go trade ahead", "at the feet junction",
"it's on your rest"); elsewhere it is kept.
"""

from __future__ import annotations

import re
from typing import Final

from dialnav.dialogue.rules_cues import (
    BOUNDARY,
    ELEVATOR_WORDS,
    HALL_WORDS,
    ORDINAL_WORDS,
    PASSING,
    wordset,
)
from dialnav.dialogue.rules_glue import glue
from dialnav.dialogue.rules_numbers import CARDINALS, is_number

__all__ = ["repair"]


# Misrecognitions with no other meaning in directions: always the route word.
_ALWAYS: Final = {
    "straighter": "straight", "straighten": "straight", "trata": "straight",
    "events": "bends", "hull": "hall", "hole": "hall", "holes": "halls", "curb": "curve",
    "visit": "is", "ruby": "is", "rubin": "is",
    "runway": "way", "rammel": "level", "re": "sorry", "assing": "the", "coroner": "corner",
    "clean": "then", "flour": "floor", "ghost": "go", "isle": "aisle",
    "thaimin": "mean", "dome": "go", "caridorm": "corridor", "caridor": "corridor",
    "carridor": "corridor", "afternap": "after that", "afternet": "after that",
    "afternoon": "after that", "buy": "by", "alleymaker": "elevator", "alligator": "elevator",
    "iles": "aisles", "sit": "it", "mend": "bend", "despite": "by", "jarg": "jog",
}  # fmt: skip


_STRAIGHTISH = wordset("trade raid rate trait state")
_BEFORE_STRAIGHT = wordset(
    "go going keep head walk walking continue stay carry its door is ghost just"
)
_AFTER_STRAIGHT = wordset("ahead head had down on from for past through")
_DETERMINER = wordset("the this that")
_SIDE_LEFT = wordset("red rest progress")
_SIDE_LEAD = wordset(
    "your to turn hang go take make on hard sharp past pass skip around"
)  # or "a"/"the" after these
_SIDE_END = wordset(
    f"{BOUNDARY} side hand at from down into turn here after past is its there then and you when"
    " where once it next no sorry wait i or err good just so okay hope out"
)
_FOLLOW_LEAD = wordset(f"{BOUNDARY} just you please then and to should turns bends curves")
_A_FOLLOW_LEAD = wordset("just to turns bends curves")  # "follow" heard as "a" ("just a it")
_ASK_LEAD = wordset(f"{BOUNDARY} you should will youll then just to that")
_ASK_NEXT = wordset("the a an two")
_BRANCH_LEAD = wordset(
    "take pass past skip at turn into down by ignore miss follow along ill get reach see"
)
_STRAY_IT_PREV = wordset("at the to of past pass reach into")
# What "it's" and "is" were heard as, and the words after them that make it so.
_HALL_HEARD = wordset("swing palm in little or we whole")  # "hall", "opening", "corridor" misheard
_HALL_ACTS = wordset("turns bends curves swings opens")
_COUNTED = wordset("the a an next another first second third")
_TURN_VERBS = wordset("take turn go hang make swing hook head bear")
_LOOK_NEXT = wordset("to at for around out like your the left right")
_HEAD_NEXT = wordset("straight down forward ahead up back past")
_WHOLE_NEXT = wordset("ahead the your left right follow and")
_END_LEAD = wordset("the a this that very far its an then and")
_SIDES = wordset("left right")
_ON_KEEP = wordset("the your a an my to top its it this that either both past pass by down up")
_RIGHT_BY = wordset("by in at next there here beside behind past after before near across around")
_OFF_LEAD = wordset("step stepping get getting come coming set setting branch branches peel peels")
_RIDE_WORDS = wordset("up down go get it ride take")
_FLOOR_NEXT = wordset("level floor the one two three four five six seven")
_FLOOR_HEARD: Final = {"prima": "three", "karim": "two", "im": "five"}
_TAKES_THEM = wordset(
    "take took ride use pass past passing skip ignore follow see of by all both between ask tell"
    " find behind beside near"
)
_COMPARING = wordset("more less other rather further farther longer bigger sooner later")
_LIGHT_LEAD = wordset(
    "turn turned turning head heading swing hang hook make take bear veer go no sorry mean next"
    " first second third bends"
    " curves turns swings jogs"
)
_LIGHT_NOUN = wordset("switch switches fixture bulb on off is")
_FOLLOWED = wordset("curve corner bend hall hallway corridor passage walkway aisle")
_AHEAD_NEXT = wordset(f"of {BOUNDARY} a the just")
_STRAY_SHORT = wordset("it i ill and with car want got my the a")
_MY_KEEP = wordset("on to off after in")
_SIDE_KEEP = wordset("far very left right")
_USE_ELEVATOR = wordset("find take use ride fake theres see")
_GO_HEARD = wordset("broke build know ill")
_GO_NEXT = wordset("straight left right down ahead forward past")
_BEFORE_DEAD = wordset("the a hall hallway corridor passage walkway aisle it is")
_ITS_NEXT = wordset("the a on in at straight")
_ITS_HEARD: Final = {
    "edit": _ITS_NEXT, "lets": _ITS_NEXT, "hard": wordset("the a on straight"),
    "this": wordset("the a"),
    "places": wordset("the a on in"), "as": wordset("in on"),
}  # fmt: skip
_AT_PLACE = wordset("end ends t corner bend intersection junction next")
_VEER_NEXT = wordset(f"{BOUNDARY} and then at into once after from")
_THEN_TURNS = _TURN_VERBS - {"head"}  # "so end swing right" (but "so end straight": head)
# What "the first … on your right" names besides a branch; any other word there is a misheard one.
_COUNTED_NOUNS = HALL_WORDS | wordset(
    "halls hallways corridors passages walkways aisles openings door doors doorway doorways room"
    " rooms office offices lab labs one ones turn turns left right lefts rights intersection"
    " junction crossing corner bend curve elevator elevators lift lifts stairs stairwell exit"
    " entrance floor level time thing set way spot classroom bathroom restroom kitchen cubicle"
    " window desk sign painting poster"
)
_SIDE_PHRASE = r"(?:the|your) (?:left|right)\b"  # "the left", "your right"
_MOVE_NEXT = wordset("down up forward ahead straight on along to past through back over")
_OH_NEXT = wordset("sorry like okay ok yeah well")  # "go sorry, first of all …" (oh)
_RIGHT_AFTER = wordset("first second third fourth next")  # "take the first ride"
# Before "of" where it is "of" ("the end of the bend", "sort of the curve") and not "follow"
_OF_KEEP = wordset("end side out middle top rest part sort kind front back outside edge")
_FOLLOW_LEAD_HALL = wordset(f"{BOUNDARY} so then and elevator ways just please")
_BY_LEAD = wordset("right go walk pass")


_WORD_START = r"\b"


def _after(heard: str | tuple[str, ...], *leads: str) -> str:
    """A regex for ``heard`` (a word or phrase, or one of several) said right after one of
    ``leads`` (regexes of fixed width). The words come first and the leads are looked behind at,
    so the search skips quickly past every other word (a lookbehind first is tried everywhere)."""
    words = (heard,) if isinstance(heard, str) else heard
    behind = "|".join(
        f"(?<={_WORD_START if lead[0].isalpha() else ''}{lead} {w})"
        for lead in leads
        for w in words
    )
    return f"(?:{'|'.join(words)})(?:{behind})"


# What "the" is heard as, after and before what: "take on hallway", "go past be opening", "skip
# and first left", "around be corner", "at and end", "to be right", "past it first right" (but
# "you need to and left" is "head left").
_FROM_LEAD = (
    "its",
    "is",
    "be",
    "door",
    "opening",
    "room",
    "hall",
    "hallway",
)  # "door [from] your left"
_PLURAL_HALLS = tuple(f"{hall}s" for hall in sorted(HALL_WORDS))  # "three aisles [from] the left"
_THE_LEAD = ("take", "pass", "past", "skip", "ignore", "around", "round", "at", "down", "into")
_THE_NEXT = (
    "hallway|hall|corridor|passage|walkway|aisle|opening|corner|bend|curve|end|intersection|t"
    "|first|second|third|next"
)


# Misrecognitions spread over several words.
_PHRASES = re.compile(
    # (?<!\w): a word starts here, as \b before a letter, but found faster by the search
    r"(?<!\w)(?:(?P<corridor>car (?:with more|reward|report|over|more|remote|radar|ridor))"
    rf"|(?P<ahead>a head(?= of\b)|{_after('a head', 'straight')}"
    rf"|{_after(('a had', 'a head'), 'its')}(?= a little\b| there\b| \||$))"
    r"|(?P<corridors>karim or)"
    r"|(?P<hang>hangar)|(?P<hook>hooker)"
    rf"|(?P<opening>{_after('open', 'the', 'first', 'next')}(?= on {_SIDE_PHRASE}))"
    rf"|(?P<opening_to>{_after(('open to', 'open into'), 'the', 'first', 'next')}"
    rf"(?= {_SIDE_PHRASE}))"
    rf"|(?P<door_straight>{_after('worst rate', 'the')})|(?P<scratch>crash (?:mat|that|have))"
    rf"|(?P<its>{_after(('a', 'into', 'in a'), 'then', 'and', '[|]')}"
    r"(?= straight (?:ahead|head)\b))"
    r"|(?P<after_it>after the (?:bit|bid|vid) is)"
    rf"|(?P<there_ahead>their head(?= of (?:you|view)\b))|(?P<of_you>{_after('view', 'head of')})"
    rf"|(?P<other_way>{_after('runner way', 'the')})"
    r"|(?P<after_that>after the(?= (?:pass|take|go|head|make|follow|keep|walk|skip|hang|hook)\b))"
    r"|(?P<about_face>(?:im |come )?out face(?! (?:left|right|forward|ahead|straight)\b))"
    rf"|(?P<passage>{_after('pass in', 'the')})"
    r"|(?P<forget>(?:type or|i or|eye or|or) get (?:the|a) rest"
    rf"|{_after(('get the rest', 'get a rest', 'to the rest'), 'i')})"
    rf"|(?P<intersection>(?:end|in|an) or section|{_after('section', 'at the')})"
    rf"|(?P<deadend>{_after(('men', 'man', 'bed', 'event', 'net'), 'at the')} (?:and|end|in))"
    rf"|(?P<end>{_after('and', 'the far')}|{_after(('and', 'an', 'in'), 'the dead')}(?! end\b))"
    rf"|(?P<no>{_after('i know', 'left')}(?= right\b)|{_after('i know', 'right')}(?= left\b))"
    rf"|(?P<eighty>{_after(('a d', 'a b', 'a be'), 'one')})"
    rf"|(?P<stray>{_after('going', 'the first', 'the second', 'the third', 'the next')}"
    r"(?= (?:left|right)\b))"
    rf"|(?P<follow>{_after('it', 'turns', 'bends', 'curves')}"
    r"(?= (?:\||then\b|and\b|so\b|after\b|from\b|until\b|till\b)|$))"
    r"|(?P<all>ill(?= the way (?:around|round|down|to|back|along|through)\b))"
    r"|(?P<in>i(?= front of\b))"
    rf"|(?P<on>them(?= {_SIDE_PHRASE})"
    r"|from(?<!\baway from)(?<!\bcome from)(?<!\bcoming from)(?<!\bcame from)"
    r"(?= your (?:left|right)\b)"
    rf"|{_after('from', 'be', 'opening', 'room', 'door', 'office', 'down', 'its', *_PLURAL_HALLS)}"
    r"(?= the (?:left|right)\b))"
    rf"|(?P<face>{_after('as', 'turn', 'and')}(?= the (?:other|opposite) (?:way|direction)\b)"
    rf"|{_after('as', 'going to', 'gonna')}(?= (?:left|right)\b))"
    r"|(?P<be>mean(?<!\bi mean)(?= facing\b)"
    rf"|{_after('mean', 'itll', 'will', 'youll')}"
    r"(?= (?:right |straight )?(?:in front|on|ahead)\b))"
    rf"|(?P<by>{_after('nice', 'go', 'right')}(?= (?:the|a)\b))"
    rf"|(?P<been>{_after('in', 'never')}(?= to\b))"
    r"|(?P<go>dog(?<!\bthe dog)(?<!\ba dog)(?= (?:left|right|straight|down|past)\b))"
    rf"|(?P<level>{_after('the', 'down to', 'up to')}"
    r"(?= (?:one|two|three|four|five|six|seven)\b(?! of))"
    rf"|{_after('the', 'go to', 'yourself to')}(?= (?:two|three|four|five|six|seven)\b(?! of)))"
    rf"|(?P<that>{_after('they', 'scratch', 'after')})"
    rf"|(?P<as>{_after('it', 'thats')}(?= far as\b))"
    rf"|(?P<youre>{_after('going', 'once')}(?= (?:there|up there|down there|out)\b))"
    rf"|(?P<youre_off>{_after('going', 'once')}(?= the elevator\b))"
    rf"|(?P<its_at>{_after('at', 'there', 'that', 'then', 'and', 'know')}(?= straight ahead\b)"
    rf"|{_after('is', 'right', 'left')}(?= after the\b))"
    r"|(?P<go_ahead>(?:i|the)(?= ahead and\b))|(?P<about>a bout(?= face\b))"
    rf"|(?P<have>{_after('come', 'i')}(?= no idea\b))"
    rf"|(?P<follow_the>{_after(('a', 'of'), 'to', 'youll', 'so', 'down', 'then')}"
    r"(?= the (?:bend|curve)\b))"
    rf"|(?P<i>{_after('is', 'left', 'right')}(?= mean (?:left|right)\b))"
    r"|(?P<where>wearing(?= (?:a|the) \w+ (?:meet|cross)\b))"
    rf"|(?P<it>{_after(('more', 'mord', 'go', 'as', 'a'), 'ignore')}(?= (?:and|after|then)\b| \||$)"
    rf"|{_after(('go', 'did', 'a', 'as', 'more'), 'where', 'then')}"
    r"(?= (?:bends|turns|curves|stops|ends)\b)"
    rf"|(?:more|mord|massive)(?= (?:turns|bends|curves)\b)"
    rf"|{_after(('mord', 'massive'), 'take', 'where')}|{_after('a', 'follow')}(?= around\b)"
    rf"|{_after(('did', 'more'), 'ride', 'take')}(?= (?:down|up)\b))"
    rf"|(?P<scratch_that>{_after(('and', 'mat', 'net', 'afternet', 'it'), 'scratch')}"
    r"(?= (?:left|right)\b))"
    rf"|(?P<the_t>{_after(('that tea', 'on tee', 'that tee'), 'at')}\b)"
    rf"|(?P<to>{_after('into', 'be')}(?= your (?:left|right)\b)"
    rf"|{_after('drop', 'going', 'come')}(?= (?:round|the)\b)"
    rf"|{_after(('drop', 'enter'), 'be', 'go', 'up', 'down')}"
    r"(?= (?:your|one|two|three|four|five|six|seven)\b)"
    rf"|{_after('enter', 'get')}(?= the\b)"
    rf"|{_after('open', 'going')}(?= (?:turn|go|take|make|head)\b)"
    rf"|{_after('open', 'opening')}(?= {_SIDE_PHRASE})"
    rf"|{_after('open', 'look', 'get', 'around', 'round', 'up', 'down', 'bend', 'corner')}"
    r"(?= (?:your|floor|level|the)\b))"
    rf"|(?P<go_out>{_after('i', 'out', 'and', 'going to', 'gonna')}(?= (?:the other|left|right)\b)"
    rf"|{_after('i', *_PLURAL_HALLS)}(?= by\b)"
    rf"|{_after('the', 'gonna', 'going to')}(?= (?:up|down|around|past)\b))"
    rf"|(?P<is>{_after('busy', 'office', 'door', 'room')}(?= the\b)"
    rf"|{_after('in', 'office', 'door', 'room')}"
    r"(?= the (?:last|first|second|third|fourth|fifth) door\b))"
    rf"|(?P<that_at>{_after('it', 'after')}(?= at the\b))"
    rf"|(?P<goes>{_after('go', *sorted(HALL_WORDS))}(?= (?:off|to the)\b))"
    rf"|(?P<off>{_after('after', 'branch')}(?= to\b))"
    rf"|(?P<corner>{_after('corners', 'the')}(?= to the (?:left|right)\b))"
    rf"|(?P<your>{_after('when', 'on')}(?= (?:left|right)\b))"
    rf"|(?P<for>{_after('or', 'button')}(?= the\b))"
    rf"|(?P<a_u>{_after('to you', 'do', 'make')}(?= turn\b))"
    rf"|(?P<end_at>{_after('ends', 'at the')}(?= (?:turn|go|take|make|hang|swing)\b))"
    rf"|(?P<the>{_after(('on', 'be', 'and'), *_THE_LEAD)}(?= (?:{_THE_NEXT})\b)"
    rf"|{_after(('be', 'it'), 'to')}(?= (?:left|right)\b)"
    rf"|{_after('it', 'past')}(?= (?:first|second|third)\b)"
    rf"|{_after('be', 'on')}(?= (?:left|right)\b)"
    rf"|{_after('it', 'take')}(?= (?:first|second|third|elevator|lift)\b)"
    rf"|{_after('it', 'ignore', 'skip')}(?= (?:first|second|third)\b)"
    rf"|{_after('it', 'follow')}(?= (?:bend|curve|corner)\b)"
    rf"|{_after('it', 'by')}(?= (?:next|first|second|third)\b)"
    rf"|{_after('it', 'on')}(?= (?:left|right)\b)"
    rf"|{_after(('that', 'it', 'be'), 'no')}(?= other way\b)|{_after('it', 'all')}(?= way\b)"
    rf"|{_after('that', 'around', 'round')}(?= (?:bend|corner|curve)\b)"
    rf"|{_after('on', 'to')}(?= (?:left|right|first|second|third)\b)"
    r"))\b"
)
_PHRASE_FOR = {
    "corridor": "corridor", "ahead": "ahead", "corridors": "corridors", "hang": "hang a",
    "hook": "hook a", "passage": "passage", "opening": "opening", "opening_to": "opening to",
    "door_straight": "door straight", "about_face": "about face", "scratch": "scratch that",
    "its": "its", "after_it": "after that it is", "after_that": "after that",
    "there_ahead": "there ahead", "of_you": "you", "other_way": "other way",
    "forget": "i forget the rest",
    "intersection": "intersection", "deadend": "dead end",
    "follow": "follow it", "end": "end", "no": "no", "stray": "", "eighty": "eighty",
    "all": "all", "in": "in", "on": "on", "face": "face", "be": "be", "by": "by", "goes": "goes",
    "the": "the", "been": "been", "go": "go", "level": "level", "that": "that", "as": "as",
    "youre": "youre", "where": "where", "it": "it", "about": "about", "have": "have", "i": "i",
    "its_at": "its", "go_ahead": "go", "follow_the": "follow", "scratch_that": "that",
    "go_out": "go", "is": "is", "off": "off", "a_u": "a u", "end_at": "end",
    "youre_off": "youre off", "corner": "corner", "your": "your", "for": "for",
    "the_t": "the t",
    "to": "to", "that_at": "that",
}  # fmt: skip


def repair(words: list[str]) -> list[str]:
    """``words`` (lower-case, fillers gone) with route-word misrecognitions put right."""
    text = " ".join(words)
    if _PHRASES.search(text):
        words = _PHRASES.sub(lambda m: _PHRASE_FOR[m.lastgroup or ""], text).split()
    out: list[str] = []
    n = len(words)
    for i, w in enumerate(words):
        prev = out[-1] if out else BOUNDARY
        nxt = _ALWAYS.get(words[i + 1], words[i + 1]) if i + 1 < n else BOUNDARY
        after = words[i + 2] if i + 2 < n else BOUNDARY
        lead = prev in _SIDE_LEAD or (
            prev in {"a", "the"} and len(out) > 1 and out[-2] in _SIDE_LEAD
        )
        if w == "rest" and out[-2:] == ["on", "the"] and nxt not in {"side", "hand"}:
            lead = False  # "I'm fuzzy on the rest" (but "past the rest", "on the rest side")
        if (
            w in {"you", "that"}
            and out[-2:] in (["at", "the"], ["if", "the"])
            and nxt in _TURN_VERBS
        ):
            fixed = "t" if nxt != "turn" else w  # "at the you take the left" (not "a you turn")
        elif w == "most" and (prev in {"the", "last", "a"} or prev in ORDINAL_WORDS):
            fixed = "door"  # "the last most ahead"
        elif w == "more" and (
            prev in {"the", "a", "next", "another", "last"} or prev in ORDINAL_WORDS
        ):
            # "take the first more on your left" (corridor) / "it's the third more on the left"
            fixed = "corridor" if _BRANCH_LEAD.intersection(out[-4:]) else "door"
        else:
            branch = bool(_BRANCH_LEAD.intersection(out[-3:]))
            before = out[-2] if len(out) > 1 else BOUNDARY
            glued = glue(w, prev, nxt, after)  # the small words first, then the route words
            fixed = (
                glued
                if glued is not None
                else _one(
                    w, prev, nxt, after, side_lead=lead, branch_lead=branch, out_before=before
                )
            )
        out.extend(fixed.split())
    return out


def _one(
    w: str,
    prev: str,
    nxt: str,
    after: str,
    *,
    side_lead: bool,
    branch_lead: bool,
    out_before: str = BOUNDARY,
) -> str:
    """The repaired word ``w`` between ``prev`` (already repaired) and ``nxt``; ``""`` drops it.

    ``side_lead``: the words before ``w`` are the ones a side follows ("on your", "hang a");
    ``branch_lead``: a verb that takes a branch came just before ("pass the …", "take the …");
    ``out_before``: the repaired word before ``prev``.
    """
    if w in _ALWAYS:
        return _ALWAYS[w]
    if w == "left" and prev in {"the", "your", "a"} and nxt == "right" and after not in _RIGHT_BY:
        return "next"  # "take the left right": "next" heard as "left" (not "on the left right by")
    if w in _HALL_HEARD and prev in {"the", "a"} and nxt in _HALL_ACTS:
        return "hall"
    if w in _HALL_HEARD and prev == "the" and nxt in {"cross", "meet", "intersect"}:
        return "halls"  # "where the palm cross"
    if w in _HALL_HEARD and prev == "the" and out_before == "of" and nxt == BOUNDARY:
        return "hall"  # "it's at the end of the palm"  # "the or turns, follow it"
    if prev == "straight" and nxt == "ahead" and w not in {"its", "is", "and", "then"}:
        return ""  # an inserted word: "the door straight with ahead"
    if w in _HALL_HEARD and prev in _COUNTED and nxt in {"on", "to"} and branch_lead:
        return "hall"  # "pass the swing on your left", "go past the in on your right"
    if w == "up" and prev == "the" and nxt in HALL_WORDS:
        return ""  # "pass the up hallway on your left"
    if w == "the" and prev in {"at", "if"} and nxt in _TURN_VERBS:
        return "the t"  # the "t" dropped: "at the take the right"
    if w == "if" and nxt == "the" and after in _TURN_VERBS | {"you", "that"}:
        return "at"  # "if the take a left"
    if w in {"head", "had"} and prev in {"its", "is", "straight", "dead"} and nxt in _AHEAD_NEXT:
        return "ahead"  # "it's head of you", "it's had a little ways"
    if (w == "left" and prev in {"after", "done"}) or (
        w in {"mat", "net", "not"} and prev == "after"
    ):
        return "that"  # "once you've done left", "after mat, swing left" (that)
    if w == "look" and (prev == "next" or prev in ORDINAL_WORDS) and nxt not in _LOOK_NEXT:
        return "left"  # "take the first look"
    if w in {"head", "had"} and prev in {"door", "doors", "room", "office"}:
        return "ahead"  # "the last door head"
    if w == "go" and prev in {"your", "the"} and nxt in {"left", "right"}:
        return ""  # "it's on your go right"
    if w == "always" and prev in {"too", "to", "two", "three", "four", "the", "pass", "skip"}:
        return "hallways"  # "skip too always on your right"
    if w == "move" and prev in {"a", "the", "im"} and nxt not in _MOVE_NEXT:
        return "new"  # "a move bicycle", "i'm move here myself"
    if w == "ride" and (
        nxt == "into"
        or (nxt == "not" and prev != BOUNDARY)
        or (nxt in {"turn", "turns"} and prev in CARDINALS)
        or (prev in _RIGHT_AFTER and out_before == "the")
        or (prev == "way" and nxt in {BOUNDARY, "and", "then", "its"})
    ):
        return "right"  # "you'll run ride into it", "take the first ride", "past three ride turns"
    if w == "go" and prev == BOUNDARY and nxt in _OH_NEXT:
        return "oh"
    if w == "go" and (
        (prev == "see" and nxt in {"on", "in"})
        or (nxt in {"bends", "curves", "turns", "swings"} and prev in {"and", "are", "then"})
        or (prev in {"ride", "take"} and nxt in {"up", "down"})
    ):
        return "it"  # "you'll see go on your right", "and go bends, go with it", "ride go up"
    if (
        w == "of"
        and nxt in {"the", "this", "that"}
        and (
            (after in {"bend", "curve"} and prev not in _OF_KEEP)
            or (after in HALL_WORDS and prev in _FOLLOW_LEAD_HALL)
        )
    ):
        return "follow"  # "so of the bend to the right", "off the elevator, of this passage"
    if w == "on" and (
        (prev == "forget" and nxt == "rest")
        or (prev in {"follow", "around"} and nxt in {"bend", "curve", "corner"})
        or (prev == "all" and nxt == "way")
        or (prev == "for" and nxt in ORDINAL_WORDS)
    ):
        return "the"  # "i forget on rest", "follow on bend", "go all on way down"
    if (
        w == "i"
        and prev in _BY_LEAD
        and (nxt in {"a", "an", "some"} or nxt in CARDINALS or (prev == "right" and nxt == "the"))
    ):
        return "by"  # "keep going straight right i a row of chairs", "go i two hallways"
    if w == "adjust" and nxt in _STRAIGHTISH | {"straight", "go", "keep"}:
        return "just"
    if w == "what" and prev == "your":
        return "left"  # "there's an elevator to your what"
    if w == "light" and nxt in _SIDES:
        return ""  # an inserted word: "the opening on the light right"
    if w == "light" and (
        (side_lead and nxt in _SIDE_END) or (prev in _LIGHT_LEAD and nxt not in _LIGHT_NOUN)
    ):
        return "right"  # "it's on your light", "swing light", "left, no light"
    if w in _STRAY_SHORT and prev in PASSING and nxt in {"the", "a", "an", "your"}:
        return ""  # an inserted word: "walk past and the left turn", "keep going past i the first"
    if w == "with" and prev in PASSING and (nxt in {"first", "next"} or nxt in ORDINAL_WORDS):
        return "the"  # "go by with first left"
    if w in _STRAY_SHORT - {"a", "the"} and prev in _TURN_VERBS and nxt in _SIDES:
        return ""  # an inserted word: "turn i'll left"
    if w in _STRAY_SHORT and prev == "t" and nxt in {"junction", "intersection"}:
        return ""  # an inserted word: "at the t it junction"
    if w in _STRAY_SHORT and (prev == "next" or prev in ORDINAL_WORDS) and nxt in _SIDES:
        return ""  # an inserted word: "skip the first it left"
    if w == "with" and nxt in _SIDES and prev not in {"go", "along"}:
        return ""  # an inserted word: "turn with right"
    if w == "ill" and _followed_thing(nxt, after):
        return "follow"  # "i'll it around", "i'll the curve"
    if w == "fright":
        return "right" if prev != BOUNDARY else ""  # "turn fright"; a lone one opens a sentence
    if w in _STRAIGHTISH and (prev in _BEFORE_STRAIGHT or nxt in _AFTER_STRAIGHT):
        return "straight"  # "go trade ahead", "it's the door state head"
    if w == "end" and prev == BOUNDARY and nxt in _HEAD_NEXT:
        return "head"  # "end straight down the hallway" opening a clause
    if (
        w == "end"
        and prev in {"so", "and"}
        and (nxt in _THEN_TURNS or (prev, nxt) == ("and", "the"))
    ):
        return "then"  # "go down this hallway so end swing right", "and end the elevator is …"
    if (
        w == "we"
        and prev == "the"
        and nxt in {"around", "turns", "bends", "curves", "swings", "on"}
    ):
        return "hall"  # "follow the we around to the right"
    if w == "whole" and (nxt in _WHOLE_NEXT or prev in {"straight", "left", "right"}):
        return ""  # an inserted word: "the door straight whole ahead"
    if w == "end" and nxt in {"left", "right"} and prev not in _END_LEAD:
        return "head"  # "you'll want to end left at the next opening"
    if w == "ill" and prev in {"the", "a"}:
        return ""  # an inserted word: "at the ill t"
    if w == "we" and (
        prev == "other" or (prev == "the" and nxt in {"down", "to", "you", BOUNDARY})
    ):
        return "way"  # "all the we down"
    if w == "wall" and nxt == "the" and after == "way":
        return "all"  # "take that wall the way to the end"
    if w in {"at", "for"} and prev == "where" and nxt in {"stops", "ends", "splits", "bends"}:
        return "it"  # "where at stops"
    if w in {"feet", "d", "ti", "teeth"} and prev in {"the", "a", "these"}:
        return "t"  # "at the feet junction"
    if w in {"key", "team"} and prev == "the" and out_before in {"at", "if"}:
        return "t"  # "at the key, go ahead and take a left"
    if w in {"eye", "dial"} and (prev in _DETERMINER or prev in _COUNTED):
        return "aisle"
    if w == "after" and prev in {"get", "off", "come"} and nxt in {"the", "a", "an"}:
        return "to"  # "when you get after the hall on the left"
    if w == "after" and nxt in _TURN_VERBS:
        return BOUNDARY  # "after (that) turn right": a dropped "that"
    if w == "my" and nxt in {"your", "the", "you", "new", "a"} and prev not in _MY_KEEP:
        return "on"  # "the help desk my your right": "on" heard as "my"
    if w == "my" and nxt in {"bad", "mistake", "fault"}:
        return "my"  # "left, my bad, right": a correction
    if w == "my":
        return "that" if prev == "after" else "the"  # "on my right", "after my" (after that)
    if (
        (w in {"of", "ill", "load", "ouch", "aro"} or (w == "a" and prev in _A_FOLLOW_LEAD))
        and nxt == "it"
        and (prev in _FOLLOW_LEAD or (w == "of" and after == "around"))
    ):
        return "follow"  # "the hallway turns, just of it", "you need to just a it"
    if (
        (prev in ORDINAL_WORDS or prev == "next")
        and out_before == "the"
        and nxt in {"on", "to"}
        and after in {"your", "the"}
        and branch_lead
        and w not in _COUNTED_NOUNS
    ):
        return "hall"  # "at the first i'll on your right", "pass the first tile on your left"
    if w == "lot" and prev == "a" and out_before in _TURN_VERBS and nxt not in {"of", "more"}:
        return "left"  # "hook a lot" (but "take a lot of turns")
    if w == "dead" and prev == "the" and nxt in _TURN_VERBS | {"you", "youll"}:
        return "dead end"  # "at the dead turn left" ("end" not heard)
    if w == "turn" and prev == "around" and nxt in _SIDES and out_before in _FOLLOWED:
        return "to the"  # espeak: "follow the hallway around turn right" (around to the right)
    if w == "it" and prev in PASSING and nxt in HALL_WORDS:
        return "the"  # "pass it opening on the left"
    if w == "as" and nxt == "the" and after in HALL_WORDS and prev in {"that", "and", BOUNDARY}:
        return "pass"  # "after that, as the opening on the right"
    if w == "net" and nxt in {"end", "ends", "ahead"}:
        return "dead"  # "when the corridor net ends", "the lifts are net ahead"
    if w in {"ends", "means"} and (
        nxt == "follow" or (nxt in {"go", "stay", "stick"} and after == "with")
    ):
        return "bends"  # "it ends, go with it" (but "where the hall ends go left")
    if w == "spend" and nxt in {"around", "round"}:
        return "spin"
    if w == "foot" and prev in {"the", "its"} and nxt in {"door", "room", "office", "one"}:
        return "fourth"  # "it's the foot door on your left"
    if w == "key" and nxt in {"going", "walking", "straight", "on"}:
        return "keep"
    if w == "ask" and nxt in _ASK_NEXT and prev in _ASK_LEAD:
        return "pass"  # "you should ask the walkway on your left"
    if w == "fake" and nxt in {"a", "the", "your", "left", "right", "it"}:
        return "take"
    if w in _SIDE_LEFT and side_lead and nxt in _SIDE_END:
        return "left"  # "it's on your rest", "hang a red at …"
    if w in {"were", "bare"} and nxt in {"left", "right"}:
        return "veer" if w == "were" else "bear"
    if (
        w == "be"
        and nxt in _SIDES
        and prev in {"and", "please", "then", "just"}
        and (after in _VEER_NEXT)
    ):
        return "veer"  # "go ahead and be right, and then …" (but "it'll be right there")
    if w == "elevators" and nxt == "kind" and after == "of":
        return "are"  # "the lights lift's kind of dim there"
    if w == "par" and nxt in {"by", "till", "until", "all", "straight", "past", "down"}:
        return "go"  # "let two walkways par by"
    if (
        w in {"new", "you", "view", "few", "huge"}
        and nxt == "turn"
        and prev in {"a", "the", "make", "do", "an"}
    ):
        return "u"  # "make a you turn"
    if w in {"never", "then"} and prev in _BEFORE_DEAD and nxt in {"end", "ends", "ahead", "had"}:
        return "dead"  # "at the never end"
    if (
        w == "long"
        and nxt in {"the", "your", "you"}
        and prev not in {"a", "all", "how", "so", "as"}
    ):
        return "on"  # "the first room long the right"
    if w == "on" and prev == "front" and nxt in {"you", "the", "your"}:
        return "of"  # "right in front on you"
    if (
        w in {"half", "has", "if"}
        and nxt == "the"
        and (after in _AT_PLACE or after in ORDINAL_WORDS)
    ):
        return "at"  # "half the end of the hall"
    if w in _ITS_HEARD and nxt in _ITS_HEARD[w]:
        return "is" if w in {"places", "as"} and prev != BOUNDARY else "its"  # "edit the door …"
    if w in {"tired", "after"} and prev in _RIDE_WORDS and _floor_follows(nxt, after):
        return "to"  # "ride it up tired level five"
    if w == "flow" and (nxt in _FLOOR_NEXT or is_number(nxt)):
        return "floor"  # "go to flow four"
    if w in _FLOOR_HEARD and prev in {"level", "floor"}:
        return _FLOOR_HEARD[w]  # "level prima" (three)
    if w == "im" and prev == "to" and nxt in {BOUNDARY, "floor", "level"}:
        return "five"  # "get to im"
    if w == "before" and prev == "the":
        return "fourth"  # "get to the before"
    if w == "half" and prev in _OFF_LEAD:
        return "off"  # "stepping half"
    if w in {"to", "for"} and prev in _USE_ELEVATOR and nxt in ELEVATOR_WORDS:
        return "the"  # "find to elevator"
    if w in _GO_HEARD and prev not in {"you", "i", "dont"} and _go_follows(nxt, after):
        return "go"  # "broke with it", "i'll straight ahead"
    if w == "where" and prev in {"go", "walk", "head", "move"} and nxt in {"a", "about", "for"}:
        return "forward"  # "walk where a bit"
    if w in {"type", "cord", "doctor"} or (w == "memory" and prev != "if"):
        return ""  # inserted words: "at type the end", "walk past memory the right turn"
    if w == "car" and prev in _STRAY_IT_PREV | {"end"}:
        return ""  # an inserted word: "the end of car the corridor"
    if (
        w == "point"
        and prev in {"keep", "key"}
        and nxt in _STRAIGHTISH | {"straight", "going", "past"}
    ):
        return "going"  # "keep point straight"
    if w in {"head", "had"} and prev == "go" and nxt in {"and", BOUNDARY}:
        return "ahead"  # "go head and turn right": "go ahead and …" joins steps
    if w == "tired" and prev in {"get", "come", "go", "got", "it"} and nxt in {"the", "a"}:
        return "to"  # "when you get tired the end"
    if w in {"two", "zero"} and prev in {"to", "up"} and nxt in {"the", "your"} and after in _SIDES:
        return ""  # "go to two the left"
    if w == "ride" and prev in {"are", "is", "its", "be"} and nxt in {"in", "there", "at", "by"}:
        return ""  # "the elevators are ride in front of you" (right, an intensifier)
    if w == "new" and prev in {"on", "to"} and nxt in _SIDES:
        return "your"  # "go to new right"
    if (
        prev in {"your", "the"}
        and nxt in _SIDES
        and w not in _SIDE_KEEP
        and (out_before in {"on", "to"} or w in _STRAY_SHORT)
    ):
        return ""  # an inserted word: "the mailboxes on your i'll right"
    if prev == "on" and nxt == "your" and w not in _ON_KEEP:
        return ""  # an inserted word: "the first passage on doctor your left"
    if w == "your" and prev == "be" and nxt in {"it", "that", "turn", "go", BOUNDARY}:
        return "facing"  # "you'll be your it"
    if w == "white" and prev in _TURN_VERBS and nxt in {"left", "right", "alright"}:
        return "a"  # "take white right"
    if w == "want" and (nxt != "to" or prev in _TURN_VERBS):
        return ""  # an inserted word: "it's on the want left"
    if w == "them" and prev not in _TAKES_THEM and nxt not in {"down", "up", "to"}:
        return "then"  # "so them it's on the left" (but "take them down", "pass them")
    if w == "than" and prev not in _COMPARING:
        return "then"  # "than turn left" (but "more than fifty feet")
    if w == "tea" and (prev in {"the", "a", "at"} or nxt in {"junction", "intersection"}):
        return "t"  # "at the tea, take a right"
    if (w == "it" and prev in {"up", "down"} and nxt == "to") or (w == "with" and prev == "the"):
        return ""  # inserted words: "go down it to level one", "down to the with third floor"
    if w == "it" and prev == "the" and nxt in _AT_PLACE:
        return ""  # an inserted word: "at the it end of the hall"
    if w == "it" and prev in _STRAY_IT_PREV and nxt in {"the", "a", "an", "your"}:
        return ""  # "at it the corner"
    return w


def _followed_thing(nxt: str, after: str) -> bool:
    """Whether "follow" fits before ``nxt`` ``after``: "follow it around", "follow the curve"."""
    if nxt == "it":
        return after in {"around", "round", BOUNDARY, "and", "to", "till", "until", "all"}
    return nxt == "the" and after in _FOLLOWED


def _floor_follows(nxt: str, after: str) -> bool:
    """Whether a floor is named next: "level five", "three", "the fifth" (not "the kitchen")."""
    if nxt == "the":
        return after in ORDINAL_WORDS or after in {"top", "ground", "lobby", "basement", "floor"}
    return nxt in _FLOOR_NEXT or nxt.isdigit()


def _go_follows(nxt: str, after: str) -> bool:
    """Whether "go" fits before ``nxt`` ``after``: "go straight", "go with it", "go to your"."""
    return nxt in _GO_NEXT or (nxt, after) in {("with", "it"), ("to", "your"), ("to", "the")}
