"""Calibrate where and how far the neural parser overrides its rule-parser hint, on unseen speakers.

The network decodes a plan given the hint (the :class:`RuleParser`'s reading); where the two
differ, the runtime keeps the network's plan only if its log-probability exceeds the hint's by a
margin (:class:`~dialnav.dialogue.neural.NeuralParserConfig`). The margin depends on how sure the
rule reading is (:mod:`dialnav.dialogue.rules_doubt`):

- a *sure* reading is never replaced (margin ``inf``). This is a design decision, not a fitted
  value: a single margin chosen on held-out generated speakers let the network replace sure
  readings of real and hand-written phrasing confidently and wrongly (model card, "gate");
- each kind of doubtful reading gets its own margin, chosen on a speaker fold held out from
  training (never the test fold): the value with the most exact plans on that fold's samples of
  that kind, the largest such value on ties (the rule reading is the safer default).
"""

from __future__ import annotations

import itertools
import json
import math
import random
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import load_corpus, write_atomic
from dialnav.dialogue.neural import NeuralParser
from dialnav.dialogue.protocol import truncate
from dialnav.dialogue.rules_doubt import Doubt

__all__ = ["best_margin", "calibrate_gate", "calibrate_model"]

Progress = Callable[[str, int, int], None]  # (phase, done, total)
Row = tuple[bool, bool, float]  # (network plan correct, hint correct, margin)


def best_margin(rows: Sequence[tuple[bool, bool, float]]) -> tuple[float, int]:
    """The margin with the most correct rows and that count.

    ``rows``: (network plan correct, hint correct, margin) per sample; a sample takes the
    network's plan where ``margin >= threshold``. Candidates are the midpoints between sorted
    margins, and ``inf`` (always the hint).
    """
    margins = sorted({m for _, _, m in rows if math.isfinite(m)})
    candidates = [math.inf, *((a + b) / 2 for a, b in itertools.pairwise(margins))]
    candidates += [margins[0] - 1.0] if margins else []

    def correct(threshold: float) -> int:
        return sum(net if m >= threshold else hint for net, hint, m in rows)

    best = max(candidates, key=lambda t: (correct(t), t))
    return best, correct(best)


def calibrate_gate(
    parser: NeuralParser, samples: Sequence[Sample], progress: Progress
) -> dict[str, Any]:
    """Choose the gate's margins on ``samples``: ``hint_margin`` (sure readings: ``None``, never)
    and ``doubt_margins`` (per :class:`Doubt` value; ``None``: never), with the counts they were
    chosen from. ``sure_best`` records what a fitted margin for sure readings would have been."""
    groups: dict[str, list[Row]] = {name: [] for name in [*(d.value for d in Doubt), "sure"]}
    for n, s in enumerate(samples, 1):
        text = truncate(s.text, parser.config.max_tokens)
        c = parser.candidates(s.plan_in, text)
        row = (c.plan == s.plan_out, c.hint == s.plan_out, c.margin)
        groups[c.doubt.value if c.doubt is not None else "sure"].append(row)
        progress("calibrate", n, len(samples))
    chosen = {name: best_margin(rows) for name, rows in groups.items()}
    rows = [r for g in groups.values() for r in g]
    doubtful = {d.value: _finite(chosen[d.value][0]) for d in Doubt}
    correct = sum(chosen[d.value][1] for d in Doubt) + sum(r[1] for r in groups["sure"])
    return {
        "hint_margin": None,
        "doubt_margins": doubtful,
        "samples": len(rows),
        "exact_with_gate": correct / max(len(rows), 1),
        "exact_network": sum(r[0] for r in rows) / max(len(rows), 1),
        "exact_hint": sum(r[1] for r in rows) / max(len(rows), 1),
        "groups": {
            name: {
                "samples": len(g),
                "differ": sum(math.isfinite(r[2]) for r in g),
                "exact_hint": sum(r[1] for r in g),
                "exact_network": sum(r[0] for r in g),
                "exact_with_margin": chosen[name][1],
            }
            for name, g in groups.items()
        },
        "sure_best": _finite(chosen["sure"][0]),
    }


def _finite(margin: float) -> float | None:
    """JSON has no infinity: ``None`` stands for never."""
    return margin if math.isfinite(margin) else None


def calibrate_model(
    corpus: Path, model: Path, fold: int, limit: int, progress: Progress, *, seed: int = 0
) -> dict[str, Any]:
    """Choose the gate of the artefact in ``model`` on ``limit`` random samples of ``fold`` of
    ``corpus`` (0: all of them) and store it in its ``parser.json``; returns the calibration."""
    samples = load_corpus(corpus, folds=[fold])
    random.Random(seed).shuffle(samples)
    result = calibrate_gate(NeuralParser.load(model), samples[: limit or None], progress)
    result["fold"] = fold
    meta = json.loads((model / "parser.json").read_text(encoding="utf-8"))
    meta["hint_margin"] = result["hint_margin"]
    meta["doubt_margins"] = result["doubt_margins"]
    meta["calibration"] = result
    write_atomic(model / "parser.json", (json.dumps(meta, indent=2) + "\n").encode())
    return result
