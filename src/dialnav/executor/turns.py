"""Where a turn heads (pure geometry of the executor's transitions, paper §VI-C).

A transition's goal is the mean of the policy's transition goals; :func:`turn_goal` turns it into
the navigator's goal, the heading the turn leads the robot to, and, for the last turn, the line
to stop at (just inside the goal hallway, not deep in it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from dialnav.executor.config import ExecutorConfig
from dialnav.types import Pose2D, wrap_angle

__all__ = ["TurnGoal", "mean_goal", "turn_goal", "within"]


@dataclass(frozen=True, slots=True)
class TurnGoal:
    """A turn's navigator goal, the way it leads (map frame, rad) and, for the last turn, its
    stop line: the junction facing down the goal hallway and how far past it to stop (m);
    ``passes`` when it drives on straight past a branch."""

    goal: Pose2D
    heading: float
    stop_line: tuple[Pose2D, float] | None = None
    passes: bool = False


def turn_goal(along: Pose2D, goal: Pose2D, config: ExecutorConfig, last: bool) -> TurnGoal:
    """Where a turn toward ``goal`` heads.

    ``along`` is the robot's position, facing along the hallway it stopped in (its walls' axis
    nearest the robot's heading). A goal to the side lies down a branch; the junction is where
    the branch's line crosses that hallway, and the turn ends ``turn_depth`` past it; the ``last``
    turn heads there too but stops ``final_depth`` past the junction (the start of the goal
    hallway). A turn-around ends ``turnaround_reach`` behind the robot, faced back down the
    hallway; a goal ahead (passing a branch) at most ``final_reach`` away after the last command.
    Stopping short keeps the next junction in view for the next command."""
    x, y = along.to_local(goal.x, goal.y)
    if x < 0 and abs(y) < -x:  # behind: turning around, ending faced back down the hallway
        # (without a heading to reach, a robot in a narrow hallway reverses the short way
        # to the goal and still faces the way it came)
        back = within(along, goal, config.turnaround_reach)
        heading = wrap_angle(along.yaw + math.pi)
        return TurnGoal(Pose2D(back.x, back.y, heading), heading)
    if abs(y) <= x:  # ahead: driving on past a branch
        goal = within(along, goal, config.final_reach) if last else goal
        return TurnGoal(goal, along.yaw, passes=True)
    crossing = along.to_parent(x, 0.0)
    junction = Pose2D(*crossing, math.atan2(goal.y - crossing[1], goal.x - crossing[0]))
    stop_line = (junction, config.final_depth) if last else None
    return TurnGoal(within(junction, goal, config.turn_depth), junction.yaw, stop_line)


def within(origin: Pose2D, goal: Pose2D, reach: float) -> Pose2D:
    """``goal`` moved along the line from ``origin`` to at most ``reach`` metres from it."""
    dist = origin.distance_to(goal)
    if dist <= reach:
        return goal
    k = reach / dist
    return Pose2D(origin.x + k * (goal.x - origin.x), origin.y + k * (goal.y - origin.y), goal.yaw)


def mean_goal(goals: Sequence[Pose2D]) -> Pose2D:
    """The mean position of ``goals`` and their circular-mean heading."""
    xs = np.array([g.x for g in goals])
    ys = np.array([g.y for g in goals])
    yaw = math.atan2(sum(math.sin(g.yaw) for g in goals), sum(math.cos(g.yaw) for g in goals))
    return Pose2D(float(xs.mean()), float(ys.mean()), wrap_angle(yaw))
