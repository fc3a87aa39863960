"""Recovery behaviours for a stuck robot (Nav2's clear / spin / back up), stepped by the navigator.

Each behaviour is a small state machine made with :func:`start_recovery` from its name in
:data:`RECOVERIES`; ``step`` returns the next command, or ``None`` once the behaviour is over
(done, impossible because the swept footprint would collide, or past its deadline). Recoveries are
escape manoeuvres, so they check the unpadded footprint. The navigator replans after each one.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Protocol

from dialnav.errors import ConfigError
from dialnav.navigation.collision import FootprintChecker
from dialnav.navigation.config import RecoveryConfig
from dialnav.types import FloatArray, Pose2D, Twist, wrap_angle

__all__ = ["RECOVERIES", "Recovery", "start_recovery"]

_SPIN_SPEED = 0.6  # rad/s
_STEP = 0.05  # m and rad resolution of the swept-footprint checks


class Recovery(Protocol):
    """One recovery behaviour in progress."""

    name: str

    def step(self, pose: Pose2D, obstacles: FloatArray, t: float) -> Twist | None:
        """The next command, or ``None`` when the behaviour has ended."""
        ...


class _Clear:
    """Drop the current path: the navigator replans from scratch on the latest map."""

    name = "clear"

    def step(self, pose: Pose2D, obstacles: FloatArray, t: float) -> Twist | None:  # noqa: ARG002
        return None


class _Spin:
    """Rotate in place by ``spin_angle``, towards the side with more room, to look around."""

    name = "spin"

    def __init__(self, checker: FootprintChecker, config: RecoveryConfig, deadline: float) -> None:
        self.checker, self.config, self.deadline = checker, config, deadline
        self.target: float | None = None
        self.direction = 1.0

    def step(self, pose: Pose2D, obstacles: FloatArray, t: float) -> Twist | None:
        if t >= self.deadline:
            return None
        if self.target is None:
            left = self.checker.free_rotation(obstacles, self.config.spin_angle, 0.0, _STEP)
            right = self.checker.free_rotation(obstacles, -self.config.spin_angle, 0.0, _STEP)
            self.direction = 1.0 if left >= right else -1.0
            self.target = wrap_angle(pose.yaw + self.direction * self.config.spin_angle)
        remaining = wrap_angle(self.target - pose.yaw) * self.direction
        if remaining < 0.05:
            return None
        free = self.checker.free_rotation(obstacles, self.direction * 0.3, 0.0, _STEP)
        if free < 0.2:
            return None
        speed = min(_SPIN_SPEED, max(0.15, math.sqrt(remaining)))
        return Twist(0.0, self.direction * speed)


class _BackUp:
    """Reverse straight by ``backup_distance`` at ``backup_speed``, if the way back is clear."""

    name = "backup"

    def __init__(self, checker: FootprintChecker, config: RecoveryConfig, deadline: float) -> None:
        self.checker, self.config, self.deadline = checker, config, deadline
        self.start: Pose2D | None = None

    def step(self, pose: Pose2D, obstacles: FloatArray, t: float) -> Twist | None:
        if t >= self.deadline:
            return None
        if self.start is None:
            self.start = pose
        if pose.distance_to(self.start) >= self.config.backup_distance:
            return None
        free = self.checker.free_arc(obstacles, 0.0, -0.2, 0.0, _STEP)
        if free < 0.15:
            return None
        return Twist(-self.config.backup_speed, 0.0)


Factory = Callable[[FootprintChecker, RecoveryConfig, float], Recovery]

# Every recovery behaviour by name; RecoveryConfig.behaviours cycles through these.
RECOVERIES: dict[str, Factory] = {
    "clear": lambda *_: _Clear(),
    "spin": _Spin,
    "backup": _BackUp,
}


def start_recovery(
    name: str, checker: FootprintChecker, config: RecoveryConfig, now: float
) -> Recovery:
    """A fresh ``name`` behaviour with its deadline ``recovery_timeout`` after ``now``."""
    if name not in RECOVERIES:
        raise ConfigError(f"unknown recovery {name!r}; have: {', '.join(sorted(RECOVERIES))}")
    return RECOVERIES[name](checker, config, now + config.recovery_timeout)
