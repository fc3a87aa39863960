"""The ``Parser`` contract (SPEC §4): (current plan, transcript) → updated plan and follow-up.

Every parser (the rule baseline, the learned one) sits behind this protocol, so the dialogue
manager, the CLI and the evaluations drive them all the same way.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from dialnav.plan import Category, Plan, category, follow_up

__all__ = ["MAX_INPUT_TOKENS", "ParseResult", "Parser", "reply_text", "result_for", "truncate"]

log = logging.getLogger("dialnav.dialogue")

# Longest transcript a parser reads (whitespace-separated tokens), as in paper §IV-C.
MAX_INPUT_TOKENS = 200

_TOKEN = re.compile(r"\S+")


@dataclass(frozen=True, slots=True)
class ParseResult:
    """What a parser makes of one turn: the updated plan, its category and the follow-up question.

    ``question`` is ``follow_up(plan)`` ("Got it. Thanks!" when the plan is complete), so it is
    relevant to the plan by construction.
    """

    plan: Plan
    category: Category
    question: str


def result_for(plan: Plan, destination: str = "the destination") -> ParseResult:
    """The :class:`ParseResult` of an updated ``plan``: its category and Table IV question."""
    return ParseResult(plan, category(plan), follow_up(plan, destination))


@runtime_checkable
class Parser(Protocol):
    """Turns one reply of a person into an updated plan (SPEC §4, paper §IV).

    ``parse(plan_in, text)`` reads ``text`` (a transcript of what the person said, possibly noisy
    speech-recogniser output) in the context of ``plan_in``, the plan so far (``[?]`` on the first
    turn), and returns the updated plan with its category and follow-up question. A reply to a
    follow-up fills the current plan's first ``?`` (:func:`dialnav.plan.merge`).

    Contract, checked for every implementation by ``tests/dialogue/test_protocol.py``:

    - ``parse`` never raises on any ``str``: text with nothing usable (empty, off-topic, another
      language, emoji, control characters) leaves ``plan_in`` unchanged (``[?]`` on a first turn);
    - only the first :data:`MAX_INPUT_TOKENS` tokens are read; longer text is truncated with a
      logged warning (:func:`truncate`);
    - the result's ``category`` and ``question`` are those of its ``plan``;
    - ``parse`` is deterministic and keeps no state between calls (the plan is the state).
    """

    name: str

    def parse(self, plan_in: Plan, text: str) -> ParseResult:
        """The updated plan, category and follow-up question after ``text``."""
        ...


def truncate(text: str, max_tokens: int = MAX_INPUT_TOKENS) -> str:
    """``text`` cut after its first ``max_tokens`` whitespace-separated tokens (warns if cut)."""
    for count, match in enumerate(_TOKEN.finditer(text), 1):
        if count > max_tokens:
            log.warning(
                "transcript is longer than %d tokens; only the first %d are read",
                max_tokens,
                max_tokens,
            )
            return text[: match.start()]
    return text


# Terminal escape sequences ("\x1b[2J" clears the screen, "\x1b[31m" turns text red) are
# commands to a terminal, not words: their letters and digits must not reach a parser.
_ESCAPES = re.compile(r"\x1b(?:\[[0-?]*[ -/]*[@-~]|[@-Z\\-_])")


def reply_text(text: object, max_tokens: int = MAX_INPUT_TOKENS) -> str:
    """What a parser reads of a reply: ``""`` for a non-string, terminal escape sequences taken
    out, cut after ``max_tokens`` tokens (:func:`truncate`)."""
    if not isinstance(text, str):
        return ""
    return truncate(_ESCAPES.sub(" ", text), max_tokens)
