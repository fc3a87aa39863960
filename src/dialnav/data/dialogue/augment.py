"""First-turn samples (current plan ``[?]``): natural ones and the paper's augmentation (Table II).

- ``generated``: a random route as a speaker knows it (sometimes only part of it, sometimes only
  "take the elevator to three", sometimes not at all);
- ``augmented:empty``: random sentences, small talk, "I don't know" → ``[?]``;
- ``augmented:need-first``: the start phrase removed, the first step said with its place;
- ``augmented:need-last``: the ending cut off, the tail ``?``;
- ``augmented:need-elevator``: the way to the elevator unknown.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import replace

from dialnav.data.dialogue.compose import compose
from dialnav.data.dialogue.names import floor_name
from dialnav.data.dialogue.offtopic import empty_utterance
from dialnav.data.dialogue.plans import Leg, legs_tokens, sample_route
from dialnav.data.dialogue.realize import Talk
from dialnav.plan import UNKNOWN

__all__ = ["FIRST_TURN", "Turn", "say_route", "truncate"]

# (plan_in tokens, clean text, plan_out tokens, source)
Turn = tuple[tuple[str, ...], str, tuple[str, ...], str]
UNKNOWN_LEG = Leg(UNKNOWN, (), UNKNOWN)
EMPTY_IN = (UNKNOWN,)


def _ride(talk: Talk, slot: str) -> str:
    rng = talk.rng
    here, there = rng.sample(range(7), 2) if rng.random() < 0.1 else rng.sample(range(1, 6), 2)
    return talk.say(
        slot, ud="up" if there > here else "down", floor=floor_name(talk.spk.floor_style, there)
    )


def say_route(talk: Talk, legs: tuple[Leg, ...], *, lead: str = "", tail_p: float = 0.6) -> str:
    """The utterance of ``legs`` (unknown parts left unsaid; a partial end may be admitted)."""
    rng = talk.rng
    clauses: list[str] = []
    for i, leg in enumerate(legs):
        last = i == len(legs) - 1
        if leg.tokens == EMPTY_IN:
            if i == 0:
                clauses.append(_ride(talk, "ride-blind"))
            continue
        said = talk.leg(leg, elevator=not last, first_leg=i == 0)
        if i and said:
            said[0] = f"{talk.say('off-elevator')}, {said[0]}"
        clauses.extend(said)
        if not last:
            clauses.append(_ride(talk, "ride"))
    partial = legs[-1].goal == UNKNOWN
    tail = talk.say("partial") if partial and rng.random() < tail_p else ""
    return compose(talk, clauses, lead=lead, tail=tail, closer=not partial)


def truncate(rng: random.Random, leg: Leg) -> Leg:
    """The leg with its end cut off after a random step (its tail ``?``); something stays known."""
    lo = 1 if leg.start == UNKNOWN else 0
    k = rng.randint(lo, len(leg.steps)) if len(leg.steps) >= lo else lo
    return Leg(leg.start, leg.steps[:k], UNKNOWN)


def _multi(rng: random.Random) -> list[Leg]:
    while True:
        legs = sample_route(rng)
        if len(legs) > 1:
            return legs


def generated(talk: Talk) -> Turn:
    """A route as this speaker knows it."""
    rng, spk = talk.rng, talk.spk
    legs = sample_route(rng)
    if rng.random() < 0.03:
        return EMPTY_IN, empty_utterance(talk)[0], EMPTY_IN, "generated"
    if len(legs) > 1 and rng.random() < 0.55:
        legs[0] = UNKNOWN_LEG
    elif legs[0].steps and legs[0].steps[0] != ("turn-around",) and rng.random() < 0.04:
        legs[0] = replace(legs[0], start=UNKNOWN)  # the speaker can't tell which way to set off
    if rng.random() < spk.partial:
        if len(legs) > 1 and rng.random() < 0.4:
            legs[-1] = UNKNOWN_LEG
        elif legs[-1].start != UNKNOWN or legs[-1].steps:
            legs[-1] = truncate(rng, legs[-1])
    route = tuple(legs)
    return EMPTY_IN, say_route(talk, route), legs_tokens(route), "generated"


def aug_empty(talk: Talk) -> Turn:
    """Nothing usable: ``[?]``."""
    return EMPTY_IN, empty_utterance(talk)[0], EMPTY_IN, "augmented:empty"


def aug_need_first(talk: Talk) -> Turn:
    """The start left unsaid; the first step names its place."""
    rng = talk.rng
    for _ in range(20):
        legs = sample_route(rng)
        i = len(legs) - 1 if len(legs) > 1 and rng.random() < 0.3 else 0
        leg = legs[i]
        if leg.steps and leg.steps[0] != ("turn-around",):
            legs[i] = replace(leg, start=UNKNOWN)
            if i == len(legs) - 1 and len(leg.steps) > 1 and rng.random() < 0.2:
                legs[i] = Leg(UNKNOWN, leg.steps[: rng.randint(1, len(leg.steps) - 1)], UNKNOWN)
            route = tuple(legs)
            return EMPTY_IN, say_route(talk, route), legs_tokens(route), "augmented:need-first"
    return aug_need_last(talk)


def aug_need_last(talk: Talk) -> Turn:
    """The ending cut off: the tail is ``?``."""
    rng = talk.rng
    legs = sample_route(rng)
    if len(legs) > 1 and rng.random() < 0.3:
        legs[-1] = UNKNOWN_LEG
    else:
        legs[-1] = truncate(rng, legs[-1])
    route = tuple(legs)
    return EMPTY_IN, say_route(talk, route, tail_p=0.5), legs_tokens(route), "augmented:need-last"


def aug_need_elevator(talk: Talk) -> Turn:
    """The way to the elevator unknown: ``[?, change-floor, …]``."""
    rng = talk.rng
    legs = _multi(rng)
    legs[0] = UNKNOWN_LEG
    x = rng.random()
    if x < 0.15:
        legs[-1] = UNKNOWN_LEG
    elif x < 0.4:
        legs[-1] = truncate(rng, legs[-1])
    route = tuple(legs)
    return EMPTY_IN, say_route(talk, route), legs_tokens(route), "augmented:need-elevator"


FIRST_TURN: dict[str, Callable[[Talk], Turn]] = {
    "generated": generated,
    "augmented:empty": aug_empty,
    "augmented:need-first": aug_need_first,
    "augmented:need-last": aug_need_last,
    "augmented:need-elevator": aug_need_elevator,
}
