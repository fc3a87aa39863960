"""Online SLAM: an occupancy grid (ROS semantics, 0.05 m) and a drift-corrected pose, from
LiDAR sweeps and odometry.

The front door::

    from dialnav.mapping import Slam
    slam = Slam()
    pose = slam.update(scan, odom_pose)   # every sweep, 10 Hz
    grid = slam.map()                     # OccupancyGrid: -1 unknown, 0..100
"""

from dialnav.mapping.config import SlamConfig
from dialnav.mapping.matcher import Match, ScanMatcher, Window
from dialnav.mapping.metrics import (
    MapAgreement,
    absolute_trajectory_error,
    align_se2,
    map_agreement,
)
from dialnav.mapping.slam import Slam, scan_points

__all__ = [
    "MapAgreement",
    "Match",
    "ScanMatcher",
    "Slam",
    "SlamConfig",
    "Window",
    "absolute_trajectory_error",
    "align_se2",
    "map_agreement",
    "scan_points",
]
