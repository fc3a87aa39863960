"""Versioned shards (one ``.npz`` per building drive) and the manifest that describes a dataset.

Every file is written to a temporary name and renamed, and the manifest is rewritten after each
shard, so an interrupted run leaves a valid, smaller dataset that a rerun completes.
"""

from __future__ import annotations

import hashlib
import io
import json
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav._atomic import write_atomic
from dialnav.data.nav.record import Recording
from dialnav.errors import DataError
from dialnav.nav.output import STATUSES
from dialnav.plan.commands import COMMAND_NAMES

__all__ = [
    "DATA_FORMAT",
    "MANIFEST",
    "atomic_write",
    "count_stats",
    "iter_shards",
    "load_manifest",
    "load_shard",
    "manifest_hash",
    "write_manifest",
    "write_shard",
]

# Layout version of shards and manifest; bump when fields change meaning.
DATA_FORMAT = "dialnav-nav-data-v1"
MANIFEST = "manifest.json"
_FIELDS = tuple(Recording.__slots__)


def atomic_write(path: Path, payload: bytes) -> None:
    """Write ``payload`` to ``path`` via a temporary file and a rename (never a partial file)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, payload)


def count_stats(status: npt.NDArray[np.int8]) -> dict[str, dict[str, int]]:
    """Samples per command and status from a ``(T, 10)`` status array."""
    return {
        name: {str(s): int(np.count_nonzero(status[:, i] == k)) for k, s in enumerate(STATUSES)}
        for i, name in enumerate(COMMAND_NAMES)
    }


def write_shard(
    out_dir: Path, name: str, rec: Recording, meta: Mapping[str, Any]
) -> dict[str, Any]:
    """Write one shard; returns its manifest entry (file, sha256, frames, stats, meta)."""

    buf = io.BytesIO()
    np.savez_compressed(buf, **rec.arrays())
    payload = buf.getvalue()
    file = f"{name}.npz"
    atomic_write(out_dir / file, payload)
    return {
        "file": file,
        "sha256": hashlib.sha256(payload).hexdigest(),
        "frames": len(rec),
        "stats": count_stats(rec.status),
        **meta,
    }


def write_manifest(out_dir: Path, manifest: Mapping[str, Any]) -> None:
    """Write ``manifest.json`` atomically, with dataset-wide frames, still frames dropped and
    stats summed from the shards."""
    total: dict[str, dict[str, int]] = {n: {str(s): 0 for s in STATUSES} for n in COMMAND_NAMES}
    for shard in manifest["shards"]:
        for name, counts in shard["stats"].items():
            for status, n in counts.items():
                total[name][status] += n
    doc = {
        **manifest,
        "frames": sum(s["frames"] for s in manifest["shards"]),
        "still_dropped": sum(int(s.get("still_dropped", 0)) for s in manifest["shards"]),
        "stats": total,
    }
    atomic_write(out_dir / MANIFEST, (json.dumps(doc, indent=1) + "\n").encode())


def load_manifest(data_dir: str | Path) -> dict[str, Any]:
    """The manifest of a dataset directory, checked for format and commands."""
    path = Path(data_dir) / MANIFEST
    try:
        doc: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(
            f"no {MANIFEST} in {data_dir}; make a dataset with `dialnav data nav`"
        ) from None
    except (OSError, ValueError) as err:
        raise DataError(f"{path} is not a readable manifest: {err}") from err
    if doc.get("format") != DATA_FORMAT:
        raise DataError(f"{path} has format {doc.get('format')!r}, expected {DATA_FORMAT!r}")
    if doc.get("commands") != list(COMMAND_NAMES):
        raise DataError(f"{path} was made for other commands than {list(COMMAND_NAMES)}")
    return doc


def manifest_hash(doc: Mapping[str, Any]) -> str:
    """A stable hash of a manifest's content (checkpoints record which data they saw)."""
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:16]


def load_shard(
    data_dir: str | Path, entry: Mapping[str, Any], verify: bool = True
) -> dict[str, np.ndarray]:
    """One shard's arrays; with ``verify``, its checksum must match the manifest."""
    path = Path(data_dir) / entry["file"]
    try:
        payload = path.read_bytes()
    except OSError as err:
        raise DataError(f"cannot read shard {path}: {err}") from err
    if verify and hashlib.sha256(payload).hexdigest() != entry["sha256"]:
        raise DataError(f"shard {path} does not match its manifest checksum (corrupt or replaced)")

    try:
        with np.load(io.BytesIO(payload)) as npz:
            arrays = {k: npz[k] for k in _FIELDS}
    except (KeyError, ValueError, OSError) as err:
        raise DataError(f"shard {path} is not a valid {DATA_FORMAT} shard: {err}") from err
    if len({len(a) for a in arrays.values()}) != 1:
        raise DataError(f"shard {path} has arrays of different lengths")
    return arrays


def iter_shards(
    data_dir: str | Path, doc: Mapping[str, Any]
) -> Iterator[tuple[Mapping[str, Any], dict[str, np.ndarray]]]:
    """Every shard entry of a manifest with its arrays."""
    for entry in doc["shards"]:
        yield entry, load_shard(data_dir, entry)
