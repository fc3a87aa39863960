"""``DialogueManager``: the multi-turn loop of paper §IV-D and SPEC §4, as an I/O-free step API.

Text, audio and simulated people all drive it the same way::

    manager = DialogueManager(RuleParser(), destination="room 210")
    say(manager.opening())                  # "How do I get to room 210?"
    while not manager.done:
        turn = manager.reply(listen())      # None = nothing heard within silence_timeout_s
        say(turn.say)
    manager.plan, manager.commands          # the plan and its usable commands

The plan starts as ``[?]``. Each reply goes to the parser; the robot asks the follow-up question of
the updated plan and stops when the plan is complete. Silence → it says it heard nothing and asks
again; a reply that changes nothing → it says so and says what it does understand; after
``max_stalled_turns`` replies in a row without the plan changing (or ``max_turns`` replies) it ends
the dialogue and hands over the usable prefix of the plan, saying which.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from dialnav.dialogue.protocol import Parser
from dialnav.errors import ConfigError, DialnavError
from dialnav.plan import (
    CHANGE_FLOOR,
    COMPLETE_REPLY,
    UNKNOWN,
    Category,
    Command,
    Plan,
    category,
    describe_step,
    follow_up,
    plan_to_commands,
)

__all__ = ["ROBOT", "SILENCE", "SPEAKER", "DialogueConfig", "DialogueManager", "EndReason", "Turn"]

ROBOT = "robot"
SPEAKER = "person"
SILENCE = "<silence>"  # what the transcript records for a reply nobody gave

HINT = (
    "I understand directions like: go straight, turn left or right, turn around, "
    "turn right at the end of the hallway, take the second left, go around the corner, "
    "it's on your left, and take the elevator."
)


@dataclass(frozen=True, slots=True)
class DialogueConfig:
    """How patient the robot is."""

    silence_timeout_s: float = 5.0  # an I/O front end calls reply(None) after this much silence
    max_stalled_turns: int = 2  # replies in a row without the plan changing before giving up
    max_turns: int = 10  # replies before the dialogue ends whatever the plan

    def __post_init__(self) -> None:
        if not self.silence_timeout_s > 0:
            raise ConfigError(
                f"silence_timeout_s must be > 0 seconds, got {self.silence_timeout_s!r}"
            )
        if self.max_stalled_turns < 1:
            raise ConfigError(f"max_stalled_turns must be ≥ 1, got {self.max_stalled_turns!r}")
        if self.max_turns < 1:
            raise ConfigError(f"max_turns must be ≥ 1, got {self.max_turns!r}")


class EndReason(enum.StrEnum):
    """Why a dialogue ended."""

    COMPLETE = "complete"  # the plan has no ?
    STALLED = "stalled"  # max_stalled_turns replies without the plan changing
    MAX_TURNS = "max-turns"  # max_turns replies


@dataclass(frozen=True, slots=True)
class Turn:
    """One exchange: what was heard, the plan after it, and what the robot says next.

    ``heard`` is ``None`` for silence. ``commands`` is set when the dialogue ends: the commands of
    the plan's usable prefix (everything before its first ``?``).
    """

    heard: str | None
    plan: Plan
    category: Category
    say: str
    changed: bool
    done: bool
    reason: EndReason | None = None
    commands: tuple[Command, ...] = ()


class DialogueManager:
    """Asks for the way to ``destination`` until the plan is complete or the talk stalls."""

    def __init__(
        self,
        parser: Parser,
        destination: str = "the destination",
        config: DialogueConfig | None = None,
    ) -> None:
        self.parser = parser
        self.destination = destination.strip() or "the destination"
        self.config = config or DialogueConfig()
        self.plan = Plan.unknown()
        self.transcript: list[tuple[str, str]] = []
        self.turns: list[Turn] = []
        self.done = False
        self.reason: EndReason | None = None
        self._stalled = 0
        self._question = follow_up(self.plan, self.destination)

    @property
    def question(self) -> str:
        """The question the robot is waiting to hear an answer to."""
        return self._question

    @property
    def commands(self) -> tuple[Command, ...]:
        """Commands of the plan's usable prefix (all of them once the plan is complete)."""
        return plan_to_commands(self.plan)

    def opening(self) -> str:
        """The first question, naming the destination; recorded in the transcript."""
        self._say(self._question)
        return self._question

    def reply(self, text: str | None) -> Turn:
        """Feed one reply (``None`` = silence) and get the robot's next line."""
        if self.done:
            raise DialnavError(
                f"the dialogue has ended ({self.reason}); start a new DialogueManager to ask again"
            )
        if not self.transcript:
            self._say(self._question)  # the opening, if the caller did not ask for it
        heard = text if text is not None and text.strip() else None
        self.transcript.append((SPEAKER, heard if heard is not None else SILENCE))
        before = self.plan
        if heard is not None:
            self.plan = self.parser.parse(before, heard).plan
        changed = self.plan != before
        self._stalled = 0 if changed else self._stalled + 1
        reason = self._end_reason()
        say = self._line(heard, changed, reason)
        self.done, self.reason = reason is not None, reason
        self._question = follow_up(self.plan, self.destination)
        self._say(say)
        turn = Turn(
            heard=heard,
            plan=self.plan,
            category=category(self.plan),
            say=say,
            changed=changed,
            done=self.done,
            reason=reason,
            commands=self.commands if self.done else (),
        )
        self.turns.append(turn)
        return turn

    def _end_reason(self) -> EndReason | None:
        if self.plan.is_complete:
            return EndReason.COMPLETE
        if self._stalled >= self.config.max_stalled_turns:
            return EndReason.STALLED
        if len(self.turns) + 1 >= self.config.max_turns:
            return EndReason.MAX_TURNS
        return None

    def _line(self, heard: str | None, changed: bool, reason: EndReason | None) -> str:
        if reason is EndReason.COMPLETE:
            return COMPLETE_REPLY
        lead = ""
        if heard is None:
            lead = "I didn't hear anything."
        elif not changed:
            lead = "Sorry, I didn't get any new directions from that."
        if reason is not None:
            return _join(lead, self._hand_over())
        question = follow_up(self.plan, self.destination)
        if heard is None:
            return _join(lead, question)
        if not changed:
            known = describe_plan(self.plan, usable_only=False)
            return _join(lead, f"So far I have: {known}." if known else HINT, question)
        return question

    def _hand_over(self) -> str:
        known = describe_plan(self.plan)
        if not known:
            return "I couldn't work out the way, so I'll stay here."
        return f"I'll go with what I have: {known}, and stop there."

    def _say(self, text: str) -> None:
        self.transcript.append((ROBOT, text))


