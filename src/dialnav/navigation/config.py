"""Typed configuration of the navigator (the move_base role), with defaults that work.

Every length is in metres, every time in seconds of simulated (or robot) time, every angle in
radians. :class:`Footprint` is the one place the robot's size reaches navigation; its defaults
are the simulated robot's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dialnav.errors import ConfigError
from dialnav.sim.config import RobotConfig

__all__ = [
    "ControllerConfig",
    "CostmapConfig",
    "Footprint",
    "NavigatorConfig",
    "PlannerConfig",
    "RecoveryConfig",
]


def _require_positive(obj: object, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ConfigError(
                f"{type(obj).__name__}.{name} must be a positive finite number, got {value!r}"
            )


# The simulated robot's body is the one place the robot's size is written down.
_ROBOT = RobotConfig()


@dataclass(frozen=True, slots=True)
class Footprint:
    """A rectangular robot footprint centred on the base frame (the simulated Husky's)."""

    length: float = _ROBOT.length  # along +x (m)
    width: float = _ROBOT.width  # along +y (m)

    def __post_init__(self) -> None:
        _require_positive(self, "length", "width")

    @property
    def inscribed_radius(self) -> float:
        """Radius of the largest circle inside the footprint (half the width for a Husky)."""
        return 0.5 * min(self.length, self.width)

    @property
    def circumscribed_radius(self) -> float:
        """Radius of the smallest circle holding the footprint: what rotating in place sweeps."""
        return 0.5 * math.hypot(self.length, self.width)


@dataclass(frozen=True, slots=True)
class CostmapConfig:
    """How a SLAM occupancy grid becomes a planning costmap."""

    # Planning resolution: the grid is max-pooled to about this cell size before planning.
    resolution: float = 0.1
    # Cells with occupancy >= this (percent) are obstacles (map_server's occupied_thresh 0.65).
    occupied_threshold: int = 65
    # Extra clearance added to the inscribed radius for the lethal zone, which paths avoid ...
    lethal_margin: float = 0.05
    # ... unless there is no cheaper way: cells with at least this clearance (m) stay passable at
    # tight_cost extra per metre; only cells nearer obstacles are impassable. The costmap errs
    # towards walls (a pooled block with one wall cell is all wall, and SLAM marks the free-side
    # cell of a surface hit by noisy beams), so a 1.0 m passage for a 0.67 m robot measures
    # 0.35-0.40 m at its centre, inside the lethal zone: without this tier the robot explores
    # for minutes around passages it fits through. The controller's footprint checks decide
    # whether it really fits. On the 0.1 m planning grid a gap of 6 free blocks (0.6 m, narrower
    # than the robot) measures at most 0.25 m and stays impassable; 7 blocks measure 0.35 m.
    tight_clearance: float = 0.28
    tight_cost: float = 30.0
    # Obstacle cost beyond the lethal zone: weight * exp(-decay * (d - lethal radius)) ...
    inflation_weight: float = 12.0
    inflation_decay: float = 1.8  # 1/m
    # ... up to this distance from obstacles; far enough to pull paths to hallway centres.
    inflation_radius: float = 2.5
    # Cost of a free cell and of an unknown cell (move_base's allow_unknown, at a premium).
    free_cost: float = 1.0
    unknown_cost: float = 4.0
    # The costmap covers known space and the start/goal, plus this margin (a crop: faster plans).
    crop_margin: float = 3.0

    def __post_init__(self) -> None:
        _require_positive(
            self, "resolution", "inflation_decay", "inflation_radius", "free_cost", "unknown_cost"
        )
        if not 0 < self.occupied_threshold <= 100:
            raise ConfigError(
                f"CostmapConfig.occupied_threshold must be in 1..100, got {self.occupied_threshold}"
            )
        if (
            self.lethal_margin < 0
            or self.inflation_weight < 0
            or self.crop_margin < 0
            or self.tight_clearance < 0
            or self.tight_cost < 0
        ):
            raise ConfigError("CostmapConfig margins, clearances and weights must not be negative")


@dataclass(frozen=True, slots=True)
class PlannerConfig:
    """When and how the global path is (re)planned."""

    # Replan at this period while driving (1 Hz, as Nav2's default planner rate).
    replan_period: float = 1.0
    # A new path replaces the current one (still passable) only when it costs less than this
    # share of the current one's remainder. Below 1 it damps flip-flopping between routes through
    # unknown space, but on the 39-trial suite 0.85 cut navigation success from 59% to 49%
    # (goals that move every second make the old path stale), so the default only drops a
    # path for a cheaper one.
    switch_ratio: float = 1.0
    # Dithering: a switch to another route (one leaving the current path by more than
    # route_gap m on average over its first route_probe m) made within dither_distance of where
    # the last such switch was made multiplies the ratio the next new route must beat by
    # dither_ratio. A robot turning in place between two routes of about equal cost (a gap far
    # ahead flickering open and closed in the map) otherwise turns back and forth for minutes.
    dither_ratio: float = 0.85
    dither_distance: float = 1.5
    route_gap: float = 1.0
    route_probe: float = 4.0
    # A goal whose cell is impassable is served by the cheapest passable cell this close to it.
    goal_search_radius: float = 1.0
    # Closed routes are remembered for the goal: where the path in use now crosses impassable
    # cells (a wall, or a gap narrower than the robot) within
    # closed_range of the robot (seen closed from near by, which is reliable), later plans for
    # the same goal pay closed_cost per metre within closed_radius of that point. Without this
    # a gap that looks open from afar (rays through it at grazing angles clear its cells) and
    # closed from near by draws the robot back to it again and again.
    closed_range: float = 3.0
    closed_radius: float = 0.5
    closed_cost: float = 200.0

    def __post_init__(self) -> None:
        _require_positive(
            self,
            "replan_period",
            "switch_ratio",
            "closed_radius",
            "dither_ratio",
            "dither_distance",
            "route_gap",
            "route_probe",
        )
        if self.goal_search_radius < 0 or self.closed_range < 0 or self.closed_cost < 0:
            raise ConfigError(
                "PlannerConfig.goal_search_radius, closed_range and closed_cost must not be "
                "negative"
            )


@dataclass(frozen=True, slots=True)
class ControllerConfig:
    """Regulated pure pursuit for a differential-drive robot."""

    max_linear: float = 1.0  # m/s (a Husky's top speed)
    max_angular: float = 1.2  # rad/s
    linear_accel: float = 1.0  # m/s^2, used to ramp commands and to size stopping distances
    angular_accel: float = 3.0  # rad/s^2
    # Lookahead distance = lookahead_time * speed, clamped to [min_lookahead, max_lookahead].
    lookahead_time: float = 1.2
    min_lookahead: float = 0.5
    max_lookahead: float = 1.5
    # Rotate in place when the heading error to the lookahead point is above this.
    rotate_threshold: float = 0.8
    # Curvature regulation: slow down on turns tighter than this radius.
    regulated_min_radius: float = 0.9
    # Proximity regulation: full speed with this much clearance beside the footprint, slower below.
    slow_clearance: float = 0.8
    min_speed_fraction: float = 0.25
    # Footprint padding in collision checks of the arc ahead, and how far ahead to look (beyond
    # the stopping distance).
    collision_padding: float = 0.06
    collision_lookahead: float = 0.5
    # Obstacle points (scan returns, occupied map cells) within this radius are checked.
    local_radius: float = 3.0
    # Goal tolerance: position, and yaw when the goal asks for one.
    xy_tolerance: float = 0.25
    yaw_tolerance: float = 0.2

    def __post_init__(self) -> None:
        _require_positive(
            self,
            "max_linear",
            "max_angular",
            "linear_accel",
            "angular_accel",
            "lookahead_time",
            "min_lookahead",
            "max_lookahead",
            "rotate_threshold",
            "regulated_min_radius",
            "slow_clearance",
            "local_radius",
            "xy_tolerance",
            "yaw_tolerance",
        )
        if self.min_lookahead > self.max_lookahead:
            raise ConfigError("ControllerConfig.min_lookahead must not exceed max_lookahead")
        if not 0 < self.min_speed_fraction <= 1:
            raise ConfigError("ControllerConfig.min_speed_fraction must be in (0, 1]")


@dataclass(frozen=True, slots=True)
class RecoveryConfig:
    """When the robot counts as stuck, and what it does about it (Nav2's recovery tree)."""

    # Stuck: less than progress_distance of progress towards the goal in progress_timeout.
    progress_timeout: float = 6.0
    progress_distance: float = 0.2
    # Spin recovery: rotate in place by this angle; back-up recovery: reverse this far.
    spin_angle: float = math.pi / 2
    backup_distance: float = 0.3
    backup_speed: float = 0.15
    # Every recovery ends by this deadline (s), whatever happens.
    recovery_timeout: float = 6.0
    # Behaviours tried in turn while stuck (names in dialnav.navigation.recovery.RECOVERIES).
    behaviours: tuple[str, ...] = ("clear", "spin", "backup")
    # Give up (result ``blocked``) after this many recoveries without progress ...
    max_recoveries: int = 6
    # ... or after this many consecutive plans that find no path.
    max_plan_failures: int = 3
    # Exploring: give up (``blocked``) when the distance still to drive along the planned path
    # has not fallen below its lowest value by goal_progress_distance in goal_progress_timeout.
    # The path crosses unknown space optimistically; when every way tried turns out closed (the
    # goal lies behind a gap narrower than the robot, somewhere not yet seen) the remaining
    # distance only grows or flips between routes, and this ends the search in bounded time.
    # Long: in willow a reachable goal 12 m away as the crow flies can need an 80 m route found
    # by exploring, 400-500 s after the closest approach (the straight line at the start).
    goal_progress_timeout: float = 540.0
    # At the deadline, a goal whose path has got no shorter for at least this long is reported
    # ``blocked`` (no way found), not ``timed_out`` (still getting closer when time ran out).
    goal_progress_at_deadline: float = 240.0
    goal_progress_distance: float = 1.0

    def __post_init__(self) -> None:
        _require_positive(
            self,
            "progress_timeout",
            "progress_distance",
            "spin_angle",
            "backup_distance",
            "backup_speed",
            "recovery_timeout",
            "max_recoveries",
            "max_plan_failures",
            "goal_progress_timeout",
            "goal_progress_at_deadline",
            "goal_progress_distance",
        )
        if not self.behaviours:
            raise ConfigError("RecoveryConfig.behaviours must name at least one behaviour")


@dataclass(frozen=True, slots=True)
class NavigatorConfig:
    """Everything the :class:`~dialnav.navigation.Navigator` needs; each part has its defaults."""

    footprint: Footprint = field(default_factory=Footprint)
    costmap: CostmapConfig = field(default_factory=CostmapConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    controller: ControllerConfig = field(default_factory=ControllerConfig)
    recovery: RecoveryConfig = field(default_factory=RecoveryConfig)
    # Default deadline of one goal (s of simulated time) when go_to is given none.
    goal_timeout: float = 600.0

    def __post_init__(self) -> None:
        _require_positive(self, "goal_timeout")
