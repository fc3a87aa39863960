"""Calibrate how far the neural parser trusts its rule-parser hint, on speakers it never saw.

The network decodes a plan given the hint; where the two differ, the runtime keeps the
network's plan only if its log-probability exceeds the hint's by ``hint_margin`` nats
(:class:`~dialnav.dialogue.neural.NeuralParserConfig`). A network fits its training speakers
better than it judges new ones, so the margin is chosen on a speaker fold held out from its
training (never the final test fold): the value with the most exact plans there, the largest
such value on ties (the rule parser's reading is the safer default).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import Any

from dialnav.data.dialogue.sample import Sample
from dialnav.dialogue.neural import NeuralParser
from dialnav.dialogue.protocol import truncate

__all__ = ["best_margin", "calibrate_margin"]

Progress = Callable[[str, int, int], None]  # (phase, done, total)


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


def calibrate_margin(
    parser: NeuralParser, samples: Sequence[Sample], progress: Progress
) -> dict[str, Any]:
    """Choose ``hint_margin`` on ``samples``; returns it with the scores it was chosen from."""
    rows: list[tuple[bool, bool, float]] = []
    for n, s in enumerate(samples, 1):
        text = truncate(s.text, parser.config.max_tokens)
        plan, hint, margin = parser.candidates(s.plan_in, text)
        rows.append((plan == s.plan_out, hint == s.plan_out, margin))
        progress("calibrate", n, len(samples))
    margin, correct = best_margin(rows)
    return {
        "hint_margin": margin,
        "samples": len(rows),
        "exact_with_margin": correct / max(len(rows), 1),
        "exact_network": sum(r[0] for r in rows) / max(len(rows), 1),
        "exact_hint": sum(r[1] for r in rows) / max(len(rows), 1),
        "differ": sum(math.isfinite(r[2]) for r in rows),
    }
