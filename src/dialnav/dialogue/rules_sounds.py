"""Sound-alikes of the few words that carry a plan, read from the slot they were heard in.

A speech recogniser that mishears a route word writes an ordinary word that sounds like it:
"right" as "ride"/"write"/"light"/"night", "left" as "rest"/"red"/"let"/"laughed", "next" as
"left", "straight" as "trade"/"strain", "turn" as "term", "head" as "add"/"have"/"ahead", "by" as
"my", "that" as "and"/"net", "of you" as "on you", "err" as "air", "scratch that" as "crash and",
"bends" as "ends", "door" as "floor"; it splits long words into short ones ("two walkways" as "to
walk way", "two openings" as "to open in", "go past" as "ghost") and loses or gains small sounds
("on the right" as "on right", "go" as "goes"). Which ordinary word it picks changes with the
voice and the noise, so listing the words it picked once does not carry over to the next speaker.
What does carry over is the slot: "take a …", "on your …", "turn …" hold a side and nothing else,
"pass two …" holds branches, "you'll go … the water cooler" holds "by".

Each rule here is a sound class (words that rhyme with the route word and start with a sound near
its first) or a sound-alike phrase, and the slot that only the route word fits; there it is read as
the route word, and everywhere else it is kept ("the red door", "ride it up", "go my way").
"""

from __future__ import annotations

import re
from typing import Final

from dialnav.dialogue.rules_cues import BOUNDARY, wordset

__all__ = ["resound"]


# Sound classes: the route word's rhyme with the onsets a recogniser swaps in.
_RIGHTISH = re.compile(r"(?:w?r|l|fr|br|wh|n|f)(?:ight|ite|ide|yte)")  # ride, write, light, night
_LAST_SOUNDS = frozenset("tde")  # how every word of the two classes ends (a quick filter)
_LEFTISH = re.compile(r"(?:l|r)(?:eft|est|ed|et|aft|aughed|ept|eapt)")  # rest, red, let, laughed
_HEADISH = r"(?:add|had|have|ahead|ed|hand)"  # "head" with a lost, gained or moved sound
# "straight" without its first sounds or with another vowel: trade, rate, strain, grade, state
_ONSETS = ("s", "st", "str", "sc", "tr", "t", "r", "gr")
_RHYMES = ("ait", "ate", "aight", "ade", "aid", "ain", "aint", "ayed", "eight")
_STRAIGHTISH = rf"(?:{'|'.join(_ONSETS)})(?:{'|'.join(_RHYMES)})"
_STRAIGHTISH_WORDS = frozenset(o + r for o in _ONSETS for r in _RHYMES) - {"straight"}
_TURNISH = r"(?:term|tern|torn)"  # "turn" with its vowel misheard
_BENDSISH = r"ends|mens|mans|bents|bins"  # "bends" with its first sound lost or its vowel moved

# Slots a side fills: after a turning verb (and its article), after "on/to your", after an ordinal.
_TURNING = wordset("take make hang hook swing bear veer turn turned turning go going head heading")
_ARTICLE = wordset("a the your another")
_TO_SIDE = wordset("turn turning go head heading")  # "go to …" (but "going to ride it")
_ON_TO = wordset("on to")
_YOUR = wordset("your the you")
_COUNTED = wordset("first second third fourth fifth next last other")
# What may follow a side in speech; anything else (a noun: "the red door") keeps the word.
_SIDE_END = wordset(
    f"{BOUNDARY} at and then after once when where into onto here there turn side hand down past"
    " it its is you youll the a on from so no sorry wait err i again out off just go take keep"
    " walk head make"
)
_KEEP: Final = {("take", "ride"), ("the", "ride"), ("a", "ride")}
# "the rest" is a side only where a side's own words follow ("on the rest once you're there"), not
# in "I forget the rest", "I'm fuzzy on the rest".
_REST_AS_SIDE = wordset("side hand once when where at turn into past down")
_RIDDEN = wordset("it up down the them that an a one elevator to")  # "ride it down", "ride up"
_FLOORS = wordset("up down level floor elevator lift")  # "ride at down to level three"

