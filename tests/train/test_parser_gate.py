"""Choosing the neural parser's hint margin from held-out scores."""

from __future__ import annotations

import math

import pytest

from dialnav.train.parser_gate import best_margin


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
