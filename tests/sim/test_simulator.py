"""Behaviour of the simulator: geometry of scans, odometry drift, collisions, clock, isolation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from tests.sim.worlds import hallway_loop, room

from dialnav.errors import ConfigError, RobotError
from dialnav.sim import LidarConfig, OdometryConfig, SimConfig, Simulator
from dialnav.sim.odometry import WheelOdometry
from dialnav.types import OccupancyGrid, Pose2D, Twist

EXACT_LIDAR = LidarConfig(range_noise=0.0, dropout=0.0)
EXACT = SimConfig(lidar=EXACT_LIDAR)


def box_range(x: float, y: float, angle: float, width: float, height: float) -> float:
    """Distance from (x, y) inside [0, width] × [0, height] to its boundary along ``angle``."""
    dx, dy = math.cos(angle), math.sin(angle)
    ts = []
    if dx > 1e-12:
        ts.append((width - x) / dx)
    if dx < -1e-12:
        ts.append(-x / dx)
    if dy > 1e-12:
        ts.append((height - y) / dy)
    if dy < -1e-12:
        ts.append(-y / dy)
    return min(ts)


@settings(max_examples=25, deadline=None)
@given(
    x=st.floats(0.6, 7.4),
    y=st.floats(0.6, 4.4),
    yaw=st.floats(-math.pi, math.pi),
)
def test_scan_ranges_match_a_rectangular_room(x: float, y: float, yaw: float) -> None:
    sim = Simulator(room(8.0, 5.0), Pose2D(x, y, yaw), EXACT, seed=0)
    scan = sim.scan()
    expected = [box_range(x, y, a + yaw, 8.0, 5.0) for a in scan.angles()]
    np.testing.assert_allclose(scan.ranges, expected, atol=1e-9)
    assert scan.angle_min == pytest.approx(-math.pi)
    assert scan.angle_increment == pytest.approx(2 * math.pi / 360)
    assert scan.ranges.shape == (360,)


def test_range_noise_is_unbiased_with_the_configured_spread() -> None:
    config = SimConfig(lidar=LidarConfig(range_noise=0.02, dropout=0.0))
    sim = Simulator(room(8.0, 5.0), Pose2D(3.0, 2.0, 0.0), config, seed=3)
    truth = np.array([box_range(3.0, 2.0, a, 8.0, 5.0) for a in sim.scan().angles()])
    errors = np.concatenate([sim.scan().ranges - truth for _ in range(50)])
    assert abs(errors.mean()) < 0.002
    assert errors.std() == pytest.approx(0.02, rel=0.1)


def test_beyond_range_reads_inf_and_dropouts_read_nan() -> None:
    # A 40 m long hall: beams along it see nothing within 25 m.
    lidar = LidarConfig(range_noise=0.0, dropout=0.05, range_max=25.0)
    sim = Simulator(room(40.0, 3.0), Pose2D(2.0, 1.5, 0.0), SimConfig(lidar=lidar), seed=5)
    scans = [sim.scan().ranges for _ in range(40)]
    stacked = np.stack(scans)
    forward = stacked[:, 180]  # the beam along +x
    assert np.all(np.isinf(forward) | np.isnan(forward))
    assert np.isinf(forward).any()
    nan_fraction = np.isnan(stacked).mean()
    assert 0.03 < nan_fraction < 0.07
    finite = stacked[np.isfinite(stacked)]
    assert finite.max() <= 25.0
    assert finite.min() >= lidar.range_min


def test_returns_closer_than_range_min_read_nan() -> None:
    lidar = LidarConfig(range_noise=0.0, dropout=0.0, range_min=0.5)
    sim = Simulator(room(3.0, 0.9), Pose2D(1.5, 0.45, 0.0), SimConfig(lidar=lidar), seed=0)
    ranges = sim.scan().ranges
    assert np.isnan(ranges[90])  # straight left: the wall is 0.45 m away
    assert ranges[180] == pytest.approx(1.5)


def test_collision_stops_the_robot_at_the_wall_and_counts_once() -> None:
    sim = Simulator(room(10.0, 4.0), Pose2D(5.0, 2.0, 0.0), EXACT, seed=0)
    for _ in range(100):
        sim.step(Twist(1.0, 0.0), 0.1)
    front = sim.true_pose.x + sim.config.robot.length / 2
    assert front <= 10.0
    assert front > 10.0 - 0.03  # it got right up to the wall
    assert sim.collisions == 1
    assert sim.in_contact
    assert sim.velocity.linear == 0.0
    for _ in range(10):  # back off, then hit it again
        sim.step(Twist(-0.5, 0.0), 0.1)
    assert not sim.in_contact
    for _ in range(20):
        sim.step(Twist(1.0, 0.0), 0.1)
    assert sim.collisions == 2
    assert sim.true_pose.x + sim.config.robot.length / 2 <= 10.0


def test_start_pose_inside_a_wall_is_refused_by_name() -> None:
    with pytest.raises(RobotError, match=r"x=5\.0.*y=6\.0"):
        Simulator(hallway_loop(), Pose2D(5.0, 6.0, 0.0))  # in the block inside the ring
    with pytest.raises(RobotError, match="start pose"):
        Simulator(room(4.0, 4.0), Pose2D(0.2, 2.0, 0.0))  # footprint overlaps the wall


@pytest.mark.parametrize("dt", [0.0, -0.1, math.nan, math.inf])
def test_bad_step_is_a_typed_error(dt: float) -> None:
    sim = Simulator(room(4.0, 4.0), Pose2D(2.0, 2.0, 0.0))
    with pytest.raises(RobotError, match="dt"):
        sim.step(Twist(0.1, 0.0), dt)


def test_velocity_and_acceleration_limits() -> None:
    sim = Simulator(room(30.0, 30.0), Pose2D(5.0, 15.0, 0.0), EXACT, seed=0)
    sim.step(Twist(5.0, 0.0), 0.1)
    assert sim.velocity.linear == pytest.approx(0.3)  # 3 m/s² for 0.1 s
    for _ in range(10):
        sim.step(Twist(5.0, -9.0), 0.1)
    assert sim.velocity.linear == pytest.approx(1.0)
    assert sim.velocity.angular == pytest.approx(-2.0)


@pytest.mark.parametrize(("dt", "steps"), [(0.1, 30), (0.05, 60), (0.03, 100), (0.25, 12)])
def test_clock_is_simulated_and_sweeps_come_at_10_hz(dt: float, steps: int) -> None:
    sim = Simulator(room(6.0, 6.0), Pose2D(3.0, 3.0, 0.0), EXACT, seed=0)
    stamps = [s.stamp for _ in range(steps) for s in sim.step(Twist(0.0, 0.5), dt)]
    assert sim.time == pytest.approx(dt * steps)
    assert len(stamps) == math.floor(dt * steps * 10 + 1e-6)
    # Each sweep is taken at the first integration substep at or after its 10 Hz slot.
    lateness = np.array(stamps) - 0.1 * np.arange(1, len(stamps) + 1)
    assert np.all(lateness > -1e-9)
    assert np.all(lateness <= sim.config.max_substep + 1e-9)


def test_two_simulators_in_one_process_do_not_interfere() -> None:
    world = hallway_loop()

    def drive(sims: list[Simulator]) -> list[list[float]]:
        out: list[list[float]] = [[] for _ in sims]
        for k in range(40):
            for i, sim in enumerate(sims):
                for scan in sim.step(Twist(0.8, 0.3 * math.sin(k / 5 + i)), 0.1):
                    out[i].extend(np.nan_to_num(scan.ranges, posinf=99.0).tolist())
                out[i].extend(sim.odometry().as_tuple())
        return out

    alone = drive([Simulator(world, Pose2D(1.2, 1.2, 0.0), seed=7)])[0]
    together = drive(
        [
            Simulator(world, Pose2D(1.2, 1.2, 0.0), seed=7),
            Simulator(world, Pose2D(1.2, 18.8, 0.0), seed=8),
        ]
    )
    assert together[0] == alone
    assert together[1] != alone


def test_noise_free_odometry_is_exact() -> None:
    config = SimConfig(odometry=OdometryConfig(0.0, 0.0, 0.0))
    sim = Simulator(hallway_loop(), Pose2D(1.2, 1.2, 0.0), config, seed=0)
    for k in range(60):
        sim.step(Twist(1.0, 0.4 * math.sin(k / 7)), 0.1)
    odom, truth = sim.odometry(), sim.true_pose
    assert odom.distance_to(truth) < 1e-9
    assert abs(odom.yaw - truth.yaw) < 1e-9


def _straight_errors(distance: float, seeds: int) -> tuple[np.ndarray, np.ndarray]:
    along, across = [], []
    step = 0.02
    for seed in range(seeds):
        odom = WheelOdometry(OdometryConfig(), 0.555, Pose2D(0, 0, 0), np.random.default_rng(seed))
        for _ in range(round(distance / step)):
            odom.advance(step, 0.0)
        along.append(odom.distance - distance)
        across.append(odom.pose.y)
    return np.array(along), np.array(across)


def test_odometry_drift_statistics_match_the_noise_model() -> None:
    cfg = OdometryConfig()
    d = 20.0
    along, across = _straight_errors(d, 200)
    # Along-track: the mean of two wheels, each with slip noise and a calibration bias.
    predicted = math.sqrt((cfg.wheel_noise**2 * d + (cfg.wheel_bias_std * d) ** 2) / 2)
    assert along.std() == pytest.approx(predicted, rel=0.25)
    assert abs(along.mean()) < 3 * along.std() / math.sqrt(along.size)  # unbiased over robots
    # Across-track error comes from heading drift and grows faster than linearly.
    _short_along, short_across = _straight_errors(5.0, 200)
    assert across.std() > 4 * short_across.std()
    assert 0.05 < across.std() < 1.0


def test_bad_config_is_a_typed_error() -> None:
    with pytest.raises(ConfigError, match="beams"):
        LidarConfig(beams=2)
    with pytest.raises(ConfigError, match="range_max"):
        LidarConfig(range_min=30.0, range_max=25.0)
    with pytest.raises(ConfigError, match="wheel_noise"):
        OdometryConfig(wheel_noise=-1.0)


def test_unknown_cells_are_walls() -> None:
    grid = room(6.0, 4.0)
    data = grid.data.copy()
    data[data == OccupancyGrid.OCCUPIED] = OccupancyGrid.UNKNOWN
    unknown_walled = OccupancyGrid(data, grid.resolution, grid.origin)
    scan = Simulator(unknown_walled, Pose2D(3.0, 2.0, 0.0), EXACT).scan()
    assert scan.ranges[180] == pytest.approx(3.0)
    assert np.isfinite(scan.ranges).all()