# After "right" these make it an intensifier ("right there", "right by the lounge"), not a side.
_NOT_A_SIDE = (
    r"(?:away|now|there|here|after|before|behind|by|next|in|at|outside|inside|when|where|past"
    r"|beside|near)"
)

# Sound-alike phrases, each in the one slot where only the route phrase fits: (word sets the phrase
# needs one word of each of, its pattern, what it was).
_PHRASES: Final = (
    # "you gotta have left", "add right at the next opening", "hand straight down": "head" before a
    # side that ends its phrase or a way straight on, not "the ahead left", "had left it" (an object
    # follows) nor "the left hand straight ahead".
    (
        (wordset("add had have ahead ed hand"), wordset("left right straight")),
        re.compile(
            rf"(?<!\bthe )(?<!\ba )(?<!\byour )(?<!\bits )(?<!\bleft )(?<!\bright )\b{_HEADISH}"
            r" (?=(?:left|right)(?: (?:at|and|then|down|to|into|after|once|when|past|you|i)\b|$)"
            r"|straight (?:down|ahead|on|and|for)\b)"
        ),
        "head ",
    ),
    # "take your left left", "take the left right": "next" (its vowel and its stop) heard as "left"
    # (not "take a left left", a stutter).
    (
        (wordset("left"), wordset("take make hang hook swing")),
        re.compile(
            r"\b(take|make|hang|hook|swing) (the|your) left (?=(?:left|right)\b"
            rf"(?! {_NOT_A_SIDE}\b))"
        ),
        r"\1 \2 next ",
    ),
    # "go trade ahead", "keep going strain down the hall": "straight" after a verb of moving on.
    (
        (wordset("go going keep head walk walking continue stay carry"), _STRAIGHTISH_WORDS),
        re.compile(
            r"\b(go|going|keep|head|walk|walking|continue|stay|carry on)"
            rf" (?!straight\b){_STRAIGHTISH}"
            r"(?= (?:ahead|down|on|past|for|through|and|then|until|till|to)\b| \||$)"
        ),
        r"\1 straight",
    ),
    # "term around", "torn left": "turn" before where it turns.
    (
        (wordset("term tern torn"),),
        re.compile(rf"\b{_TURNISH}(?= (?:around|round|back|left|right)\b)"),
        "turn",
    ),
    # "you'll go my the water cooler", "go my first left": "by" after a verb of moving on.
    (
        (wordset("my"),),
        re.compile(
            r"\b(go|walk|walking|going|drive|pass|head|goes|come) my\b"
            r"(?! (?:way|down|past|pass|up|straight|ahead|forward|along|through|to|into|on|other"
            r"|left|right|ride|back|around)\b)"
        ),
        r"\1 by",
    ),
    # "after and", "afternet", "after net it's on the left": "after that".
    (
        (wordset("after afternet afternets"),),
        re.compile(r"\bafter(?: (?:and|net|nets|have|at)\b| ?nets?\b|net\b)"),
        "after that",
    ),
    # Correction markers: "right air left" (err), "on the left no way right" (wait), "crash that".
    ((wordset("air"),), re.compile(r"\b(left|right) air (?=(?:left|right)\b)"), r"\1 err "),
    ((wordset("way"),), re.compile(r"\bno way (?=(?:left|right)\b)"), "no wait "),
    (
        (wordset("crash"),),
        re.compile(r"\bcrash (?:that|and|at)\b(?= (?:left|right)\b)"),
        "scratch that",
    ),
    # "it's ahead on you", "right in front on you": "of you".
    (
        (wordset("ahead front"), wordset("on"), wordset("you")),
        re.compile(r"\b(ahead|front) on (?=you\b)"),
        r"\1 of ",
    ),
    # "the hall ends to the left", "the hallway man's to the left": a hallway "…s to" a side bends.
    (
        (wordset(_BENDSISH.replace("|", " ")),),
        re.compile(
            rf"\b(hall|hallway|corridor|passage|walkway|it) (?:{_BENDSISH})"
            r" (?=(?:to|toward|towards|at) (?:the|your) (?:left|right)\b)"
        ),
        r"\1 bends ",
    ),
    # "follow the men to the left", "go around the end of your right": a bend.
    (
        (
            wordset(_BENDSISH.replace("|", " ") + " end men man ben bent"),
            wordset("follow around round"),
        ),
        re.compile(
            rf"\b(follow|around|round) the (?:{_BENDSISH}|end|men|man|ben|bent)"
            r" (?:to|of|toward|towards) (?=(?:the|your) (?:left|right)\b)"
        ),
        r"\1 the bend to ",
    ),
    # "it's straight to add": "ahead" with its first sound lost or a "to" gained.
    (
        (wordset("add had head"),),
        re.compile(r"\bstraight (?:to )?(?:add|had|a head)\b(?= \||$)"),
        "straight ahead",
    ),
    # "walk until you get the wall": "hit", whose vowel and stop the recogniser swaps.
    (
        (wordset("wall"),),
        re.compile(r"\b(until|till|til) you (?:get|hid|heat|hut|it|had) the wall\b"),
        r"\1 you hit the wall",
    ),
    # "at the seat take a left", "a fatigue junction": "the t" run into the next sound.
    (
        (wordset("seat fatigue tea tee team"),),
        re.compile(
            r"\b(?:at the|a the|at a|a) (?:seat|fatigue|tea|tee|team)\b"
            r"(?= (?:junction|intersection|take|turn|go|hang|make|head|swing|hook)\b)"
        ),
        "at the t",
    ),
    # "when a cord or opens", "the car with more": "corridor" split into short words.
    (
        (wordset("cord court car"),),
        re.compile(r"\b(a|the|first|next|second|third) (?:cord or|court or|car door)\b"),
        r"\1 corridor",
    ),
    # "and end or left", "and end it on your left": "and then", said fast.
    (
        (wordset("end"), wordset("and")),
        re.compile(r"(?<!\bthe )(?<!\ba )\band end (?=(?:or|it|its|go|turn|take|youll|you)\b)"),
        "and then ",
    ),
    # "two halls on right": the "the" before a side lost (not "on right away", "right there"; in
    # "the on right", "the first on left" the "on" is a stray, dropped later).
    (
        (wordset("on"), wordset("left right")),
        re.compile(
            r"(?<!\bthe )(?<!\byour )(?<!\bfirst )(?<!\bsecond )(?<!\bthird )(?<!\bnext )(?<!\bto )"
            rf"\bon (?=(?:left|right)\b(?! {_NOT_A_SIDE}\b))"
        ),
        "on the ",
    ),
    # "you're gonna goes past": "go", its "-es" gained.
    (
        (wordset("goes"),),
        re.compile(
            r"\b(gonna|going to|want to|wanna|have to|need to|gotta|got to|will|youll|should|can)"
            r" goes\b"
        ),
        r"\1 go",
    ),
    # "in front of you as right at the end": "it's" with its first sound lost, before a goal.
    (
        (wordset("as"),),
        re.compile(
            r"\bas (?=right (?:at the end|there|in front|here)\b|straight ahead\b"
            r"|on (?:your|the) (?:left|right)\b)"
        ),
        "its ",
    ),
    # "making you turn": "make a u-turn", its article run into the verb.
    (
        (wordset("you new"), wordset("turn")),
        re.compile(r"\b(?:make|making|do|doing) (?:a )?(?:you|new) turn\b"),
        "make a u turn",
    ),
    # "please take straight": nothing is taken straight on, so "keep".
    ((wordset("take"), wordset("straight")), re.compile(r"\btake straight\b"), "keep straight"),
    # "you need to be on the first take the left": "lift" (the elevator) right after a floor.
    (
        (
            wordset("left"),
            wordset("take"),
            wordset("first second third fourth fifth sixth top ground level"),
        ),
        re.compile(
            r"\b((?:on|to) (?:the )?(?:first|second|third|fourth|fifth|sixth|top|ground|level"
            r" (?:one|two|three|four|five|six))(?: floor)?) take the left\b"
        ),
        r"\1 take the lift",
    ),
    # "when you can't go in further": "any", its vowel all that was heard.
    (
        (wordset("further farther"),),
        re.compile(r"\b(cant|can not|cannot) go (?:in|an|and|a|e|then) (further|farther)\b"),
        r"\1 go any \2",
    ),
    # "turn left and the next opening": "at the", its stop heard as "and", before the place a
    # turn is made at (not "take a left and the next right": two turns).
    (
        (wordset("and"), wordset("next first second third")),
        re.compile(
            r"\b(left|right) and the (?=(?:next|first|second|third) (?:opening|intersection|corner"
            r"|junction|crossing|hall|hallway|corridor|walkway|passage)\b(?! (?:is|on|to)\b))"
        ),
        r"\1 at the ",
    ),
    # "where a walkway goes after the left": "off to", run together.
    (
        (wordset("after"),),
        re.compile(r"\b(goes|opens|branches|go|open|branch) after the (?=(?:left|right)\b)"),
        r"\1 off to the ",
    ),
    # "keep falling straight": "keep going" (a verb that keeps its "-ing").
    (
        (wordset("keep"),),
        re.compile(r"\bkeep (?!going\b|walking\b)\w+ing (?=straight\b)"),
        "keep going ",
    ),
)

