"""ATE with SE(2) alignment and map agreement, on cases with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tests.sim.worlds import hallway_loop, room

from dialnav.errors import DataError
from dialnav.mapping import absolute_trajectory_error, align_se2, map_agreement
from dialnav.types import OccupancyGrid, Pose2D


def _path(n: int = 50) -> list[Pose2D]:
    t = np.linspace(0, 6, n)
    return [Pose2D(float(3 * math.cos(a)), float(2 * math.sin(2 * a)), float(a)) for a in t]


@settings(max_examples=30, deadline=None)
@given(x=st.floats(-50, 50), y=st.floats(-50, 50), yaw=st.floats(-math.pi, math.pi))
def test_ate_is_zero_for_a_rigidly_moved_copy(x: float, y: float, yaw: float) -> None:
    truth = _path()
    moved = [Pose2D(x, y, yaw).compose(p) for p in truth]
    assert absolute_trajectory_error(moved, truth) == pytest.approx(0.0, abs=1e-6)
    shift = math.hypot(x, y)
    if abs(yaw) < 1e-12:
        assert absolute_trajectory_error(moved, truth, align=False) == pytest.approx(shift)


def test_ate_measures_noise_after_alignment() -> None:
    truth = _path(2000)
    rng = np.random.default_rng(0)
    noisy = [Pose2D(p.x + rng.normal(0, 0.1), p.y + rng.normal(0, 0.1), p.yaw) for p in truth]
    # RMSE of 2D Gaussian noise with std 0.1 per axis is 0.1 * sqrt(2).
    assert absolute_trajectory_error(noisy, truth) == pytest.approx(0.1 * math.sqrt(2), rel=0.05)


def test_alignment_recovers_the_transform_and_aligns_maps() -> None:
    truth = _path()
    frame = Pose2D(0.4, -0.3, 0.05)
    estimate = [frame.inverse().compose(p) for p in truth]  # truth seen from a shifted frame
    found = align_se2(estimate, truth)
    assert found.as_tuple() == pytest.approx(frame.as_tuple(), abs=1e-9)
    world = room(6.0, 4.0)
    # The same walls drawn in a frame shifted by 0.3 m.
    shifted = OccupancyGrid(world.data, 0.05, Pose2D(world.origin.x + 0.3, world.origin.y, 0.0))
    assert map_agreement(shifted, world).recall < 0.8
    fixed = map_agreement(shifted, world, estimate_to_truth=Pose2D(-0.3, 0.0, 0.0))
    assert fixed.precision == 1.0
    assert fixed.recall == 1.0


def test_ate_needs_paired_trajectories() -> None:
    with pytest.raises(DataError, match="3 and 2"):
        absolute_trajectory_error(_path(3), _path(2))


@pytest.mark.parametrize("world", [room(6.0, 4.0), hallway_loop()])
def test_truth_agrees_with_itself(world: OccupancyGrid) -> None:
    a = map_agreement(world, world)
    assert a.precision == 1.0
    assert a.recall == 1.0
    assert a.seen_wall_cells > 0


def test_a_shifted_map_loses_agreement_beyond_the_tolerance() -> None:
    world = room(6.0, 4.0)
    near = OccupancyGrid(world.data, 0.05, Pose2D(world.origin.x + 0.05, world.origin.y, 0))
    far = OccupancyGrid(world.data, 0.05, Pose2D(world.origin.x + 0.3, world.origin.y, 0))
    assert map_agreement(near, world).recall == 1.0
    assert map_agreement(far, world).recall < 0.8
    assert map_agreement(far, world).precision < map_agreement(near, world).precision


def test_unknown_estimate_has_seen_nothing() -> None:
    world = room(6.0, 4.0)
    blank = OccupancyGrid(np.full_like(world.data, -1), 0.05, world.origin)
    a = map_agreement(blank, world)
    assert (a.precision, a.recall, a.occupied_cells, a.seen_wall_cells) == (0.0, 0.0, 0, 0)
