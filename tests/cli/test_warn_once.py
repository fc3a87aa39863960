"""``warn_once``: a batch command prints each warning once, then how many more there were."""

from __future__ import annotations

import logging

import pytest

from dialnav.cli.common import warn_once


def test_a_repeated_warning_is_printed_once_then_counted(caplog: pytest.LogCaptureFixture) -> None:
    log = logging.getLogger("dialnav.dialogue")
    with caplog.at_level(logging.WARNING, logger="dialnav.dialogue"):
        with warn_once():
            for n in (130, 140, 150):
                log.warning("transcript is longer than %d word pieces", n)
            log.warning("another warning")
        log.warning("after the block")
        log.warning("after the block")
    assert [r.getMessage() for r in caplog.records] == [
        "transcript is longer than 130 word pieces",
        "another warning",
        "2 more like that: transcript is longer than 130 word pieces",
        "after the block",
        "after the block",
    ]
