"""One registry per extension point: voices (``TTS_ENGINES``) and recognisers (``ASR_ENGINES``).

Adding an engine is one entry here: its config type and a factory taking that config (or None
for the defaults). Nothing heavy is imported until an engine is first used.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from dialnav.errors import ConfigError
from dialnav.speech.espeak_tts import EspeakConfig, EspeakTTS
from dialnav.speech.piper_tts import PiperConfig, PiperTTS
from dialnav.speech.protocols import ASR, TTS
from dialnav.speech.sphinx_asr import PocketsphinxASR, SphinxConfig
from dialnav.speech.whisper_asr import WhisperASR, WhisperConfig

__all__ = [
    "ASR_ENGINES",
    "DEFAULT_ASR",
    "DEFAULT_TTS",
    "TTS_ENGINES",
    "EngineSpec",
    "make_asr",
    "make_tts",
]

T = TypeVar("T")


@dataclass(frozen=True, slots=True)
class EngineSpec(Generic[T]):
    """How to build one engine: ``factory(config or None)``; ``config_type`` checks the config."""

    factory: Callable[[Any], T]
    config_type: type
    summary: str


TTS_ENGINES: Mapping[str, EngineSpec[TTS]] = {
    "piper": EngineSpec(PiperTTS, PiperConfig, "neural voice en_US joe (piper, 22 kHz)"),
    "espeak": EngineSpec(EspeakTTS, EspeakConfig, "formant voice en-us (espeak-ng, 22 kHz)"),
}
ASR_ENGINES: Mapping[str, EngineSpec[ASR]] = {
    "whisper": EngineSpec(WhisperASR, WhisperConfig, "Whisper base, faster-whisper CPU int8"),
    "pocketsphinx": EngineSpec(PocketsphinxASR, SphinxConfig, "CMU Sphinx en-us, light"),
}
DEFAULT_TTS = "piper"
DEFAULT_ASR = "whisper"


def _make(kind: str, engines: Mapping[str, EngineSpec[T]], name: str, config: object | None) -> T:
    spec = engines.get(name)
    if spec is None:
        raise ConfigError(f"unknown {kind} engine {name!r}; choose one of: {', '.join(engines)}")
    if config is not None and not isinstance(config, spec.config_type):
        raise ConfigError(
            f"{kind} engine {name!r} takes a {spec.config_type.__name__}, "
            f"got {type(config).__name__}"
        )
    return spec.factory(config)


def make_tts(name: str = DEFAULT_TTS, config: object | None = None) -> TTS:
    """The voice registered as ``name`` (``piper`` or ``espeak``), with ``config`` or defaults."""
    return _make("TTS", TTS_ENGINES, name, config)


def make_asr(name: str = DEFAULT_ASR, config: object | None = None) -> ASR:
    """The recogniser registered as ``name`` (``whisper``, ``pocketsphinx``)."""
    return _make("ASR", ASR_ENGINES, name, config)
