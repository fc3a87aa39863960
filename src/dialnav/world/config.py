"""``BuildingConfig``: the parameters of one family of generated office floors.

Ranges are ``(low, high)`` and sampled uniformly per building (integers inclusive). The defaults
make a mid-sized office floor; the registered suites (:mod:`dialnav.world.suites`) override them.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from dialnav.errors import ConfigError

__all__ = ["BuildingConfig"]

Range = tuple[float, float]


@dataclass(frozen=True, slots=True)
class BuildingConfig:
    """How to draw a grid-like office floor: hallway lattice, rooms, lobbies, alcoves, clutter."""

    resolution: float = 0.05  # metres per cell
    max_size_m: float = 60.0  # the floor (before rotation) fits in max_size_m × max_size_m
    lines: tuple[int, int] = (2, 4)  # hallway lines per axis (a lattice of lines × lines nodes)
    spacing_m: Range = (9.0, 14.0)  # distance between parallel hallway lines
    hall_width_m: Range = (1.6, 3.0)  # width of one hallway line
    keep_fraction: float = 0.75  # share of lattice segments kept (the floor stays connected)
    stubs: tuple[int, int] = (1, 3)  # dead-end hallways sticking out of the lattice
    stub_length_m: Range = (3.0, 6.0)  # beyond the junction (or lobby) it leaves
    lobbies: tuple[int, int] = (0, 1)  # open areas centred on lattice nodes
    lobby_size_m: Range = (5.0, 8.0)
    alcoves_per_m: float = 0.03  # recesses in hallway walls, per metre of hallway
    alcove_width_m: Range = (1.5, 2.5)
    alcove_depth_m: Range = (0.6, 1.2)
    room_depth_m: Range = (3.0, 5.0)  # offices lining the hallways
    room_width_m: Range = (3.0, 5.0)
    door_width_m: Range = (0.75, 0.85)  # narrow enough that topology drops the rooms behind
    door_open_prob: float = 0.3  # an open office is free inside (LiDAR sees into it)
    clutter_per_m: float = 0.05  # fountains, bins, chairs against hallway walls, per metre
    min_passage_m: float = 1.1  # clutter always leaves this much hallway width free
    wall_m: float = 0.15  # wall thickness
    max_rotation_deg: float = 0.0  # the whole floor is rotated by an angle in ±this

    def __post_init__(self) -> None:
        for name, value in asdict(self).items():
            if isinstance(value, tuple):
                lo, hi = value
                if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
                    raise ConfigError(f"{name} must be a range (low, high) with 0 <= low <= high")
            elif not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
                raise ConfigError(f"{name} must be a finite non-negative number, got {value!r}")
        if self.resolution <= 0:
            raise ConfigError(f"resolution must be > 0 m, got {self.resolution}")
        if self.lines[0] < 2:
            raise ConfigError(f"lines must start at >= 2 hallway lines per axis, got {self.lines}")
        if not 0 < self.keep_fraction <= 1:
            raise ConfigError(f"keep_fraction must be in (0, 1], got {self.keep_fraction}")
        if not 0 <= self.door_open_prob <= 1:
            raise ConfigError(f"door_open_prob must be in [0, 1], got {self.door_open_prob}")
        if self.hall_width_m[0] < self.min_passage_m:
            raise ConfigError(
                f"hall_width_m {self.hall_width_m} must start at >= min_passage_m "
                f"({self.min_passage_m} m)"
            )

    def to_dict(self) -> dict[str, object]:
        """JSON-ready parameters (tuples as lists), stored in a world's ``meta``."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}
