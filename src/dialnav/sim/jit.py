"""Lazy numba compilation: kernels are plain Python until first called, then compiled once."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from dialnav._optional import require

__all__ = ["lazy_njit"]


class lazy_njit:  # noqa: N801 - used as a decorator, like numba.njit
    """Decorator: compile ``fn`` with ``numba.njit(cache=True)`` on its first call.

    Importing a module of kernels therefore needs no numba; calling one without numba installed
    raises :class:`~dialnav.errors.MissingExtraError` naming the ``sim`` extra.
    """

    def __init__(self, fn: Callable[..., Any]) -> None:
        self.py_func = fn
        self._compiled: Callable[..., Any] | None = None
        self.__doc__ = fn.__doc__

    def __call__(self, *args: Any) -> Any:
        if self._compiled is None:
            numba = require("numba", "sim")
            self._compiled = numba.njit(cache=True, nogil=True)(self.py_func)
        return self._compiled(*args)
