"""The ``slam`` map source: the simulated robot drives the route, online SLAM builds the map.

What the robot records is what it would have at run time: the SLAM map so far and SLAM's pose in
it, at every LiDAR sweep (10 Hz). The scripted driver follows the route on the true pose, as the
paper's operator drove by sight.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

from dialnav.data.nav.drive import DriveConfig, Frame
from dialnav.data.nav.scene import DriveScene
from dialnav.mapping import Slam
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import Pose2D

__all__ = ["SlamSource"]


class SlamSource:
    """Simulated LiDAR + odometry, mapped by :class:`dialnav.mapping.Slam`."""

    name = "slam"

    def __init__(self, seed: int = 0, control_dt: float = 0.05) -> None:
        self.seed = seed
        self.control_dt = control_dt  # s between velocity commands

    def frames(self, scene: DriveScene, cfg: DriveConfig) -> Iterator[Frame]:
        """One frame per LiDAR sweep until the route is driven (or 3× its ideal time)."""
        route = scene.route
        length = float(np.hypot(*np.diff(route, axis=0).T).sum())
        sim = Simulator(scene.grid, scene.start, seed=self.seed)
        slam = Slam()
        follower = WaypointFollower(
            [(float(x), float(y)) for x, y in route[1:]],
            loop=False,
            speed=cfg.speed,
            turn_gain=2.0,
            tolerance=0.15,
        )
        deadline = 3.0 * length / cfg.speed + 60.0
        while not follower.done and sim.time < deadline:
            for scan in sim.step(follower.command(sim.true_pose), self.control_dt):
                pose = slam.update(scan, sim.odometry())
                truth = sim.true_pose
                yield Frame(scan.stamp, slam.map(), pose, Pose2D(truth.x, truth.y, truth.yaw))
