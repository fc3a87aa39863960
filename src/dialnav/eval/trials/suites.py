"""Trial suites: versioned, reproducible lists of trials (building, start, goal, person).

``make_trials("trials-office-test-v0")`` places 13 trials in each of three held-out test
buildings (39, like the paper's Table VII); ``trials-office-train-v0``,
``trials-office-train-rot-v0`` (four more training-family buildings, rotated as test floors are),
``trials-office-train-ragged-v0`` (rotated, speckled walls) and ``trials-office-train-lobby-v0``
(training-family buildings drawn with lobbies, wide halls and open offices) are the development
suites the executor and policies are tuned on, so the test suites stay measurements;
``trials-real-willow-dev-v0`` is the development suite for real geometry: other trials on the
Willow Garage map only, so that ``ut_gdc_floor2`` stays a held-out real building;
``trials-real-v0`` places trials on the real
map_server maps under ``maps_dir`` (the shared ``willow_garage`` and ``ut_gdc_floor2`` maps) and is
empty when they are absent. Starts lie on hallway centrelines facing along the hallway; goals
are a door on one side of a hallway, reached with 1–4 turns, the goal hallway being the one the
route's last turn enters (it is entered at that turn's junction; scoring measures to where the
hallway leaves it). Every draw
comes from a ``random.Random`` seeded by the suite id and building name. Bump the suffix when the
placement, the person draw or the worlds change.
"""

from __future__ import annotations

import hashlib
import math
import random
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.data.dialogue.names import destination as destination_name
from dialnav.errors import ConfigError, DialnavError
from dialnav.eval.trials.person import HELD_OUT_SPEAKERS, PersonSpec, flippable
from dialnav.plan import Plan
from dialnav.types import FloatArray, Pose2D
from dialnav.world import (
    SUITES,
    HallwayGraph,
    World,
    execute_plan,
    extract_topology,
    load_map,
    make_world,
    route_plan,
    sample_goal,
    sample_start,
)
from dialnav.world.variants import rotated, speckled

__all__ = [
    "DEFAULT_MAPS_DIR",
    "REAL_MAPS",
    "TRIAL_SUITES",
    "PlacementConfig",
    "TrialSpec",
    "TrialSuite",
    "WorldRef",
    "get_suite",
    "make_trials",
    "place_trials",
    "trial_suite_ids",
]

# Where real maps are looked for when the caller names no folder (relative to the working
# directory: the repository root, with the shared data beside it as ../shared).
DEFAULT_MAPS_DIR = Path("../shared/maps")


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


@dataclass(frozen=True, slots=True)
class PlacementConfig:
    """How trials are placed in a building and who gives the directions."""

    trials: int = 13  # per building
    turns: tuple[int, int] = (1, 4)  # turns on the route (passes don't count), inclusive
    start_margin_m: float = 1.5  # starts this far past the junctions at either end of a hallway
    goal_margin_m: float = 1.0  # and goals this far
    robot_clearance_m: float = 0.65  # free space around start and goal (Husky half-diagonal)
    yaw_jitter_deg: float = 10.0  # start heading off the hallway direction, uniform ±
    knows: tuple[float, float, float] = (0.5, 0.25, 0.25)  # P(all, no-start, stops-early)
    mistakes: int = 1  # trials per building whose person has one turn the wrong way round
    speech: bool = False  # replies go through the corpus's ASR noise channel
    attempts: int = 400  # draws per trial before giving up on its turn count

    def __post_init__(self) -> None:
        lo, hi = self.turns
        if not 0 <= lo <= hi:
            raise ConfigError(f"turns must be (low, high) with 0 <= low <= high, got {self.turns}")
        if self.trials < 1:
            raise ConfigError(f"trials must be >= 1, got {self.trials}")
        if abs(sum(self.knows) - 1.0) > 1e-6 or min(self.knows) < 0:
            raise ConfigError(f"knows must be three probabilities summing to 1, got {self.knows}")


@dataclass(frozen=True, slots=True)
class TrialSuite:
    """A named list of buildings and how trials are placed in them."""

    id: str
    description: str
    worlds: Callable[[Path], tuple[WorldRef, ...]]  # maps folder → buildings (may be empty)
    placement: PlacementConfig = field(default_factory=PlacementConfig)