_START = {"forward": "go straight", "turn-around": "turn around", "left": "turn left"}
_START["right"] = "turn right"
_IMPERATIVE = {"turning": "turn", "passing": "pass", "going": "go"}
_GOAL = {"goal-F": "it's ahead", "goal-L": "it's on the left", "goal-R": "it's on the right"}


def describe_plan(plan: Plan, *, usable_only: bool = True) -> str:
    """``plan`` as spoken instructions, or ``""`` when it says nothing.

    With ``usable_only`` only the usable prefix (everything before the first ``?``, what the robot
    would execute); otherwise every known step, skipping the unknown ones.
    """
    parts: list[str] = []
    for n, seg in enumerate(plan.segments):
        if n:
            parts.append("take the elevator")
        if seg.is_unknown or seg.start == UNKNOWN:
            if usable_only:
                break
        else:
            parts.append(_START[seg.start])
        for step in seg.steps:
            verb, _, rest = describe_step(step).partition(" ")
            parts.append(f"{_IMPERATIVE.get(verb, verb)} {rest}".strip())
        if seg.tail == UNKNOWN:
            if usable_only:
                break
            continue
        end = seg.offset + len(seg.tokens)
        elevator = end < len(plan.tokens) and plan.tokens[end] == CHANGE_FLOOR
        goal = _GOAL[seg.tail]
        parts.append(goal.replace("it's", "the elevator is") if elevator else goal)
    return ", then ".join(parts)


def _join(*lines: str) -> str:
    return " ".join(line for line in lines if line)
