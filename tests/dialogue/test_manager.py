"""DialogueManager: the paper §IV-D loop — questions, silence, nothing understood, stalls."""

from __future__ import annotations

import pytest

from dialnav.dialogue import (
    SILENCE,
    DialogueConfig,
    DialogueManager,
    EndReason,
    ParseResult,
    RuleParser,
    describe_plan,
    result_for,
)
from dialnav.errors import ConfigError, DialnavError
from dialnav.plan import Category, Plan


def talk(replies: list[str | None], **kwargs: object) -> DialogueManager:
    manager = DialogueManager(RuleParser(), destination="room 210", **kwargs)  # type: ignore[arg-type]
    manager.opening()
    for text in replies:
        manager.reply(text)
    return manager


def test_opening_names_the_destination() -> None:
    manager = DialogueManager(RuleParser(), destination="room 210")
    assert manager.opening() == "How do I get to room 210?"
    assert manager.plan == Plan.unknown()
    assert not manager.done


def test_asks_follow_ups_until_complete() -> None:
    manager = talk(["go straight and turn left at the end"])
    assert str(manager.plan) == "[forward, end, left, ?]"
    assert manager.question == "What do I do after turning left at the end of the hallway?"
    turn = manager.reply("then it's on your right")
    assert turn.done
    assert turn.reason is EndReason.COMPLETE
    assert turn.say == "Got it. Thanks!"
    assert str(turn.plan) == "[forward, end, left, goal-R]"
    assert [c.name for c in turn.commands] == ["end_left"]


def test_silence_says_so_and_repeats_the_question() -> None:
    manager = talk([])
    turn = manager.reply(None)
    assert turn.heard is None
    assert not turn.changed
    assert not turn.done
    assert turn.say == "I didn't hear anything. How do I get to room 210?"
    assert manager.transcript[-2] == ("person", SILENCE)


def test_nothing_understood_says_what_it_understands() -> None:
    turn = talk([]).reply("the weather is lovely today")
    assert turn.say.startswith("Sorry, I didn't get any new directions from that.")
    assert "turn left or right" in turn.say  # the hint of what it understands
    manager = talk(["turn right at the end of the hall"])
    turn = manager.reply("hmm well")
    assert "So far I have: turn right at the end of the hallway." in turn.say
    assert turn.say.endswith(manager.question)


def test_two_turns_without_change_end_with_the_usable_prefix() -> None:
    manager = talk(["go straight and turn right at the end", "hmm"])
    assert not manager.done
    turn = manager.reply(None)
    assert turn.done
    assert turn.reason is EndReason.STALLED
    assert turn.say.endswith(
        "I'll go with what I have: go straight, then turn right at the end of the hallway, "
        "and stop there."
    )
    assert [c.name for c in turn.commands] == ["end_right"]
    with pytest.raises(DialnavError, match="ended"):
        manager.reply("it's on the left")


def test_stall_with_nothing_usable_stays_put() -> None:
    manager = talk([None, None])
    assert manager.done
    assert manager.reason is EndReason.STALLED
    assert manager.commands == ()
    assert "stay here" in manager.transcript[-1][1]


def test_a_change_resets_the_stall_count() -> None:
    manager = talk(["hmm", "go straight", "uh", "turn left at the end"])
    assert not manager.done
    assert str(manager.plan) == "[forward, end, left, ?]"


def test_max_turns_ends_the_dialogue() -> None:
    replies = ["go straight", "take the first left", "then the first right"]
    manager = talk(replies, config=DialogueConfig(max_turns=3))
    assert manager.done
    assert manager.reason is EndReason.MAX_TURNS
    assert str(manager.plan) == "[forward, int-L, left, int-R, right, ?]"


def test_transcript_alternates_robot_and_person() -> None:
    manager = talk(["turn around", "it's the second door on your left"])
    speakers = [who for who, _ in manager.transcript]
    assert speakers == ["robot", "person", "robot", "person", "robot"]
    assert manager.transcript[0] == ("robot", "How do I get to room 210?")
    assert manager.transcript[-1] == ("robot", "Got it. Thanks!")


def test_reply_without_opening_still_records_the_question() -> None:
    manager = DialogueManager(RuleParser(), destination="the lab")
    manager.reply("go straight, it's on your left")
    assert manager.transcript[0] == ("robot", "How do I get to the lab?")
    assert manager.done


class _Scripted:
    """A parser that returns a fixed plan: the manager must not depend on RuleParser."""

    name = "scripted"

    def __init__(self, plan: str) -> None:
        self.plan = Plan.parse(plan)

    def parse(self, plan_in: Plan, text: str) -> ParseResult:
        return result_for(self.plan)


def test_manager_drives_any_parser() -> None:
    manager = DialogueManager(_Scripted("[?, change-floor, right, goal-L]"), "room 3")
    turn = manager.reply("anything")
    assert turn.category is Category.NEED_ELEVATOR
    assert turn.say == "How do I get to the elevator from here?"


@pytest.mark.parametrize(
    "config",
    [{"silence_timeout_s": 0}, {"max_stalled_turns": 0}, {"max_turns": 0}],
)
def test_bad_config_is_rejected(config: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        DialogueConfig(**config)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("plan", "usable", "known"),
    [
        ("[?]", "", ""),
        (
            "[forward, end, left, goal-R]",
            "go straight, then turn left at the end of the hallway, then it's on the right",
            None,
        ),
        ("[?, end, right, ?]", "", "turn right at the end of the hallway"),
        (
            "[forward, goal-L, change-floor, ?]",
            "go straight, then the elevator is on the left, then take the elevator",
            None,
        ),
    ],
)
def test_describe_plan(plan: str, usable: str, known: str | None) -> None:
    assert describe_plan(Plan.parse(plan)) == usable
    assert describe_plan(Plan.parse(plan), usable_only=False) == (
        usable if known is None else known
    )
