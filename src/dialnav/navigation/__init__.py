"""Planner and controller: drive to a goal pose on the current SLAM map (the move_base role).

The front door::

    from dialnav.navigation import Navigator
    nav = Navigator()
    nav.go_to(Pose2D(12.0, 3.5))
    while not nav.is_done():
        cmd = nav.step(slam_pose, slam_grid, scan, t)   # Twist; the caller drives the robot
    nav.result()                                         # NavResult: reached / blocked / timed_out

Parts: an inflated costmap of the occupancy grid (:func:`build_costmap`), a global planner
(:class:`MCPPlanner`, scikit-image's ``MCP_Geometric``), regulated pure pursuit with swept-footprint
collision checks (:class:`PurePursuit`) and recovery behaviours (:data:`RECOVERIES`).
:func:`drive` runs one goal in the simulator with SLAM in the loop.
"""

from dialnav.navigation.collision import FootprintChecker, grid_points, scan_points
from dialnav.navigation.config import (
    ControllerConfig,
    CostmapConfig,
    Footprint,
    NavigatorConfig,
    PlannerConfig,
    RecoveryConfig,
)
from dialnav.navigation.controller import Control, ControlStatus, PurePursuit
from dialnav.navigation.costmap import Costmap, build_costmap, penalize
from dialnav.navigation.navigator import Navigator
from dialnav.navigation.planner import MCPPlanner, Path, Planner, path_cost, polyline_length
from dialnav.navigation.recovery import RECOVERIES, Recovery
from dialnav.navigation.result import NavFeedback, NavPhase, NavResult, NavStatus
from dialnav.navigation.simloop import DriveReport, DriveStep, SweepHook, drive

__all__ = [
    "RECOVERIES",
    "Control",
    "ControlStatus",
    "ControllerConfig",
    "Costmap",
    "CostmapConfig",
    "DriveReport",
    "DriveStep",
    "Footprint",
    "FootprintChecker",
    "MCPPlanner",
    "NavFeedback",
    "NavPhase",
    "NavResult",
    "NavStatus",
    "Navigator",
    "NavigatorConfig",
    "Path",
    "Planner",
    "PlannerConfig",
    "PurePursuit",
    "Recovery",
    "RecoveryConfig",
    "SweepHook",
    "build_costmap",
    "drive",
    "grid_points",
    "path_cost",
    "penalize",
    "polyline_length",
    "scan_points",
]
