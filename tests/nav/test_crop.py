"""Crops: frame (ahead is up, left is left), channels, rotation invariance, bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.errors import ConfigError
from dialnav.nav import CropConfig, crop_grid, crop_to_local, local_to_crop
from dialnav.nav.crop import rotate_crop
from dialnav.types import OccupancyGrid, Pose2D

CFG = CropConfig()
EAST = draw_halls([Hall(0, 0, 20, 0, 2.0)])  # a hallway along +x, 2 m wide
NORTH = draw_halls([Hall(0, 0, 0, 20, 2.0)])  # the same along +y


def cell(x: float, y: float) -> tuple[int, int]:
    row, col = local_to_crop(x, y, CFG)
    return math.floor(row), math.floor(col)


def test_hallway_ahead_is_up_and_walls_are_left_and_right() -> None:
    crop = crop_grid(EAST, Pose2D(10.0, 0.0, 0.0), CFG)
    assert crop.shape == (3, 64, 64)
    assert crop.dtype == np.float32
    assert crop[1][cell(5.0, 0.0)] == 1.0  # free 5 m ahead
    assert crop[1][cell(-5.0, 0.0)] == 1.0  # and behind
    assert crop[2][cell(2.0, 1.1)] > 0.4  # wall 1.0-1.1 m to the left
    assert crop[2][cell(2.0, -1.1)] > 0.4  # and to the right
    assert crop[0][cell(2.0, 3.0)] == 1.0  # unknown beyond the walls


def test_rotating_the_robot_and_the_map_together_changes_nothing() -> None:
    a = crop_grid(EAST, Pose2D(10.0, 0.0, 0.0), CFG)
    b = crop_grid(NORTH, Pose2D(0.0, 10.0, math.pi / 2), CFG)
    assert np.abs(a - b).mean() < 0.01


def test_facing_backwards_flips_the_crop() -> None:
    grid = draw_halls([Hall(0, 0, 20, 0, 2.0), Hall(12, 0, 12, 6, 2.0)])  # branch left of +x
    ahead = crop_grid(grid, Pose2D(10.0, 0.0, 0.0), CFG)
    back = crop_grid(grid, Pose2D(14.0, 0.0, math.pi), CFG)
    assert ahead[1][cell(2.0, 3.0)] == 1.0  # branch ahead-left …
    assert back[1][cell(2.0, -3.0)] == 1.0  # … is ahead-right when driving the other way


def test_outside_the_map_is_unknown() -> None:
    data = np.zeros((10, 10), dtype=np.int8)
    crop = crop_grid(OccupancyGrid(data, 0.05), Pose2D(0.25, 0.25, 0.3), CFG)
    assert crop[0].mean() > 0.99
    assert crop[1].sum() > 0


@settings(max_examples=30, deadline=None)
@given(
    x=st.floats(-5, 25),
    y=st.floats(-5, 5),
    yaw=st.floats(-math.pi, math.pi),
)
def test_channels_are_fractions_that_sum_to_one(x: float, y: float, yaw: float) -> None:
    crop = crop_grid(EAST, Pose2D(x, y, yaw), CFG)
    assert crop.min() >= 0.0
    assert crop.max() <= 1.0
    np.testing.assert_allclose(crop.sum(axis=0), 1.0, atol=1e-5)


@given(x=st.floats(-6, 6), y=st.floats(-6, 6))
def test_local_and_crop_coordinates_are_inverse(x: float, y: float) -> None:
    row, col = local_to_crop(x, y, CFG)
    bx, by = crop_to_local(row, col, CFG)
    assert bx == pytest.approx(x, abs=1e-9)
    assert by == pytest.approx(y, abs=1e-9)


@pytest.mark.parametrize(
    "kwargs",
    [{"size": 7}, {"size": 65}, {"resolution": 0.0}, {"supersample": 0}, {"occupied_threshold": 0}],
)
def test_bad_crop_config_is_a_typed_error(kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigError):
        CropConfig(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize("deg", [-40.0, -15.0, 10.0, 30.0])
def test_a_rotated_crop_is_the_crop_of_the_turned_robot(deg: float) -> None:
    pose = Pose2D(10.0, 0.0, 0.0)
    turned = crop_grid(EAST, Pose2D(10.0, 0.0, math.radians(deg)), CFG)
    rotated = rotate_crop(crop_grid(EAST, pose, CFG), math.radians(deg), CFG)
    assert rotated.shape == (3, 64, 64)
    np.testing.assert_allclose(rotated.sum(axis=0), 1.0, atol=1e-5)
    inner = np.hypot(*np.meshgrid(np.arange(64) - 31.5, np.arange(64) - 31.5)) < 28  # 5.6 m
    # Resampling blurs walls by up to a cell: compare where the walls are, not exact values.
    assert np.mean(np.abs(rotated[1] - turned[1])[inner]) < 0.05
    assert np.mean(np.abs(rotated[2] - turned[2])[inner]) < 0.05


def test_rotating_a_crop_a_quarter_turn_moves_ahead_to_the_right() -> None:
    crop = np.zeros((3, 64, 64), dtype=np.float32)
    crop[0] = 1.0
    crop[:, *cell(4.3, 0.1)] = (0.0, 0.0, 1.0)  # an obstacle 4.3 m ahead
    turned = rotate_crop(crop, math.pi / 2, CFG)  # the robot turned left: it is on the right
    assert turned[2][cell(0.1, -4.3)] == pytest.approx(1.0)
    assert turned[2].sum() == pytest.approx(1.0)
    np.testing.assert_allclose(rotate_crop(crop, 0.0, CFG), crop, atol=1e-6)


def test_cells_from_outside_a_rotated_crop_are_unknown() -> None:
    crop = np.zeros((3, 64, 64), dtype=np.float32)
    crop[1] = 1.0  # all free
    turned = rotate_crop(crop, math.radians(45.0), CFG)
    assert turned[0][0, 0] == 1.0  # a corner comes from beyond the crop's edge
    assert turned[1][cell(0.0, 0.0)] == 1.0
