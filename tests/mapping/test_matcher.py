"""The correlative scan matcher recovers known pose offsets."""

from __future__ import annotations

import math

import numpy as np
import pytest
from tests.sim.worlds import hallway_loop, room

from dialnav.mapping import Slam, Window
from dialnav.sim import Simulator
from dialnav.types import OccupancyGrid, Pose2D

WIDE = Window(
    linear=0.5,
    angular=math.radians(10),
    coarse_linear_step=0.1,
    coarse_angular_step=math.radians(1.0),
    fine_angular_step=math.radians(0.25),
)


def l_room() -> OccupancyGrid:
    """An 8 × 6 m room with a pillar and a notch, so every direction is constrained."""
    grid = room(8.0, 6.0)
    data = grid.data.copy()
    data[round(4.2 / 0.05) : round(5.0 / 0.05), round(2.0 / 0.05) : round(2.6 / 0.05)] = 100
    data[round(0.2 / 0.05) : round(2.0 / 0.05), round(6.0 / 0.05) : round(8.2 / 0.05)] = 100
    return OccupancyGrid(data, grid.resolution, grid.origin)


@pytest.mark.parametrize(
    ("dx", "dy", "dyaw_deg"),
    [(0.25, -0.2, 5.0), (-0.4, 0.1, -8.0), (0.0, 0.35, 2.5), (0.1, 0.1, 0.0)],
)
@pytest.mark.parametrize("world", ["room", "loop"])
def test_matcher_recovers_a_known_offset(world: str, dx: float, dy: float, dyaw_deg: float) -> None:
    grid, true = (
        (l_room(), Pose2D(3.1, 2.9, 0.4))
        if world == "room"
        else (
            hallway_loop(),
            Pose2D(9.7, 10.1, 0.05),
        )
    )
    sim = Simulator(grid, true, seed=4)
    slam = Slam()
    for _ in range(3):
        slam.update(sim.scan(), true)  # map the place from the true pose
    guess = Pose2D(true.x + dx, true.y + dy, true.yaw + math.radians(dyaw_deg))
    found = slam.match(sim.scan(), guess, WIDE)
    assert found.pose.distance_to(true) < 0.02
    assert abs(found.pose.yaw - true.yaw) < math.radians(0.3)
    assert found.score > 0.8


def test_a_scan_from_elsewhere_scores_low() -> None:
    grid = l_room()
    sim = Simulator(grid, Pose2D(3.1, 2.9, 0.4), seed=4)
    slam = Slam()
    slam.update(sim.scan(), sim.true_pose)
    other = Simulator(hallway_loop(), Pose2D(9.7, 10.1, 0.0), seed=4).scan()
    assert slam.match(other, sim.true_pose).score < slam.config.min_score


def test_matching_is_seed_stable() -> None:
    """The same scans give the same match: no hidden global state in the kernels."""
    grid = l_room()
    results = []
    for _ in range(2):
        sim = Simulator(grid, Pose2D(3.1, 2.9, 0.4), seed=9)
        slam = Slam()
        slam.update(sim.scan(), sim.true_pose)
        results.append(slam.match(sim.scan(), Pose2D(3.2, 2.8, 0.45)).pose.as_tuple())
    np.testing.assert_array_equal(results[0], results[1])
