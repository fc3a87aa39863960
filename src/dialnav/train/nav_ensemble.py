"""``dialnav train nav --seeds A B …``: networks trained with different seeds on the same data,
exported as one ONNX graph that averages their goals and status logits.

The artefact has the single network's inputs, outputs and metadata keys, so
:class:`~dialnav.nav.cnn.CnnPolicy` loads it unchanged. Each member trains (and resumes) in its
own folder ``OUT/seed-N`` exactly as ``dialnav train nav --seed N`` would; the ensemble is
built from the members' ``best.pt``, scored on the same validation split, and written to
``OUT/nav-cnn.onnx`` with ``OUT/summary.json``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from dialnav._optional import require
from dialnav.data.nav.record import STORE_CROP
from dialnav.data.nav.shards import atomic_write, load_manifest
from dialnav.errors import ConfigError, ModelError
from dialnav.nav.crop import CropConfig
from dialnav.train.nav import (
    EXPORT_NAME,
    ModelArgs,
    Reporter,
    TrainConfig,
    evaluate,
    load_splits,
    train_nav,
)
from dialnav.train.nav_export import checkpoint_metadata, export_model, network_of
from dialnav.train.nav_model import build_ensemble, load_checkpoint, model_args_of

__all__ = ["member_dir", "train_ensemble"]


def member_dir(out_dir: str | Path, seed: int) -> Path:
    """The run folder of the member trained with ``seed``."""
    return Path(out_dir) / f"seed-{seed}"


def train_ensemble(
    data_dir: str | Path,
    out_dir: str | Path,
    seeds: Sequence[int],
    cfg: TrainConfig | None = None,
    *,
    args: ModelArgs | None = None,
    reporter: Reporter | None = None,
) -> dict[str, Any]:
    """Train (or resume, or reuse) one network per seed, then export their average.

    Returns the summary: the ensemble's validation metrics (``best``), each member's summary,
    and ``train_seconds`` summed over the members (the time to train the ensemble from scratch).
    """
    if len(seeds) < 2 or len(set(seeds)) != len(seeds):
        raise ConfigError(f"an ensemble needs two or more different seeds, got {list(seeds)}")
    torch = require("torch", "train")
    cfg = cfg or TrainConfig()
    members = [
        train_nav(data_dir, member_dir(out_dir, s), replace(cfg, seed=s), args, reporter)
        for s in seeds
    ]
    states = [load_checkpoint(member_dir(out_dir, s) / "best.pt") for s in seeds]
    if len({st["data"]["manifest_hash"] for st in states}) != 1:
        raise ModelError(f"the members in {out_dir} were trained on different data")
    if len({model_args_of(st) for st in states}) != 1:
        raise ModelError(f"the members in {out_dir} are networks of different shapes")
    margs = model_args_of(states[0])
    model = build_ensemble([network_of(st) for st in states])
    data = Path(data_dir)
    _, val = load_splits(data, load_manifest(data), cfg)
    crop = CropConfig(size=margs.crop, resolution=STORE_CROP.resolution)
    torch.set_num_threads(cfg.threads)
    metrics = evaluate(torch, model, val, crop)
    seconds = sum(m["train_seconds"] for m in members)
    info = [
        {"seed": s, "epoch": st["best"]["epoch"], "val_metrics": st["best"]}
        | {"train_seconds": round(m["train_seconds"], 1)}
        for s, st, m in zip(seeds, states, members, strict=True)
    ]
    extra = checkpoint_metadata(states[0]) | {
        "val_metrics": metrics,
        "ensemble": info,
        "train_seconds": round(seconds, 1),
    }
    export_model(model, margs, extra, Path(out_dir) / EXPORT_NAME)
    summary = {
        "seeds": list(seeds),
        "best": metrics,
        "members": members,
        "train_seconds": seconds,
        "data": members[0]["data"],
    }
    atomic_write(Path(out_dir) / "summary.json", (json.dumps(summary, indent=1) + "\n").encode())
    return summary
