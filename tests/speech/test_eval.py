"""The speech round-trip evaluation: generated directions, WER, plan accuracy, reports."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.errors import DataError
from dialnav.eval.speech import (
    SpeechEvalReport,
    direction_sentences,
    merge_reports,
    rescore_plans,
    run_speech_eval,
    word_errors,
)
from dialnav.plan import Plan
from dialnav.speech import Audio, Transcript


@pytest.mark.parametrize(
    ("ref", "hyp", "expected"),
    [
        ("turn left at the end", "turn left at the end", (0, 5)),
        ("turn left at the end", "Turn LEFT, at the end!", (0, 5)),
        ("turn left at the end", "turn lift at end", (2, 5)),
        ("turn left", "", (2, 2)),
        ("", "uh", (1, 0)),
        ("take the 2nd right", "take the second right", (0, 4)),
    ],
)
def test_word_errors(ref: str, hyp: str, expected: tuple[int, int]) -> None:
    assert word_errors(ref, hyp) == expected


@given(
    st.lists(st.sampled_from(["go", "left", "right", "the", "end"]), max_size=8),
    st.lists(st.sampled_from(["go", "left", "right", "the", "end"]), max_size=8),
)
def test_word_errors_is_an_edit_distance(a: list[str], b: list[str]) -> None:
    x, y = " ".join(a), " ".join(b)
    assert word_errors(x, y)[0] == word_errors(y, x)[0]
    assert abs(len(a) - len(b)) <= word_errors(x, y)[0] <= max(len(a), len(b))
    assert word_errors(x, x)[0] == 0


def test_direction_sentences_are_deterministic_varied_and_valid() -> None:
    first = direction_sentences(300, seed=4)
    assert first == direction_sentences(300, seed=4)
    assert first != direction_sentences(300, seed=5)
    assert len({text for text, _ in first}) > 250
    plans = [plan for _, plan in first]
    assert all(isinstance(p, Plan) and p.first_unknown() is None for p in plans)
    assert any("change-floor" in p.tokens for p in plans)
    assert any("take the second left" in t for t, _ in first)


def test_counted_turns_match_the_spec() -> None:
    for text, plan in direction_sentences(300, seed=1):
        if "take the second left" in text and len(plan.tokens) <= 6:
            assert plan.tokens[1:5] == ("int-L", "forward", "int-L", "left")
            return
    pytest.fail("no short 'second left' direction generated")


class ScriptTTS:
    """Audio whose length encodes the sentence index, so the fake ASR can 'hear' it."""

    name = "script"

    def __init__(self, texts: list[str]) -> None:
        self.texts = texts

    def synthesize(self, text: str) -> Audio:
        return Audio(np.full(100 * (self.texts.index(text) + 1), 0.2, np.float32), 16_000)


class ScriptASR:
    """Hears the sentence back exactly when the audio is clean, drops a word when noisy."""

    name = "script-asr"

    def __init__(self, texts: list[str]) -> None:
        self.texts = texts

    def transcribe(self, audio: Audio) -> Transcript:
        text = self.texts[len(audio) // 100 - 1]
        noisy = bool(np.any(audio.samples != np.float32(0.2)))
        return Transcript(text.rsplit(" ", 1)[0] if noisy else text, 1.0)


def test_run_speech_eval_scores_every_cell(tmp_path: Path) -> None:
    sentences = direction_sentences(6, seed=2)
    texts = [t for t, _ in sentences]
    gold = dict(sentences)

    def read_plan(text: str) -> Plan:  # a parser that knows the sentences word for word
        for t, p in gold.items():
            if text == t:
                return p
        return Plan.unknown()

    steps: list[int] = []
    report = run_speech_eval(
        sentences,
        [ScriptTTS(texts)],
        [ScriptASR(texts)],
        read_plan=read_plan,
        parser_name="lookup",
        on_step=lambda _report: steps.append(1),
    )
    assert len(steps) == 6
    clean, noisy = report.cells
    assert (clean.condition, noisy.condition) == ("clean", "snr20")
    assert clean.wer == 0.0
    assert clean.plan_accuracy == 1.0
    assert noisy.wer == pytest.approx(6 / noisy.reference_words)  # one word dropped each
    assert noisy.plan_accuracy == 0.0
    assert report.clean_text_accuracy == 1.0
    assert len(noisy.heard) == 6
    json_path, md_path = report.write(tmp_path / "out")
    data = json.loads(json_path.read_text())
    assert data["cells"][1]["wer"] == pytest.approx(noisy.wer)
    assert "| script-asr | script | snr20 |" in md_path.read_text()
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "speech_eval.json",
        "speech_eval.md",
    ]


def test_reports_merge_and_rescore(tmp_path: Path) -> None:
    sentences = direction_sentences(4, seed=3)
    texts = [t for t, _ in sentences]
    runs = []
    for snr in (20.0, 10.0):
        report = run_speech_eval(sentences, [ScriptTTS(texts)], [ScriptASR(texts)], snrs=[snr])
        report.cells = [c for c in report.cells if c.condition != "clean" or snr == 20.0]
        runs.append(SpeechEvalReport.from_json(json.loads(json.dumps(report.to_json()))))
    merged = merge_reports(runs)
    assert [c.condition for c in merged.cells] == ["clean", "snr20", "snr10"]
    assert merged.cells[0].plans_right is None  # no parser in those runs
    gold = dict(sentences)
    rescore_plans(merged, sentences, lambda text: gold.get(text, Plan.unknown()))
    assert [c.plans_right for c in merged.cells] == [4, 0, 0]
    assert [c.vs_clean for c in merged.cells] == [1.0, 0.0, 0.0]
    with pytest.raises(DataError, match="more than one run"):
        merge_reports([runs[0], runs[0]])
    with pytest.raises(DataError, match="not a speech evaluation report"):
        SpeechEvalReport.from_json({"cells": []})
