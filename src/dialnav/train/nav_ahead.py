"""Batches made one step ahead on a worker thread, so that preparing the next batch (decoding,
cutting, map noise, turned labels: mostly numpy and torch calls that release the GIL) overlaps
the network's training step on the other core."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from typing import TypeVar

__all__ = ["ahead"]

T = TypeVar("T")


def ahead(make: Callable[[int], T], n: int, prefetch: bool = True) -> Iterator[T]:
    """``make(0)``, …, ``make(n - 1)`` in order; with ``prefetch`` each is made on one worker
    thread while the one before it is used (one call at a time, in order, so a random
    generator shared by ``make`` draws the same numbers). Leaving the loop early, or an
    exception in it, waits for the call in flight and makes no more."""
    if not prefetch:
        yield from (make(k) for k in range(n))
        return
    if n <= 0:
        return
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="batches") as pool:
        coming: Future[T] = pool.submit(make, 0)
        for k in range(1, n + 1):
            ready = coming.result()
            if k < n:
                coming = pool.submit(make, k)
            yield ready
