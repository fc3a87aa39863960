"""``RuleParser``: the deterministic, weight-free baseline parser (SPEC §4, STYLE "baselines").

normalise (:mod:`rules_normalize`) → scan phrases into cues (:mod:`rules_scan`, with the table of
:mod:`rules_lexicon`) → read the cues into the reply's own plan (:mod:`rules_builder`) → fit that
answer into the current plan. The answer fills the plan's first ``?`` (:func:`dialnav.plan.merge`)
after two repairs a person's answer needs — "when you get off the elevator …" after a ride already
in the plan drops the ride it implies, and an answer about the start that restates the whole known
route ("go straight, take the first right and it's on the left" to ``[?, int-R, right, goal-L]``)
keeps those steps once — unless it is a correction ("sorry, turn around first", "at the end it's
a left", "it's on the left, not the right"), which changes the step it names.
"""

from __future__ import annotations

from dataclasses import dataclass

from dialnav.dialogue.protocol import ParseResult, reply_text, result_for, truncate
from dialnav.dialogue.rules_builder import build_plan
from dialnav.dialogue.rules_correct import correct
from dialnav.dialogue.rules_cues import Cue
from dialnav.dialogue.rules_doubt import Doubt, doubt_of
from dialnav.dialogue.rules_normalize import normalize
from dialnav.dialogue.rules_scan import scan
from dialnav.plan import (
    CHANGE_FLOOR,
    UNKNOWN,
    Category,
    Plan,
    category,
    merge,
)

__all__ = ["RuleParser", "RuleParserConfig"]


@dataclass(frozen=True, slots=True)
class RuleParserConfig:
    """Settings of the rule parser."""

    max_tokens: int = 200  # transcript tokens read (SPEC §4); the rest is dropped with a warning
    destination: str = "the destination"  # named in the follow-up question


class RuleParser:
    """Keyword-and-pattern grammar for route directions; homophone-tolerant, no weights.

    ``RuleParser().parse(Plan.unknown(), "go straight and turn left at the end")`` →
    ``[forward, end, left, ?]``, category need-last, "What do I do after turning left at the end
    of the hallway?". About a millisecond per turn (``python -m benchmarks parser``).
    """

    name = "rule"

    def __init__(self, config: RuleParserConfig | None = None) -> None:
        self.config = config or RuleParserConfig()

    def read(self, text: str) -> Plan:
        """The plan ``text`` describes on its own (as a first turn, from ``[?]``)."""
        return build_plan(scan(normalize(truncate(text, self.config.max_tokens))))

    def parse(self, plan_in: Plan, text: str) -> ParseResult:
        """The plan after ``text`` is said in reply to ``plan_in``'s follow-up question."""
        return self.judge(plan_in, text)[0]

    def judge(self, plan_in: Plan, text: str) -> tuple[ParseResult, Doubt | None]:
        """:meth:`parse`'s result and why that reading is doubtful (``None``: it is sure; see
        :mod:`rules_doubt`)."""
        text = reply_text(text, self.config.max_tokens)
        words = normalize(text)
        cues = scan(words)
        plan = fit(plan_in, build_plan(cues), words, cues)
        return result_for(plan, self.config.destination), doubt_of(plan_in, text, words, plan, cues)


def fit(current: Plan, answer: Plan, words: str = "", cues: list[Cue] | None = None) -> Plan:
    """``answer`` (a reply's own plan, from normalised ``words`` and their ``cues``) fitted into
    ``current``.

    A correction ("sorry, at the end go left, not right") changes the step it names
    (:func:`rules_correct.correct`); any other answer fills the first ``?``.
    """
    corrected = correct(current, words, scan(words) if cues is None else cues)
    if corrected is not None:
        return corrected
    if current.tokens == (UNKNOWN,) or answer.tokens == (UNKNOWN,):
        return merge(current, answer)
    if current.is_complete:
        return current
    answer = _after_ride(current, answer)
    if category(current) is Category.NEED_FIRST:
        answer = _without_restated_steps(current, answer)
    return merge(current, answer)


def _after_ride(current: Plan, answer: Plan) -> Plan:
    """Drop an answer's leading ``[?, change-floor]`` when the hole is already past a ride."""
    hole = current.first_unknown()
    tokens = answer.tokens
    rode = hole is not None and hole > 0 and current.tokens[hole - 1] == CHANGE_FLOOR
    if rode and tokens[:2] == (UNKNOWN, CHANGE_FLOOR):
        return Plan(tokens[2:])
    return answer


def _without_restated_steps(current: Plan, answer: Plan) -> Plan:
    """For an unknown start: an answer that restates the whole known route keeps only its start.

    ``[?, int-R, right, goal-L]`` + "go straight, take the first right and it's on the left"
    (``[forward, int-R, right, goal-L]``) → ``[forward, ?]``, so merging does not list
    ``int-R, right`` twice. An answer that only *begins* like the known steps ("head right and take
    the next left") may add a step, so it is merged as it is (:func:`dialnav.plan.merge`).
    """
    first = current.segments[0]
    if first.is_unknown or len(answer.segments) > 1 or len(current.segments) > 1:
        return answer
    rest = current.tokens[1:]  # the known steps and the goal
    if len(answer.tokens) > len(rest) and answer.tokens[-len(rest) :] == rest:
        head = answer.tokens[: -len(rest)]
        return Plan((*head, UNKNOWN)) if head != (UNKNOWN,) else Plan.unknown()
    return answer
