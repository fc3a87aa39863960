"""Categories (paper Table II) and follow-up questions (Table IV)."""

from __future__ import annotations

import pytest
from hypothesis import given
from tests.plan.strategies import plans

from dialnav.plan import COMPLETE_REPLY, Category, Plan, category, follow_up, question_category

CATEGORIES = [
    ("[?]", Category.EMPTY),
    ("[?, change-floor, ?]", Category.NEED_ELEVATOR),
    ("[?, change-floor, right, goal-L]", Category.NEED_ELEVATOR),
    ("[?, end, left, goal-R]", Category.NEED_FIRST),
    ("[?, end, right, ?]", Category.NEED_FIRST),  # first ? decides: start before end
    ("[?, goal-L]", Category.NEED_FIRST),
    ("[forward, int-R, right, ?]", Category.NEED_LAST),
    ("[forward, goal-L, change-floor, ?]", Category.NEED_LAST),
    ("[forward, end, left, ?, change-floor, right, goal-L]", Category.NEED_LAST),
    ("[forward, goal-L, change-floor, ?, int-L, left, goal-R]", Category.NEED_FIRST),
    ("[forward, goal-L, change-floor, ?, change-floor, left, goal-R]", Category.NEED_ELEVATOR),
    ("[turn-around, end, left, goal-R]", Category.COMPLETE),
    ("[forward, goal-L, change-floor, right, goal-L]", Category.COMPLETE),
]


@pytest.mark.parametrize(("text", "expected"), CATEGORIES)
def test_category(text: str, expected: Category) -> None:
    assert category(Plan.parse(text)) is expected


QUESTIONS = [
    ("[?]", "How do I get to room 210?"),
    ("[?, change-floor, ?]", "How do I get to the elevator from here?"),
    ("[?, end, left, goal-R]", "Which way do I start out going to get to the end of the hallway?"),
    ("[forward, end, right, ?]", "What do I do after turning right at the end of the hallway?"),
    ("[forward, int-R, right, ?]", "What do I do after turning right at the hallway on the right?"),
    ("[forward, int-L, forward, ?]", "What do I do after passing the hallway on the left?"),
    ("[forward, elbow, either, ?]", "What do I do after going around the corner?"),
    ("[turn-around, ?]", "What do I do after turning around?"),
    ("[forward, goal-L, change-floor, ?]", "What do I do after taking the elevator?"),
    ("[forward, goal-F]", COMPLETE_REPLY),
]


@pytest.mark.parametrize(("text", "question"), QUESTIONS)
def test_follow_up_names_what_is_understood(text: str, question: str) -> None:
    assert follow_up(Plan.parse(text), destination="room 210") == question


@given(plans())
def test_every_question_is_relevant_to_its_category(tokens: tuple[str, ...]) -> None:
    plan = Plan(tokens)
    assert question_category(follow_up(plan)) is category(plan)


def test_unrelated_question_has_no_category() -> None:
    assert question_category("Would you like some coffee?") is None
