"""Text through a real voice and a real recogniser: what a simulated person's reply sounds like.

``SpeechChannel(tts, asr)("turn left at the end")`` speaks the text, optionally adds white noise,
recognises it and returns the transcript, so simulated dialogues (``dialnav trial --voice-sim``)
carry real recognition errors rather than modelled ones.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dialnav.speech.audio import add_white_noise
from dialnav.speech.protocols import ASR, TTS

__all__ = ["SpeechChannel"]


@dataclass
class SpeechChannel:
    """``text → TTS → (+ noise at snr_db) → ASR → transcript``; None passes through (silence)."""

    tts: TTS
    asr: ASR
    snr_db: float | None = None  # None: clean audio
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))

    def __call__(self, text: str | None) -> str | None:
        """What the recogniser makes of ``text`` spoken; blank text is silence (None)."""
        if text is None or not text.strip():
            return None
        audio = self.tts.synthesize(text)
        if self.snr_db is not None:
            audio = add_white_noise(audio, self.snr_db, self.rng)
        return self.asr.transcribe(audio).text
