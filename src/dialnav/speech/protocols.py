"""The contracts every speech engine meets: ``TTS`` (text → audio) and ``ASR`` (audio → text).

The dialogue depends on these protocols only, so an engine can be swapped (or faked in tests)
without touching anything above it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from dialnav.errors import SpeechError
from dialnav.speech.audio import Audio

__all__ = ["ASR", "TTS", "Transcript"]


@dataclass(frozen=True, slots=True)
class Transcript:
    """What a recogniser heard.

    ``text`` is in spoken form (lowercase words, no punctuation, numbers as words, see
    :func:`dialnav.speech.text.spoken_form`) so every engine's output looks alike to the parser;
    ``raw`` is the engine's own text. ``confidence`` in [0, 1] is the engine's belief that the
    words are right (engines differ in calibration: compare it within one engine only).
    """

    text: str
    confidence: float
    raw: str = ""

    def __post_init__(self) -> None:
        if not 0.0 <= self.confidence <= 1.0:
            raise SpeechError(f"transcript confidence {self.confidence} is outside [0, 1]")

    @property
    def is_empty(self) -> bool:
        """Whether nothing was recognised."""
        return not self.text.strip()


@runtime_checkable
class TTS(Protocol):
    """Text-to-speech: turns one utterance of text into audio.

    Implementations load their voice lazily on the first call (constructors never touch the
    disk), reuse it afterwards, and raise :class:`SpeechError` for text they cannot speak (e.g.
    empty) or an engine that fails; a missing package raises
    :class:`~dialnav.errors.MissingExtraError` with the install hint.
    """

    name: str

    def synthesize(self, text: str) -> Audio:
        """``text`` spoken, as mono audio at the voice's own sample rate."""
        ...


@runtime_checkable
class ASR(Protocol):
    """Speech recognition of one utterance (already cut out by voice-activity detection).

    Accepts audio at any sample rate (resampled to 16 kHz internally). The model is loaded once,
    on the first call, and reused for every later one. Silence or noise gives an empty
    :class:`Transcript`, never an exception.
    """

    name: str

    def transcribe(self, audio: Audio) -> Transcript:
        """What was said in ``audio``."""
        ...
