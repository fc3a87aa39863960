"""Text normalisation for the rule parser: raw (often speech-recogniser) text → canonical words.

The output is lower-case ASCII words separated by single spaces, with ``|`` marking a clause break
(punctuation, "and", "then", …). Along the way: tags such as ``<pause .5>`` and fillers go, ASR
homophones are mapped (write/rite → right, lift → left or elevator, for → four and to/too → two
before a count), numbers become ``n<digits>`` and ordinals ``o<digits>``, an intensifier "right"
("right in front of you") and an acknowledging "right" opening a reply ("right, so …") are
dropped, and self-corrections keep the last word ("left, no sorry,
right" → "right").
"""

from __future__ import annotations

import re
import unicodedata
from itertools import pairwise

from dialnav.dialogue.rules_asr import repair
from dialnav.dialogue.rules_cues import BOUNDARY, Rewrite, rewrite, rewrites, wordset
from dialnav.dialogue.rules_dropped import restore_dropped
from dialnav.dialogue.rules_numbers import CARDINALS, ORDINALS, join_numbers
from dialnav.dialogue.rules_right import (
    CORRECTING,
    DIRECTION_LEAD,
    LANDMARK_NEXT,
    opening_acknowledgement,
    read_right,
)
from dialnav.dialogue.rules_sounds import resound
from dialnav.dialogue.rules_stray import drop_strays
from dialnav.dialogue.rules_words import DOOR, HALL, HALL_NOUNS

__all__ = ["BOUNDARY", "normalize"]


_TAG = re.compile(r"<[^<>]{0,40}>|\[[^\[\]]{0,40}\]")
_APOSTROPHE = re.compile(r"['’‘`´]")
_HYPHEN = re.compile(r"(?<=[a-z0-9])[-–—/](?=[a-z0-9])")
_ORDINAL_DIGITS = re.compile(r"\b(\d+)(?:st|nd|rd|th)\b")
_DIGITS = re.compile(r"\b(\d+)\b")
_PUNCT = re.compile(r"[.,;:!?…]+")
_OTHER = re.compile(r"[^a-z0-9| ]+")


# One-word fixes: ASR homophones, misspellings, split or glued words.
_WORD_MAP = {
    "write": "right", "rite": "right", "wright": "right", "writes": "rights", "rights": "rights",
    "rght": "right", "rigth": "right", "lef": "left", "leaft": "left", "lefft": "left",
    "strait": "straight", "straigt": "straight", "streight": "straight", "strat": "straight",
    "threw": "through", "thru": "through", "throught": "through", "forwards": "forward",
    "elevater": "elevator", "elevaters": "elevators", "elavator": "elevator",
    "hallways": "hallways", "hallwa": "hallway", "haul": "hall", "corrider": "corridor",
    "til": "till", "untill": "until", "uturn": "u turn", "turnaround": "turn around",
    "upstair": "upstairs", "downstair": "downstairs", "wanna": "want to", "gonna": "going to",
    "gotta": "got to", "passed": "past", "weigh": "way", "hol": "hall", "taken": "take",
    "bright": "right", "goal": "go", "churn": "turn", "wear": "where",
    "lefthand": "left", "righthand": "right", "tee": "t", "ur": "your", "youre": "you are",
    "yourre": "you are", "lifts": "elevators",
}  # fmt: skip
_BIGRAM_MAP = {
    ("hall", "way"): "hallway", ("door", "way"): "doorway", ("dead", "end"): "deadend",
    ("dead", "ends"): "ends",
    ("in", "to"): "into", ("on", "to"): "onto", ("a", "couple"): "n2", ("a", "few"): "n3",
    ("left", "hand"): "left", ("right", "hand"): "right", ("one", "eighty"): "n180",
    ("all", "right"): "", ("thats", "right"): "", ("after", "that"): "|", ("after", "which"): "|",
    ("a", "round"): "around",  # (a word the recogniser split: "follow the hall a round")
}  # fmt: skip

# Words that carry no route information.
_FILLERS = wordset(
    "uh uhh um umm uhm uhmm er erm ah ahh hmm hm hmmm mm mhm mmm oh eh okay ok alright yeah yes "
    "yep yup so well please basically just kinda sorta like literally "
    "probably maybe perhaps hey hi hello robot alrighty cool great id"
)
_FILLER_BIGRAMS = frozenset(
    {("you", "know"), ("i", "think"), ("i", "guess"), ("i", "believe"), ("kind", "of"),
     ("sort", "of")}
)  # fmt: skip
_BOUNDARY_WORDS = frozenset({"and", "then", "but", "instead", "afterwards", "also", "plus"})

