"""The rule parser's phrase table: normalised words → route cues (see :mod:`rules_scan`).

Each rule is a regular expression over the canonical words of :mod:`rules_normalize`; all rules are
compiled into one alternation, tried left to right at each position, earlier rules first, so the
table order is the priority ("turn around" before "turn", "to the left" before "to the …"). A rule
names the :class:`CueKind` it yields and may capture ``side`` (left/right) and ``n`` (a count or
ordinal) in groups named ``<rule>_side`` / ``<rule>_n`` (``<rule>_side2``, … when several). The
word classes the patterns use (hallways, doors, sides, verbs) are in :mod:`rules_words`, the
patterns of how a destination is said in :mod:`rules_goals`.
"""

from __future__ import annotations

from typing import Final

from dialnav.dialogue.rules_cues import CueKind
from dialnav.dialogue.rules_goals import (
    GOAL_AHEAD,
    GOAL_DOOR_SIDE,
    GOAL_ITS_SIDE,
    GOAL_ON_SIDE,
    GOAL_SIDE_DOOR,
    GOAL_SIDE_SAID,
    GOAL_THROUGH,
)
from dialnav.dialogue.rules_words import (
    ACTION,
    BRANCH,
    DOOR,
    ELEVATOR,
    FLOORISH,
    GOES_ON,
    HALL,
    MOVE_VERB,
    ON_SIDE,
    STAIRS,
    TURN_VERB,
)

__all__ = ["RULES"]

# (rule name, cue kind, flag, pattern). Order is priority at a given position.
# After a side: "… on your left is the room" names the goal, not the branch or landmark before it
# (but in "past the opening on your right is the door straight ahead" the side is the opening's).
NAMES_GOAL = rf"(?! (?:is|are) (?:it|the {DOOR})(?= \||$))"

