"""``SimulatedPerson``: a passer-by who knows the way and tells the robot, in a held-out style.

The person knows the TRUE route plan (:func:`dialnav.world.routes.route_plan` on the world's
hallway graph, the way a person would say it: only the passes needed to count to a turn) and
says it with a speaker of the dialogue corpus that the shipped parser never trained on (fold
:data:`HELD_OUT_FOLD`). What it says first depends on its :class:`PersonSpec`:

- ``knows="all"``: the whole route;
- ``knows="no-start"``: the route without the way to set off (the robot must ask need-first);
- ``knows="stops-early"``: the start and the first ``stop_after`` steps, then "after that I'm
  not sure" (the robot must ask need-last);

and ``mistake`` flips one direction of the route it believes in (a wrong turn, as the paper's
volunteers sometimes gave). Follow-up questions are answered as their category asks
(:func:`dialnav.plan.question_category`): the start for need-first, the rest after what the robot
names as understood for need-last, the directions again for "How do I get to …". Everything is
seeded by the spec: the same spec and the same questions give the same words.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass

from dialnav.data.dialogue.augment import say_route
from dialnav.data.dialogue.compose import compose, style
from dialnav.data.dialogue.noise import AsrChannel
from dialnav.data.dialogue.plans import Leg
from dialnav.data.dialogue.realize import Talk
from dialnav.data.dialogue.speakers import SPEAKER_NAMES, Speaker, make_speakers
from dialnav.errors import ConfigError
from dialnav.plan import UNKNOWN, Category, Plan, follow_up, question_category
from dialnav.types import Pose2D
from dialnav.world.graph import HallwayGraph
from dialnav.world.routes import route_plan

__all__ = [
    "HELD_OUT_FOLD",
    "HELD_OUT_SPEAKERS",
    "KNOWLEDGE",
    "PersonSpec",
    "SimulatedPerson",
    "believed_plan",
    "flippable",
]

# The corpus puts speaker i in fold i % 5; the neural parser trains on folds 0-2 (fold 3 sets
# its margin), so fold 4 is never seen by it.
HELD_OUT_FOLD = 4
HELD_OUT_SPEAKERS: tuple[str, ...] = tuple(
    name for i, name in enumerate(SPEAKER_NAMES) if i % 5 == HELD_OUT_FOLD
)
KNOWLEDGE = ("all", "no-start", "stops-early")

_FLIP = {"left": "right", "right": "left", "goal-L": "goal-R", "goal-R": "goal-L"}
_FLIP_SIDE = {"int-L": "int-R", "int-R": "int-L"}
_SENTENCE = re.compile(r"(?<=[.!?])\s+")
_ELEVATOR_REPLY = "there's no elevator on the way, it's on this floor"


@dataclass(frozen=True, slots=True)
class PersonSpec:
    """Who the person is and how much of the way they tell at first (all seeded by ``seed``).

    ``mistake`` is the index in the true plan of the direction token the person has wrong
    (``left``↔``right``, ``goal-L``↔``goal-R``; a turn at ``int-L`` becomes one at ``int-R``);
    ``speech``: replies reach the robot through the corpus's ASR noise channel at the speaker's
    rate, otherwise typed in the speaker's style.
    """

    speaker: str
    seed: int
    knows: str = "all"
    stop_after: int = 1  # turns said before "after that I'm not sure" (knows="stops-early")
    mistake: int | None = None
    speech: bool = False

    def __post_init__(self) -> None:
        if self.speaker not in SPEAKER_NAMES:
            raise ConfigError(
                f"unknown speaker {self.speaker!r}; held-out speakers: {HELD_OUT_SPEAKERS}"
            )
        if self.knows not in KNOWLEDGE:
            raise ConfigError(f"knows must be one of {KNOWLEDGE}, got {self.knows!r}")
        if self.stop_after < 0:
            raise ConfigError(f"stop_after must be >= 0, got {self.stop_after}")

    def to_json(self) -> dict[str, object]:
        """JSON-ready fields."""
        return {
            "speaker": self.speaker,
            "seed": self.seed,
            "knows": self.knows,
            "stop_after": self.stop_after,
            "mistake": self.mistake,
            "speech": self.speech,
        }


def flippable(plan: Plan) -> tuple[int, ...]:
    """Indices of the tokens a mistaken person could have the other way round."""
    return tuple(i for i, tok in enumerate(plan.tokens) if tok in _FLIP)


def believed_plan(plan: Plan, mistake: int | None) -> Plan:
    """The plan with the direction at ``mistake`` flipped (the plan itself for ``None``)."""
    if mistake is None:
        return plan
    if mistake not in flippable(plan):
        raise ConfigError(
            f"mistake index {mistake} is not a left/right direction of {plan}; "
            f"choose one of {flippable(plan)}"
        )
    tokens = list(plan.tokens)
    tokens[mistake] = _FLIP[tokens[mistake]]
    if mistake > 0 and tokens[mistake - 1] in _FLIP_SIDE:  # "take the left" → "take the right"
        tokens[mistake - 1] = _FLIP_SIDE[tokens[mistake - 1]]
    return Plan(tuple(tokens))


def _leg(plan: Plan) -> Leg:
    seg = plan.segments[0]
    return Leg(seg.start, seg.steps, seg.tail)


class SimulatedPerson:
    """Answers the robot's questions about the way to ``destination`` (the ``Person`` protocol).

    Build it from a world with :meth:`for_route` (the true plan from the hallway graph) or from a
    plan directly. ``plan`` is the true plan, ``believed`` what the person thinks it is
    (different only when ``spec.mistake`` is set); ``said`` records every reply.
    """

    def __init__(self, plan: Plan, spec: PersonSpec, destination: str = "the room") -> None:
        if not plan.is_complete or len(plan.segments) != 1:
            raise ConfigError(f"a person knows one complete single-floor plan, got {plan}")
        self.plan = plan
        self.spec = spec
        self.destination = destination
        self.believed = believed_plan(plan, spec.mistake)
        (self.speaker,) = make_speakers([spec.speaker])
        self.said: list[str | None] = []
        self._channel = AsrChannel.load() if spec.speech else None
        self._route = _leg(self.believed)
        self._first = self._first_leg()

    @classmethod
    def for_route(
        cls,
        graph: HallwayGraph,
        start: Pose2D,
        goal: tuple[float, float],
        spec: PersonSpec,
        destination: str = "the room",
    ) -> SimulatedPerson:
        """The person who knows the way from ``start`` to ``goal`` (metres, map frame)."""
        return cls(route_plan(graph, start, goal, minimal=True), spec, destination)

    # -- what the person knows at first -----------------------------------------------------------
    def _first_leg(self) -> Leg:
        route, knows = self._route, self.spec.knows
        steps = route.steps
        if knows == "no-start" and steps and steps[0] != ("turn-around",):
            return Leg(UNKNOWN, steps, route.goal)
        if knows == "stops-early":
            return Leg(route.start, steps[: _after_turns(steps, self.spec.stop_after)], UNKNOWN)
        return route

    @property
    def first_plan(self) -> Plan:
        """The plan of what the person says first (``?`` where they leave something out)."""
        return Plan(self._first.tokens)

    # -- the Person protocol ----------------------------------------------------------------------
    def reply(self, robot_says: str) -> str | None:
        """The answer to the robot's last question, or ``None`` (silence) when it asked none."""
        asked = _question(robot_says)
        rng = random.Random(f"dialnav-person-{self.spec.seed}-{len(self.said)}")
        talk = Talk(self.speaker, rng, self.destination)
        text: str | None
        if asked is None or asked[1] is Category.COMPLETE:
            text = None
        elif asked[1] is Category.NEED_FIRST:
            text = self._start_answer(talk, asked[0])
        elif asked[1] is Category.NEED_LAST:
            text = self._rest_answer(talk, asked[0])
        elif asked[1] is Category.NEED_ELEVATOR:
            text = f"{_ELEVATOR_REPLY}, {say_route(talk, (self._route,))}"
        else:  # "How do I get to …": (again) the directions as the person knows them
            text = say_route(talk, (self._first,), tail_p=1.0)
        if text is not None:
            text = self._surface(text, rng, self.speaker)
        self.said.append(text)
        return text

    def _surface(self, text: str, rng: random.Random, spk: Speaker) -> str:
        if self._channel is not None and rng.random() < spk.spoken:
            return self._channel.apply(text, rng, spk.noise)
        return style(text, spk.text_style)

    def _start_answer(self, talk: Talk, question: str) -> str:
        """The way to set off and the steps before the one the robot says it knows."""
        route = self._route
        said_from = 0 if self._first.start == UNKNOWN else len(route.steps)
        k = _best_match(
            question,
            {
                j: follow_up(Plan((UNKNOWN, *_flat(route.steps[j:]), route.goal)), self.destination)
                for j in range(len(route.steps) + 1)
            },
            said_from,
        )
        answer = Leg(route.start, route.steps[:k], UNKNOWN)
        return _answer(talk, answer, _lead(talk, "first-answer"))

    def _rest_answer(self, talk: Talk, question: str) -> str:
        """Everything after the last step the robot says it understood."""
        route = self._route
        said_to = len(self._first.steps) if self._first.start != UNKNOWN else len(route.steps)
        k = _best_match(
            question,
            {
                j: follow_up(
                    Plan((route.start, *_flat(route.steps[:j]), UNKNOWN)), self.destination
                )
                for j in range(len(route.steps) + 1)
            },
            said_to,
        )
        rest = route.steps[k:]
        rng = talk.rng
        if rest and rest[0][0] in ("int-L", "int-R") and rest[0][1] != "forward":
            if rng.random() < 0.5:  # "take a left, …": the turn said as a start
                answer = Leg(rest[0][1], rest[1:], route.goal)
            else:
                answer = Leg(UNKNOWN, rest, route.goal)
        elif rest and rest[0] == ("turn-around",):
            answer = Leg("turn-around", rest[1:], route.goal)
        else:
            answer = Leg(UNKNOWN if not rest or rng.random() < 0.6 else "forward", rest, route.goal)
        return _answer(talk, answer, _lead(talk, "then-answer"))