# Nouns a count can precede: "two hallways", "to halls" (ASR), "for doors" (ASR).
_COUNT_NOUNS = wordset(
    "hallways halls doors doorways intersections lefts rights corridors turns openings blocks "
    "walkways aisles passages "
    "floors flights rooms offices junctions branches"
)
_BENDS = wordset("bends curves turns swings jogs veers hooks bears")
_RIDE_LEAD = DIRECTION_LEAD | _BENDS | wordset("going turning heading look looking face")
_RIDE_NEXT = wordset("it the up down to elevator them that an a one")
_REACHED = wordset("down end further farther anymore can")
_CORRECTING_PAIRS = frozenset({"other way", "scratch that", "not that", "my bad", "make that"})
_GO_OPENING = _FILLERS | wordset("sure at when once i im thats")  # after an opening "go" ("oh")
_COME_OPENING = wordset("youre youll its im i")  # after an opening "come" ("um": "come you're …")
# Words a stutter says twice that would be read before the repeat is dropped ("get to to the
# hall" is not "to two", "you're gonna gonna pass" not two lead-ins).
_STUTTERED = wordset("to gonna wanna youre going")
_AFTER_TO_TO = tuple([w] for w in ("the", "a", "an", "your", "pass", "go", "turn", "take", "head"))
_A_SIDE = (["left"], ["right"])
_ON_YOU = tuple(
    [lead, on] for lead in ("is", "its", "be", "are", "turn", "go", "look") for on in ("on", "to")
)
_ALRIGHT_BEFORE = wordset(
    "your the a to turn make take swing go head hang hook bear veer going turning heading"
    " first second third fourth fifth next mean no sorry on swings bends curves turns jogs"
)
_CORRECTION_MARKERS = (
    r"(?:no|nope|sorry|wait|oops|actually|rather|i mean|my bad|correction|scratch that|not that"
    r"|(?:the )?other way|or sorry|or no|or wait|or rather|make that|whoops|err|hold on|hang on"
    r"|ugh|i always (?:mix|get) (?:these|them|those|that) (?:up|mixed up|confused)"
    r"|my mistake|my fault|(?:i )?beg your pardon|(?:i )?tell a lie|(?:do )?forgive me|pardon me"
    r"|nah|pardon|negative|(?:im|i am|i was) (?:telling|saying) (?:it )?wrong"
    r"|not (?:left|right)"
    r"|(?:all|or|how) (?:sorry|no)"
    r"|(?:im|i am) sorry"
    r"|(?:i |i \| |ive |i ve |night |or |eye )?meant to say"
    r"|(?:i |i \| |ive |i ve |night |or |eye )?mean|(?:i|eye|ive|or) been"  # ASR: "i been"
    r"|i(?= (?:left|right)\b))"  # "it's on your right, I (mean) left"
)
# The corrected word and the markers go; the verb before it stays for the new word. Markers said
# after the new word belong to the correction too, so the phrase it was said in stays whole:
# "turn right, no, left, sorry at the end of the hall" → "turn left at the end of the hall".
_CORRECTION = re.compile(
    rf"\b(?:left|right|straight)(?: it| go)?(?: \|)*(?: {_CORRECTION_MARKERS}(?: \|)*)+"
    r" (?:is |a |an |the )?"
    r"(?P<new>(?:(?:go|turn|take|make|a|an|the|your|to|its|it|are|hang|head) ){0,3}"
    r"(?:lefts?|rights?|straight|turn around|around))\b"
    r"(?:(?: \|)* (?:sorry|oops|my bad|i mean)\b(?!(?: \|)*(?: \w+)? (?:left|right)\b))*"
)
# "it's on your right, sorry, I meant left" → "left".
_MEANT = re.compile(
    r"\b(?:left|right)\b(?: \|)*(?: (?:sorry|no|oops|wait))*(?: \|)* i meant (?:its |it was )?"
    r"(left|right)\b"
)
# "| it straight ahead" (a dropped "'s" in speech) → "its straight ahead"; also after a turn ("take
# a right it on the left", "turn right it right there in front", and "take a right it at the end of
# the hall" closing the reply, where a stray "it" would leave a turn with nothing after it).
_IT_IS = re.compile(
    r"(?:^|(?<=\| ))it (?=(?:straight|just|on|in|at|there|ahead|down|up|off)\b)"
    r"|\bit (?=(?:the|a) (?:\w+ ){0,3}?(?:door|doors|room|office|one)\b)"  # "it the door ahead"
    r"|(?:(?<=left )|(?<=right ))it (?=(?:on|straight|just|right there|there|ahead)\b"
    r"|at the (?:very )?end of (?:the |this |that )?\w+$)"
    r"|\b(?:it|this) (?:the )?(?=straight ahead\b)"
)
# A clause break heard inside a phrase: "its the | double doors", "in | front of you" (and a
# "the" said again after it: "to the, uh, the intersection").
_SPLIT_WORD = re.compile(r"(?<=\bthe) \| (?:the )?| \| (?=front\b)")
# "it's, uh, straight ahead" → "its straight ahead".
_SPLIT_AHEAD = re.compile(
    r"(?:\bits|(?:^|(?<=\| ))it) \| (?=(?:straight|ahead|in front|right in front|dead ahead)\b)"
)
# "room 347 is on, your right" (a clause break heard inside "on your right") → "on your right".
_SPLIT_SIDE = re.compile(
    r"\b(on (?:your|the)|on(?= \| (?:your|the) )) \| (?=(?:your |the )?(?:left|right)\b)"
)
# "I said left at the end, I meant right" → "right at the end".
_SAID_MEANT = re.compile(
    r"\bi said (?:it was |its )?(left|right)\b([^|]*?)(?: \|)?"
    r" i meant (?:it was |its )?(left|right)\b"
)
_SAID = re.compile(r"\bi said (?:it was |its )?(?:left|right)(?: by mistake)?\b")
_TO_THE_ELEVATOR = re.compile(r"\b(bends|curves|veers|swings|hooks) (to the|to your) elevator\b")
_HALF_OFF = re.compile(r"\bhalf (?=(?:of )?the elevator)")
_STRAIGHT_AHEAD = re.compile(r"\bstraight (?:had|head)\b(?! (?:down|to|toward|towards|for)\b)")
_YOU_ARE_SIDE = re.compile(
    r"(?<=on |up |to )you(?: are)? (?=(?:left|right)\b)"
)  # "on you are left", "go to you left"
_WHOLE = re.compile(r"\bwhole (?=(?:curves|bends|turns|ends|jogs|swings)\b)|(?<=down the )whole\b")
# Phrases that only join steps: "after you do that", "once you're there", "next, …".
_JOINER = re.compile(
    r"\b(?:(?:after|once|when) you (?:do that|are there|get there|have done that|done that)"
    r"|(?:once|when) your there"
    r"|from there|next(?= \|)|then do (?:the )?rest|do the rest|go ahead(?=(?: \|)+ \w)"
    r"|^ahead(?= \|)"
    r"|(?:^|(?<=\| ))(?:im |i am )?going ahead(?=(?: \|)+ \w))\b"  # "I'm going ahead and turn …"
)
# Hedges that say nothing about the route ("if I remember right" is not a turn).
_HEDGE = re.compile(
    r"\b(?:to (?:get|go) to the elevators?(?= \||$)|getting to the elevators?"  # "…, go left"
    r"|(?:^|(?<=\| ))to (?:get to|reach|find) the elevators?"
    r"|(?:if )?(?:(?!left|right)\w+ ){0,2}?(?:remember|recall)(?: it)?(?: right| correctly)"
    r"|if (?:\w+ )?(?:remember|recall)|if im (?:right|not mistaken)|if i right"
    r"|i want to say|let me think|i (?:skipped|forgot) that|i think|i guess|if memory serves"
    r"|o1 of all|to start with|to begin with|for starters"
    r"|(?:depending on |from )?(?:where|wherever) you are(?: (?:now|standing|right now))?"
    r"|(?:how )?to get out of here"
    r"|(?<!thats )(?<!that is )as far as i know)\b"
)
_ORDINAL_FIX = re.compile(
    r"\bo\d+(?: \|)*(?: (?:no|sorry|wait|i mean|actually|rather|oops))+(?: \|)* (?:the )?(?=o\d+\b)"
)
_NOT_CORRECTION = re.compile(
    r"\b((?:left|right)(?: o1)?)(?: side)?(?: \|)? (?:and )?not (?:to )?"
    r"(?:the |your |that |on the |on your )?"
    r"(?:left|right)\b"
)
# "you're going to take …", "you want to turn …": the intention wrapper says nothing.
_WRAPPER = re.compile(
    r"\b(?:(?:you|we) (?:are |will |would )?|i would |id )?"
    r"(?:going to|want to|need to|have to|got to|will want to|will need to|should|can|could"
    r"|might|may|must)"
    r" (?=(?:go|take|turn|walk|make|head|see|pass|hang|find|be|have|get|continue|keep|follow|exit"
    r"|leave|hook|cross|ride|use|enter|do|bear|veer|stay|climb|skip|move|drive|branch|swing"
    r"|face|stroll|a|make|u|ignore|count|let|look|hang|pass|past|start|dont|round|set|slip|duck"
    r"|pop|cut|pivot|peel|hit|press|push|glance)\b)"
)
# "go the first right" (a dropped "by"): the branch is passed, not taken.
_GO_BY = re.compile(r"\bgo (?=the (?:o\d+|next) (?:left|right)\b(?! turn))")
# A side slot ("on your …") that ends its clause holds a side, whatever it was heard as: "it's the
# third office on you're ride", "it's the room on that light".
_SIDE_SLOT = re.compile(
    r"\bon (?:your |you are |you |that |the |my |new )(?:ride|light|fright|bright)"
    r"(?= \||$| side\b| hand\b| (?:youll|you|theres|its|it|is|the|there)\b)"
)
# The repairs after the hedges and joiners, in order, each searched only where a word it needs is
# said (the same trigger-gated table as the paraphrases).
_REPAIRS: tuple[Rewrite, ...] = (
    (("meant",), _SAID_MEANT, r"\3\2 fix"),
    (("meant",), _MEANT, r"\1 fix"),
    (("it ", "this "), _IT_IS, "its "),
    (("said",), _SAID, "fix"),
    (("elevator",), _TO_THE_ELEVATOR, r"\1 \2 left"),
    (("whole",), _WHOLE, "hall "),
    (("on ",), _SIDE_SLOT, "on your right"),
    (("you",), _YOU_ARE_SIDE, "your "),
    (("on ",), _SPLIT_SIDE, r"\1 "),
    (("| ",), _SPLIT_AHEAD, "its "),
    (("| ",), _SPLIT_WORD, " "),
    (("straight",), _STRAIGHT_AHEAD, "straight ahead"),
    (("half",), _HALF_OFF, "off "),
    (("not",), _NOT_CORRECTION, r"\1 fix"),
)
# "the hallway (will) turn(s) to the left": where a hallway word turns or goes (the trigger).
_HALL_TURNS = "/".join(
    [f"{h} {verb}" for h in HALL_NOUNS for verb in ("turn", "go")]
    + ["will turn", "will go", "going to turn", "going to go"]
)
# "end of hall, right": a hallway word, a break, a side (the trigger)
_HALL_BREAK_SIDE = "/".join(f"{h} | {side}" for h in HALL_NOUNS for side in ("left", "right"))
# Ordinary English said another way, read as the phrase the phrase table knows: "glance left" is
# "look left", the hall "wraps around" is "bends", "leave the first right alone" is "skip the first
# right", "the door facing you" is "in front of you", "hit the button for three" is "press".
# "(you'll want to) go on past", "just walk on by": leaving branches just named ("there's a hall
# on your left, go on past it"; "there are two halls on the left, go past them")
_GO_PAST = (
    r"(?:youll want to |you want to |you need to |you have to |youll |you |just |id )*"
    r"(?:go on past|go past|pass|skip|walk past|keep going past|ignore|walk on by|walk by"
    r"|go on by|go by)"
)
_PARAPHRASES = rewrites(
    (
        # (words one of which the phrase holds, so the pattern runs only where it can match)
        ("glance/peek/peer", r"\b(?:glance|peek|peer)(?: over)?\b", "look"),
        # South-Asian English "go straight only", "from here itself", "on your left side itself
        # there is the lift" (first, so the phrases below read the words without them)
        (
            " itself/ only",
            rf"\b(here|there|straight|ahead|side|front|{HALL}|left|right|back|direction|end)"
            r" (?:itself|only)\b(?! way\b)",
            r"\1",
        ),
        (
            "curves off/bends off/veers off/swings off",
            r"\b(veers|curves|bends|swings) off\b",
            r"\1",
        ),  # "the hall curves off to the left"
        # British: "carry straight on", "carry on past the hall", "upon reaching the opening"
        ("carry", r"\bcarry (?:straight on|on straight)\b", "keep going straight"),
        (
            "carry on",  # (but "at the first opening carry on past the snack machine": straight)
            r"\bcarry on (?=a?round\b"
            rf"|past (?:the |a |an |n\d+ )?(?:\w+ )?(?:{HALL}|turning|left|right)s?\b)",
            "go ",
        ),
        ("reaching", r"\b(?:upon|on) reaching\b", "at"),
        (
            "no further/no farther",
            r"\b(?:you )?(?:can )?go no (further|farther)\b",
            r"you cant go any \1",
        ),
        (" along on", r"\b(rooms?|doors?|offices?|ones?) along (?=on )", r"\1 "),
        (
            "wraps/kinks/dog",
            r"\b(?:wraps|kinks|doglegs|dog legs)(?: back)?(?: around| round)?\b",
            "bends",
        ),
        (
            " with ",
            r"\b(?:go|goes|going|stay|stick|keep)(?: along)? with"
            r"(?= (?:\w+ ){0,3}?(?:around|round|bend|curve|corner)\b)",
            "follow",
        ),
        (
            " with / on it/ on that",
            r"\b(?:stick|keep|sticking) with (?=it|that)\b|\b(?:keep|stay) on (?=it\b|that\b)",
            "stay with ",
        ),
        (
            "elevator",
            r"(?:^|(?<=\| ))(?:on|to) (?:your|the) (left|right)(?: side)? (?:theres|there is|is|are"
            r"|you have) (?:the |an? )?(elevators?|elevator bank)\b(?! (?:on|to) )",
            r"the \2 is on your \1",
        ),
        (
            "alone",
            r"\bleave (the |that |this |your )?((?:\w+ ){1,3}?)(fix )?(?:\| )?alone\b",
            r"skip \1\2\3",
        ),
        ("skip over", r"\bskip over\b", "skip"),
        # a learner's English: "the corridor of left", "it is at your right", "when is finish the
        # hall", "turn to the back", "follow the hall in the curve", "go up until five"
        (
            "at your left/at your right/at the left/at the right",
            r"\b(is|are|its|be) at (your|the) (?=(?:left|right)\b)",
            r"\1 on \2 ",
        ),
        (" of left/ of right", rf"\b((?:{HALL}|opening)s?) of (?=(?:left|right)\b)", r"\1 on the "),
        (
            "other direction",
            r"\b(?:go|return|turn|come) (?:back )?in (?:the )?other direction"
            r"(?: \|)?(?: to back)?\b",
            "turn around",
        ),
        (
            "is a corner/is a bend/is a curve",
            r"(?<!\bit )(?<!\bthat )(?<!\bthis )\b(?:there )?is a (corner|bend|curve)"
            r"(?: to (?:the )?(left|right))?(?= \|| you)",
            lambda m: f"the hall bends to the {m[2]}" if m[2] else "the hall bends",
        ),
        (
            "is a /is an /is n",  # a learner's "(then) is a hallway on the left, you don't take it"
            r"(?:(?<!\w )|(?<=\bthen )|(?<=\band ))is (?=(?:a|an|n\d+) (?:\w+ )?"
            rf"(?:{HALL}|opening)s? on (?:the|your) (?:left|right)\b)",
            "theres ",
        ),
        ("no turn", r"(?: \|)? no turn(?= \||$)", ""),
        (" of left/ of right", r"\b(corner|bend|curve) of (?=(?:left|right)\b)", r"\1 to the "),
        ("finish", r"\bwhen (?:is |it )?finish(?:es)? the\b", "at the end of the"),
        ("at end of", r"\bat end of\b", "at the end of"),
        (
            "to back/to the back/half turn",
            r"\b(?:turn|go) to (?:the )?back\b|\bmake (?:the|a) half turn\b",
            "turn around",
        ),
        (
            "is turning/is bending/is curving",
            r"\bis (turn|bend|curv)(?:ing)\b",
            lambda m: {"curv": "curves"}.get(m[1], m[1] + "s"),
        ),
        ("in the curve/in the bend", r"\bin the (curve|bend)\b", r"around the \1"),
        (
            "in the next/in the o",
            r"\bin the (?=(?:next|o\d+) (?:crossing|intersection|junction)\b)",
            "at the ",
        ),
        ("always straight", r"\balways (?=straight\b)", ""),
        (
            "up until/down until/elevator until/lift until",
            r"\b(up|down)(?: (?:with|in) the (?:elevator|lift))? until\b",
            r"\1 to",
        ),
        (
            "in front",  # "it's right in front" (but "go straight, in front": ahead)
            r"in front\b(?! of)(?<!straight \| in front)(?<!straight in front)",
            "in front of you",
        ),
        ("leave", rf"\bleave (?=(?:the |n\d+ )(?:\w+ )?(?:{HALL})s?\b)", "pass "),
        (
            "go out of/go out from",
            r"\bgo out (?:of|from) (?:the )?(?=elevator|lift)",
            "get off the ",
        ),
        (
            "out of elevator/out of lift/out from",
            r"\bout (?:of|from) (?=elevator|lift)",
            "out of the ",
        ),
        ("take to", r"\btake to (?=the (?:left|right)\b)", "go to "),
        # casual: "do a u-ey", "bust a left", "go left-ish at the hall thing", "grab the lift"
        ("u ey/uey/u ie/uie", r"\b(?:a )?(?:u ey|uey|u ie|uie)\b", "a u turn"),
        ("bust", r"\bbust (?=a (?:left|right)\b)", "take "),
        ("left ish/right ish/leftish/rightish", r"\b(left|right) ?ish\b", r"\1"),
        (
            "corner left/corner right/bend left/bend right",
            r"\b(a?round the (?:corner|bend)) (?=(?:left|right)\b)",
            r"\1 to the ",
        ),
        (" thing", rf"\b({HALL}|t) thing\b", r"\1"),
        (  # a contracted "is": "ms. nguyen's lab's straight ahead", "the place's straight ahead"
            "s straight ahead",
            r"\b((?:the|ms|mr|mrs|dr|professor) (?:\w+ ){0,2}?\w+?)s straight ahead\b",
            r"\1 is straight ahead",
        ),
        ("hop off/hop out/hopping off/hopping out", r"\bhop(?:ping)? (?=off\b|out\b)", "get "),
        # chatter of its own clause, not a goal: "turn left, it's carpeted there, at the end …"
        ("ed there", r"\b(?:its|it is) (?:\w+ )?\w+ed there\b", r"| \g<0> |"),
        ("hop/grab", r"\b(?:hop|grab)(?: on)? (?=(?:the |an? )?(?:elevator|lift)s?\b)", "take "),
        # heard: "it's northern the right" (on the right), "about a's, …" (about face)
        ("northern", r"\bnorthern (the|your) (?=(?:left|right)\b)", r"on \1 "),
        (
            "about as",  # (but "that's about as far as I can get you")
            r"(?:^|(?<=\| ))about as(?= \||$)"
            r"|(?<!thats )(?<!is )(?<!its )\babout as\b(?!(?: \w+){0,3} (?:far|i get|i can)\b)"
            r"(?! (?:much|long|many|soon|good|well|big|close|fast|often)\b)",
            "about face",
        ),
        (
            "that wall/that other",
            r"\b(hit|reach) (?:that|this) wall\b|\b(go|head) that other\b",
            lambda m: f"{m[1]} the wall" if m[1] else f"{m[2]} the other",
        ),
        # "the first office true your left", "the fourth room always the right" (on)
        ("true /always ", r"\b(?:true|always) (?=(?:the|your) (?:left|right)\b)", "on "),
        ("handed/eating", r"\b(?:handed|eating) (?=front of\b)", "in "),
        ("drop the", r"\bdrop (?=the (?:left|right)\b)", "to "),
        ("knowing", r"\bknowing (?=(?:left|right|straight)\b)", "going "),
        ("enter", r"\benter (?=(?:the (?:left|right)|level|floor|miss)\b)", "to "),
        (  # "i a's right and go" (face right and go)
            "as left/as right",
            r"(?:^|(?<=\| )|(?<=\bi )|(?<=\blike ))as (?=(?:left|right) (?:and |\| )go\b)",
            "face ",
        ),
        # casual: "hit the hall in front of you", "hang a left when you hit the next aisle"
        (
            "hit the",
            rf"\bhit the ((?:\w+ )?{HALL} in front of you)\b"
            rf"|\b(?:when|once|where) you hit the (next {HALL}|{HALL} (?:on|to) (?:your|the)"
            r" (?:left|right))\b",
            lambda m: f"go down the {m[1]}" if m[1] else f"at the {m[2]}",
        ),
        # "follow it around where it curves": one bend, said twice
        (
            "where it/as it",
            r"\b(follow it a?round) (?:where|as) it (?:curves|bends|turns|goes)\b",
            r"\1",
        ),
        (
            " turning",
            r"\bthere(?:s| is) (?:a|n1|one) turning\b(?: \|)?"
            rf" (?:youll |you |you are going to )?(?:simply )?follow the ({HALL})\b",
            r"follow the \1 around the bend",
        ),
        # British: "give the first right a miss", "the next turning on your left"
        ("a miss", r"\bgive ((?:\w+ ){1,4}?)a miss\b", r"skip \1"),
        (
            "turning",  # (one taken is read as a turn already: "take the turning on the left")
            r"(?<!take )(?<!takes )(?<!fake )(?<!\bi )\b(the|a|next|o\d+|n\d+) turning(s?)\b"
            r"(?! (?:a?round|back|left|right|to)\b)",
            r"\1 hallway\2",
        ),
        (
            "swing around to/swing round to",  # "swing round to the left (with the hall)"
            r"\bswing a?round (to (?:the|your) (?:left|right))( with (?:the \w+|it))?",
            lambda m: ("follow the hall around " if m[2] else "swing ") + m[1],
        ),
        (
            "staring/looking",  # "you'll be staring straight at it"
            r"\b(?:youll be |you will be |youll find yourself )?(?:staring|looking)"
            r" (?:straight |right |directly )?at it\b",
            "its straight ahead",
        ),
        (
            # "there's a hall on your left, go on past it", "hallway on your right, just skip it",
            # "first left you see, go straight past it"
            "past it/pass it/skip it/ignore it/by it",
            rf"\b(?:there(?:s| is) (?:a|an) (\w+)"
            rf"|(?<!\w )(?:a |an |the )?((?:\w+ )?(?:{HALL}|opening))|(?<!\w )(?:the )?(o\d+|next))"
            r" (?:on (?:the|your) )?(left|right)(?: you see| you come to)?"
            rf" (?:\| )?(?:{_GO_PAST}|(?:go|keep going|walk) straight past) it\b",
            lambda m: (
                f"at the {m[3]} {m[4]} | keep going straight"
                if m[3]
                else f"go past the {m[1] or m[2]} on your {m[4]}"
            ),
        ),
        (
            # "there's a bend, just go along with it"
            "theres a bend/theres a curve/theres a corner",
            r"\bthere(?:s| is) (?:a|an|n1|one) (bend|curve|corner)(?: \|)? (?:youll |you |just )*"
            r"(?:go along with it|go with it|follow it|stay with it|go around it)\b",
            r"follow the \1",
        ),
        (
            # "there are two halls on the left, go past them"
            "past them/pass them/skip them/by them/past those/pass those/skip those/by those"
            "/take them",
            r"\b(?:there(?: are| is|s be| will be| are going to be|s going to be) )?(n\d+) (\w+)"
            r" on (?:the|your) (left|right)"
            rf" (?:\| )?(?:{_GO_PAST}|(?:you )?dont take) (?:them|those)\b",
            r"go past \1 \2 on your \3",
        ),
        (
            "ing off",  # "take the hallway going off to the left"
            r"\b(take (?:the|that|this|a) (?:\w+ )?(?:hallway|hall|corridor|passage|walkway|aisle))"
            r" (?:going|leading|heading|branching|running)(?: off)? (?:to )?(?:the |your )?"
            r"(left|right)\b",
            r"\1 on the \2",
        ),
        (
            "that /which ",
            r"\b(hallway|hall|corridor|passage|walkway|aisle|opening) (?:that|which)"
            r" (?:goes|leads|heads|runs) (?:off )?(?:to )?(?:the )?(left|right)\b",
            r"\1 on the \2",
        ),
        (
            "youve/you have",
            r"\b(when|once|after) you(?:ve| have) (?:got|gotten|stepped|come) (off|out)\b"
            r"|\b(when|once|after) you(?:ve| have)? (?:left|exited) (?=(?:the |an? )?elevator)",
            lambda m: f"{m[1] or m[3]} you get {m[2] or 'off'} ",
        ),
        (
            " right to/ right down to",
            r"\b(go|walk|head|going|walking|heading) right"
            r" (?=(?:down )?to the (?:very |far )?end\b)",
            r"\1 ",
        ),
        ("pass up", r"\bpass up\b(?! to)", "pass"),
        (" on going/ on walking", r"\b(?:keep|go|carry) on (going|walking)\b", r"keep \1"),
        (
            "round ",
            r"\b(bend|curve|corner) a?round (?=(?:to )?(?:the |your )?(?:left|right)\b)",
            r"\1 ",
        ),
        (
            "right back/right around",
            r"\b(turn|spin|swing) right (?:back )?around\b(?! the| a| that)",
            r"\1 around",
        ),
        ("your way", r"\bmake your way (?:(up|down) )?to\b", r"get \1 to"),
        (
            "you see/you come/you reach/you hit",
            r"(?<=\w) (?:that )?you (?:see|come to|reach|hit)(?= (?:on|to) )",
            "",
        ),
        ("bottom", r"\bthe bottom(?= of (?:the|this|that) \w+| \||$)", "the end"),
        (
            "you come/you arrive/you make",
            r"\b(when|once|as soon as|until|till) you (?:come to|arrive at|make it to)\b(?! n\d)",
            r"\1 you get to",
        ),
        ("you pass", r"\b(?:when|once|as soon as) you pass (?=(?:a|an|the) )", "at "),
        ("round", r"(?<!\ba )\bround\b(?! (?:trip|table|of))", "around"),
        (" it", r"\b(?:come|walk|go|get) (?:up to|upon) it\b", "run into it"),
        (
            " in it/ in that/ in the elevator",
            r"\b(up|down) in (?:it|that|the elevator) (?=to\b)",
            r"\1 ",
        ),
        ("wall", r"\bat the (?:end |far |back )?wall\b", "at the end"),
        ("far as", r"(?<!as )\bfar as you can\b", "as far as you can"),
        ("about", r"\b(?:turn about|about turn)\b", "turn around"),
        ("facing you", r"\bfacing you\b", "in front of you"),
        ("button", r"\b(?:hit|push|punch|tap)(?= (?:the |a )?button)", "press"),
        # South-Asian English: "the hallway will take one bend, go along with it", "when the
        # hallway finishes", "it is just opposite to you", "after getting down from the lift",
        # "you will see one corridor, leave that"; terse: "corner to right, only way, follow it"
        (
            "corner to/bend to/curve to",
            r"(?:^|(?<=\| ))(?:next )?(?:(?:a|the) )?(corner|bend|curve)"
            r" to (?:the |your )?(left|right)"
            r"(?: \|)?"
            r"(?: (?:only way|no other way|theres no other way|theres only the one way))?(?: \|)?"
            r" (?:just )?follow it\b",
            r"follow the \1 to the \2",
        ),
        (
            " side you/ side youll",
            r"\bon (?:your|the) (left|right)(?: hand)?(?: side)? (?:\| )?(?:you will|youll|you can)"
            r" (?:see|find|spot) it\b(?! (?:in front|ahead|straight|right|at|there|down|on|to)\b)",
            r"its on your \1",
        ),
        (
            "finish/ over/ stops/ runs out",
            rf"\b(when|once|where|as soon as|till|until) (?:the|this|that|your) ({HALL})"
            r" (?:finishes|is finished|is over|gets over|stops|runs out)\b",
            r"\1 the \2 ends",
        ),
        ("opposite", r"\b(?:just |directly )?opposite (?:to )?you\b", "in front of you"),
        (
            "getting/coming/stepping/ down from",
            r"\b(?:after|on|upon|when|once) (?:getting|coming|stepping|you get|you come|you step)"
            r" (?:down|out|off) (?:from|of) (?:the )?elevator\b",
            "when you get off the elevator",
        ),
        (
            " bend/ curve/ corner",
            r"\bthere(?:s| is| will be| is going to be| comes) (?:n1|a|an|one)"
            r" (?:bend|curve|corner|turn)"
            r" (?=(?:to|towards) (?:the |your )?(?:left|right)\b)",
            "the hallway bends ",
        ),
        (
            " bend/ curve",
            rf"\b({HALL}) (?:will |is going to )?(?:take|takes|make|makes|have|has) (?:n1|a|an|one)"
            r" (?:bend|curve|turn)\b",
            r"\1 bends",
        ),
        (
            _HALL_TURNS,
            rf"(?:(?:^|(?<=\| ))the ({HALL}) (?:will |is going to )?"
            rf"|\bthe ({HALL}) (?:will|is going to) )"
            r"(?:turn|turns|go|goes) (?=(?:to|towards) (?:the |your )?(?:left|right)\b)",
            lambda m: f"the {m[1] or m[2]} bends ",
        ),
        ("along with it", r"\b(?:go|goes|going|move) along with it\b", "follow it"),
        (
            "leave th/leave it",
            r"\bleave (that|it|this|them|those)(?: one)?\b"
            r"(?= (?:\| )*(?:and )?(?:keep|go|continue|walk|carry|proceed|move))",
            r"skip \1",
        ),
        (
            "| bends/| curves/| turns/| goes/| veers/| swings",
            rf"\bthe ({HALL}) \| (?=(?:bends|curves|turns|goes|veers|swings)\b)",
            r"the \1 ",
        ),  # "the hall, um, sort of bends round to the right"
        (
            "left the left/left | the left/right the right/right | the right/left your left"
            "/left | your left/right your right/right | your right",  # "to the left, yes, the left"
            r"\b((?:to|on) (?:the|your) (left|right))(?: \|)? (?:the|your) \2(?= \||$)",
            r"\1",
        ),
        ("over on/over to", r"\b(is|are|its|be) over (?=(?:on|to) )", r"\1 "),
        # terse: "follow bend", "at first left opening, straight on", "the fourth room, left side"
        (
            "follow bend/follow curve/follow corner",
            r"\bfollow (?=(?:bend|curve|corner)\b)",
            "follow the ",
        ),
        (
            "at o1/at o2/at o3/at o4/at o5/at o6/at o7/at o8/at o9",
            rf"\bat (?=o\d+ (?:left|right|{HALL}|opening)\b)",
            "at the ",
        ),
        (
            "straight on/straight through",
            r"(?:\bat |(?:^|(?<=\| )))(?:the )?"
            rf"((?:o\d+ |next )?(?:(?:left|right) (?:{HALL}|opening)"
            rf"|(?:{HALL}|opening) on (?:the|your) (?:left|right)))"
            r"(?: \|)? (?:go )?straight (?:on|through)\b",
            r"at the \1 | keep straight",
        ),
        (
            _HALL_BREAK_SIDE,
            rf"(?:^|(?<=\| ))(?:at )?(?:the )?end of (?:the )?({HALL}) \| (?=(?:left|right)\b)",
            r"at the end of the \1 turn ",
        ),
        (
            "| take it",
            rf"\b((?:the )?o\d+ (?:{HALL}|opening) on (?:the|your) (?:left|right))"
            r" \| take it(?= \||$)",
            r"take the \1",
        ),
        (
            "left side/right side",
            r"\b((?:rooms?|doors?|doorway|office|lab|suite|classroom|one|entrance|place|destination"
            r"|elevators?|kitchen|bathroom|restroom)(?: n\d+| [a-z]\d*)?|it|its)"
            r" (?:\| )?(?:the |your )?(left|right) side\b",
            r"\1 on the \2 side",
        ),
        (
            "| straight ahead/| dead ahead/| in front",
            rf"\b((?:the|a) (?:\w+ )?{DOOR}|(?:room|office|suite) n\d+)"
            r" \| (?=(?:straight ahead|dead ahead|in front of you|directly ahead)\b)",
            r"\1 is ",
        ),
        (
            "is there/are there",
            r"\b(is|are) there (?:\| )?(?:on )?(?:the |your )?(left|right) side\b",
            r"\1 on the \2 side",
        ),
        (
            "leave the/leave that",
            rf"\bleave (?:the|that) (left|right) side ({HALL}|opening)\b",
            r"go past the \2 on your \1",
        ),
        (
            "comes on/comes in on/comes up on/opens on",
            rf"\bwhere the ((?:o\d+ )?{HALL}) (?:comes|opens)(?: in| up)?"
            r" (?=on (?:your|the) (?:left|right)\b)",
            r"at the \1 ",
        ),
        (
            "you come to/you see/you reach",
            rf"(?:^|(?<=\| ))(at the (?:o\d+|next) (?:{HALL}|opening|intersection))"
            r" you (?:come to|see|reach)\b",
            r"\1",
        ),
        ("get it", r"\b(youll|you will) get it\b", r"\1 find it"),
        (
            "side the o/side | the o",
            r"\bon the (left|right) side(?: \|)? the (o\d+)"
            rf" ({HALL})(?: \|)? take (?:that|it)(?: one)?\b",
            r"take the \2 \3 on the \1",
        ),
        ("as it go ", r"\bas it go\b", "as it goes"),
        (
            "skip n",
            r"\bskip (n\d+) on (?:the |your )?(left|right)\b",
            r"skip \1 hallways on the \2",
        ),
    )
)
# "swing a left right away", "turn right right away": the second "right" says when.
_RIGHT_AWAY = re.compile(r"\b(left|right)(?: +\|)? +right +(?:away|now)\b")
# "turn left, hmm, right": a side reconsidered, as "no" says it.
_HMM = re.compile(
    r"\b(left|right)((?: +\|)? +)(?:h+m+|e+r+|u+h+)((?: +\|)? +)(?=(?:left|right)\b)(?!\1)"
)
_SPACES = re.compile(r" +")
_BOUNDARIES = re.compile(r"(?:\| )+")


