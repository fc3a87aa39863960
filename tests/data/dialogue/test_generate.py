"""The generated corpus: valid plans, matching questions, categories, speakers, determinism."""

from __future__ import annotations

import random
from collections import Counter
from functools import cache

import pytest

from dialnav.data.dialogue import SPEAKER_NAMES, CorpusConfig, Sample, generate, normalize
from dialnav.data.dialogue.generate import BUILDERS
from dialnav.data.dialogue.noise import HOMOPHONES, AsrChannel
from dialnav.data.dialogue.route_words import ROUTE_WORDS
from dialnav.errors import ConfigError
from dialnav.plan import Category, Plan, category, follow_up, question_category

N = 4000


@cache
def corpus(seed: int = 3, n: int = N) -> tuple[Sample, ...]:
    return tuple(generate(CorpusConfig(samples=n, seed=seed)))


def test_every_sample_is_labelled_consistently() -> None:
    for s in corpus():
        plan_out = Plan(s.plan_out.tokens)  # validates again
        assert s.question == follow_up(plan_out)
        assert s.category == category(plan_out)
        assert question_category(s.question) is Category(s.category)
        assert s.text.strip()
        assert s.fold == SPEAKER_NAMES.index(s.speaker) % 5


def test_every_category_has_at_least_five_percent() -> None:
    counts = Counter(s.category for s in corpus())
    for cat in Category:
        assert counts[str(cat)] / N >= 0.05, (cat, counts)


def test_all_speakers_and_folds_are_used_evenly() -> None:
    per_speaker = Counter(s.speaker for s in corpus())
    assert set(per_speaker) == set(SPEAKER_NAMES)
    assert len(SPEAKER_NAMES) >= 40
    assert max(per_speaker.values()) - min(per_speaker.values()) <= 1
    assert set(Counter(s.fold for s in corpus())) == {0, 1, 2, 3, 4}


def test_every_kind_is_made() -> None:
    sources = Counter(s.source for s in corpus())
    assert set(BUILDERS) <= set(sources)


def test_first_turns_start_from_unknown_and_later_turns_do_not() -> None:
    for s in corpus():
        if s.source == "generated" or s.source.startswith("augmented:"):
            assert s.plan_in.tokens == ("?",)
        elif s.source == "follow-on":
            assert not s.plan_in.is_complete
            # the updated plan is the current plan with its first hole filled (or unchanged)
            hole = s.plan_in.first_unknown()
            assert hole is not None
            before, after = s.plan_in.tokens[:hole], s.plan_in.tokens[hole + 1 :]
            assert s.plan_out.tokens[:hole] == before
            assert s.plan_out.tokens[len(s.plan_out) - len(after) :] == after


def test_same_seed_same_samples_other_seed_other_samples() -> None:
    again = tuple(generate(CorpusConfig(samples=500, seed=3)))
    assert again == corpus()[:500]  # a shorter run is a prefix of a longer one
    assert [s.text for s in generate(CorpusConfig(samples=200, seed=4))] != [
        s.text for s in again[:200]
    ]


def test_same_seed_is_exactly_repeatable() -> None:
    a = [s.to_json() for s in generate(CorpusConfig(samples=300, seed=11))]
    b = [s.to_json() for s in generate(CorpusConfig(samples=300, seed=11))]
    assert a == b


def test_diversity_and_no_wording_shared_across_folds() -> None:
    keys = [normalize(s.text) for s in corpus()]
    assert len(set(keys)) / len(keys) >= 0.9
    folds: dict[str, set[int]] = {}
    for s, k in zip(corpus(), keys, strict=True):
        folds.setdefault(k, set()).add(s.fold)
    shared = sum(1 for k in keys if len(folds[k]) > 1)
    assert shared / len(keys) <= 0.01


def test_typed_only_corpus_has_no_asr_lowercasing_everywhere() -> None:
    typed = list(generate(CorpusConfig(samples=300, seed=2, noise=False)))
    assert any(any(c.isupper() for c in s.text) for s in typed)


@pytest.mark.parametrize(
    ("kwargs", "needle"),
    [
        ({"samples": 0}, "samples"),
        ({"mix": {"bogus": 1.0}}, "bogus"),
        ({"mix": {"generated": 0.0}}, "mix"),
    ],
)
def test_bad_config_is_a_config_error(kwargs: dict[str, object], needle: str) -> None:
    with pytest.raises(ConfigError, match=needle):
        CorpusConfig(**kwargs)  # type: ignore[arg-type]


def test_unknown_speaker_is_named() -> None:
    with pytest.raises(ConfigError, match="nobody"):
        list(generate(CorpusConfig(samples=5, speakers=("ada", "nobody"))))


def test_speaker_subset_only_uses_those_speakers() -> None:
    got = {s.speaker for s in generate(CorpusConfig(samples=50, speakers=("ada", "bea")))}
    assert got == {"ada", "bea"}


def test_spoken_samples_keep_every_route_word_of_what_was_said() -> None:
    """The guarantee behind the labels: each spoken transcript holds every route-bearing word of
    the clean text (or a listed sound-alike of it) and no route-bearing word that was not said."""
    heard: list[tuple[str, str]] = []

    class Recording(AsrChannel):
        def apply(self, text: str, rng: random.Random, level: float = 1.0) -> str:
            out = super().apply(text, rng, level)
            heard.append((normalize(text), out))
            return out

    channel = Recording.load()
    spoken = {s.text for s in generate(CorpusConfig(samples=600, seed=5), channel)}
    pairs = [(clean, out) for clean, out in heard if out in spoken]
    assert len(pairs) > 200
    for clean, out in pairs:
        alikes = {w: {w, *" ".join(HOMOPHONES.get(w, ())).split()} for w in clean.split()}
        said = set().union(*alikes.values())
        assert {w for w in out.split() if w in ROUTE_WORDS} <= said, (clean, out)
        for w in clean.split():
            if w in ROUTE_WORDS:
                assert alikes[w] & set(out.split()), (w, clean, out)
