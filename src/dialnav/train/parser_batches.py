"""Training batches of the neural parser: hints, length buckets, padded tensors.

The network reads three things besides the text: the current plan, and a *hint* — the plan the
rule parser reads from the same turn. So that it learns to judge the hint rather than copy it
(the rule parser was tuned on these very training folds, where it is right more often than on
new speakers), a share of the training hints is withheld (``<bos>`` alone: the network must
parse by itself) and a share is corrupted (one concept replaced or dropped, or the plan cut to
a ``?``). Batches group samples of similar length, so padding costs little.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dialnav.data.dialogue.sample import Sample
from dialnav.dialogue.neural import BOS, VOCAB, hint_ids
from dialnav.plan import UNKNOWN, Plan
from dialnav.train.parser_features import EncodedSamples

__all__ = ["HintNoise", "Lexicon", "batches", "lexicon_table", "noisy_hint", "tensors"]

_ID = {tok: i for i, tok in enumerate(VOCAB)}
_CONCEPTS = VOCAB[3:]  # the plan concepts (not <pad>, <bos>, <eos>)
Lexicon = np.ndarray  # (tokenizer_size,) int64: tokenizer id → lexicon slot


@dataclass(frozen=True, slots=True)
class HintNoise:
    """How training hints are spoiled (shares of the samples of each batch)."""

    withhold: float = 0.25  # hint replaced by <bos> alone
    # one concept replaced or dropped, or the plan cut to a ?; small, so that a shown hint is right
    # about as often as on new speakers (~90%: the rule parser is right on 96.6% of the training
    # folds and ~93% of held-out fold 4), and the network does not learn to over-edit
    corrupt: float = 0.05


def noisy_hint(hint: Plan, noise: HintNoise, rng: random.Random, longest: int) -> list[int]:
    """The hint's ids as one training sample shows them (see :class:`HintNoise`).

    A hint of more than ``longest`` concepts is withheld, as the run-time parser withholds one
    the network could not write (it has no positions for it)."""
    u = rng.random()
    if u < noise.withhold or len(hint) > longest:
        return hint_ids(None)
    tokens = list(hint.tokens)
    if u < noise.withhold + noise.corrupt:
        k = rng.randrange(len(tokens))
        op = rng.randrange(3)
        if op == 0:
            tokens[k] = rng.choice(_CONCEPTS)
        elif op == 1 and len(tokens) > 1:
            del tokens[k]
        else:
            tokens = [*tokens[:k], UNKNOWN]
    return [_ID[BOS], *(_ID[t] for t in tokens)]


def lexicon_table(encoded: EncodedSamples, size: int, tokenizer_size: int) -> Lexicon:
    """Map the ``size - 2`` most frequent word pieces of ``encoded`` to slots 2…; others to 1."""
    counts = np.bincount(encoded.ids, minlength=tokenizer_size)
    table = np.ones(tokenizer_size, dtype=np.int64)
    common = [int(p) for p in np.argsort(-counts, kind="stable")[: size - 2] if counts[p] > 0]
    table[common] = np.arange(2, 2 + len(common))
    return table


def batches(encoded: EncodedSamples, batch: int, rng: random.Random) -> list[list[int]]:
    """One epoch: sample indices in batches of similar length, the batches in random order."""
    order = list(range(len(encoded)))
    rng.shuffle(order)
    lengths = np.diff(encoded.offsets)
    out: list[list[int]] = []
    span = batch * 32  # sort within spans of 32 batches: similar lengths, still shuffled
    for start in range(0, len(order), span):
        chunk = sorted(order[start : start + span], key=lambda i: int(lengths[i]))
        out += [chunk[k : k + batch] for k in range(0, len(chunk) - batch + 1, batch)]
    rng.shuffle(out)
    return out


def tensors(
    torch: Any,
    encoded: EncodedSamples,
    samples: Sequence[Sample],
    hints: Sequence[list[int]],
    rows: Sequence[int],
) -> tuple[Any, ...]:
    """Padded tensors of samples ``rows``: (memory, memory_pad, input_ids, plan_in, hint, seq).

    ``hints[i]`` are the hint ids of sample ``rows[i]``; ``seq`` is ``<bos> plan_out <eos>``.
    """
    spans = [encoded.rows(i) for i in rows]
    plans = [[_ID[t] for t in samples[i].plan_in.tokens] for i in rows]
    seqs = [[_ID[BOS], *(_ID[t] for t in samples[i].plan_out.tokens), _ID["<eos>"]] for i in rows]
    t = max(s.stop - s.start for s in spans)
    n = len(rows)
    memory = torch.zeros(n, t, encoded.states.shape[1])
    pad = torch.ones(n, t, dtype=torch.bool)
    ids = torch.zeros(n, t, dtype=torch.long)
    for row, span in enumerate(spans):
        length = span.stop - span.start
        memory[row, :length] = torch.from_numpy(encoded.states[span].astype(np.float32))
        pad[row, :length] = False
        ids[row, :length] = torch.from_numpy(encoded.ids[span].astype(np.int64))
    return (memory, pad, ids, _pad(torch, plans), _pad(torch, list(hints)), _pad(torch, seqs))


def _pad(torch: Any, rows: list[list[int]]) -> Any:
    out = torch.zeros(len(rows), max(map(len, rows)), dtype=torch.long)
    for r, ids in enumerate(rows):
        out[r, : len(ids)] = torch.tensor(ids)
    return out
