"""Regulated pure pursuit for a differential-drive robot (Nav2's RPP, in numpy).

The controller follows a global path: it steers for a lookahead point on the path, rotates in place
when that point is far off its heading, slows on tight turns, near obstacles and before the goal,
and never commands a motion whose swept footprint would hit an obstacle within its stopping
distance (it stops and says ``blocked`` instead).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from dialnav.navigation.collision import FootprintChecker
from dialnav.navigation.config import ControllerConfig, Footprint
from dialnav.types import FloatArray, Pose2D, Twist, wrap_angle

__all__ = ["Control", "ControlStatus", "PurePursuit", "heading_error"]

# Resolution of the swept-footprint checks: metres along arcs, radians in rotations.
_ARC_STEP = 0.05
_ANGLE_STEP = 0.1
# Below this speed (m/s) a collision-limited command counts as a stop, unless the unpadded
# footprint clears this much (m) of the arc: then the robot creeps on at twice this speed.
_CREEP = 0.05
_CREEP_REACH = 0.2
# Padding (m) of that creep check: a map cell's centre lies up to half a cell (0.025 m) behind the
# wall's face, and the SLAM pose is off by a few centimetres; unpadded, creeping grazed walls.
_CREEP_PADDING = 0.04
# Lookahead (m) tried when the arc to the usual lookahead point is blocked.
_SHORT_LOOKAHEAD = 0.3
# Farthest straight move (m) to find room to turn in, and its speed (m/s).
_REPOSITION = 0.8
_REPOSITION_SPEED = 0.2
# Speed (m/s) when reversing along the path because there is no room to turn.
_REVERSE_SPEED = 0.3


class ControlStatus(enum.StrEnum):
    """What the controller did this step."""

    TRACKING = "tracking"  # driving along the path
    ROTATING = "rotating"  # turning in place towards the path
    MANOEUVRING = "manoeuvring"  # no room to turn: reversing along the path, or moving to room
    BLOCKED = "blocked"  # stopped: the motion it wanted would collide


@dataclass(frozen=True, slots=True)
class Control:
    """One controller output: the command and what it means."""

    twist: Twist
    status: ControlStatus


class PurePursuit:
    """Path follower; keeps the index of the path point it has reached (reset per path)."""

    def __init__(self, config: ControllerConfig, footprint: Footprint, padding: float) -> None:
        self.config = config
        self.checker = FootprintChecker(footprint)
        self.padding = padding
        self._index = 0
        self._rotating = False
        self._turn_sign: float | None = None  # direction of the turn in place under way

    @property
    def reached_index(self) -> int:
        """Index of the path point the robot has reached."""
        return self._index

    def reset(self) -> None:
        """Forget progress along the path (call when the path changes); a turn under way goes on."""
        self._index = 0

    def remaining(self, pose: Pose2D, path: FloatArray) -> float:
        """Distance (m) from ``pose`` to the path's end along the path, from the reached point."""
        seg = np.hypot(*np.diff(path[self._index :], axis=0).T).sum() if path.shape[0] > 1 else 0.0
        here = path[self._index]
        return float(seg) + math.hypot(here[0] - pose.x, here[1] - pose.y)

    def _advance(self, local: FloatArray) -> None:
        """Move the reached index to the nearest path point within a window ahead."""
        window = local[self._index : self._index + 60]
        self._index += int(np.argmin(np.hypot(window[:, 0], window[:, 1])))

    def _lookahead(self, local: FloatArray, distance: float) -> FloatArray:
        ahead = local[self._index :]
        far = np.flatnonzero(np.hypot(ahead[:, 0], ahead[:, 1]) >= distance)
        target: FloatArray = ahead[int(far[0])] if far.size else ahead[-1]
        return target

    def _can_turn(self, obstacles: FloatArray, angle: float) -> bool:
        """Whether turning in place all the way by ``angle`` is clear."""
        want = math.copysign(abs(angle) + _ANGLE_STEP, angle)
        free = self.checker.free_rotation(obstacles, want, self.padding, _ANGLE_STEP)
        return free >= abs(angle)

    def _reposition(self, obstacles: FloatArray, angles: tuple[float, float]) -> float:
        """The shortest straight move (m, + forward, - back; 0 if none) after which one of the
        turns ``angles`` is clear: room to turn when the robot is wedged in a narrow spot."""
        reach = {
            sign: self.checker.free_arc(obstacles, 0.0, sign * _REPOSITION, 0.0, _ARC_STEP)
            for sign in (1.0, -1.0)
        }
        for step in np.arange(0.1, _REPOSITION + 1e-9, 0.1):
            for sign in (1.0, -1.0):
                if reach[sign] < step:
                    continue
                moved = obstacles - np.array([sign * step, 0.0])
                if any(self._can_turn(moved, a) for a in angles):
                    return float(sign * step)
        return 0.0

    def rotate(
        self, error: float, obstacles: FloatArray, target: FloatArray | None = None
    ) -> Control:
        """Turn in place to cancel a heading ``error`` (rad): the short way if the swept footprint
        is clear, else the long way; else reverse towards a ``target`` behind the robot (robot
        frame), else first move straight to where a turn is clear."""
        cfg = self.config
        long_way = error - math.copysign(2.0 * math.pi, error)
        # Keep turning the way this turn began, so a turn the long way round does not dither.
        ways = (error, long_way)
        if self._turn_sign is not None and math.copysign(1.0, error) != self._turn_sign:
            ways = (long_way, error)
        for angle in ways:
            if self._can_turn(obstacles, angle):
                self._turn_sign = math.copysign(1.0, angle)
                # Decelerate into the target heading: w <= sqrt(2 * alpha * remaining angle).
                speed = min(cfg.max_angular, math.sqrt(cfg.angular_accel * abs(angle)))
                return Control(
                    Twist(0.0, math.copysign(max(speed, 0.15), angle)), ControlStatus.ROTATING
                )
        if target is not None and target[0] < 0.0:
            back = self._arc(target, obstacles, Twist(), math.inf, 0.0, reverse=True)
            if back.status is not ControlStatus.BLOCKED:
                return back
        move = self._reposition(obstacles, (error, long_way))
        if move == 0.0:
            return Control(Twist(), ControlStatus.BLOCKED)
        return Control(
            Twist(math.copysign(_REPOSITION_SPEED, move), 0.0), ControlStatus.MANOEUVRING
        )

    def _arc(
        self,
        target: FloatArray,
        obstacles: FloatArray,
        current: Twist,
        goal_gap: float,
        dt: float,
        *,
        reverse: bool = False,
    ) -> Control:
        """Drive the circular arc through ``target`` (robot frame) as fast as is safe, forwards
        or (``reverse``, slowly) backwards."""
        cfg = self.config
        dist2 = float(target[0] ** 2 + target[1] ** 2)
        curvature = 2.0 * float(target[1]) / dist2 if dist2 > 1e-9 else 0.0
        speed = _REVERSE_SPEED if reverse else cfg.max_linear
        if abs(curvature) * cfg.regulated_min_radius > 1.0:  # tighter than the minimum radius
            speed /= abs(curvature) * cfg.regulated_min_radius
        clearance = self.checker.clearance(obstacles)
        speed *= float(np.clip(clearance / cfg.slow_clearance, cfg.min_speed_fraction, 1.0))
        # Brake at half the acceleration limit: margin for latency and the sim's own ramp.
        brake = 0.5 * cfg.linear_accel
        speed = min(speed, max(math.sqrt(2.0 * brake * max(goal_gap, 0.0)), 0.1))
        horizon = speed**2 / (2.0 * brake) + cfg.collision_lookahead
        direction = -1.0 if reverse else 1.0
        free = self.checker.free_arc(
            obstacles, curvature, direction * horizon, self.padding, _ARC_STEP
        )
        speed = min(speed, math.sqrt(2.0 * brake * max(free - _ARC_STEP, 0.0)))
        if speed < _CREEP:
            # Too close for the padded footprint: creep on if a slightly padded footprint clears
            # the arc (the last centimetres to a goal near a wall, a tight doorway).
            bare = self.checker.free_arc(
                obstacles, curvature, direction * _CREEP_REACH, _CREEP_PADDING, 0.02
            )
            if bare < _CREEP_REACH - 0.02:
                return Control(Twist(), ControlStatus.BLOCKED)
            speed = 2.0 * _CREEP
        if reverse:
            return Control(Twist(-speed, -speed * curvature), ControlStatus.MANOEUVRING)
        # Ramp up (not down) at the acceleration limit so the arcs checked are the arcs driven.
        speed = min(speed, max(current.linear, 0.0) + cfg.linear_accel * max(dt, 0.05))
        angular = speed * curvature
        if abs(angular) > cfg.max_angular:
            angular = math.copysign(cfg.max_angular, angular)
            speed = abs(angular / curvature)
        return Control(Twist(speed, angular), ControlStatus.TRACKING)

    def compute(
        self,
        pose: Pose2D,
        path: FloatArray,
        obstacles: FloatArray,
        *,
        current: Twist,
        goal_gap: float,
        dt: float,
    ) -> Control:
        """The command that follows ``path`` (``(N, 2)``, map frame) from ``pose``.

        ``obstacles`` are robot-frame points, ``current`` the last command (for the lookahead and
        the ramp), ``goal_gap`` the distance (m) left to where the robot must stop, ``dt`` the
        time (s) since the last command. When the arc to the lookahead point is blocked (pure
        pursuit cuts corners), the arc to a nearer point on the path is tried.
        """
        cfg = self.config
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        dx, dy = path[:, 0] - pose.x, path[:, 1] - pose.y
        local = np.stack((c * dx + s * dy, -s * dx + c * dy), axis=1)
        self._advance(local)
        lookahead = float(
            np.clip(cfg.lookahead_time * abs(current.linear), cfg.min_lookahead, cfg.max_lookahead)
        )
        target = self._lookahead(local, lookahead)
        error = math.atan2(float(target[1]), float(target[0]))
        # Hysteresis: once turning in place, turn until well aligned.
        threshold = 0.4 * cfg.rotate_threshold if self._rotating else cfg.rotate_threshold
        if abs(error) > threshold and float(np.hypot(*target)) > 1e-3:
            self._rotating = True
            return self.rotate(error, obstacles, target)
        self._rotating = False
        self._turn_sign = None
        control = self._arc(target, obstacles, current, goal_gap, dt)
        if control.status is ControlStatus.BLOCKED:
            near = self._lookahead(local, _SHORT_LOOKAHEAD)
            if abs(math.atan2(float(near[1]), float(near[0]))) <= cfg.rotate_threshold:
                closer = self._arc(near, obstacles, current, goal_gap, dt)
                if closer.status is not ControlStatus.BLOCKED:
                    return closer
        return control


def heading_error(pose: Pose2D, yaw: float) -> float:
    """Signed angle (rad) to turn from ``pose`` to face ``yaw``."""
    return wrap_angle(yaw - pose.yaw)
