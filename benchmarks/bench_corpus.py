"""Dialogue corpus generation speed (samples/s on one core), against generation without ASR noise.

The bar (issue 3): at least 5,000 samples/s for the full generator (noise channel on).
"""

from __future__ import annotations

import time

from benchmarks.common import report_ratio
from dialnav.data.dialogue import AsrChannel, CorpusConfig, generate

N = 20_000


def _rate(config: CorpusConfig, channel: AsrChannel) -> tuple[float, float]:
    """(samples per CPU second of this process, samples per wall-clock second).

    CPU time is what "on one core" means on a shared machine; wall time is printed beside it.
    """
    wall, cpu = time.perf_counter(), time.process_time()
    n = sum(1 for _ in generate(config, channel))
    return n / (time.process_time() - cpu), n / (time.perf_counter() - wall)


def main() -> None:
    """Print samples/s of the full generator vs the baseline without the noise channel."""
    channel = AsrChannel.load()
    _rate(CorpusConfig(samples=1000, seed=99), channel)  # warm-up
    baseline, baseline_wall = _rate(CorpusConfig(samples=N, seed=1, noise=False), channel)
    full, full_wall = _rate(CorpusConfig(samples=N, seed=1), channel)
    report_ratio("corpus generation, ASR noise on (per CPU s)", full, baseline, "samples/s")
    report_ratio(
        "corpus generation, ASR noise on (per wall s)", full_wall, baseline_wall, "samples/s"
    )
    verdict = "meets" if full >= 5000 else "MISSES"
    print(f"bar: >= 5,000 samples/s on one core -> {verdict} ({full:,.0f} samples per CPU second)")


if __name__ == "__main__":
    main()
