"""``dialnav eval trials``: run a trial suite end to end and write its report."""

from __future__ import annotations

import argparse
import sys
from collections import Counter
from pathlib import Path

from dialnav.cli.registry import Runner, command
from dialnav.dialogue import default_parser

DESCRIPTION = """\
Run a trial suite: in each building a simulated person (a held-out corpus speaker) tells the
robot the way, the robot asks until it has a plan, then drives on its own SLAM map. Scores each
trial automatically (paper Table VII) and writes report.json, report.md and one PNG of each
trial's path (under paths/) into --out. A trial that crashes is a scored failure; Ctrl-C stops
the run and writes what finished.

suites (measure on these): trials-office-test-v0 (3 held-out buildings x 13 trials),
trials-real-v0 (real maps under --maps, skipped when absent); development suites (tune on these):
trials-office-train-v0, trials-office-train-rot-v0, trials-office-train-ragged-v0 and
trials-office-train-lobby-v0 (training-family buildings: upright, rotated, rotated with speckled
walls, redrawn with large lobbies and wide halls), trials-office-train-many-v0 (12 more, rotated
up to 30 degrees: 156 trials, to compare policies), trials-real-willow-dev-v0 (other trials on the
real Willow Garage map only; the UT GDC map stays held out)

examples:
  dialnav eval trials --suite trials-office-test-v0 --workers 2 --out runs/trials-rule
  dialnav eval trials --suite trials-office-test-v0 --parser neural --policy cnn --limit 5
  dialnav eval trials --suite trials-real-v0 --maps ../shared/maps
"""


@command("eval", "trials", help="run a trial suite and write its report", description=DESCRIPTION)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    from dialnav.eval.trials.suites import DEFAULT_MAPS_DIR

    parser.add_argument("--suite", default="trials-office-test-v0", help="trial suite id")
    parser.add_argument(
        "--parser",
        default=default_parser(),
        help="parser name (rule, neural: weights from $DIALNAV_PARSER_MODEL or shipped; "
        "default: neural where its weights are installed)",
    )
    parser.add_argument(
        "--policy", default="geometric", help="navigation policy (geometric, cnn, cnn-argmax)"
    )
    parser.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    parser.add_argument("--out", type=Path, default=None, help="report folder")
    parser.add_argument("--limit", type=int, default=None, help="run only the first K trials")
    parser.add_argument("--maps", type=Path, default=DEFAULT_MAPS_DIR, help="real maps folder")
    parser.add_argument("--deadline", type=float, default=600.0, help="drive deadline, sim s")
    parser.add_argument(
        "--trial-wall-limit", type=float, default=600.0, help="wall-clock seconds per trial"
    )
    parser.add_argument("--no-images", action="store_true", help="skip the path PNGs")

    def run(args: argparse.Namespace) -> int:
        return _run(args)

    return run


def _run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from dialnav.errors import ConfigError
    from dialnav.eval.trials.report import report_json, to_markdown, write_report
    from dialnav.eval.trials.runner import AgentSpec, TrialResult, run_suite
    from dialnav.eval.trials.suites import make_trials

    console = Console(stderr=True)
    if args.workers < 1:
        raise ConfigError(f"--workers must be >= 1, got {args.workers}")
    if args.limit is not None and args.limit < 1:
        raise ConfigError(f"--limit must be >= 1, got {args.limit}")
    out: Path = args.out or Path("runs") / f"{args.suite}-{args.parser}-{args.policy}"
    agent = AgentSpec(args.parser, args.policy, args.deadline)
    agent.build()  # a missing model or unknown name fails here, before any trial is placed
    with console.status(f"placing the trials of {args.suite} …"):
        specs = make_trials(args.suite, args.maps)
    if not specs:
        console.print(f"{args.suite}: no trials (no maps found under {args.maps}); skipped")
        return 0
    specs = specs[: args.limit] if args.limit else specs
    image_dir = None if args.no_images else out / "paths"
    if image_dir is not None:
        image_dir.mkdir(parents=True, exist_ok=True)
    tally: Counter[str] = Counter()
    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.fields[tally]}"),
    )
    with Progress(*columns, console=console) as progress:
        task = progress.add_task(args.suite, total=len(specs), tally="")

        def on_result(result: TrialResult) -> None:
            tally["ok" if result.score.complete_success else "fail"] += 1
            text = f"complete success {tally['ok']}, other {tally['fail']}"
            progress.update(task, advance=1, tally=text)

        suite_run = run_suite(
            specs,
            agent,
            workers=args.workers,
            image_dir=image_dir,
            wall_limit_s=args.trial_wall_limit,
            on_result=on_result,
        )
    config = {
        "parser": args.parser,
        "policy": args.policy,
        "workers": args.workers,
        "limit": args.limit,
        "deadline_s": args.deadline,
        "trial_wall_limit_s": args.trial_wall_limit,
        "maps": str(args.maps),
    }
    report = report_json(
        args.suite,
        config,
        suite_run.results,
        interrupted=suite_run.interrupted,
        wall_time=suite_run.wall_time,
    )
    js, md = write_report(out, report)
    head = to_markdown(report).split("## Table VII")[0]
    print(head.strip())
    print(f"\nreport: {md}\njson:   {js}")
    if suite_run.interrupted:
        print("interrupted: the report holds the trials that finished", file=sys.stderr)
        return 130
    return 0