def normalize(text: str) -> str:
    """Canonical words of ``text`` (see the module docstring); ``""`` when nothing is left."""
    s = unicodedata.normalize("NFKC", text).lower()
    s = s.encode("ascii", "ignore").decode("ascii")  # drops emoji, accents' residue, surrogates
    s = _TAG.sub(" ", s)
    s = _APOSTROPHE.sub("", s)
    s = _HYPHEN.sub(" ", s)
    s = _ORDINAL_DIGITS.sub(r" o\1 ", s)
    s = _DIGITS.sub(r" n\1 ", s)
    s = _PUNCT.sub(" | ", s)
    s = _OTHER.sub(" ", s)
    s = _RIGHT_AWAY.sub(r"\1", s)
    s = _HMM.sub(r"\1\2no\3", s)
    s = _WRAPPER.sub("", " ".join(_map_words(s.split())))
    s = _HEDGE.sub("", s)
    s = _JOINER.sub("|", s)
    s = _ORDINAL_FIX.sub("", s)
    s = _BOUNDARIES.sub("| ", _SPACES.sub(" ", s))  # what a hedge or filler leaves between
    s = rewrite(s, _REPAIRS)
    s = _CORRECTION.sub(_corrected, s)
    s = rewrite(s, _PARAPHRASES)  # after the corrections: "leave the first right, no, left alone"
    s = _GO_BY.sub("go by ", s)
    s = _BOUNDARIES.sub("| ", _SPACES.sub(" ", s).strip() + " ")
    return s.strip(" |")


