"""Word alignment and the channel fit: known edits are found, known rates are recovered."""

from __future__ import annotations

import random

import pytest

from dialnav.data.dialogue.asr_fit import align, fit_channel
from dialnav.data.dialogue.noise import AsrChannel


@pytest.mark.parametrize(
    ("ref", "hyp", "ops"),
    [
        ("turn left at the end", "turn left at the end", "ok ok ok ok ok"),
        ("turn left at the end", "left at the end", "del ok ok ok ok"),
        ("turn right here", "turn write here", "ok sub ok"),
        ("go straight", "go uh straight", "ok ins ok"),
        ("", "hello", "ins"),
        ("hello", "", "del"),
    ],
)
def test_align_finds_the_edits(ref: str, hyp: str, ops: str) -> None:
    got = align(ref.split(), hyp.split())
    assert " ".join(op for op, _, _ in got) == ops
    assert [r for _, r, _ in got if r is not None] == ref.split()
    assert [h for _, _, h in got if h is not None] == hyp.split()


def test_fit_recovers_the_rates_of_a_known_channel() -> None:
    rng = random.Random(0)
    vocab = ["go", "turn", "the", "hall", "and", "then", "it's", "on", "your", "way"]
    pairs = []
    for _ in range(3000):
        ref = [rng.choice(vocab) for _ in range(8)]
        hyp = []
        for w in ref:
            x = rng.random()
            if x < 0.05:
                continue  # deleted
            hyp.append("term" if w == "turn" and x < 0.25 else w)  # "turn" misheard 20%
        pairs.append((" ".join(ref), " ".join(hyp)))
    table = fit_channel(pairs)
    assert table["global"]["del"] == pytest.approx(0.05, abs=0.01)
    assert table["words"]["turn"]["sub"] == pytest.approx(0.20, abs=0.03)
    assert table["words"]["go"]["sub"] == pytest.approx(0.0, abs=0.01)
    assert table["global"]["ins"] == pytest.approx(0.0, abs=0.005)
    channel = AsrChannel.from_json(table)
    assert channel.words["turn"].subs[0] == ("term",)
