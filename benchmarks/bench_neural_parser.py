"""NeuralParser latency per dialogue turn on one core (the bar: p95 ≤ 50 ms), vs RuleParser.

The neural parser runs the rule parser too (its hint), so its time includes the rule parser's.
Where the rule reading is sure the gate keeps it without running the network, so the gated times
depend on how many turns are doubtful; the worst case, the network on every turn, is timed too.

Turns are the hand-written set's (plan_in, text) pairs, plus the real dev set when it is beside the
checkout. The baseline, run in the same process, is RuleParser on the same turns. Needs the
shipped weights (``src/dialnav/assets/models/parser/``) or ``DIALNAV_PARSER_MODEL=folder``.
"""

from __future__ import annotations

import os
import statistics
import time
from dataclasses import replace
from pathlib import Path

from benchmarks.bench_parser import _turns
from benchmarks.common import report_ratio
from dialnav.dialogue import Parser, RuleParser
from dialnav.dialogue.neural import NeuralParser
from dialnav.errors import ModelError
from dialnav.plan import Plan


def _times_ms(parser: Parser, turns: list[tuple[Plan, str]], rounds: int) -> list[float]:
    """Per turn, the fastest of ``rounds`` parses (on a shared machine the minimum is stable)."""
    out = []
    for plan, text in turns:
        best = float("inf")
        for _ in range(rounds):
            start = time.perf_counter()
            parser.parse(plan, text)
            best = min(best, time.perf_counter() - start)
        out.append(1000 * best)
    return sorted(out)


def _single_pass_ms(parser: Parser, turns: list[tuple[Plan, str]]) -> list[float]:
    """Every turn parsed once, as a dialogue does (no best-of: the p95 a user would see)."""
    out = []
    for plan, text in turns:
        start = time.perf_counter()
        parser.parse(plan, text)
        out.append(1000 * (time.perf_counter() - start))
    return sorted(out)


def main() -> None:
    folder = os.environ.get("DIALNAV_PARSER_MODEL")
    try:
        neural = NeuralParser.load(Path(folder) if folder else None)  # one thread by default
    except ModelError as err:
        print(f"skipped: {err}")
        return
    turns = _turns()
    print(f"{len(turns)} turns; onnxruntime on 1 thread")
    rule_ms = _times_ms(RuleParser(), turns, 3)
    neural_ms = _times_ms(neural, turns, 3)
    for name, ms in (("RuleParser", rule_ms), ("NeuralParser", neural_ms)):
        p50, p95 = statistics.median(ms), ms[int(0.95 * (len(ms) - 1))]
        print(f"{name}.parse per turn (best of 3): p50 {p50:.2f} ms, p95 {p95:.2f} ms")
    once = _single_pass_ms(neural, turns)
    print(
        f"NeuralParser.parse per turn (each once): p50 {statistics.median(once):.2f} ms, "
        f"p95 {once[int(0.95 * (len(once) - 1))]:.2f} ms, max {once[-1]:.2f} ms"
    )
    doubtful = sum(neural.rules.judge(plan, text)[1] is not None for plan, text in turns)
    print(f"{doubtful} of {len(turns)} turns have a doubtful rule reading (the network runs)")
    ungated = NeuralParser.load(
        Path(folder) if folder else None, replace(neural.config, hint_margin=0.0, doubt_margins=())
    )
    every = _single_pass_ms(ungated, turns)
    print(
        f"NeuralParser.parse, network on every turn (each once): p50 {statistics.median(every):.2f}"
        f" ms, p95 {every[int(0.95 * (len(every) - 1))]:.2f} ms, max {every[-1]:.2f} ms"
    )
    report_ratio(  # the baseline is RuleParser on the same turns
        "NeuralParser.parse",
        1000 / statistics.mean(neural_ms),
        1000 / statistics.mean(rule_ms),
        "turns/s",
    )
    print("bar: NeuralParser p95 ≤ 50 ms per turn on one core")


if __name__ == "__main__":
    main()
