"""Round trip of a short simulated run through a ROS 2 bag, and safe writing."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from tests.sim.worlds import LOOP_ROUTE, LOOP_START, hallway_loop

from dialnav.errors import DataError
from dialnav.mapping import Slam
from dialnav.record import TOPICS, BagWriter, RunRecorder, read_bag
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import LaserScan, OccupancyGrid, Pose2D

pytest.importorskip("rosbags")


def _run(path: Path, seconds: float = 2.5) -> dict[str, list]:
    sim = Simulator(hallway_loop(), LOOP_START, seed=3)
    slam = Slam()
    driver = WaypointFollower(LOOP_ROUTE)
    seen: dict[str, list] = {"scans": [], "odom": [], "truth": [], "maps": [], "m2o": []}
    with BagWriter(path) as bag:
        rec = RunRecorder(bag, map_rate_hz=1.0)
        rec.goal(0.0, Pose2D(18.8, 1.2, 0.0))
        while sim.time < seconds - 1e-9:
            for scan in sim.step(driver.command(sim.true_pose), 0.1):
                slam.update(scan, sim.odometry())
                rec.sweep(scan, sim.odometry(), sim.velocity, slam, sim.true_pose)
                seen["scans"].append(scan)
                seen["odom"].append(sim.odometry())
                seen["truth"].append(sim.true_pose)
                seen["m2o"].append(slam.map_to_odom)
        seen["maps"].append(slam.map())
    return seen


def test_a_short_run_round_trips(tmp_path: Path) -> None:
    path = tmp_path / "run1"
    seen = _run(path)
    assert (path / "metadata.yaml").is_file()
    rec = read_bag(path)
    assert len(rec.scans) == len(seen["scans"]) == 25
    for got, want in zip(rec.scans, seen["scans"], strict=True):
        assert isinstance(got, LaserScan)
        assert got.stamp == pytest.approx(want.stamp, abs=1e-9)
        assert got.angle_increment == pytest.approx(want.angle_increment)
        assert got.range_max == pytest.approx(want.range_max)
        # float32 on the wire; nan and inf survive as nan and inf
        np.testing.assert_allclose(got.ranges, want.ranges, rtol=1e-6, equal_nan=True)
        assert np.array_equal(np.isnan(got.ranges), np.isnan(want.ranges))
        assert np.array_equal(np.isinf(got.ranges), np.isinf(want.ranges))
    for got, want in zip(rec.odometry, seen["odom"], strict=True):
        assert got.pose.as_tuple() == pytest.approx(want.as_tuple(), abs=1e-9)
    for got, want in zip(rec.ground_truth, seen["truth"], strict=True):
        assert got.pose.as_tuple() == pytest.approx(want.as_tuple(), abs=1e-9)
    # /tf: map → odom then odom → base_link for every sweep
    assert len(rec.transforms) == 2 * len(seen["scans"])
    m2o = [t for t in rec.transforms if (t.parent, t.child) == ("map", "odom")]
    for got, want in zip(m2o, seen["m2o"], strict=True):
        assert got.pose.as_tuple() == pytest.approx(want.as_tuple(), abs=1e-9)
    # /map at 1 Hz: sweeps at 0.1 s, 1.1 s, 2.1 s
    assert [round(g.stamp, 3) for g in rec.maps] == [0.1, 1.1, 2.1]
    assert rec.maps[-1].resolution == 0.05
    assert rec.maps[-1].data.dtype == np.int8
    assert rec.goals[0].pose.as_tuple() == pytest.approx((18.8, 1.2, 0.0))
    # The last /map equals what SLAM had at 2.1 s; the map keeps growing after that.
    assert rec.maps[-1].data.shape[0] <= seen["maps"][-1].data.shape[0]


def test_grid_and_pose_messages_are_exact(tmp_path: Path) -> None:
    data = np.array([[-1, 0, 100], [50, 7, -1]], dtype=np.int8)
    grid = OccupancyGrid(data, 0.05, Pose2D(-3.25, 1.5, 0.0), stamp=4.2)
    path = tmp_path / "grid"
    with BagWriter(path) as bag:
        bag.map(grid)
        bag.goal(4.2, Pose2D(1.0, -2.0, math.radians(135)))
    rec = read_bag(path)
    back = rec.maps[0]
    np.testing.assert_array_equal(back.data, data)  # row 0 stays the bottom row
    assert (back.origin.x, back.origin.y, back.stamp) == (-3.25, 1.5, pytest.approx(4.2))
    assert rec.goals[0].pose.yaw == pytest.approx(math.radians(135))


def test_an_interrupted_run_leaves_no_bag(tmp_path: Path) -> None:
    path = tmp_path / "broken"
    with pytest.raises(KeyboardInterrupt), BagWriter(path) as bag:  # noqa: PT012
        bag.goal(0.0, Pose2D(1.0, 2.0, 0.0))
        raise KeyboardInterrupt
    assert not path.exists()
    assert list(tmp_path.iterdir()) == []
    # A killed writer leaves only a hidden partial folder, which is not a bag.
    writer = BagWriter(path).open()
    writer.goal(0.0, Pose2D(1.0, 2.0, 0.0))
    assert not path.exists()
    partial = next(tmp_path.iterdir())
    assert partial.name.startswith(".broken.partial-")
    with pytest.raises(DataError, match="not a complete ROS 2 bag"):
        read_bag(partial / "broken")
    writer.abort()


def test_existing_bag_is_not_overwritten(tmp_path: Path) -> None:
    path = tmp_path / "run"
    with BagWriter(path) as bag:
        bag.goal(0.0, Pose2D(0.0, 0.0, 0.0))
    with pytest.raises(DataError, match="exists already"), BagWriter(path):
        pass
    assert len(read_bag(path).goals) == 1


def test_topics_are_the_standard_ones() -> None:
    assert TOPICS["/scan"] == "sensor_msgs/msg/LaserScan"
    assert TOPICS["/odom"] == "nav_msgs/msg/Odometry"
    assert TOPICS["/tf"] == "tf2_msgs/msg/TFMessage"
    assert TOPICS["/map"] == "nav_msgs/msg/OccupancyGrid"
    assert TOPICS["/goal_pose"] == "geometry_msgs/msg/PoseStamped"