def _office_test(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(WorldRef("office-test-v0", i) for i in range(3))


def _office_train(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(WorldRef("office-train-v0", i) for i in range(4))


# Rotations of the second development suite's buildings, degrees (the test family's are ±30°).
_DEV_ROTATIONS = (17.0, -28.0, 24.0, -12.0)


def _office_train_rotated(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(
        WorldRef("office-train-v0", 4 + i, rotate_deg=deg) for i, deg in enumerate(_DEV_ROTATIONS)
    )


# The shared real maps, relative to the maps folder (those present make up trials-real-v0).
REAL_MAPS = ("willow_garage/willow.yaml", "ut_gdc_floor2/gdc2.yaml")


# Buildings 8-11 of the training family, rotated and with ragged walls: the development suite
# for irregular floors (the real maps' speckled walls), tuned on instead of the held-out maps.
_RAGGED_ROTATIONS = (-21.0, 9.0, 27.0, -6.0)
_RAGGED_SPECKLE = 0.3


def _office_train_ragged(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(
        WorldRef("office-train-v0", 8 + i, rotate_deg=deg, speckle=_RAGGED_SPECKLE)
        for i, deg in enumerate(_RAGGED_ROTATIONS)
    )


# Buildings 12-15 of the training family drawn with more and larger lobbies, the full width
# range of SPEC §5 and more open offices, rotated: the development suite for hubs (a hallway
# ending in a lobby whose exits need not line up, a door across a hallway's end with a room
# behind it), tuned on instead of the held-out floors.
_LOBBY_VARIANT: tuple[tuple[str, object], ...] = (
    ("lines", (3, 4)),  # lobbies sit on hubs (3-4 way nodes): a 2 x 2 lattice has none
    ("lobbies", (2, 3)),
    ("lobby_size_m", (6.0, 9.0)),
    ("spacing_m", (11.0, 16.0)),
    ("hall_width_m", (1.5, 4.0)),
    ("door_open_prob", 0.5),
)
_LOBBY_ROTATIONS = (-14.0, 22.0, -26.0, 8.0)


def _office_train_lobby(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(
        WorldRef("office-train-v0", 12 + i, rotate_deg=deg, variant=_LOBBY_VARIANT)
        for i, deg in enumerate(_LOBBY_ROTATIONS)
    )


def _real(maps: Path) -> tuple[WorldRef, ...]:
    return tuple(WorldRef(map_path=str(maps / m)) for m in REAL_MAPS if (maps / m).is_file())


# The real building tuned on: trials-real-willow-dev-v0 places other trials there (its own
# seed), so real-map geometry is developed on while the other real map stays held out.
DEV_REAL_MAP = REAL_MAPS[0]


def _real_dev(maps: Path) -> tuple[WorldRef, ...]:
    return tuple(WorldRef(map_path=str(maps / m)) for m in (DEV_REAL_MAP,) if (maps / m).is_file())


TRIAL_SUITES: dict[str, TrialSuite] = {
    s.id: s
    for s in (
        TrialSuite(
            "trials-office-test-v0",
            "3 held-out office-test-v0 buildings x 13 trials (the paper's 39), 1-4 turns",
            _office_test,
        ),
        TrialSuite(
            "trials-office-train-v0",
            "development: 4 office-train-v0 buildings x 13 trials, 1-4 turns (tune here, not on"
            " the test suites)",
            _office_train,
        ),
        TrialSuite(
            "trials-office-train-rot-v0",
            "development: 4 more office-train-v0 buildings (4-7) rotated 12-28 degrees x 13 trials",
            _office_train_rotated,
        ),
        TrialSuite(
            "trials-office-train-ragged-v0",
            "development: office-train-v0 buildings 8-11 rotated 6-27 degrees, walls speckled"
            " (30% of wall-side cells, two passes) x 13 trials",
            _office_train_ragged,
        ),
        TrialSuite(
            "trials-office-train-lobby-v0",
            "development: office-train-v0 buildings 12-15 (3-4 lines) with 2-3 lobbies of 6-9 m,"
            " halls 1.5-4 m, half the offices open, rotated 8-26 degrees x 13 trials",
            _office_train_lobby,
        ),
        TrialSuite(
            "trials-real-v0",
            "13 trials on each real map present (Willow Garage, UT GDC floor 2), 1-4 turns",
            _real,
        ),
        TrialSuite(
            "trials-real-willow-dev-v0",
            "development: 26 trials on the Willow Garage real map only (other starts, goals and"
            " persons than trials-real-v0's), 1-4 turns; UT GDC floor 2 stays held out",
            _real_dev,
            PlacementConfig(trials=26, mistakes=2),
        ),
    )
}


def trial_suite_ids() -> tuple[str, ...]:
    """The registered trial suite ids, sorted."""
    return tuple(sorted(TRIAL_SUITES))


def get_suite(suite_id: str) -> TrialSuite:
    """The suite ``suite_id`` (a :class:`ConfigError` naming the known ones otherwise)."""
    try:
        return TRIAL_SUITES[suite_id]
    except KeyError:
        raise ConfigError(
            f"unknown trial suite {suite_id!r}; known suites: {', '.join(trial_suite_ids())}"
        ) from None


def make_trials(suite_id: str, maps_dir: Path = DEFAULT_MAPS_DIR) -> tuple[TrialSpec, ...]:
    """Every trial of suite ``suite_id``, in order (deterministic)."""
    suite = get_suite(suite_id)
    out: list[TrialSpec] = []
    for ref in suite.worlds(Path(maps_dir)):
        world = ref.load()
        graph = extract_topology(world)
        rng = random.Random(f"{suite.id}/{world.name}")
        out.extend(place_trials(world, graph, ref, rng, suite.placement, prefix=suite.id))
    return tuple(out)


# -- placement ----------------------------------------------------------------------------------
def _clearance(world: World) -> FloatArray:
    ndimage = require("scipy.ndimage", "sim")
    dist: FloatArray = ndimage.distance_transform_edt(world.free_mask()) * world.resolution
    return dist


def _clear_at(world: World, clearance: FloatArray, x: float, y: float, need: float) -> bool:
    row, col = world.grid.world_to_cell(x, y)
    return world.grid.contains(row, col) and float(clearance[row, col]) >= need


def _count_turns(plan: Plan) -> int:
    return sum(1 for step in plan.segments[0].steps if step[-1] != "forward")


def place_trials(
    world: World,
    graph: HallwayGraph,
    ref: WorldRef,
    rng: random.Random,
    config: PlacementConfig,
    *,
    prefix: str = "trial",
) -> list[TrialSpec]:
    """``config.trials`` trials in ``world``; turn counts cycle through ``config.turns``.

    A trial whose turn count cannot be met in ``config.attempts`` draws takes any route within
    ``config.turns`` found on the way; one for which none is found is left out. A building with
    no hallway long enough to start in raises :class:`~dialnav.errors.NavigationError`.
    """
    clearance = _clearance(world)
    need = config.robot_clearance_m
    lo, hi = config.turns
    out: list[TrialSpec] = []
    used: set[tuple[int, int]] = set()
    wrong = set(rng.sample(range(config.trials), min(config.mistakes, config.trials)))
    gen = np.random.default_rng(rng.randrange(2**63))
    jitter = math.radians(config.yaw_jitter_deg)
    for n in range(config.trials):
        want = lo + n % (hi - lo + 1)
        best: tuple[Pose2D, tuple[float, float], Plan, int, int] | None = None
        for attempt in range(config.attempts):
            start = sample_start(graph, gen, config.start_margin_m, jitter)
            goal = sample_goal(graph, gen, config.goal_margin_m)
            edges = (graph.project(start.x, start.y).edge, graph.project(*goal).edge)
            if edges[0] == edges[1] or edges in used:
                continue
            if not (_clear_at(world, clearance, start.x, start.y, need) and world.is_free(*goal)):
                continue
            try:
                plan = route_plan(graph, start, goal, minimal=True)
                outcome = execute_plan(graph, start, plan)
            except DialnavError:  # a route the plan language cannot describe is not drawn
                continue
            turns = _count_turns(plan)
            if not (outcome.ok and outcome.edge == edges[1] and lo <= turns <= hi):
                continue
            if turns == want or (best is None and attempt >= config.attempts // 2):
                best = (start, goal, plan, edges[1], edges[0])
                if turns == want:
                    break
        if best is None:
            continue
        start, goal, plan, goal_edge, start_edge = best
        used.add((start_edge, goal_edge))
        entry = execute_plan(graph, start, plan).entry
        person = _draw_person(rng, plan, config, n, mistaken=n in wrong)
        out.append(
            TrialSpec(
                id=f"{prefix}/{world.name}/{n:02d}",
                building=world.name,
                world=ref,
                start=start,
                goal=goal,
                destination=destination_name(rng),
                person=person,
                true_plan=plan,
                turns=_count_turns(plan),
                goal_edge=goal_edge,
                goal_entry=(float(entry[0]), float(entry[1])),
            )
        )
    return out


def _draw_person(
    rng: random.Random, plan: Plan, config: PlacementConfig, n: int, *, mistaken: bool
) -> PersonSpec:
    speaker = HELD_OUT_SPEAKERS[
        (n + rng.randrange(len(HELD_OUT_SPEAKERS))) % len(HELD_OUT_SPEAKERS)
    ]
    x = rng.random()
    steps = plan.segments[0].steps
    knows = (
        "all" if x < config.knows[0] else "no-start" if x < sum(config.knows[:2]) else "stops-early"
    )
    if knows == "no-start" and (not steps or steps[0][-1] == "forward"):
        knows = "stops-early"  # "I don't know which way you're facing, but …" names a turn
    turns = _count_turns(plan)
    stop_after = rng.randint(0, max(0, turns - 1))
    # A wrong turn: one turn's direction the other way round (not the goal's side).
    options = [i for i in flippable(plan) if plan.tokens[i] in ("left", "right")]
    mistake = rng.choice(options) if options and mistaken else None
    return PersonSpec(
        speaker=speaker,
        seed=rng.randrange(2**31),
        knows=knows,
        stop_after=stop_after,
        mistake=mistake,
        speech=config.speech,
    )
