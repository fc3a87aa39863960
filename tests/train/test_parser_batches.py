"""Training batches of the neural parser: noisy hints, the lexicon table, length buckets."""

from __future__ import annotations

import random

import numpy as np
import pytest

from dialnav.dialogue.neural import VOCAB, hint_ids
from dialnav.plan import Plan
from dialnav.train.parser_batches import HintNoise, batches, lexicon_table, noisy_hint
from dialnav.train.parser_features import EncodedSamples

BOS = VOCAB.index("<bos>")
HINT = Plan.parse("[forward, end, left, int-R, right, goal-L]")


def _encoded(lengths: list[int], ids: list[int] | None = None) -> EncodedSamples:
    n = sum(lengths)
    return EncodedSamples(
        states=np.zeros((n, 4), dtype=np.float16),
        ids=np.asarray(ids if ids is not None else [5] * n, dtype=np.int32),
        offsets=np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64),
    )


@pytest.mark.parametrize(
    ("noise", "kept", "withheld"),
    [
        (HintNoise(0.0, 0.0), 1.0, 0.0),
        (HintNoise(1.0, 0.0), 0.0, 1.0),
        (HintNoise(0.3, 0.1), 0.6, 0.3),
    ],
)
def test_hint_noise_shares(noise: HintNoise, kept: float, withheld: float) -> None:
    rng = random.Random(0)
    shown = [noisy_hint(HINT, noise, rng, 40) for _ in range(4000)]
    assert np.mean([s == hint_ids(HINT) for s in shown]) == pytest.approx(kept, abs=0.03)
    assert np.mean([s == [BOS] for s in shown]) == pytest.approx(withheld, abs=0.03)
    assert all(s[0] == BOS for s in shown)


def test_a_corrupted_hint_differs_from_the_hint() -> None:
    rng = random.Random(1)
    shown = [noisy_hint(HINT, HintNoise(0.0, 1.0), rng, 40) for _ in range(200)]
    # a replaced concept may draw the same one by chance; nearly all differ
    assert np.mean([s != hint_ids(HINT) for s in shown]) > 0.9
    assert all(s[0] == BOS and len(s) > 1 for s in shown)


def test_a_hint_longer_than_the_network_can_write_is_withheld() -> None:
    # a rule reading of 41+ concepts (a long reply read with spurious steps) crashed training
    long = Plan.parse("[forward, " + ", ".join(["int-L", "forward"] * 21) + ", ?]")
    assert len(long) > 40
    rng = random.Random(2)
    assert all(noisy_hint(long, HintNoise(0.0, 0.0), rng, 40) == [BOS] for _ in range(20))
    assert noisy_hint(HINT, HintNoise(0.0, 0.0), rng, len(HINT)) == hint_ids(HINT)


def test_lexicon_keeps_the_most_frequent_pieces() -> None:
    table = lexicon_table(_encoded([3, 3], ids=[7, 7, 7, 9, 9, 11]), size=4, tokenizer_size=20)
    # the two slots 2, 3 go to the commonest pieces; the rest share slot 1
    assert [table[7], table[9], table[11], table[0]] == [2, 3, 1, 1]
    assert table.shape == (20,)


def test_batches_cover_an_epoch_once_with_similar_lengths() -> None:
    rng = random.Random(0)
    lengths = [rng.randrange(5, 120) for _ in range(64 * 40)]
    out = batches(_encoded(lengths), 64, rng)
    flat = [i for b in out for i in b]
    assert sorted(flat) == list(range(len(lengths)))  # 2560 = 40 full batches
    spread = np.mean([max(lengths[i] for i in b) - min(lengths[i] for i in b) for b in out])
    assert spread < 15  # random batches would span ~110 pieces
