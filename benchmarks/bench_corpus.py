"""Dialogue corpus generation speed (samples/s on one core), against generation without ASR noise.

The bar (issue 3): at least 5,000 samples/s for the full generator (noise channel on).
"""

from __future__ import annotations

import time

from benchmarks.common import report_ratio
from dialnav.data.dialogue import AsrChannel, CorpusConfig, generate

N = 20_000


def _rate(config: CorpusConfig, channel: AsrChannel) -> float:
    start = time.perf_counter()
    n = sum(1 for _ in generate(config, channel))
    return n / (time.perf_counter() - start)


def main() -> None:
    """Print samples/s of the full generator vs the baseline without the noise channel."""
    channel = AsrChannel.load()
    _rate(CorpusConfig(samples=1000, seed=99), channel)  # warm-up
    baseline = _rate(CorpusConfig(samples=N, seed=1, noise=False), channel)
    full = _rate(CorpusConfig(samples=N, seed=1), channel)
    report_ratio("corpus generation (ASR noise on)", full, baseline, "samples/s")
    verdict = "meets" if full >= 5000 else "MISSES"
    print(f"bar: >= 5,000 samples/s on one core -> {verdict} ({full:,.0f} samples/s)")


if __name__ == "__main__":
    main()
