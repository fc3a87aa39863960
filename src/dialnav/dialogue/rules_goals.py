"""How a destination is said: the goal patterns of the rule parser's phrase table.

Each is a regular-expression fragment over the canonical words of :mod:`rules_normalize`, used by
:mod:`rules_lexicon` in its priority order: a side named for the destination ("it's the third
door on your left", "the office on your right"), the destination ahead or reached ("it's straight
ahead", "you'll run right into it"), and weak goals that only imply one ("through the door").
"""

from __future__ import annotations

from typing import Final

from dialnav.dialogue.rules_words import (
    ACTION,
    BENDS,
    COPULA,
    DOOR,
    ON_SIDE,
    ON_SIDE_HEARD,
)

__all__ = [
    "GOAL_AHEAD",
    "GOAL_DOOR_SIDE",
    "GOAL_ITS_SIDE",
    "GOAL_ON_SIDE",
    "GOAL_SIDE_DOOR",
    "GOAL_SIDE_SAID",
    "GOAL_THROUGH",
]

# A new clause's subject: a goal phrase never spans one ("it's the door straight ahead, there's a
# fish tank on your right": the side is the fish tank's).
SUBJECT = r"(?:theres|there is|youll|you|its)"

# "it's the third door on your left", "the room is on the right": a copula, then the side.
GOAL_SIDE_SAID: Final = (
    rf"{COPULA}(?: (?!{ACTION}\b|{BENDS}\b|{SUBJECT}\b)\w+){{0,7}}? {ON_SIDE_HEARD}"
    r"(?P<ga_side>left|right)(?: side)?"
)

# "it's on your left", "look to your right".
GOAL_ITS_SIDE: Final = (
    r"(?:its|it is|itll be|it will be|will be) (?:on )?(?:your|you|the) (?P<gy_side>left|right)"
    r"(?! turn| hall| hallway)|look (?:to |at )?(?:your |the )?(?P<gy_side2>left|right)"
)

# "the left door", "through the right door".
GOAL_SIDE_DOOR: Final = (
    rf"(?:(?:to|towards|toward|into|through) )?(?:the |your )?(?P<gc_side>left|right) {DOOR}"
)

# "the office on your right", "the door the left" (a dropped "on"); never across an instruction
# ("I know that one, go to your right").
GOAL_DOOR_SIDE: Final = (
    rf"{DOOR}(?: (?!{ACTION}\b|{BENDS}\b|{SUBJECT}\b)\w+){{0,3}}? {ON_SIDE_HEARD}"
    r"(?P<gb_side>left|right)(?: side)?"
    rf"|{DOOR} (?:the|your) (?P<gb_side2>left|right)\b"
)

# A weak side: "on your left", "the right side" with nothing said of what is there.
GOAL_ON_SIDE: Final = (
    r"on (?:your |the )?(?:far |very )?(?P<gd_side>left|right)(?! wall| side of)(?: side)?"
    r"|(?:your|the) (?P<gd_side2>left|right) side(?! of)"
)

# The destination ahead ("it's straight ahead", "in front of you", "the last door"), or here
# ("stop", "you're there", "you'll run right into it").
GOAL_AHEAD: Final = (
    rf"(?!are\b){COPULA}(?: (?!somewhere)\w+){{0,3}}?(?: right| just| directly| straight)?"
    r" (?:in front of you|in front"
    r"|ahead(?: of you)?|straight ahead|straight on|dead ahead"
    r"|(?<!ed )(?<!dim )(?<!dark )(?<!quiet )(?<!busy )(?<!noisy )(?<!loud )there"
    r"|at the (?:very )?end(?: of \w+ \w+)?"
    r"|the (?:last|final) (?:door|room|office|one)|across from (?:it|you))"
    r"|(?<!hallway )(?<!hall )(?<!corridor )(?<!passage )(?<!walkway )(?<!aisle )(?<!path )"
    r"in (?:\w+ )?front (?:of|at)(?: \w+)? you|dead ahead|directly ahead"
    r"|(?<!hallway )(?<!hall )(?<!corridor )(?:a?head|had) (?:of|on) you\b"
    r"|straight in front|the (?:last|final) (?:door|room|office)(?: ahead)?(?= \||$)"
    rf"|(?:{DOOR}|doors) (?:it )?"
    r"(?:straight ahead|directly ahead|straight on|straight(?= \||$))"
    rf"|{COPULA} straight(?= \||$)|(?:its|it is) (?:the|a) (?:double )?doors?(?= \||$)"
    r"|be facing(?: that| it)?(?= \||$)|(?:will|youll|you will|you) be facing(?: that| it)?"
    r"|stop|halt|wait(?! \|)|park|you are there|youll be there|you will be there|youve arrived"
    r"|you have arrived|you arrive|thats it|thats the (?:one|place|room)|there you go"
    r"|(?:see|find) it (?:ahead|in front)|you made it"
    r"|(?:youll |you will )?(?:run|bump|walk|go|head)(?: right| straight)? into it"
    r"|(?:run|bump)(?: right| straight| fright| light| it)? into(?: \w+)?(?= \||$)"
    r"|(?<!straight )(?<!go )(?<!walk )a?head (?:a |uh |the )?little ways?"  # "it's ahead a bit"
    r"|youll find it|(?:hit|meet|reach|face|see) it head on|head on(?= \||$)"
    r"|you will find it|youll see it|you will see it|(?:youll |you will )?be facing it"
)

# A weak goal ahead: "through the door", "until you reach the lab" (driving on to it).
GOAL_THROUGH: Final = (
    rf"(?:through|into|go in|step in|walk in|head in|enter|entering)"
    rf"(?: the| a| an| that| this| those)?(?: \w+){{0,2}}"
    rf" {DOOR}(?! (?:\w+ )?{ON_SIDE}(?:left|right))"
    rf"|(?<!next )(?<!close )(?<!way )(?:to|toward|towards|until|till|reach|get to|hit|up to)"
    rf" (?:the|a|an|that|this) (?!left|right|elevator)\w+(?! (?:\w+ )?{ON_SIDE}(?:left|right))"
    rf"|(?:until|till) you (?:reach|get to|see|hit|find|come to|arrive)"
)
