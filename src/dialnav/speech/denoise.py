"""Steady-noise suppression before recognition (spectral subtraction with a gain floor).

A hallway's hum, a fan, a robot's own motors: noise that keeps its spectrum while the person
speaks. The noise spectrum is the mean power spectrum of the quietest frames of the utterance
(the pauses between words), and every time-frequency cell keeps the amplitude gain
``sqrt(1 - strength * noise / power)``, never below ``floor`` (a floor above zero keeps the
"musical noise" of spectral subtraction down). Clean audio passes almost unchanged: its quiet
frames are silence, so the noise estimate is near zero and every gain near one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

import numpy as np

from dialnav._optional import require
from dialnav.errors import ConfigError
from dialnav.speech.audio import Audio

__all__ = ["DEFAULT_DENOISE", "DenoiseConfig", "suppress_noise"]

_FRAME_S = 0.032  # STFT window (512 samples at 16 kHz), hop a quarter of it
_SMOOTH_FRAMES = 3  # power is averaged over 3 hops before the gain is taken


@dataclass(frozen=True, slots=True)
class DenoiseConfig:
    """How hard to subtract (defaults chosen on espeak/piper speech in white noise, 8-15 dB)."""

    strength: float = 2.0  # over-subtraction: noise power is taken twice, for its spread
    floor: float = 0.1  # least amplitude gain of a cell (−20 dB)
    quiet_share: float = 0.15  # the quietest share of frames that estimates the noise

    def __post_init__(self) -> None:
        if not self.strength > 0:
            raise ConfigError(f"denoise strength must be > 0, got {self.strength}")
        if not 0 < self.floor <= 1:
            raise ConfigError(f"denoise floor must be in (0, 1], got {self.floor}")
        if not 0 < self.quiet_share < 1:
            raise ConfigError(f"denoise quiet_share must be in (0, 1), got {self.quiet_share}")


DEFAULT_DENOISE: Final = DenoiseConfig()


def suppress_noise(audio: Audio, config: DenoiseConfig | None = None) -> Audio:
    """``audio`` with its steady background noise turned down (same rate and length)."""
    cfg = config or DEFAULT_DENOISE
    window = 1 << max(round(float(np.log2(_FRAME_S * audio.sample_rate))), 4)
    if len(audio) < 2 * window:
        return audio  # too short to tell noise from speech
    signal = require("scipy.signal", "speech")
    ndimage = require("scipy.ndimage", "speech")
    overlap = window * 3 // 4
    _, _, spec = signal.stft(audio.samples, audio.sample_rate, nperseg=window, noverlap=overlap)
    power = np.abs(spec) ** 2
    energy = power.sum(axis=0)
    quiet = energy <= np.quantile(energy, cfg.quiet_share)
    noise = power[:, quiet].mean(axis=1, keepdims=True)
    smooth = ndimage.uniform_filter1d(power, _SMOOTH_FRAMES, axis=1)
    ratio = np.divide(noise, smooth, out=np.zeros_like(smooth), where=smooth > 0)
    gain = np.sqrt(np.maximum(1.0 - cfg.strength * ratio, cfg.floor**2))
    _, out = signal.istft(spec * gain, audio.sample_rate, nperseg=window, noverlap=overlap)
    out = np.pad(out[: len(audio)], (0, max(len(audio) - len(out), 0)))
    return Audio(np.clip(out, -1.0, 1.0).astype(np.float32), audio.sample_rate)
