"""``dialnav eval nav``: score navigation policies on recorded drives of buildings never trained on.

Each building's route is driven and labelled exactly as training data is (paper §VI-B); every
frame is paired with every command and the policy's status and goal are compared with the labels.
Reported: status accuracy overall, per command and per true status; the confusion matrix; accuracy
at the executor's decision points (within ``near`` m of a junction centre, and mid-hallway at least
``mid`` m from any); ``failure`` recall at dead ends; goal error (m); and when transitions fire —
with the executor's 10-output majority — relative to the junction centre and to the labels.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.data.nav.record import STORE_CROP, Recording, decode_crops
from dialnav.nav.crop import CropConfig
from dialnav.nav.output import STATUSES, Status
from dialnav.nav.policy import NavPolicy
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

__all__ = [
    "Drive",
    "EvalConfig",
    "Predictions",
    "centre_crops",
    "drop_still",
    "evaluate",
    "markdown",
    "moving_frames",
    "predict_recording",
    "score",
]

_COMMANDS = tuple(Command.from_name(n) for n in COMMAND_NAMES)
_TRANSITION = STATUSES.index(Status.TRANSITION)
_FAILURE = STATUSES.index(Status.FAILURE)
_TIMED = tuple(i for i, n in enumerate(COMMAND_NAMES) if n != "int-B_backward")  # B fires anywhere


@dataclass(frozen=True, slots=True)
class EvalConfig:
    """Where decision points are and how the executor votes."""

    near: float = 2.0  # metres from a junction centre: an intersection decision point
    mid: float = 4.0  # metres from every junction centre: a mid-hallway decision point
    window: int = 10  # outputs in the executor's majority vote (paper §VI-C)
    visit: float = 6.0  # metres: frames this near a junction belong to one visit of it


@dataclass(frozen=True, slots=True, eq=False)
class Predictions:
    """A policy's outputs on every frame × command of one recording."""

    status: npt.NDArray[np.int8]  # (T, 10) index into STATUSES
    goals: npt.NDArray[np.float32]  # (T, 10, 2) metres, robot frame


def centre_crops(stored: npt.NDArray[np.uint8], config: CropConfig) -> npt.NDArray[np.float32]:
    """The policy crops inside stored crops: the central ``size`` cells (same resolution)."""
    if config.resolution != STORE_CROP.resolution or config.size > STORE_CROP.size:
        raise ValueError(f"crop {config} cannot be cut from stored crops {STORE_CROP}")
    lo = (STORE_CROP.size - config.size) // 2
    return decode_crops(stored[:, :, lo : lo + config.size, lo : lo + config.size])


def predict_recording(policy: NavPolicy, rec: Recording, batch: int = 64) -> Predictions:
    """Run ``policy`` on every frame of ``rec`` with every command."""
    n = len(rec)
    status = np.zeros((n, len(_COMMANDS)), dtype=np.int8)
    goals = np.zeros((n, len(_COMMANDS), 2), dtype=np.float32)
    for start in range(0, n, batch):
        crops = centre_crops(rec.crops[start : start + batch], policy.crop_config)
        k = len(crops)
        outs = policy.predict_batch(np.repeat(crops, len(_COMMANDS), axis=0), list(_COMMANDS) * k)
        status[start : start + k] = np.asarray(
            [STATUSES.index(o.status) for o in outs], dtype=np.int8
        ).reshape(k, -1)
        goals[start : start + k] = np.asarray([o.goal for o in outs], np.float32).reshape(k, -1, 2)
    return Predictions(status, goals)


def _acc(pred: npt.NDArray[Any], truth: npt.NDArray[Any]) -> float | None:
    return float((pred == truth).mean()) if truth.size else None


def _majority(status: npt.NDArray[np.int8], window: int) -> npt.NDArray[np.int8]:
    """The executor's vote at each frame: the most common status of the last ``window``."""
    one = np.eye(3, dtype=np.int32)[status]  # (T, 3)
    csum = np.concatenate([np.zeros((1, 3), np.int32), np.cumsum(one, axis=0)])
    idx = np.arange(1, len(status) + 1)
    counts = csum[idx] - csum[np.maximum(idx - window, 0)]
    return np.asarray(counts.argmax(axis=1), dtype=np.int8)