def _corrected(m: re.Match[str]) -> str:
    """What a self-correction (:data:`_CORRECTION`) leaves: the new word, without the "it's" it
    was said with where it replaces a side in a phrase ("on your left, no, I believe it's right":
    "on your right")."""
    new = m["new"]
    before = m.string[: m.start()].rsplit(maxsplit=1)[-1:]  # the word before the corrected one
    if before and (before[0] in _SIDE_SLOT_LEAD or _ordinal(before[0])):
        new = re.sub(r"^(?:its|it) ", "", new)
    return new


# Words a side slot follows in a phrase ("on your …", "the next …"), for :func:`_corrected`.
_SIDE_SLOT_LEAD = wordset("the your on to turn go take make a next past")


def _map_words(raw: list[str]) -> list[str]:
    raw = raw[opening_acknowledgement(raw) :]  # "right, so turn around": agreement, not a turn
    words: list[str] = []
    for n, w in enumerate(raw):
        opening = n + 1 < len(raw) and (
            (n == 0 and w == "go" and raw[1] in _GO_OPENING - {"alright"})
            or (n == 0 and w == "go" and raw[1:3] == ["to", "start"])
            or (not words and w == "come" and raw[n + 1] in _COME_OPENING)
        )
        stutter = w in _STUTTERED and n and raw[n - 1] == w
        if w == "to" and raw[n + 1 : n + 2] not in _AFTER_TO_TO:
            stutter = False  # "go up to to": "to two"
        if opening or stutter:
            continue  # "go okay, at the end …": "so" heard as "go" (but "go alright": "a right")
        if (
            w == "like"
            and n
            and raw[n - 1] == "right"
            and " ".join(raw[n + 1 : n + 2]) in LANDMARK_NEXT
        ):
            words.append("by")  # "right like the mailboxes": "by" heard as "like"
        elif w in {"and", "so"} and _heads_off(raw[n + 1 : n + 4], words, opening=w == "and"):
            words.append("head" if w == "and" else "go")  # "and right then …", "so to your left"
        elif w == "you" and raw[n - 2 : n] in _ON_YOU and raw[n + 1 : n + 2] in _A_SIDE:
            words.append("your")  # "it's on you right" (but "in front on you, right by …")
        elif w == "alright" and n and raw[n - 1] in _ALRIGHT_BEFORE:
            words.append("right")  # ASR "on your alright"
        elif w not in _FILLERS:  # first, so "after uh that" is "after that"
            words.extend(_WORD_MAP.get(w, w).split())
    words = repair(drop_strays(restore_dropped(resound(words))))
    out: list[str] = []
    i, n = 0, len(words)
    while i < n:
        w = words[i]
        if w not in _CONTEXTUAL and w not in _BIGRAM_FIRST:
            out.append(w)  # most words map to themselves whatever their neighbours
            i += 1
            continue
        nxt = words[i + 1] if i + 1 < n else ""
        pair = _BIGRAM_MAP.get((w, nxt))
        if pair is not None:
            if pair:
                out.append(pair)
            i += 2
            continue
        if (w, nxt) in _FILLER_BIGRAMS:
            i += 2
            continue
        prev = out[-1] if any(o != BOUNDARY for o in out[-3:]) else ""  # "" = the start
        reached = (
            False  # "right" after a clause that reached a place: "all the way down, then right"
        )
        if w == "right" and prev == BOUNDARY:  # "left, no, sorry, right"; "…, the other way, right"
            said = [o for o in out[-5:] if o != BOUNDARY][-2:]
            if said and (said[-1] in CORRECTING or " ".join(said) in _CORRECTING_PAIRS):
                prev = "no"
            reached = bool(said) and said[-1] in _REACHED
        if w == "right":
            out.extend(read_right(prev, nxt, words[i + 2] if i + 2 < n else "", reached=reached))
        else:
            out.extend(_map_one(w, prev, nxt))
        i += 1
    return join_numbers(_lift_after_the(_no_repeats(out)))