RULES: Final[tuple[tuple[str, CueKind, str, str], ...]] = (
    ("bd", CueKind.BOUNDARY, "", r"\|"),
    (
        "un",
        CueKind.UNSURE,
        "",
        r"(?:im|i am|i) (?:not|at) (?:\w+ )?(?:sure|certain|positive)|not (?:sure|certain)"
        r"|(?:im|i am) not(?= (?:how|which|where)\b)"
        r"|(?:i )?(?:dont|do not|didnt) (?:\w+ )?(?:know|remember|recall)"
        r"(?: where (?:the |it )?(?:\w+ )?(?:is|are))?|no (?:idea|clue)"
        r"|i (?:forget|forgot)(?= \||$| the rest| where| how| which| what| after| it)"
        r"|(?:i )?(?:cant|can not|cannot) remember|(?:im|i am) (?:lost|unsure)"
        r"|(?:never|not) been(?: (?:to|in|there)(?: the| that| this)?(?: \w+)?)?"
        r"|beats me|who knows|no (?:\w+ )?idea|all idea|(?:i )?wish i knew|you got me|not a clue"
        r"|someone (?:\w+ )?(?:might|may|could|would|will|should|can) (?:know|help)"
        r"|not the (?:right|best) person"
        r"|somewhere(?! (?:around|near|by|close to|next to) (?:the|a|an|some)\b)"
        r"(?: over)?(?: there| around| here)?|(?:thats|that is) (?:as far as|all)"
        r" i (?:know|remember)|(?:about |as )?(?:as )?far as i (?:can )?(?:get|take) you",
    ),
    (
        "pn",
        CueKind.PASS,
        "",
        rf"(?:dont|do not|never) (?:turn|take|go)(?: at| down| into)?"
        rf" (?:the |a |your |that |this )?"
        rf"(?:o1 |next )?(?:n(?P<pn_n>\d+) )?(?:(?P<pn_side>left|right)s?(?: {BRANCH}s?| turn)?"
        rf"|{BRANCH} {ON_SIDE}(?P<pn_side2>left|right))",
    ),
    (
        "ip",
        CueKind.MOVE,
        "pass",
        r"(?:dont|do not) (?:turn|take it|take that)|ignore (?:it|that|this|them)"
        r"|(?:stay|keep|go|continue|head|keep going|keep walking|go on|keep on|carry)(?: it)?"
        r" straight"
        r"|go with it"
        r"|(?:walk|go|drive) (?:past|by) it|pass it|keep going|keep(?= \||$)"
        r"|carry on(?! (?:to |towards? )?(?:the |your )?(?:left|right))",
    ),
    (
        "ng",
        CueKind.NEGATION,
        "",
        r"(?:dont|do not|never|shouldnt|should not|avoid|not) (?:\w+ )?(?:go|turn|take|make|enter"
        r"|walk|head)\b",
    ),
    (
        "lm",
        CueKind.IGNORE,
        "",
        rf"(?:past|by|next to|beside|near|across from|opposite|after|before) (?:the |a |an )?"
        rf"(?:\w+ )?(?:{ELEVATOR}|{STAIRS})",
    ),
    (
        "rd",
        CueKind.RIDE,
        "",
        rf"(?:take|ride|use|get in|get on|get into|hop in|hop on|catch|board|jump in|climb)"
        rf"(?: the| an| a| one of the| that| those)? (?:{ELEVATOR}|{STAIRS})"
        rf"(?: (?:up|down))?(?: (?:to )?(?:the )?{FLOORISH}(?: floor| level)?)?"
        # "go up in the elevator", "head down on the lift to three"
        rf"|(?:go|head|ride|come|get|travel) (?:up|down) (?:in|on|with|using) (?:the |an |a )?"
        rf"{ELEVATOR}(?: (?:to )?(?:the )?{FLOORISH}(?: floor| level)?)?",
    ),
    (
        "rs",
        CueKind.RIDE,
        "",
        rf"(?:(?:go|walk|head|come|run|climb|take it|ride it|take them|take that|it) )?(?:up|down)"
        rf" (?:the |a |one |some |n\d+ )?(?:flights? (?:of )?)?(?:{STAIRS}|floors?|levels?)"
        rf"|(?:(?:(?:go|head|walk|come|run) )?(?:up|down)stairs|(?:go|head|walk) stairs(?= to))"
        rf"(?: to (?:the )?(?:o\d+|n\d+)(?: floor| level)?)?"
        rf"|get (?:yourself )?(?:to )?(?:the )?(?:floor |level )?"
        rf"(?:o\d+|n\d+|basement|lobby|ground floor|top floor)"
        rf"(?! {DOOR}| {HALL})"
        rf"|(?:(?:go|head|take it|ride it|take that|take them|it|come|ride) )?(?:up|down)"
        rf" (?:to )?(?:the )?"
        rf"(?:floor |level )?(?:o\d+|n\d+|basement|lobby)(?: floor| level)?(?! {HALL})"
        rf"|(?:go|get|head|come)(?: up| down)? to the o\d+(?= \||$)"
        rf"|(?:(?:go|head|get|come|take it|ride it) )?(?:up|down) (?:to )?(?:the )?{FLOORISH}"
        rf" (?:floor|level)"
        rf"|(?:take|ride) it (?:to )?(?:the )?(?:o\d+|n\d+)(?: floor| level)?"
        rf"|(?:hop|get|step) (?:on|in)(?= \||$)"
        rf"|press (?:the )?(?:button )?(?:for )?(?:the )?(?:floor |level )?(?:n\d+|o\d+)"
        rf"|(?:to|on|onto) (?:the )?(?:o\d+|top|next|ground|basement) (?:floor|level)"
        rf"|(?:(?:go|get|head|come) )?(?:to|on) (?:floor|level) n\d+"
        r"|(?:go|head|get|come) (?:up|down) there(?: first)?"  # ("it's on five, so go up there")
        r"|o\d+ floor(?! (?:on|to) )",  # ("the fourth floor on your left": a misheard door)
    ),
    (
        "of",
        CueKind.OFF_ELEVATOR,
        "strong",
        rf"(?:(?:once|when|after|as soon as) you )?(?:get|getting|step|stepping|come|coming)"
        rf" off(?: (?:of )?(?:the )?{ELEVATOR})?(?: (?:on|at) (?:n\d+|o\d+|the \w+ floor))?"
        rf"|(?:once|when) you (?:are|get) (?:up|down) there|when the doors open"
        rf"|(?:once|when) you are (?:off |out of )?the {ELEVATOR}"
        rf"|(?:come|coming|step|stepping|get|getting) out (?:of )?(?:the )?{ELEVATOR}"
        rf"|(?:get|step|come) out of (?:the )?{ELEVATOR}|(?:exit|leave|leaving|exiting)"
        rf" (?:the )?{ELEVATOR}|out of the {ELEVATOR}|off (?:of )?(?:the )?{ELEVATOR}",
    ),
    # "when you step out": of the elevator, said as the time of the next step, not as a movement
    (
        "ot",
        CueKind.OFF_ELEVATOR,
        "when",
        r"(?:once|when|after|as soon as) you (?:get|step|come|walk) out(?! of (?!the elevator))",
    ),
    ("ow", CueKind.OFF_ELEVATOR, "weak", r"(?:get|step) out"),
    (
        "fe",
        CueKind.IGNORE,
        "",
        rf"(?:find|look for|locate|search for) (?:an |the |a |one of the )?{ELEVATOR}",
    ),
    (
        "ea",
        CueKind.ELEVATOR_AT,
        "to",
        rf"(?:to|toward|towards|reach|get to) (?:the |an )?{ELEVATOR}",
    ),
    (
        "eb",
        CueKind.ELEVATOR_AT,
        "",
        rf"(?:theres an? |there is an? |(?:youll|you will) (?:see|find|spot|notice) (?:the |an )?)?"
        rf"(?:the )?{ELEVATOR}(?: (?:is|are|will be|should be|ll be|re))?"
        rf"|(?:the )?{STAIRS} (?:is|are|will be|should be)",
    ),
    (
        "ue",
        CueKind.ELBOW,
        "",
        r"(?P<ue_side>left|right) u turn|u turn (?:to the |to your )?(?P<ue_side2>left|right)"
        r"|u turn around",
    ),
    (
        "bk",
        CueKind.BACK,
        "",
        r"turn(?:ed|ing)? (?:back |all (?:the )?way )?a?round|turn n180(?: degrees?)?"
        r"|(?:go|goes|going|head|walk|build|broke|face|facing) (?:the )?(?:other|opposite)"
        r" (?:direction|way)|double back"
        r"|(?:do|make|pull|take|hang) an? (?:n180|u turn(?! around))|u turn(?! around)|about face"
        r"|(?:(?:do|make|pull|take|hang|hook|still|doing)(?: an?| the| to the)? )?n180"
        r"|back the (?:other|opposite) (?:way|direction)|u (?!that|it|this)\w+ turn(?! around)"
        r"|(?:go|head|walk|come|drive|move|turn|go right|come right|head straight) back"
        r"(?: around)?(?! (?:to |towards )?(?:the |your )(?:left|right))"
        r"|back the way you came|the way you came|behind you|(?:go )?backwards?|reverse"
        r"|retrace (?:your|my) steps"
        r"|(?:spin|flip|swing|whip|turn yourself)(?: back)? a?round|opposite direction|wrong way"
        r"|(?:face|facing) the other way",
    ),
    (
        "sl",
        CueKind.MOVE,
        "straight",
        r"(?:(?:turn|bear|veer|go|head|angle) )?(?:slight|slightly|a little|a bit|a little bit"
        r"|a tad)(?: to)?(?: the| your)? (?:left|right)",
    ),
    (
        "ps",
        CueKind.PASS,
        "",
        rf"(?:pass|past|passing|skip|skipping|go by|going by|walk by|walking by|ignore|cross"
        rf"|crossing|miss|after"
        rf"|count|counting|(?<!right )(?<!left )(?<!start )(?<!starting )by)"
        rf"(?: by)? (?:(?:the|a|an|your|that|its) ){{0,2}}(?:o1 )?"
        rf"(?:(?:n|o)(?P<ps_n>\d+) |next |another )?"
        rf"(?:(?P<ps_side>left|right) )?"
        rf"(?P<ps_noun>{BRANCH}s?|lefts?|rights?|branches|openings?|turns?"
        rf"|(?:(?<=left )|(?<=right ))turnings?)"
        rf"(?: (?:(?:on|to) (?:(?!left|right)\w+ ){{0,2}}?|your |the )?(?P<ps_side2>left|right)"
        rf"(?: side)?{NAMES_GOAL})?"
        rf"|(?:go |walk )?(?:past|pass) the (?:o1 |next )?{ON_SIDE}(?P<ps_side4>left|right)"
        rf"|let (?:the |a )?(?:o1 )?(?:n(?P<ps_n2>\d+) )?(?:(?P<ps_side5>left|right) )?"
        rf"(?P<ps_noun2>{BRANCH}s?|turns?|openings?)(?: {ON_SIDE}(?P<ps_side6>left|right))?"
        rf" (?:(?:go|going|goes|do)(?: by| like)?|pass)"
        rf"(?: {ON_SIDE}(?P<ps_side3>left|right))?",
    ),
    (
        "pl",
        CueKind.MOVE,
        "",
        r"(?:pass|past|passing|go by|walk by|going by) (?:the |a |an |some )?(?:\w+ ){0,3}?"
        rf"{ON_SIDE}(?:left|right)(?: side)?{NAMES_GOAL}",
    ),
    (
        "eh",
        CueKind.ELBOW,
        "",
        rf"(?:the )?(?:{HALL}|it|itll|that|this)(?: {HALL})? (?:kind of |sort of |then |up )?"
        rf"(?:bends|curves|turns|veers|hooks|swings|jogs|bears|goes"
        rf"|(?<=will |itll )(?:bend|curve|jog|veer|hook|swing|turn))(?: around)?"
        rf"(?: to)?(?: the| your| my)? (?P<eh_side>left|right)"
        rf"|(?:the )?(?:{HALL}|it|that) (?:bends|curves|turns|curve|bend)"
        rf"(?: around| a corner| a bit| a little| slightly)?"
        r"(?= \||$|(?: \w+){0,2}? (?:follow|of it|load|ill it|go with it)\b"
        r"| and| go| stay| youll| you| them| then| just| so| ill| with)"
        rf"|(?:(?:itll|it|will) )?(?:jogs?|(?<=will )(?:bend|curve))(?: around)?(?: to)?"
        rf"(?: the| your| my)? (?P<eh_side3>left|right)"
        rf"|(?:the )?{HALL} (?P<eh_side2>left|right)"
        rf"(?= (?:youll |you will |just )?(?:stay|follow))",
    ),
    (
        "ei",
        CueKind.ELBOW,
        "",
        r"(?:as|where) (?:it|the hall|the hallway|the corridor) (?:bends|curves|turns)(?: around)?"
        r"(?: to)?(?: the| your)? (?P<ei_side>left|right)",
    ),
    (
        "pa",
        CueKind.PLACE,
        "around",
        rf"(?:turn |take |follow |following )?(?:around|round) (?:the |a |that )?"
        rf"(?:corner|bend|curve)s?"
        rf"(?: (?:to |on )?(?:the|your) (?P<pa_side>left|right))?"
        rf"|follow(?:ing)? (?:the|that|this) (?:curve|bend|corner)(?: around)?"
        rf"(?: (?:to )?(?:the |your |a )?(?P<pa_side4>left|right))?"
        rf"|(?:turn|take) (?:the|that|a) (?:corner|bend)"
        rf"(?: (?:to )?(?:the |your )?(?P<pa_side2>left|right))?"
        rf"|(?:{HALL}|it|that|at|for) (?:all the way )?a?round"
        rf"(?! (?:the |a )?(?:corner|bend|curve))"
        rf"(?: (?:to )?(?:the |your |a )?(?P<pa_side3>left|right))?"
        rf"|(?:all the way |the way )around(?! (?:the |a )?(?:corner|bend|curve))"
        rf"|(?:as|where) (?:it|the hall|the hallway) (?:bends|curves)",
    ),
    (
        "pc",
        CueKind.PLACE,
        "elbow",
        r"(?:at |to |reach |until )?(?:the |a |your )?(?:o\d+ |next )?(?:corner|bend|curve)s?",
    ),
    (
        "pe",
        CueKind.PLACE,
        "end",
        rf"(?:(?P<pe_to>at|to|until|till|reach|reaches|get to|come to|hit|toward|towards"
        rf"|all the way to"
        rf"|all the way down to|down to|up to) )?"
        rf"(?:(?:the |that |this |a )?(?:very )?(?:far )?ends?"
        rf"(?: of (?:the |this |that )?{HALL}s?)?|(?:a |the )?deadend"
        rf"|(?:a |the |its |that |this |(?<=at ))t(?: junction| intersection)?"
        rf"|t (?:junction|intersection)"
        rf"|(?:the |a )?fork)"
        rf"|(?:where |until |till )?(?:it|the {HALL}|(?<=where |until )(?:turn|go|for|that))"
        rf" (?:dead )?(?:ends|stops|splits|starts|runs out|gives out)"
        rf"|where (?:dead )?(?:ends|stops)"
        rf"|(?<=you )go any (?:further|farther)"
        rf"|(?:(?:until|till|when|once) (?:you )?)?(?P<pe_to2>run out(?: of| \w+)?|hit the"
        rf"|as far as|cant go any|cant(?= any)|can not go any|cant go straight"
        rf"|cant go(?= further| farther)"
        rf"|all (?:the|that|a) way"
        rf"|cant(?: \w+){{0,2}}?(?= any (?:further|farther)| straight anymore)"
        rf"|all the (?:\w+ )?(?=down))"
        rf"(?: {HALL}s?| room| (?:back |far )?wall| you can| it goes| further| farther| down"
        rf"| any further| any farther| straight anymore| go straight anymore)?",
    ),
    (
        "pi",
        CueKind.PLACE,
        "int",
        rf"(?:(?P<pi_to>at|to|reach|get to|hit|until|till|into) )?(?:the |a |an |your )?"
        rf"(?:(?:o(?P<pi_n>\d+)|next) )?(?:(?P<pi_side>left|right) )?"
        rf"(?:intersection|junction|crossing|crossroads|cross {HALL}|four way|n4 way"
        rf"|branch(?! off))"
        rf"(?: (?:on|to) (?:your|the) (?P<pi_side2>left|right){NAMES_GOAL})?"
        rf"(?: (?:up |just )?ahead(?! of))?"  # "at the junction ahead": where, not a movement
        rf"|(?:(?P<pi_to2>at|to|reach|get to|hit|until|till|into) )?(?:the |a |an |your )?"
        rf"(?:(?:o(?P<pi_n2>\d+)|next) (?:(?P<pi_side3>left|right) )?|(?P<pi_side4>left|right) )"
        rf"{BRANCH}(?: (?:on|to) (?:your|the) (?P<pi_side5>left|right))?"
        rf"|(?:the |a |an )?{BRANCH} {ON_SIDE}(?P<pi_side6>left|right)(?: side)?"
        rf"|(?:where )?(?:the )?(?:halls|hallways|corridors|passages|walkways|aisles|paths)"
        rf" (?:meet|cross|intersect|join)|(?:where|when) (?:it|the {HALL}) opens up"
        rf"|where (?:the )?{HALL} (?:crosses|meets|intersects)"
        rf"|at (?:the |a |an |that |this |its )?(?:(?:o(?P<pi_n5>\d+)|next) )?opening"
        rf"(?: {ON_SIDE}(?P<pi_side10>left|right))?"
        rf"|(?:the |a |an |your )?(?:(?:o(?P<pi_n4>\d+)|next) )?opening"
        rf" {ON_SIDE}(?P<pi_side9>left|right)"
        rf"(?= (?:\| )?{GOES_ON})"
        rf"|(?:at |to )?(?:the |a |an |your )?(?:(?:o(?P<pi_n3>\d+)|next) )?"
        rf"(?P<pi_side8>left|right) opening"
        # "at the first left, just keep going": a branch one goes on past, said as its side
        rf"|at (?:the |your )(?:(?:o(?P<pi_n6>\d+)|next) )?(?P<pi_side11>left|right)"
        rf"(?: turn| opening| branch| turnoff)?"
        rf"(?= (?:\| )?{GOES_ON})"
        rf"|(?:(?:where|when|once) )?(?:theres |there is )?(?:a |the |another )?{BRANCH}s?"
        r" (?:goes off|goes(?: \w+)?|going|heading|leading|opens(?: up)?"
        rf"|branches off|comes in|appears|splits off|leads off|heads off)"
        rf"(?: {ON_SIDE}| off| into the)? ?"
        rf"(?P<pi_side7>left|right)",
    ),
    (
        "ia",
        CueKind.IGNORE,
        "",
        rf"(?:its|it is|itll be)(?: just| right)? (?:after|past|before|beyond) (?:the|a|an|some)"
        rf"(?! (?:\w+ )?(?:{DOOR}|{BRANCH}|end|corner|o\d+|next|left|right)\b)(?: \w+){{1,2}}",
    ),
    (
        "lp",
        CueKind.PLACE,
        "landmark",
        r"(?:at|after|when you (?:reach|get to|see|come to)|once you (?:reach|pass|see|get to))"
        r" (?:the|a|an|that|this)"
        r" (?!end|corner|start|beginning|moment|(?:o\d+ |next )?(?:left|right)\b)"
        rf"(?!(?:\w+ )?{BRANCH}\b)(?:\w+ ){{0,2}}?\w+",
    ),
    (
        "tv",
        CueKind.TURN,
        "verb",
        rf"{TURN_VERB}(?: a| an| the| your| it| to the| to your| on the| off to the| over to the"
        rf"| towards the| toward the| towards your| toward your"
        rf"| back to the| back to your| back| to| on your)?(?: o(?P<tv_n>\d+)| next| another)?"
        rf"(?: hard| sharp| quick| immediate)? (?P<tv_side>left|right)(?! u turn)"
        rf"(?: turn(?! around| back| round)| hand turn)?"
        rf"(?: n90 degrees?)?",
    ),
    (
        "th",
        CueKind.TURN,
        "verb",
        rf"(?:take|turn into|go into|go down|head down|duck into|pop into|cut into|slip into)"
        rf" (?:the |that |this |a )?"
        rf"(?:o(?P<th_n>\d+) |next )?(?:{BRANCH}|turn|turning|opening)"
        rf" {ON_SIDE}(?P<th_side>left|right)(?: side)?",
    ),
    (
        "to",
        CueKind.TURN,
        "",
        r"(?:(?:at|to) )?(?:the |your |a |an )?(?:o(?P<to_n>\d+)|next|another|immediate)"
        r"(?: hard| sharp)?"
        r" (?P<to_side>left|right)(?: turn(?! around| back| round))?",
    ),
    ("ga", CueKind.GOAL, "", GOAL_SIDE_SAID),
    (
        "lt",
        CueKind.IGNORE,
        "",
        rf"(?:theres|there is|there are)"
        rf" (?!(?:a |an |the |some )?(?:{BRANCH}|opening|elevator|it\b))"
        rf"(?:a |an |the |some )?(?:(?!its |it |is |go )\w+ ){{0,5}}?{ON_SIDE}"
        r"(?:left|right)(?: side)?"
        r"|(?:go|walk|pass|come|going) by (?:a |an |the |some )?\w+(?: \w+)?"
        # "you'll pass the restrooms", "you walk past a bench": a landmark on the way, no branch
        rf"|(?:(?:youll|you will|you) (?:walk |go |walked )?(?:pass|past|by)|pass)"
        rf" (?!(?:\w+ ){{0,2}}?(?:{BRANCH}s?|openings?|lefts?|rights?"
        rf"|turns?|it|them|that)\b)(?:(?:(?!{ACTION}\b|its?\b|is\b)\w+ ){{0,5}}?{ON_SIDE}"
        rf"(?:left|right)(?: side)?|(?:a |an |the |some )?(?!{ACTION}\b)\w+"
        rf"(?: (?!{ACTION}\b|so\b|its?\b|is\b|the\b|then\b)\w+)?)",
    ),
    ("gy", CueKind.GOAL, "", GOAL_ITS_SIDE),
    ("gc", CueKind.GOAL, "", GOAL_SIDE_DOOR),
    (
        "tc",
        CueKind.TURN,
        "complement",
        rf"(?:to|towards|toward) (?:the|your) (?P<tc_side>left|right)(?! {DOOR})(?: side)?",
    ),
    ("gb", CueKind.GOAL, "", GOAL_DOOR_SIDE),
    ("gd", CueKind.GOAL, "weak", GOAL_ON_SIDE),
    ("gf", CueKind.GOAL, "F", GOAL_AHEAD),
    (
        "tn",
        CueKind.TURN,
        "verb",
        r"take (?:that|it|this|the next|the o(?P<tn_n>\d+))(?: one| n1)?"
        r"(?! all the way| to| up| down| straight| around)|turn",
    ),
    ("tb", CueKind.TURN, "", r"(?P<tb_side>left|right)(?: turn)?"),
    ("gw", CueKind.GOAL, "weak", GOAL_THROUGH),
    (
        "mv",
        CueKind.MOVE,
        "",
        rf"{MOVE_VERB}|straight|forward|ahead|upwards|onward"
        rf"|down (?:the|this|that) {HALL}(?! (?:bends|curves|turns|swings|jogs|veers)\b)"
        rf"|down there|down a bit|down it|until|till",
    ),
)
