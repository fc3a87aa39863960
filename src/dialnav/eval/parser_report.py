"""The ``dialnav eval parser`` report: every parser side by side, as JSON and Markdown."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from dialnav.dialogue import Parser, RuleParser, make_parser
from dialnav.errors import MissingExtraError, ModelError
from dialnav.eval.parser import (
    CorpusItem,
    ParserFactory,
    Score,
    cross_validate,
    group_rows,
    load_corpus_items,
    load_labelled,
    score_fold,
    score_labelled,
)

__all__ = ["TRAINERS", "evaluate", "to_markdown"]


def _rule(_train: Sequence[CorpusItem]) -> RuleParser:
    return RuleParser()  # nothing to learn: the same rules for every fold


# name → how to make that parser from the training folds (cross-validation).
TRAINERS: dict[str, ParserFactory] = {"rule": _rule}


def evaluate(
    parsers: Sequence[str],
    *,
    dev: Path | None,
    handwritten: Path | None,
    corpus: Path | None,
    fold: int | None = None,
    trainers: Mapping[str, ParserFactory] | None = None,
) -> dict[str, Any]:
    """Score each named parser on whichever sets are given; returns the JSON-ready report.

    With a ``corpus``: cross-validation of every parser with a trainer (:data:`TRAINERS`, plus
    ``trainers``), or, with ``fold``, the parsers as they are on that held-out fold only.
    """
    report: dict[str, Any] = {"parsers": list(parsers), "sets": {}, "notes": []}
    made: dict[str, Parser] = {}
    for name in parsers:
        try:
            made[name] = make_parser(name)
        except (ModelError, MissingExtraError) as err:
            report["notes"].append(f"parser {name!r} skipped where it is used as it is: {err}")
    for key, path, group in (("dev", dev, "source"), ("handwritten", handwritten, "style")):
        if path is None:
            report["notes"].append(f"{key}: no file given or found; skipped")
            continue
        items = load_labelled(path, group)
        rows: dict[str, Any] = {}
        for name, parser in made.items():
            score, ms = score_labelled(parser, items)
            rows[name] = {**score.to_json(), "ms_per_turn": ms}
        report["sets"][key] = {"path": str(path), "results": rows}
    if corpus is None:
        report["notes"].append("corpus: no --corpus given; cross-validation skipped")
        return report
    corpus_items = load_corpus_items(corpus)
    results: dict[str, Any] = {}
    if fold is not None:
        for name, parser in made.items():
            results[name] = score_fold(parser, corpus_items, fold)
        report["notes"].append(
            f"corpus: fold {fold} only, each parser as it is (its training and calibration "
            "folds must exclude it)"
        )
    else:
        available = {**TRAINERS, **(trainers or {})}
        for name in parsers:
            trainer = available.get(name)
            if trainer is None:
                report["notes"].append(f"corpus: parser {name!r} has no trainer; skipped")
                continue
            results[name] = cross_validate(trainer, corpus_items)
    report["corpus"] = {
        "path": str(corpus),
        "samples": len(corpus_items),
        "fold": fold,
        "results": results,
    }
    return report


def _score(obj: dict[str, Any]) -> Score:
    score = Score(obj["correct"], obj["total"])
    score.groups = {g: [v["correct"], v["total"]] for g, v in obj["groups"].items()}
    return score


def _table(title: str, scores: dict[str, Score], extra: dict[str, str] | None = None) -> list[str]:
    names = list(scores)
    lines = [f"### {title}", "", "| | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for group, cells in group_rows(scores):
        lines.append(f"| {group} | " + " | ".join(cells.get(n, "–") for n in names) + " |")
    if extra:
        lines.append("| ms / turn | " + " | ".join(extra.get(n, "–") for n in names) + " |")
    return [*lines, ""]


def to_markdown(report: dict[str, Any]) -> str:
    """The report as Markdown tables: one column per parser."""
    out = ["# Parser evaluation", ""]
    titles = {
        "dev": "Real directions (dev set, usable items, by source)",
        "handwritten": "Hand-written set (by style)",
    }
    for key, block in report["sets"].items():
        scores = {n: _score(r) for n, r in block["results"].items()}
        ms = {n: f"{r['ms_per_turn']:.3f}" for n, r in block["results"].items()}
        out += _table(f"{titles[key]} — `{block['path']}`", scores, ms)
    corpus = report.get("corpus")
    if corpus and corpus["results"]:
        res = corpus["results"]
        names = list(res)
        kind = (
            f"held-out fold {corpus['fold']}"
            if corpus.get("fold") is not None
            else "leave-one-speaker-fold-out"
        )
        out += [
            f"### Generated corpus, {kind} — `{corpus['path']}` ({corpus['samples']} samples)",
            "",
            "| | " + " | ".join(names) + " |",
            "|---" * (len(names) + 1) + "|",
            "| mean over folds | "
            + " | ".join(f"{res[n]['mean_fold_accuracy']:.1%}" for n in names)
            + " |",
        ]
        for fold in sorted({f for n in names for f in res[n]["folds"]}):
            cells = (f"{res[n]['folds'].get(fold, float('nan')):.1%}" for n in names)
            out.append(f"| fold {fold} | " + " | ".join(cells) + " |")
        cats = sorted({c for n in names for c in res[n]["per_category"]["groups"]})
        for cat in cats:
            cells = (_cell(res[n]["per_category"]["groups"].get(cat)) for n in names)
            out.append(f"| {cat} | " + " | ".join(cells) + " |")
        out.append(
            "| tts-asr shard | " + " | ".join(_cell(res[n]["tts_asr"]) for n in names) + " |"
        )
        for key, label in (
            ("relevance", "follow-up relevance (vs gold category)"),
            ("relevance_to_plan", "follow-up relevance (to the parsed plan)"),
        ):
            cells = (_cell(res[n].get(key)) for n in names)
            out.append(f"| {label} | " + " | ".join(cells) + " |")
        out.append("")
    if report["notes"]:
        out += ["Notes:", "", *(f"- {note}" for note in report["notes"]), ""]
    return "\n".join(out)


def _cell(obj: dict[str, Any] | None) -> str:
    if not obj or not obj.get("total"):
        return "–"
    return f"{obj['accuracy']:.1%} ({obj['correct']}/{obj['total']})"
