"""Helpers shared by CLI commands: reading text arguments safely, printing JSON, progress bars."""

from __future__ import annotations

import json
import logging
import sys
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dialnav._atomic import write_atomic
from dialnav.errors import DialnavError

if TYPE_CHECKING:
    from rich.console import Console
    from rich.progress import Progress

__all__ = [
    "MAX_INPUT_BYTES",
    "phase_progress",
    "print_json",
    "print_plan_summary",
    "read_text_arg",
    "warn_once",
    "write_json_atomic",
]

# Largest input read from stdin for one text argument.
MAX_INPUT_BYTES = 1_000_000


def task_progress(console: Console | None = None) -> Progress:
    """The rich bar of a long job: task description, bar, done/total, elapsed and remaining."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=console,
    )


def phase_progress(bar: Progress) -> Callable[[str, int, int], None]:
    """A ``(phase, done, total)`` callback (training, calibration, encoding) drawing one task of
    ``bar`` per phase."""
    tasks: dict[str, Any] = {}

    def progress(phase: str, done: int, total: int) -> None:
        if phase not in tasks:
            tasks[phase] = bar.add_task(phase, total=total)
        bar.update(tasks[phase], completed=done)

    return progress


def read_text_arg(value: str, what: str) -> str:
    """``value`` itself, or standard input when ``value`` is ``-``; never more than MAX_INPUT_BYTES.

    Non-UTF-8 bytes raise :class:`DialnavError` naming ``what``.
    """
    if value != "-":
        return value
    raw = sys.stdin.buffer.read(MAX_INPUT_BYTES + 1)
    if len(raw) > MAX_INPUT_BYTES:
        raise DialnavError(f"{what} on standard input is over {MAX_INPUT_BYTES} bytes")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as err:
        raise DialnavError(f"{what} is not valid UTF-8 (bad byte at offset {err.start})") from err


def print_plan_summary(info: dict[str, Any]) -> None:
    """Print a plan's ``plan``/``category``/``question``/``commands`` summary for people."""
    print(f"plan:     [{', '.join(info['plan'])}]")
    print(f"category: {info['category']}")
    print(f"question: {info['question']}")
    print(f"commands: {', '.join(info['commands']) or '(none)'}")


def print_json(value: Any) -> None:
    """Print ``value`` as one line of JSON."""
    print(json.dumps(value, ensure_ascii=False))


def write_json_atomic(path: Path, value: Any) -> None:
    """Write ``value`` as JSON to ``path`` via a temp file and a rename: never half-written."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise DialnavError(f"cannot write {path}: {err.strerror}") from err
    write_atomic(path, json.dumps(value, indent=2, ensure_ascii=False) + "\n")


class _FirstOnly(logging.Filter):
    """Lets the first record of each message template through and counts the rest."""

    def __init__(self) -> None:
        super().__init__()
        self.count: Counter[str] = Counter()
        self.first: dict[str, str] = {}

    def filter(self, record: logging.LogRecord) -> bool:
        key = str(record.msg)
        self.count[key] += 1
        self.first.setdefault(key, record.getMessage())
        return self.count[key] == 1


@contextmanager
def warn_once(logger: str = "dialnav.dialogue") -> Iterator[None]:
    """Within the block, each warning of ``logger`` is printed once; on leaving, one line says how
    many more of it there were (a batch job truncating thousands of long transcripts)."""
    log = logging.getLogger(logger)
    once = _FirstOnly()
    log.addFilter(once)
    try:
        yield
    finally:
        log.removeFilter(once)
        for key, n in once.count.items():
            if n > 1:
                log.warning("%d more like that: %s", n - 1, once.first[key])