def _heads_off(following: list[str], said: list[str], *, opening: bool) -> bool:
    """Whether "and"/"so" before ``following`` is a misheard "head"/"go" setting off somewhere.

    "and right then …" opening a reply, "step out and to the left" ("head to the left"), "you've
    got to and to the right" (no verb after "to"); "so to your left", "so by the next right"
    anywhere ("go to your left", "go by …").
    Said after another word, "and right" is a bare turn.
    """
    to_side = following[:1] == ["to"] and following[1:2] in (["the"], ["your"])
    to_side = to_side and following[2:3] in (["left"], ["right"])
    if not opening or (said and said[-1] in {"to", "here"}):
        # "you've got to and to the right", "from here and to the left": "head"; "you know, so by
        # the next right": "go"
        passing = not opening and following[:1] in (["by"], ["past"]) and following[1:2] == ["the"]
        return to_side or passing
    first = not said or said[-1] in {"out", "off", "sure", "anything", "problem", "thing"}
    return first and (
        to_side or following[:1] in (["left"], ["right"]) or following[:2] == ["down", "the"]
    )


# Words whose canonical form depends on them or their neighbours (see _map_one).
_CONTEXTUAL = (
    _FILLERS
    | _BOUNDARY_WORDS
    | set(CARDINALS)
    | set(ORDINALS)
    | wordset("to too for won lift right mom rear ride laughed hand nose")
)
_BIGRAM_FIRST = frozenset(first for first, _ in (*_BIGRAM_MAP, *_FILLER_BIGRAMS))


