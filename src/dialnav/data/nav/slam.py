"""The ``slam`` map source: the simulated robot drives the route, online SLAM builds the map.

What the robot records is what it would have at run time: the SLAM map so far and SLAM's pose in
it, at every LiDAR sweep (10 Hz). The scripted driver follows the route on the true pose, as the
paper's operator drove by sight.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Iterator

import numpy as np

from dialnav.data.nav.drive import DriveConfig, Frame, route_poses
from dialnav.data.nav.scene import DriveScene
from dialnav.errors import RobotError
from dialnav.mapping import Slam
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import FloatArray, Pose2D, wrap_angle

__all__ = ["SlamSource"]


class SlamSource:
    """Simulated LiDAR + odometry, mapped by :class:`dialnav.mapping.Slam`."""

    name = "slam"

    def __init__(self, seed: int = 0, control_dt: float = 0.05, stuck_after: float = 10.0) -> None:
        self.seed = seed
        self.control_dt = control_dt  # s between velocity commands
        self.stuck_after = stuck_after  # s without getting nearer to the next waypoint

    def frames(self, scene: DriveScene, cfg: DriveConfig) -> Iterator[Frame]:
        """One frame per LiDAR sweep until the route is driven (or 3× its ideal time).

        The drive starts at the first route pose where the robot fits; a waypoint the robot
        gets no nearer to for ``stuck_after`` seconds (a wall in the way) is skipped, and a robot
        that has not moved at all for three times that ends the drive.
        """
        poses = route_poses(scene.route, cfg)
        seed = zlib.crc32(scene.name.encode()) ^ self.seed  # each building its own noise
        sim, start = self._start(scene, poses, seed)
        slam = Slam()
        route = scene.route
        nearest = int(np.argmin(np.hypot(route[:, 0] - start.x, route[:, 1] - start.y)))
        follower = WaypointFollower(
            [(float(x), float(y)) for x, y in route[nearest + 1 :]],
            loop=False,
            speed=cfg.speed,
            turn_gain=2.0,
            tolerance=0.15,
        )
        deadline = 3.0 * len(poses) / cfg.rate + 60.0
        target, best, since = -1, math.inf, 0.0
        moved_at, moved_time = sim.true_pose, 0.0
        while not follower.done and sim.time < deadline:
            for scan in sim.step(follower.command(sim.true_pose), self.control_dt):
                pose = slam.update(scan, sim.odometry())
                truth = sim.true_pose
                yield Frame(scan.stamp, slam.map(), pose, Pose2D(truth.x, truth.y, truth.yaw))
            if follower.done:
                break
            gx, gy = follower.waypoints[follower.index]
            dist = math.hypot(gx - sim.true_pose.x, gy - sim.true_pose.y)
            if follower.index != target or dist < best - 0.1:
                target, best, since = follower.index, dist, sim.time
            elif sim.time - since > self.stuck_after:
                follower.index += 1  # no progress towards this waypoint: go on to the next
            here = sim.true_pose
            if here.distance_to(moved_at) > 0.05 or abs(wrap_angle(here.yaw - moved_at.yaw)) > 0.05:
                moved_at, moved_time = here, sim.time
            elif sim.time - moved_time > 3 * self.stuck_after:
                return  # wedged against a wall for good: end the drive here

    @staticmethod
    def _start(scene: DriveScene, poses: FloatArray, seed: int) -> tuple[Simulator, Pose2D]:
        for x, y, yaw in poses[:: max(1, len(poses) // 200)]:
            start = Pose2D(float(x), float(y), float(yaw))
            try:
                return Simulator(scene.grid, start, seed=seed), start
            except RobotError:
                continue
        raise RobotError(f"the robot fits nowhere on the route of {scene.name}")
