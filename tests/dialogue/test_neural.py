"""NeuralParser without weights: grammar-constrained decoding, loading errors, bad input."""

from __future__ import annotations

import importlib.util
import json
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.dialogue import RuleParser, make_parser
from dialnav.dialogue.neural import (
    ARTEFACT_FILES,
    DEFAULT_MODEL_DIR,
    FORMAT,
    MODEL_ENV,
    VOCAB,
    NeuralParser,
    NeuralParserConfig,
    model_dir,
    weights_installed,
)
from dialnav.dialogue.plan_grammar import END_OF_PLAN, allowed_next, state_of
from dialnav.dialogue.rules_doubt import Doubt
from dialnav.errors import ModelError, PlanError
from dialnav.plan import Plan

VALID = [
    "[?]",
    "[forward, goal-L]",
    "[?, goal-R]",
    "[forward, ?]",
    "[turn-around, turn-around, end, left, goal-F]",
    "[?, int-R, right, ?]",
    "[left, elbow, either, int-L, forward, goal-R, change-floor, right, ?]",
    "[?, change-floor, ?]",
    "[forward, int-L, left, goal-R, change-floor, ?, end, right, goal-L]",
]


@pytest.mark.parametrize("text", VALID)
def test_grammar_allows_every_valid_plan(text: str) -> None:
    plan = Plan.parse(text)
    for i, token in enumerate(plan.tokens):
        assert token in allowed_next(plan.tokens[:i], room=40)
    assert END_OF_PLAN in allowed_next(plan.tokens, room=40)


@pytest.mark.parametrize(
    ("prefix", "barred"),
    [
        ([], "goal-L"),  # a plan starts with a start direction or ?
        (["?"], "?"),  # [?, ?] says nothing
        (["forward"], END_OF_PLAN),  # a start needs a goal or ? after it
        (["forward", "int-L"], "right"),  # (int-L, right) has no command
        (["forward", "goal-L"], "end"),  # nothing follows a goal but change-floor
        (["forward", "end"], END_OF_PLAN),  # an intersection needs its direction
    ],
)
def test_grammar_bars_what_validate_rejects(prefix: list[str], barred: str) -> None:
    assert barred not in allowed_next(prefix, room=40)


def test_room_limit_offers_only_finishable_tokens() -> None:
    # after [forward, end] one concept of room is too little for a direction plus a tail
    assert allowed_next(["forward", "end"], room=1) == ()
    assert set(allowed_next(["forward"], room=1)) == {"goal-F", "goal-L", "goal-R", "?"}


def test_state_of_rejects_a_non_prefix() -> None:
    with pytest.raises(PlanError, match="position 1"):
        state_of(["forward", "left"])


@dataclass
class _Encoding:
    ids: list[int]
    type_ids: list[int]
    overflowing: list[Any] = field(default_factory=list)


class _Tokenizer:
    """Stands in for ``tokenizers.Tokenizer``: one id per word, truncation like the real one."""

    def __init__(self) -> None:
        self.limit = 512

    def enable_truncation(self, max_length: int, strategy: str) -> None:
        self.limit = max_length

    def no_padding(self) -> None:
        pass

    def encode(self, first: str, second: str) -> _Encoding:
        ids = [101, *(7 for _ in first.split()), 102, *(9 for _ in second.split()), 102]
        cut = ids[: self.limit]
        return _Encoding(cut, [0] * len(cut), [ids[self.limit :]] if len(ids) > self.limit else [])