def _after_turns(steps: tuple[tuple[str, ...], ...], turns: int) -> int:
    """How many steps there are up to and including the ``turns``-th turn (passes are not turns:
    a person who stops early stops after a turn, not between "pass the first left" and "take the
    next one")."""
    if turns == 0:
        return 0
    seen = 0
    for i, step in enumerate(steps):
        if step[-1] != "forward":
            seen += 1
            if seen == turns:
                return i + 1
    return len(steps)


def _flat(steps: tuple[tuple[str, ...], ...]) -> tuple[str, ...]:
    return tuple(tok for step in steps for tok in step)


def _answer(talk: Talk, leg: Leg, lead: str) -> str:
    """A follow-up answer saying just ``leg`` (no "I don't know which way you're facing": the
    robot asked about this part, so the person talks from where the robot will be)."""
    clauses = [] if leg.start == UNKNOWN else [talk.start(leg.start)]
    clauses += talk.steps(leg.steps, located=leg.start == UNKNOWN)
    if leg.goal != UNKNOWN:
        clauses.append(talk.goal(leg.goal))
    return compose(talk, clauses, lead=lead, closer=leg.goal != UNKNOWN)


def _lead(talk: Talk, slot: str) -> str:
    """An answer's opening ("oh, first of all …"), sometimes none."""
    rng = talk.rng
    parts = [talk.say("answer-lead")] if rng.random() < 0.5 else []
    if rng.random() < 0.7:
        parts.append(talk.say(slot).rstrip(","))
    return ", ".join(parts)


def _best_match(question: str, candidates: dict[int, str], prefer: int) -> int:
    """The candidate whose question is the robot's (nearest ``prefer`` on ties), else ``prefer``."""
    hits = [k for k, q in candidates.items() if q == question]
    if not hits:
        return prefer
    return min(hits, key=lambda k: (abs(k - prefer), k))


def _question(robot_says: str) -> tuple[str, Category] | None:
    """The last question in what the robot said, with its category (``None`` if it asked none)."""
    text = robot_says.strip()
    if not text:
        return None
    found = question_category(text)
    if found is Category.COMPLETE:
        return text, found
    last: tuple[str, Category] | None = None
    parts = _SENTENCE.split(text)
    for i in range(len(parts)):
        sentence = " ".join(parts[i:])
        cat = question_category(sentence)
        if cat is not None:
            last = (sentence, cat)
    return last
