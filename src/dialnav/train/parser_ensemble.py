"""Combine trained neural-parser artefacts into one ensemble (``dialnav train parser-ensemble``).

Networks trained on different data or seeds err in different places; averaging their
log-probabilities at every decoding step (:class:`~dialnav.dialogue.neural.NeuralParser`) reads
more turns right than either alone. The members must share the frozen encoder and its tokenizer
(byte for byte) and the plan vocabulary, so one encoder pass serves them all. The ensemble's
gate is not calibrated here: until ``dialnav train parser --calibrate-only`` chooses its margins,
it returns the rule parser's reading on every turn.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dialnav.data.dialogue.shards import write_atomic
from dialnav.dialogue.neural import ARTEFACT_FILES, FORMAT, VOCAB
from dialnav.errors import ConfigError, ModelError
from dialnav.train.parser_features import file_hash

__all__ = ["combine"]

_SHARED = ("encoder.onnx", "tokenizer.json")  # what every member must have the same
# Training-record fields `dialnav train parser` prints: the ensemble's lists each member's.
_LISTED = ("steps", "final_loss", "encode_seconds", "train_seconds")


def combine(models: Sequence[Path], out: Path) -> dict[str, Any]:
    """Write the ensemble of the artefacts in ``models`` (two or more) to ``out`` (a new or empty
    folder) and return its ``parser.json``."""
    if len(models) < 2:
        raise ConfigError(f"an ensemble needs two or more models, got {len(models)}")
    if out.exists() and any(out.iterdir()):
        raise ConfigError(f"{out} is not empty; an ensemble is written to a new folder")
    metas = [_artefact(model) for model in models]
    for name in _SHARED:
        digests = {file_hash(model / name) for model in models}
        if len(digests) > 1:
            raise ModelError(f"the models do not share {name}: an ensemble's members must")
    if len({meta["max_subwords"] for meta in metas}) > 1:
        raise ModelError("the models read different input lengths (max_subwords)")
    out.mkdir(parents=True, exist_ok=True)
    for name in (*_SHARED, "context.onnx", "decoder.onnx"):
        shutil.copyfile(models[0] / name, out / name)
    members = []
    for k, model in enumerate(models[1:], 1):
        member = {"context": f"context-{k}.onnx", "decoder": f"decoder-{k}.onnx"}
        shutil.copyfile(model / "context.onnx", out / member["context"])
        shutil.copyfile(model / "decoder.onnx", out / member["decoder"])
        members.append(member | {"source": str(model)})
    records = [meta["training"] for meta in metas]
    folds = sorted({f for r in records for f in r.get("config", {}).get("folds", [])})
    meta = {
        "format": FORMAT,
        "vocab": list(VOCAB),
        "max_subwords": metas[0]["max_subwords"],
        "encoder": metas[0].get("encoder", ""),
        "training": {
            "config": {"folds": folds},
            "sources": [str(model) for model in models],
            "members": records,
            **{key: [r.get(key) for r in records] for key in _LISTED},
        },
        "members": members,
        "hint_margin": None,  # not calibrated: the rule reading on every turn
        "doubt_margins": {},
    }
    write_atomic(out / "parser.json", (json.dumps(meta, indent=2) + "\n").encode())
    return meta


def _artefact(model: Path) -> dict[str, Any]:
    """The ``parser.json`` of the single-network artefact in ``model`` (``ModelError`` if it is
    incomplete, of another format, or itself an ensemble)."""
    for name in ARTEFACT_FILES:
        if not (model / name).is_file():
            raise ModelError(f"{model} is not a neural parser artefact: {name} is missing")
    try:
        meta: dict[str, Any] = json.loads((model / "parser.json").read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as err:
        raise ModelError(f"cannot read {model / 'parser.json'}: {err}") from err
    if meta.get("format") != FORMAT or tuple(meta.get("vocab", ())) != VOCAB:
        raise ModelError(f"{model} is format {meta.get('format')!r}; this dialnav reads {FORMAT!r}")
    if meta.get("members"):
        raise ModelError(f"{model} is an ensemble already; combine its single-network sources")
    if "training" not in meta:
        raise ModelError(f"{model / 'parser.json'} has no training record")
    return meta
