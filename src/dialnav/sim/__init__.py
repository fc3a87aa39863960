"""A fast simulated Husky-like robot: differential drive, wheel odometry, 2D LiDAR, collisions.

The front door::

    from dialnav.sim import Simulator
    sim = Simulator(truth_grid, Pose2D(2.0, 3.0, 0.0), seed=1)
    for scan in sim.step(Twist(0.5, 0.1), 0.1):
        ...  # a LaserScan every 0.1 s of simulated time
    sim.odometry(), sim.true_pose, sim.collisions
"""

from dialnav.sim.config import LidarConfig, OdometryConfig, RobotConfig, SimConfig
from dialnav.sim.raycast import cast_rays
from dialnav.sim.scripted import WaypointFollower
from dialnav.sim.simulator import Simulator

__all__ = [
    "LidarConfig",
    "OdometryConfig",
    "RobotConfig",
    "SimConfig",
    "Simulator",
    "WaypointFollower",
    "cast_rays",
]
