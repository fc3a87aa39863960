"""``dialnav.errors.require_positive``: the one check behind every "must be > 0" config field."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pytest

from dialnav.errors import ConfigError, require_positive


@dataclass(frozen=True)
class _Limits:
    speed: float = 1.0
    range_m: float = 2.0


def test_positive_fields_pass() -> None:
    require_positive(_Limits(), ("speed", "range_m"), "m")


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan])
def test_the_bad_field_is_named_with_its_value_and_unit(bad: float) -> None:
    with pytest.raises(ConfigError, match=rf"_Limits\.range_m must be > 0 m, got {bad!r}"):
        require_positive(_Limits(range_m=bad), ("speed", "range_m"), "m")
