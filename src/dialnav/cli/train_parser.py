"""``dialnav train parser``: train the neural parser, export it, score it on held-out fold 4."""

from __future__ import annotations

import argparse
import json
import random
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from dialnav.cli.common import phase_progress, task_progress, warn_once
from dialnav.cli.registry import Runner, command
from dialnav.data.dialogue.pools import HELD_OUT_FOLD
from dialnav.errors import DialnavError

DESCRIPTION = """\
Train the neural parser on a generated corpus (all-MiniLM-L6-v2 encoder, frozen unless
--tune-layers, its token states cached in OUT/features/; a trained context network reading them
with the current plan and the rule parser's reading as a hint; grammar-constrained decoding),
export it to ONNX in OUT/model/, then score it, the same network without the hint (neural-alone)
and the rule parser side by side on held-out fold 4 (a random --eval-samples subset plus every
tts-asr sample of the fold): OUT/model/metrics.json. Checkpoints go to OUT/checkpoint.pt; the
same command resumes an interrupted run. Fold 4 never touches training.

examples:
  dialnav train parser --corpus data-out/dialogue --out runs/parser
  dialnav train parser --corpus data-out/dialogue --out runs/smoke --max-samples 200 --max-steps 5
  dialnav train parser --corpus data-out/dialogue --also data-out/set-a data-out/set-b \\
    --out runs/parser --folds 0 1 2 --calibrate-on 3
"""


@command("train", "parser", help="train the neural parser (ONNX export)", description=DESCRIPTION)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--corpus", type=Path, required=True, help="generated corpus folder")
    parser.add_argument("--out", type=Path, required=True, help="run folder")
    parser.add_argument(
        "--also",
        type=Path,
        nargs="+",
        default=[],
        metavar="CORPUS",
        help="more corpora (for example built with `dialnav data dialogue --phrasings`) whose "
        "samples of the training folds also train the network (not their tts-asr samples: "
        "every corpus carries the same real shard); calibration and scoring read --corpus",
    )
    parser.add_argument(
        "--folds", type=int, nargs="+", default=[0, 1, 2, 3], help="training folds (0-3)"
    )
    parser.add_argument("--epochs", type=int, default=None, help="passes over the samples")
    parser.add_argument("--max-steps", type=int, default=None, help="stop after N steps")
    parser.add_argument("--max-samples", type=int, default=None, help="training subset size")
    parser.add_argument(
        "--tune-layers",
        type=int,
        default=0,
        metavar="K",
        help="fine-tune the encoder's top K layers with the network (0: the encoder is frozen)",
    )
    parser.add_argument(
        "--eval-samples", type=int, default=2000, help="fold-4 samples scored (0: no scoring)"
    )
    parser.add_argument(
        "--calibrate-on",
        type=int,
        default=None,
        metavar="FOLD",
        help="choose how far the network trusts the rule hint on this held-out fold (not 4, "
        "not a training fold); the margin goes into OUT/model/parser.json",
    )
    parser.add_argument(
        "--calibrate-only",
        action="store_true",
        help="do not train: calibrate (and score) the model already in OUT/model",
    )
    parser.add_argument(
        "--calibrate-samples", type=int, default=0, help="samples of that fold used (0: all)"
    )

    def run(args: argparse.Namespace) -> int:
        from rich.console import Console

        from dialnav.train.parser import ParserTrainConfig, train_parser
        from dialnav.train.parser_gate import calibrate_model

        if HELD_OUT_FOLD in args.folds:
            raise DialnavError(f"fold {HELD_OUT_FOLD} is held out for evaluation; train on 0-3")
        if args.calibrate_on is not None and args.calibrate_on in [*args.folds, HELD_OUT_FOLD]:
            raise DialnavError(
                f"--calibrate-on {args.calibrate_on} must be a fold held out from training "
                f"(folds {args.folds}) and not the test fold {HELD_OUT_FOLD}"
            )
        base = ParserTrainConfig()
        cfg = ParserTrainConfig(
            folds=tuple(args.folds),
            epochs=args.epochs or base.epochs,
            max_steps=args.max_steps,
            max_samples=args.max_samples or base.max_samples,
            tune_layers=args.tune_layers,
        )
        console = Console(stderr=True)
        with warn_once(), task_progress(console) as bar:
            progress = phase_progress(bar)
            try:
                record = (
                    _trained_record(args.out / "model")
                    if args.calibrate_only
                    else train_parser(args.corpus, args.out, cfg, also=args.also, progress=progress)
                )
            except KeyboardInterrupt:
                console.print(f"interrupted; checkpoint saved in {args.out}; rerun to resume")
                return 130
            trained_on = record.get("config", {}).get("folds", args.folds)
            if args.calibrate_on is not None and args.calibrate_on in trained_on:
                raise DialnavError(
                    f"--calibrate-on {args.calibrate_on}: the model was trained on folds "
                    f"{trained_on}"
                )
            if args.calibrate_on is not None:
                record["calibration"] = calibrate_model(
                    args.corpus,
                    args.out / "model",
                    args.calibrate_on,
                    args.calibrate_samples,
                    progress,
                )
            metrics: dict[str, Any] = {}
            if args.eval_samples:
                metrics = score_held_out(args.corpus, args.out / "model", args.eval_samples)
                (args.out / "model" / "metrics.json").write_text(
                    json.dumps(metrics, indent=2) + "\n"
                )
        summary = {
            "calibration": record.get("calibration"),
            "steps": record["steps"],
            "final_loss": record["final_loss"],
            "encode_seconds": record["encode_seconds"],
            "train_seconds": record["train_seconds"],
        }
        print(json.dumps(summary | {"held_out": metrics}, indent=2))
        print(f"model: {args.out / 'model'}", file=sys.stderr)
        return 0

    return run


