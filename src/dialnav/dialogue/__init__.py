"""Dialogue (SPEC §4): a parser turns each reply into an updated plan; the manager asks on."""

from dialnav.dialogue.protocol import MAX_INPUT_TOKENS, Parser, ParseResult, result_for, truncate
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
