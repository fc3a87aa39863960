"""Shared pieces of the benchmarks: the machine note and timing helpers."""

from __future__ import annotations

import os
import platform
import time
from collections.abc import Callable

__all__ = ["machine_note", "per_second", "report_ratio"]


def machine_note() -> str:
    """One line naming the machine, so printed numbers can be compared honestly."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"machine: {cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def per_second(fn: Callable[[], object], *, min_seconds: float = 1.0, min_calls: int = 3) -> float:
    """Calls of ``fn`` per wall-clock second, measured over at least ``min_seconds``."""
    calls, start = 0, time.perf_counter()
    while True:
        fn()
        calls += 1
        elapsed = time.perf_counter() - start
        if elapsed >= min_seconds and calls >= min_calls:
            return calls / elapsed


def report_ratio(name: str, value: float, baseline: float, unit: str) -> None:
    """Print ``value`` against ``baseline`` (same process, same machine) as a ratio."""
    ratio = value / baseline if baseline else float("inf")
    print(f"{name}: {value:,.1f} {unit} vs baseline {baseline:,.1f} {unit} → {ratio:.2f}×")
