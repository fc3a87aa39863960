"""Driving the navigator to the policy's goals: the executor's hand on the navigator.

A forward goal is handed to the navigator when the navigator is idle, when the goal moved by more
than ``regoal_distance`` or went stale (``regoal_period``); goals the navigator reported blocked
are counted, and ``stuck_goals`` in a row mean the command cannot be driven from here.
"""

from __future__ import annotations

import math

from dialnav.errors import NavigationError
from dialnav.executor.config import ExecutorConfig
from dialnav.navigation import Navigator, NavStatus
from dialnav.types import LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["GoalPursuit"]


class GoalPursuit:
    """The goals given to a :class:`Navigator` for one run of commands."""

    def __init__(self, navigator: Navigator, config: ExecutorConfig) -> None:
        self._navigator = navigator
        self._config = config
        self.goal: Pose2D | None = None  # the forward goal pursued (map frame)
        self._goal_t = -math.inf  # when it was handed to the navigator (s)
        self._stuck = 0  # goals in a row the navigator found blocked
        self.active: Pose2D | None = None  # the goal the navigator was given last

    def go(self, goal: Pose2D, *, use_yaw: bool = False) -> None:
        """Hand ``goal`` to the navigator (within ``turn_timeout``)."""
        self._navigator.go_to(goal, timeout=self._config.turn_timeout, use_yaw=use_yaw)
        self.active = goal

    def pursue(
        self, goal: Pose2D, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float
    ) -> Twist | str:
        """Drive toward a forward goal, replacing the active one when it moved or went stale; or
        why the command cannot be driven (a bad goal, or ``stuck_goals`` unreachable in a row)."""
        cfg = self._config
        stale = self.goal is None or t - self._goal_t >= cfg.regoal_period
        moved = self.goal is not None and self.goal.distance_to(goal) > cfg.regoal_distance
        if self._navigator.is_done() or stale or moved:
            result = self._navigator.result()
            if result is not None and result.status is NavStatus.BLOCKED:
                self._stuck += 1
            self.goal, self._goal_t = goal, t
            try:
                self.go(goal)
            except NavigationError as err:
                return f"bad goal from the policy: {err}"
        if self._stuck >= cfg.stuck_goals:
            return f"{self._stuck} goals in a row could not be reached"
        twist = self._navigator.step(pose, grid, scan, t)
        result = self._navigator.result()
        if result is not None and result.status is NavStatus.REACHED:
            self._stuck = 0
        return twist