def _trained_record(model: Path) -> dict[str, Any]:
    """The training record of the artefact in ``model`` (``--calibrate-only``)."""
    try:
        meta = json.loads((model / "parser.json").read_text(encoding="utf-8"))
        record: dict[str, Any] = meta["training"]
    except (OSError, json.JSONDecodeError, KeyError) as err:
        raise DialnavError(f"no trained model in {model}: {err}") from err
    return record


def score_held_out(corpus: Path, model: Path, limit: int, seed: int = 0) -> dict[str, Any]:
    """Exact-plan accuracy on held-out fold 4: the neural parser as shipped (rule-parser hint,
    calibrated margin), with margin 0, without the hint (``neural-alone``), and the rule parser."""
    from dialnav.data.dialogue.shards import load_corpus
    from dialnav.dialogue import Parser, RuleParser
    from dialnav.dialogue.neural import NeuralParser
    from dialnav.eval.parser import TTS_ASR, Score

    samples = load_corpus(corpus, folds=[HELD_OUT_FOLD])
    asr = [s for s in samples if s.source == TTS_ASR]
    rest = [s for s in samples if s.source != TTS_ASR]
    random.Random(seed).shuffle(rest)
    chosen = rest[:limit]
    neural = NeuralParser.load(model)
    parsers: dict[str, Parser] = {
        "neural": neural,
        "neural-margin-0": NeuralParser.load(model, replace(neural.config, hint_margin=0.0)),
        "neural-alone": NeuralParser.load(model, replace(neural.config, hint=False)),
        "rule": RuleParser(),
    }
    out: dict[str, Any] = {
        "fold": HELD_OUT_FOLD,
        "samples": len(chosen),
        "tts_asr_samples": len(asr),
    }
    for name, parser in parsers.items():
        per_category, tts = Score(), Score()
        for s in chosen:
            per_category.add(s.category, parser.parse(s.plan_in, s.text).plan == s.plan_out)
        for s in asr:
            tts.add(TTS_ASR, parser.parse(s.plan_in, s.text).plan == s.plan_out)
        out[name] = {"fold4": per_category.to_json(), "tts_asr": tts.to_json()}
    return out


@command(
    "train",
    "parser-ensemble",
    help="combine trained neural parsers into one ensemble artefact",
    description="""\
Combine two or more trained neural-parser artefacts (each OUT/model of `dialnav train parser`,
sharing the encoder) into one: at every decoding step the networks' log-probabilities are
averaged. The ensemble is written to OUT/model uncalibrated (it returns the rule parser's reading
until its gate is calibrated):

  dialnav train parser-ensemble --models runs/a/model runs/b/model --out runs/ab
  dialnav train parser --corpus data-out/dialogue --out runs/ab --calibrate-only --calibrate-on 3
""",
)
def _setup_ensemble(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument(
        "--models", type=Path, nargs="+", required=True, help="trained artefact folders"
    )
    parser.add_argument("--out", type=Path, required=True, help="run folder (OUT/model)")

    def run(args: argparse.Namespace) -> int:
        from dialnav.train.parser_ensemble import combine

        meta = combine(args.models, args.out / "model")
        print(f"ensemble of {len(meta['members']) + 1} networks: {args.out / 'model'}")
        return 0

    return run