def _timing(
    rec: Recording, truth: npt.NDArray[np.int8], pred: npt.NDArray[np.int8], cfg: EvalConfig
) -> dict[str, list[float] | int]:
    """Where the executor's vote first says transition on each junction visit (metres driven
    relative to the closest approach to the centre; negative = before), for labels and policy."""
    # A visit: consecutive frames near the same junction.
    key = np.where(rec.junction_dist <= cfg.visit, rec.junction.astype(np.int64), -1)
    change = np.flatnonzero(np.diff(key)) + 1
    bounds = np.concatenate([[0], change, [len(key)]])
    pred_rel: list[float] = []
    label_rel: list[float] = []
    gap: list[float] = []
    missed = 0
    spurious = 0
    for start, stop in itertools.pairwise(bounds):
        if key[start] < 0:
            continue
        seg = slice(start, stop)
        centre_s = rec.odometer[start + int(np.argmin(rec.junction_dist[seg]))]
        for c in _TIMED:
            lab = np.flatnonzero(truth[seg, c] == _TRANSITION)
            vote = np.flatnonzero(_majority(pred[seg, c], cfg.window) == _TRANSITION)
            if len(lab):
                label_s = rec.odometer[start + lab[0]] - centre_s
                label_rel.append(float(label_s))
                if len(vote):
                    pred_s = rec.odometer[start + vote[0]] - centre_s
                    pred_rel.append(float(pred_s))
                    gap.append(float(pred_s - label_s))
                else:
                    missed += 1
            elif len(vote):
                spurious += 1
    return {
        "label": label_rel,
        "policy": pred_rel,
        "policy_minus_label": gap,
        "missed": missed,
        "spurious": spurious,
    }


def _summary(values: Sequence[float]) -> dict[str, float] | None:
    if not values:
        return None
    arr = np.asarray(values)
    return {
        "median": float(np.median(arr)),
        "p10": float(np.percentile(arr, 10)),
        "p90": float(np.percentile(arr, 90)),
        "n": int(arr.size),
    }


def score(
    recs: Sequence[Recording],
    preds: Sequence[Predictions],
    kinds: Sequence[Sequence[str]],
    cfg: EvalConfig | None = None,
) -> dict[str, Any]:
    """All metrics over recordings, their predictions and each recording's junction kinds."""
    cfg = cfg or EvalConfig()
    truth = np.concatenate([r.status for r in recs])
    pred = np.concatenate([p.status for p in preds])
    goal_true = np.concatenate([r.goals for r in recs])
    goal_pred = np.concatenate([p.goals for p in preds])
    dist = np.concatenate([r.junction_dist for r in recs])[:, None].repeat(truth.shape[1], axis=1)
    kind = np.concatenate(
        [
            np.asarray([k[j] if j >= 0 else "" for j in r.junction], dtype=object)
            for r, k in zip(recs, kinds, strict=True)
        ]
    )[:, None].repeat(truth.shape[1], axis=1)
    dead = kind == "dead-end"
    at_int = dist <= cfg.near
    mid = dist >= cfg.mid
    decision = at_int | mid
    fail = truth == _FAILURE
    dead_fail = fail & dead & at_int
    err = np.linalg.norm(goal_pred - goal_true, axis=-1)
    moving = truth != _FAILURE
    right = moving & (pred == truth)
    confusion = np.zeros((3, 3), dtype=np.int64)
    np.add.at(confusion, (truth.ravel(), pred.ravel()), 1)
    timing: dict[str, Any] = {
        "label": [],
        "policy": [],
        "policy_minus_label": [],
        "missed": 0,
        "spurious": 0,
    }
    for r, p in zip(recs, preds, strict=True):
        t = _timing(r, r.status, p.status, cfg)
        for key, value in t.items():
            timing[key] = timing[key] + value
    return {
        "frames": int(truth.shape[0]),
        "samples": int(truth.size),
        "status_accuracy": _acc(pred, truth),
        "decision_accuracy": _acc(pred[decision], truth[decision]),
        "intersection_accuracy": _acc(pred[at_int], truth[at_int]),
        "mid_hallway_accuracy": _acc(pred[mid], truth[mid]),
        "failure_recall_dead_ends": _acc(pred[dead_fail], truth[dead_fail]),
        "failure_recall": _acc(pred[fail], truth[fail]),
        "goal_error_median_m": float(np.median(err[moving])) if moving.any() else None,
        "goal_error_median_m_status_right": float(np.median(err[right])) if right.any() else None,
        "goal_error_p90_m_status_right": float(np.percentile(err[right], 90))
        if right.any()
        else None,
        "per_command": {
            name: {
                "accuracy": _acc(pred[:, i], truth[:, i]),
                "decision_accuracy": _acc(pred[decision[:, i], i], truth[decision[:, i], i]),
            }
            for i, name in enumerate(COMMAND_NAMES)
        },
        "per_command_status_decision": {
            name: {
                str(s): _acc(pred[sel, i], truth[sel, i])
                for k, s in enumerate(STATUSES)
                for sel in [decision[:, i] & (truth[:, i] == k)]
            }
            for i, name in enumerate(COMMAND_NAMES)
        },
        "per_junction_kind": {
            str(k): {
                "accuracy": _acc(pred[sel], truth[sel]),
                "n": int(sel.sum()),
                **{
                    str(s): _acc(pred[sel & (truth == j)], truth[sel & (truth == j)])
                    for j, s in enumerate(STATUSES)
                },
            }
            for k in sorted({str(k) for k in kind[at_int].ravel()})
            for sel in [at_int & (kind == k)]
        },
        "per_true_status": {
            str(s): {
                "recall": _acc(pred[truth == k], truth[truth == k]),
                "n": int((truth == k).sum()),
            }
            for k, s in enumerate(STATUSES)
        },
        "confusion": {
            "rows_true_cols_pred": [str(s) for s in STATUSES],
            "counts": confusion.tolist(),
        },
        "transition_fire_m": {
            "label_vs_centre": _summary(timing["label"]),
            "policy_vs_centre": _summary(timing["policy"]),
            "policy_minus_label": _summary(timing["policy_minus_label"]),
            "missed_visits": timing["missed"],
            "spurious_visits": timing["spurious"],
        },
    }


