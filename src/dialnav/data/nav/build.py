"""``dialnav data nav``: record and label drives through a suite's buildings into a dataset.

The dataset directory holds one shard per building and ``manifest.json`` (format, configs, seeds,
per-shard checksums, samples per command and status). A rerun with the same configuration skips
buildings already written, so an interrupted build resumes where it stopped.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from functools import partial
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from dialnav.data.nav.drive import SOURCES, DriveConfig, route_poses
from dialnav.data.nav.labels import LabelConfig
from dialnav.data.nav.record import STORE_CROP, record_scene
from dialnav.data.nav.scene import DRAWN, DriveScene, drawn_scene
from dialnav.data.nav.shards import (
    DATA_FORMAT,
    MANIFEST,
    load_manifest,
    write_manifest,
    write_shard,
)
from dialnav.data.nav.still import StillConfig
from dialnav.data.nav.worlds import suite_specs, varied_specs
from dialnav.errors import ConfigError, DataError
from dialnav.nav.output import STATUSES
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.world.suites import SUITES as WORLD_SUITES

__all__ = ["SCENE_SUITES", "NavDataConfig", "Reporter", "build_dataset", "scene_specs"]

# A scene to record: (name, JSON-ready facts, maker).
SceneSpec = tuple[str, dict[str, Any], Callable[[], DriveScene]]
# Suite id → (number of buildings, seed) → the scenes of that selection.
SCENE_SUITES: dict[str, Callable[[int, int], list[SceneSpec]]] = {}


def _drawn(n: int, seed: int) -> list[SceneSpec]:
    del seed  # the drawn floors are fixed
    names = list(DRAWN)[: n or None]
    return [(f"drawn-{name}", {"drawn": name}, partial(drawn_scene, name)) for name in names]


SCENE_SUITES["drawn-v0"] = _drawn
for _suite in WORLD_SUITES:
    SCENE_SUITES[_suite] = partial(suite_specs, _suite)
# Training floors turned against the grid, some ragged, some wider (see worlds.Variation).
SCENE_SUITES["office-train-varied-v0"] = varied_specs


@dataclass(frozen=True, slots=True)
class NavDataConfig:
    """What to record and how to label it."""

    suite: str = "office-train-v0"  # buildings to drive (never a test suite)
    buildings: int = 28  # how many buildings of the suite
    seed: int = 0  # selects the buildings and seeds the source's noise
    source: str = "slam"  # map source: "slam" (simulated LiDAR + online SLAM) or "true" map
    drive: DriveConfig = field(default_factory=DriveConfig)
    label: LabelConfig = field(default_factory=LabelConfig)
    still: StillConfig = field(default_factory=StillConfig)  # frames of a stuck robot dropped

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return asdict(self)


class Reporter(Protocol):
    """Progress sink of a build (the CLI draws a rich progress bar)."""

    def start(self, name: str, frames: int) -> None:
        """A building of ``frames`` frames begins."""

    def advance(self) -> None:
        """One frame was recorded."""


def scene_specs(cfg: NavDataConfig) -> list[SceneSpec]:
    """The scenes a configuration selects."""
    make = SCENE_SUITES.get(cfg.suite)
    if make is None:
        raise ConfigError(
            f"unknown scene suite {cfg.suite!r}; known: {', '.join(sorted(SCENE_SUITES))}"
        )
    if cfg.suite.startswith("office-test") or "test" in cfg.suite.split("-"):
        raise ConfigError(f"{cfg.suite!r} is a held-out test suite; training data never uses it")
    return make(cfg.buildings, cfg.seed)


def build_dataset(
    out_dir: str | Path,
    cfg: NavDataConfig,
    specs: Sequence[SceneSpec] | None = None,
    reporter: Reporter | None = None,
) -> dict[str, Any]:
    """Record, label and write every selected building; returns the manifest."""
    out = Path(out_dir)
    factory = SOURCES.get(cfg.source)
    if factory is None:
        raise ConfigError(f"unknown map source {cfg.source!r}; known: {', '.join(sorted(SOURCES))}")
    source = factory(cfg.seed)
    header = {
        "format": DATA_FORMAT,
        "config": cfg.to_dict(),
        "crop": STORE_CROP.to_dict(),
        "commands": list(COMMAND_NAMES),
        "statuses": [str(s) for s in STATUSES],
    }
    shards: list[dict[str, Any]] = []
    if (out / MANIFEST).exists():
        old = load_manifest(out)
        if {k: old.get(k) for k in header} != header:
            raise DataError(
                f"{out} holds a dataset made with another configuration; use a new --out"
            )
        shards = [s for s in old["shards"] if (out / s["file"]).exists()]
    done = {s["name"] for s in shards}
    for name, facts, make in specs if specs is not None else scene_specs(cfg):
        if name in done:
            continue
        scene = make()
        if reporter is not None:
            reporter.start(name, len(route_poses(scene.route, cfg.drive)))
        rec, still = record_scene(
            scene,
            source,
            drive=cfg.drive,
            label=cfg.label,
            tick=reporter.advance if reporter else None,
        ).drop_still(cfg.still)
        meta = {
            "name": name,
            "still_dropped": still,
            "scene": facts,
            "junctions": len(scene.kinds),
            "route_m": _length(scene),
        }
        shards.append(write_shard(out, name, rec, meta))
        write_manifest(out, {**header, "shards": shards})
    write_manifest(out, {**header, "shards": shards})
    return load_manifest(out)


def _length(scene: DriveScene) -> float:
    return float(np.hypot(*np.diff(scene.route, axis=0).T).sum())
