"""Parser evaluation: labelled sets, leave-one-speaker-fold-out, the report, the CLI."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import pytest

from dialnav.cli.main import main
from dialnav.dialogue import PARSERS, RuleParser
from dialnav.dialogue.protocol import ParseResult, result_for
from dialnav.errors import DataError
from dialnav.eval.parser import (
    CorpusItem,
    cross_validate,
    load_corpus_items,
    load_labelled,
    score_fold,
    score_labelled,
)
from dialnav.eval.parser_cv import calibration_fold
from dialnav.eval.parser_report import evaluate, to_markdown
from dialnav.plan import Plan

REPO = Path(__file__).resolve().parents[2]
DEV = REPO / "../shared/data/real_directions_dev.jsonl"
HANDWRITTEN = REPO / "eval_sets/handwritten-v0.jsonl"


def _labelled(tmp_path: Path) -> Path:
    def row(n: int, group: str, text: str, gold: list[str], **extra: object) -> dict[str, object]:
        return {"id": n, "source": group, "plan_in": ["?"], "text": text, "plan_out": gold, **extra}

    rows = [
        row(1, "a", "turn around", ["turn-around", "?"]),
        row(2, "a", "go left", ["right", "?"], alts=[["left", "?"]]),
        row(3, "b", "go straight", ["left", "?"]),
        row(4, "b", "go", ["?"], usable=False),
    ]
    path = tmp_path / "set.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    return path


def test_labelled_scores_count_alts_and_skip_unusable(tmp_path: Path) -> None:
    items = load_labelled(_labelled(tmp_path), "source")
    score, ms = score_labelled(RuleParser(), items)
    assert (score.correct, score.total) == (2, 3)
    assert score.groups == {"a": [2, 2], "b": [0, 1]}
    assert ms >= 0


def _corpus(tmp_path: Path) -> Path:
    folder = tmp_path / "corpus"
    folder.mkdir()
    rows = []
    for fold in range(5):
        for n, (text, plan_out, cat, source) in enumerate(
            [
                ("turn around", ["turn-around", "?"], "need-last", "generated"),
                ("it is on your left", ["?", "goal-L"], "need-first", "tts-asr"),
                ("blah", ["?"], "empty", "augmented:empty"),
            ]
        ):
            rows.append({
                "id": f"{fold}-{n}", "speaker": f"s{fold}", "fold": fold, "plan_in": ["?"],
                "text": text, "plan_out": ["left", "?"] if (fold, n) == (0, 0) else plan_out,
                "question": "", "category": cat, "source": source,
            })  # fmt: skip
    (folder / "shard-00000.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    return folder


def test_cross_validation_holds_the_test_fold_out(tmp_path: Path) -> None:
    items = load_corpus_items(_corpus(tmp_path))
    seen: list[set[int]] = []

    def make(train: Sequence[CorpusItem]) -> RuleParser:
        seen.append({it.fold for it in train})
        return RuleParser()

    cv = cross_validate(make, items)
    assert seen == [{1, 2, 3, 4}, {0, 2, 3, 4}, {0, 1, 3, 4}, {0, 1, 2, 4}, {0, 1, 2, 3}]
    assert cv["folds"]["0"] == pytest.approx(2 / 3)  # fold 0's gold for "turn around" differs
    assert cv["folds"]["1"] == 1.0
    assert cv["mean_fold_accuracy"] == pytest.approx((2 / 3 + 4) / 5)
    assert cv["tts_asr"]["correct"] == 5
    assert cv["tts_asr"]["total"] == 5
    assert cv["per_category"]["groups"]["need-last"]["correct"] == 4
    assert cv["relevance"]["correct"] == 15  # a wrong plan of the right category still asks well
    assert cv["relevance_to_plan"]["correct"] == 15  # every question asks about the parsed plan


@pytest.mark.parametrize(("fold", "accuracy"), [(0, 2 / 3), (3, 1.0)])
def test_score_fold_scores_one_fold_like_cross_validation(
    tmp_path: Path, fold: int, accuracy: float
) -> None:
    items = load_corpus_items(_corpus(tmp_path))
    scored = score_fold(RuleParser(), items, fold)
    assert scored["folds"] == {str(fold): pytest.approx(accuracy)}
    assert scored["mean_fold_accuracy"] == pytest.approx(accuracy)
    assert scored["per_category"]["total"] == 3
    assert scored["tts_asr"]["total"] == 1
    with pytest.raises(DataError, match="no samples of fold 7"):
        score_fold(RuleParser(), items, 7)


def test_the_calibration_fold_is_neither_the_test_fold_nor_shared() -> None:
    chosen = [calibration_fold(k) for k in range(5)]
    assert all(c != k for k, c in enumerate(chosen))
    assert sorted(chosen) == [0, 1, 2, 3, 4]  # each fold calibrates exactly one test


def test_eval_parser_cli_scores_one_fold(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "report"
    argv = ["eval", "parser", "--parser", "rule", "--corpus", str(_corpus(tmp_path)),
            "--fold", "0", "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    assert "held-out fold 0" in capsys.readouterr().out
    report = json.loads((out / "parser-eval.json").read_text())
    assert report["corpus"]["results"]["rule"]["folds"] == {"0": pytest.approx(2 / 3)}
    assert main(["eval", "parser", "--fold", "0", "--out", str(out)]) == 2
    assert "need --corpus" in capsys.readouterr().err


class _Deaf:
    """A parser that understands nothing: its questions ask about ``[?]``."""

    name = "deaf"

    def parse(self, plan_in: Plan, text: str) -> ParseResult:
        return result_for(Plan.unknown())


def test_relevance_against_gold_counts_wrong_categories_but_not_against_the_parse(
    tmp_path: Path,
) -> None:
    cv = cross_validate(lambda _train: _Deaf(), load_corpus_items(_corpus(tmp_path)))
    assert cv["relevance"]["correct"] == 5  # only the five empty samples are asked about rightly
    assert cv["relevance_to_plan"]["correct"] == 15  # the question always fits what was parsed


def test_generated_corpus_with_manifest_is_read_and_scored(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "corpus"
    try:
        code = main(["data", "dialogue", "--out", str(out), "--samples", "40", "--seed", "5"])
    except SystemExit:  # no "data dialogue" command in this checkout
        code = 2
    if code != 0:
        pytest.skip("the corpus generator is not available")
    capsys.readouterr()
    items = load_corpus_items(out)
    assert len(items) >= 40
    assert {it.fold for it in items} == {0, 1, 2, 3, 4}
    report = evaluate(["rule"], dev=None, handwritten=None, corpus=out)
    cv = report["corpus"]["results"]["rule"]
    assert cv["per_category"]["total"] == len(items)
    assert cv["tts_asr"]["total"] == sum(it.source == "tts-asr" for it in items)
    assert 0.0 <= cv["mean_fold_accuracy"] <= 1.0


def test_report_json_and_markdown(tmp_path: Path) -> None:
    path = _labelled(tmp_path)
    report = evaluate(["rule"], dev=path, handwritten=None, corpus=_corpus(tmp_path))
    assert report["sets"]["dev"]["results"]["rule"]["correct"] == 2
    assert report["corpus"]["samples"] == 15
    text = to_markdown(report)
    assert "| **all** | **66.7%** (2/3) |" in text
    assert "| mean over folds | 93.3% |" in text
    assert "handwritten: no file given" in text


def test_eval_parser_cli_writes_markdown_and_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "report"
    argv = ["eval", "parser", "--dev", str(_labelled(tmp_path)), "--handwritten", str(HANDWRITTEN),
            "--corpus", str(_corpus(tmp_path)), "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "# Parser evaluation" in printed
    assert (out / "parser-eval.md").read_text().startswith("# Parser evaluation")
    assert json.loads((out / "parser-eval.json").read_text())["parsers"] == sorted(PARSERS)


def test_eval_parser_cli_bad_paths(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["eval", "parser", "--dev", str(tmp_path / "nope.jsonl")]) == 2
    assert "does not exist" in capsys.readouterr().err
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": 1, "text": "x", "plan_out": ["banana"]}\n')
    assert main(["eval", "parser", "--dev", str(bad), "--out", str(tmp_path / "r")]) == 2
    assert "bad.jsonl:1: bad labelled item" in capsys.readouterr().err


def test_handwritten_set_is_well_formed_and_rule_parser_scores_it() -> None:
    items = load_labelled(HANDWRITTEN, "style")
    assert len(items) >= 100
    assert len({it.id for it in items}) == len(items)
    assert sum(it.plan_in.tokens != ("?",) for it in items) >= 20  # follow-on turns
    score, _ = score_labelled(RuleParser(), items)
    assert score.accuracy >= 0.90


@pytest.mark.skipif(not DEV.is_file(), reason="shared/data is not beside the checkout")
def test_rule_parser_on_real_directions() -> None:
    score, _ = score_labelled(RuleParser(), load_labelled(DEV, "source"))
    assert score.total > 100
    assert score.accuracy >= 0.85
