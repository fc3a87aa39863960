"""How sure the rule parser is of a reading: the situations in which its plan is often wrong.

The rule parser reads every reply deterministically, but some replies make it guess. Four such
situations, the first three found on the neural parser's calibration fold (speaker fold 3 of the
generated corpus, where the rule reading is right 97% of the time overall), the fourth on folds
0–3:

- ``opening-right``: the reply *opens* with "right", read as a turn. A reply's first "right" is
  as often agreement ("right, so turn around first") as a direction ("right and take the hall
  on your left"). The rules drop the agreeing "right" where the words after it say so
  (:func:`~dialnav.dialogue.rules_right.opening_acknowledgement`: a hesitation, an aside, a
  clause with its own subject); a "right" still read as a turn there is a guess.
- ``correction``: the reply takes something back ("left, no sorry, right", "I mean", "wait").
  The rules keep the last word said, which is not always what was corrected.
- ``bare-right``: a "right" said with no verb, determiner or count before it ("…, and right,
  at the end go left", "then right at the t"), read as a turn. Such a "right" is a turn as often
  as a discourse marker between instructions, and the words around it rarely tell which; the
  rules read it as a turn (on folds 0–3 of the generated corpus their otherwise sure readings of
  replies with one were wrong 3 to 15 times as often as their other readings).
- ``no-change``: the reply has words but the rules found nothing in it to change the plan.

Anything else is a *sure* reading. :class:`~dialnav.dialogue.neural.NeuralParser` lets its
network replace only doubtful readings, each kind with its own calibrated margin
(:mod:`dialnav.train.parser_gate`). The signal never changes a plan.
"""

from __future__ import annotations

import enum
import re

from dialnav.dialogue.rules_cues import Cue, CueKind
from dialnav.dialogue.rules_right import CORRECTING
from dialnav.dialogue.rules_scan import scan
from dialnav.plan import Plan

__all__ = ["Doubt", "doubt_of"]


class Doubt(enum.Enum):
    """Why a rule reading is doubtful; members are listed in priority order."""

    OPENING_RIGHT = "opening-right"
    CORRECTION = "correction"
    BARE_RIGHT = "bare-right"
    NO_CHANGE = "no-change"


_WORD = re.compile(r"[a-z]+")
# "scratch that", "my bad": corrections said without a correcting word of their own
_CORRECTING_PHRASES = re.compile(r"\b(?:scratch that|my bad|make that|or rather)\b")


def doubt_of(
    plan_in: Plan, text: str, words: str, plan: Plan, cues: list[Cue] | None = None
) -> Doubt | None:
    """The first :class:`Doubt` that applies to reading ``plan`` from ``text`` in reply to
    ``plan_in`` (``words``: ``text`` normalised by the rule parser, ``cues``: their cues, scanned
    here when not given), or ``None`` when sure.

    Text without letters or digits is never doubtful: nothing could be read from it.
    """
    lowered = text.lower()
    if not any(ch.isalnum() for ch in lowered):
        return None
    if words.split(" ", 1)[0] == "right":
        return Doubt.OPENING_RIGHT
    if CORRECTING.intersection(_WORD.findall(lowered)) or _CORRECTING_PHRASES.search(lowered):
        return Doubt.CORRECTION
    if any(_bare_right(cue) for cue in (scan(words) if cues is None else cues)):
        return Doubt.BARE_RIGHT
    if plan == plan_in:
        return Doubt.NO_CHANGE
    return None


def _bare_right(cue: Cue) -> bool:
    """A turn to the right read from "right" alone: no verb, determiner or count before it."""
    return cue.kind is CueKind.TURN and cue.side == "right" and cue.flag == "" and cue.n is None
