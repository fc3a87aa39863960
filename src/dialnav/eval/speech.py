"""Speech round trip: directions spoken by each voice (clean and noisy), recognised, scored.

For every (recogniser × voice × condition) it reports the word error rate and, given a parser,
the plan accuracy after recognition next to the accuracy on the clean text (issue 6's bar:
Whisper on piper keeps ≥ 90% of the clean-text accuracy). The directions are generated from the
plan language (:func:`direction_sentences`), each with its gold plan.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.errors import DataError
from dialnav.plan import Plan
from dialnav.speech import ASR, TTS, Audio, add_white_noise, words

__all__ = [
    "SPEECH_EVAL_VERSION",
    "Cell",
    "SpeechEvalReport",
    "direction_sentences",
    "merge_reports",
    "rescore_plans",
    "run_speech_eval",
    "word_errors",
]

SPEECH_EVAL_VERSION = "speech-roundtrip-v0"
CLEAN = "clean"

PlanReader = Callable[[str], Plan]  # transcript → plan (a parser's first turn)

# -- directions from the plan language -------------------------------------------------------
_START = {
    "forward": ["go straight", "head down the hall", "go forward", "walk straight ahead"],
    "turn-around": ["turn around", "turn around and go back"],
    "left": ["go left", "head left", "turn left out of here"],
    "right": ["go right", "head right", "turn right out of here"],
}
_PAIR = {
    ("end", "left"): ["turn left at the end of the hall", "at the end of the hallway go left"],
    ("end", "right"): ["turn right at the end of the hall", "at the end of the hallway go right"],
    ("int-L", "forward"): ["go past the hallway on your left", "pass the opening on the left"],
    ("int-R", "forward"): ["go past the hallway on your right", "pass the opening on the right"],
    ("elbow", "left"): ["follow the hallway around to the left"],
    ("elbow", "right"): ["follow the hallway around to the right"],
    ("elbow", "either"): ["follow the hallway around the corner"],
}
_TAKE = {"int-L": "left", "int-R": "right"}
_ORDINALS = ["first", "second", "third"]
_GOAL = {
    "goal-F": ["it is straight ahead", "the room is right in front of you"],
    "goal-L": ["it is on your left", "the office will be on the left"],
    "goal-R": ["it is on your right", "the office will be on the right"],
}
_THEN = ["then", "and then", "after that"]
_FLOORS = ["two", "three", "four", "five"]


def _sample_segment(rng: np.random.Generator, goal: str | None = None) -> list[str]:
    tokens = [str(rng.choice(list(_START)))]
    for _ in range(int(rng.integers(0, 3))):
        if rng.random() < 0.35:  # a counted turn: pass k branches on that side, take the next
            side = str(rng.choice(list(_TAKE)))
            for _ in range(int(rng.integers(0, 3))):
                tokens += [side, "forward"]
            tokens += [side, _TAKE[side]]
        else:
            tokens += list(_PAIR_KEYS[int(rng.integers(len(_PAIR_KEYS)))])
    return [*tokens, goal or str(rng.choice(list(_GOAL)))]


_PAIR_KEYS = sorted(_PAIR)


def _render_segment(tokens: list[str], rng: np.random.Generator) -> list[str]:
    """Clauses speaking ``tokens`` (a segment without the goal), counting passed branches."""
    clauses = [str(rng.choice(_START[tokens[0]]))]
    pairs = [(tokens[i], tokens[i + 1]) for i in range(1, len(tokens) - 1, 2)]
    i = 0
    while i < len(pairs):
        side = pairs[i][0]
        run = 0
        while i + run < len(pairs) and pairs[i + run] == (side, "forward") and side in _TAKE:
            run += 1
        counted = run < len(_ORDINALS) and i + run < len(pairs)
        if side in _TAKE and counted and pairs[i + run] == (side, _TAKE[side]):
            clauses.append(f"take the {_ORDINALS[run]} {_TAKE[side]}")
            i += run + 1
        else:
            clauses.append(str(rng.choice(_PAIR[pairs[i]])))
            i += 1
    return clauses


def direction_sentences(n: int, seed: int = 0) -> list[tuple[str, Plan]]:
    """``n`` spoken-style directions with their gold plans, deterministic for a ``seed``.

    About one in eight goes through the elevator (``change-floor``).
    """
    rng = np.random.default_rng(seed)
    out: list[tuple[str, Plan]] = []
    while len(out) < n:
        if rng.random() < 0.125:
            first, second = _sample_segment(rng, "goal-F"), _sample_segment(rng)
            floor = str(rng.choice(_FLOORS))
            clauses = [
                *_render_segment(first[:-1], rng)[:1],
                "the elevator is straight ahead",
                f"take it to floor {floor}",
                *_render_segment(second[:-1], rng),
                str(rng.choice(_GOAL[second[-1]])),
            ]
            plan = Plan.of([first[0], "goal-F", "change-floor", *second])
        else:
            tokens = _sample_segment(rng)
            clauses = [*_render_segment(tokens[:-1], rng), str(rng.choice(_GOAL[tokens[-1]]))]
            plan = Plan.of(tokens)
        text = clauses[0]
        for clause in clauses[1:]:
            text += f" {rng.choice(_THEN)} {clause}"
        out.append((text[0].upper() + text[1:] + ".", plan))
    return out


# -- scoring ------------------------------------------------------------------------------------
def word_errors(reference: str, hypothesis: str) -> tuple[int, int]:
    """(word edits, reference words) between two texts in spoken form (Levenshtein on words)."""
    ref, hyp = words(reference), words(hypothesis)
    row = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, start=1):
        prev, row[0] = row[0], i
        for j, h in enumerate(hyp, start=1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (r != h))
    return row[-1], len(ref)


@dataclass
class Cell:
    """Scores of one recogniser on one voice in one condition (``clean`` or ``snr20`` …)."""

    asr: str
    voice: str
    condition: str
    utterances: int = 0
    word_edits: int = 0
    reference_words: int = 0
    exact: int = 0  # transcripts equal to the reference in spoken form
    plans_right: int | None = None  # parsed transcript == gold plan (None: no parser given)
    clean_plans_right: int | None = None  # parsed original text == gold, same utterances
    seconds: float = 0.0  # recognition time, summed
    audio_seconds: float = 0.0
    heard: list[str] = field(default_factory=list)  # the transcripts, in sentence order

    @property
    def wer(self) -> float:
        """Word error rate over the cell."""
        return self.word_edits / max(self.reference_words, 1)

    @property
    def plan_accuracy(self) -> float | None:
        """Share of utterances whose recognised text parsed to the gold plan."""
        return None if self.plans_right is None else self.plans_right / max(self.utterances, 1)

    @property
    def vs_clean(self) -> float | None:
        """Plan accuracy after recognition over the accuracy on the same sentences' clean text."""
        if self.plans_right is None or not self.clean_plans_right:
            return None
        return self.plans_right / self.clean_plans_right

    @classmethod
    def from_json(cls, obj: dict[str, Any]) -> Cell:
        """A cell from its :meth:`SpeechEvalReport.to_json` form (derived rates ignored)."""
        names = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in obj.items() if k in names})


