"""Dialogue (SPEC §4): parsers turn a reply into an updated plan; the manager asks until it knows."""

from dialnav.dialogue.protocol import MAX_INPUT_TOKENS, ParseResult, Parser, result_for, truncate
from dialnav.dialogue.rules import RuleParser, RuleParserConfig

__all__ = [
    "MAX_INPUT_TOKENS",
    "ParseResult",
    "Parser",
    "RuleParser",
    "RuleParserConfig",
    "result_for",
    "truncate",
]
