"""Plan → text: a speaker says a route (legs with possibly unknown parts) in their own words.

The realiser works clause by clause: a start clause, one clause per step (with "the second left"
for passed branches followed by a turn on the same side), a goal clause, elevator rides between
legs, and the speaker's habits around them (openers, links, landmark chatter, hedges, fillers,
self-corrections, partial knowledge). Every route clause says exactly its step; talk clauses say
no step, so the plan of the text is the plan that was realised.
"""

from __future__ import annotations

import random

from dialnav.data.dialogue.names import COUNTS, ORDINALS, distance, room_number
from dialnav.data.dialogue.plans import Leg, Step
from dialnav.data.dialogue.speakers import Speaker
from dialnav.data.dialogue.talk_phrases import LANDMARKS
from dialnav.plan import UNKNOWN

__all__ = ["Talk"]

_WRONG = {"left": "right", "right": "left"}
_SIDE = {"L": "left", "R": "right", "goal-L": "left", "goal-R": "right"}
# Located first steps (need-first): these openings name a place, they don't say "go".
_LOCATED = ("at ", "when ", "once ", "where ", "!turn", "the ", "it ")
_LOCATED_SLOTS = {
    "end": ("end-turn", "at the end of the {hall}, !turn {d}"),
    "elbow": ("elbow-turn", "at the corner, !go {d}"),
    "either": ("elbow-either", "at the corner, !follow it around"),
}
_GENERIC_DEST = ("the room", "the office", "the place", "it", "the door")


