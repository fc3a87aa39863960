from __future__ import annotations

import random
from pathlib import Path

import pytest
from tests.eval.trials.conftest import Building

from dialnav.errors import ConfigError
from dialnav.eval.trials.person import HELD_OUT_SPEAKERS
from dialnav.eval.trials.placement import PlacementConfig, place_trials
from dialnav.eval.trials.spec import WorldRef
from dialnav.eval.trials.suites import TRIAL_SUITES, make_trials, trial_suite_ids
from dialnav.plan import Plan
from dialnav.world import execute_plan, extract_topology, make_world

MAPS = Path(__file__).resolve().parents[3] / "../shared/maps"


def place(b: Building, seed: str, **kw: object):
    config = PlacementConfig(**kw)  # type: ignore[arg-type]
    return place_trials(b.world, b.graph, WorldRef("tiny"), random.Random(seed), config)


def test_placement_is_deterministic(plus: Building):
    a, b = place(plus, "x", trials=6, turns=(1, 1)), place(plus, "x", trials=6, turns=(1, 1))
    assert [t.to_json() for t in a] == [t.to_json() for t in b]
    c = place(plus, "y", trials=6, turns=(1, 1))
    assert [t.to_json() for t in a] != [t.to_json() for t in c]


def test_placed_trials_are_consistent(plus: Building):
    trials = place(plus, "seed", trials=8, turns=(1, 1), mistakes=2)
    assert len(trials) == 8
    assert len({t.id for t in trials}) == 8
    assert sum(t.person.mistake is not None for t in trials) <= 2
    for t in trials:
        assert t.turns == 1
        assert t.person.speaker in HELD_OUT_SPEAKERS
        assert plus.world.is_free(t.start.x, t.start.y)
        assert plus.world.is_free(*t.goal)
        # The true plan leads into the goal hallway, entered where the last turn is made.
        outcome = execute_plan(plus.graph, t.start, t.true_plan)
        assert outcome.ok
        assert outcome.edge == t.goal_edge == plus.graph.project(*t.goal).edge
        assert outcome.entry == pytest.approx(t.goal_entry)
        assert Plan.parse(str(t.true_plan)).is_complete


def test_turn_counts_cycle_through_the_range(plus: Building):
    # A plus only has 1-turn routes: trials asking for more fall back to what exists.
    trials = place(plus, "z", trials=4, turns=(1, 4), attempts=60)
    assert {t.turns for t in trials} == {1}


def test_registry():
    assert trial_suite_ids() == (
        "trials-office-test-v0",
        "trials-office-train-lobby-v0",
        "trials-office-train-many-v0",
        "trials-office-train-ragged-v0",
        "trials-office-train-rot-v0",
        "trials-office-train-v0",
        "trials-real-v0",
        "trials-real-willow-dev-v0",
    )
    office = TRIAL_SUITES["trials-office-test-v0"]
    refs = office.worlds(Path("unused"))
    assert [r.to_json() for r in refs] == [
        {"suite": "office-test-v0", "index": i, "map_path": None} for i in range(3)
    ]
    assert office.placement.trials == 13
    dev = TRIAL_SUITES["trials-office-train-v0"].worlds(Path("unused"))
    assert [(r.suite, r.index) for r in dev] == [("office-train-v0", i) for i in range(4)]
    rotated = TRIAL_SUITES["trials-office-train-rot-v0"].worlds(Path("unused"))
    assert [(r.suite, r.index) for r in rotated] == [("office-train-v0", i) for i in range(4, 8)]
    assert all(10.0 <= abs(r.rotate_deg) <= 30.0 for r in rotated)
    many = TRIAL_SUITES["trials-office-train-many-v0"].worlds(Path("unused"))
    # Twelve more training-family buildings, none shared with another development suite.
    assert [(r.suite, r.index) for r in many] == [("office-train-v0", i) for i in range(16, 28)]
    assert max(abs(r.rotate_deg) for r in many) == 30.0
    with pytest.raises(ConfigError, match="trials-office-test-v0"):
        make_trials("trials-nowhere-v0")


def test_real_suite_is_empty_without_maps(tmp_path: Path):
    assert make_trials("trials-real-v0", tmp_path) == ()


def test_real_suite_finds_the_shared_maps():
    if not (MAPS / "willow_garage/willow.yaml").is_file():
        pytest.skip(f"real maps not present under {MAPS}")
    refs = TRIAL_SUITES["trials-real-v0"].worlds(MAPS)
    assert [Path(r.map_path or "").name for r in refs] == ["willow.yaml", "gdc2.yaml"]


