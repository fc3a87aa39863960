"""Steady-noise suppression: it cleans noisy speech-like audio and leaves clean audio alone."""

from __future__ import annotations

import numpy as np
import pytest

from dialnav.errors import ConfigError
from dialnav.speech import Audio, add_white_noise
from dialnav.speech.denoise import DenoiseConfig, suppress_noise

RATE = 16_000


def _bursts() -> Audio:
    """Harmonic 'syllables' of 0.25 s with 0.15 s pauses, as speech has between words."""
    t = np.arange(int(0.25 * RATE)) / RATE
    syllable = sum(np.sin(2 * np.pi * f * t) / k for k, f in enumerate((180, 360, 720, 1440), 1))
    syllable = 0.3 * syllable * np.hanning(len(t))
    pause = np.zeros(int(0.15 * RATE))
    return Audio(np.concatenate([pause, *[np.concatenate([syllable, pause])] * 8]), RATE)


def _snr_db(clean: Audio, other: Audio) -> float:
    error = other.samples - clean.samples
    return float(10 * np.log10(np.mean(clean.samples**2) / np.mean(error**2)))


@pytest.mark.parametrize("snr", [15.0, 8.0, 3.0])
def test_noise_is_turned_down_by_several_db(snr: float) -> None:
    clean = _bursts()
    noisy = add_white_noise(clean, snr, np.random.default_rng(0))
    cleaned = suppress_noise(noisy)
    assert (len(cleaned), cleaned.sample_rate) == (len(noisy), RATE)
    assert _snr_db(clean, noisy) == pytest.approx(snr, abs=0.5)
    assert _snr_db(clean, cleaned) > snr + 4.0


def test_clean_audio_passes_almost_unchanged() -> None:
    clean = _bursts()
    assert _snr_db(clean, suppress_noise(clean)) > 30.0


@pytest.mark.parametrize("rate", [8_000, 22_050, 48_000])
def test_any_rate_keeps_its_rate_and_length(rate: int) -> None:
    noisy = add_white_noise(
        Audio(np.sin(np.arange(rate) / 7.0) * 0.3, rate), 10.0, np.random.default_rng(1)
    )
    out = suppress_noise(noisy)
    assert (len(out), out.sample_rate) == (len(noisy), rate)
    assert np.all(np.abs(out.samples) <= 1.0)


def test_silence_and_very_short_audio_are_returned_as_they_are() -> None:
    silent = Audio.silence(1.0)
    assert np.array_equal(suppress_noise(silent).samples, silent.samples)
    short = Audio(np.full(100, 0.5, np.float32), RATE)
    assert suppress_noise(short) is short


@pytest.mark.parametrize(
    ("field", "value"),
    [("strength", 0.0), ("floor", 0.0), ("floor", 1.5), ("quiet_share", 1.0)],
)
def test_bad_settings_are_named(field: str, value: float) -> None:
    with pytest.raises(ConfigError, match=field):
        DenoiseConfig(**{field: value})