class Talk:
    """One utterance being said by ``speaker`` about ``dest``; call :meth:`say` or build parts."""

    __slots__ = ("dest", "first_ordinal", "name", "rng", "spk")

    def __init__(self, speaker: Speaker, rng: random.Random, dest: str) -> None:
        self.spk = speaker
        self.rng = rng
        self.name = dest  # the destination's full name; ``dest`` is how this utterance refers to it
        self.dest = dest if rng.random() < speaker.dest else rng.choice(_GENERIC_DEST)
        self.first_ordinal = False  # whether the last steps() began with "the second left"

    # -- filling templates ------------------------------------------------------------------------
    def fill(self, template: str, **kw: str) -> str:
        """Fill ``template``'s placeholders (speaker's hall word, landmarks, modal lead-in)."""
        rng, spk = self.rng, self.spk
        t = template
        if "!" in t:
            modal = rng.choice(spk.modals) if rng.random() < spk.modal else ""
            t = t.replace("!", modal, 1).replace("!", "")
        if "{" not in t:
            return t
        hall, halls = rng.choice(spk.halls)
        values = {"hall": hall, "halls": halls, "dest": self.dest, **kw}
        if "{lm}" in t:
            values["lm"] = rng.choice(LANDMARKS)
        if "{room}" in t:
            values["room"] = room_number(rng)
        if "{side}" in t:
            values["side"] = rng.choice(("left", "right"))
        if "{dist}" in t:
            values["dist"] = distance(rng)
        return t.format_map(values)

    def say(self, slot: str, **kw: str) -> str:
        """A filled variant of the speaker's ``slot``."""
        return self.fill(self.spk.pick(self.rng, slot), **kw)

    def sided(self, slot: str, side: str, **kw: str) -> str:
        """A clause naming ``side``; sometimes slipped and corrected ("left, no, sorry, right")."""
        template = self.spk.pick(self.rng, slot)
        if "{d}" not in template or self.rng.random() >= self.spk.fix:
            return self.fill(template, d=side, **kw)
        clause = self.fill(template, d="\x00", **kw)
        fix = self.say("self-fix", wrong=_WRONG[side], d=side)
        return clause.replace("\x00", fix, 1).replace("\x00", side)

    def _located(self, slot: str, side: str, fallback: str) -> str:
        for _ in range(4):
            template = self.spk.pick(self.rng, slot)
            if template.startswith(_LOCATED):
                return self.fill(template, d=side)
        return self.fill(fallback, d=side)

    # -- route clauses --------------------------------------------------------------------------
    def start(self, start: str) -> str:
        """The clause for a leg's start direction."""
        if start == "forward":
            clause = self.say("start-forward")
            if self.rng.random() < 0.25 * self.spk.talk + 0.03:
                clause = f"{clause} {self.say('dist-tail')}"
            return clause
        if start == "turn-around":
            return self.say("start-around")
        return self.sided("start-side", start)

    def goal(self, goal: str, *, elevator: bool = False) -> str:
        """The clause for a goal (the destination, or the elevator when more legs follow)."""
        if goal == "goal-F":
            clause = self.say("elevator-F" if elevator else "goal-F")
        else:
            slot = "elevator-side" if elevator else "goal-side"
            clause = self.sided(slot, _SIDE[goal], ord=ORDINALS[self.rng.randint(1, 5)])
        if self.rng.random() < self.spk.hedge:
            clause = f"{self.say('hedge')} {clause}"
        return clause

    def steps(self, steps: tuple[Step, ...], *, located: bool = False) -> list[str]:
        """Clauses for the steps; ``located``: the first one names its place (need-first)."""
        out: list[str] = []
        self.first_ordinal = False
        i, n = 0, len(steps)
        passed_side = ""  # side of branches passed just before (so "first" reads "next")
        while i < n:
            step = steps[i]
            first = located and not out
            if step[0] in ("int-L", "int-R"):
                side = _SIDE[step[0][-1]]
                j = i
                while j < n and steps[j] == (step[0], "forward"):
                    j += 1
                k = j - i  # branches passed on this side
                turns = j < n and steps[j] == (step[0], side)
                if first:
                    slot = "int-pass-at" if k else "int-turn-at"
                    out.append(self.sided(slot, side))
                    i += 1
                    passed_side = side if k else ""
                    continue
                if k and turns and passed_side != side and self.rng.random() < self.spk.count:
                    self.first_ordinal = self.first_ordinal or not out
                    out.append(self._ordinal(k + 1, side))
                    i = j + 1
                    passed_side = ""
                    continue
                if k >= 2 and self.rng.random() < 0.7:
                    out.append(self.sided("int-pass-n", side, n=COUNTS[k]))
                    i = j
                else:
                    slot = "int-pass" if k else "int-turn"
                    clause = self.sided(slot, side)
                    if passed_side == side:
                        clause = clause.replace("first", "next")
                    out.append(clause)
                    i += 1
                passed_side = side if k else ""
                continue
            passed_side = ""
            if step == ("turn-around",):
                out.append(self.say("step-around"))
            elif first:  # the place named first: "at the end, …", "the hall bends …"
                slot, fallback = _LOCATED_SLOTS[step[0] if step[1] != "either" else "either"]
                out.append(self._located(slot, step[1], fallback))
            elif step[0] == "end":
                out.append(self.sided("end-turn", step[1]))
            elif step[1] == "either":
                out.append(self.say("elbow-either"))
            else:
                out.append(self.sided("elbow-turn", step[1]))
            i += 1
        return out

    def with_distances(self, clauses: list[str], *, skip_first: bool) -> list[str]:
        """Some clauses led by how far to go first ("after about fifty feet, …")."""
        p = 0.15 * self.spk.talk + 0.02
        return [
            f"{self.say('dist-lead')} {c}" if (n or not skip_first) and self.rng.random() < p else c
            for n, c in enumerate(clauses)
        ]

    def _ordinal(self, nth: int, side: str) -> str:
        ordinal = ORDINALS[nth]
        if self.rng.random() < self.spk.fix * 0.5:
            wrong = ORDINALS[nth + 1 if nth < 3 or self.rng.random() < 0.5 else nth - 1]
            ordinal = f"{wrong}, no, the {ordinal}"
        return self.sided("int-ordinal", side, ord=ordinal)

    def leg(self, leg: Leg, *, elevator: bool, first_leg: bool = True) -> list[str]:
        """Clauses for one leg; ``elevator``: the leg ends at the elevator, not the destination."""
        rng = self.rng
        out: list[str] = []
        if leg.start == UNKNOWN:
            out.extend(self.with_distances(self.steps(leg.steps, located=True), skip_first=True))
            if out and first_leg and rng.random() < 0.25:
                out[0] = f"{self.say('blind-start')} {out[0]}"
        else:
            steps = self.with_distances(self.steps(leg.steps), skip_first=False)
            # "take the second left" on its own sets off forward (SPEC §2's example).
            implicit = leg.start == "forward" and self.first_ordinal and rng.random() < 0.35
            if not implicit:
                out.append(self.start(leg.start))
            out.extend(steps)
        if leg.goal != UNKNOWN:
            out.append(self.goal(leg.goal, elevator=elevator))
        return out
