"""A spoken dialogue: the robot's lines through a voice, the person's turns through a recogniser.

It drives any step-API dialogue (``opening()``, ``reply(text | None)``, ``done``; the
``dialnav.dialogue.DialogueManager``) exactly as text mode does: a silent turn is
``reply(None)``, so the 5 s silence rule and "two turns without change" hold unchanged.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from dialnav.speech.protocols import ASR, TTS
from dialnav.speech.turns import TurnSink, TurnSource, hear, say

__all__ = ["SpokenDialogue", "StepDialogue"]


class _Line(Protocol):
    @property
    def say(self) -> str:
        """What the robot says after this turn."""
        ...


class StepDialogue(Protocol):
    """The step API of a dialogue manager, as far as speech needs it."""

    @property
    def done(self) -> bool:
        """Whether the dialogue has ended."""
        ...

    def opening(self) -> str:
        """The first question."""
        ...

    def reply(self, text: str | None) -> _Line:
        """Feed one reply (None = silence); returns the turn with the robot's next line."""
        ...


@dataclass
class SpokenDialogue:
    """Runs a :class:`StepDialogue` over audio turns.

    ``sink``/``tts`` None means the robot's lines are not voiced (only reported to ``on_line``).
    ``on_line(who, text)`` sees every line: ``("robot", question)``, ``("person", heard)`` with
    ``heard`` None for silence, for a terminal transcript.
    """

    source: TurnSource
    asr: ASR
    tts: TTS | None = None
    sink: TurnSink | None = None
    on_line: Callable[[str, str | None], None] | None = None

    def _robot(self, text: str) -> None:
        if self.on_line is not None:
            self.on_line("robot", text)
        if self.sink is not None and self.tts is not None:
            say(self.sink, self.tts, text)

    def run(self, dialogue: StepDialogue) -> None:
        """Ask, listen, reply until ``dialogue.done``."""
        self._robot(dialogue.opening())
        while not dialogue.done:
            heard = hear(self.source, self.asr)
            if self.on_line is not None:
                self.on_line("person", heard)
            self._robot(dialogue.reply(heard).say)
