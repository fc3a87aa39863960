"""Dialogue (SPEC §4): a parser turns each reply into an updated plan; the manager asks on.

::

    from dialnav.dialogue import DialogueManager, RuleParser
    manager = DialogueManager(RuleParser(), destination="room 210")
    manager.opening()                          # "How do I get to room 210?"
    manager.reply("go straight and it's the second door on your left").plan
"""

from dialnav.dialogue.manager import (
    SILENCE,
    DialogueConfig,
    DialogueManager,
    EndReason,
    Turn,
    describe_plan,
)
from dialnav.dialogue.protocol import MAX_INPUT_TOKENS, Parser, ParseResult, result_for, truncate
from dialnav.dialogue.registry import PARSERS, default_parser, make_parser, register_parser
from dialnav.dialogue.rules import RuleParser, RuleParserConfig

__all__ = [
    "MAX_INPUT_TOKENS",
    "PARSERS",
    "SILENCE",
    "DialogueConfig",
    "DialogueManager",
    "EndReason",
    "ParseResult",
    "Parser",
    "RuleParser",
    "RuleParserConfig",
    "Turn",
    "default_parser",
    "describe_plan",
    "make_parser",
    "register_parser",
    "result_for",
    "truncate",
]
