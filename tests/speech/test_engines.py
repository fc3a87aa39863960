"""Registries and the real engines: TTS → ASR round trips of one short sentence each."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from dialnav.errors import ConfigError, MissingExtraError, SpeechError
from dialnav.eval.speech import word_errors
from dialnav.speech import (
    ASR,
    ASR_ENGINES,
    TTS,
    TTS_ENGINES,
    Audio,
    EspeakConfig,
    PiperConfig,
    SphinxConfig,
    WhisperASR,
    WhisperConfig,
    add_white_noise,
    build_language_model,
    make_asr,
    make_tts,
    read_wav,
    whisper_base_dir,
    write_wav,
)

from .conftest import needs_espeak, needs_sphinx, needs_whisper

SENTENCE = "turn left at the end of the hallway"


def test_registries_build_every_engine_without_loading_anything() -> None:
    for name in TTS_ENGINES:
        assert isinstance(make_tts(name), TTS)
    for name in ASR_ENGINES:
        assert isinstance(make_asr(name), ASR)
    assert make_tts("espeak", EspeakConfig(words_per_minute=120)).name == "espeak"


def test_unknown_engine_and_wrong_config_are_config_errors() -> None:
    with pytest.raises(ConfigError, match=r"unknown TTS engine 'festival'.*piper, espeak"):
        make_tts("festival")
    with pytest.raises(ConfigError, match="unknown ASR engine 'google'"):
        make_asr("google")
    with pytest.raises(ConfigError, match="takes a WhisperConfig, got PiperConfig"):
        make_asr("whisper", PiperConfig())
    with pytest.raises(ConfigError, match="beam_size"):
        WhisperConfig(beam_size=0)


@pytest.mark.parametrize(
    ("module", "engine"),
    [
        ("piper", lambda: make_tts("piper").synthesize("hello")),
        (
            "faster_whisper",
            lambda: make_asr("whisper", WhisperConfig(model_dir=Path("/nonexistent"))).transcribe(
                Audio.silence(0.5)
            ),
        ),
        ("pocketsphinx", lambda: make_asr("pocketsphinx").transcribe(Audio.silence(0.5))),
    ],
)
def test_missing_package_gives_the_install_hint(
    monkeypatch: pytest.MonkeyPatch, module: str, engine: object
) -> None:
    monkeypatch.setitem(sys.modules, module, None)  # makes `import module` fail
    with pytest.raises(MissingExtraError, match=r"pip install 'dialnav\[speech\]'"):
        engine()  # type: ignore[operator]


def test_missing_espeak_program_is_a_clear_error() -> None:
    tts = make_tts("espeak", EspeakConfig(executable="no-such-espeak"))
    with pytest.raises(SpeechError, match="apt-get install espeak-ng"):
        tts.synthesize("hello")


@pytest.mark.parametrize("name", list(TTS_ENGINES))
def test_empty_text_is_refused(name: str) -> None:
    with pytest.raises(SpeechError, match="empty"):
        make_tts(name).synthesize("  ")


@needs_espeak
def test_espeak_speaks(tmp_path: Path) -> None:
    audio = make_tts("espeak").synthesize("--help me")  # text is never read as an option
    assert audio.sample_rate == 22_050
    assert 0.3 < audio.duration < 3.0
    assert float(np.sqrt(np.mean(audio.samples**2))) > 0.01
    assert read_wav(write_wav(tmp_path / "e.wav", audio)).duration == pytest.approx(audio.duration)


def test_piper_speaks_and_whisper_hears_it(piper: TTS, whisper: ASR, tmp_path: Path) -> None:
    audio = piper.synthesize(SENTENCE)
    assert audio.sample_rate == 22_050
    assert 1.0 < audio.duration < 5.0
    heard = whisper.transcribe(read_wav(write_wav(tmp_path / "s.wav", audio)))  # via 16-bit WAV
    assert heard.text == SENTENCE
    assert heard.confidence > 0.5
    noisy = whisper.transcribe(add_white_noise(audio, 20.0, np.random.default_rng(1)))
    assert word_errors(SENTENCE, noisy.text)[0] <= 1, noisy.text


def test_whisper_on_silence_is_empty_not_an_error(whisper: ASR) -> None:
    assert whisper.transcribe(Audio.silence(0.0)).text == ""


@needs_sphinx
def test_pocketsphinx_hears_piper(piper: TTS) -> None:
    audio = piper.synthesize(SENTENCE)
    heard = make_asr("pocketsphinx").transcribe(audio)
    # piper samples its prosody, so each run's audio differs; pocketsphinx is the weak engine.
    edits, n_words = word_errors(SENTENCE, heard.text)
    assert edits <= 2, heard.text
    assert n_words == 8
    assert 0.0 < heard.confidence <= 1.0


@needs_whisper
def test_whisper_model_is_assembled_once_and_repaired(model_cache: Path) -> None:
    folder = whisper_base_dir(model_cache)
    model = folder / "model.bin"
    size = model.stat().st_size
    assert size > 100_000_000
    assert whisper_base_dir(model_cache) == folder  # already complete: reused
    with open(model, "r+b") as fh:  # an interrupted copy by hand
        fh.truncate(1000)
    assert whisper_base_dir(model_cache).joinpath("model.bin").stat().st_size == size
    assert [p.name for p in model_cache.iterdir()] == [folder.name]  # no temp folders left


def test_piper_is_deterministic_without_noise(piper: TTS) -> None:
    first, second = piper.synthesize("go left"), piper.synthesize("go left")
    assert np.array_equal(first.samples, second.samples)


@needs_sphinx
def test_directions_language_model_helps_pocketsphinx(piper: TTS, tmp_path: Path) -> None:
    lm = tmp_path / "nav.arpa"
    lm.write_text(
        build_language_model(
            [
                "go straight and take the second left",
                "turn right at the end of the hallway",
                "it's on your left",
                "follow the hall around the corner",
                "Take the 3rd right.",
            ]
        )
    )
    assert "\\data\\" in lm.read_text()
    asr = make_asr("pocketsphinx", SphinxConfig(language_model=lm))
    assert asr.name == "pocketsphinx+lm"
    heard = asr.transcribe(piper.synthesize("turn right at the end of the hallway"))
    assert heard.text == "turn right at the end of the hallway"


@needs_sphinx
def test_language_model_errors(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="no sentences"):
        build_language_model(["", "!!"])
    missing = make_asr("pocketsphinx", SphinxConfig(language_model=tmp_path / "none.arpa"))
    with pytest.raises(SpeechError, match=r"none\.arpa does not exist"):
        missing.transcribe(Audio.silence(0.2))


def test_whisper_model_is_loaded_once_per_process(whisper: ASR, model_cache: Path) -> None:
    assert isinstance(whisper, WhisperASR)
    other = WhisperASR(WhisperConfig(cache_dir=model_cache, cpu_threads=2, beam_size=5))
    assert other.load() is whisper.load()  # beam width is a decoding option, not a new model


def test_whisper_hears_nothing_in_noise_despite_its_prompt(whisper: ASR) -> None:
    hiss = Audio(np.random.default_rng(0).normal(0, 0.05, 32_000).astype(np.float32), 16_000)
    assert whisper.transcribe(hiss).text == ""
