"""Microphone and speaker: a fake PortAudio for the logic, the real one for the missing device."""

from __future__ import annotations

import sys
import types
from typing import Any

import numpy as np
import pytest

from dialnav.errors import MissingExtraError, SpeechError
from dialnav.speech import Audio, Microphone, Speaker, VadConfig, audio_device

RATE = 16_000


class FakeSoundDevice(types.ModuleType):
    """Enough of ``sounddevice`` for Microphone/Speaker: a stream fed from an array."""

    class PortAudioError(Exception):
        pass

    def __init__(self, recording: np.ndarray | None = None, *, has_devices: bool = True) -> None:
        super().__init__("sounddevice")
        self.recording = np.zeros(0, np.float32) if recording is None else recording
        self.has_devices = has_devices
        self.frames_read = 0
        self.played: list[tuple[np.ndarray, int]] = []

    def query_devices(self, _device: Any = None, kind: str | None = None) -> dict[str, Any]:
        if not self.has_devices:
            raise self.PortAudioError("Error querying device -1")
        return {"name": f"fake {kind}", "max_input_channels": 1}

    def play(self, samples: np.ndarray, rate: int, **_: Any) -> None:
        self.played.append((samples, rate))

    def InputStream(self, **kwargs: Any) -> Any:  # noqa: N802 (the real API's name)
        fake = self
        assert kwargs["samplerate"] == RATE
        assert kwargs["channels"] == 1

        class Stream:
            def __enter__(self) -> Stream:
                return self

            def __exit__(self, *exc: object) -> None:
                return None

            def read(self, n: int) -> tuple[np.ndarray, bool]:
                start = fake.frames_read
                fake.frames_read += n
                block = fake.recording[start : start + n]
                block = np.pad(block, (0, n - len(block)))  # the room goes quiet afterwards
                return block.reshape(-1, 1).astype(np.float32), False

        return Stream()


def _install(monkeypatch: pytest.MonkeyPatch, fake: FakeSoundDevice) -> FakeSoundDevice:
    monkeypatch.setitem(sys.modules, "sounddevice", fake)
    return fake


def _speech(seconds: float) -> np.ndarray:
    t = np.arange(round(seconds * RATE)) / RATE
    return (0.3 * np.sin(2 * np.pi * 200 * t) * ((t % 0.25) < 0.2)).astype(np.float32)


def test_microphone_records_one_utterance(monkeypatch: pytest.MonkeyPatch) -> None:
    room = np.random.default_rng(0).normal(0, 0.003, 10 * RATE).astype(np.float32)
    room[RATE : 3 * RATE] += _speech(2.0)  # speech from 1 s to 3 s, then the room
    fake = _install(monkeypatch, FakeSoundDevice(room))
    audio = Microphone().listen()
    assert audio is not None
    assert audio.sample_rate == RATE
    assert audio.duration == pytest.approx(2.0 + 0.3, abs=0.3)  # plus pre-roll and tail
    assert fake.frames_read / RATE < 3.0 + 0.8 + 0.2  # stopped after the hangover


def test_microphone_silence_times_out(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = _install(monkeypatch, FakeSoundDevice(np.zeros(0, np.float32)))
    assert Microphone(config=VadConfig(silence_timeout_s=2.0)).listen() is None
    assert fake.frames_read / RATE == pytest.approx(2.0, abs=0.05)


def test_speaker_plays(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = _install(monkeypatch, FakeSoundDevice())
    Speaker().play(Audio.silence(0.5, 22_050))
    assert [(len(s), r) for s, r in fake.played] == [(11_025, 22_050)]


@pytest.mark.parametrize(
    "use", [lambda: Microphone().listen(), lambda: Speaker().play(Audio.silence(0.1))]
)
def test_no_device_is_a_clear_error(monkeypatch: pytest.MonkeyPatch, use: Any) -> None:
    _install(monkeypatch, FakeSoundDevice(has_devices=False))
    with pytest.raises(
        SpeechError,
        match=r"no audio (input|output) device.*WAV files instead \(--audio-(in|out) DIR",
    ):
        use()


def test_missing_portaudio_library_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(*_: object) -> None:
        raise OSError("PortAudio library not found")

    monkeypatch.setattr("dialnav.speech.devices.require", broken)
    with pytest.raises(SpeechError, match="apt-get install libportaudio2"):
        audio_device("input")


def test_missing_sounddevice_package(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "sounddevice", None)
    with pytest.raises(MissingExtraError, match="speech"):
        Microphone().listen()


def test_this_machine_without_a_microphone_says_so() -> None:
    try:
        audio_device("input")
    except SpeechError as err:
        assert "--audio-in DIR" in str(err) or "libportaudio2" in str(err)
    except MissingExtraError:
        pytest.skip("sounddevice not installed")
    else:
        pytest.skip("this machine has a microphone")