@dataclass(frozen=True, slots=True, eq=False)
class Drive:
    """One recorded, labelled drive of an evaluation building."""

    name: str
    group: str  # "suite" buildings or "real" maps: reported separately
    kinds: tuple[str, ...]
    recording: Recording


def moving_frames(rec: Recording) -> npt.NDArray[np.bool_]:
    """Frames where the robot moved or turned since the previous one (a robot stuck against a
    wall repeats one frame for as long as it is stuck; those repeats are not scored)."""
    step = np.hypot(*np.diff(rec.true_pose[:, :2], axis=0).T)
    turn = np.abs(np.diff(np.unwrap(rec.true_pose[:, 2].astype(np.float64))))
    return np.concatenate([[True], (step >= 0.005) | (turn >= 0.005)])


def drop_still(drives: Sequence[Drive]) -> tuple[list[Drive], dict[str, int]]:
    """The drives without their still frames (:func:`moving_frames`), and how many each lost."""
    out, dropped = [], {}
    for d in drives:
        keep = moving_frames(d.recording)
        out.append(Drive(d.name, d.group, d.kinds, d.recording.take(keep)))
        dropped[d.name] = int((~keep).sum())
    return out, dropped


def evaluate(
    drives: Sequence[Drive], policies: dict[str, NavPolicy], cfg: EvalConfig | None = None
) -> tuple[dict[str, Any], dict[str, list[Predictions]]]:
    """Score every policy on every drive: metrics per policy, per group and per building."""
    cfg = cfg or EvalConfig()
    report: dict[str, Any] = {"config": {k: getattr(cfg, k) for k in cfg.__slots__}, "policies": {}}
    all_preds: dict[str, list[Predictions]] = {}
    for name, policy in policies.items():
        preds = [predict_recording(policy, d.recording) for d in drives]
        all_preds[name] = preds
        groups: dict[str, Any] = {}
        for group in sorted({d.group for d in drives}):
            sel = [i for i, d in enumerate(drives) if d.group == group]
            groups[group] = score(
                [drives[i].recording for i in sel],
                [preds[i] for i in sel],
                [drives[i].kinds for i in sel],
                cfg,
            )
        per_building = {
            d.name: {
                k: v
                for k, v in score([d.recording], [p], [d.kinds], cfg).items()
                if k
                in (
                    "frames",
                    "status_accuracy",
                    "decision_accuracy",
                    "failure_recall_dead_ends",
                    "goal_error_median_m_status_right",
                )
            }
            for d, p in zip(drives, preds, strict=True)
        }
        report["policies"][name] = {"groups": groups, "buildings": per_building}
    return report, all_preds


