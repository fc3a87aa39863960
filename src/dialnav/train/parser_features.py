"""On-disk cache of the frozen encoder's token states, so training epochs never re-run it.

The encoder is frozen, so each sample's token states depend only on (encoder, sample). They are
computed once with the exported ONNX encoder (the very model the runtime reads) and written in
chunks of :data:`CHUNK` samples, ``chunk-NNNNN.npz`` holding::

    states   (sum T_i, H) float16   token states of every sample, concatenated
    ids      (sum T_i,)   int32     their word-piece ids (for the decoder's own lexical embedding)
    offsets  (n + 1,)     int64     sample i is rows offsets[i]:offsets[i + 1]
    keys     (n,)         str       sample ids, in chunk order

Each chunk is written atomically and named by its position in the sample list, and the cache's
``key.json`` names the encoder file hash, the input length and the sample ids, so an interrupted
encoding resumes at the first missing chunk and a cache made for other inputs is never read.

Where the encoder's top layers are fine-tuned (``dialnav train parser --tune-layers K``), only
its lower part is frozen: a :class:`StateSource` then caches the states entering the tuned layers.
"""

from __future__ import annotations

import hashlib
import io
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import write_atomic
from dialnav.dialogue.neural import TextEncoder
from dialnav.errors import DataError

__all__ = ["CHUNK", "EncodedSamples", "StateSource", "encode_cached", "file_hash"]

CHUNK = 2048  # samples per cache file
Progress = Callable[[str, int, int], None]  # (phase, done, total)


@dataclass(frozen=True, slots=True)
class EncodedSamples:
    """Token states and word-piece ids of samples, concatenated; sample i is a row slice."""

    states: np.ndarray  # (N_tokens, H) float16
    ids: np.ndarray  # (N_tokens,) int32
    offsets: np.ndarray  # (n + 1,) int64

    def __len__(self) -> int:
        """Number of samples."""
        return int(self.offsets.shape[0]) - 1

    def rows(self, i: int) -> slice:
        """The rows of sample ``i``."""
        return slice(int(self.offsets[i]), int(self.offsets[i + 1]))


@dataclass(frozen=True, slots=True)
class StateSource:
    """What computes the cached states: a name for the cache key and an opener of the encoder."""

    fingerprint: str  # e.g. the SHA-256 of the encoder file
    open: Callable[[], TextEncoder]


def file_hash(path: Path) -> str:
    """SHA-256 of a file (names the exact encoder a cache was made with)."""
    digest = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _encode_chunk(encoder: TextEncoder, samples: Sequence[Sample]) -> dict[str, np.ndarray]:
    states, ids, offsets = [], [], [0]
    for s in samples:
        memory, pieces = encoder.encode(s.plan_in, s.text)  # (1, T, H), (1, T)
        memory = memory[0]
        states.append(memory.astype(np.float16))
        ids.append(pieces[0].astype(np.int32))
        offsets.append(offsets[-1] + memory.shape[0])
    return {
        "states": np.concatenate(states),
        "ids": np.concatenate(ids),
        "offsets": np.asarray(offsets, dtype=np.int64),
        "keys": np.asarray([s.id for s in samples]),
    }


def encode_cached(
    samples: Sequence[Sample],
    model_dir: Path,
    cache: Path,
    max_subwords: int,
    progress: Progress,
    *,
    threads: int = 1,
    source: StateSource | None = None,
) -> EncodedSamples:
    """The encoder states of ``samples`` (in order), from ``cache`` or computed into it, by
    ``source`` (default: the ONNX encoder in ``model_dir``)."""
    source = source or StateSource(
        file_hash(model_dir / "encoder.onnx"),
        lambda: TextEncoder.load(model_dir, max_subwords, threads),
    )
    key = {
        "encoder_sha256": source.fingerprint,
        "max_subwords": max_subwords,
        "samples": hashlib.sha256("\n".join(s.id for s in samples).encode()).hexdigest(),
        "chunk": CHUNK,
    }
    cache.mkdir(parents=True, exist_ok=True)
    key_file = cache / "key.json"
    if key_file.is_file() and json.loads(key_file.read_text(encoding="utf-8")) != key:
        raise DataError(
            f"{cache} caches encoder states of other samples or another encoder; "
            "give another cache folder or delete it"
        )
    write_atomic(key_file, (json.dumps(key, indent=2) + "\n").encode())
    encoder: TextEncoder | None = None
    parts: list[dict[str, np.ndarray]] = []
    for start in range(0, len(samples), CHUNK):
        chunk = samples[start : start + CHUNK]
        path = cache / f"chunk-{start // CHUNK:05d}.npz"
        if not path.is_file():
            encoder = encoder or source.open()
            buffer = io.BytesIO()
            np.savez(buffer, **_encode_chunk(encoder, chunk))  # type: ignore[arg-type]
            write_atomic(path, buffer.getvalue())
        with np.load(path) as data:
            part = {name: data[name] for name in ("states", "ids", "offsets", "keys")}
        if list(part["keys"]) != [s.id for s in chunk]:
            raise DataError(f"{path} holds other samples than expected; delete {cache}")
        parts.append(part)
        progress("encode", min(start + CHUNK, len(samples)), len(samples))
    return _join(parts)


def _join(parts: list[dict[str, np.ndarray]]) -> EncodedSamples:
    offsets, base = [np.zeros(1, dtype=np.int64)], 0
    for p in parts:
        offsets.append(p["offsets"][1:] + base)
        base += int(p["offsets"][-1])
    return EncodedSamples(
        states=np.concatenate([p["states"] for p in parts]),
        ids=np.concatenate([p["ids"] for p in parts]),
        offsets=np.concatenate(offsets),
    )
