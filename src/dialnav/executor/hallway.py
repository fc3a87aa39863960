"""Whether the robot stands in the goal hallway (pure: pose and SLAM map in, answer out).

The last turn of a plan ends at the start of the goal hallway: far enough past its junction and
out of the junction's open square (or lobby), with the hallway's walls on both sides.
"""

from __future__ import annotations

import numpy as np

from dialnav.nav import CropConfig, crop_grid, hallway_axis
from dialnav.nav.axis import HallwayFrame
from dialnav.types import OccupancyGrid, Pose2D

__all__ = ["in_goal_hallway", "walled_in"]

_WALL_SPAN = np.array([-0.2, 0.0, 0.2])  # m along the hallway: a wall, not a door jamb


def walled_in(
    pose: Pose2D, grid: OccupancyGrid, heading: float, crop: CropConfig, walls: float
) -> bool:
    """Whether the robot, facing ``heading`` (map frame, rad) down a hallway, has its walls on
    both sides within ``walls`` metres: inside the hallway, not in a junction beside it."""
    facing = Pose2D(pose.x, pose.y, heading)
    image = crop_grid(grid, facing, crop)
    frame = HallwayFrame(image, crop, hallway_axis(image, crop))
    zeros = np.zeros_like(_WALL_SPAN)
    return all(
        float(frame.reach(_WALL_SPAN, zeros, 0.0, side, walls + 0.5).max()) < walls
        for side in (1.0, -1.0)
    )


def in_goal_hallway(
    pose: Pose2D,
    grid: OccupancyGrid,
    stop_line: tuple[Pose2D, float],
    crop: CropConfig,
    walls: float,
) -> bool:
    """Whether the robot is ``depth`` past the last turn's ``junction`` (facing down the goal
    hallway; ``stop_line = (junction, depth)``) and walled in there (:func:`walled_in`)."""
    junction, depth = stop_line
    past = junction.to_local(pose.x, pose.y)[0] >= depth
    return past and walled_in(pose, grid, junction.yaw, crop, walls)
