"""Parser evaluation (issue 7): exact-plan accuracy on real, hand-written and generated turns.

Three kinds of test set:

- **labelled sets** (``shared/data/real_directions_dev.jsonl``, ``eval_sets/handwritten-v0.jsonl``):
  lines with ``plan_in``, ``text``, ``plan_out`` and ``alts``; a prediction equal to ``plan_out`` or
  any alt is correct; items with ``usable: false`` are not scored; scores per ``source``/``style``;
- **a generated corpus** (``dialnav.data.dialogue``): 5-fold leave-one-speaker-fold-out — the
  parser for fold k is made from the other folds' samples only (the rule parser ignores them),
  then scored on fold k: exact plan overall, per category, on the real ``tts-asr`` shard, and
  follow-up relevance twice: against the gold plan (the question asks what the gold plan's
  category asks — so a parse of the wrong category counts against it) and against the parsed
  plan (the question asks about what the robot understood: SPEC §2's relevance, 100% when
  questions are made from the plan).
"""

from __future__ import annotations

import importlib
import json
import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dialnav.dialogue import Parser
from dialnav.errors import DataError, PlanError
from dialnav.plan import Plan, category, question_category

__all__ = [
    "CorpusItem",
    "LabelledItem",
    "ParserFactory",
    "Score",
    "cross_validate",
    "load_corpus_items",
    "load_labelled",
    "score_fold",
    "score_labelled",
]

N_FOLDS = 5
TTS_ASR = "tts-asr"

# Makes the parser for one held-out fold from the training folds' samples.
ParserFactory = Callable[[Sequence["CorpusItem"]], Parser]


@dataclass(frozen=True, slots=True)
class LabelledItem:
    """One hand-labelled turn; ``gold`` holds ``plan_out`` first, then the alternatives."""

    id: str
    group: str  # source corpus (real set) or style (hand-written set)
    plan_in: Plan
    text: str
    gold: tuple[Plan, ...]
    usable: bool = True


@dataclass(frozen=True, slots=True)
class CorpusItem:
    """One generated sample, as far as evaluation needs it."""

    id: str
    fold: int
    plan_in: Plan
    text: str
    plan_out: Plan
    category: str
    source: str


@dataclass
class Score:
    """Correct / total counts, overall and per group."""

    correct: int = 0
    total: int = 0
    groups: dict[str, list[int]] = field(default_factory=dict)  # group → [correct, total]

    def add(self, group: str, ok: bool) -> None:
        self.correct += ok
        self.total += 1
        counts = self.groups.setdefault(group, [0, 0])
        counts[0] += ok
        counts[1] += 1

    @property
    def accuracy(self) -> float:
        return self.correct / self.total if self.total else float("nan")

    def to_json(self) -> dict[str, Any]:
        return {
            "accuracy": self.accuracy,
            "correct": self.correct,
            "total": self.total,
            "groups": {
                g: {"accuracy": c / t, "correct": c, "total": t}
                for g, (c, t) in sorted(self.groups.items())
            },
        }


def load_labelled(path: Path, group_key: str) -> list[LabelledItem]:
    """Read a labelled set; ``group_key`` names the field to group scores by."""
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise DataError(f"cannot read labelled set {path}: {err}") from err
    items: list[LabelledItem] = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
            gold = tuple(Plan.of(p) for p in [row["plan_out"], *row.get("alts", [])])
            items.append(
                LabelledItem(
                    id=str(row["id"]),
                    group=str(row.get(group_key, "all")),
                    plan_in=Plan.of(row.get("plan_in", ["?"])),
                    text=str(row["text"]),
                    gold=gold,
                    usable=bool(row.get("usable", True)),
                )
            )
        except (json.JSONDecodeError, KeyError, TypeError, PlanError) as err:
            raise DataError(f"{path}:{number}: bad labelled item: {err!r}") from err
    return items


def score_labelled(parser: Parser, items: Iterable[LabelledItem]) -> tuple[Score, float]:
    """Exact-plan score of ``parser`` on the usable items, and its mean milliseconds per turn."""
    score = Score()
    elapsed = 0.0
    for item in items:
        if not item.usable:
            continue
        start = time.perf_counter()
        plan = parser.parse(item.plan_in, item.text).plan
        elapsed += time.perf_counter() - start
        score.add(item.group, plan in item.gold)
    return score, 1000 * elapsed / max(score.total, 1)


