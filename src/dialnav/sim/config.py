"""Typed configuration of the simulated robot, its wheel odometry and its LiDAR.

Defaults describe a Clearpath Husky A200 with a 360° 2D LiDAR (an RPLIDAR-S2-like sensor); each
works as it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from dialnav.errors import ConfigError

__all__ = ["LidarConfig", "OdometryConfig", "RobotConfig", "SimConfig"]


def _positive(owner: str, **values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value > 0):
            raise ConfigError(f"{owner}.{name} must be a finite number > 0, got {value!r}")


def _non_negative(owner: str, **values: float) -> None:
    for name, value in values.items():
        if not (math.isfinite(value) and value >= 0):
            raise ConfigError(f"{owner}.{name} must be a finite number >= 0, got {value!r}")


@dataclass(frozen=True, slots=True)
class RobotConfig:
    """Body and drive limits of a differential-drive (skid-steer) robot."""

    length: float = 0.99  # m, footprint along +x (Husky A200: 990 mm)
    width: float = 0.67  # m, footprint along +y (Husky A200: 670 mm)
    track_width: float = 0.555  # m, distance between left and right wheel centres
    max_linear: float = 1.0  # m/s, forward and backward
    max_angular: float = 2.0  # rad/s
    max_linear_accel: float = 3.0  # m/s², speed changes slower than this
    max_angular_accel: float = 6.0  # rad/s²

    def __post_init__(self) -> None:
        _positive(
            "RobotConfig",
            length=self.length,
            width=self.width,
            track_width=self.track_width,
            max_linear=self.max_linear,
            max_angular=self.max_angular,
            max_linear_accel=self.max_linear_accel,
            max_angular_accel=self.max_angular_accel,
        )


@dataclass(frozen=True, slots=True)
class OdometryConfig:
    """Wheel-odometry error model.

    Each wheel's measured travel is ``d * (1 + bias) + N(0, wheel_noise² · |d|)``: a per-robot
    calibration bias drawn once (``wheel_bias_std``), plus slip noise whose variance grows with
    the distance rolled. The odometry also integrates yaw with a track width that is off by a
    per-robot factor (``track_bias_std``), as skid-steer robots are. Set everything to 0 for
    perfect odometry.
    """

    wheel_noise: float = 0.005  # m^½: std of a wheel's travel error after rolling 1 m
    wheel_bias_std: float = 0.001  # std of the per-wheel scale error (0.1 %)
    track_bias_std: float = 0.01  # std of the effective track-width error (1 %)

    def __post_init__(self) -> None:
        _non_negative(
            "OdometryConfig",
            wheel_noise=self.wheel_noise,
            wheel_bias_std=self.wheel_bias_std,
            track_bias_std=self.track_bias_std,
        )


@dataclass(frozen=True, slots=True)
class LidarConfig:
    """A 360° planar LiDAR at the robot's origin, facing +x of the robot."""

    beams: int = 360  # rays per sweep, evenly spaced over 360°
    rate_hz: float = 10.0  # sweeps per second of simulated time
    range_min: float = 0.1  # m, closer returns read as nan (as drivers report them)
    range_max: float = 25.0  # m, farther surfaces read as inf
    range_noise: float = 0.01  # m, std of Gaussian range noise
    dropout: float = 0.005  # probability that a beam returns nan

    def __post_init__(self) -> None:
        if self.beams < 4:
            raise ConfigError(f"LidarConfig.beams must be >= 4, got {self.beams!r}")
        _positive("LidarConfig", rate_hz=self.rate_hz, range_max=self.range_max)
        _non_negative(
            "LidarConfig",
            range_min=self.range_min,
            range_noise=self.range_noise,
            dropout=self.dropout,
        )
        if self.range_min >= self.range_max or self.dropout > 1:
            raise ConfigError(
                "LidarConfig needs range_min < range_max and dropout <= 1, got "
                f"range_min={self.range_min}, range_max={self.range_max}, dropout={self.dropout}"
            )

    @property
    def angle_increment(self) -> float:
        """Radians between neighbouring beams."""
        return 2.0 * math.pi / self.beams


@dataclass(frozen=True, slots=True)
class SimConfig:
    """Everything a :class:`~dialnav.sim.Simulator` needs besides the world and the start."""

    robot: RobotConfig = field(default_factory=RobotConfig)
    odometry: OdometryConfig = field(default_factory=OdometryConfig)
    lidar: LidarConfig = field(default_factory=LidarConfig)
    max_substep: float = 0.02  # s, integration step; motion per substep stays below a cell

    def __post_init__(self) -> None:
        _positive("SimConfig", max_substep=self.max_substep)