def _fmt(value: Any, pct: bool = True) -> str:
    if value is None:
        return "–"
    return f"{100 * value:.1f}%" if pct else f"{value:.2f}"


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    """Markdown table lines: the header, its rule, one line per row."""
    return [
        "| " + " | ".join(header) + " |",
        "|" + "---|" * len(header),
        *("| " + " | ".join(row) + " |" for row in rows),
    ]


def markdown(report: dict[str, Any]) -> str:
    """The evaluation report as Markdown: a comparison table per group, then details."""
    lines = ["# Navigation policy evaluation", ""]
    meta = report.get("meta", {})
    for key, value in meta.items():
        lines.append(f"- {key}: {value}")
    rows = [
        ("status accuracy (all frames)", "status_accuracy", True),
        ("status accuracy at decision points", "decision_accuracy", True),
        ("… within near m of a junction", "intersection_accuracy", True),
        ("… mid-hallway", "mid_hallway_accuracy", True),
        ("failure recall at dead ends", "failure_recall_dead_ends", True),
        ("failure recall (all)", "failure_recall", True),
        ("median goal error, status right (m)", "goal_error_median_m_status_right", False),
        ("p90 goal error, status right (m)", "goal_error_p90_m_status_right", False),
        ("median goal error, all moving (m)", "goal_error_median_m", False),
    ]
    policies = list(report["policies"])
    groups = sorted({g for p in report["policies"].values() for g in p["groups"]})
    for group in groups:
        lines += ["", f"## {group}", ""]
        lines += _table(
            ["metric", *policies],
            [
                [label, *(_fmt(report["policies"][p]["groups"][group][key], pct) for p in policies)]
                for label, key, pct in rows
            ],
        )
        for p in policies:
            g = report["policies"][p]["groups"][group]
            lines += [
                "",
                f"### {p} on {group}: {g['frames']} frames, {g['samples']} samples",
                "",
                "confusion (rows true, columns predicted: forward, transition, failure):",
                "",
            ]
            lines += [
                "    " + "  ".join(f"{n:7d}" for n in row) for row in g["confusion"]["counts"]
            ]
            names = [str(s) for s in STATUSES]
            by = g["per_command_status_decision"]
            lines.append("")
            lines += _table(
                ["command", "accuracy", "at decision points", *(f"{n} (decision)" for n in names)],
                [
                    [c, _fmt(v["accuracy"]), _fmt(v["decision_accuracy"])]
                    + [_fmt(by[c][n]) for n in names]
                    for c, v in g["per_command"].items()
                ],
            )
            lines += ["", f"within {report['config']['near']:g} m of a junction, by its kind:", ""]
            lines += _table(
                ["junction", "samples", "accuracy", *names],
                [
                    [k, str(v["n"]), _fmt(v["accuracy"]), *(_fmt(v[n]) for n in names)]
                    for k, v in g["per_junction_kind"].items()
                ],
            )
            t = g["transition_fire_m"]
            lines += [
                "",
                "transition fires (metres driven relative to the junction centre; "
                "negative = before; executor's 10-vote majority):",
                "",
            ]
            for k in ("label_vs_centre", "policy_vs_centre", "policy_minus_label"):
                s = t[k]
                lines.append(
                    f"- {k}: "
                    + (
                        f"median {s['median']:+.2f}, p10 {s['p10']:+.2f}, "
                        f"p90 {s['p90']:+.2f} (n={s['n']})"
                        if s
                        else "–"
                    )
                )
            lines.append(
                f"- visits where the label fires but the policy never does: "
                f"{t['missed_visits']}; policy fires but the label never does: "
                f"{t['spurious_visits']}"
            )
    return "\n".join(lines) + "\n"
