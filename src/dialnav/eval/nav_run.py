"""The I/O edge of ``dialnav eval nav``: record the evaluation drives, run the policies, write
``report.json``, ``report.md`` and ``examples.png``."""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager, nullcontext
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from dialnav.data.nav.build import NavDataConfig, scene_specs
from dialnav.data.nav.drive import SOURCES, DriveConfig, route_poses
from dialnav.data.nav.labels import LabelConfig, label_drive
from dialnav.data.nav.record import Recording, record_scene
from dialnav.data.nav.scene import DriveScene
from dialnav.data.nav.shards import atomic_write, load_manifest, load_shard, write_shard
from dialnav.data.nav.worlds import map_scene, suite_specs
from dialnav.errors import ConfigError, ModelError
from dialnav.eval.nav import (
    Drive,
    EvalConfig,
    Predictions,
    centre_crops,
    drop_still,
    evaluate,
    markdown,
)
from dialnav.nav.output import STATUSES
from dialnav.nav.policy import POLICIES, NavPolicy, make_policy
from dialnav.plan.commands import COMMAND_NAMES

__all__ = ["pick_examples", "record_drives", "run_eval", "validation_drives"]


def record_drives(
    scenes: Sequence[tuple[str, str, Callable[[], DriveScene]]],
    source: str,
    seed: int,
    reporter: Any = None,
    cache: Path | None = None,
    *,
    label: LabelConfig | None = None,
) -> list[Drive]:
    """Drive and label each ``(name, group, make_scene)`` exactly as training data is made,
    with the labelling rule ``label`` (default :class:`LabelConfig`'s).

    With ``cache``, each drive is kept there as a shard (keyed by name, source and seed) and
    reused by later evaluations of other policies; a reused drive made with another labelling
    rule is labelled again from its poses, so one cache serves every rule.
    """
    label = label or LabelConfig()
    factory = SOURCES.get(source)
    if factory is None:
        raise ConfigError(f"unknown map source {source!r}; known: {', '.join(sorted(SOURCES))}")
    drives = []
    for name, group, make in scenes:
        key = f"{name}-{source}-{seed}"
        if cache is not None and (cache / f"{key}.json").is_file():
            entry = json.loads((cache / f"{key}.json").read_text(encoding="utf-8"))
            arrays = load_shard(cache, entry)
            # A cache written before labelling rules were recorded holds the paper's labels.
            made = (
                LabelConfig.from_dict(entry["label"]) if "label" in entry else LabelConfig.paper()
            )
            if made != label:
                arrays["goals"], arrays["status"] = label_drive(arrays["pose"], label)
            rec = Recording(**arrays)
            drives.append(Drive(name, group, tuple(entry["kinds"]), rec))
            continue
        scene = make()
        if reporter is not None:
            reporter.start(name, len(route_poses(scene.route, DriveConfig())))
        rec = record_scene(
            scene,
            factory(seed),
            label=label,
            tick=reporter.advance if reporter is not None else None,
        )
        drives.append(Drive(name, group, scene.kinds, rec))
        if cache is not None:
            meta = {"kinds": list(scene.kinds), "label": label.to_dict()}
            entry = write_shard(cache, key, rec, meta)
            atomic_write(cache / f"{key}.json", json.dumps(entry).encode())
    return drives


def validation_drives(
    data_dir: Path, val_every: int = 6, label: LabelConfig | None = None
) -> list[Drive]:
    """The validation buildings of a training dataset (every ``val_every``-th shard, the split
    ``dialnav train nav`` holds out) as drives, their junction kinds from the rebuilt scenes —
    a training-family check that never touches a test building. With ``label`` the drives are
    labelled again with that rule, else they keep the dataset's labels."""
    doc = load_manifest(data_dir)
    cfg = doc["config"]
    specs = {
        name: make
        for name, _, make in scene_specs(NavDataConfig(cfg["suite"], cfg["buildings"], cfg["seed"]))
    }
    drives = []
    for i, entry in enumerate(doc["shards"]):
        if i % val_every != val_every - 1 or entry["name"] not in specs:
            continue
        arrays = load_shard(data_dir, entry)
        if label is not None:
            arrays["goals"], arrays["status"] = label_drive(arrays["pose"], label)
        scene = specs[entry["name"]]()
        # Nearest junction again, from the rebuilt scene (a dataset made by older topology code
        # numbered its junctions differently).
        pts = scene.junctions.reshape(-1, 2)
        d = np.hypot(
            arrays["true_pose"][:, None, 0] - pts[None, :, 0],
            arrays["true_pose"][:, None, 1] - pts[None, :, 1],
        )
        arrays["junction"] = d.argmin(axis=1).astype(np.int16)
        arrays["junction_dist"] = d.min(axis=1).astype(np.float32)
        drives.append(Drive(entry["name"], "validation", scene.kinds, Recording(**arrays)))
    if not drives:
        raise ConfigError(f"{data_dir} has no validation shards (every {val_every}th)")
    return drives


