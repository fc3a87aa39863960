"""Choosing the neural parser's hint margin from held-out scores."""

from __future__ import annotations

import math

import pytest

from dialnav.data.dialogue.sample import Sample
from dialnav.dialogue.neural import Candidates, NeuralParserConfig
from dialnav.dialogue.rules_doubt import Doubt
from dialnav.plan import Plan
from dialnav.train.parser_gate import best_margin, calibrate_gate


@pytest.mark.parametrize(
    ("rows", "want", "correct"),
    [
        # the network is right where it is sure (margin 5), wrong where it hesitates (margin 1)
        ([(True, False, 5.0), (False, True, 1.0), (True, True, math.inf)], 3.0, 3),
        # the network is never right where they differ: always keep the hint
        ([(False, True, 5.0), (False, True, 1.0)], math.inf, 2),
        # the network is always right: a margin below every difference
        ([(True, False, 5.0), (True, False, 1.0)], 0.0, 2),
        # nothing differs: the hint (= the plan) either way
        ([(True, True, math.inf), (False, False, math.inf)], math.inf, 1),
    ],
)
def test_best_margin(rows: list[tuple[bool, bool, float]], want: float, correct: int) -> None:
    margin, got = best_margin(rows)
    assert got == correct
    assert margin == want


def test_ties_keep_the_larger_margin() -> None:
    # one fix and one break: 1 of 2 either way, so the hint (inf) wins the tie
    assert best_margin([(True, False, 2.0), (False, True, 3.0)])[0] == math.inf


class _Weigher:
    """Stands in for NeuralParser.candidates: a fixed (plan, hint, margin, doubt) per text."""

    def __init__(self, table: dict[str, Candidates]) -> None:
        self.table = table
        self.config = NeuralParserConfig()

    def candidates(self, plan_in: Plan, text: str) -> Candidates:
        return self.table[text]


def _sample(n: int, text: str, gold: str) -> Sample:
    return Sample.make(f"s{n}", "spk", 3, Plan.unknown(), text, Plan.parse(gold), "generated")


def test_calibrate_gate_chooses_a_margin_per_doubt_and_never_replaces_sure_readings() -> None:
    right, left = Plan.parse("[right, ?]"), Plan.parse("[left, ?]")
    table = {
        # opening-right: the network is right where they differ (margins 1 and 2)
        "a": Candidates(left, right, 1.0, Doubt.OPENING_RIGHT),
        "b": Candidates(left, right, 2.0, Doubt.OPENING_RIGHT),
        # correction: the network is wrong where they differ: never
        "c": Candidates(left, right, 4.0, Doubt.CORRECTION),
        # sure: the network would win at margin 5, but sure readings are never replaced
        "d": Candidates(left, right, 5.0, None),
        "e": Candidates(right, right, math.inf, None),
    }
    gold = {
        "a": "[left, ?]",
        "b": "[left, ?]",
        "c": "[right, ?]",
        "d": "[left, ?]",
        "e": "[right, ?]",
    }
    samples = [_sample(n, t, g) for n, (t, g) in enumerate(gold.items())]
    seen: list[int] = []
    result = calibrate_gate(_Weigher(table), samples, lambda _p, done, _t: seen.append(done))  # type: ignore[arg-type]
    assert result["hint_margin"] is None
    assert result["doubt_margins"] == {
        "opening-right": 0.0, "correction": None, "bare-right": None, "no-change": None
    }  # fmt: skip
    assert result["sure_best"] == 4.0  # recorded, not used
    assert result["groups"]["opening-right"] == {
        "samples": 2, "differ": 2, "exact_hint": 0, "exact_network": 2, "exact_with_margin": 2
    }  # fmt: skip
    assert result["exact_with_gate"] == pytest.approx(4 / 5)  # all but the sure "d"
    assert seen == [1, 2, 3, 4, 5]
