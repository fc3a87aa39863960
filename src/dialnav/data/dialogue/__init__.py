"""Dialogue corpus: seeded generation of (plan, transcript) → (plan, question) samples (issue 3)."""

from dialnav.data.dialogue.corpus import build_corpus, tts_asr_samples
from dialnav.data.dialogue.generate import (
    DEFAULT_MIX,
    GENERATOR_VERSION,
    CorpusConfig,
    GenerationLog,
    generate,
)
from dialnav.data.dialogue.noise import AsrChannel, normalize
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import iter_corpus, load_corpus, read_manifest, write_corpus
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
    "build_corpus",
    "generate",
    "iter_corpus",
    "load_corpus",
    "make_speakers",
    "normalize",
    "read_manifest",
    "tts_asr_samples",
    "write_corpus",
]
