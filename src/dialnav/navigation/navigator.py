"""The navigator: drive to a goal pose on the current SLAM map (the move_base role, Nav2's verbs).

The caller owns the clock and the loop: ``go_to(goal)``, then ``step(pose, grid, scan, t)`` at the
control rate until ``is_done()``, then ``result()``. A step replans on the latest map when its
period is up (or the way is blocked), follows the path with regulated pure pursuit, checks the
swept footprint against the scan and the map, and runs recovery behaviours when the robot makes no
progress. Every wait is bounded by simulated time: the goal's deadline, each recovery's deadline,
a bounded count of recoveries and failed plans, and a bounded time in which the path to the goal
(through unknown space, optimistically) may go without getting shorter; after these the result is
``blocked``: the goal is unreachable as far as the robot has seen.

Which path to follow (and which routes are closed) is :mod:`~dialnav.navigation.replan`'s;
the goal's state is a :class:`~dialnav.navigation.goal_run.GoalRun`.
"""

from __future__ import annotations

import math

import numpy as np

from dialnav.errors import NavigationError
from dialnav.navigation.collision import FootprintChecker, grid_points, scan_points
from dialnav.navigation.config import NavigatorConfig
from dialnav.navigation.controller import ControlStatus, PurePursuit, heading_error
from dialnav.navigation.goal_run import GoalRun
from dialnav.navigation.planner import MCPPlanner, Path, Planner
from dialnav.navigation.recovery import start_recovery
from dialnav.navigation.replan import remember_closed, replan
from dialnav.navigation.result import NavFeedback, NavPhase, NavResult, NavStatus
from dialnav.types import FloatArray, LaserScan, OccupancyGrid, Pose2D, Twist

__all__ = ["Navigator"]


def _check_on_map(goal: Pose2D, grid: OccupancyGrid) -> None:
    row, col = grid.world_to_cell(goal.x, goal.y)
    if not grid.contains(row, col):
        x1 = grid.origin.x + grid.width * grid.resolution
        y1 = grid.origin.y + grid.height * grid.resolution
        raise NavigationError(
            f"goal ({goal.x:.2f}, {goal.y:.2f}) is off the map, which spans "
            f"x {grid.origin.x:.2f}..{x1:.2f} and y {grid.origin.y:.2f}..{y1:.2f} m"
        )


class Navigator:
    """Drives to one goal at a time; stepped by the caller, pure (no threads, no sleeps)."""

    def __init__(self, config: NavigatorConfig | None = None, planner: Planner | None = None):
        self.config = config or NavigatorConfig()
        self.planner = planner or MCPPlanner(self.config.planner)
        self._checker = FootprintChecker(self.config.footprint)
        self._controller = self._new_controller()
        self._run: GoalRun | None = None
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
        self._run = GoalRun(goal=goal, use_yaw=use_yaw, timeout=timeout)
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
        return NavFeedback(
            phase=run.phase,
            distance_remaining=run.remaining,
            distance_travelled=run.travelled,
            elapsed=run.elapsed,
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
        run: GoalRun,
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
            if not replan(
                run,
                pose,
                grid,
                t,
                config=self.config,
                path_planner=self.planner,
                controller=self._controller,
            ):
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

    def _recover(
        self, run: GoalRun, pose: Pose2D, obstacles: FloatArray, t: float, why: str
    ) -> Twist:
        """Start the next recovery behaviour, or give up once they are spent."""
        rec = self.config.recovery
        if run.stuck_recoveries >= rec.max_recoveries:
            return self._finish(
                NavStatus.BLOCKED, f"{why} after {run.stuck_recoveries} recoveries", pose
            )
        if run.costmap is not None:
            # Stuck before a tight passage: the robot does not fit there; try other ways.
            remember_closed(
                run,
                pose,
                run.costmap,
                run.costmap.lethal_radius,
                config=self.config,
                reached_index=self._controller.reached_index,
            )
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
        self._result = NavResult(
            status=status,
            reason=reason,
            goal=run.goal,
            final_pose=pose,
            distance_travelled=run.travelled,
            path_length=run.first_path_length,
            elapsed=run.elapsed,
            replans=run.replans,
            recoveries=run.recoveries,
        )
        run.recovery = None
        return Twist()
