"""Atomic file writes: a temporary file in the target's folder, renamed over it when complete.

A reader never sees a half-written file, and an interrupted write leaves nothing behind.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

from dialnav.errors import DialnavError

__all__ = ["atomic_file", "write_atomic"]


@contextmanager
def atomic_file(
    path: str | os.PathLike[str], *, error: type[DialnavError] = DialnavError
) -> Iterator[IO[bytes]]:
    """Open a temporary binary file beside ``path``; on a clean exit it is flushed to disk, made
    world-readable (0644) and renamed to ``path``; on any exception it is removed.

    A failure to create or write the file raises ``error`` (a :class:`DialnavError`) naming it.
    """
    target = Path(path)
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as err:
        raise error(f"cannot write in {target.parent}: {err.strerror}") from err
    try:
        with os.fdopen(fd, "wb") as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes files private; outputs are meant to be shared
        os.replace(tmp, target)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise error(f"cannot write {target}: {err.strerror}") from err
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_atomic(
    path: str | os.PathLike[str], data: bytes | str, *, error: type[DialnavError] = DialnavError
) -> None:
    """Write ``data`` (bytes, or text as UTF-8) to ``path`` atomically."""
    payload = data.encode("utf-8") if isinstance(data, str) else data
    with atomic_file(path, error=error) as fh:
        fh.write(payload)
