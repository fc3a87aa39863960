"""Versioned suites of generated buildings: ``make_world("office-test-v0", 7)``.

Each suite is a family: a :class:`BuildingConfig` and a family key that seeds every building of
the suite (``SeedSequence([key, index])``), so two suites never share a building and the same id
and index always give the identical grid. Bump the suffix (``-v1``) whenever a suite's output
changes.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from dialnav.errors import ConfigError
from dialnav.world.config import BuildingConfig
from dialnav.world.generator import generate_building
from dialnav.world.world import World

__all__ = ["SUITES", "Suite", "make_world", "suite_ids"]

# Buildings per suite that callers should treat as the suite (indices beyond still generate).
DEFAULT_SIZE = 1000


@dataclass(frozen=True, slots=True)
class Suite:
    """A family of buildings: ``config`` for the generator, ``key`` for the seeds."""

    id: str
    config: BuildingConfig
    key: int  # family entropy; distinct per suite
    description: str
    size: int = DEFAULT_SIZE

    def world(self, index: int) -> World:
        """Building ``index`` of this suite."""
        if isinstance(index, bool) or not isinstance(index, int) or index < 0:
            raise ConfigError(f"building index must be an integer >= 0, got {index!r}")
        seq = np.random.SeedSequence([self.key, index])
        world = generate_building(self.config, seq, name=f"{self.id}-{index:04d}")
        return replace(world, meta={**world.meta, "suite": self.id, "index": index})


SUITES: dict[str, Suite] = {
    s.id: s
    for s in (
        Suite(
            "office-train-v0",
            BuildingConfig(
                lines=(2, 4),
                spacing_m=(9.0, 14.0),
                hall_width_m=(1.6, 3.0),
                keep_fraction=0.75,
                stubs=(1, 3),
                lobbies=(0, 1),
                alcoves_per_m=0.03,
                door_open_prob=0.35,
                clutter_per_m=0.05,
                max_rotation_deg=0.0,
            ),
            key=0x7241_1A1E,
            description="training floors: 2-4 axis-aligned hallway lines, widths 1.6-3.0 m",
        ),
        Suite(
            "office-test-v0",
            BuildingConfig(
                lines=(3, 5),
                spacing_m=(10.0, 16.0),
                hall_width_m=(1.5, 4.0),
                keep_fraction=0.65,
                stubs=(2, 4),
                lobbies=(1, 2),
                lobby_size_m=(6.0, 9.0),
                alcoves_per_m=0.05,
                room_width_m=(2.8, 6.0),
                door_open_prob=0.25,
                clutter_per_m=0.08,
                max_rotation_deg=30.0,
            ),
            key=0x7E57_0B1D,
            description="held-out test floors: 3-5 hallway lines, widths 1.5-4.0 m, rotated ±30°",
        ),
    )
}

if len({s.key for s in SUITES.values()}) != len(SUITES):
    raise RuntimeError("two suites share a family key; their buildings would coincide")


def suite_ids() -> tuple[str, ...]:
    """The registered suite ids, sorted."""
    return tuple(sorted(SUITES))


def make_world(suite_id: str, index: int) -> World:
    """Building ``index`` of suite ``suite_id`` (deterministic)."""
    try:
        suite = SUITES[suite_id]
    except KeyError:
        raise ConfigError(
            f"unknown suite {suite_id!r}; known suites: {', '.join(suite_ids())}"
        ) from None
    return suite.world(index)
