"""The Plan type: parsing, printing and grammar validation (SPEC §2)."""

from __future__ import annotations

import json

import pytest
from hypothesis import given
from hypothesis import strategies as st
from tests.plan.strategies import plans

from dialnav.errors import PlanError
from dialnav.plan import ALL_CONCEPTS, MAX_PLAN_TEXT, Plan, validate

# Every concept of paper Table I, spelled as SPEC §2 fixes it.
TABLE_I = {
    "int-L",
    "int-R",
    "end",
    "elbow",
    "turn-around",
    "forward",
    "left",
    "right",
    "either",
    "goal-F",
    "goal-L",
    "goal-R",
    "?",
    "change-floor",
}


def test_concepts_are_table_one() -> None:
    assert set(ALL_CONCEPTS) == TABLE_I


VALID = [
    "[?]",
    "[forward, goal-F]",
    "[forward, int-R, right, ?]",
    "[turn-around, end, left, goal-R]",
    "[?, end, right, ?]",
    "[?, end, left, goal-R]",
    "[?, goal-L]",
    "[forward, int-L, forward, int-L, left, goal-F]",
    "[forward, goal-L, change-floor, right, goal-L]",
    "[?, change-floor, ?]",
    "[?, change-floor, right, goal-L]",
    "[forward, elbow, either, goal-R]",
    "[left, elbow, right, end, left, goal-L]",
    "[forward, end, right, turn-around, goal-F]",
]


@pytest.mark.parametrize("text", VALID)
def test_valid_plans_parse_and_print_back(text: str) -> None:
    plan = Plan.parse(text)
    assert str(plan) == text
    assert Plan.parse(json.dumps(plan.to_json())) == plan


INVALID = [
    # (text, position of the offending token, token named)
    ("[forward]", 0, "forward"),
    ("[goal-F]", 0, "goal-F"),
    ("[forward, int-L, right, goal-F]", 1, "int-L, right"),
    ("[forward, int-R, left, goal-F]", 1, "int-R, left"),
    ("[forward, end, forward, goal-F]", 1, "end, forward"),
    ("[forward, end, goal-F]", 1, "end"),
    ("[forward, left, goal-F]", 1, "left"),
    ("[forward, goal-L, goal-R]", 1, "goal-L"),
    ("[forward, end, left]", 2, "left"),
    ("[?, ?]", 0, "?"),
    ("[forward, ?, end, left, goal-R]", 1, "?"),
    ("[change-floor, forward, goal-F]", 0, "change-floor"),
    ("[forward, goal-F, change-floor]", 2, "change-floor"),
    ("[forward, goal-F, change-floor, change-floor, ?]", 3, "change-floor"),
    ("[either, goal-F]", 0, "either"),
    ("[forward, hallway, goal-F]", 1, "hallway"),
    ("[forward, , goal-F]", 1, ""),
]


@pytest.mark.parametrize(("text", "position", "token"), INVALID)
def test_invalid_plans_name_position_and_token(text: str, position: int, token: str) -> None:
    with pytest.raises(PlanError) as info:
        Plan.parse(text)
    assert info.value.position == position
    assert info.value.token == token
    assert f"position {position}" in str(info.value)


@pytest.mark.parametrize(
    "text",
    [
        "",
        "   ",
        "[]",
        "[forward, goal-F",
        "forward, goal-F]",
        "[[forward, goal-F]]",
        '["forward", 3]',
    ],
)
def test_malformed_text_raises_plan_error(text: str) -> None:
    with pytest.raises(PlanError):
        Plan.parse(text)


def test_oversized_text_is_refused_without_scanning_it() -> None:
    with pytest.raises(PlanError, match="at most"):
        Plan.parse("[" + "forward, " * MAX_PLAN_TEXT + "goal-F]")


def test_undecodable_text_is_refused() -> None:
    with pytest.raises(PlanError, match="UTF-8"):
        Plan.parse("[forward, goal-F\udcff]")


def test_plan_properties() -> None:
    plan = Plan.parse("[forward, goal-L, change-floor, right, goal-R]")
    assert plan.is_complete
    assert plan.goal == "goal-R"
    assert [s.tokens for s in plan.segments] == [("forward", "goal-L"), ("right", "goal-R")]
    assert Plan.unknown().first_unknown() == 0
    assert Plan.parse("[forward, end, left, ?]").goal is None


@given(plans())
def test_round_trip_of_random_valid_plans(tokens: tuple[str, ...]) -> None:
    plan = Plan(tokens)
    assert Plan.parse(str(plan)) == plan
    assert Plan.parse(json.dumps(plan.to_json())) == plan


@given(plans(), st.data())
def test_corrupting_one_token_raises_or_stays_valid(
    tokens: tuple[str, ...], data: st.DataObject
) -> None:
    i = data.draw(st.integers(0, len(tokens) - 1))
    replacement = data.draw(st.sampled_from(sorted(ALL_CONCEPTS)))
    corrupted = (*tokens[:i], replacement, *tokens[i + 1 :])
    try:
        validate(corrupted)
    except PlanError as err:
        assert err.position is not None
        assert 0 <= err.position < len(corrupted)
    else:
        assert Plan(corrupted).tokens == corrupted


@given(st.lists(st.sampled_from(sorted(ALL_CONCEPTS)), min_size=1, max_size=12))
def test_any_token_sequence_validates_or_names_a_position(tokens: list[str]) -> None:
    try:
        validate(tokens)
    except PlanError as err:
        assert err.position is not None
        assert 0 <= err.position < len(tokens)
