"""``dialnav eval parser``: exact-plan accuracy on real, hand-written and generated sets."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from dialnav.cli.common import phase_progress, task_progress, warn_once
from dialnav.cli.registry import Runner, command
from dialnav.dialogue import PARSERS
from dialnav.errors import DialnavError
from dialnav.eval.parser_cv import NeuralCvConfig, neural_trainer

DESCRIPTION = """\
Score parsers side by side: on the real directions dev set (per source; usable items; plan_out
or any alt counts), on the hand-written set (per style) and, with --corpus, on a generated corpus
by 5-fold leave-one-speaker-fold-out cross-validation (overall, per category, the tts-asr shard,
follow-up relevance). The neural parser takes part in cross-validation only with --neural-cv
(it trains one model per fold, on a budget); with --fold K every parser is scored as it is on
fold K alone (a trained neural artefact, e.g. $DIALNAV_PARSER_MODEL, must exclude fold K from
its training and calibration folds). Prints Markdown; writes parser-eval.md and parser-eval.json
to --out.

examples:
  dialnav eval parser
  dialnav eval parser --parser rule --corpus data-out/dialogue --out runs/eval-parser
  DIALNAV_PARSER_MODEL=runs/parser/model dialnav eval parser --corpus data-out/dialogue --fold 4
  dialnav eval parser --corpus data-out/dialogue --neural-cv runs/parser-cv --cv-steps 1200
"""

DEV_NAME = "real_directions_dev.jsonl"
HANDWRITTEN = Path("eval_sets") / "handwritten-v0.jsonl"
_REPO = Path(__file__).resolve().parents[3]  # src/dialnav/cli/ → the checkout (editable install)


def _find(explicit: Path | None, candidates: list[Path], what: str) -> Path | None:
    if explicit is not None:
        if not explicit.is_file():
            raise DialnavError(f"{what} {explicit} does not exist")
        return explicit
    return next((p for p in candidates if p.is_file()), None)


@command(
    "eval", "parser", help="parser accuracy: real, hand-written, corpus", description=DESCRIPTION
)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument(
        "--parser",
        action="append",
        choices=sorted(PARSERS),
        help="parser to score (repeat for several; default: all registered)",
    )
    parser.add_argument("--corpus", type=Path, help="generated corpus folder (cross-validation)")
    parser.add_argument(
        "--dev", type=Path, help=f"real directions set (default: shared/data/{DEV_NAME})"
    )
    parser.add_argument(
        "--handwritten", type=Path, help=f"hand-written set (default: {HANDWRITTEN})"
    )
    parser.add_argument("--out", type=Path, default=Path("runs/eval-parser"), help="report folder")
    parser.add_argument(
        "--fold", type=int, choices=range(5), help="score the parsers as they are on this fold"
    )
    parser.add_argument(
        "--neural-cv",
        type=Path,
        metavar="DIR",
        help="cross-validate the neural parser too: train and calibrate one per fold in DIR",
    )
    base = NeuralCvConfig()
    parser.add_argument(
        "--cv-samples", type=int, default=base.max_samples, help="training samples per fold"
    )
    parser.add_argument("--cv-steps", type=int, default=base.max_steps, help="steps per fold")
    parser.add_argument(
        "--cv-calibrate-samples",
        type=int,
        default=base.calibrate_samples,
        help="calibration-fold samples per fold (0: all)",
    )
    parser.add_argument(
        "--cv-encoder-from",
        type=Path,
        help="artefact folder whose encoder.onnx and tokenizer.json each fold starts from",
    )

    def run(args: argparse.Namespace) -> int:
        from rich.console import Console

        from dialnav.eval.parser_report import evaluate, to_markdown

        dev = _find(
            args.dev,
            [
                Path(base) / "shared" / "data" / DEV_NAME
                for base in (".", "..", _REPO, _REPO.parent)
            ],
            "dev set",
        )
        handwritten = _find(
            args.handwritten, [HANDWRITTEN, _REPO / HANDWRITTEN], "hand-written set"
        )
        if args.corpus is not None and not args.corpus.is_dir():
            raise DialnavError(f"corpus folder {args.corpus} does not exist")
        if (args.fold is not None or args.neural_cv is not None) and args.corpus is None:
            raise DialnavError("--fold and --neural-cv need --corpus")
        with warn_once(), task_progress(Console(stderr=True)) as bar:
            trainers = {}
            if args.neural_cv is not None:
                trainers["neural"] = neural_trainer(
                    args.corpus,
                    args.neural_cv,
                    NeuralCvConfig(
                        max_samples=args.cv_samples or None,
                        max_steps=args.cv_steps or None,
                        calibrate_samples=args.cv_calibrate_samples,
                        encoder_from=args.cv_encoder_from,
                    ),
                    phase_progress(bar),
                )
            report = evaluate(
                args.parser or sorted(PARSERS),
                dev=dev,
                handwritten=handwritten,
                corpus=args.corpus,
                fold=args.fold,
                trainers=trainers,
            )
        markdown = to_markdown(report)
        try:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / "parser-eval.json").write_text(json.dumps(report, indent=2) + "\n")
            (args.out / "parser-eval.md").write_text(markdown + "\n")
        except OSError as err:
            raise DialnavError(f"cannot write the report to {args.out}: {err.strerror}") from err
        print(markdown)
        print(f"report: {args.out}/parser-eval.md, parser-eval.json", file=sys.stderr)
        return 0

    return run
