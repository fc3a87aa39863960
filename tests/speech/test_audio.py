"""Audio value type, WAV reading/writing, resampling and noise."""

from __future__ import annotations

import struct
import wave
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.errors import SpeechError
from dialnav.speech.audio import Audio, add_white_noise, read_wav, resample, write_wav


def tone(seconds: float = 0.5, rate: int = 16_000, hz: float = 440.0, amp: float = 0.5) -> Audio:
    t = np.arange(round(seconds * rate)) / rate
    return Audio((amp * np.sin(2 * np.pi * hz * t)).astype(np.float32), rate)


@pytest.mark.parametrize("rate", [8_000, 16_000, 22_050, 44_100, 48_000])
def test_wav_round_trip_keeps_samples_and_rate(tmp_path: Path, rate: int) -> None:
    audio = tone(rate=rate)
    back = read_wav(write_wav(tmp_path / "sub" / "x.wav", audio))
    assert back.sample_rate == rate
    assert len(back) == len(audio)
    assert np.max(np.abs(back.samples - audio.samples)) <= 0.5 / 32768 + 1e-6
    assert list(tmp_path.joinpath("sub").iterdir()) == [tmp_path / "sub" / "x.wav"]  # no temp left


@given(st.lists(st.floats(-1.0, 1.0, width=32), max_size=200))
@settings(max_examples=50, deadline=None)
def test_pcm16_round_trip_error_below_one_step(
    tmp_path_factory: pytest.TempPathFactory, xs: list[float]
) -> None:
    path = tmp_path_factory.mktemp("w") / "x.wav"
    audio = Audio(np.array(xs, np.float32), 16_000)
    back = read_wav(write_wav(path, audio))
    assert len(back) == len(xs)
    if xs:
        assert (
            np.max(np.abs(back.samples - audio.samples)) <= 1.0 / 32768 + 1e-6
        )  # at most 1.0 → 32767


def _write_raw(path: Path, *, channels: int, width: int, rate: int, frames: bytes) -> Path:
    with wave.open(str(path), "wb") as wav:
        wav.setnchannels(channels)
        wav.setsampwidth(width)
        wav.setframerate(rate)
        wav.writeframes(frames)
    return path


def test_stereo_is_mixed_to_mono(tmp_path: Path) -> None:
    left, right = 16384, -8192  # one frame: +0.5 and -0.25
    path = _write_raw(
        tmp_path / "s.wav",
        channels=2,
        width=2,
        rate=16_000,
        frames=struct.pack("<hh", left, right) * 10,
    )
    audio = read_wav(path)
    assert len(audio) == 10
    assert audio.samples[0] == pytest.approx(0.125, abs=1e-4)


@pytest.mark.parametrize(
    ("width", "frame", "expected"),
    [
        (1, bytes([192]), 0.5),  # 8-bit is unsigned, 128 = 0
        (3, (-(1 << 22)).to_bytes(3, "little", signed=True), -0.5),
        (4, (1 << 30).to_bytes(4, "little", signed=True), 0.5),
    ],
)
def test_other_pcm_widths(tmp_path: Path, width: int, frame: bytes, expected: float) -> None:
    path = _write_raw(tmp_path / "w.wav", channels=1, width=width, rate=16_000, frames=frame * 4)
    assert read_wav(path).samples == pytest.approx([expected] * 4, abs=1e-4)


@pytest.mark.parametrize("content", [b"", b"not a wav at all", b"RIFF\x10\x00\x00\x00WAVEfmt "])
def test_corrupt_wav_is_a_speech_error_naming_the_file(tmp_path: Path, content: bytes) -> None:
    path = tmp_path / "bad.wav"
    path.write_bytes(content)
    with pytest.raises(SpeechError, match=r"bad\.wav"):
        read_wav(path)


def test_compressed_wav_is_rejected(tmp_path: Path) -> None:
    # A WAVE_FORMAT_IEEE_FLOAT (3) header: valid RIFF, but not PCM.
    fmt = struct.pack("<HHIIHH", 3, 1, 16_000, 64_000, 4, 32)
    data = struct.pack("<f", 0.5) * 4
    body = (
        b"WAVE"
        + b"fmt "
        + struct.pack("<I", len(fmt))
        + fmt
        + b"data"
        + struct.pack("<I", len(data))
        + data
    )
    path = tmp_path / "float.wav"
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)
    with pytest.raises(SpeechError, match="not a PCM WAV"):
        read_wav(path)


def test_missing_wav(tmp_path: Path) -> None:
    with pytest.raises(SpeechError, match="no such WAV"):
        read_wav(tmp_path / "nope.wav")


def test_truncated_wav_keeps_whole_frames(tmp_path: Path) -> None:
    path = write_wav(tmp_path / "t.wav", tone(0.1))
    raw = path.read_bytes()
    path.write_bytes(raw[: len(raw) - 101])  # cut mid-sample
    audio = read_wav(path)
    assert 0 < len(audio) < 1600


@pytest.mark.parametrize("rate", [100, 1_000_000])
def test_absurd_sample_rate_rejected(tmp_path: Path, rate: int) -> None:
    path = _write_raw(tmp_path / "r.wav", channels=1, width=2, rate=rate, frames=b"\0\0" * 10)
    with pytest.raises(SpeechError, match=f"sample rate {rate} Hz"):
        read_wav(path)
    with pytest.raises(SpeechError, match="sample rate"):
        Audio(np.zeros(4, np.float32), rate)


def test_audio_rejects_bad_samples() -> None:
    with pytest.raises(SpeechError, match="1-D"):
        Audio(np.zeros((2, 3), np.float32), 16_000)
    with pytest.raises(SpeechError, match="NaN"):
        Audio(np.array([0.0, np.nan], np.float32), 16_000)


@pytest.mark.parametrize(("src", "dst"), [(22_050, 16_000), (48_000, 16_000), (8_000, 16_000)])
def test_resample_keeps_duration_and_tone(src: int, dst: int) -> None:
    audio = resample(tone(1.0, rate=src, hz=300.0), dst)
    assert audio.sample_rate == dst
    assert len(audio) == dst
    spectrum = np.abs(np.fft.rfft(audio.samples))
    assert np.argmax(spectrum) == pytest.approx(300, abs=1)  # 1 s → bins are 1 Hz


def test_white_noise_has_the_asked_snr() -> None:
    clean = tone(2.0)
    noisy = add_white_noise(clean, 20.0, np.random.default_rng(0))
    noise = noisy.samples.astype(np.float64) - clean.samples
    snr = 10 * np.log10(np.mean(clean.samples.astype(np.float64) ** 2) / np.mean(noise**2))
    assert snr == pytest.approx(20.0, abs=0.2)
    assert add_white_noise(Audio.silence(1.0), 20.0, np.random.default_rng(0)).samples.max() == 0.0
