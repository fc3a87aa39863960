"""``dialnav data nav``, ``dialnav train nav``, ``dialnav eval nav``: the navigation policy's
data → training → evaluation chain (SPEC §6)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.cli.common import task_progress
from dialnav.cli.registry import Runner, command
from dialnav.data.nav.still import StillConfig
from dialnav.errors import ConfigError

DATA_DESCRIPTION = """\
Drive the simulated robot along the hallway centres of training buildings (every hallway), record
the online SLAM map and pose at 10 Hz, label every map with every command as the paper does, and
write versioned shards + manifest.json (with samples per command and status). Interrupt at any
time; rerunning the same command resumes. With --relabel SRC, label an existing dataset's drives
again (no driving: the shards hold the poses the labels come from) into a new dataset --out.

examples:
  dialnav data nav --out data/nav --buildings 28
  dialnav data nav --out /tmp/tiny --suite drawn-v0 --source true
  dialnav data nav --relabel data/nav --out data/nav-executor --labels executor
"""

TRAIN_DESCRIPTION = """\
Train the navigation CNN on a `dialnav data nav` dataset; checkpoints every epoch in --out
(resumes from them), then exports nav-cnn.onnx and summary.json.

examples:
  dialnav train nav --data data/nav --out runs/nav --epochs 5 --stride 2
  dialnav train nav --data data/nav --out runs/v7 --epochs 12 --stride 2 --map-noise 0.5 --seed 2 \\
    --turn-labels
  dialnav train nav --data /tmp/tiny --out /tmp/run --epochs 1 --max-steps 5
  dialnav train nav --data data/nav --out runs/nav-ens --epochs 12 --stride 2 --seeds 0 1 2
"""

EVAL_DESCRIPTION = """\
Drive and label held-out buildings exactly as training data is made, run the policies on every
frame × command, and write report.md, report.json and examples.png to --out.

examples:
  dialnav eval nav --out reports/nav
  dialnav eval nav --policy geometric --buildings 3 --out /tmp/nav-eval
  dialnav eval nav --buildings 0 --map ../shared/maps/willow_garage/willow.yaml --out /tmp/willow
  dialnav eval nav --data data/nav --out /tmp/nav-val   # a dataset's validation shards
