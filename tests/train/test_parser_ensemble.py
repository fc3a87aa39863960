"""``combine``: trained parser artefacts into one ensemble; what it refuses."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest

from dialnav.dialogue.neural import ARTEFACT_FILES, DEFAULT_MODEL_DIR, FORMAT, VOCAB, NeuralParser
from dialnav.errors import ConfigError, ModelError
from dialnav.plan import Plan
from dialnav.train.parser_ensemble import combine


def _fake(folder: Path, encoder: str = "e", **extra: Any) -> Path:
    """A single-network artefact of placeholder files (enough for ``combine``'s checks)."""
    folder.mkdir(parents=True)
    for name in ARTEFACT_FILES:
        (folder / name).write_text(encoder if name == "encoder.onnx" else name)
    meta = {"format": FORMAT, "vocab": list(VOCAB), "max_subwords": 128, "training": {}} | extra
    (folder / "parser.json").write_text(json.dumps(meta))
    return folder


def test_combine_writes_every_member_and_an_uncalibrated_gate(tmp_path: Path) -> None:
    a = _fake(tmp_path / "a", training={"steps": 5, "config": {"folds": [0, 1]}})
    b = _fake(tmp_path / "b", training={"steps": 7, "config": {"folds": [2]}})
    meta = combine([a, b], tmp_path / "ab")
    assert meta["members"] == [
        {"context": "context-1.onnx", "decoder": "decoder-1.onnx", "source": str(b)}
    ]
    assert (tmp_path / "ab" / "decoder-1.onnx").read_text() == "decoder.onnx"
    assert meta["training"]["config"]["folds"] == [0, 1, 2]
    assert meta["training"]["steps"] == [5, 7]
    assert meta["hint_margin"] is None  # the rule reading on every turn until calibrated
    assert meta["doubt_margins"] == {}
    assert json.loads((tmp_path / "ab" / "parser.json").read_text()) == meta


def test_combine_refuses_what_cannot_be_an_ensemble(tmp_path: Path) -> None:
    a, b = _fake(tmp_path / "a"), _fake(tmp_path / "b")
    with pytest.raises(ConfigError, match="two or more"):
        combine([a], tmp_path / "out")
    with pytest.raises(ConfigError, match="not empty"):
        combine([a, b], a)
    with pytest.raises(ModelError, match=r"do not share encoder\.onnx"):
        combine([a, _fake(tmp_path / "c", encoder="other")], tmp_path / "out")
    with pytest.raises(ModelError, match="an ensemble already"):
        combine(
            [a, _fake(tmp_path / "d", members=[{"context": "x", "decoder": "y"}])], tmp_path / "o"
        )
    (b / "decoder.onnx").unlink()
    with pytest.raises(ModelError, match=r"decoder\.onnx is missing"):
        combine([a, b], tmp_path / "out")
    assert not (tmp_path / "out").exists()  # nothing written for a refused ensemble


def test_an_ensemble_of_the_shipped_networks_reads_as_the_shipped_parser(tmp_path: Path) -> None:
    """Each shipped network (or the one, twice) as its own artefact, combined again, with the
    shipped gate: the same plans and margins as the shipped parser."""
    pytest.importorskip("onnxruntime")
    pytest.importorskip("tokenizers")
    meta = json.loads((DEFAULT_MODEL_DIR / "parser.json").read_text(encoding="utf-8"))
    networks = [("context.onnx", "decoder.onnx")]
    networks += [(m["context"], m["decoder"]) for m in meta.get("members", [])]
    if len(networks) == 1:
        networks *= 2  # an ensemble of one network twice reads as that network
    singles = []
    for k, (context, decoder) in enumerate(networks):
        single = tmp_path / f"single{k}"
        single.mkdir()
        for name in ("encoder.onnx", "tokenizer.json"):
            shutil.copyfile(DEFAULT_MODEL_DIR / name, single / name)
        shutil.copyfile(DEFAULT_MODEL_DIR / context, single / "context.onnx")
        shutil.copyfile(DEFAULT_MODEL_DIR / decoder, single / "decoder.onnx")
        own = {key: value for key, value in meta.items() if key != "members"}
        (single / "parser.json").write_text(json.dumps(own | {"training": {}}))
        singles.append(single)
    combined = combine(singles, tmp_path / "ensemble")
    gate = {key: meta[key] for key in ("hint_margin", "doubt_margins")}
    (tmp_path / "ensemble" / "parser.json").write_text(json.dumps(combined | gate))
    ensemble, shipped = NeuralParser.load(tmp_path / "ensemble"), NeuralParser.load()
    for text in ("go straight and it's the second door on your left", "turn right, no, left"):
        ours, theirs = (
            ensemble.candidates(Plan.unknown(), text),
            shipped.candidates(Plan.unknown(), text),
        )
        assert ours.plan == theirs.plan
        assert ours.hint == theirs.hint
        assert ours.margin == pytest.approx(theirs.margin, abs=1e-6)
        assert ensemble.parse(Plan.unknown(), text) == shipped.parse(Plan.unknown(), text)
