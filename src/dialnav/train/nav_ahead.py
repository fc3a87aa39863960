"""Batches made one step ahead on a worker thread, so that preparing the next batch (decoding,
cutting, map noise, turned labels: mostly numpy and torch calls that release the GIL) overlaps
the network's training step on the other core."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from typing import TypeVar

__all__ = ["ahead"]

A = TypeVar("A")
T = TypeVar("T")


def ahead(make: Callable[[A], T], items: Sequence[A], prefetch: bool = True) -> Iterator[T]:
    """``make(item)`` for each of ``items``, in order; with ``prefetch`` each is made on one
    worker thread while the one before it is used (one call at a time, in order, so a random
    generator shared by the calls draws the same numbers). Leaving the loop early, or an
    exception in it, waits for the call in flight and makes no more."""
    if not prefetch:
        yield from (make(item) for item in items)
        return
    if not items:
        return
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="batches") as pool:
        coming: Future[T] = pool.submit(make, items[0])
        for k in range(1, len(items) + 1):
            ready = coming.result()
            if k < len(items):
                coming = pool.submit(make, items[k])
            yield ready