class _Encoder:
    def run(self, _names: Any, feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        return [np.zeros((1, feeds["input_ids"].shape[1], 384), dtype=np.float32)]


class _Context:
    """Stands in for the context network: records the hint it was given."""

    def __init__(self) -> None:
        self.hints: list[list[int]] = []

    def run(self, _names: Any, feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        self.hints.append(feeds["hint"][0].tolist())
        n = sum(feeds[k].shape[1] for k in ("memory", "plan_in", "hint"))
        return [np.zeros((1, n, 8), dtype=np.float32)]


class _Decoder:
    """Returns the next row of ``logits`` at every step (cycling), whatever its input."""

    def __init__(self, logits: np.ndarray) -> None:
        self.logits, self.calls = logits, 0

    def run(self, _names: Any, feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        row = self.logits[self.calls % len(self.logits)]
        self.calls += 1
        return [row[None, :]]


def _parser(logits: np.ndarray, max_plan: int = 40, *, hint: bool = True) -> NeuralParser:
    return NeuralParser(
        (_Encoder(), _Context(), _Decoder(logits)),
        _Tokenizer(),
        NeuralParserConfig(max_plan=max_plan, hint=hint),
    )


@settings(max_examples=200, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    steps=st.integers(1, 12),
    max_plan=st.integers(1, 40),
    plan_in=st.sampled_from(VALID),
)
def test_decoding_random_logits_always_yields_a_valid_plan(
    seed: int, steps: int, max_plan: int, plan_in: str
) -> None:
    logits = np.random.default_rng(seed).normal(size=(steps, len(VOCAB))).astype(np.float32)
    logits[:, VOCAB.index(END_OF_PLAN)] -= 1.0  # long plans too, so the length limit is exercised
    result = _parser(logits, max_plan).parse(Plan.parse(plan_in), "go straight")
    assert isinstance(result.plan, Plan)  # Plan(...) validated it
    assert len(result.plan) <= max_plan


def test_decoding_follows_the_logits_where_the_grammar_allows() -> None:
    want = ["forward", "end", "left", "goal-R", END_OF_PLAN]
    logits = np.full((len(want), len(VOCAB)), -5.0, dtype=np.float32)
    for row, token in enumerate(want):
        logits[row, VOCAB.index(token)] = 5.0
    result = _parser(logits).parse(Plan.unknown(), "go to the end and turn left")
    assert result.plan == Plan.parse("[forward, end, left, goal-R]")
    assert result.question == "Got it. Thanks!"


def _rows(*scores: dict[str, float]) -> np.ndarray:
    """Decoder logits, one row per step: -10 for every concept but those named."""
    logits = np.full((len(scores), len(VOCAB)), -10.0, dtype=np.float32)
    for row, named in enumerate(scores):
        for token, value in named.items():
            logits[row, VOCAB.index(token)] = value
    return logits


def test_an_ensemble_decodes_the_members_average() -> None:
    """Member A is sure of forward (3 against 0), B leans to left (1 against 0): the average of
    their log-probabilities is forward's, though B alone would say left."""
    end = {END_OF_PLAN: 0.0, "?": -5.0}
    a = _Decoder(_rows({"forward": 3.0, "left": 0.0}, end, end))
    b = _Decoder(_rows({"forward": 0.0, "left": 1.0}, end, end))
    config = NeuralParserConfig(hint=False)
    ensemble = NeuralParser(
        (_Encoder(), _Context(), a), _Tokenizer(), config, more=[(_Context(), b)]
    )
    assert ensemble.read(Plan.unknown(), "go") == Plan.parse("[forward, ?]")
    alone = NeuralParser((_Encoder(), _Context(), _Decoder(b.logits)), _Tokenizer(), config)
    assert alone.read(Plan.unknown(), "go") == Plan.parse("[left, ?]")


def test_a_missing_ensemble_member_is_named(tmp_path: Path) -> None:
    for name in ARTEFACT_FILES:
        (tmp_path / name).write_text("x")
    meta = {"format": FORMAT, "vocab": list(VOCAB), "max_subwords": 128}
    meta["members"] = [{"context": "context-1.onnx", "decoder": "decoder-1.onnx"}]
    (tmp_path / "parser.json").write_text(json.dumps(meta))
    with pytest.raises(ModelError, match=r"context-1\.onnx is missing"):
        NeuralParser.load(tmp_path)


@pytest.mark.parametrize(
    "text",
    ["", "   ", "🙂🙂🙂", "\x00\x01\x1b\x7f\t\n", "¿?!…", "\x00\x01\x1b[2J", "\x1b[31m\x1b[0m"],
)
def test_text_without_words_keeps_the_plan(text: str) -> None:
    plan = Plan.parse("[forward, int-L, left, ?]")
    decoder = _Decoder(np.zeros((1, len(VOCAB)), dtype=np.float32))
    parser = NeuralParser((_Encoder(), _Context(), decoder), _Tokenizer())
    assert parser.parse(plan, text).plan == plan
    assert decoder.calls == 0


@pytest.mark.parametrize("hint", [True, False])
def test_the_rule_parsers_reading_is_the_hint(hint: bool) -> None:
    parser = _parser(np.zeros((1, len(VOCAB)), dtype=np.float32), hint=hint)
    parser.parse(Plan.unknown(), "go to the end and turn left, it's on your right")
    assert isinstance(parser.context, _Context)
    bos = VOCAB.index("<bos>")
    if hint:  # <bos> then RuleParser's plan [forward, end, left, goal-R]
        want = [bos, *(VOCAB.index(t) for t in ("forward", "end", "left", "goal-R"))]
        assert parser.context.hints == [want]
    else:  # <bos> alone: the network parses by itself
        assert parser.context.hints == [[bos]]


def test_a_hint_longer_than_the_network_writes_is_not_given() -> None:
    parser = _parser(np.zeros((1, len(VOCAB)), dtype=np.float32), max_plan=6)
    text = "turn around and take the first right " * 4  # RuleParser: 9 concepts
    assert len(RuleParser().parse(Plan.unknown(), text).plan) > 6
    assert len(parser.parse(Plan.unknown(), text).plan) <= 6
    assert isinstance(parser.context, _Context)
    assert parser.context.hints == [[VOCAB.index("<bos>")]]  # parsed alone


def test_a_current_plan_longer_than_the_networks_positions_keeps_the_rule_reading() -> None:
    parser = _parser(np.zeros((1, len(VOCAB)), dtype=np.float32))
    plan_in = Plan.parse("[" + ", ".join(["turn-around"] * 41 + ["?"]) + "]")
    want = RuleParser().parse(plan_in, "it is on your left").plan
    assert parser.parse(plan_in, "it is on your left").plan == want
    assert isinstance(parser.context, _Context)
    assert parser.context.hints == []  # the network never ran


def test_weights_installed_needs_every_file(tmp_path: Path) -> None:
    assert not weights_installed(tmp_path)
    for name in ARTEFACT_FILES:
        (tmp_path / name).write_text("x")
    assert weights_installed(tmp_path)
    (tmp_path / "context.onnx").unlink()
    assert not weights_installed(tmp_path)


def test_long_text_is_truncated_with_a_warning(caplog: pytest.LogCaptureFixture) -> None:
    logits = np.zeros((1, len(VOCAB)), dtype=np.float32)
    with caplog.at_level(logging.WARNING, logger="dialnav.dialogue"):
        result = _parser(logits).parse(Plan.unknown(), "left " * 20_000)  # 100 KB
    assert isinstance(result.plan, Plan)
    assert "only the first 200 are read" in caplog.text
    assert "word pieces" in caplog.text


def test_missing_weights_raise_model_error_naming_the_path(tmp_path: Path) -> None:
    with pytest.raises(ModelError, match=re.escape(str(tmp_path))):
        NeuralParser.load(tmp_path)


def test_wrong_format_is_refused(tmp_path: Path) -> None:
    for name in ARTEFACT_FILES:
        (tmp_path / name).write_text("x")
    (tmp_path / "parser.json").write_text(json.dumps({"format": "other", "vocab": []}))
    with pytest.raises(ModelError, match="format 'other'"):
        NeuralParser.load(tmp_path)


def test_registered_as_neural() -> None:
    try:
        parser = make_parser("neural")
    except ModelError as err:  # no shipped weights in this checkout
        assert "parser" in str(err)
    else:
        assert parser.name == "neural"


def _shipped() -> NeuralParser:
    pytest.importorskip("onnxruntime")
    pytest.importorskip("tokenizers")
    try:
        return NeuralParser.load()
    except ModelError:
        pytest.skip("no shipped neural parser weights")


@pytest.mark.parametrize(
    ("plan_in", "text"),
    [
        ("[?]", "go straight and it's the second door on your left"),
        ("[forward, int-L, left, ?]", "then it is on the right"),
        ("[?]", "no idea, sorry"),
        ("[?, goal-L]", "turn around and take the first right " * 30),
    ],
)
def test_shipped_model_keeps_the_contract(plan_in: str, text: str) -> None:
    parser = _shipped()
    first = parser.parse(Plan.parse(plan_in), text)
    again = parser.parse(Plan.parse(plan_in), text)
    assert first == again  # deterministic, no state between calls
    assert isinstance(first.plan, Plan)


@pytest.mark.parametrize(
    "text", ["go left \ud800 then right", "a\x00b", "右に曲がって", "x" * 100_000]
)
def test_odd_text_gives_a_valid_plan(text: str) -> None:
    logits = np.random.default_rng(0).normal(size=(8, len(VOCAB))).astype(np.float32)
    assert isinstance(_parser(logits).parse(Plan.unknown(), text).plan, Plan)


def test_the_environment_names_the_artefact_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``$DIALNAV_PARSER_MODEL`` points every ``--parser neural`` at a trained folder."""
    monkeypatch.setenv(MODEL_ENV, str(tmp_path))
    assert model_dir() == tmp_path
    assert model_dir(tmp_path / "other") == tmp_path / "other"  # an explicit folder wins
    with pytest.raises(ModelError, match=re.escape(str(tmp_path))):
        NeuralParser.load()
    monkeypatch.setenv(MODEL_ENV, " ")
    assert model_dir() == DEFAULT_MODEL_DIR


def _gated(logits: np.ndarray, doubt_margins: tuple[tuple[str, float], ...]) -> NeuralParser:
    """A parser whose sure readings are never replaced (the shipped gate's shape)."""
    config = NeuralParserConfig(hint_margin=float("inf"), doubt_margins=doubt_margins)
    return NeuralParser((_Encoder(), _Context(), _Decoder(logits)), _Tokenizer(), config)


def _writing(tokens: list[str]) -> np.ndarray:
    """Decoder logits that write ``tokens`` then end, whatever the context."""
    want = [*tokens, END_OF_PLAN]
    logits = np.full((len(want), len(VOCAB)), -5.0, dtype=np.float32)
    for row, token in enumerate(want):
        logits[row, VOCAB.index(token)] = 5.0
    return logits


def test_a_sure_rule_reading_is_kept_without_running_the_network() -> None:
    parser = _gated(_writing(["left", "goal-R"]), (("no-change", 0.0),))
    text = "go to the end and turn left, it's on your right"
    got = parser.parse(Plan.unknown(), text).plan
    assert got == RuleParser().parse(Plan.unknown(), text).plan
    assert isinstance(parser.context, _Context)
    assert parser.context.hints == []  # the network never ran


@pytest.mark.parametrize(
    ("margins", "network_wins"),
    [
        ((("no-change", -1e9),), True),  # any margin wins for this kind of doubt
        ((("no-change", 1e9),), False),  # no margin is enough
        ((("correction", -1e9),), False),  # another kind's margin: the sure default (never)
    ],
)
def test_a_doubtful_reading_uses_its_own_margin(
    margins: tuple[tuple[str, float], ...], network_wins: bool
) -> None:
    parser = _gated(_writing(["forward", "goal-L"]), margins)
    got = parser.parse(Plan.unknown(), "is it going to rain today").plan  # rules: no change
    assert got == (Plan.parse("[forward, goal-L]") if network_wins else Plan.unknown())


def test_margin_for_falls_back_to_the_hint_margin() -> None:
    config = NeuralParserConfig(hint_margin=3.0, doubt_margins=(("correction", 1.0),))
    assert config.margin_for(None) == 3.0
    assert config.margin_for(Doubt.CORRECTION) == 1.0
    assert config.margin_for(Doubt.NO_CHANGE) == 3.0


def test_candidates_name_the_rule_readings_doubt() -> None:
    parser = _gated(_writing(["forward", "goal-L"]), ())
    weighed = parser.candidates(Plan.unknown(), "take a left, no sorry, a right")
    assert weighed.doubt is Doubt.CORRECTION
    assert weighed.plan == Plan.parse("[forward, goal-L]")
    assert weighed.hint == RuleParser().parse(Plan.unknown(), "take a left, no sorry, a right").plan


def test_the_default_parser_is_neural_only_where_its_weights_are_installed(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from dialnav.dialogue import default_parser

    monkeypatch.setenv(MODEL_ENV, str(tmp_path))
    assert default_parser() == "rule"  # an empty folder: no weights
    for name in ARTEFACT_FILES:
        (tmp_path / name).write_text("x")
    runtime = all(importlib.util.find_spec(m) is not None for m in ("onnxruntime", "tokenizers"))
    assert default_parser() == ("neural" if runtime else "rule")
