"""The navigator's mutable state for its active goal: progress, the path in use, plans, recoveries
and the routes seen closed (one :class:`GoalRun` per ``go_to``)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dialnav.navigation.costmap import Costmap
from dialnav.navigation.planner import Path
from dialnav.navigation.recovery import Recovery
from dialnav.navigation.result import NavPhase
from dialnav.types import Pose2D, Twist

__all__ = ["GoalRun"]


_STOP = Twist()


@dataclass(slots=True)
class GoalRun:
    """Mutable state of the active goal."""

    goal: Pose2D
    use_yaw: bool
    timeout: float
    phase: NavPhase = NavPhase.PLANNING
    start_t: float | None = None
    last_t: float | None = None
    last_pose: Pose2D | None = None
    travelled: float = 0.0
    path: Path | None = None
    first_path_length: float = 0.0
    last_plan_t: float = -math.inf
    force_replan: bool = False
    plan_failures: int = 0
    replans: int = 0
    recoveries: int = 0
    stuck_recoveries: int = 0
    recovery: Recovery | None = None
    progress_pose: Pose2D | None = None
    progress_t: float = 0.0
    last_twist: Twist = _STOP
    remaining: float = math.inf
    failure: str = ""
    inexact_plans: int = 0  # consecutive plans that end short of an impassable goal
    closest: float = math.inf  # m, the least distance still to drive along a path so far ...
    closest_t: float = 0.0  # ... and when it last fell by the goal progress distance
    closed: list[tuple[float, float]] = field(default_factory=list)  # routes seen closed (m)
    costmap: Costmap | None = None  # the last plan's (before closed routes were penalized)
    route_pose: Pose2D | None = None  # where the robot last switched to another route ...
    dithers: int = 0  # ... and how many switches in a row were made near the one before

    @property
    def elapsed(self) -> float:
        """Seconds from the goal's first step to its latest (0 before it has stepped)."""
        return 0.0 if self.start_t is None or self.last_t is None else self.last_t - self.start_t
