"""One corpus sample: (current plan, transcript) → (updated plan, follow-up question)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from dialnav.errors import DataError, PlanError
from dialnav.plan import Plan, category, follow_up

__all__ = ["FIELDS", "Sample"]

FIELDS = ("id", "speaker", "fold", "plan_in", "text", "plan_out", "question", "category", "source")


@dataclass(frozen=True, slots=True)
class Sample:
    """A labelled dialogue turn; ``question`` is ``follow_up(plan_out)``, ``category`` its category.

    ``source`` says how it was made: ``generated``, ``augmented:<category>``, ``follow-on``,
    ``correction`` or ``tts-asr`` (a real TTS → ASR transcript of a generated utterance).
    """

    id: str
    speaker: str
    fold: int
    plan_in: Plan
    text: str
    plan_out: Plan
    question: str
    category: str
    source: str

    @classmethod
    def make(  # noqa: PLR0917 (the fields of one sample, in file order)
        cls, id: str, speaker: str, fold: int, plan_in: Plan, text: str, plan_out: Plan, source: str
    ) -> Sample:
        """A sample whose question and category are derived from ``plan_out``."""
        return cls(
            id,
            speaker,
            fold,
            plan_in,
            text,
            plan_out,
            follow_up(plan_out),
            str(category(plan_out)),
            source,
        )

    def to_json(self) -> dict[str, Any]:
        """The JSON object of one shard line (fields in :data:`FIELDS` order)."""
        return {
            "id": self.id,
            "speaker": self.speaker,
            "fold": self.fold,
            "plan_in": self.plan_in.to_json(),
            "text": self.text,
            "plan_out": self.plan_out.to_json(),
            "question": self.question,
            "category": self.category,
            "source": self.source,
        }

    @classmethod
    def from_json(cls, obj: Any) -> Sample:
        """Parse and check one shard line: plans validate, question and category match."""
        if not isinstance(obj, dict) or set(obj) != set(FIELDS):
            got = sorted(obj) if isinstance(obj, dict) else type(obj).__name__
            raise DataError(f"sample must have the fields {', '.join(FIELDS)}; got {got}")
        try:
            plan_in = Plan.of(obj["plan_in"])
            plan_out = Plan.of(obj["plan_out"])
        except (PlanError, TypeError) as err:
            raise DataError(f"sample {obj['id']!r}: bad plan: {err}") from err
        sample = cls(
            str(obj["id"]),
            str(obj["speaker"]),
            int(obj["fold"]),
            plan_in,
            str(obj["text"]),
            plan_out,
            str(obj["question"]),
            str(obj["category"]),
            str(obj["source"]),
        )
        if sample.question != follow_up(plan_out) or sample.category != category(plan_out):
            raise DataError(
                f"sample {sample.id!r}: question/category {sample.question!r}/{sample.category!r} "
                f"do not match plan {plan_out}"
            )
        return sample
