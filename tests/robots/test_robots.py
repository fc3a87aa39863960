"""The Robot protocol's conformance check, run against every implementation."""

from __future__ import annotations

import pytest
from tests.executor.conftest import t_world

from dialnav.errors import RobotError
from dialnav.robots import SimRobot, check_robot
from dialnav.types import LaserScan, Pose2D, Twist


def test_sim_robot_conforms() -> None:
    check_robot(SimRobot(t_world(), Pose2D(1.0, 0.0, 0.0), seed=1))


class FrozenClockRobot(SimRobot):
    """A broken robot whose clock never advances."""

    @property
    def time(self) -> float:
        return 0.0


class NoScanRobot(SimRobot):
    """A broken robot that never returns a LiDAR sweep."""

    def drive(self, twist: Twist, dt: float) -> tuple[LaserScan, ...]:
        super().drive(twist, dt)
        return ()


@pytest.mark.parametrize(("cls", "message"), [(FrozenClockRobot, "clock"), (NoScanRobot, "LiDAR")])
def test_broken_robots_fail_the_check(cls: type[SimRobot], message: str) -> None:
    with pytest.raises(RobotError, match=message):
        check_robot(cls(t_world(), Pose2D(1.0, 0.0, 0.0), seed=1))


def test_start_in_a_wall_is_a_robot_error() -> None:
    with pytest.raises(RobotError, match="wall"):
        SimRobot(t_world(), Pose2D(5.0, 5.0, 0.0))