def pick_examples(
    drives: Sequence[Drive], preds: Sequence[Predictions], n: int, policy: NavPolicy, seed: int = 0
) -> list[Any]:
    """``n`` crops for the picture: half where the policy errs, half where it is right, spread
    over statuses and decision points."""
    from dialnav.viz.nav import CropExample

    rng = np.random.default_rng(seed)
    cands: dict[bool, list[tuple[int, int, int]]] = {True: [], False: []}
    for d_i, (d, p) in enumerate(zip(drives, preds, strict=True)):
        rec = d.recording
        near = np.flatnonzero(rec.junction_dist <= 3.0)
        for f in rng.choice(near, size=min(len(near), 200), replace=False) if len(near) else []:
            for c in range(len(COMMAND_NAMES)):
                cands[bool(p.status[f, c] != rec.status[f, c])].append((d_i, int(f), c))
    out = []
    for wrong, k in ((True, n // 2), (False, n - min(n // 2, len(cands[True])))):
        pool = cands[wrong]
        for j in rng.choice(len(pool), size=min(k, len(pool)), replace=False) if pool else []:
            d_i, f, c = pool[int(j)]
            rec, p = drives[d_i].recording, preds[d_i]
            crop = centre_crops(rec.crops[f : f + 1], policy.crop_config)[0]
            out.append(
                CropExample(
                    crop,
                    COMMAND_NAMES[c],
                    (float(rec.goals[f, c, 0]), float(rec.goals[f, c, 1])),
                    str(STATUSES[rec.status[f, c]]),
                    (float(p.goals[f, c, 0]), float(p.goals[f, c, 1])),
                    str(STATUSES[p.status[f, c]]),
                )
            )
    return out


def _policies(name: str, model: Path | None) -> tuple[dict[str, NavPolicy], list[str]]:
    names = sorted(POLICIES) if name == "all" else [name]
    out: dict[str, NavPolicy] = {}
    notes = []
    for n in names:
        kwargs = {"model": model} if n.startswith("cnn") and model is not None else {}
        try:
            out[n] = make_policy(n, **kwargs)
        except ModelError as err:
            if name != "all":
                raise
            notes.append(f"{n} skipped: {err}")
    return out, notes


def run_eval(
    *,
    policy: str,
    model: Path | None,
    suite: str,
    buildings: int,
    seed: int,
    maps: Sequence[Path],
    source: str,
    out: Path,
    examples: int,
    cache: Path | None = None,
    data: Path | None = None,
    val_every: int = 6,
    label: LabelConfig | None = None,
    reporter_factory: Callable[[], AbstractContextManager[Any]] | None = None,
) -> dict[str, Any]:
    """Evaluate, write the report files into ``out``, return the report.

    ``data`` adds a training dataset's validation buildings (every ``val_every``-th shard, as
    :func:`validation_drives`; group ``validation``) to the drives recorded for ``suite`` and
    ``maps``. Every drive is scored against labels made with ``label`` (default
    :class:`LabelConfig`'s)."""
    label = label or LabelConfig()
    if "train" in suite.split("-") and buildings:
        raise ConfigError(f"{suite!r} is a training suite; evaluate on held-out buildings")
    policies, notes = _policies(policy, model)
    scenes: list[tuple[str, str, Callable[[], DriveScene]]] = [
        (name, "suite", make)
        for name, _, make in (suite_specs(suite, buildings, seed) if buildings else [])
    ]
    scenes += [(Path(m).stem, "real", partial(map_scene, m)) for m in maps]
    if not scenes and data is None:
        raise ConfigError("nothing to evaluate: give --buildings > 0, --map or --data")
    with reporter_factory() if reporter_factory else nullcontext() as bar:
        drives = record_drives(scenes, source, seed, bar, cache, label=label)
    if data is not None:
        drives += validation_drives(data, val_every, label)
    drives, dropped = drop_still(drives)
    report, preds = evaluate(drives, policies, EvalConfig())
    report["still_frames_dropped"] = dropped
    report["meta"] = {
        "suite": f"{suite} × {buildings}" if buildings else "none",
        "maps": ", ".join(str(m) for m in maps) or "none",
        **({"data": f"{data} (validation shards)"} if data is not None else {}),
        "source": source,
        "seed": seed,
        "labels": json.dumps(label.to_dict()),
        "frames scored": sum(len(d.recording) for d in drives),
        "still frames dropped (robot stuck)": sum(dropped.values()),
        "policies": ", ".join(policies),
        **({"notes": "; ".join(notes)} if notes else {}),
        **({"model": str(model)} if model else {}),
    }
    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / "report.json", (json.dumps(report, indent=1) + "\n").encode())
    atomic_write(out / "report.md", markdown(report).encode())
    if examples and policies:
        from dialnav.viz.maps import save_png
        from dialnav.viz.nav import render_examples

        first = "cnn" if "cnn" in policies else next(iter(policies))
        picked = pick_examples(drives, preds[first], examples, policies[first], seed)
        if picked:
            save_png(render_examples(picked, policies[first].crop_config), out / "examples.png")
    return report
