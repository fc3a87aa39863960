"""Fixtures of the navigation tests."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from tests.navigation.fakeworld import Drive, run_drive


@pytest.fixture
def drive() -> Callable[..., Drive]:
    """Drive the navigator in a :class:`~.fakeworld.FakeWorld` (see :func:`run_drive`)."""
    return run_drive
