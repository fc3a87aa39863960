"""One goal driven in the simulator with SLAM in the loop: the navigator sees only the SLAM map.

The loop is the robot's: every control period the navigator gets the SLAM pose, the SLAM map and
the latest scan, and returns a command; the simulator drives it (truth world, noisy odometry, LiDAR
sweeps at their own rate); SLAM takes each sweep with the odometry. The report adds what only the
simulation knows: collisions, the true distance driven and the SLAM pose error (ATE).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from dialnav.mapping import Slam, SlamConfig, absolute_trajectory_error
from dialnav.navigation.config import NavigatorConfig
from dialnav.navigation.navigator import Navigator
from dialnav.navigation.result import NavResult
from dialnav.sim import SimConfig, Simulator
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["DriveReport", "DriveStep", "drive"]


@dataclass(frozen=True, slots=True)
class DriveStep:
    """What one control period saw and did (handed to the ``observer`` of :func:`drive`)."""

    t: float
    true_pose: Pose2D
    slam_pose: Pose2D
    odom: Pose2D
    scans: tuple[LaserScan, ...]
    grid: OccupancyGrid
    command: Twist


@dataclass(frozen=True, slots=True)
class DriveReport:
    """The navigator's result plus what the simulation measured."""

    result: NavResult
    collisions: int
    true_distance: float  # m driven, ground truth
    ate_rmse: float  # m, RMSE of SLAM vs true position over every sweep (not aligned)
    sim_time: float  # s of simulated time


def drive(
    truth: OccupancyGrid,
    start: Pose2D,
    goal: Pose2D,
    *,
    use_yaw: bool = False,
    timeout: float | None = None,
    config: NavigatorConfig | None = None,
    sim_config: SimConfig | None = None,
    slam_config: SlamConfig | None = None,
    seed: int | None = 0,
    control_period: float = 0.1,
    observer: Callable[[DriveStep], None] | None = None,
) -> DriveReport:
    """Drive from ``start`` to ``goal`` (world frame) in ``truth`` until the navigator is done.

    Raises :class:`~dialnav.errors.RobotError` for a start in a wall and
    :class:`~dialnav.errors.NavigationError` for a goal off ``truth``.
    """
    sim = Simulator(truth, start, sim_config, seed=seed)
    slam = Slam(slam_config)
    nav = Navigator(config)
    nav.go_to(goal, use_yaw=use_yaw, timeout=timeout, within=truth)
    scan = sim.scan()
    pose = slam.update(scan, sim.odometry())
    grid = slam.map()
    estimate, truth_poses = [pose], [sim.true_pose]
    while True:
        cmd = nav.step(pose, grid, scan, sim.time)
        if nav.is_done():
            break
        scans = sim.step(cmd, control_period)
        for scan in scans:
            pose = slam.update(scan, sim.odometry())
            estimate.append(pose)
            truth_poses.append(sim.true_pose)
        if scans:
            grid = slam.map()
        if observer is not None:
            observer(DriveStep(sim.time, sim.true_pose, pose, sim.odometry(), scans, grid, cmd))
    result = nav.result()
    assert result is not None
    return DriveReport(
        result=result,
        collisions=sim.collisions,
        true_distance=sim.distance,
        # The SLAM map frame is the world frame at the start, so the error is taken unaligned.
        ate_rmse=absolute_trajectory_error(estimate, truth_poses, align=False),
        sim_time=sim.time,
    )