def load_corpus_items(folder: Path) -> list[CorpusItem]:
    """All samples of a generated corpus folder.

    A folder with a ``manifest.json`` is read by ``dialnav.data.dialogue``'s reader (shard hashes
    checked); a bare folder of ``*.jsonl`` shards with the same sample fields is read as it is.
    """
    try:
        load_corpus = importlib.import_module("dialnav.data.dialogue.shards").load_corpus
    except (ImportError, AttributeError):
        load_corpus = None
    if load_corpus is None or not (folder / "manifest.json").is_file():
        rows: list[Any] = []
        shards = sorted(folder.rglob("*.jsonl"))
        if not shards:
            raise DataError(f"{folder} holds no corpus shards (*.jsonl)") from None
        for shard in shards:
            rows.extend(_read_rows(shard))
        return [_corpus_item(row) for row in rows]
    return [_corpus_item(sample) for sample in load_corpus(folder)]


def _read_rows(path: Path) -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if line.strip():
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as err:
                raise DataError(f"{path}:{number}: not JSON: {err.msg}") from err
    return rows


def _corpus_item(sample: Any) -> CorpusItem:
    get: Callable[[str], Any]
    get = sample.__getitem__ if isinstance(sample, Mapping) else lambda k: getattr(sample, k)
    try:
        plan_in, plan_out = get("plan_in"), get("plan_out")
        return CorpusItem(
            id=str(get("id")),
            fold=int(get("fold")),
            plan_in=plan_in if isinstance(plan_in, Plan) else Plan.of(plan_in),
            text=str(get("text")),
            plan_out=plan_out if isinstance(plan_out, Plan) else Plan.of(plan_out),
            category=str(get("category")),
            source=str(get("source")),
        )
    except (KeyError, AttributeError, TypeError, ValueError) as err:
        raise DataError(f"bad corpus sample: {err!r}") from err


@dataclass
class _FoldScores:
    """The running scores of one parser over held-out samples."""

    per_category: Score = field(default_factory=Score)
    tts_asr: Score = field(default_factory=Score)
    relevance: Score = field(default_factory=Score)
    to_plan: Score = field(default_factory=Score)

    def add(self, parser: Parser, items: Iterable[CorpusItem]) -> Score:
        """Score ``parser`` on ``items``; returns their own score (per category)."""
        score = Score()
        for item in items:
            result = parser.parse(item.plan_in, item.text)
            ok = result.plan == item.plan_out
            score.add(item.category, ok)
            self.per_category.add(item.category, ok)
            if item.source == TTS_ASR:
                self.tts_asr.add(TTS_ASR, ok)
            asked = question_category(result.question)
            self.relevance.add(item.category, asked == category(item.plan_out))
            self.to_plan.add(item.category, asked == category(result.plan))
        return score

    def to_json(self) -> dict[str, Any]:
        return {
            "per_category": self.per_category.to_json(),
            "tts_asr": self.tts_asr.to_json(),
            "relevance": self.relevance.to_json(),
            "relevance_to_plan": self.to_plan.to_json(),
        }


def cross_validate(
    make: ParserFactory, items: Sequence[CorpusItem], n_folds: int = N_FOLDS
) -> dict[str, Any]:
    """Leave-one-speaker-fold-out scores: mean over folds, per category, tts-asr, relevance."""
    folds: dict[str, float] = {}
    scores = _FoldScores()
    for k in range(n_folds):
        held_out = [it for it in items if it.fold == k]
        if not held_out:
            continue
        parser = make([it for it in items if it.fold != k])  # training folds only
        folds[str(k)] = scores.add(parser, held_out).accuracy
    mean = sum(folds.values()) / len(folds) if folds else float("nan")
    return {"mean_fold_accuracy": mean, "folds": folds, **scores.to_json()}


def score_fold(parser: Parser, items: Sequence[CorpusItem], fold: int) -> dict[str, Any]:
    """The scores of a parser made without fold ``fold`` (e.g. a trained artefact whose
    training and calibration folds exclude it) on that fold's samples, shaped like
    :func:`cross_validate`'s with one fold."""
    held_out = [it for it in items if it.fold == fold]
    if not held_out:
        raise DataError(f"the corpus has no samples of fold {fold}")
    scores = _FoldScores()
    accuracy = scores.add(parser, held_out).accuracy
    return {"mean_fold_accuracy": accuracy, "folds": {str(fold): accuracy}, **scores.to_json()}


def group_rows(scores: Mapping[str, Score]) -> list[tuple[str, dict[str, str]]]:
    """Table rows (group → cell per parser) for the Markdown report."""
    groups: dict[str, dict[str, str]] = defaultdict(dict)
    for name, score in scores.items():
        for group, (c, t) in sorted(score.groups.items()):
            groups[group][name] = f"{c / t:.1%} ({c}/{t})"
        groups["**all**"][name] = f"**{score.accuracy:.1%}** ({score.correct}/{score.total})"
    return sorted(groups.items(), key=lambda kv: (kv[0] == "**all**", kv[0]))