def test_real_dev_suite_holds_only_willow_and_other_trials():
    # The development suite must not reach the held-out real building.
    refs = TRIAL_SUITES["trials-real-willow-dev-v0"].worlds(MAPS)
    assert all(Path(r.map_path or "").name == "willow.yaml" for r in refs)
    assert make_trials("trials-real-willow-dev-v0", Path("/nonexistent")) == ()
    if not (MAPS / "willow_garage/willow.yaml").is_file():
        pytest.skip(f"real maps not present under {MAPS}")
    dev = make_trials("trials-real-willow-dev-v0", MAPS)
    real = make_trials("trials-real-v0", MAPS)
    assert len(dev) == 26
    assert {t.building for t in dev} == {"willow"}
    assert not {(t.start, t.goal) for t in dev} & {(t.start, t.goal) for t in real}


@pytest.mark.parametrize("kwargs", [{"turns": (3, 1)}, {"trials": 0}, {"knows": (0.5, 0.5, 0.5)}])
def test_bad_placement_config(kwargs: dict[str, object]):
    with pytest.raises(ConfigError):
        PlacementConfig(**kwargs)  # type: ignore[arg-type]


def test_an_office_test_building_gets_13_trials_with_1_to_4_turns():
    world = make_world("office-test-v0", 0)
    graph = extract_topology(world)
    rng = random.Random(f"trials-office-test-v0/{world.name}")
    ref = WorldRef("office-test-v0", 0)
    trials = place_trials(world, graph, ref, rng, PlacementConfig(), prefix="trials-office-test-v0")
    assert len(trials) == 13
    assert {t.turns for t in trials} == {1, 2, 3, 4}
    assert sum(t.person.mistake is not None for t in trials) == 1
    assert {t.person.knows for t in trials} == {"all", "no-start", "stops-early"}
    assert trials[0].id == "trials-office-test-v0/office-test-v0-0000/00"


def test_a_rotated_world_turns_its_floor_and_junctions():
    plain, turned = WorldRef("office-train-v0", 4), WorldRef("office-train-v0", 4, rotate_deg=90.0)
    a, b = plain.load(), turned.load()
    assert b.name == f"{a.name}-rot+90"
    assert b.free_area_m2 == pytest.approx(a.free_area_m2, rel=0.01)
    # A quarter turn swaps the floor's width and height, and every junction stays on free space.
    assert b.size_m == pytest.approx(a.size_m[::-1], abs=0.1)
    assert len(b.junctions) == len(a.junctions)
    assert all(b.is_free(j.x, j.y) for j in b.junctions)
    assert turned.to_json()["rotate_deg"] == 90.0


def test_a_speckled_world_has_ragged_walls_and_the_same_hallways():
    plain, ragged = WorldRef("office-train-v0", 4), WorldRef("office-train-v0", 4, speckle=0.3)
    a, b = plain.load(), ragged.load()
    assert b.name == f"{a.name}-speckle0.3"
    grown = b.occupied_mask() & ~a.occupied_mask()
    assert grown.any()
    assert not (b.occupied_mask() < a.occupied_mask()).any()  # walls only grow
    assert b.free_area_m2 == pytest.approx(a.free_area_m2, rel=0.15)
    assert b.free_area_m2 < a.free_area_m2
    assert all(b.is_free(j.x, j.y) for j in b.junctions)
    assert ragged.load().grid.data.tobytes() == b.grid.data.tobytes()  # seeded by the name
    assert ragged.to_json()["speckle"] == 0.3
    with pytest.raises(ConfigError, match="speckle"):
        WorldRef("office-train-v0", 4, speckle=1.5).load()


def test_a_variant_world_is_its_family_drawn_with_other_geometry():
    lobby = (("lines", (3, 4)), ("lobbies", (2, 3)), ("lobby_size_m", (6.0, 9.0)))
    plain, variant = WorldRef("office-train-v0", 12), WorldRef("office-train-v0", 12, variant=lobby)
    a, b = plain.load(), variant.load()
    assert b.name.startswith(f"{a.name}-var")
    assert b.grid.data.tobytes() != a.grid.data.tobytes()
    assert b.meta["suite"] == "office-train-v0"
    assert b.meta["config"]["lobbies"] == [2, 3]  # type: ignore[index]
    assert variant.load().grid.data.tobytes() == b.grid.data.tobytes()  # deterministic
    assert variant.to_json()["variant"] == {
        "lines": [3, 4],
        "lobbies": [2, 3],
        "lobby_size_m": [6.0, 9.0],
    }
    with pytest.raises(ConfigError, match="lobbys"):
        WorldRef("office-train-v0", 12, variant=(("lobbys", (1, 1)),)).load()
    with pytest.raises(ConfigError, match="office-nowhere-v0"):
        WorldRef("office-nowhere-v0", 0, variant=lobby).load()


def test_the_lobby_development_suite_uses_training_buildings_only():
    refs = TRIAL_SUITES["trials-office-train-lobby-v0"].worlds(Path("unused"))
    assert [(r.suite, r.index) for r in refs] == [("office-train-v0", i) for i in range(12, 16)]
    assert all(dict(r.variant)["lobbies"] == (2, 3) for r in refs)
