"""The ASR noise channel: lower case, no punctuation, route words never dropped, rates scale."""

from __future__ import annotations

import random

from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.data.dialogue.noise import PROTECTED, AsrChannel, normalize

CHANNEL = AsrChannel.load()


def test_normalize() -> None:
    assert normalize("Okay, so: turn LEFT — then it's on your right!") == (
        "okay so turn left then it's on your right"
    )


def test_level_zero_only_normalises() -> None:
    text = "Go straight, then take the second left. It's on your right."
    assert CHANNEL.apply(text, random.Random(0), 0.0) == normalize(text)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(sorted(PROTECTED)), min_size=1, max_size=12), st.integers(0, 999))
def test_route_words_are_never_dropped(words: list[str], seed: int) -> None:
    out = CHANNEL.apply(" ".join(words), random.Random(seed), 20.0)
    assert len(out.split()) >= len(words)


def test_output_looks_like_asr_and_errors_grow_with_level() -> None:
    text = "Um, so you go down the hall, and then turn right at the end; it's the second door."
    rng = random.Random(1)
    changed = {0.5: 0, 5.0: 0}
    for level in changed:
        for _ in range(300):
            out = CHANNEL.apply(text, rng, level)
            assert out == out.lower()
            assert not set(out) & set(",.;:!?")
            changed[level] += out != normalize(text)
    assert changed[5.0] > changed[0.5]


def test_homophones_appear_under_noise() -> None:
    rng = random.Random(2)
    outs = {CHANNEL.apply("turn right", rng, 30.0) for _ in range(400)}
    assert any("write" in o or "rite" in o or "bright" in o for o in outs)


def test_shipped_channel_is_fitted_to_real_pairs() -> None:
    meta = CHANNEL.meta
    assert "tts-asr" in str(meta["source"])
    assert meta["utterances"] >= 200
    assert 0.0 < meta["wer"] < 0.5
    assert 0.0 <= CHANNEL.sub < 0.3
    assert 0.0 <= CHANNEL.dele < 0.3
    assert 0.0 <= CHANNEL.ins < 0.3
    assert len(CHANNEL.words) >= 50
