"""The ASR noise channel: lower case, no punctuation, rates scale, and the route is never lost or
made up (route-bearing words are not deleted, inserted, or substituted except by sound-alikes)."""

from __future__ import annotations

import json
import random
from importlib import resources

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.data.dialogue.noise import HOMOPHONES, AsrChannel, normalize, sound_safe
from dialnav.data.dialogue.route_words import ROUTE_WORDS, carries_route

CHANNEL = AsrChannel.load()


def test_normalize() -> None:
    assert normalize("Okay, so: turn LEFT — then it's on your right!") == (
        "okay so turn left then it's on your right"
    )


def test_level_zero_only_normalises() -> None:
    text = "Go straight, then take the second left. It's on your right."
    assert CHANNEL.apply(text, random.Random(0), 0.0) == normalize(text)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(sorted(ROUTE_WORDS)), min_size=1, max_size=12), st.integers(0, 999))
def test_route_words_are_never_dropped(words: list[str], seed: int) -> None:
    out = CHANNEL.apply(" ".join(words), random.Random(seed), 20.0)
    assert len(out.split()) >= len(words)


_ORDINARY = sorted(w for w in CHANNEL.words if w not in ROUTE_WORDS)
_ANY_WORD = st.sampled_from(sorted({*CHANNEL.words, *ROUTE_WORDS, *HOMOPHONES}))


def _sound_alikes(word: str) -> set[str]:
    return {word, *(t for alike in HOMOPHONES.get(word, ()) for t in alike.split())}


@settings(max_examples=200, deadline=None)
@given(st.lists(_ANY_WORD, min_size=1, max_size=15), st.integers(0, 9999), st.floats(0.5, 25.0))
def test_route_words_are_only_lost_or_made_up_as_sound_alikes(
    words: list[str], seed: int, level: float
) -> None:
    """Every route-bearing word of the output is a sound-alike of some input word, and every
    route-bearing input word survives as itself or a sound-alike of it."""
    clean = normalize(" ".join(words))
    out = CHANNEL.apply(clean, random.Random(seed), level).split()
    allowed = set().union(*(_sound_alikes(w) for w in clean.split()))
    assert not {w for w in out if w in ROUTE_WORDS} - allowed
    for w in clean.split():
        if w in ROUTE_WORDS:
            assert _sound_alikes(w) & set(out), (w, out)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(_ORDINARY), min_size=1, max_size=15), st.integers(0, 9999))
def test_ordinary_words_never_become_route_words(words: list[str], seed: int) -> None:
    out = CHANNEL.apply(" ".join(words), random.Random(seed), 25.0)
    made_up = [w for w in out.split() if w in ROUTE_WORDS]
    assert all(any(w in _sound_alikes(v) for v in words) for w in made_up), made_up


@pytest.mark.parametrize(
    ("word", "heard", "safe"),
    [
        ("hall", "hole", True),  # a sound-alike: a listener undoes it
        ("right", "write", True),
        ("for", "four", True),
        ("the", "my", True),  # nothing route-bearing involved
        ("next", "left", False),  # the fitted confusions that make up or change a step
        ("that", "left", False),
        ("straight", "right", False),
        ("door", "floor", False),
        ("left", "that", False),
        ("all", "wall", False),
        ("fourth", "floor", False),
    ],
)
def test_sound_safe(word: str, heard: str, safe: bool) -> None:
    assert sound_safe(word, heard) is safe


def test_fitted_table_keeps_only_safe_confusions_and_insertions() -> None:
    for word, rates in CHANNEL.words.items():
        assert all(sound_safe(word, heard) for heard in rates.subs[0]), word
    assert CHANNEL.ins_words[0]
    assert not any(carries_route(w) for w in CHANNEL.ins_words[0])
    heard_for_that = CHANNEL.words["that"].subs[0]
    assert heard_for_that  # the other confusions of "that" stay
    assert not {"left", "not"} & set(heard_for_that)
    assert CHANNEL.words["next"].subs[0] == ()  # "left" (a route word) and the rest are gone
    fitted = json.loads(
        (resources.files("dialnav.data.dialogue") / "assets" / "asr_channel.json").read_text()
    )
    # the rate itself is still the fitted one
    assert CHANNEL.words["next"].sub == pytest.approx(fitted["words"]["next"]["sub"])


@pytest.mark.parametrize(
    "text",
    [
        "at the T-junction hang a right",  # "t" carries the dead end
        "walk until you hit a wall then turn left",
        "it'll be right in front of you",
        "go right out of here then skip the next two halls",
        "take the elevator up to the third floor and the office is behind the second door",
    ],
)
def test_route_words_of_real_cases_survive_heavy_noise(text: str) -> None:
    clean = normalize(text).split()
    rng = random.Random(3)
    for _ in range(300):
        out = CHANNEL.apply(text, rng, 10.0).split()
        route_out = [w for w in out if w in ROUTE_WORDS]
        assert len(route_out) >= sum(w in ROUTE_WORDS for w in clean) - sum(
            bool(HOMOPHONES.get(w)) for w in clean if w in ROUTE_WORDS
        )
        assert set(route_out) <= set().union(*(_sound_alikes(w) for w in clean))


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