# A count of branches, split by the recogniser into short words: "to walk way", "to open in"
# (laid out as the phrases above).
_COUNT = r"(?:two|to|too|three|four|for|five|n\d+)"
_SPLIT_BRANCHES: Final = (
    (
        (wordset("walk"), wordset("way ways away")),
        re.compile(rf"\b({_COUNT}) walk (?:a ways?|ways?|away)\b"),
        r"\1 walkways",
    ),
    (
        (wordset("open"),),
        re.compile(rf"\b({_COUNT}) open (?:in|ing|inns?|ins|and)\b"),
        r"\1 openings",
    ),
    (
        (wordset("hall"), wordset("way ways")),
        re.compile(rf"\b({_COUNT}) hall ways?\b"),
        r"\1 hallways",
    ),
    (
        (wordset("all"),),
        re.compile(rf"\b({_COUNT}) all(?: the)? ways?\b(?= (?:on|to|go)\b)"),
        r"\1 hallways",
    ),
    # "ghost two passages": "go past" run together before a count of branches.
    ((wordset("ghost"),), re.compile(rf"\bghost (?={_COUNT} \w+s\b)"), "go past "),
    # "pass to hall on your left": two of them, the plural's last sound lost.
    (
        (wordset("pass passing skip skipping past by"), wordset("to two too")),
        re.compile(
            r"\b(pass|passing|skip|skipping|past|by) (?:to|two|too) (hall|hallway|corridor|walkway"
            r"|opening|aisle|passage|intersection|junction)\b(?= (?:on|to|go)\b)"
        ),
        r"\1 two \2s",
    ),
    # "at the first pass it on your right": "passage" split.
    (
        (wordset("pass"),),
        re.compile(r"\b(first|second|third|next|the) pass it\b(?= (?:on|to) (?:your|the)\b)"),
        r"\1 passage",
    ),
)

