"""Later dialogue turns (paper §IV-B): follow-on answers and corrections.

A follow-on sample starts from a partial current plan (the robot has just asked its follow-up
question); the transcript answers the open question with the missing part of the route, said on
its own. The updated plan is ``merge(plan_in, answer)`` — the answer's plan is what the text alone
says (``[left, goal-R]`` for "then take a left and it's on your right"). Some answers are partial
themselves, some say nothing usable (the plan stays). A correction changes one side of a plan the
robot already has ("actually, at the end you go right, not left").
"""

from __future__ import annotations

import random
from collections.abc import Callable

from dialnav.data.dialogue.augment import UNKNOWN_LEG, Turn, say_route, truncate
from dialnav.data.dialogue.compose import compose
from dialnav.data.dialogue.offtopic import empty_utterance
from dialnav.data.dialogue.plans import Leg, legs_tokens, sample_route
from dialnav.data.dialogue.realize import Talk
from dialnav.plan import UNKNOWN, Plan, merge

__all__ = ["LATER_TURN"]

_FLIP = {"left": "right", "right": "left", "goal-L": "goal-R", "goal-R": "goal-L"}
_SIDE = {"goal-L": "left", "goal-R": "right"}
_SAME = ("the rest is the same", "everything else is right", "the rest stays", "it's as I said")


def _lead(talk: Talk, slot: str) -> str:
    rng = talk.rng
    parts = []
    if rng.random() < 0.5:
        parts.append(talk.say("answer-lead"))
    if slot and rng.random() < 0.7:
        parts.append(talk.say(slot).rstrip(","))
    return ", ".join(parts)


def _answer_for_tail(rng: random.Random, rest: tuple[tuple[str, ...], ...], goal: str) -> Leg:
    """The standalone leg saying the steps ``rest`` and ``goal`` that follow a known prefix."""
    if not rest:
        return Leg(UNKNOWN if rng.random() < 0.5 else "forward", (), goal)
    first = rest[0]
    if first == ("turn-around",):
        return Leg("turn-around", rest[1:], goal)
    if first[1] in ("left", "right") and first[0] in ("int-L", "int-R") and rng.random() < 0.6:
        return Leg(first[1], rest[1:], goal)  # "take a left" said first is the start
    return Leg(UNKNOWN if rng.random() < 0.6 else "forward", rest, goal)


def follow_on(talk: Talk) -> Turn:
    """A current plan with a hole, and a reply that fills it (or not)."""
    rng = talk.rng
    x = rng.random()
    legs = sample_route(rng)
    if x < 0.3 and legs[0].steps and legs[0].steps[0] != ("turn-around",):
        leg = legs[0]
        d = rng.randint(0, min(1, len(leg.steps) - 1))
        kept = leg.steps[d:]
        tail = leg.goal
        if rng.random() < 0.25 and len(kept) > 1:
            kept, tail = kept[: rng.randint(1, len(kept) - 1)], UNKNOWN
        plan_in = [Leg(UNKNOWN, kept, tail), *legs[1:]]
        answer = (Leg(leg.start, leg.steps[:d], UNKNOWN),)
        lead = _lead(talk, "first-answer")
    elif x < 0.72 or len(legs) == 1:
        leg = legs[-1]
        k = rng.randint(0 if leg.start != UNKNOWN else 1, len(leg.steps))
        plan_in = [*legs[:-1], Leg(leg.start, leg.steps[:k], UNKNOWN)]
        ans = _answer_for_tail(rng, leg.steps[k:], leg.goal)
        if rng.random() < 0.15 and (ans.steps or ans.start != UNKNOWN):
            ans = truncate(rng, ans)
        answer = (ans,)
        lead = _lead(talk, "then-answer")
    elif x < 0.88:
        plan_in = [UNKNOWN_LEG, *legs[1:]]
        answer = (legs[0],)
        lead = _lead(talk, "elevator-answer")
        text = compose(talk, talk.leg(legs[0], elevator=True), lead=lead, closer=False)
        return _finish(talk, plan_in, answer, text)
    else:
        plan_in = [*legs[:-1], UNKNOWN_LEG]
        answer = (legs[-1],)
        lead = _lead(talk, "")
        off = talk.say("off-elevator")
        lead = f"{lead}, {off}" if lead else off
    tail_p = 0.0 if answer[0].goal == UNKNOWN and plan_in[0].start == UNKNOWN else 0.6
    return _finish(talk, plan_in, answer, say_route(talk, answer, lead=lead, tail_p=tail_p))


def _finish(talk: Talk, plan_in: list[Leg], answer: tuple[Leg, ...], text: str) -> Turn:
    current = Plan(legs_tokens(plan_in))
    if talk.rng.random() < 0.08:  # the reply says nothing usable: the plan stays as it is
        return current.tokens, empty_utterance(talk)[0], current.tokens, "follow-on"
    updated = merge(current, Plan(legs_tokens(answer)))
    return current.tokens, text, updated.tokens, "follow-on"


def correction(talk: Talk) -> Turn:
    """A plan the robot already has, and a reply that corrects one side of it."""
    rng = talk.rng
    legs = sample_route(rng)
    if rng.random() < 0.25:
        legs[-1] = truncate(rng, legs[-1])
    tokens = list(legs_tokens(legs))
    options = []
    if tokens[-1] in _SIDE:
        options.append(("goal", len(tokens) - 1))
    ends = [i for i, t in enumerate(tokens) if t == "end"]
    if len(ends) == 1:
        options.append(("end", ends[0] + 1))
    if tokens[0] in ("left", "right"):
        options.append(("start", 0))
    if tokens[0] == "forward" and tokens[1] != "turn-around":
        options.append(("around", 0))
    if not options:
        return follow_on(talk)
    kind, at = rng.choice(options)
    old = tokens[at]
    new = "turn-around" if kind == "around" else _FLIP[old]
    fixed = [*tokens]
    fixed[at] = new
    said = talk.say(f"fix-{kind}", old=_SIDE.get(old, old), new=_SIDE.get(new, new))
    if rng.random() < 0.3:
        said = f"{said}, {talk.say('then-answer')} {rng.choice(_SAME)}"
    text = compose(talk, [said], lead=talk.say("fix-lead"), closer=False)
    return tuple(tokens), text, Plan(tuple(fixed)).tokens, "correction"


LATER_TURN: dict[str, Callable[[Talk], Turn]] = {
    "follow-on": follow_on,
    "correction": correction,
}
