from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.data.dialogue import make_speakers
from dialnav.dialogue import DialogueManager, RuleParser
from dialnav.errors import ConfigError
from dialnav.eval.trials.person import (
    HELD_OUT_FOLD,
    HELD_OUT_SPEAKERS,
    PersonSpec,
    SimulatedPerson,
    believed_plan,
)
from dialnav.plan import COMPLETE_REPLY, Plan, follow_up

PLANS = (
    "[forward, end, left, goal-R]",
    "[turn-around, int-R, right, goal-L]",
    "[forward, elbow, left, goal-F]",
    "[forward, int-L, left, end, right, goal-R]",
)


def talk(person: SimulatedPerson, destination: str = "room 210") -> DialogueManager:
    manager = DialogueManager(RuleParser(), destination=destination)
    said = manager.opening()
    while not manager.done:
        said = manager.reply(person.reply(said)).say
    return manager


def test_held_out_speakers_are_fold_4_only():
    speakers = make_speakers(list(HELD_OUT_SPEAKERS))
    assert len(speakers) == 10
    assert {s.fold for s in speakers} == {HELD_OUT_FOLD} == {4}


@pytest.mark.parametrize(
    ("knows", "stop_after", "first"),
    [
        ("all", 0, "[forward, int-L, left, end, right, goal-R]"),
        ("no-start", 0, "[?, int-L, left, end, right, goal-R]"),
        ("stops-early", 0, "[forward, ?]"),
        ("stops-early", 1, "[forward, int-L, left, ?]"),
        ("stops-early", 5, "[forward, int-L, left, end, right, ?]"),
    ],
)
def test_what_the_person_says_first(knows: str, stop_after: int, first: str):
    plan = Plan.parse(PLANS[3])
    person = SimulatedPerson(plan, PersonSpec("eli", 1, knows=knows, stop_after=stop_after))
    assert person.first_plan == Plan.parse(first)


def test_stopping_early_never_splits_a_count_from_its_turn():
    plan = Plan.parse("[forward, int-L, forward, int-L, left, end, right, goal-F]")
    person = SimulatedPerson(plan, PersonSpec("jon", 2, knows="stops-early", stop_after=1))
    assert person.first_plan == Plan.parse("[forward, int-L, forward, int-L, left, ?]")


def test_complete_person_round_trip_through_the_rule_parser():
    """A person who knows the whole way gets the robot to the true plan in most dialogues."""
    hits = total = 0
    for text, speaker, seed in itertools.product(PLANS, HELD_OUT_SPEAKERS, range(3)):
        plan = Plan.parse(text)
        hits += talk(SimulatedPerson(plan, PersonSpec(speaker, seed))).plan == plan
        total += 1
    assert hits / total >= 0.8, f"{hits}/{total}"


@pytest.mark.parametrize("knows", ["no-start", "stops-early"])
def test_partial_person_answers_the_follow_up_until_the_plan_is_true(knows: str):
    hits = asked = total = 0
    for text, speaker in itertools.product(PLANS[:2] + PLANS[3:], HELD_OUT_SPEAKERS):
        plan = Plan.parse(text)
        person = SimulatedPerson(plan, PersonSpec(speaker, 7, knows=knows, stop_after=0))
        manager = talk(person)
        asked += len(person.said) > 1
        hits += manager.plan == plan
        total += 1
    assert asked / total >= 0.6  # the robot had to ask
    assert hits / total >= 0.7, f"{hits}/{total}"


@pytest.mark.parametrize(
    "current",
    ["[forward, ?]", "[forward, int-L, left, ?]", "[forward, int-L, left, end, right, ?]"],
)
def test_need_last_answer_is_the_rest_after_what_the_robot_names(current: str):
    plan, known = Plan.parse(PLANS[3]), Plan.parse(current)
    question = follow_up(known, "room 210")
    hits = 0
    for seed in range(20):
        person = SimulatedPerson(plan, PersonSpec("tia", seed, knows="stops-early"))
        hits += RuleParser().parse(known, person.reply(question) or "").plan == plan
    assert hits >= 12, hits


def test_need_first_answer_gives_the_start():
    plan = Plan.parse("[turn-around, end, left, goal-R]")
    current = Plan.parse("[?, end, left, goal-R]")
    question = follow_up(current, "room 210")
    hits = 0
    for seed in range(20):
        person = SimulatedPerson(plan, PersonSpec("zed", seed, knows="no-start"))
        hits += RuleParser().parse(current, person.reply(question) or "").plan == plan
    assert hits >= 14


