"""``check_parser``: the conformance check every :class:`Parser` implementation must pass."""

from __future__ import annotations

from dialnav.dialogue.protocol import MAX_INPUT_TOKENS, Parser
from dialnav.plan import Plan, category, follow_up

__all__ = ["HOSTILE_INPUTS", "check_parser"]

# Replies a parser must survive with a defined result (they carry no usable directions).
HOSTILE_INPUTS = (
    "",
    "   \t\n ",
    "\x00\x01\x07\x1b[31m\x7f",
    "🙂🚀🤖",
    "Gehen Sie geradeaus und dann links.",
    "直走然后左转",
    "\ud800 lone surrogate",
    "x" * 100_000,
)

_CONTEXTS = (
    Plan.unknown(),
    Plan.parse("[?, end, left, goal-R]"),
    Plan.parse("[forward, end, right, ?]"),
    Plan.parse("[?, change-floor, right, goal-L]"),
    Plan.parse("[forward, goal-L, change-floor, ?]"),
    Plan.parse("[forward, int-L, left, goal-F]"),
)


def check_parser(parser: Parser) -> None:
    """Raise ``AssertionError`` naming the first way ``parser`` breaks the Parser contract."""
    assert isinstance(parser, Parser), f"{parser!r} does not implement the Parser protocol"
    assert isinstance(parser.name, str), "a parser's name must be a string"
    assert parser.name, "a parser needs a non-empty name"
    for plan_in in _CONTEXTS:
        for text in (*HOSTILE_INPUTS, "turn around", "then it's on your left", "go straight"):
            result = parser.parse(plan_in, text)
            assert isinstance(result.plan, Plan), f"{text[:30]!r}: plan is not a Plan"
            assert result.category == category(result.plan), f"{text[:30]!r}: wrong category"
            assert result.question == follow_up(result.plan), f"{text[:30]!r}: wrong question"
            again = parser.parse(plan_in, text)
            assert again == result, f"{text[:30]!r}: parse is not deterministic"
        for text in HOSTILE_INPUTS:
            got = parser.parse(plan_in, text).plan
            assert got == plan_in, f"{text[:30]!r} changed {plan_in} to {got}"
    long_text = "go straight " + "and keep going " * MAX_INPUT_TOKENS + "then it's on your left"
    got = parser.parse(Plan.unknown(), long_text).plan
    assert got.goal is None, f"text past {MAX_INPUT_TOKENS} tokens was read: {got}"
