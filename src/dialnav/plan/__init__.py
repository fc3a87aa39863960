"""The plan language (SPEC §2–3): concepts, the ``Plan`` type, categories, questions, commands."""

from dialnav.plan.commands import COMMAND_NAMES, Command, CommandKind, plan_to_commands
from dialnav.plan.concepts import (
    ALL_CONCEPTS,
    CHANGE_FLOOR,
    DIRECTIONS,
    GOALS,
    INTERSECTIONS,
    PAIRS,
    START_DIRECTIONS,
    TURN_AROUND,
    UNKNOWN,
)
from dialnav.plan.merge import merge
from dialnav.plan.plan import MAX_PLAN_TEXT, Plan, Segment, tokenize, validate
from dialnav.plan.questions import (
    COMPLETE_REPLY,
    Category,
    category,
    describe_step,
    follow_up,
    question_category,
)

__all__ = [
    "ALL_CONCEPTS",
    "CHANGE_FLOOR",
    "COMMAND_NAMES",
    "COMPLETE_REPLY",
    "DIRECTIONS",
    "GOALS",
    "INTERSECTIONS",
    "MAX_PLAN_TEXT",
    "PAIRS",
    "START_DIRECTIONS",
    "TURN_AROUND",
    "UNKNOWN",
    "Category",
    "Command",
    "CommandKind",
    "Plan",
    "Segment",
    "category",
    "describe_step",
    "follow_up",
    "merge",
    "plan_to_commands",
    "question_category",
    "tokenize",
    "validate",
]
