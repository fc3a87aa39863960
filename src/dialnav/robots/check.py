"""``check_robot``: the conformance check every :class:`Robot` implementation must pass."""

from __future__ import annotations

import math

import numpy as np

from dialnav.errors import DialnavError, RobotError
from dialnav.robots.protocol import Robot
from dialnav.types import LaserScan, Twist

__all__ = ["check_robot"]


def check_robot(robot: Robot, *, dt: float = 0.1) -> None:
    """Drive ``robot`` briefly and check it keeps the protocol's promises.

    Raises :class:`RobotError` naming the first broken promise: the clock must advance by ``dt``,
    a one-second drive must yield LiDAR sweeps with well-formed ``LaserScan`` fields (finite
    angles, ``range_max`` > ``range_min`` ≥ 0, ranges finite within limits or ``inf``/``nan``),
    odometry must be finite and must move forward under a forward command, a stop command must
    stop it, and a non-finite command or ``dt`` must raise a :class:`DialnavError`.
    """
    if not isinstance(robot, Robot):
        raise RobotError(f"{type(robot).__name__} does not implement the Robot protocol")
    t0, start = robot.time, robot.odometry()
    sweeps: list[LaserScan] = []
    for _ in range(round(1.0 / dt)):
        sweeps.extend(robot.drive(Twist(0.3, 0.0), dt))
    if not math.isclose(robot.time - t0, 1.0, abs_tol=1e-6):
        raise RobotError(f"clock advanced {robot.time - t0} s over 1 s of driving")
    if not sweeps:
        raise RobotError("no LiDAR sweep in one second of driving")
    for scan in sweeps:
        _check_scan(scan)
    moved = robot.odometry()
    if not all(math.isfinite(v) for v in moved.as_tuple()):
        raise RobotError(f"odometry is not finite: {moved}")
    ahead, _ = start.to_local(moved.x, moved.y)
    if not ahead > 0.05:
        raise RobotError(f"odometry moved {ahead:.3f} m ahead under a 0.3 m/s forward command")
    for _ in range(round(2.0 / dt)):
        robot.drive(Twist(0.0, 0.0), dt)
    before = robot.odometry()
    robot.drive(Twist(0.0, 0.0), dt)
    if before.distance_to(robot.odometry()) > 1e-3:
        raise RobotError("robot still moves after two seconds of stop commands")
    for twist, bad_dt in ((Twist(math.nan, 0.0), dt), (Twist(), -dt)):
        try:
            robot.drive(twist, bad_dt)
        except DialnavError:
            continue
        raise RobotError(f"drive({twist}, {bad_dt}) was accepted; expected a DialnavError")


def _check_scan(scan: LaserScan) -> None:
    fields = (scan.angle_min, scan.angle_max, scan.angle_increment, scan.range_min, scan.range_max)
    if not all(math.isfinite(v) for v in fields):
        raise RobotError(f"scan has non-finite fields: {fields}")
    if not scan.range_max > scan.range_min >= 0:
        raise RobotError(f"scan range limits are wrong: {scan.range_min}..{scan.range_max}")
    r = scan.ranges
    finite = np.isfinite(r)
    if np.any(np.isneginf(r)) or np.any((r[finite] < 0) | (r[finite] > scan.range_max)):
        raise RobotError("scan ranges outside [0, range_max] that are not inf/nan")
