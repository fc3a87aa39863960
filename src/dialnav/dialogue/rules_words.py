"""Word classes the rule parser's phrase table (:mod:`rules_lexicon`) is written with.

Each is a regular-expression fragment over the canonical words of :mod:`rules_normalize`: the
ways a side is said ("on your left"), the words for a hallway, a branch, a door, the copulas that
open a goal ("it's", "you'll see it"), and the verbs of moving and turning.
"""

from __future__ import annotations

__all__ = [
    "ACTION",
    "BENDS",
    "BRANCH",
    "COPULA",
    "DOOR",
    "ELEVATOR",
    "FLOORISH",
    "GOES_ON",
    "HALL",
    "HALL_NOUNS",
    "MOVE_VERB",
    "ON_SIDE",
    "ON_SIDE_HEARD",
    "STAIRS",
    "TURN_VERB",
]

ON_SIDE = r"(?:on|to|off to|off) (?:your |you |the |that |a |its )?(?:far |very )?"
# The same for a goal, with up to three misheard or stray words before the side ("on the i'm left",
# "on new left"); a word that starts an instruction or names a side ends it.
ON_SIDE_HEARD = (
    r"(?:on|to|off to|off) (?:(?!(?:go|goes|going|turn|turns|turned|turning|take|taking|walk"
    r"|walking|head|heading|keep|make|making|hang|hook|swing|bear|veer|cut|start|ill|so|level"
    r"|floor|left|right)\b)\w+ ){0,3}?"
)
HALL_NOUNS: tuple[str, ...] = (
    "hallway", "hall", "corridor", "passage", "passageway", "aisle", "walkway", "path", "alley",
    "way", "road",
)  # fmt: skip
HALL = rf"(?:{'|'.join(HALL_NOUNS)})"
BRANCH = (
    r"(?:intersection|junction|crossing|crossroads|cross hall|hallway|hall|corridor|branch(?! off)"
    r"|turnoff|side hall|side hallway|side corridor|passage|passageway|walkway|aisle)"
)
DOOR = (
    r"(?:doors?|doorway|room|office|entrance|opening|lab|classroom|suite|one|bathroom|restroom"
    r"|kitchen|bedroom|closet|space|area|place|destination|conference room|cubicle|desk|bench)"
)
COPULA = (
    r"(?:its|it is|itll be|it will be|it should be|it would be|it going to be|it is going to be"
    r"|youll (?:see|find) it|you will (?:see|find) it|youll see|you will see|should be|will be"
    r"|would be|is|are|thats|which is)"
)
# Verbs that start a new instruction: a goal phrase ("it's … on your left") never spans one.
ACTION = r"(?:go|turn|take|walk|head|keep|ignore|skip|make|hang|follow|set(?= off))"
# What a hallway does: a goal phrase never spans one ("that's easy, the corridor bends left").
BENDS = r"(?:bends|curves|turns|jogs|swings|veers|bears)"
MOVE_VERB = (
    r"(?:go|goes|going(?! to (?!the |a |an |your |that ))|walk|walking|walked|head|heading|drive"
    r"|driving|move|moving|continue|continuing"
    r"|proceed|travel|navigate|roll|pull|come(?! from)|follow|(?<!the )(?<!emergency )exit|leave"
    r"|leaving|exiting|run|keep|cross|pass|enter|carry on)"
)
TURN_VERB = (
    r"(?:turn|take|make|hang|hook|swing|bear|veer|cut|go|goes|head|keep|stay|stick|hug|going|heading"
    r"|turning|walking|walk|taking|hanging|making|turned|branch off|peel off|turn off|face|set off"
    r"|setting off|start off|starting off|head off|heading off|go off|pivot|rotate|step|steer)"
)
# What is said right after a branch one passes ("at the opening on your left, keep going").
GOES_ON = (
    r"(?:youll |you will |you )?(?:just )?(?:dont turn|keep going|stay straight|go straight"
    r"|continue|carry on|ignore it|keep straight|go past it|pass it|skip it|go on straight|keep on"
    r"|carry straight)"
)
ELEVATOR = r"(?:elevators?|elevator bank|escalators?)"
STAIRS = r"(?:stairs|staircase|stairwell|stairway|steps)"
FLOORISH = r"(?:o\d+|n\d+|top|ground|basement|lobby|next|main|upper|lower|other)"
