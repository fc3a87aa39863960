"""Batches made one step ahead on a worker thread (:mod:`dialnav.train.nav_ahead`)."""

from __future__ import annotations

import threading
from collections.abc import Callable

import pytest

from dialnav.train.nav_ahead import ahead


def recorder() -> tuple[list[tuple[int, str]], Callable[[int], int]]:
    calls: list[tuple[int, str]] = []

    def make(k: int) -> int:
        calls.append((k, threading.current_thread().name))
        return k * k

    return calls, make


@pytest.mark.parametrize("prefetch", [True, False])
def test_every_item_comes_once_in_order(prefetch: bool) -> None:
    calls, make = recorder()
    assert list(ahead(make, range(5), prefetch)) == [0, 1, 4, 9, 16]
    assert [k for k, _ in calls] == [0, 1, 2, 3, 4]
    on_worker = {name.startswith("batches") for _, name in calls}
    assert on_worker == {prefetch}


def test_nothing_is_made_for_no_items() -> None:
    calls, make = recorder()
    assert list(ahead(make, range(0))) == []
    assert calls == []


def test_leaving_early_makes_at_most_the_one_in_flight() -> None:
    calls, make = recorder()
    items = ahead(make, range(100))
    assert [next(items), next(items)] == [0, 1]
    items.close()  # waits for the call in flight (item 2), starts none after it
    assert [k for k, _ in calls] == [0, 1, 2]


def test_an_error_in_the_worker_reaches_the_loop() -> None:
    def make(k: int) -> int:
        if k == 2:
            raise ValueError("bad batch 2")
        return k

    items = ahead(make, range(5))
    assert [next(items), next(items)] == [0, 1]
    with pytest.raises(ValueError, match="bad batch 2"):
        next(items)
