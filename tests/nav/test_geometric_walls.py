"""The geometric policy on dotted walls: a real scan leaves gaps of a cell or two in a wall, and
probes must not see through them (no branch, no wider hallway), while a real opening stays open."""

from __future__ import annotations

import numpy as np
import pytest
from tests.nav.conftest import CFG

from dialnav.nav import GeometricPolicy
from dialnav.nav.geometric import GeometricConfig, _close_gaps
from dialnav.nav.semantics import Direction


@pytest.mark.parametrize(
    ("step", "gap", "filled"),
    [
        ((0, 1), 1, True),  # along a row
        ((1, 0), 2, True),  # along a column
        ((1, 1), 2, True),  # along a diagonal
        ((1, -1), 1, True),  # along the other diagonal
        ((0, 1), 3, False),  # wider than wall_gap: an opening
    ],
)
def test_close_gaps_fills_gaps_up_to_wall_gap(
    step: tuple[int, int], gap: int, filled: bool
) -> None:
    crop = np.zeros((3, 16, 16), np.float32)
    crop[1] = 1.0
    (dr, dc), r0, c0 = step, 5, 6
    crop[2, r0, c0] = crop[2, r0 + (gap + 1) * dr, c0 + (gap + 1) * dc] = 0.5
    out = _close_gaps(crop, 0.2, 2)
    run = [(r0 + k * dr, c0 + k * dc) for k in range(1, gap + 1)]
    assert all(bool(out[2][cell] == 1.0) is filled for cell in run)
    assert int((out[2] > 0).sum()) == 2 + (gap if filled else 0)  # nothing else changes
    assert np.array_equal(out[:2], crop[:2])


def test_close_gaps_ignores_cells_below_the_occupied_threshold() -> None:
    crop = np.zeros((3, 8, 8), np.float32)
    crop[2, 3, 2] = crop[2, 3, 4] = 0.1
    assert np.array_equal(_close_gaps(crop, 0.2, 2), crop)


def _hallway(period: int) -> np.ndarray:
    """Crop in a 2.2 m hallway along the robot's heading: a solid right wall, and a left wall
    (an open office beyond it) of which a scan caught one crop cell in ``period``."""
    crop = np.zeros((3, CFG.size, CFG.size), np.float32)
    crop[1] = 1.0
    crop[1, :, 37:39], crop[2, :, 37:39] = 0.0, 1.0  # y = -1.1 m and beyond
    rows = np.arange(CFG.size)[:: max(period, 1)]
    crop[1, rows, 26], crop[2, rows, 26] = 0.0, 1.0  # y = +1.1 m
    return crop


@pytest.mark.parametrize("period", [2, 3])
def test_dotted_wall_reads_as_the_solid_wall(period: int) -> None:
    solid = GeometricPolicy().goals(_hallway(1))
    dotted = _hallway(period)
    assert GeometricPolicy().goals(dotted) == solid
    assert solid[Direction.FORWARD] == pytest.approx((4.9, 0.0), abs=1e-9)  # on the centreline
    if period == 3:  # without closing, probes out through the gaps pull the centreline left
        assert GeometricPolicy(GeometricConfig(wall_gap=0)).goals(dotted) != solid