def test_replies_follow_the_question_category():
    person = SimulatedPerson(Plan.parse(PLANS[0]), PersonSpec("ned", 3), "the lab")
    assert person.reply(COMPLETE_REPLY) is None
    assert person.reply("I'll go with what I have: go straight, and stop there.") is None
    again = person.reply("I didn't hear anything. How do I get to the lab?")
    assert again
    assert RuleParser().read(again) == Plan.parse(PLANS[0]) or "left" in again
    assert person.said == [None, None, again]


def test_a_question_after_a_destination_with_a_full_stop_is_still_found():
    person = SimulatedPerson(Plan.parse(PLANS[0]), PersonSpec("ida", 3))
    assert person.reply("How do I get to Dr. Park's lab?")


def test_the_same_spec_says_the_same_words():
    plan = Plan.parse(PLANS[3])
    spec = PersonSpec("oto", 11, knows="stops-early", speech=True)
    a, b = SimulatedPerson(plan, spec), SimulatedPerson(plan, spec)
    for q in ("How do I get to the room?", "What do I do after going straight?"):
        assert a.reply(q) == b.reply(q)
    c = SimulatedPerson(plan, PersonSpec("oto", 12, knows="stops-early", speech=True))
    assert c.reply("How do I get to the room?") != a.said[0]


@pytest.mark.parametrize(
    ("plan", "index", "believed"),
    [
        ("[forward, end, left, goal-R]", 2, "[forward, end, right, goal-R]"),
        ("[forward, int-L, left, goal-R]", 2, "[forward, int-R, right, goal-R]"),
        ("[left, elbow, right, goal-F]", 0, "[right, elbow, right, goal-F]"),
        ("[forward, end, left, goal-R]", 3, "[forward, end, left, goal-L]"),
        ("[forward, end, left, goal-R]", None, "[forward, end, left, goal-R]"),
    ],
)
def test_a_mistaken_person_has_one_direction_flipped(plan: str, index: int | None, believed: str):
    assert believed_plan(Plan.parse(plan), index) == Plan.parse(believed)
    person = SimulatedPerson(Plan.parse(plan), PersonSpec("dot", 1, mistake=index))
    assert person.plan == Plan.parse(plan)
    assert person.first_plan == Plan.parse(believed)


@pytest.mark.parametrize(
    "kwargs",
    [{"speaker": "nobody"}, {"knows": "everything"}, {"stop_after": -1}],
)
def test_bad_person_specs_are_config_errors(kwargs: dict[str, object]):
    args: dict[str, object] = {"speaker": "eli", "seed": 0, **kwargs}
    with pytest.raises(ConfigError):
        PersonSpec(**args)  # type: ignore[arg-type]


def test_bad_mistake_index_and_bad_plans_are_config_errors():
    with pytest.raises(ConfigError, match="not a left/right"):
        believed_plan(Plan.parse("[forward, end, left, goal-F]"), 1)
    with pytest.raises(ConfigError, match="complete"):
        SimulatedPerson(Plan.parse("[forward, ?]"), PersonSpec("eli", 0))


_STEPS = st.sampled_from(
    [
        ("int-L", "left"),
        ("int-R", "right"),
        ("int-L", "forward"),
        ("end", "left"),
        ("elbow", "right"),
    ]
)


@settings(max_examples=60, deadline=None)
@given(
    start=st.sampled_from(["forward", "turn-around", "left", "right"]),
    steps=st.lists(_STEPS, max_size=5),
    goal=st.sampled_from(["goal-F", "goal-L", "goal-R"]),
    knows=st.sampled_from(["all", "no-start", "stops-early"]),
    seed=st.integers(0, 10_000),
)
def test_any_plan_can_be_told(start, steps, goal, knows, seed):
    plan = Plan((start, *(t for s in steps for t in s), goal))
    person = SimulatedPerson(plan, PersonSpec("yas", seed, knows=knows, stop_after=1))
    first = person.reply("How do I get to the room?")
    assert first
    assert first.strip()
    for question in (
        follow_up(Plan((start, "?")), "the room"),
        follow_up(Plan(("?", *plan.tokens[1:])), "the room"),
    ):
        assert person.reply(question)


def test_the_person_knows_the_true_route_of_the_building(tee):
    import math

    from dialnav.types import Pose2D

    start = Pose2D(15.0, 6.0, math.pi / 2)
    person = SimulatedPerson.for_route(tee.graph, start, (6.0, 15.6), PersonSpec("eli", 0))
    assert person.plan == Plan.parse("[forward, end, left, goal-R]")
