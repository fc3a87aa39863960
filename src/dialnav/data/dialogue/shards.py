"""Versioned JSONL shards + manifest: atomic writes, and a reader that trusts only the manifest.

Layout of a corpus folder::

    manifest.json                      written last: version, seed, counts, speakers, shard hashes
    dialogue-v2-00000.jsonl …          one sample per line (fields of :data:`sample.FIELDS`)
    tts-asr.jsonl                      real TTS → ASR transcripts (a shard of its own)
    stats.md, stats.json               the statistics report

Every file is written to a temporary name and renamed into place; the old manifest is removed
before any shard is touched, so an interrupted run leaves a folder the reader rejects rather than
one it half-accepts. The reader checks every shard's SHA-256 and line count against the manifest.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any

from dialnav._atomic import write_atomic as _write_atomic
from dialnav.data.dialogue.sample import Sample
from dialnav.errors import DataError

__all__ = [
    "MANIFEST",
    "iter_corpus",
    "load_corpus",
    "prepare_dir",
    "read_manifest",
    "write_atomic",
    "write_corpus",
    "write_shards",
]

MANIFEST = "manifest.json"
# Files a corpus build writes (removed from a folder it overwrites, so none is left stale).
OWN_FILES = (
    "dialogue-v*-*.jsonl",
    "samples-*.jsonl",
    "tts-asr.jsonl",
    "stats.md",
    "stats.json",
    ".*.tmp",
)


def prepare_dir(out: Path, *, force: bool) -> None:
    """Make ``out`` ready for a corpus: created if missing; a non-empty one needs ``force``."""
    if str(out).strip() == "":
        raise DataError("output folder is empty; give a folder such as data/dialogue")
    if out.exists() and not out.is_dir():
        raise DataError(f"output {out} exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise DataError(f"cannot create output folder {out}: {err.strerror}") from err
    if not os.access(out, os.W_OK | os.X_OK):
        raise DataError(f"output folder {out} is not writable")
    if any(out.iterdir()):
        if not force:
            raise DataError(f"output folder {out} is not empty; pass --force to overwrite it")
        (out / MANIFEST).unlink(missing_ok=True)  # the old corpus stops being readable first
        for pattern in OWN_FILES:
            for stale in out.glob(pattern):
                stale.unlink()


def write_atomic(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and an atomic rename."""
    _write_atomic(path, data, error=DataError)


def _line(sample: Sample) -> bytes:
    return (json.dumps(sample.to_json(), ensure_ascii=False, separators=(",", ":")) + "\n").encode()


def write_shards(
    out: Path,
    samples: Iterable[Sample],
    *,
    prefix: str,
    shard_size: int,
    on_sample: Callable[[Sample], None] | None = None,
) -> list[dict[str, Any]]:
    """Write ``samples`` as shards ``{prefix}-00000.jsonl`` …; returns their manifest entries."""
    entries: list[dict[str, Any]] = []
    lines: list[bytes] = []

    def flush() -> None:
        name = f"{prefix}-{len(entries):05d}.jsonl" if shard_size else f"{prefix}.jsonl"
        data = b"".join(lines)
        write_atomic(out / name, data)
        entries.append(
            {"file": name, "lines": len(lines), "sha256": hashlib.sha256(data).hexdigest()}
        )
        lines.clear()

    for sample in samples:
        lines.append(_line(sample))
        if on_sample is not None:
            on_sample(sample)
        if shard_size and len(lines) >= shard_size:
            flush()
    if lines:
        flush()
    return entries


def write_corpus(
    out: Path | str,
    samples: Iterable[Sample],
    *,
    force: bool = False,
    shard_size: int = 10_000,
    meta: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """Write any samples as a corpus folder the reader accepts (shards, then the manifest).

    For hand-made or filtered sample sets (tests, evaluation sets); ``meta`` goes into the
    manifest. Returns the manifest.
    """
    out = Path(out)
    prepare_dir(out, force=force)
    rows = list(samples)
    shards = write_shards(out, rows, prefix="samples", shard_size=shard_size)
    manifest = {
        **(meta or {}),
        "generator": (meta or {}).get("generator", "custom"),
        "counts": {"samples": len(rows)},
        "speakers": sorted({s.speaker for s in rows}),
        "shards": shards,
    }
    write_atomic(out / MANIFEST, (json.dumps(manifest, indent=2) + "\n").encode())
    return manifest


def read_manifest(folder: Path | str) -> dict[str, Any]:
    """The corpus manifest (raises :class:`DataError` when missing or malformed)."""
    path = Path(folder) / MANIFEST
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError as err:
        raise DataError(f"{folder} has no {MANIFEST}; it is not a (finished) corpus") from err
    except (OSError, json.JSONDecodeError) as err:
        raise DataError(f"cannot read {path}: {err}") from err
    if not isinstance(manifest, dict) or not isinstance(manifest.get("shards"), list):
        raise DataError(f"{path} is not a corpus manifest (no shard list)")
    return manifest


def iter_corpus(
    folder: Path | str,
    *,
    folds: Iterable[int] | None = None,
    exclude_folds: Iterable[int] = (),
    sources: Iterable[str] | None = None,
) -> Iterator[Sample]:
    """Samples of a corpus, checked against its manifest, optionally filtered by fold and source.

    Leave-one-fold-out training: ``exclude_folds=[k]``; its evaluation: ``folds=[k]``.
    """
    folder = Path(folder)
    manifest = read_manifest(folder)
    keep = set(folds) if folds is not None else None
    drop = set(exclude_folds)
    want = set(sources) if sources is not None else None
    for entry in manifest["shards"]:
        path = folder / str(entry["file"])
        try:
            data = path.read_bytes()
        except OSError as err:
            raise DataError(f"shard {path} listed in the manifest cannot be read: {err}") from err
        if hashlib.sha256(data).hexdigest() != entry.get("sha256"):
            raise DataError(f"shard {path} does not match its manifest hash; regenerate the corpus")
        rows = data.splitlines()
        if len(rows) != entry.get("lines"):
            raise DataError(
                f"shard {path} has {len(rows)} lines, manifest says {entry.get('lines')}"
            )
        for n, row in enumerate(rows, 1):
            try:
                sample = Sample.from_json(json.loads(row))
            except json.JSONDecodeError as err:
                raise DataError(f"{path}:{n}: not JSON: {err.msg}") from err
            if keep is not None and sample.fold not in keep:
                continue
            if sample.fold in drop or (want is not None and sample.source not in want):
                continue
            yield sample


def load_corpus(
    folder: Path | str,
    *,
    folds: Iterable[int] | None = None,
    exclude_folds: Iterable[int] = (),
    sources: Iterable[str] | None = None,
) -> list[Sample]:
    """All samples of :func:`iter_corpus` as a list."""
    return list(iter_corpus(folder, folds=folds, exclude_folds=exclude_folds, sources=sources))
