"""Trial suites: versioned, reproducible lists of trials (building, start, goal, person).

``make_trials("trials-office-test-v0")`` places 13 trials in each of three held-out test
buildings (39, like the paper's Table VII); ``trials-office-train-v0``,
``trials-office-train-rot-v0`` (four more training-family buildings, rotated as test floors are),
``trials-office-train-ragged-v0`` (rotated, speckled walls) and ``trials-office-train-lobby-v0``
(training-family buildings drawn with lobbies, wide halls and open offices) are the development
suites the executor and policies are tuned on, so the test suites stay measurements;
``trials-office-train-many-v0`` (12 more, rotated up to ±30°: 156 trials) is the large one, where
two policies a few trials apart can be told apart;
``trials-real-willow-dev-v0`` is the development suite for real geometry: other trials on the
Willow Garage map only, so that ``ut_gdc_floor2`` stays a held-out real building;
``trials-real-v0`` places trials on the real
map_server maps under ``maps_dir`` (the shared ``willow_garage`` and ``ut_gdc_floor2`` maps) and is
empty when they are absent. Trials are placed by :func:`~dialnav.eval.trials.placement.place_trials`
(see :mod:`~dialnav.eval.trials.placement`), every draw from a ``random.Random`` seeded by the
suite id and building name. Bump the suffix when the placement, the person draw or the worlds
change.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from dialnav.errors import ConfigError
from dialnav.eval.trials.placement import PlacementConfig, place_trials
from dialnav.eval.trials.spec import TrialSpec, WorldRef
from dialnav.world import extract_topology

__all__ = [
    "DEFAULT_MAPS_DIR",
    "REAL_MAPS",
    "TRIAL_SUITES",
    "TrialSuite",
    "get_suite",
    "make_trials",
    "trial_suite_ids",
]

# Where real maps are looked for when the caller names no folder (relative to the working
# directory: the repository root, with the shared data beside it as ../shared).
DEFAULT_MAPS_DIR = Path("../shared/maps")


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


# Buildings 16-27 of the training family, rotated across the test family's ±30°: the large
# development suite (156 trials), where two policies' difference of a few trials means something.
_MANY_ROTATIONS = (-30.0, -25.0, -19.0, -14.0, -8.0, -3.0, 3.0, 8.0, 14.0, 19.0, 25.0, 30.0)


def _office_train_many(_maps: Path) -> tuple[WorldRef, ...]:
    return tuple(
        WorldRef("office-train-v0", 16 + i, rotate_deg=deg) for i, deg in enumerate(_MANY_ROTATIONS)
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
            "trials-office-train-many-v0",
            "development: 12 more office-train-v0 buildings (16-27) rotated -30 to 30 degrees"
            " x 13 trials (156: a difference of a few trials is visible)",
            _office_train_many,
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
