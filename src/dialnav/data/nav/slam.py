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

from dialnav._optional import require
from dialnav.data.nav.drive import DriveConfig, Frame, route_poses
from dialnav.data.nav.scene import DriveScene
from dialnav.errors import RobotError
from dialnav.mapping import Slam
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import FloatArray, OccupancyGrid, Pose2D, Twist, wrap_angle

__all__ = ["SlamSource"]

# A robot that has not moved for _NUDGE_AFTER s (a corner caught on a wall) tries each of these
# motions in turn for _NUDGE_FOR s, then goes on: back, ahead, turn right, turn left.
_NUDGE_AFTER = 1.5
_NUDGE_FOR = 1.0
_NUDGES = (Twist(-0.3, 0.0), Twist(0.3, 0.0), Twist(0.0, -0.6), Twist(0.0, 0.6))


class SlamSource:
    """Simulated LiDAR + odometry, mapped by :class:`dialnav.mapping.Slam`."""

    name = "slam"

    def __init__(
        self,
        seed: int = 0,
        control_dt: float = 0.05,
        stuck_after: float = 10.0,
        turn_clearance: float = 0.7,
    ) -> None:
        self.seed = seed
        self.control_dt = control_dt  # s between velocity commands
        self.stuck_after = stuck_after  # s without getting nearer to the next waypoint
        # m from the nearest non-free cell a waypoint needs: the Husky's half-diagonal (0.60 m)
        # and a margin, so it can turn on the spot there (a dead end's tip on a turned floor is a
        # wedge)
        self.turn_clearance = turn_clearance

    def frames(self, scene: DriveScene, cfg: DriveConfig) -> Iterator[Frame]:
        """One frame per LiDAR sweep until the route is driven (or 3× its ideal time).

        The drive starts at the first route pose where the robot fits; waypoints with less than
        ``turn_clearance`` to the walls are left out (the robot turns back short of such a tip);
        a robot that stops moving (a corner caught on a wall) backs off, creeps ahead or turns a
        little; a waypoint the robot gets no nearer to for ``stuck_after`` seconds (a wall
        in the way) is skipped, and a robot that has not moved at all for three times that ends
        the drive.
        """
        poses = route_poses(scene.route, cfg)
        seed = zlib.crc32(scene.name.encode()) ^ self.seed  # each building its own noise
        sim, start = self._start(scene, poses, seed)
        slam = Slam()
        route = _roomy(scene, self.turn_clearance)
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
        nudges, nudge_until = 0, -1.0
        while not follower.done and sim.time < deadline:
            command = follower.command(sim.true_pose)
            if sim.time < nudge_until:  # unsticking
                command = _NUDGES[(nudges - 1) % len(_NUDGES)]
            for scan in sim.step(command, self.control_dt):
                pose = slam.update(scan, sim.odometry())
                truth = sim.true_pose
                yield Frame(scan.stamp, slam.map(), pose, Pose2D(truth.x, truth.y, truth.yaw))
            if follower.done:
                break
            gx, gy = follower.waypoints[follower.index]
            dist = math.hypot(gx - sim.true_pose.x, gy - sim.true_pose.y)
            if follower.index != target or dist < best - 0.1:
                target, best, since = follower.index, dist, sim.time
            elif sim.time - since > self.stuck_after:  # no progress: the way ahead is shut
                follower.index = _rejoin(follower.waypoints, follower.index, sim.true_pose)
            here = sim.true_pose
            if here.distance_to(moved_at) > 0.05 or abs(wrap_angle(here.yaw - moved_at.yaw)) > 0.05:
                moved_at, moved_time = here, sim.time
            elif sim.time - moved_time > 3 * self.stuck_after:
                return  # wedged against a wall for good: end the drive here
            elif (
                sim.time - moved_time > _NUDGE_AFTER * (1 + nudges % 4) and sim.time >= nudge_until
            ):
                nudges, nudge_until = nudges + 1, sim.time + _NUDGE_FOR  # a corner caught a wall

    @staticmethod
    def _start(scene: DriveScene, poses: FloatArray, seed: int) -> tuple[Simulator, Pose2D]:
        for x, y, yaw in poses[:: max(1, len(poses) // 200)]:
            start = Pose2D(float(x), float(y), float(yaw))
            try:
                return Simulator(scene.grid, start, seed=seed), start
            except RobotError:
                continue
        raise RobotError(f"the robot fits nowhere on the route of {scene.name}")


def _roomy(scene: DriveScene, clearance: float) -> FloatArray:
    """The route's waypoints with at least ``clearance`` metres to the nearest non-free cell
    (all of them where none or only one would be left)."""
    ndimage = require("scipy.ndimage", "sim")
    grid = scene.grid
    room = ndimage.distance_transform_edt(grid.data == OccupancyGrid.FREE) * grid.resolution
    col = np.floor((scene.route[:, 0] - grid.origin.x) / grid.resolution).astype(np.intp)
    row = np.floor((scene.route[:, 1] - grid.origin.y) / grid.resolution).astype(np.intp)
    inside = (row >= 0) & (row < room.shape[0]) & (col >= 0) & (col < room.shape[1])
    keep = np.zeros(len(scene.route), dtype=bool)
    keep[inside] = room[row[inside], col[inside]] >= clearance
    return scene.route[keep] if keep.sum() >= 2 else scene.route


def _rejoin(waypoints: list[tuple[float, float]], index: int, here: Pose2D) -> int:
    """Where to go on when waypoint ``index`` cannot be reached: the first later waypoint where
    the route comes back within 1 m of the robot (a spur's way back, the blocked stretch
    skipped), else simply the next one."""
    pts = np.asarray(waypoints[index + 1 :], dtype=np.float64).reshape(-1, 2)
    near = np.hypot(pts[:, 0] - here.x, pts[:, 1] - here.y) <= 1.0
    away = np.flatnonzero(~near)
    back = np.flatnonzero(near & (np.arange(len(pts)) > (away[0] if len(away) else len(pts))))
    return index + 1 + int(back[0]) if len(back) else index + 1
