"""Voice-activity detection: utterance bounds, noise, the 5 s silence rule, long silence."""

from __future__ import annotations

import numpy as np
import pytest

from dialnav.errors import ConfigError
from dialnav.speech import Audio, add_white_noise
from dialnav.speech.vad import Endpointer, Event, VadConfig, cut_utterance, find_utterance

RATE = 16_000


def babble(seconds: float, rng: np.random.Generator, amp: float = 0.3) -> np.ndarray:
    """Speech-like bursts: 200 ms syllables with 60 ms gaps, as float32."""
    n = round(seconds * RATE)
    t = np.arange(n) / RATE
    envelope = ((t % 0.26) < 0.2).astype(np.float64)
    carrier = np.sin(2 * np.pi * 180 * t) + 0.3 * rng.normal(size=n)
    return (amp * envelope * carrier / 1.3).astype(np.float32)


def turn(*parts: tuple[str, float], seed: int = 0) -> Audio:
    """Concatenate ("speech"|"silence", seconds) parts at 16 kHz."""
    rng = np.random.default_rng(seed)
    chunks = [
        babble(s, rng) if kind == "speech" else np.zeros(round(s * RATE), np.float32)
        for kind, s in parts
    ]
    return Audio(np.concatenate(chunks), RATE)


@pytest.mark.parametrize("snr", [None, 20.0, 10.0])
def test_utterance_bounds_clean_and_noisy(snr: float | None) -> None:
    audio = turn(("silence", 1.0), ("speech", 2.0), ("silence", 2.0))
    if snr is not None:
        audio = add_white_noise(audio, snr, np.random.default_rng(1))
    found = find_utterance(audio)
    assert found is not None
    assert found.start / RATE == pytest.approx(1.0, abs=0.2)
    assert found.end / RATE == pytest.approx(3.0, abs=0.25)
    assert not found.cut


def test_a_long_pause_ends_the_utterance_but_not_the_turn() -> None:
    audio = turn(
        ("silence", 0.5), ("speech", 1.0), ("silence", 1.5), ("speech", 1.0), ("silence", 1.0)
    )
    first = find_utterance(audio)
    whole = find_utterance(audio, whole_turn=True)
    assert first is not None
    assert whole is not None
    assert first.end / RATE == pytest.approx(1.5, abs=0.25)
    assert whole.end / RATE == pytest.approx(4.0, abs=0.25)
    assert whole.start == first.start


def test_short_pauses_do_not_split() -> None:
    audio = turn(("speech", 1.0), ("silence", 0.4), ("speech", 1.0), ("silence", 1.5))
    found = find_utterance(audio)
    assert found is not None
    assert found.end / RATE == pytest.approx(2.4, abs=0.25)


@pytest.mark.parametrize(("lead", "expect_speech"), [(4.0, True), (6.0, False)])
def test_five_second_silence_rule(lead: float, expect_speech: bool) -> None:
    audio = turn(("silence", lead), ("speech", 1.0), ("silence", 1.0))
    assert (find_utterance(audio) is not None) is expect_speech


def test_ten_minutes_of_silence_and_noise_are_silent_turns() -> None:
    silence = Audio.silence(600.0, RATE)
    assert find_utterance(silence) is None
    assert cut_utterance(silence) is None
    hiss = Audio(np.random.default_rng(2).normal(0, 0.01, 600 * RATE).astype(np.float32), RATE)
    assert find_utterance(hiss) is None


@pytest.mark.parametrize("audio", [Audio.silence(0.0), Audio.silence(0.01)])
def test_empty_and_tiny_audio(audio: Audio) -> None:
    assert find_utterance(audio) is None


def test_clicks_are_not_speech() -> None:
    samples = np.zeros(3 * RATE, np.float32)
    samples[RATE : RATE + 400] = 0.8  # a 25 ms click
    assert find_utterance(Audio(samples, RATE)) is None


def test_speech_to_the_end_is_cut_there() -> None:
    found = find_utterance(turn(("silence", 0.5), ("speech", 2.0)))
    assert found is not None
    assert found.cut
    assert found.end == pytest.approx(2.5 * RATE, abs=480)  # within one 30 ms frame


def test_max_length_cuts_a_monologue() -> None:
    cfg = VadConfig(max_utterance_s=2.0)
    found = find_utterance(turn(("speech", 5.0)), cfg)
    assert found is not None
    assert found.cut
    assert (found.end - found.start) / RATE == pytest.approx(2.0, abs=0.1)


def test_endpointer_events_in_order() -> None:
    cfg = VadConfig(frame_ms=10, min_speech_ms=30, hangover_ms=50, silence_timeout_s=1.0)
    ep = Endpointer(cfg, noise_floor_db=-80.0)
    events = [ep.push(e) for e in [-80.0] * 5 + [-20.0] * 10 + [-80.0] * 10]
    assert [e for e in events if e] == [Event.START, Event.END]
    assert events.index(Event.START) == 7  # third speech frame
    assert ep.start_frame == 0  # the start minus 150 ms of pre-roll, clipped at 0
    assert ep.end_frame == 15 + 5  # after the last speech frame, plus the tail
    timeout = Endpointer(cfg, -80.0)
    assert [timeout.push(-80.0) for _ in range(100)][-1] is Event.TIMEOUT


def test_noise_floor_follows_a_rising_background() -> None:
    ep = Endpointer(VadConfig(), noise_floor_db=-60.0, timeout=False)
    background = np.linspace(-60.0, -30.0, 400)  # 12 s of traffic building up
    assert all(ep.push(float(e)) is None for e in background)
    assert ep.noise_floor_db > -35.0
    assert not ep.is_speech(-30.0)
    assert ep.is_speech(-15.0)
    for e in background[::-1]:  # and falling again: followed at once
        ep.push(float(e))
    assert ep.noise_floor_db == pytest.approx(-60.0)


@pytest.mark.parametrize("field", ["frame_ms", "hangover_ms", "silence_timeout_s"])
def test_bad_vad_config(field: str) -> None:
    with pytest.raises(ConfigError, match=field):
        VadConfig(**{field: 0})
