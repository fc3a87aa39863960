"""Merging an answer into the current plan (paper §IV-B follow-on rule)."""

from __future__ import annotations

import pytest
from hypothesis import given
from tests.plan.strategies import plans

from dialnav.plan import Plan, merge

MERGES = [
    (
        "[forward, end, right, ?]",
        "[?, int-L, left, goal-R]",
        "[forward, end, right, int-L, left, goal-R]",
    ),
    ("[?, end, left, goal-R]", "[turn-around, ?]", "[turn-around, end, left, goal-R]"),
    ("[?]", "[forward, int-R, right, ?]", "[forward, int-R, right, ?]"),
    ("[forward, end, right, ?]", "[forward, goal-L]", "[forward, end, right, goal-L]"),
    ("[forward, end, right, ?]", "[left, goal-F]", "[forward, end, right, int-L, left, goal-F]"),
    ("[forward, end, right, ?]", "[?]", "[forward, end, right, ?]"),
    ("[?, end, left, goal-R]", "[?, int-R, right, ?]", "[?, int-R, right, end, left, goal-R]"),
    (
        "[?, change-floor, right, goal-L]",
        "[left, goal-R]",
        "[left, goal-R, change-floor, right, goal-L]",
    ),
    (
        "[?, change-floor, ?]",
        "[left, goal-R, change-floor, right, goal-L]",
        "[left, goal-R, change-floor, right, goal-L]",
    ),
    (
        "[forward, goal-L, change-floor, ?]",
        "[right, goal-L]",
        "[forward, goal-L, change-floor, right, goal-L]",
    ),
    ("[forward, int-R, right, ?]", "[?, end, left, ?]", "[forward, int-R, right, end, left, ?]"),
    ("[forward, goal-F]", "[left, goal-L]", "[forward, goal-F]"),
]


@pytest.mark.parametrize(("current", "answer", "expected"), MERGES)
def test_merge(current: str, answer: str, expected: str) -> None:
    assert str(merge(Plan.parse(current), Plan.parse(answer))) == expected


@given(plans(), plans())
def test_merge_is_always_valid_and_keeps_known_prefix(
    current: tuple[str, ...], answer: tuple[str, ...]
) -> None:
    cur = Plan(current)
    merged = merge(cur, Plan(answer))  # Plan() validates: an invalid result would raise
    hole = cur.first_unknown()
    if hole is None:
        assert merged == cur
    else:
        assert merged.tokens[:hole] == cur.tokens[:hole]