def _no_repeats(words: list[str]) -> list[str]:
    """Drop a word said twice in a row ("the the end"): speech recognisers keep stutters; and a
    phrase heard three times or more in a row ("next right next right next right"), a loop the
    recogniser falls into on noisy audio (twice is kept: "turn left turn left at the next one")."""
    words = [w for i, w in enumerate(words) if i == 0 or w != words[i - 1] or w == BOUNDARY]
    if len(set(pairwise(words))) > len(words) - 4:
        return words  # a phrase of k >= 2 words heard 3 times repeats 2k - 1 >= 3 word pairs
    return _LOOP.sub(r"\1", " ".join(words)).split()


_LOOP = re.compile(r"(?<![^ ])((?:[^ ]+ ){1,3}[^ ]+)(?: \1){2,}(?![^ ])")


def _lift_after_the(words: list[str]) -> list[str]:
    """ "the lift" is an elevator unless it is "on the lift" (ASR for "on the left")."""
    out = list(words)
    for i, w in enumerate(out):
        if w == "lift" and i and out[i - 1] in {"the", "your"}:
            on_side = i >= 2 and out[i - 2] in {"on", "to"}
            boarding = i >= 3 and out[i - 3] in {"get", "hop", "jump", "step"}
            sided = out[i + 1 : i + 2] in (["side"], ["hand"])  # "pass the lift side hallway"
            out[i] = "left" if (on_side or sided) and not boarding else "elevator"
    return out


