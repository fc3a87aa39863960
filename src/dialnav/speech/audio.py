"""The ``Audio`` value type and the few signal operations every engine needs.

Samples are float32 mono in [-1, 1]; ``sample_rate`` is in Hz. WAV files are 16-bit PCM (the
format every tool reads); reading also accepts 8/24/32-bit PCM and mixes stereo down to mono.
"""

from __future__ import annotations

import os
import wave
from dataclasses import dataclass
from math import gcd
from pathlib import Path

import numpy as np
import numpy.typing as npt

from dialnav._atomic import atomic_file
from dialnav._optional import require
from dialnav.errors import SpeechError

__all__ = [
    "ASR_SAMPLE_RATE",
    "MAX_WAV_SECONDS",
    "Audio",
    "add_white_noise",
    "read_wav",
    "resample",
    "write_wav",
]

# Every recogniser here wants 16 kHz mono.
ASR_SAMPLE_RATE = 16_000
# Longest WAV read (seconds): a turn is seconds long; an hour of audio is a mistake, not a turn.
MAX_WAV_SECONDS = 3600.0
# Sample rates accepted anywhere (Hz): telephone to studio.
_MIN_RATE, _MAX_RATE = 4_000, 192_000

FloatArray = npt.NDArray[np.float32]


@dataclass(frozen=True, slots=True, eq=False)
class Audio:
    """Mono audio: ``samples`` float32 in [-1, 1], shape (N,), at ``sample_rate`` Hz."""

    samples: FloatArray
    sample_rate: int

    def __post_init__(self) -> None:
        samples = np.asarray(self.samples, dtype=np.float32)
        if samples.ndim != 1:
            raise SpeechError(f"audio samples must be 1-D (mono), got shape {samples.shape}")
        if not np.all(np.isfinite(samples)):
            raise SpeechError("audio samples contain NaN or infinity")
        if not _MIN_RATE <= int(self.sample_rate) <= _MAX_RATE:
            raise SpeechError(
                f"sample rate {self.sample_rate} Hz is outside {_MIN_RATE}..{_MAX_RATE} Hz"
            )
        samples.setflags(write=False)
        object.__setattr__(self, "samples", samples)
        object.__setattr__(self, "sample_rate", int(self.sample_rate))

    @classmethod
    def silence(cls, seconds: float, sample_rate: int = ASR_SAMPLE_RATE) -> Audio:
        """``seconds`` of digital silence."""
        return cls(np.zeros(round(seconds * sample_rate), dtype=np.float32), sample_rate)

    @property
    def duration(self) -> float:
        """Length in seconds."""
        return len(self.samples) / self.sample_rate

    def __len__(self) -> int:
        return len(self.samples)

    def slice(self, start: int, stop: int) -> Audio:
        """Samples ``start:stop`` as new audio at the same rate."""
        return Audio(self.samples[start:stop], self.sample_rate)

    def to_pcm16(self) -> bytes:
        """Little-endian signed 16-bit PCM bytes (full scale 1.0 → 32767, clipped)."""
        # Same scale as reading (2**15), so a round trip is off by at most half a step.
        ints = np.clip(np.round(self.samples * 32768.0), -32768, 32767)
        return ints.astype("<i2").tobytes()


def resample(audio: Audio, sample_rate: int = ASR_SAMPLE_RATE) -> Audio:
    """``audio`` at ``sample_rate`` Hz (polyphase filter, so no aliasing from downsampling)."""
    if audio.sample_rate == sample_rate:
        return audio
    if not _MIN_RATE <= sample_rate <= _MAX_RATE:
        raise SpeechError(
            f"target sample rate {sample_rate} Hz is outside {_MIN_RATE}..{_MAX_RATE}"
        )
    if len(audio) == 0:
        return Audio(np.zeros(0, np.float32), sample_rate)
    signal = require("scipy.signal", "speech")
    g = gcd(audio.sample_rate, sample_rate)
    out = signal.resample_poly(audio.samples, sample_rate // g, audio.sample_rate // g)
    return Audio(np.clip(out, -1.0, 1.0).astype(np.float32), sample_rate)


def add_white_noise(audio: Audio, snr_db: float, rng: np.random.Generator) -> Audio:
    """``audio`` plus Gaussian white noise ``snr_db`` dB below the signal's mean power."""
    power = float(np.mean(np.square(audio.samples, dtype=np.float64))) if len(audio) else 0.0
    if power == 0.0:
        return audio
    noise_power = power / 10.0 ** (snr_db / 10.0)
    noise = rng.normal(0.0, np.sqrt(noise_power), len(audio)).astype(np.float32)
    return Audio(np.clip(audio.samples + noise, -1.0, 1.0), audio.sample_rate)


def read_wav(path: str | os.PathLike[str]) -> Audio:
    """Read a PCM WAV file as mono float32 audio.

    Raises :class:`SpeechError` naming the file for a missing, unreadable, corrupt, compressed
    or absurdly long file.
    """
    path = Path(path)
    try:
        with wave.open(str(path), "rb") as wav:
            channels, width, rate = wav.getnchannels(), wav.getsampwidth(), wav.getframerate()
            frames = wav.getnframes()
            if frames > MAX_WAV_SECONDS * max(rate, 1):
                raise SpeechError(
                    f"{path}: {frames / rate:.0f} s of audio is longer than {MAX_WAV_SECONDS:.0f} s"
                )
            raw = wav.readframes(frames)
    except FileNotFoundError as err:
        raise SpeechError(f"{path}: no such WAV file") from err
    except (wave.Error, EOFError) as err:
        raise SpeechError(f"{path}: not a PCM WAV file ({err})") from err
    except OSError as err:
        raise SpeechError(f"{path}: cannot read WAV file ({err.strerror or err})") from err
    if width not in (1, 2, 3, 4):
        raise SpeechError(f"{path}: {8 * width}-bit samples; expected 8, 16, 24 or 32-bit PCM")
    if not _MIN_RATE <= rate <= _MAX_RATE:
        raise SpeechError(f"{path}: sample rate {rate} Hz is outside {_MIN_RATE}..{_MAX_RATE} Hz")
    usable = len(raw) - len(raw) % (width * channels)  # a truncated last frame is dropped
    samples = _pcm_to_float(raw[:usable], width).reshape(-1, channels).mean(axis=1)
    return Audio(samples.astype(np.float32), rate)


def write_wav(path: str | os.PathLike[str], audio: Audio) -> Path:
    """Write ``audio`` as 16-bit mono PCM WAV; atomic (temp file + rename), returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_file(path, error=SpeechError) as fh, wave.open(fh, "wb") as wav:
        wav.setnchannels(1)
        wav.setsampwidth(2)
        wav.setframerate(audio.sample_rate)
        wav.writeframes(audio.to_pcm16())
    return path


def _pcm_to_float(raw: bytes, width: int) -> npt.NDArray[np.float64]:
    """PCM bytes of ``width`` bytes per sample as floats in [-1, 1]."""
    if width == 1:  # 8-bit WAV is unsigned
        return (np.frombuffer(raw, np.uint8).astype(np.float64) - 128.0) / 128.0
    if width == 3:  # 24-bit: widen each little-endian triple to int32
        b = np.frombuffer(raw, np.uint8).reshape(-1, 3).astype(np.int32)
        ints = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        ints = np.where(ints >= 1 << 23, ints - (1 << 24), ints)
        return ints.astype(np.float64) / float(1 << 23)
    dtype = "<i2" if width == 2 else "<i4"
    return np.frombuffer(raw, dtype).astype(np.float64) / float(1 << (8 * width - 1))
