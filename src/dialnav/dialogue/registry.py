"""The one registry of parsers: ``--parser NAME`` everywhere looks names up here."""

from __future__ import annotations

import importlib.util
from collections.abc import Callable

from dialnav.dialogue.neural import NeuralParser, weights_installed
from dialnav.dialogue.protocol import Parser
from dialnav.dialogue.rules import RuleParser
from dialnav.errors import ConfigError

__all__ = ["PARSERS", "default_parser", "make_parser", "register_parser"]

# name → factory; a factory may raise MissingExtraError / ModelError when its model is absent.
PARSERS: dict[str, Callable[[], Parser]] = {"rule": RuleParser, "neural": NeuralParser.load}


def register_parser(name: str, factory: Callable[[], Parser]) -> None:
    """Add a parser under ``name`` (once)."""
    if name in PARSERS:
        raise ConfigError(f"a parser named {name!r} is already registered")
    PARSERS[name] = factory


def make_parser(name: str) -> Parser:
    """A new parser of kind ``name``; unknown names raise :class:`ConfigError` listing the known."""
    try:
        factory = PARSERS[name]
    except KeyError:
        known = ", ".join(sorted(PARSERS))
        raise ConfigError(f"unknown parser {name!r}; known parsers: {known}") from None
    return factory()


def default_parser() -> str:
    """The parser commands use unless told otherwise: ``neural`` where its weights (shipped, or
    named by ``$DIALNAV_PARSER_MODEL``) and its runtime (``dialnav[infer]``) are installed,
    else ``rule``."""
    runtime = all(importlib.util.find_spec(m) is not None for m in ("onnxruntime", "tokenizers"))
    return "neural" if runtime and weights_installed() else "rule"