"""


class _Bar:
    """A rich progress bar as the reporter of data builds, training and evaluation drives."""

    def __init__(self) -> None:
        self.progress = task_progress()
        self.task: Any = None
        self.losses: list[float] = []
        self.started = time.perf_counter()
        # Without a terminal (a log file) the bar cannot redraw: print a line now and then.
        self.lines = not self.progress.console.is_terminal

    def __enter__(self) -> _Bar:
        self.progress.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        self.progress.__exit__(None, None, None)

    def _new(self, label: str, total: int) -> None:
        if self.task is not None:
            self.progress.update(self.task, visible=False)
        self.task = self.progress.add_task(label, total=total)

    def start(self, name: str, frames: int) -> None:
        self._new(f"drive {name}", frames)
        if self.lines:
            print(f"drive {name}: {frames} frames ({time.perf_counter() - self.started:.0f} s)")

    def advance(self) -> None:
        self.progress.advance(self.task)

    def epoch(self, epoch: int, steps: int) -> None:
        self.losses = []
        self._new(f"epoch {epoch}", steps)

    def step(self, loss: float) -> None:
        self.losses.append(loss)
        text = f"loss {np.mean(self.losses[-50:]):.3f}"
        self.progress.update(self.task, advance=1, description=text)
        if self.lines and len(self.losses) % 50 == 0:
            elapsed = time.perf_counter() - self.started
            print(f"step {len(self.losses)} {text} ({elapsed:.0f} s)", flush=True)

    def validated(self, epoch: int, metrics: dict[str, float]) -> None:
        text = ", ".join(f"{k} {v:.3f}" for k, v in metrics.items())
        self.progress.console.print(f"epoch {epoch}: {text}")


def _labels_argument(parser: argparse.ArgumentParser) -> None:
    from dialnav.data.nav.labels import LABEL_RULES

    parser.add_argument(
        "--labels",
        default="executor",
        choices=sorted(LABEL_RULES),
        help="labelling rule: executor (default; transitions where the executor turns) or "
        "paper (the paper's sectors alone, nav-cnn-v2's labels)",
    )


def _label_rule(name: str) -> Any:
    from dialnav.data.nav.labels import LABEL_RULES

    return LABEL_RULES[name]


@command(
    "data",
    "nav",
    help="record and auto-label navigation-policy training data",
    description=DATA_DESCRIPTION,
)
def _data(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--out", required=True, type=Path, help="dataset directory")
    parser.add_argument("--suite", default="office-train-v0", help="training buildings")
    parser.add_argument("--buildings", type=int, default=28, help="number of buildings")
    parser.add_argument("--seed", type=int, default=0, help="selects buildings, seeds noise")
    parser.add_argument("--source", default="slam", help="map source: slam (default) or true")
    _labels_argument(parser)
    parser.add_argument(
        "--relabel",
        type=Path,
        default=None,
        metavar="SRC",
        help="label the dataset SRC again with --labels into --out (no driving)",
    )
    parser.add_argument(
        "--still-m",
        type=float,
        default=StillConfig().min_move_m,
        help="drop frames that moved less than this (m) and turned less than --still-deg "
        "since the last kept frame (a stuck robot; 0 and 0 keep all)",
    )
    parser.add_argument("--still-deg", type=float, default=StillConfig().min_turn_deg)

    def run(args: argparse.Namespace) -> int:
        from dialnav.data.nav import NavDataConfig, build_dataset, relabel_dataset

        if args.buildings < 0:
            raise ConfigError(f"--buildings must be ≥ 0, got {args.buildings}")
        label = _label_rule(args.labels)
        still = StillConfig(args.still_m, args.still_deg)
        started = time.perf_counter()
        with _Bar() as bar:
            if args.relabel is not None:
                doc = relabel_dataset(args.relabel, args.out, label, reporter=bar, still=still)
            else:
                cfg = NavDataConfig(
                    args.suite, args.buildings, args.seed, args.source, label=label, still=still
                )
                doc = build_dataset(args.out, cfg, reporter=bar)
        print(
            f"{doc['frames']} frames from {len(doc['shards'])} buildings in {args.out} "
            f"({time.perf_counter() - started:.0f} s; {doc['still_dropped']} still frames dropped)"
        )
        totals = {s: sum(c[s] for c in doc["stats"].values()) for s in doc["statuses"]}
        print("samples per status: " + ", ".join(f"{k} {v}" for k, v in totals.items()))
        for name, counts in doc["stats"].items():
            print(f"  {name:15s} " + ", ".join(f"{k} {v}" for k, v in counts.items()))
        return 0

    return run


@command(
    "train",
    "nav",
    help="train the navigation CNN and export it to ONNX",
    description=TRAIN_DESCRIPTION,
)
def _train(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--data", required=True, type=Path, help="dataset directory")
    parser.add_argument("--out", required=True, type=Path, help="run directory")
    parser.add_argument("--epochs", type=int, default=5)
    parser.add_argument("--batch", type=int, default=64, help="maps per batch (× 10 commands)")
    parser.add_argument("--lr", type=float, default=2e-3)
    parser.add_argument("--stride", type=int, default=2, help="use every n-th recorded frame")
    parser.add_argument("--threads", type=int, default=1, help="torch CPU threads")
    parser.add_argument("--max-steps", type=int, default=0, help="stop after n batches (smoke)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--map-noise",
        type=float,
        default=0.0,
        metavar="SHARE",
        help="share of training maps drawn with real-building SLAM artefacts (leaked rays, "
        "clutter, ragged outlines; default 0: clean maps)",
    )
    parser.add_argument(
        "--turn-labels",
        action="store_true",
        help="label each turned training crop again from its drive at the turned heading "
        "(as v6 and v7 were trained; default: keep the stored status, as v3–v5 were)",
    )
    parser.add_argument(
        "--no-prefetch",
        action="store_true",
        help="make each batch in the training thread, in turn (default: the next batch is made "
        "on a second thread meanwhile; the same batches, the same weights)",
    )
    parser.add_argument(
        "--seeds",
        type=int,
        nargs="+",
        default=None,
        help="train one network per seed (in OUT/seed-N) and export their average as one model",
    )

    def run(args: argparse.Namespace) -> int:
        from dialnav.train.nav import EXPORT_NAME, MapNoise, TrainConfig, train_nav
        from dialnav.train.nav_ensemble import train_ensemble

        cfg = TrainConfig(
            epochs=args.epochs,
            batch_maps=args.batch,
            lr=args.lr,
            frame_stride=args.stride,
            threads=args.threads,
            max_steps=args.max_steps,
            seed=args.seed,
            noise=MapNoise(share=args.map_noise),
            turn_labels=args.turn_labels,
            prefetch=not args.no_prefetch,
        )
        with _Bar() as bar:
            if args.seeds:
                summary = train_ensemble(args.data, args.out, args.seeds, cfg, reporter=bar)
            else:
                summary = train_nav(args.data, args.out, cfg, reporter=bar)
        best = summary["best"]
        what = (
            f"ensemble of seeds {' '.join(map(str, args.seeds))}"
            if args.seeds
            else f"best epoch {best['epoch']}"
        )
        print(
            f"{what}: status accuracy {best['status_accuracy']:.4f}, "
            f"failure recall {best['failure_recall']:.4f}, median goal error "
            f"{best['goal_median_m']:.3f} m; trained {summary['train_seconds']:.0f} s; "
            f"model {args.out / EXPORT_NAME}"
        )
        return 0

    return run


@command(
    "eval",
    "nav",
    help="score navigation policies on held-out buildings and real maps",
    description=EVAL_DESCRIPTION,
)
def _eval(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--policy", default="all", help="cnn, geometric or all (default)")
    parser.add_argument("--model", type=Path, default=None, help="ONNX model for --policy cnn")
    parser.add_argument("--suite", default="office-test-v0", help="held-out buildings")
    parser.add_argument(
        "--buildings",
        type=int,
        default=None,
        help="buildings of --suite (0: none; default 6, or 0 with --data)",
    )
    parser.add_argument("--seed", type=int, default=0, help="selects buildings, seeds noise")
    parser.add_argument(
        "--map",
        action="append",
        default=[],
        type=Path,
        help="a map_server YAML to evaluate on too (repeatable)",
    )
    parser.add_argument("--source", default="slam", help="map source: slam (default) or true")
    parser.add_argument(
        "--data",
        type=Path,
        default=None,
        help="also score a dataset's validation shards (the split `dialnav train nav` holds out)",
    )
    _labels_argument(parser)
    parser.add_argument("--out", type=Path, default=Path("nav-eval"), help="report directory")
    parser.add_argument("--examples", type=int, default=24, help="crops in examples.png")
    parser.add_argument(
        "--cache",
        type=Path,
        default=None,
        help="keep recorded drives here and reuse them (other policies, reruns)",
    )

    def run(args: argparse.Namespace) -> int:
        from dialnav.eval.nav_run import run_eval

        buildings = args.buildings
        if buildings is None:
            buildings = 0 if args.data is not None else 6
        report = run_eval(
            policy=args.policy,
            model=args.model,
            suite=args.suite,
            buildings=buildings,
            seed=args.seed,
            maps=args.map,
            source=args.source,
            out=args.out,
            examples=args.examples,
            cache=args.cache,
            data=args.data,
            label=_label_rule(args.labels),
            reporter_factory=_Bar,
        )
        for name, res in report["policies"].items():
            for group, g in res["groups"].items():
                print(
                    f"{name:9s} {group:6s} decision-point accuracy {g['decision_accuracy']:.4f}"
                    f"  dead-end failure recall {g['failure_recall_dead_ends'] or 0:.4f}"
                    f"  median goal error {g['goal_error_median_m_status_right'] or 0:.3f} m"
                )
        print(f"report: {args.out / 'report.md'}")
        return 0

    return run
