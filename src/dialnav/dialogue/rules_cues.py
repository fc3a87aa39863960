"""The rule parser's cue types: what one matched phrase says about the route."""

from __future__ import annotations

import enum
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

__all__ = [
    "BOUNDARY",
    "ELEVATOR_WORDS",
    "HALL_WORDS",
    "ORDINAL_WORDS",
    "PASSING",
    "Cue",
    "CueKind",
    "Rewrite",
    "rewrite",
    "rewrites",
    "wordset",
]

BOUNDARY = "|"  # the clause-break word of normalised text (punctuation, "and", "then", …)


def wordset(words: str) -> frozenset[str]:
    """The set of the space-separated ``words`` (how every rule module writes its word lists)."""
    return frozenset(words.split())


# A rewrite of normalised text: (strings one of which the text must hold for the pattern to
# match, pattern, replacement). Most patterns cannot match most replies, so each runs only where
# one of its strings is in the text (latency).
Replacement = str | Callable[[re.Match[str]], str]
Rewrite = tuple[tuple[str, ...], re.Pattern[str], Replacement]


def rewrites(table: Iterable[tuple[str, str, Replacement]]) -> tuple[Rewrite, ...]:
    """Compile ``(triggers, pattern, replacement)`` rows; ``triggers`` are "/"-separated."""
    return tuple((tuple(t.split("/")), re.compile(p), r) for t, p, r in table)


def rewrite(text: str, table: Iterable[Rewrite]) -> str:
    """``text`` with each rewrite of ``table`` applied in order, where one of its triggers is in
    the text as it stands then."""
    for triggers, pattern, replacement in table:
        for trigger in triggers:  # (a plain loop: any() over a generator costs more per row)
            if trigger in text:
                text = pattern.sub(replacement, text)
                break
    return text


# Words both repair passes read (:mod:`rules_asr`, :mod:`rules_glue`).
HALL_WORDS = wordset("hall hallway corridor passage walkway aisle opening")
PASSING = wordset("past pass passing skip by")
ELEVATOR_WORDS = wordset("elevator elevators lift stairs")
ORDINAL_WORDS = wordset("first second third fourth fifth sixth")


class CueKind(enum.Enum):
    """What a matched phrase says about the route."""

    BOUNDARY = "boundary"  # clause break
    UNSURE = "unsure"  # "I'm not sure", "I don't know"
    NEGATION = "negation"  # "don't go into the library": the rest of the clause is ignored
    IGNORE = "ignore"  # landmarks passed ("past the kitchen on the right")
    RIDE = "ride"  # take the elevator / stairs: a floor change
    ELEVATOR_AT = "elevator-at"  # "the elevator is …": the next goal is the elevator's side
    OFF_ELEVATOR = "off-elevator"  # "when you get off": what follows is on the new floor
    BACK = "back"  # turn around
    ELBOW = "elbow"  # the hallway bends (side or either)
    PLACE = "place"  # an intersection a turn can happen at: end, elbow, int (side, ordinal)
    PASS = "pass"  # pass n branches (side)
    TURN = "turn"  # take a direction (side or None, ordinal)
    GOAL = "goal"  # where the destination is (side, or F)
    MOVE = "move"  # drive on (go, walk, straight, down the hall)


@dataclass(frozen=True, slots=True)
class Cue:
    """One matched phrase: its kind and details.

    ``side`` is ``left``/``right``/``None`` (``F`` for a goal ahead); ``n`` a count or ordinal;
    ``flag`` a rule-specific detail (e.g. ``to`` for a place one drives *to*, ``weak`` for a goal
    inferred from "through the door", ``verb`` for a turn said with a verb).
    """

    kind: CueKind
    side: str | None = None
    n: int | None = None
    flag: str = ""
