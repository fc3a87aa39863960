"""What one trial is: where its building comes from (:class:`WorldRef`) and the trial itself
(:class:`TrialSpec`: building, start, goal, the person who knows the way), both JSON-ready.

Suites (:mod:`~dialnav.eval.trials.suites`) list buildings as ``WorldRef``s; placement
(:mod:`~dialnav.eval.trials.placement`) draws the ``TrialSpec``s in them.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace
from typing import Any

from dialnav.errors import ConfigError
from dialnav.eval.trials.person import PersonSpec
from dialnav.plan import Plan
from dialnav.types import Pose2D
from dialnav.world import SUITES, World, load_map, make_world
from dialnav.world.variants import rotated, speckled

__all__ = ["TrialSpec", "WorldRef"]


@dataclass(frozen=True, slots=True)
class WorldRef:
    """Where a trial's building comes from: building ``index`` of generated ``suite``, or the
    map_server YAML at ``map_path``; turned ``rotate_deg`` degrees counter-clockwise (so a
    development suite can have rotated floors like the test family's without using its
    buildings); with ``speckle`` > 0 that fraction of the free cells along the walls becomes
    occupied, twice over (bumps up to two cells deep), so walls are as ragged as a real map's.
    ``variant`` overrides fields of the suite's :class:`~dialnav.world.BuildingConfig` (same
    family seeds, other geometry: e.g. more lobbies), as ``(field, value)`` pairs."""

    suite: str | None = None
    index: int = 0
    map_path: str | None = None
    rotate_deg: float = 0.0
    speckle: float = 0.0
    variant: tuple[tuple[str, object], ...] = ()

    def load(self) -> World:
        """The building (generated or read from disk)."""
        if self.map_path is not None:
            world = load_map(self.map_path)
        elif self.suite is None:
            raise ConfigError("a WorldRef needs a suite id or a map path")
        elif self.variant:
            world = _variant(self.suite, self.index, self.variant)
        else:
            world = make_world(self.suite, self.index)
        if self.rotate_deg != 0.0:
            world = rotated(world, self.rotate_deg)
        return world if self.speckle == 0.0 else speckled(world, self.speckle)

    def to_json(self) -> dict[str, object]:
        """JSON-ready fields."""
        out: dict[str, object] = {"suite": self.suite, "index": self.index}
        out["map_path"] = self.map_path
        if self.rotate_deg:
            out["rotate_deg"] = self.rotate_deg
        if self.speckle:
            out["speckle"] = self.speckle
        if self.variant:
            out["variant"] = {k: list(v) if isinstance(v, tuple) else v for k, v in self.variant}
        return out


def _variant(suite_id: str, index: int, fields: tuple[tuple[str, object], ...]) -> World:
    """Building ``index`` of generated suite ``suite_id`` drawn with some of its generator's
    fields replaced (the same family seed, so still that family's building, not another's)."""
    if suite_id not in SUITES:
        make_world(suite_id, index)  # raises the registry's error naming the known suites
    suite = SUITES[suite_id]
    overrides: dict[str, Any] = dict(fields)  # BuildingConfig checks the values itself
    try:
        config = replace(suite.config, **overrides)
    except TypeError as err:
        raise ConfigError(f"bad generator override {dict(fields)} for {suite_id}: {err}") from err
    world = replace(suite, config=config).world(index)
    tag = hashlib.sha1(repr(fields).encode()).hexdigest()[:6]  # names the variant, stably
    return replace(world, name=f"{world.name}-var{tag}", meta={**world.meta, "variant": tag})


@dataclass(frozen=True, slots=True)
class TrialSpec:
    """One trial: a building, a start pose, a goal place, and the person who knows the way.

    ``true_plan`` is the route as the person knows it; ``goal_edge`` the hallway the goal is
    in (an edge of the building's hallway graph) and ``goal_entry`` where the route enters it
    (metres, map frame): navigation error is measured to there.
    """

    id: str
    building: str
    world: WorldRef
    start: Pose2D
    goal: tuple[float, float]
    destination: str
    person: PersonSpec
    true_plan: Plan
    turns: int
    goal_edge: int
    goal_entry: tuple[float, float]

    def to_json(self) -> dict[str, object]:
        """JSON-ready fields."""
        return {
            "id": self.id,
            "building": self.building,
            "world": self.world.to_json(),
            "start": list(self.start.as_tuple()),
            "goal": list(self.goal),
            "destination": self.destination,
            "person": self.person.to_json(),
            "true_plan": self.true_plan.to_json(),
            "turns": self.turns,
            "goal_edge": self.goal_edge,
            "goal_entry": list(self.goal_entry),
        }
