"""Swept-footprint checks against robot-frame obstacle points."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.navigation import Footprint, FootprintChecker, grid_points, scan_points
from dialnav.navigation.collision import arc_poses
from dialnav.types import LaserScan, OccupancyGrid, Pose2D

CHECK = FootprintChecker(Footprint(1.0, 0.7))


def wall_ahead(x: float) -> np.ndarray:
    """Points of a wall across the robot's path at ``x`` m."""
    return np.stack((np.full(41, x), np.linspace(-2, 2, 41)), axis=1)


@pytest.mark.parametrize("x", [1.0, 1.5, 2.3])
def test_free_arc_stops_at_a_wall_ahead(x):
    free = CHECK.free_arc(wall_ahead(x), 0.0, 3.0, 0.0, 0.01)
    assert free == pytest.approx(x - 0.5, abs=0.02)
    padded = CHECK.free_arc(wall_ahead(x), 0.0, 3.0, 0.1, 0.01)
    assert padded == pytest.approx(x - 0.6, abs=0.02)


def test_reversing_ignores_a_wall_ahead():
    assert CHECK.free_arc(wall_ahead(0.7), 0.0, -1.0, 0.05, 0.05) == pytest.approx(1.0)


def test_rotation_in_a_narrow_corridor():
    # Walls 0.75 m to each side: rotation sweeps 0.61 m, so it is free when centred...
    walls = np.concatenate(
        [np.stack((np.linspace(-3, 3, 121), np.full(121, s * 0.75)), axis=1) for s in (-1, 1)]
    )
    assert CHECK.free_rotation(walls, math.pi, 0.0, 0.05) == pytest.approx(math.pi)
    # ... and blocked 0.2 m off centre.
    shifted = walls + np.array([0.0, 0.2])
    assert CHECK.free_rotation(shifted, math.pi / 2, 0.0, 0.05) < 0.6


@given(
    st.floats(-2, 2, allow_nan=False),
    st.floats(-2, 2, allow_nan=False),
)
def test_clearance_is_zero_exactly_for_points_inside(x, y):
    point = np.array([[x, y]])
    inside = bool(CHECK.hits(point, np.zeros((1, 3)), 0.0)[0])
    clearance = CHECK.clearance(point)
    assert (clearance == 0.0) == inside
    assert clearance >= 0.0


@given(st.floats(-3, 3, allow_nan=False), st.floats(0.0, 2.0, allow_nan=False))
def test_arc_poses_are_on_a_circle_of_the_curvature(k, s):
    pose = arc_poses(k, np.array([s]))[0]
    assert pose[2] == pytest.approx(k * s, abs=1e-9)
    if abs(k) > 1e-3:
        # Distance from the circle's centre (0, 1/k) is the radius.
        assert math.hypot(pose[0], pose[1] - 1 / k) == pytest.approx(1 / abs(k), rel=1e-6)


def test_scan_points_drop_inf_nan_and_short_returns():
    ranges = np.array([1.0, np.inf, np.nan, 0.05, 2.0, 9.0])
    scan = LaserScan(0.0, 0.0, math.pi, math.pi / 3, 0.1, 20.0, ranges)
    pts = scan_points(scan, max_range=5.0)
    assert pts.shape == (2, 2)
    assert np.allclose(pts[0], (1.0, 0.0))
    assert np.allclose(pts[1], (2.0 * math.cos(4 * math.pi / 3), 2.0 * math.sin(4 * math.pi / 3)))


def test_grid_points_are_in_the_robot_frame():
    data = np.zeros((100, 100), np.int8)
    data[50, 70] = 100  # centre (3.525, 2.525)
    grid = OccupancyGrid(data, 0.05)
    pts = grid_points(grid, Pose2D(2.525, 2.525, math.pi / 2), 3.0, 65)
    assert pts.shape == (1, 2)
    assert np.allclose(pts[0], (0.0, -1.0), atol=1e-9)
    assert grid_points(grid, Pose2D(-50.0, -50.0), 3.0, 65).shape == (0, 2)
