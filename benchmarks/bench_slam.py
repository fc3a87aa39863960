"""SLAM quality over a 200 m drive on the 60 × 60 m office floor, against odometry alone.

Prints ATE RMSE (evo's APE with SE(3) Umeyama alignment when evo is installed, and dialnav's
own SE(2) alignment), the largest aligned error, and map agreement with the true walls (within
one cell, after the same alignment), with scan matching on and off in the same run.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from benchmarks.bench_sim import DriveResult, drive, office_floor
from benchmarks.common import machine_note
from dialnav.mapping import SlamConfig, absolute_trajectory_error, align_se2, map_agreement
from dialnav.types import OccupancyGrid, Pose2D

DISTANCE = 200.0  # m


def evo_ate(estimate: Sequence[Pose2D], truth: Sequence[Pose2D], stamps: Sequence[float]) -> str:
    """ATE RMSE by evo (translation part, aligned without scale), or why it is unavailable."""
    try:
        from evo.core import metrics
        from evo.core.trajectory import PoseTrajectory3D
    except ImportError as err:
        return f"unavailable ({err}; pip install evo)"

    def trajectory(poses: Sequence[Pose2D]) -> PoseTrajectory3D:
        xyz = np.array([[p.x, p.y, 0.0] for p in poses])
        quat = np.array([[math.cos(p.yaw / 2), 0.0, 0.0, math.sin(p.yaw / 2)] for p in poses])
        return PoseTrajectory3D(xyz, quat, np.asarray(stamps, dtype=np.float64))

    ref, est = trajectory(truth), trajectory(estimate)
    est.align(ref, correct_scale=False)
    ape = metrics.APE(metrics.PoseRelation.translation_part)
    ape.process_data((ref, est))
    return f"{ape.get_statistic(metrics.StatisticsType.rmse):.4f} m"


def report(name: str, run: DriveResult, poses: Sequence[Pose2D], world: OccupancyGrid) -> None:
    """Print one trajectory's errors and its map's agreement with the walls."""
    frame = align_se2(poses, run.truth)
    worst = max(frame.compose(e).distance_to(t) for e, t in zip(poses, run.truth, strict=True))
    ate = absolute_trajectory_error(poses, run.truth)
    print(
        f"{name:<24} ATE RMSE {ate:.4f} m (dialnav SE(2)), {evo_ate(poses, run.truth, run.stamps)}"
        f" (evo), max {worst:.3f} m, unaligned ATE "
        f"{absolute_trajectory_error(poses, run.truth, align=False):.3f} m"
    )
    if run.slam is not None:
        a = map_agreement(run.slam.map(), world, estimate_to_truth=frame)
        print(
            f"{'':<24} map vs true walls (±1 cell): precision {a.precision:.3f}, "
            f"recall {a.recall:.3f} ({a.occupied_cells} occupied cells, "
            f"{a.seen_wall_cells} seen wall cells)"
        )


def main() -> None:
    """Drive 200 m with SLAM, then again with scan matching off; print both."""
    print(machine_note())
    world = office_floor()
    on = drive(world, DISTANCE)
    off = drive(world, DISTANCE, slam_config=SlamConfig(scan_matching=False))
    print(
        f"60 × 60 m floor, {on.distance:.0f} m driven, {len(on.truth)} scans, default odometry "
        f"noise (seed 1), collisions {on.collisions}"
    )
    report("SLAM (scan matching)", on, on.estimate, world)
    report("matching off (odometry)", off, off.estimate, world)
    ratio = absolute_trajectory_error(off.estimate, off.truth) / absolute_trajectory_error(
        on.estimate, on.truth
    )
    print(f"odometry alone is {ratio:.0f}× worse in ATE (bar: SLAM ATE ≤ 0.10 m)")


if __name__ == "__main__":
    main()
