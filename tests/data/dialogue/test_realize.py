"""Speakers and the realiser: fold-disjoint phrasing, counting, corrections, located starts."""

from __future__ import annotations

import random
import re
from dataclasses import replace

from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.data.dialogue.plans import Leg, legs_tokens, sample_route
from dialnav.data.dialogue.pools import N_FOLDS
from dialnav.data.dialogue.realize import Talk
from dialnav.data.dialogue.route_phrases import ROUTE
from dialnav.data.dialogue.speakers import SPEAKER_NAMES, make_speaker, make_speakers
from dialnav.data.dialogue.talk_phrases import TALK
from dialnav.plan import Plan

_SIDE = re.compile(r"\b(left|right)\b")


def test_rare_phrasings_of_different_folds_are_disjoint() -> None:
    for name, pool in {**ROUTE, **TALK}.items():
        for f in range(N_FOLDS):
            for g in range(f + 1, N_FOLDS):
                common = set(pool.for_fold(f)) & set(pool.for_fold(g))
                assert common == set(pool.shared), name


def test_speakers_use_only_their_folds_phrasings() -> None:
    for spk in make_speakers():
        assert spk.fold == SPEAKER_NAMES.index(spk.name) % N_FOLDS
        for slot, mine in spk.slots.items():
            pool = ROUTE.get(slot) or TALK[slot]
            assert set(mine.variants) <= set(pool.for_fold(spk.fold)), (spk.name, slot)


def test_speakers_are_distinct_and_stable() -> None:
    styles = {tuple(s.variants for s in spk.slots.values()) for spk in make_speakers()}
    assert len(styles) == len(SPEAKER_NAMES) >= 40
    assert make_speaker(7) == make_speaker(7)
    assert len({spk.archetype for spk in make_speakers()}) >= 8


def _talk(seed: int, **habits: float) -> Talk:
    spk = replace(make_speaker(seed % len(SPEAKER_NAMES)), fix=0.0, modal=0.0, **habits)
    return Talk(spk, random.Random(seed), "room 214")


def test_second_left_is_said_with_an_ordinal_by_a_counting_speaker() -> None:
    steps = (("int-L", "forward"), ("int-L", "left"))
    for seed in range(30):
        clauses = _talk(seed, count=1.0).steps(steps)
        assert len(clauses) == 1
        assert "second" in clauses[0]
        assert _SIDE.findall(clauses[0])[-1] == "left"


def test_passing_then_turning_without_counting_says_next_not_first() -> None:
    steps = (("int-R", "forward"), ("int-R", "right"))
    for seed in range(60):
        clauses = _talk(seed, count=0.0).steps(steps)
        assert len(clauses) == 2
        assert "first" not in clauses[1], clauses


def test_self_corrections_end_on_the_meant_side() -> None:
    for seed in range(80):
        talk = _talk(seed)
        talk.spk = replace(talk.spk, fix=1.0)
        side = "left" if seed % 2 else "right"
        clause = talk.sided("end-turn", side)
        sides = _SIDE.findall(clause)
        assert sides[-1] == side, clause
        assert len(sides) >= 2, clause


def test_need_first_clauses_name_a_place_not_a_start() -> None:
    movement = ("go ", "walk", "head ", "keep ", "follow this", "start", "proceed", "continue")
    for seed in range(200):
        rng = random.Random(seed)
        leg = next(g for g in (sample_route(rng)[0] for _ in range(50)) if g.steps)
        if leg.steps[0] == ("turn-around",):
            continue
        talk = _talk(seed, hedge=0.0)
        first = talk.leg(replace(leg, start="?"), elevator=False)[0]
        for lead in talk.spk.slots["blind-start"].variants:
            first = first.removeprefix(lead.format(hall=talk.spk.halls[0][0]) + " ")
        assert not first.startswith(movement), first


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 10_000), st.integers(0, len(SPEAKER_NAMES) - 1))
def test_any_route_realises_to_clean_text(seed: int, who: int) -> None:
    rng = random.Random(seed)
    legs = sample_route(rng)
    Plan(legs_tokens(legs))  # valid
    talk = Talk(make_speaker(who), rng, "the physics office")
    for i, leg in enumerate(legs):
        for clause in talk.leg(leg, elevator=i < len(legs) - 1):
            assert clause.strip()
            assert not set(clause) & set("{}!\x00"), clause


def test_leg_tokens_of_unknown_leg_is_single_unknown() -> None:
    assert Leg("?", (), "?").tokens == ("?",)
    assert legs_tokens([Leg("?", (), "?"), Leg("left", (), "goal-R")]) == (
        "?",
        "change-floor",
        "left",
        "goal-R",
    )
