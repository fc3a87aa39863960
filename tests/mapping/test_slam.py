"""Online SLAM on short drives: pose error stays small and the map matches the walls."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from tests.sim.worlds import LOOP_ROUTE, LOOP_START, hallway_loop

from dialnav.errors import ConfigError, RobotError
from dialnav.mapping import (
    Slam,
    SlamConfig,
    absolute_trajectory_error,
    align_se2,
    map_agreement,
)
from dialnav.mapping.grid import GrowingGrid
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import LaserScan, OccupancyGrid, Pose2D


@dataclass
class Drive:
    slam: Slam
    sim: Simulator
    estimate: list[Pose2D]
    truth: list[Pose2D]
    odometry: list[Pose2D]


def drive(distance: float, *, matching: bool = True, seed: int = 1) -> Drive:
    world = hallway_loop()
    sim = Simulator(world, LOOP_START, seed=seed)
    slam = Slam(SlamConfig(scan_matching=matching))
    driver = WaypointFollower(LOOP_ROUTE)
    out = Drive(slam, sim, [], [], [])
    while sim.distance < distance:
        for scan in sim.step(driver.command(sim.true_pose), 0.1):
            out.estimate.append(slam.update(scan, sim.odometry()))
            out.truth.append(sim.true_pose)
            out.odometry.append(sim.odometry())
    return out


@pytest.fixture(scope="module")
def loop_drive() -> Drive:
    return drive(45.0)


def test_slam_keeps_pose_error_small_and_beats_odometry(loop_drive: Drive) -> None:
    d = loop_drive
    # The map frame is where SLAM believed it started: align it, as evo does, then compare.
    frame = align_se2(d.estimate, d.truth)
    assert frame.distance_to(Pose2D(0, 0, 0)) < 0.1
    assert abs(frame.yaw) < math.radians(0.5)
    errors = [frame.compose(e).distance_to(t) for e, t in zip(d.estimate, d.truth, strict=True)]
    assert max(errors) < 0.08
    assert absolute_trajectory_error(d.estimate, d.truth) < 0.05
    assert absolute_trajectory_error(d.odometry, d.truth) > 2 * absolute_trajectory_error(
        d.estimate, d.truth
    )
    yaw_errors = [
        abs(math.remainder(e.yaw - t.yaw, math.tau))
        for e, t in zip(d.estimate, d.truth, strict=True)
    ]
    assert max(yaw_errors) < math.radians(1.5)


def test_map_matches_the_true_walls(loop_drive: Drive) -> None:
    grid = loop_drive.slam.map()
    frame = align_se2(loop_drive.estimate, loop_drive.truth)
    agreement = map_agreement(grid, loop_drive.sim.truth, estimate_to_truth=frame)
    assert agreement.precision > 0.97
    assert agreement.recall > 0.7  # short drive: some walls only seen at grazing angles
    assert agreement.seen_wall_cells > 1000


def test_map_has_ros_semantics_and_frees_the_driven_path(loop_drive: Drive) -> None:
    grid = loop_drive.slam.map()
    assert grid.resolution == 0.05
    assert grid.data.dtype == np.int8
    values = np.unique(grid.data)
    assert values.min() >= -1
    assert values.max() <= 100
    assert (grid.data == -1).any()  # beyond the walls stays unknown
    for pose in loop_drive.truth[::20]:
        row, col = grid.world_to_cell(pose.x, pose.y)
        assert 0 <= grid.data[row, col] <= 25
    assert grid.stamp > 0


def test_map_grows_in_chunks_with_exploration() -> None:
    slam = Slam(SlamConfig(grow_chunk=5.0))
    world = hallway_loop()
    sim = Simulator(world, LOOP_START, seed=2)
    slam.update(sim.scan(), sim.odometry())
    first = slam.map()
    for corner in (first.origin.x, first.origin.y):  # chunk-aligned
        assert corner / 5.0 == pytest.approx(round(corner / 5.0))
    driver = WaypointFollower(LOOP_ROUTE)
    while sim.distance < 15.0:
        for scan in sim.step(driver.command(sim.true_pose), 0.1):
            slam.update(scan, sim.odometry())
    later = slam.map()
    assert later.width * later.height >= first.width * first.height
    # Bounded: never more than the world plus the LiDAR's reach and a chunk each side.
    span = 22.0 + 2 * 25.0 + 2 * 5.0
    assert later.width * 0.05 <= span
    assert later.height * 0.05 <= span


def test_growing_keeps_cells_where_they_were() -> None:
    store = GrowingGrid(0.05, 5.0)
    store.ensure(0.0, 0.0, 1.0, 1.0)
    assert store.grid.shape == (100, 100)
    ox, oy = store.origin_xy
    store.grid[10, 20] = 77  # the cell at (1.025, 0.525) m
    store.ensure(-12.0, -3.0, 2.0, 1.0)
    assert store.origin_xy == (-15.0, -5.0)
    nx, ny = store.origin_xy
    assert store.grid[10 + round((oy - ny) / 0.05), 20 + round((ox - nx) / 0.05)] == 77
    assert (store.grid == 77).sum() == 1
    assert store.hit_sum.shape == (*store.grid.shape, 2)


def test_without_matching_the_pose_is_the_odometry() -> None:
    d = drive(5.0, matching=False)
    for est, odo in zip(d.estimate, d.odometry, strict=True):
        assert est.as_tuple() == pytest.approx(odo.as_tuple(), abs=1e-9)


def _scan_of(ranges: np.ndarray) -> LaserScan:
    n = ranges.shape[0]
    inc = 2 * math.pi / n
    return LaserScan(0.1, -math.pi, -math.pi + (n - 1) * inc, inc, 0.1, 25.0, ranges)


def test_nan_and_inf_beams_are_handled() -> None:
    slam = Slam(SlamConfig(free_range=5.0))
    pose = slam.update(_scan_of(np.full(360, np.inf)), Pose2D(0.0, 0.0, 0.0))
    grid = slam.map()
    assert not (grid.data >= 65).any()  # nothing returned, nothing occupied
    row, col = grid.world_to_cell(4.0, 0.0)
    assert 0 <= grid.data[row, col] <= 50  # cleared out to free_range
    row, col = grid.world_to_cell(6.0, 0.0)
    assert grid.data[row, col] == -1
    pose = slam.update(_scan_of(np.full(360, np.nan)), Pose2D(0.5, 0.0, 0.1))
    # Nothing to match: the odometry is kept.
    assert pose.as_tuple() == pytest.approx((0.5, 0.0, 0.1), abs=1e-12)
    np.testing.assert_array_equal(slam.map().data, grid.data)


def test_bad_input_is_a_typed_error() -> None:
    with pytest.raises(RobotError, match="odometry"):
        Slam().update(_scan_of(np.full(8, 1.0)), Pose2D(math.nan, 0.0, 0.0))
    with pytest.raises(ConfigError, match="resolution"):
        SlamConfig(resolution=0.0)
    with pytest.raises(ConfigError, match="occupied_logodds"):
        SlamConfig(occupied_logodds=5.0)


def test_map_is_a_copy() -> None:
    slam = Slam()
    slam.update(_scan_of(np.full(360, 2.0)), Pose2D(0.0, 0.0, 0.0))
    grid = slam.map()
    grid.data[:] = 0
    assert (slam.map().data == OccupancyGrid.UNKNOWN).any()