@dataclass
class SpeechEvalReport:
    """The whole evaluation: one :class:`Cell` per (recogniser, voice, condition)."""

    sentences: int
    seed: int
    parser: str | None
    clean_text_plans_right: int | None
    cells: list[Cell] = field(default_factory=list)
    examples: list[dict[str, str]] = field(default_factory=list)  # a few misrecognitions
    source: str = "generated"  # where the directions came from
    version: str = SPEECH_EVAL_VERSION

    @property
    def clean_text_accuracy(self) -> float | None:
        """Plan accuracy of the parser on the original (unspoken) text."""
        if self.clean_text_plans_right is None:
            return None
        return self.clean_text_plans_right / max(self.sentences, 1)

    def to_json(self) -> dict[str, object]:
        """JSON-ready summary (cells with their derived rates)."""
        cells = [
            {
                **asdict(c),
                "wer": c.wer,
                "plan_accuracy": c.plan_accuracy,
                "vs_clean": c.vs_clean,
                "real_time_factor": c.seconds / max(c.audio_seconds, 1e-9),
            }
            for c in self.cells
        ]
        return {
            "version": self.version,
            "sentences": self.sentences,
            "seed": self.seed,
            "source": self.source,
            "parser": self.parser,
            "clean_text_accuracy": self.clean_text_accuracy,
            "cells": cells,
            "examples": self.examples,
        }

    def to_markdown(self) -> str:
        """A table per cell: WER, exact transcripts, plan accuracy (and its ratio to clean text)."""
        clean = self.clean_text_accuracy
        lines = [
            f"# Speech round trip ({self.version})",
            "",
            f"{self.sentences} directions ({self.source}, seed {self.seed}), spoken by each "
            "voice, clean and with white noise, recognised (a partial run counts fewer).",
            "",
        ]
        if clean is not None:
            lines += [f"Plan accuracy of `{self.parser}` on the clean text: {clean:.1%}.", ""]
        lines += [
            "| ASR | voice | condition | utterances | WER | exact | plan acc. | vs clean | RTF |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for c in self.cells:
            acc = c.plan_accuracy
            acc_s = "n/a" if acc is None else f"{acc:.1%}"
            ratio = "n/a" if c.vs_clean is None else f"{c.vs_clean:.1%}"
            rtf = c.seconds / max(c.audio_seconds, 1e-9)
            lines.append(
                f"| {c.asr} | {c.voice} | {c.condition} | {c.utterances} | {c.wer:.1%} | "
                f"{c.exact / max(c.utterances, 1):.1%} | {acc_s} | {ratio} | {rtf:.2f} |"
            )
        if self.examples:
            lines += ["", "## Some misrecognitions", ""]
            lines += [
                f"- {e['asr']}/{e['voice']}/{e['condition']}: “{e['reference']}” → “{e['heard']}”"
                for e in self.examples
            ]
        return "\n".join(lines) + "\n"

    @classmethod
    def from_json(cls, obj: dict[str, Any]) -> SpeechEvalReport:
        """A report read back from :meth:`to_json` (e.g. to merge runs made separately)."""
        try:
            return cls(
                sentences=int(obj["sentences"]),
                seed=int(obj["seed"]),
                parser=obj["parser"],
                clean_text_plans_right=(
                    None
                    if obj["clean_text_accuracy"] is None
                    else round(obj["clean_text_accuracy"] * int(obj["sentences"]))
                ),
                cells=[Cell.from_json(c) for c in obj["cells"]],
                examples=list(obj["examples"]),
                source=str(obj["source"]),
                version=str(obj["version"]),
            )
        except (KeyError, TypeError, ValueError) as err:
            raise DataError(f"not a speech evaluation report: {err!r}") from err

    def write(self, folder: Path) -> tuple[Path, Path]:
        """Write ``speech_eval.json`` and ``speech_eval.md`` into ``folder`` (atomically)."""
        folder.mkdir(parents=True, exist_ok=True)
        paths = folder / "speech_eval.json", folder / "speech_eval.md"
        texts = json.dumps(self.to_json(), indent=2) + "\n", self.to_markdown()
        for path, text in zip(paths, texts, strict=True):
            tmp = path.with_name(f".{path.name}.tmp")
            tmp.write_text(text, encoding="utf-8")
            tmp.replace(path)
        return paths


# -- the run --------------------------------------------------------------------------------------
def _conditions(
    audio: Audio, snrs: Sequence[float], rng: np.random.Generator
) -> Iterator[tuple[str, Audio]]:
    yield CLEAN, audio
    for snr in snrs:
        yield f"snr{snr:g}", add_white_noise(audio, snr, rng)


def run_speech_eval(
    sentences: Sequence[tuple[str, Plan]],
    voices: Sequence[TTS],
    recognisers: Sequence[ASR],
    *,
    snrs: Sequence[float] = (20.0,),
    read_plan: PlanReader | None = None,
    parser_name: str | None = None,
    source: str = "generated",
    seed: int = 0,
    max_examples: int = 12,
    on_step: Callable[[SpeechEvalReport], None] | None = None,
) -> SpeechEvalReport:
    """Speak every sentence with every voice, add noise, recognise with every recogniser.

    ``on_step(report)`` is called after each sentence × voice (all its recognitions) with the
    report so far, for progress and checkpoints.
    """
    rng = np.random.default_rng(seed)
    clean_ok = [read_plan(text) == gold for text, gold in sentences] if read_plan else []
    clean_right = sum(clean_ok) if read_plan else None
    report = SpeechEvalReport(len(sentences), seed, parser_name, clean_right, source=source)
    cells: dict[tuple[str, str, str], Cell] = {}
    for voice in voices:
        for index, (text, gold) in enumerate(sentences):
            for condition, audio in _conditions(voice.synthesize(text), snrs, rng):
                for asr in recognisers:
                    key = (asr.name, voice.name, condition)
                    if key not in cells:
                        cells[key] = Cell(*key)
                        report.cells.append(cells[key])  # so a partial report shows it
                    cell = cells[key]
                    start = time.perf_counter()
                    heard = asr.transcribe(audio).text
                    cell.seconds += time.perf_counter() - start
                    cell.heard.append(heard)
                    cell.audio_seconds += audio.duration
                    edits, n_words = word_errors(text, heard)
                    cell.utterances += 1
                    cell.word_edits += edits
                    cell.reference_words += n_words
                    cell.exact += edits == 0
                    if read_plan is not None:
                        cell.plans_right = (cell.plans_right or 0) + (read_plan(heard) == gold)
                        cell.clean_plans_right = (cell.clean_plans_right or 0) + clean_ok[index]
                    if edits and len(report.examples) < max_examples:
                        report.examples.append(
                            {
                                "asr": asr.name,
                                "voice": voice.name,
                                "condition": condition,
                                "reference": text,
                                "heard": heard,
                            }
                        )
            if on_step is not None:
                on_step(report)
    return report


def merge_reports(reports: Sequence[SpeechEvalReport]) -> SpeechEvalReport:
    """One report from runs over the same directions (e.g. one run per recogniser)."""
    if not reports:
        raise DataError("no speech evaluation reports to merge")
    first = reports[0]
    same = ("sentences", "seed", "source", "parser", "version")
    for other in reports[1:]:
        for name in same:
            if getattr(other, name) != getattr(first, name):
                raise DataError(
                    f"cannot merge runs with different {name}: "
                    f"{getattr(first, name)!r} vs {getattr(other, name)!r}"
                )
    merged = SpeechEvalReport(
        first.sentences,
        first.seed,
        first.parser,
        first.clean_text_plans_right,
        source=first.source,
    )
    seen: set[tuple[str, str, str]] = set()
    for report in reports:
        for cell in report.cells:
            key = (cell.asr, cell.voice, cell.condition)
            if key in seen:
                raise DataError(f"cell {'/'.join(key)} is in more than one run")
            seen.add(key)
            merged.cells.append(cell)
        merged.examples += report.examples
    return merged


def rescore_plans(
    report: SpeechEvalReport, sentences: Sequence[tuple[str, Plan]], read_plan: PlanReader
) -> None:
    """Recompute every plan count of ``report`` from its stored transcripts with ``read_plan``."""
    clean_ok = [read_plan(text) == gold for text, gold in sentences]
    report.clean_text_plans_right = sum(clean_ok)
    for cell in report.cells:
        if len(cell.heard) > len(sentences):
            raise DataError(f"cell {cell.asr}/{cell.voice} has more transcripts than sentences")
        golds = [gold for _, gold in sentences[: len(cell.heard)]]
        cell.plans_right = sum(read_plan(h) == g for h, g in zip(cell.heard, golds, strict=True))
        cell.clean_plans_right = sum(clean_ok[: len(cell.heard)])
