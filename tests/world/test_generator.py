from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from dialnav.errors import ConfigError
from dialnav.world import SUITES, BuildingConfig, generate_building, make_world, suite_ids

CASES = [(s, i) for s in ("office-train-v0", "office-test-v0") for i in range(4)]


@pytest.fixture(scope="module")
def worlds():
    return {case: make_world(*case) for case in CASES}


def test_registry_has_train_and_test_families():
    assert {"office-train-v0", "office-test-v0"} <= set(suite_ids())
    assert len({s.key for s in SUITES.values()}) == len(SUITES)


@pytest.mark.parametrize("case", CASES[:1] + CASES[4:5])
def test_same_id_and_index_give_identical_grid(case, worlds):
    again = make_world(*case)
    assert np.array_equal(again.grid.data, worlds[case].grid.data)
    assert again.junctions == worlds[case].junctions
    assert (again.meta["suite"], again.meta["index"]) == case
    assert again.meta["entropy"] == [SUITES[case[0]].key, case[1]]


def test_different_indices_and_families_differ(worlds):
    grids = [w.grid.data for w in worlds.values()]
    for i in range(len(grids)):
        for j in range(i + 1, len(grids)):
            assert grids[i].shape != grids[j].shape or not np.array_equal(grids[i], grids[j])


def test_unknown_suite_names_the_known_ones():
    with pytest.raises(ConfigError, match="office-test-v0"):
        make_world("office-nope-v9", 0)


@pytest.mark.parametrize("bad", [-1, 1.5, True])
def test_bad_index(bad):
    with pytest.raises(ConfigError, match="index"):
        make_world("office-train-v0", bad)


@pytest.mark.parametrize("case", CASES)
def test_grid_values_and_size(case, worlds):
    w = worlds[case]
    assert set(np.unique(w.grid.data)) <= {-1, 0, 100}
    assert w.resolution == 0.05
    side = 60.0 * 1.42  # a 60 m floor rotated by up to 45° still fits
    assert max(w.size_m) <= side
    assert 150.0 < w.free_area_m2 < 3600.0


@pytest.mark.parametrize("case", CASES)
def test_free_space_is_walled_in(case, worlds):
    """No free cell touches an unknown cell: the simulator can never see out of the building."""
    data = worlds[case].grid.data
    free, unknown = data == 0, data < 0
    touch = (free[1:] & unknown[:-1]) | (free[:-1] & unknown[1:])
    assert not touch.any()
    touch = (free[:, 1:] & unknown[:, :-1]) | (free[:, :-1] & unknown[:, 1:])
    assert not touch.any()
    assert not (free[0].any())
    assert not (free[-1].any())
    assert not (free[:, 0].any())
    assert not (free[:, -1].any())


@pytest.mark.parametrize("case", CASES)
def test_every_junction_reachable_by_a_07m_robot(case, worlds):
    """Clutter leaves every hallway passable: all junctions share one component of the free
    space eroded by the robot's half-width (0.35 m) plus a margin."""
    w = worlds[case]
    clearance = ndimage.distance_transform_edt(w.free_mask()) * w.resolution
    labels, _ = ndimage.label(clearance > 0.4)
    ids = set()
    for j in w.junctions:
        row, col = w.grid.world_to_cell(j.x, j.y)
        ids.add(int(labels[row, col]))
    assert len(ids) == 1
    assert 0 not in ids


def test_families_cover_every_junction_kind(worlds):
    kinds = {j.kind for w in worlds.values() for j in w.junctions}
    assert kinds == {"dead-end", "elbow", "T", "4-way"}


def test_test_family_differs_from_train():
    train, test = SUITES["office-train-v0"].config, SUITES["office-test-v0"].config
    assert train.max_rotation_deg == 0 < test.max_rotation_deg
    assert test.hall_width_m[1] > train.hall_width_m[1]
    assert test.lines[1] > train.lines[1]


def test_world_helpers(worlds):
    w = worlds[("office-train-v0", 0)]
    j = next(j for j in w.junctions if j.kind == "T")
    assert w.is_free(j.x, j.y)
    assert not w.is_free(-5.0, -5.0)
    assert not w.is_free(float("nan"), 0.0)
    pts = np.array([[j.x, j.y], [-5.0, -5.0], [1e9, 0.0]])
    assert w.is_free_many(pts).tolist() == [True, False, False]
    assert (
        w.free_mask().sum() + w.occupied_mask().sum() + w.unknown_mask().sum() == w.grid.data.size
    )


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("resolution", 0.0),
        ("lines", (1, 3)),
        ("keep_fraction", 0.0),
        ("spacing_m", (5.0, 4.0)),
        ("door_open_prob", 1.5),
        ("hall_width_m", (0.9, 2.0)),
        ("wall_m", float("nan")),
    ],
)
def test_config_validation(field, value):
    with pytest.raises(ConfigError, match=field):
        BuildingConfig(**{field: value})


def test_generate_building_is_seeded():
    a = generate_building(BuildingConfig(), 5)
    b = generate_building(BuildingConfig(), 5)
    c = generate_building(BuildingConfig(), 6)
    assert np.array_equal(a.grid.data, b.grid.data)
    assert a.grid.data.shape != c.grid.data.shape or not np.array_equal(a.grid.data, c.grid.data)
