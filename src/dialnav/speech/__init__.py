"""Offline speech: text-to-speech, recognition, voice activity and audio devices (SPEC §4).

Everything heavy (piper, faster-whisper, pocketsphinx, sounddevice) comes with the ``[speech]``
extra and is imported only when an engine is first used::

    from dialnav.speech import make_asr, make_tts
    audio = make_tts("piper").synthesize("turn left at the end of the hall")
    print(make_asr("whisper").transcribe(audio).text)
"""

from dialnav.speech.audio import (
    ASR_SAMPLE_RATE,
    Audio,
    add_white_noise,
    read_wav,
    resample,
    write_wav,
)
from dialnav.speech.channel import SpeechChannel
from dialnav.speech.devices import Microphone, Speaker, audio_device
from dialnav.speech.espeak_tts import EspeakConfig, EspeakTTS
from dialnav.speech.piper_tts import PiperConfig, PiperTTS
from dialnav.speech.protocols import ASR, TTS, Transcript
from dialnav.speech.registry import (
    ASR_ENGINES,
    DEFAULT_ASR,
    DEFAULT_TTS,
    TTS_ENGINES,
    make_asr,
    make_tts,
)
from dialnav.speech.session import SpokenDialogue, StepDialogue
from dialnav.speech.sphinx_asr import PocketsphinxASR, SphinxConfig, build_language_model
from dialnav.speech.text import spoken_form, words
from dialnav.speech.turns import (
    TurnSink,
    TurnSource,
    WavDirSink,
    WavDirSource,
    hear,
    say,
    turn_files,
)
from dialnav.speech.vad import Endpointer, Utterance, VadConfig, cut_utterance, find_utterance
from dialnav.speech.whisper_asr import DIRECTIONS_PROMPT, WhisperASR, WhisperConfig
from dialnav.speech.whisper_model import default_cache_dir, whisper_base_dir

__all__ = [
    "ASR",
    "ASR_ENGINES",
    "ASR_SAMPLE_RATE",
    "DEFAULT_ASR",
    "DEFAULT_TTS",
    "DIRECTIONS_PROMPT",
    "TTS",
    "TTS_ENGINES",
    "Audio",
    "Endpointer",
    "EspeakConfig",
    "EspeakTTS",
    "Microphone",
    "PiperConfig",
    "PiperTTS",
    "PocketsphinxASR",
    "Speaker",
    "SpeechChannel",
    "SphinxConfig",
    "SpokenDialogue",
    "StepDialogue",
    "Transcript",
    "TurnSink",
    "TurnSource",
    "Utterance",
    "VadConfig",
    "WavDirSink",
    "WavDirSource",
    "WhisperASR",
    "WhisperConfig",
    "add_white_noise",
    "audio_device",
    "build_language_model",
    "cut_utterance",
    "default_cache_dir",
    "find_utterance",
    "hear",
    "make_asr",
    "make_tts",
    "read_wav",
    "resample",
    "say",
    "spoken_form",
    "turn_files",
    "whisper_base_dir",
    "words",
    "write_wav",
]
