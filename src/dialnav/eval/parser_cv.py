"""The neural parser in leave-one-speaker-fold-out cross-validation (``dialnav eval parser``).

For held-out fold k the parser is made from the other four folds only: it trains on three of
them (:func:`dialnav.train.parser.train_parser`, on a budget: a random subset of samples and a
step limit) and calibrates its gate on the fourth, fold ``(k + 1) % 5``
(:func:`dialnav.train.parser_gate.calibrate_model`); then :func:`dialnav.eval.parser.cross_validate`
scores it on fold k, which it never saw. Each fold's run lives in ``OUT/fold-k/`` and resumes
like any training run.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from dialnav.dialogue import Parser
from dialnav.dialogue.neural import NeuralParser
from dialnav.errors import ConfigError
from dialnav.eval.parser import N_FOLDS, CorpusItem, ParserFactory

__all__ = ["NeuralCvConfig", "calibration_fold", "neural_trainer"]

Progress = Callable[[str, int, int], None]  # (phase, done, total)


@dataclass(frozen=True, slots=True)
class NeuralCvConfig:
    """The budget of each fold's training (the shipped model's run: all samples, 7 epochs)."""

    max_samples: int | None = 10_000  # random training subset per fold (None: all three folds)
    max_steps: int | None = 1_200  # optimiser steps per fold (None: the epochs' worth)
    epochs: int = 8
    calibrate_samples: int = 4_000  # random samples of the calibration fold (0: all)
    # an artefact whose encoder.onnx and tokenizer.json each fold's run starts from (the export
    # is the same for every fold; None: export it anew per fold)
    encoder_from: Path | None = None


def calibration_fold(held_out: int, n_folds: int = N_FOLDS) -> int:
    """The fold whose speakers choose the gate when ``held_out`` is tested: the next one."""
    return (held_out + 1) % n_folds


def neural_trainer(
    corpus: Path, out: Path, cfg: NeuralCvConfig, progress: Progress
) -> ParserFactory:
    """A :data:`ParserFactory` that trains and calibrates a neural parser per held-out fold."""
    from dialnav.train.parser import ParserTrainConfig, train_parser
    from dialnav.train.parser_gate import calibrate_model

    def make(train: Sequence[CorpusItem]) -> Parser:
        folds = sorted({item.fold for item in train})
        missing = [k for k in range(N_FOLDS) if k not in folds]
        if len(missing) != 1:
            raise ConfigError(f"cross-validation needs all folds but one; got folds {folds}")
        held_out = missing[0]
        calibrate_on = calibration_fold(held_out)
        run = out / f"fold-{held_out}"
        if cfg.encoder_from is not None and not (run / "model" / "encoder.onnx").is_file():
            (run / "model").mkdir(parents=True, exist_ok=True)
            for name in ("encoder.onnx", "tokenizer.json"):
                shutil.copyfile(cfg.encoder_from / name, run / "model" / name)
        train_cfg = ParserTrainConfig(
            folds=tuple(k for k in folds if k != calibrate_on),
            test_fold=held_out,
            max_samples=cfg.max_samples,
            max_steps=cfg.max_steps,
            epochs=cfg.epochs,
        )
        train_parser(corpus, run, train_cfg, progress=progress)
        calibrate_model(corpus, run / "model", calibrate_on, cfg.calibrate_samples, progress)
        return NeuralParser.load(run / "model")

    return make
