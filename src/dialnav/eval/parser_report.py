"""The ``dialnav eval parser`` report: every parser side by side, as JSON and Markdown."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dialnav.dialogue import RuleParser, make_parser
from dialnav.errors import MissingExtraError, ModelError
from dialnav.eval.parser import (
    CorpusItem,
    ParserFactory,
    Score,
    cross_validate,
    group_rows,
    load_corpus_items,
    load_labelled,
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
) -> dict[str, Any]:
    """Score each named parser on whichever sets are given; returns the JSON-ready report."""
    report: dict[str, Any] = {"parsers": list(parsers), "sets": {}, "notes": []}
    for key, path, group in (("dev", dev, "source"), ("handwritten", handwritten, "style")):
        if path is None:
            report["notes"].append(f"{key}: no file given or found; skipped")
            continue
        items = load_labelled(path, group)
        rows: dict[str, Any] = {}
        for name in parsers:
            try:
                parser = make_parser(name)
            except (ModelError, MissingExtraError) as err:
                report["notes"].append(f"{key}: parser {name!r} skipped: {err}")
                continue
            score, ms = score_labelled(parser, items)
            rows[name] = {**score.to_json(), "ms_per_turn": ms}
        report["sets"][key] = {"path": str(path), "results": rows}
    if corpus is None:
        report["notes"].append("corpus: no --corpus given; cross-validation skipped")
    else:
        corpus_items = load_corpus_items(corpus)
        cv: dict[str, Any] = {}
        for name in parsers:
            trainer = TRAINERS.get(name)
            if trainer is None:
                report["notes"].append(f"corpus: parser {name!r} has no trainer; skipped")
                continue
            cv[name] = cross_validate(trainer, corpus_items)
        report["corpus"] = {"path": str(corpus), "samples": len(corpus_items), "results": cv}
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
        out += [
            f"### Generated corpus, leave-one-speaker-fold-out — `{corpus['path']}` "
            f"({corpus['samples']} samples)",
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
