"""Word alignment and the channel fit: known edits are found, known rates are recovered, and the
held-out fold's pairs stay out of the fit."""

from __future__ import annotations

import random
from pathlib import Path
from typing import Any

import pytest

from dialnav.data.dialogue.asr_collect import write_assets
from dialnav.data.dialogue.asr_fit import align, fit_channel
from dialnav.data.dialogue.noise import AsrChannel
from dialnav.data.dialogue.pools import HELD_OUT_FOLD
from dialnav.data.dialogue.sample import Sample
from dialnav.errors import DataError
from dialnav.plan import Plan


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


def _pair_and_sample(n: int, fold: int, hyp: str) -> tuple[dict[str, Any], Sample]:
    ref = "turn left at the end"
    pair: dict[str, Any] = {
        "id": f"s{n}",
        "voice": "piper",
        "snr_db": None,
        "ref": ref,
        "hyp": hyp,
        "raw": hyp,
    }
    plan = Plan(("left", "end", "left", "?"))
    return pair, Sample.make(f"tts-asr-s{n}", "ada", fold, Plan.unknown(), hyp, plan, "tts-asr")


def test_the_shipped_channel_is_not_fitted_on_the_held_out_fold(tmp_path: Path) -> None:
    rows = [_pair_and_sample(n, n % 5, "turn left at the end") for n in range(20)]
    rows += [_pair_and_sample(20 + n, HELD_OUT_FOLD, "turn left at the bend") for n in range(10)]
    pairs, samples = [p for p, _ in rows], [s for _, s in rows]
    table = write_assets(tmp_path, pairs, samples)
    assert table["utterances"] == 16  # the 4 held-out pairs of the first 20 are out too
    assert table["wer"] == 0.0  # fold 4's "bend" for "end" is not in the fit
    assert "16 of 30" in table["fitted_on"]
    shard = (tmp_path / "tts_asr.jsonl").read_text().splitlines()
    assert len(shard) == 30  # the shard keeps every fold
    with pytest.raises(DataError, match="held-out fold"):
        write_assets(tmp_path, pairs[20:], samples[20:])
