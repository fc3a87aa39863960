"""Turns from a folder of WAV files and to one; silence never reaches the recogniser."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dialnav.errors import SpeechError
from dialnav.speech import (
    Audio,
    Transcript,
    WavDirSink,
    WavDirSource,
    hear,
    read_wav,
    say,
    turn_files,
    write_wav,
)

RATE = 16_000


class CountingASR:
    """A recogniser that reports the length of what it was given, and counts calls."""

    name = "counting"

    def __init__(self) -> None:
        self.calls = 0

    def transcribe(self, audio: Audio) -> Transcript:
        self.calls += 1
        return Transcript(f"heard {audio.duration:.1f} seconds", 1.0)


class ToneTTS:
    name = "tone"

    def synthesize(self, text: str) -> Audio:
        return Audio(np.full(len(text) * 100, 0.1, np.float32), RATE)


def _speech_wav(path: Path, seconds: float, lead: float = 0.5) -> None:
    t = np.arange(round(seconds * RATE)) / RATE
    speech = 0.3 * np.sin(2 * np.pi * 200 * t) * ((t % 0.25) < 0.2)
    samples = np.concatenate([np.zeros(round(lead * RATE)), speech, np.zeros(RATE)])
    write_wav(path, Audio(samples.astype(np.float32), RATE))


def test_turns_silence_and_exhaustion(tmp_path: Path) -> None:
    _speech_wav(tmp_path / "turn_01.wav", 2.0)
    write_wav(tmp_path / "turn_02.wav", Audio.silence(0.0))  # empty file: silence
    # turn 3 missing: silence
    write_wav(tmp_path / "turn_04.wav", Audio.silence(600.0))  # ten silent minutes
    _speech_wav(tmp_path / "turn_05.wav", 1.0, lead=6.0)  # spoke only after the 5 s timeout
    _speech_wav(tmp_path / "turn_06.wav", 1.0)
    (tmp_path / "notes.txt").write_text("ignored")
    source, asr = WavDirSource(tmp_path), CountingASR()
    heard = [hear(source, asr) for _ in range(7)]
    assert heard == [
        "heard 2.3 seconds",
        None,
        None,
        None,
        None,
        "heard 1.3 seconds",
        None,
    ]
    assert asr.calls == 2  # pure silence never reaches the recogniser
    assert source.exhausted


def test_corrupt_turn_names_the_file(tmp_path: Path) -> None:
    (tmp_path / "1.wav").write_bytes(b"RIFF....garbage")
    source = WavDirSource(tmp_path)
    with pytest.raises(SpeechError, match=r"1\.wav"):
        source.listen()


def test_turn_files_errors(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="no such folder"):
        turn_files(tmp_path / "nope")
    with pytest.raises(SpeechError, match="no turn WAV files"):
        turn_files(tmp_path)
    write_wav(tmp_path / "a1.wav", Audio.silence(0.1))
    write_wav(tmp_path / "b01.wav", Audio.silence(0.1))
    with pytest.raises(SpeechError, match="both turn 1"):
        turn_files(tmp_path)


def test_sink_writes_numbered_robot_turns(tmp_path: Path) -> None:
    sink = WavDirSink(tmp_path / "out")
    say(sink, ToneTTS(), "Which way do I go first?")
    say(sink, ToneTTS(), "Got it. Thanks!")
    assert [p.name for p in sink.written] == ["robot_01.wav", "robot_02.wav"]
    assert read_wav(sink.written[1]).duration == pytest.approx(len("Got it. Thanks!") * 100 / RATE)
