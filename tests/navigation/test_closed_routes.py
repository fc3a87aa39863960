"""Routes seen closed from near by are remembered for the goal (a soft keep-out on the costmap).

A wall splits the world; its one real opening is in the north. A gap in the south is closed, but
the map shows it open whenever the robot is far from it (SLAM cells at a gap seen at grazing
angles from afar flicker to free), so a navigator without memory turns back to the gap each time
it leaves it. Two things stop that, each enough alone: the memory, and the damping of route
switches made again and again in one place (``PlannerConfig.dither_ratio``).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from tests.navigation.fakeworld import RES, FakeWorld, block, unicycle, walls

from dialnav.navigation import (
    Costmap,
    Navigator,
    NavigatorConfig,
    NavStatus,
    PlannerConfig,
    build_costmap,
    penalize,
)
from dialnav.types import OccupancyGrid, Pose2D, Twist

GAP = (10.1, 2.5)  # centre of the closed gap (m)
NEAR = 2.5  # m: nearer than this the map shows the gap as it is


def truth() -> np.ndarray:
    occ = walls(20.0, 10.0)
    block(occ, 10.0, 0.0, 10.2, 7.5)  # the wall, open for y in [7.5, 9.9]
    return occ


def shown(pose: Pose2D, t: float, slit: float) -> OccupancyGrid:
    """The truth, with the gap (y in [1.5, 3.5]) free while the robot is far from it, and from
    near by closed but for a ``slit`` m wide in its middle (narrower than the robot)."""
    data = np.where(truth(), 100, 0).astype(np.int8)
    half = 1.0 if math.dist((pose.x, pose.y), GAP) > NEAR else slit / 2
    rows = slice(round((GAP[1] - half) / RES), round((GAP[1] + half) / RES))
    data[rows, round(10.0 / RES) : round(10.2 / RES)] = 0
    return OccupancyGrid(data, RES, Pose2D(0.0, 0.0), stamp=t)


def run(navigator: Navigator, timeout: float, slit: float = 0.0) -> tuple[NavStatus, int]:
    world = FakeWorld(truth(), reveal=False)
    navigator.go_to(Pose2D(17.0, 2.5), timeout=timeout)
    pose, vel, t, collisions = Pose2D(3.0, 2.5, 0.0), Twist(), 0.0, 0
    while not navigator.is_done():
        cmd = navigator.step(pose, shown(pose, t, slit), world.scan(pose, t), t)
        for _ in range(5):
            pose, vel = unicycle(pose, vel, cmd, 0.02)
            collisions += world.collides(pose, navigator.config.footprint)
        t += 0.1
    result = navigator.result()
    assert result is not None
    return result.status, collisions


def navigator(closed_cost: float, dither_ratio: float) -> Navigator:
    cfg = NavigatorConfig()
    planner = dataclasses.replace(cfg.planner, closed_cost=closed_cost, dither_ratio=dither_ratio)
    return Navigator(dataclasses.replace(cfg, planner=planner))


@pytest.mark.parametrize(
    ("closed_cost", "dither_ratio"),
    [(PlannerConfig().closed_cost, PlannerConfig().dither_ratio), (200.0, 1.0), (0.0, 0.85)],
    ids=["defaults", "memory-only", "damping-only"],
)
@pytest.mark.parametrize("slit", [0.0, 0.5])
def test_a_flickering_closed_gap_stops_drawing_the_robot_back(closed_cost, dither_ratio, slit):
    status, collisions = run(navigator(closed_cost, dither_ratio), timeout=120.0, slit=slit)
    assert status is NavStatus.REACHED
    assert collisions == 0


@pytest.mark.parametrize("slit", [0.0, 0.5])
def test_without_memory_or_damping_the_robot_dithers_at_the_flickering_gap(slit):
    """The control, for each gap the fix is tested on: with closed routes free again and every
    cheaper route taken at once, the same drive never gets through."""
    status, collisions = run(navigator(0.0, 1.0), timeout=120.0, slit=slit)
    assert status is not NavStatus.REACHED
    assert collisions == 0


def costmap() -> Costmap:
    occ = walls(6.0, 4.0)
    grid = OccupancyGrid(np.where(occ, 100, 0).astype(np.int8), RES)
    cfg = NavigatorConfig()
    return build_costmap(grid, cfg.footprint, cfg.costmap)


@pytest.mark.parametrize("radius", [0.3, 0.6])
def test_penalize_adds_the_cost_in_a_disc_and_keeps_walls_impassable(radius):
    before = costmap()
    after = penalize(before, np.array([[3.0, 2.0], [0.2, 0.2]]), radius, 50.0)
    finite = np.isfinite(before.cost)
    diff = np.where(finite, after.cost - np.where(finite, before.cost, 0.0), 0.0)
    centres = before.cells_to_world(np.argwhere(np.ones(before.shape, dtype=bool)))
    near = (np.hypot(centres[:, 0] - 3.0, centres[:, 1] - 2.0) <= radius).reshape(before.shape)
    assert np.all(diff[near & finite] == pytest.approx(50.0))
    assert np.all(diff[~near & finite & (before.distance > 1.0)] == 0.0)
    assert np.isinf(after.cost[~finite]).all()  # the corner point fell on walls: still walls
    assert near.sum() >= math.floor(math.pi * (radius / before.resolution) ** 2 * 0.8)


def test_penalize_without_points_is_the_same_costmap():
    before = costmap()
    assert penalize(before, np.zeros((0, 2)), 0.6, 50.0) is before