def _map_one(w: str, prev: str, nxt: str) -> list[str]:
    """The canonical form of word ``w`` given its neighbours (prev is already mapped)."""
    if w in _FILLERS:
        return []
    if w in _BOUNDARY_WORDS:
        return [BOUNDARY]
    if w == "one" and (
        prev in {"the", "this", "that", "next", "last", "first"} or prev[1:].isdigit()
    ):
        return ["one"]  # "the next one", "the third one": a pronoun, not a count
    if w == "two" and nxt in {"the", "your", "a", "an", "level", "floor"}:
        return ["to"]  # ASR "go two the end"
    if w in CARDINALS:
        return [f"n{CARDINALS[w]}"]
    if w in ORDINALS:
        if w == "second" and prev == "a" and nxt not in {"left", "right", "hallway", "door"}:
            return []  # "wait a second"
        return [f"o{ORDINALS[w]}"]
    if w in {"to", "too"} and (nxt in _COUNT_NOUNS or prev in {"to", "floor", "level"}):
        return ["n2"]  # ASR "pass to hallways", "up to to"
    if w == "too":
        return ["to"] if nxt in {"the", "your", "a"} else []  # ASR "come too the end"
    if w == "for" and (nxt in _COUNT_NOUNS or prev in {"to", "floor"}):
        return ["n4"]
    if w == "won" and nxt in _COUNT_NOUNS:
        return ["n1"]
    if w == "lift" and prev in {"the", "your"}:
        return ["lift"]  # decided with more context by _lift_after_the
    if w == "lift":
        elevator = (prev in {"", BOUNDARY} and nxt == "on") or prev in {  # "| lift on your left"
            "ride", "use", "in", "into", "elevator", "of", "from",
        } or nxt in {
            "up", "down", "to", "lobby", "is", "are", "doors",
        }  # fmt: skip
        return ["elevator" if elevator else "left"]
    if w == "nose" and nxt in {"left", "right", "sorry", "wait", "the"}:
        return ["no"]  # ASR "right, nose left": "no, left"
    if w == "mom" and nxt in {"the", "your", "you", "a", "these"}:
        return ["on"]  # ASR "the room mom the right"
    if w == "rear" and nxt in {"left", "right", "straight", "ahead", "down"}:
        return ["veer"]  # ASR "rear right"
    if (
        w == "ride"
        and (prev in _RIDE_LEAD or prev in CORRECTING or _ordinal(prev))
        and (
            nxt not in _RIDE_NEXT or (prev == "the" and nxt not in {"elevator", "up", "down", "to"})
        )
    ):
        return ["right"]  # ASR "go ride from here"; "ride it up" stays
    if w == "laughed" and (prev in _RIDE_LEAD or prev in CORRECTING or _ordinal(prev)):
        return ["left"]  # ASR "take a laughed"; "the teacher laughed" stays
    if w == "hand" and prev in {"left", "right"}:
        return []
    return [w]


def _ordinal(word: str) -> bool:
    return word[:1] == "o" and word[1:].isdigit()
