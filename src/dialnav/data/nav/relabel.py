"""``dialnav data nav --relabel``: label a recorded dataset again, without driving again.

A shard holds the estimated poses its labels came from (``pose``; the labeller's positions are
``pose[:, :2]`` of the same drive, :func:`~dialnav.data.nav.labels.label_drive`), so new labelling
rules need no new drives: every shard is copied with new ``goals`` and ``status`` into a new
dataset whose manifest records the label configuration and the source dataset (path and manifest
hash). Frames of a robot standing still are dropped on the way (``still``,
:mod:`~dialnav.data.nav.still`; labels come from the whole drive first, so they are the same as
without dropping). Shards are written atomically and the manifest after each one, so an
interrupted relabel resumes; the source is only read.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from dialnav.data.nav.build import Reporter
from dialnav.data.nav.labels import LabelConfig, label_drive
from dialnav.data.nav.record import Recording
from dialnav.data.nav.shards import (
    MANIFEST,
    load_manifest,
    load_shard,
    manifest_hash,
    write_manifest,
    write_shard,
)
from dialnav.data.nav.still import StillConfig
from dialnav.errors import DataError

__all__ = ["relabel_dataset"]

# Per-shard manifest fields a relabel rewrites (and dataset-wide ones it sums again).
_ENTRY = ("file", "sha256", "frames", "stats", "still_dropped")


def relabel_dataset(
    src: str | Path,
    out_dir: str | Path,
    label: LabelConfig | None = None,
    reporter: Reporter | None = None,
    still: StillConfig | None = None,
) -> dict[str, Any]:
    """Relabel every shard of the dataset ``src`` with ``label`` into ``out_dir``; the manifest.

    Crops, poses and junction facts are copied, without the frames ``still`` finds the robot
    standing still in (default :class:`StillConfig`; each shard's ``still_dropped`` counts
    them); ``reporter`` sees one ``start`` per shard and one ``advance`` per frame labelled.
    """
    source, out = Path(src), Path(out_dir)
    if source.resolve() == out.resolve():
        raise DataError(f"--out {out} is the source dataset; relabelling writes a new one")
    label = label or LabelConfig()
    still = still or StillConfig()
    old = load_manifest(source)
    header = {
        **{k: v for k, v in old.items() if k not in ("shards", *_ENTRY, "relabelled")},
        "config": {**old["config"], "label": label.to_dict(), "still": still.to_dict()},
        "relabelled": {"from": str(source), "manifest_hash": manifest_hash(old)},
    }
    shards: list[dict[str, Any]] = []
    if (out / MANIFEST).exists():
        done = load_manifest(out)
        if {k: done.get(k) for k in header} != header:
            raise DataError(f"{out} holds another dataset or labelling; use a new --out")
        shards = [s for s in done["shards"] if (out / s["file"]).exists()]
    finished = {s["name"] for s in shards}
    for entry in old["shards"]:
        if entry["name"] in finished:
            continue
        arrays = load_shard(source, entry)
        if reporter is not None:
            reporter.start(entry["name"], int(entry["frames"]))
        tick = reporter.advance if reporter is not None else None
        arrays["goals"], arrays["status"] = label_drive(arrays["pose"], label, tick)
        rec, dropped = Recording(**arrays).drop_still(still)
        meta = {
            **{k: v for k, v in entry.items() if k not in _ENTRY},
            "still_dropped": dropped + int(entry.get("still_dropped", 0)),
        }
        shards.append(write_shard(out, entry["file"].removesuffix(".npz"), rec, meta))
        write_manifest(out, {**header, "shards": shards})
    order = {e["name"]: i for i, e in enumerate(old["shards"])}  # the split goes by shard order
    shards.sort(key=lambda s: order.get(s["name"], len(order)))
    write_manifest(out, {**header, "shards": shards})
    return load_manifest(out)
