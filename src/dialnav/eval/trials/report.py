"""Trial reports: Table VII per building, success rates, navigation error, collisions, time,
each trial's dialogue and path picture; written as ``report.json`` and ``report.md``."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from dialnav._atomic import write_atomic
from dialnav.eval.trials.runner import TrialResult
from dialnav.eval.trials.scoring import Outcome

__all__ = ["REPORT_VERSION", "report_json", "summarise", "to_markdown", "write_report"]

REPORT_VERSION = "trials-report-v1"


def _rate(n: int, total: int) -> float | None:
    return None if total == 0 else n / total


def _mean(values: Sequence[float]) -> float | None:
    return None if not values else sum(values) / len(values)


def summarise(results: Sequence[TrialResult]) -> dict[str, Any]:
    """Headline numbers over ``results``: rates are fractions of all trials (``None`` when there
    are none); the mean navigation error is over the trials where it could be measured."""
    n = len(results)
    scores = [r.score for r in results]
    errors = [s.nav_error_m for s in scores if s.nav_error_m is not None]
    ok_errors = [s.nav_error_m for s in scores if s.nav_error_m is not None and s.complete_success]
    correct = [r for r in results if r.spec.person.mistake is None]
    table = {str(o): sum(1 for s in scores if s.outcome is o) for o in Outcome}
    return {
        "trials": n,
        "table_vii": table,
        "dialogue_success": _rate(sum(s.dialogue_success for s in scores), n),
        "navigation_success": _rate(sum(s.navigation_success for s in scores), n),
        "complete_success": _rate(table[str(Outcome.COMPLETE_SUCCESS)], n),
        "dialogue_success_correct_directions": _rate(
            sum(r.score.dialogue_success for r in correct), len(correct)
        ),
        "trials_with_wrong_directions": n - len(correct),
        "nav_error_mean_m": _mean(errors),
        "nav_error_median_m": sorted(errors)[len(errors) // 2] if errors else None,
        "nav_error_measured": len(errors),
        "nav_error_mean_complete_success_m": _mean(ok_errors),
        "collisions": sum(s.collisions for s in scores),
        "trials_with_collisions": sum(1 for s in scores if s.collisions > 0),
        "timeouts": sum(1 for s in scores if s.robot_report == "timeout"),
        "crashes": sum(1 for r in results if r.error),
        "wall_time_per_trial_s": _mean([r.wall_time for r in results]),
        "sim_time_per_trial_s": _mean([r.sim_time for r in results]),
        "dialogue_turns_mean": _mean(
            [sum(1 for s, _ in r.transcript if s == "person") for r in results]
        ),
    }


def _by_building(results: Sequence[TrialResult]) -> dict[str, dict[str, Any]]:
    names = sorted({r.spec.building for r in results})
    return {b: summarise([r for r in results if r.spec.building == b]) for b in names}


def report_json(
    suite: str,
    config: dict[str, Any],
    results: Sequence[TrialResult],
    *,
    interrupted: bool,
    wall_time: float,
) -> dict[str, Any]:
    """The whole report as one JSON-ready dict."""
    return {
        "version": REPORT_VERSION,
        "suite": suite,
        "config": config,
        "interrupted": interrupted,
        "suite_wall_time_s": round(wall_time, 2),
        "summary": summarise(results),
        "buildings": _by_building(results),
        "trials": [r.to_json() for r in results],
    }


def _pct(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:.1f}%"


def _m(x: float | None) -> str:
    return "–" if x is None or not math.isfinite(x) else f"{x:.2f} m"


def _s(x: float | None) -> str:
    return "–" if x is None else f"{x:.1f} s"


def to_markdown(report: dict[str, Any]) -> str:
    """The report as Markdown (headline, Table VII per building, then every trial)."""
    s = report["summary"]
    cfg = report["config"]
    lines = [
        f"# Trials: {report['suite']}",
        "",
        f"parser `{cfg.get('parser')}`, policy `{cfg.get('policy')}`, {cfg.get('workers')} "
        f"worker(s); {s['trials']} trials in {report['suite_wall_time_s']:.0f} s"
        + (" — **interrupted, partial results**" if report["interrupted"] else ""),
        "",
        "| dialogue success | navigation success | complete success | nav error (mean / median) "
        "| collisions | time per trial |",
        "|---|---|---|---|---|---|",
        f"| {_pct(s['dialogue_success'])} | {_pct(s['navigation_success'])} | "
        f"{_pct(s['complete_success'])} | {_m(s['nav_error_mean_m'])} / "
        f"{_m(s['nav_error_median_m'])} | {s['collisions']} | "
        f"{_s(s['wall_time_per_trial_s'])} |",
        "",
        f"Dialogue success on the {s['trials'] - s['trials_with_wrong_directions']} trials whose "
        f"person gave correct directions: {_pct(s['dialogue_success_correct_directions'])}. "
        f"Mean navigation error over the complete successes "
        f"{_m(s['nav_error_mean_complete_success_m'])}. "
        f"Timeouts {s['timeouts']}, crashes {s['crashes']}, simulated time per trial "
        f"{_s(s['sim_time_per_trial_s'])}.",
        "",
        "## Table VII per building",
        "",
        "| building | " + " | ".join(str(o) for o in Outcome) + " | nav error | collisions |",
        "|---|" + "---|" * (len(Outcome) + 2),
    ]
    for name, b in [*report["buildings"].items(), ("all", s)]:
        cells = " | ".join(str(b["table_vii"][str(o)]) for o in Outcome)
        lines.append(f"| {name} | {cells} | {_m(b['nav_error_mean_m'])} | {b['collisions']} |")
    lines += ["", "## Trials", ""]
    for t in report["trials"]:
        lines += _trial_md(t)
    return "\n".join(lines) + "\n"


def _trial_md(t: dict[str, Any]) -> list[str]:
    spec, score = t["trial"], t["score"]
    person = spec["person"]
    plan = "–" if t["final_plan"] is None else "[" + ", ".join(t["final_plan"]) + "]"
    knows = person["knows"] + (
        f", wrong turn at token {person['mistake']}" if person["mistake"] is not None else ""
    )
    out = [
        f"### {spec['id']}: {score['outcome']}",
        "",
        f"- to {spec['destination']} ({spec['turns']} turn{'s' if spec['turns'] != 1 else ''}), "
        f"person `{person['speaker']}` "
        f"({knows})",
        f"- true plan `[{', '.join(spec['true_plan'])}]`, final plan `{plan}`",
        f"- robot report `{t['robot_report']}`, nav error {_m(score['nav_error_m'])}, "
        f"collisions {score['collisions']}, {t['sim_time_s']} s simulated, "
        f"{t['wall_time_s']} s wall",
    ]
    out += [f"- {reason}" for reason in score["reasons"]]
    if t["image"]:
        out.append(f"- path: ![{spec['id']}](paths/{t['image']})")
    out += ["", *(f"> **{d['speaker']}:** {d['text']}  " for d in t["dialogue"]), ""]
    return out


def write_report(out_dir: Path, report: dict[str, Any]) -> tuple[Path, Path]:
    """Write ``report.json`` and ``report.md`` into ``out_dir`` atomically; returns both paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    js, md = out_dir / "report.json", out_dir / "report.md"
    write_atomic(js, json.dumps(report, indent=1, ensure_ascii=False) + "\n")
    write_atomic(md, to_markdown(report))
    return js, md
