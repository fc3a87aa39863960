"""Typed configuration of the online SLAM (occupancy mapping + correlative scan matching)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from dialnav.errors import ConfigError

__all__ = ["SlamConfig"]


@dataclass(frozen=True, slots=True)
class SlamConfig:
    """Defaults suit a 360-beam, 25 m LiDAR at 10 Hz on an indoor robot at ~1 m/s."""

    resolution: float = 0.05  # m per map cell
    scan_matching: bool = True  # False: map with raw odometry (to measure what matching buys)
    # Log-odds occupancy update (each cell changes at most once per scan; hits win).
    hit_logodds: float = 0.85  # added where a beam ends (p = 0.70)
    miss_logodds: float = -0.4  # added to cells a beam passes through (p = 0.40)
    min_logodds: float = -2.0  # clamp, keeps the map able to change its mind
    max_logodds: float = 3.5
    occupied_logodds: float = 0.5  # above this a cell counts as a wall for matching
    # Motion filter: a scan is written into the map only once the robot has moved this far,
    # turned this much or waited this long since the last one written (every scan is matched).
    insert_distance: float = 0.15  # m
    insert_angle: float = math.radians(2.0)  # rad
    insert_interval: float = 1.0  # s
    free_range: float = 25.0  # m cleared along beams that returned nothing (inf)
    grow_chunk: float = 10.0  # m, the map grows by whole chunks as the robot explores
    # Likelihood field the scans are matched against.
    field_sigma: float = 0.1  # m, std of the Gaussian around each wall cell
    # Coarse-to-fine correlative search around the odometry prediction, then Newton ascent.
    search_linear: float = 0.2  # m, half-width of the translation window
    search_angular: float = math.radians(3.0)  # rad, half-width of the rotation window
    coarse_linear_step: float = 0.1  # m
    coarse_angular_step: float = math.radians(1.0)  # rad
    fine_angular_step: float = math.radians(0.25)  # rad (the fine translation step is one cell)
    match_range: float = 25.0  # m: returns beyond this are not matched
    match_points: int = 180  # at most this many returns (evenly spread) are matched per scan
    refine_iterations: int = 20  # damped Newton steps on the bicubic field
    # Trust in the odometry increment while refining, as score lost per point and cell² (or
    # rad²) away from it. Odometry over 0.1 s is good to millimetres, and it alone decides
    # directions the scan cannot (along a featureless hallway); its heading drifts
    # systematically, while walls pin the heading down well, so yaw gets little weight.
    odometry_weight: float = 0.03
    odometry_yaw_weight: float = 0.0
    min_score: float = 0.25  # mean field value below which a match is not trusted
    min_map_cells: int = 50  # occupied cells needed before matching is attempted

    def __post_init__(self) -> None:
        positive = {
            "resolution": self.resolution,
            "hit_logodds": self.hit_logodds,
            "max_logodds": self.max_logodds,
            "free_range": self.free_range,
            "grow_chunk": self.grow_chunk,
            "field_sigma": self.field_sigma,
            "match_range": self.match_range,
            "coarse_linear_step": self.coarse_linear_step,
            "coarse_angular_step": self.coarse_angular_step,
            "fine_angular_step": self.fine_angular_step,
        }
        for name, value in positive.items():
            if not (math.isfinite(value) and value > 0):
                raise ConfigError(f"SlamConfig.{name} must be a finite number > 0, got {value!r}")
        if not (self.min_logodds < 0 and self.miss_logodds < 0):
            raise ConfigError(
                "SlamConfig.min_logodds and miss_logodds must be < 0, got "
                f"{self.min_logodds!r} and {self.miss_logodds!r}"
            )
        if not 0 <= self.occupied_logodds < self.max_logodds:
            raise ConfigError(
                f"SlamConfig.occupied_logodds must be in [0, max_logodds), got "
                f"{self.occupied_logodds!r}"
            )
        if self.insert_distance < 0 or self.insert_angle < 0 or self.insert_interval < 0:
            raise ConfigError(
                "SlamConfig insert_distance, insert_angle and insert_interval must be >= 0, got "
                f"{self.insert_distance!r}, {self.insert_angle!r}, {self.insert_interval!r}"
            )
        for name in ("odometry_weight", "odometry_yaw_weight"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ConfigError(f"SlamConfig.{name} must be a finite number >= 0, got {value!r}")
        if self.match_points < 10:
            raise ConfigError(f"SlamConfig.match_points must be >= 10, got {self.match_points!r}")
        if self.search_linear < 0 or self.search_angular < 0 or self.refine_iterations < 0:
            raise ConfigError(
                "SlamConfig search windows and refine_iterations must be >= 0, got "
                f"{self.search_linear!r}, {self.search_angular!r}, {self.refine_iterations!r}"
            )
