"""Dialogue corpus: seeded generation of (plan, transcript) → (plan, question) samples (issue 3)."""

from dialnav.data.dialogue.generate import (
    DEFAULT_MIX,
    GENERATOR_VERSION,
    CorpusConfig,
    GenerationLog,
    generate,
)
from dialnav.data.dialogue.noise import AsrChannel, normalize
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.speakers import SPEAKER_NAMES, Speaker, make_speakers

__all__ = [
    "DEFAULT_MIX",
    "GENERATOR_VERSION",
    "SPEAKER_NAMES",
    "AsrChannel",
    "CorpusConfig",
    "GenerationLog",
    "Sample",
    "Speaker",
    "generate",
    "make_speakers",
    "normalize",
]
