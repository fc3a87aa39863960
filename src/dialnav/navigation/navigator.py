"""The navigator: drive to a goal pose on the current SLAM map (the move_base role, Nav2's verbs).

The caller owns the clock and the loop: ``go_to(goal)``, then ``step(pose, grid, scan, t)`` at the
control rate until ``is_done()``, then ``result()``. A step replans on the latest map when its
period is up (or the way is blocked), follows the path with regulated pure pursuit, checks the
swept footprint against the scan and the map, and runs recovery behaviours when the robot makes no
progress. Every wait is bounded by simulated time: the goal's deadline, each recovery's deadline,
a bounded count of recoveries and failed plans, and a bounded time in which the path to the goal
(through unknown space, optimistically) may go without getting shorter; after these the result is
``blocked``: the goal is unreachable as far as the robot has seen.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from dialnav.errors import NavigationError
from dialnav.navigation.collision import FootprintChecker, grid_points, scan_points
from dialnav.navigation.config import NavigatorConfig
from dialnav.navigation.controller import ControlStatus, PurePursuit, heading_error
from dialnav.navigation.costmap import Costmap, build_costmap, penalize
from dialnav.navigation.planner import MCPPlanner, Path, Planner, path_cost
from dialnav.navigation.recovery import Recovery, start_recovery
from dialnav.navigation.result import NavFeedback, NavPhase, NavResult, NavStatus
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["Navigator"]


_STOP = Twist()


@dataclass(slots=True)
class _Run:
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


def _check_on_map(goal: Pose2D, grid: OccupancyGrid) -> None:
    row, col = grid.world_to_cell(goal.x, goal.y)
    if not grid.contains(row, col):
        x1 = grid.origin.x + grid.width * grid.resolution
        y1 = grid.origin.y + grid.height * grid.resolution
        raise NavigationError(
            f"goal ({goal.x:.2f}, {goal.y:.2f}) is off the map, which spans "
            f"x {grid.origin.x:.2f}..{x1:.2f} and y {grid.origin.y:.2f}..{y1:.2f} m"
        )


def _leaves(new: FloatArray, old: FloatArray, probe: float, gap: float) -> bool:
    """Whether the polyline ``new`` (``(N, 2)``) strays from ``old`` by more than ``gap`` m on
    average over its first ``probe`` m: another route, not the same one replanned."""
    steps = np.hypot(*np.diff(new, axis=0).T)
    head = new[: 1 + int(np.searchsorted(np.cumsum(steps), probe))]
    if not old.shape[0]:
        return True
    stride = max(1, old.shape[0] // 400)  # a few hundred points of the old path are plenty
    ref = old[::stride]
    near = np.hypot(head[:, None, 0] - ref[None, :, 0], head[:, None, 1] - ref[None, :, 1])
    return float(near.min(axis=1).mean()) > gap


class Navigator:
    """Drives to one goal at a time; stepped by the caller, pure (no threads, no sleeps)."""

    def __init__(self, config: NavigatorConfig | None = None, planner: Planner | None = None):
        self.config = config or NavigatorConfig()
        self.planner = planner or MCPPlanner(self.config.planner)
        self._checker = FootprintChecker(self.config.footprint)
        self._controller = self._new_controller()
        self._run: _Run | None = None
        self._result: NavResult | None = None

    def _new_controller(self) -> PurePursuit:
        ctl = self.config.controller
        return PurePursuit(ctl, self.config.footprint, ctl.collision_padding)

    # -- Nav2's verbs ---------------------------------------------------------------------------

    def go_to(
        self,
        goal: Pose2D,
        *,
        use_yaw: bool = False,
        timeout: float | None = None,
        within: OccupancyGrid | None = None,
    ) -> None:
        """Start driving to ``goal`` (map frame); its yaw counts only with ``use_yaw``.

        ``timeout`` (s of the caller's clock, from the first step) defaults to the config's
        ``goal_timeout``. A new goal replaces an active one. The goal may lie in space the SLAM
        map has not reached yet; ``within`` (e.g. the building's map) bounds where goals may be.
        A goal that is not finite or lies off ``within`` raises :class:`NavigationError`.
        """
        if not all(math.isfinite(v) for v in goal.as_tuple()):
            raise NavigationError(f"goal {goal} has a coordinate that is not a finite number")
        timeout = self.config.goal_timeout if timeout is None else timeout
        if not (math.isfinite(timeout) and timeout > 0):
            raise NavigationError(
                f"goal timeout must be a positive number of seconds, got {timeout}"
            )
        if within is not None:
            _check_on_map(goal, within)
        self._run = _Run(goal=goal, use_yaw=use_yaw, timeout=timeout)
        self._result = None
        self._controller = self._new_controller()

    def cancel(self) -> None:
        """Stop pursuing the active goal; its result becomes ``canceled``."""
        if self._run is not None and self._result is None:
            self._finish(NavStatus.CANCELED, "canceled by the caller", self._run.last_pose)

    def is_done(self) -> bool:
        """Whether no goal is active (finished, canceled, or never given)."""
        return self._run is None or self._result is not None

    def result(self) -> NavResult | None:
        """The outcome of the last goal, or ``None`` while it is active (or without a goal)."""
        return self._result

    def feedback(self) -> NavFeedback | None:
        """Progress on the current (or last) goal; ``None`` before the first goal."""
        run = self._run
        if run is None:
            return None
        elapsed = 0.0 if run.start_t is None or run.last_t is None else run.last_t - run.start_t
        return NavFeedback(
            phase=run.phase,
            distance_remaining=run.remaining,
            distance_travelled=run.travelled,
            elapsed=elapsed,
            replans=run.replans,
            recoveries=run.recoveries,
        )

    @property
    def path(self) -> Path | None:
        """The current global path, if any."""
        return None if self._run is None else self._run.path

    # -- the step -------------------------------------------------------------------------------

    def step(self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None, t: float) -> Twist:
        """The velocity command for this instant.

        ``pose`` is the robot's pose in the map frame of ``grid`` (the SLAM estimate), ``scan`` the
        latest LiDAR sweep in the robot frame (or ``None``), ``t`` the time in seconds.
        """
        run = self._run
        if run is None or self._result is not None:
            return Twist()
        if run.start_t is None:
            run.start_t, run.progress_t, run.progress_pose = t, t, pose
        dt = 0.1 if run.last_t is None else max(t - run.last_t, 0.0)
        if run.last_pose is not None:
            run.travelled += pose.distance_to(run.last_pose)
        run.last_t, run.last_pose = t, pose
        twist = self._decide(run, pose=pose, grid=grid, scan=scan, t=t, dt=dt)
        run.last_twist = twist
        return twist

    def _decide(
        self,
        run: _Run,
        *,
        pose: Pose2D,
        grid: OccupancyGrid,
        scan: LaserScan | None,
        t: float,
        dt: float,
    ) -> Twist:
        ctl, rec = self.config.controller, self.config.recovery
        assert run.start_t is not None
        assert run.progress_pose is not None
        gap = pose.distance_to(run.goal)
        if t - run.start_t >= run.timeout:
            stalled = t - run.closest_t
            if math.isfinite(run.closest) and stalled >= rec.goal_progress_at_deadline:
                return self._finish(
                    NavStatus.BLOCKED,
                    f"no way to the goal found by the deadline of {run.timeout:.0f} s: in the "
                    f"last {stalled:.0f} s the path to it got no shorter than {run.closest:.1f} m",
                    pose,
                )
            return self._finish(
                NavStatus.TIMED_OUT,
                f"deadline of {run.timeout:.0f} s passed {gap:.2f} m from the goal",
                pose,
            )
        obstacles = self._obstacles(pose, grid, scan)
        if gap <= ctl.xy_tolerance:
            error = heading_error(pose, run.goal.yaw)
            if not run.use_yaw or abs(error) <= ctl.yaw_tolerance:
                return self._finish(NavStatus.REACHED, f"within {gap:.2f} m of the goal", pose)
            run.phase = NavPhase.ALIGNING
            run.remaining = gap
            return self._controller.rotate(error, obstacles).twist
        if pose.distance_to(run.progress_pose) >= rec.progress_distance:
            run.progress_pose, run.progress_t, run.stuck_recoveries = pose, t, 0
        if run.recovery is not None:
            twist = run.recovery.step(pose, obstacles, t)
            if twist is not None:
                return twist
            run.recovery, run.force_replan, run.progress_t = None, True, t
        elif t - run.progress_t > rec.progress_timeout:
            return self._recover(run, pose, obstacles, t, "no progress")
        if (
            run.path is None
            or run.force_replan
            or t - run.last_plan_t >= self.config.planner.replan_period
        ):
            if t - run.last_plan_t < 0.5 * self.config.planner.replan_period and run.plan_failures:
                return Twist()  # wait for a newer map before planning again
            if not self._replan(run, pose, grid, t):
                if run.plan_failures >= rec.max_plan_failures:
                    return self._finish(
                        NavStatus.BLOCKED,
                        f"{run.failure} ({run.plan_failures} attempts)",
                        pose,
                    )
                return self._recover(run, pose, obstacles, t, "no path")
        assert run.path is not None
        run.remaining = self._controller.remaining(pose, run.path.points)
        if run.remaining <= run.closest - rec.goal_progress_distance:
            run.closest, run.closest_t = run.remaining, t
        elif t - run.closest_t > rec.goal_progress_timeout:
            return self._finish(
                NavStatus.BLOCKED,
                f"no way to the goal found: in {rec.goal_progress_timeout:.0f} s the path to it "
                f"got no shorter than {run.closest:.1f} m (every route tried was closed)",
                pose,
            )
        if not run.path.exact_goal and run.remaining <= ctl.xy_tolerance:
            # As close as the map allows: give the next maps a few plans to open the goal up.
            if run.inexact_plans >= rec.max_plan_failures:
                return self._finish(
                    NavStatus.BLOCKED,
                    f"the goal is inside or too close to an obstacle; stopped {gap:.2f} m from it",
                    pose,
                )
            run.phase = NavPhase.WAITING
            return Twist()
        control = self._controller.compute(
            pose, run.path.points, obstacles, current=run.last_twist, goal_gap=run.remaining, dt=dt
        )
        if control.status is ControlStatus.BLOCKED:
            run.phase = NavPhase.WAITING
            run.force_replan = t - run.last_plan_t >= 0.5 * self.config.planner.replan_period
        else:
            run.phase = (
                NavPhase.DRIVING if control.status is ControlStatus.TRACKING else NavPhase.ROTATING
            )
        return control.twist

    # -- parts ----------------------------------------------------------------------------------

    def _obstacles(self, pose: Pose2D, grid: OccupancyGrid, scan: LaserScan | None) -> FloatArray:
        """Robot-frame obstacle points near the robot: scan returns and occupied map cells."""
        ctl, cm = self.config.controller, self.config.costmap
        parts = [grid_points(grid, pose, ctl.local_radius, cm.occupied_threshold)]
        if scan is not None:
            parts.append(scan_points(scan, ctl.local_radius))
        return np.concatenate(parts, axis=0)

    def _replan(self, run: _Run, pose: Pose2D, grid: OccupancyGrid, t: float) -> bool:
        """Plan on the latest map; ``False`` (and the old path dropped) when there is no path."""
        forced = run.force_replan  # after a recovery or a blocked arc: take the new path
        run.phase, run.last_plan_t, run.force_replan = NavPhase.PLANNING, t, False
        run.replans += 1
        costmap = build_costmap(
            grid,
            self.config.footprint,
            self.config.costmap,
            include=((pose.x, pose.y), (run.goal.x, run.goal.y)),
        )
        run.costmap = costmap
        self._remember_closed(run, pose, costmap, costmap.passable_radius)
        if run.closed:
            planner = self.config.planner
            costmap = penalize(
                costmap, np.asarray(run.closed), planner.closed_radius, planner.closed_cost
            )
        path = self.planner.plan(costmap, (pose.x, pose.y), (run.goal.x, run.goal.y))
        if path is None:
            run.plan_failures += 1
            run.path = None
            run.failure = (
                "the goal is inside or too close to an obstacle"
                if math.isinf(costmap.cost[costmap.world_to_cell(run.goal.x, run.goal.y)])
                else "no path to the goal on the map"
            )
            return False
        if run.path is None and run.first_path_length == 0.0:
            run.first_path_length = path.length
        run.plan_failures = 0
        run.inexact_plans = 0 if path.exact_goal else run.inexact_plans + 1
        planner = self.config.planner
        if run.path is not None:
            rest = run.path.points[self._controller.reached_index :]
            if not forced and run.path.exact_goal == path.exact_goal:
                current = path_cost(costmap, np.vstack(([pose.x, pose.y], rest)))
                ratio = planner.switch_ratio * planner.dither_ratio**run.dithers
                if path_cost(costmap, path.points) > ratio * current:
                    return True  # keep the current path: it is still passable and not much worse
            if _leaves(path.points, rest, planner.route_probe, planner.route_gap):
                near = (
                    run.route_pose is not None
                    and pose.distance_to(run.route_pose) < planner.dither_distance
                )
                run.dithers = run.dithers + 1 if near else 0
                run.route_pose = pose
        run.path = path
        self._controller.reset()
        return True

    def _remember_closed(self, run: _Run, pose: Pose2D, costmap: Costmap, below: float) -> None:
        """Note where the path in use comes nearer an obstacle than ``below`` (m) in front of
        the robot, near enough there to trust what it sees (see
        :class:`~dialnav.navigation.config.PlannerConfig`).

        While planning, a path that now crosses impassable cells counts (``below`` the least
        clearance a path may have: a wall across it, or a gap narrower than the robot that looked
        wider from afar), not one that has merely narrowed to a tight passage: a doorway about as
        wide as the robot flickers between wide and tight, and is not closed. A tight passage
        (below the lethal clearance) counts once the robot has stuck in front of it.
        """
        if run.path is None:
            return
        rest = run.path.points[self._controller.reached_index :]
        far = np.hypot(rest[:, 0] - pose.x, rest[:, 1] - pose.y)
        # Beyond the robot's own footprint: a robot brushing a wall has no closed route.
        ahead = rest[
            (far > self.config.footprint.circumscribed_radius)
            & (far <= self.config.planner.closed_range)
        ]
        if not ahead.shape[0]:
            return
        rows = np.floor((ahead[:, 1] - costmap.origin_y) / costmap.resolution).astype(np.intp)
        cols = np.floor((ahead[:, 0] - costmap.origin_x) / costmap.resolution).astype(np.intp)
        height, width = costmap.shape
        inside = (rows >= 0) & (rows < height) & (cols >= 0) & (cols < width)
        clearance = np.full(rows.shape, np.inf)
        clearance[inside] = costmap.distance[rows[inside], cols[inside]]
        closest = int(np.argmin(clearance))
        if clearance[closest] < below:
            x, y = ahead[closest]
            run.closed.append((float(x), float(y)))

    def _recover(self, run: _Run, pose: Pose2D, obstacles: FloatArray, t: float, why: str) -> Twist:
        """Start the next recovery behaviour, or give up once they are spent."""
        rec = self.config.recovery
        if run.stuck_recoveries >= rec.max_recoveries:
            return self._finish(
                NavStatus.BLOCKED, f"{why} after {run.stuck_recoveries} recoveries", pose
            )
        if run.costmap is not None:
            # Stuck before a tight passage: the robot does not fit there; try other ways.
            self._remember_closed(run, pose, run.costmap, run.costmap.lethal_radius)
        name = rec.behaviours[run.recoveries % len(rec.behaviours)]
        run.recoveries += 1
        run.stuck_recoveries += 1
        run.phase = NavPhase.RECOVERING
        run.progress_t = t
        run.recovery = start_recovery(name, self._checker, rec, t)
        twist = run.recovery.step(pose, obstacles, t)
        if twist is None:
            run.recovery, run.force_replan = None, True
            return Twist()
        return twist

    def _finish(self, status: NavStatus, reason: str, pose: Pose2D | None) -> Twist:
        run = self._run
        assert run is not None
        elapsed = 0.0 if run.start_t is None or run.last_t is None else run.last_t - run.start_t
        self._result = NavResult(
            status=status,
            reason=reason,
            goal=run.goal,
            final_pose=pose,
            distance_travelled=run.travelled,
            path_length=run.first_path_length,
            elapsed=elapsed,
            replans=run.replans,
            recoveries=run.recoveries,
        )
        run.recovery = None
        return Twist()