# "oh, the office: turn left …" heard as "go the office turn left": an opening that names the
# destination, not a step ("go the end" stays: "go to the end").
_NAMED_OPENING = re.compile(
    r"^go the (?:office|door|room|lab|library|kitchen|lounge|restroom|bathroom|classroom|desk"
    r"|elevator|stairs)\b(?= (?:turn|start|take|head|go|make|walk|keep|you|so|just|from)\b)"
)

# "the floor on your left", "it's the floor at the very end": a door, where no ride is talked of.
_FLOOR_AS_DOOR = re.compile(
    r"\b(?<=the )(?:(first|second|third|fourth|fifth|last) )?floor"
    r"(?= (?:on|to) (?:your|the) (?:left|right)\b| at the (?:very )?end\b| straight ahead\b)"
)
_RIDING = re.compile(
    r"\b(?:elevators?|lifts?|stairs|level|levels|upstairs|downstairs|ride|up|down to|floors)\b"
)


def resound(words: list[str]) -> list[str]:
    """``words`` (lower-case, apostrophes gone) with route words heard as sound-alikes put back."""
    words = _sides(words)
    heard = set(words)
    text = " ".join(words)
    pending = _set_off(heard, -1)
    while pending:
        rule = pending.pop(0)
        needs, pattern, phrase = _RULES[rule]
        if any(words.isdisjoint(heard) for words in needs[1:]):
            continue
        text, changed = pattern.subn(phrase, text)
        if changed:
            heard = set(text.split())
            pending = _set_off(heard, rule)
    if text.startswith("go the "):
        text = _NAMED_OPENING.sub("", text)
    if "floor" in heard and not _RIDING.search(text):
        text = _FLOOR_AS_DOOR.sub(lambda m: f"{m.group(1) or ''} door".strip(), text)
    return text.split()


