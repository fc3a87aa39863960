"""RuleParser latency per dialogue turn (the bar: ≤ 1 ms) and a full DialogueManager turn.

Turns are the hand-written set's (plan_in, text) pairs, plus the real dev set when it is beside the
checkout. The baseline, run in the same process, is the floor any parser pays: split the text into
words and ask the plan's follow-up question.
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path

from benchmarks.common import per_second, report_ratio
from dialnav.dialogue import DialogueManager, RuleParser
from dialnav.plan import Plan, follow_up

ROOT = Path(__file__).resolve().parents[1]
SETS = (ROOT / "eval_sets/handwritten-v0.jsonl", ROOT / "../shared/data/real_directions_dev.jsonl")


def _turns() -> list[tuple[Plan, str]]:
    turns: list[tuple[Plan, str]] = []
    for path in SETS:
        if path.is_file():
            for line in path.read_text(encoding="utf-8").splitlines():
                row = json.loads(line)
                turns.append((Plan.of(row["plan_in"]), row["text"]))
    return turns


def _best_ms(parser: RuleParser, plan: Plan, text: str, rounds: int) -> float:
    """Fastest of ``rounds`` parses, in ms (on a shared machine the minimum is the stable one)."""
    best = float("inf")
    for _ in range(rounds):
        start = time.perf_counter()
        parser.parse(plan, text)
        best = min(best, time.perf_counter() - start)
    return 1000 * best


def _percentiles_ms(
    parser: RuleParser, turns: list[tuple[Plan, str]], rounds: int = 7
) -> tuple[float, float, float]:
    ms = sorted(_best_ms(parser, plan, text, rounds) for plan, text in turns)
    return statistics.median(ms), ms[int(0.95 * (len(ms) - 1))], ms[-1]


def main() -> None:
    turns = _turns()
    parser = RuleParser()
    words = sum(len(t.split()) for _, t in turns) / len(turns)
    print(f"{len(turns)} turns, {words:.1f} words on average")

    def baseline() -> None:
        for plan, text in turns:
            text.split()
            follow_up(plan)

    def rule() -> None:
        for plan, text in turns:
            parser.parse(plan, text)

    def manager() -> None:
        for _, text in turns:
            DialogueManager(parser, "room 210").reply(text)

    base = per_second(baseline) * len(turns)
    report_ratio("RuleParser.parse", per_second(rule) * len(turns), base, "turns/s")
    report_ratio("DialogueManager.reply", per_second(manager) * len(turns), base, "turns/s")
    p50, p95, worst = _percentiles_ms(parser, turns)
    print(f"RuleParser.parse per turn (best of 7): p50 {p50:.3f} ms, p95 {p95:.3f} ms, ", end="")
    print(f"max {worst:.3f} ms (bar: 1 ms)")
    long_text = " ".join(text for _, text in turns)  # far past the 200-token cap
    ms = _best_ms(parser, Plan.unknown(), long_text, 7)
    print(f"a {len(long_text):,}-character transcript (read up to 200 tokens): {ms:.3f} ms")


if __name__ == "__main__":
    main()
