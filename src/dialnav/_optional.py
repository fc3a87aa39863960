"""Lazy imports of optional heavy packages, with an install hint when one is missing."""

from __future__ import annotations

import importlib
from types import ModuleType

from dialnav.errors import MissingExtraError

__all__ = ["require"]


def require(module: str, extra: str) -> ModuleType:
    """Import ``module`` or raise :class:`MissingExtraError` naming the extra that provides it."""
    try:
        return importlib.import_module(module)
    except ImportError as err:
        raise MissingExtraError(
            f"{module!r} is needed for this feature but is not installed; "
            f"install it with: pip install 'dialnav[{extra}]'"
        ) from err