_RULES = (*_PHRASES, *_SPLIT_BRANCHES)
# The rules each word can set off (by the first word set each needs), so that a reply runs only the
# few rules whose words it holds (latency: most rules cannot match most replies).
_SET_OFF: Final[dict[str, tuple[int, ...]]] = {
    word: tuple(i for i, (needs, _, _) in enumerate(_RULES) if word in needs[0])
    for word in frozenset().union(*(needs[0] for needs, _, _ in _RULES))
}


def _set_off(heard: set[str], done: int) -> list[int]:
    """The rules after rule ``done`` that a word ``heard`` sets off, in order."""
    return sorted({i for w in heard & _SET_OFF.keys() for i in _SET_OFF[w] if i > done})


def _sides(words: list[str]) -> list[str]:
    """``words`` with a sound-alike of "left"/"right" read as the side where a side's slot is."""
    out = list(words)
    for i, w in enumerate(words):
        if w[-1:] not in _LAST_SOUNDS or w in {"left", "right"}:
            continue
        side = "right" if _RIGHTISH.fullmatch(w) else "left" if _LEFTISH.fullmatch(w) else None
        if side is None:
            continue
        prev = out[i - 1] if i else BOUNDARY
        before = out[i - 2] if i > 1 else BOUNDARY
        nxt = words[i + 1] if i + 1 < len(words) else BOUNDARY
        slot = (
            prev in _TURNING
            or (prev in _ARTICLE and before in _TURNING)
            or (prev == "to" and before in _TO_SIDE)
            or (prev in _YOUR and before in _ON_TO)
            or prev in _COUNTED
        )
        ahead = words[i + 1 : i + 4]
        ridden = w == "ride" and bool(
            _RIDDEN.intersection(ahead[:1]) or _FLOORS.intersection(ahead)
        )
        u_turn = ahead[:2] in (["you", "turn"], ["u", "turn"])  # "make a white you turn"
        switched = prev in _ARTICLE and nxt in {"on", "off"}  # "turn the light on"
        if (
            slot
            and nxt in _SIDE_END
            and (prev, w) not in _KEEP
            and (w != "rest" or prev != "the" or nxt in _REST_AS_SIDE)
            and not (ridden or u_turn or switched)
        ):
            out[i] = side
    return out
