"""Costmap inflation and MCP planning on hand-made grids."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dialnav.errors import ConfigError, NavigationError
from dialnav.navigation import CostmapConfig, Footprint, MCPPlanner, build_costmap
from dialnav.navigation.config import ControllerConfig, RecoveryConfig
from dialnav.types import OccupancyGrid, Pose2D

RES = 0.05


def hallway(width: float, length: float = 10.0) -> OccupancyGrid:
    """A hallway along +x of ``width`` m between 0.1 m walls, known free inside."""
    rows = round((width + 0.2) / RES)
    data = np.zeros((rows, round(length / RES)), np.int8)
    data[:2, :] = data[-2:, :] = 100
    return OccupancyGrid(data, RES, Pose2D(0.0, 0.0))


def test_cells_within_the_lethal_radius_are_tight_or_impassable():
    grid = hallway(3.0)
    cfg = CostmapConfig()
    cm = build_costmap(grid, Footprint(), cfg)
    assert cm.resolution == pytest.approx(0.1)
    lethal = Footprint().inscribed_radius + cfg.lethal_margin
    assert cm.lethal_radius == pytest.approx(lethal)
    finite = np.isfinite(cm.cost)
    assert not finite[cm.distance < cfg.tight_clearance].any()
    assert finite[cm.distance >= cfg.tight_clearance].all()
    tight = (cm.distance >= cfg.tight_clearance) & (cm.distance < lethal)
    assert tight.any()
    assert (cm.cost[tight] >= cfg.free_cost + cfg.tight_cost).all()
    assert (cm.cost[cm.distance >= lethal] < cfg.free_cost + cfg.tight_cost).all()
    # Cost falls from the walls to the middle of the hallway.
    col = cm.shape[1] // 2
    profile = cm.cost[:, col]
    mid = int(np.argmin(profile))
    assert abs(cm.cells_to_world(np.array([[mid, col]]))[0, 1] - 1.6) <= 0.1
    assert (np.diff(profile[np.isfinite(profile)][: mid // 2]) <= 0).all()


def test_unknown_space_costs_more_than_free_space():
    data = np.full((60, 60), -1, np.int8)
    data[:, :30] = 0
    cm = build_costmap(OccupancyGrid(data, RES), Footprint(), CostmapConfig())
    assert np.isinf(cm.distance).all()
    assert cm.cost[5, 5] == CostmapConfig().free_cost
    assert cm.cost[5, 25] == CostmapConfig().unknown_cost


def test_costmap_is_cropped_to_known_space_and_extended_to_points():
    data = np.full((400, 400), -1, np.int8)  # 20 x 20 m, a 2 x 2 m patch known
    data[100:140, 100:140] = 0
    grid = OccupancyGrid(data, RES)
    cfg = CostmapConfig(crop_margin=1.0)
    cm = build_costmap(grid, Footprint(), cfg)
    assert cm.shape[0] * cm.resolution == pytest.approx(4.0, abs=0.21)
    assert cm.origin_x == pytest.approx(4.0, abs=0.11)
    far = build_costmap(grid, Footprint(), cfg, include=[(30.0, -5.0)])
    r, c = far.world_to_cell(30.0, -5.0)
    assert far.contains(r, c)
    assert far.cost[r, c] == cfg.unknown_cost


def test_path_keeps_to_the_hallway_centre():
    grid = hallway(3.0)
    cm = build_costmap(grid, Footprint(), CostmapConfig())
    path = MCPPlanner().plan(cm, (0.5, 0.8), (9.5, 2.4))
    assert path is not None
    assert path.exact_goal
    assert np.allclose(path.points[0], (0.5, 0.8))
    assert np.allclose(path.points[-1], (9.5, 2.4))
    middle = path.points[(path.points[:, 0] > 3) & (path.points[:, 0] < 7)]
    assert np.abs(middle[:, 1] - 1.6).max() <= 0.15
    assert 9.0 <= path.length <= 10.5


@pytest.mark.parametrize("width", [1.5, 2.0, 4.0])
def test_every_path_cell_is_clear_of_walls(width):
    grid = hallway(width)
    cm = build_costmap(grid, Footprint(), CostmapConfig())
    path = MCPPlanner().plan(cm, (0.5, 0.1 + width / 2), (9.5, 0.1 + width / 2))
    assert path is not None
    cells = np.array([cm.world_to_cell(x, y) for x, y in path.points])
    assert (cm.distance[cells[:, 0], cells[:, 1]] >= cm.lethal_radius).all()


def two_ways(gap: float) -> OccupancyGrid:
    """A 10 x 20 m room split at x = 5 m by a wall with a ``gap`` m wide doorway at y = 3 m and
    a 2 m wide opening at its far end (y = 18..20 m)."""
    data = np.zeros((round(20.0 / RES), round(10.0 / RES)), np.int8)
    data[:2, :] = data[-2:, :] = data[:, :2] = data[:, -2:] = 100
    data[: round(18.0 / RES), 98:102] = 100
    lo, hi = round((3.0 - gap / 2) / RES), round((3.0 + gap / 2) / RES)
    data[lo:hi, 98:102] = 0
    return OccupancyGrid(data, RES, Pose2D(0.0, 0.0))


@pytest.mark.parametrize(("gap", "through"), [(0.8, True), (0.55, False)])
def test_a_tight_doorway_is_taken_only_when_the_robot_fits(gap, through):
    """A doorway narrower than the lethal zone (as a 1 m door looks on a SLAM map) is still
    passable, so the planner goes through it rather than far round; a gap narrower than the
    robot stays closed."""
    grid = two_ways(gap)
    cm = build_costmap(grid, Footprint(), CostmapConfig())
    door = cm.world_to_cell(5.0, 3.0)
    assert cm.distance[door] < cm.lethal_radius
    path = MCPPlanner().plan(cm, (2.0, 3.0), (8.0, 3.0))
    assert path is not None
    assert (path.length < 8.0) is through
    if not through:
        assert path.points[:, 1].max() > 18.0  # round by the far opening


def test_no_path_through_a_wall():
    grid = hallway(2.0)
    data = grid.data.copy()
    data[:, 100:104] = 100  # a wall across at x = 5 m
    cm = build_costmap(OccupancyGrid(data, RES), Footprint(), CostmapConfig())
    assert MCPPlanner().plan(cm, (1.0, 1.1), (9.0, 1.1)) is None


def test_start_too_close_to_a_wall_can_still_leave():
    cm = build_costmap(hallway(3.0), Footprint(), CostmapConfig())
    start = (2.0, 0.35)  # 0.25 m from the wall face: inside the lethal zone
    assert math.isinf(cm.cost[cm.world_to_cell(*start)])
    path = MCPPlanner().plan(cm, start, (8.0, 1.6))
    assert path is not None
    assert path.exact_goal


def test_goal_on_a_wall_ends_at_the_nearest_passable_cell():
    cm = build_costmap(hallway(3.0), Footprint(), CostmapConfig())
    path = MCPPlanner().plan(cm, (1.0, 1.6), (8.0, 3.1))  # the top wall
    assert path is not None
    assert not path.exact_goal
    end = path.points[-1]
    assert math.hypot(end[0] - 8.0, end[1] - 3.1) <= 1.0


def test_points_off_the_costmap_raise():
    cm = build_costmap(hallway(3.0), Footprint(), CostmapConfig(crop_margin=0.0))
    with pytest.raises(NavigationError, match=r"goal \(40.00, 1.00\) is outside"):
        MCPPlanner().plan(cm, (1.0, 1.6), (40.0, 1.0))


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: Footprint(length=0.0), "length"),
        (lambda: CostmapConfig(resolution=-1.0), "resolution"),
        (lambda: CostmapConfig(occupied_threshold=0), "occupied_threshold"),
        (lambda: ControllerConfig(min_lookahead=2.0, max_lookahead=1.0), "lookahead"),
        (lambda: ControllerConfig(max_linear=math.nan), "max_linear"),
        (lambda: RecoveryConfig(behaviours=()), "behaviours"),
    ],
)
def test_bad_config_raises(make, match):
    with pytest.raises(ConfigError, match=match):
        make()


def test_footprint_radii():
    fp = Footprint(1.0, 0.7)
    assert fp.inscribed_radius == pytest.approx(0.35)
    assert fp.circumscribed_radius == pytest.approx(math.hypot(0.5, 0.35))


@pytest.mark.parametrize("tight", [CostmapConfig().tight_clearance, 0.5])
def test_goal_in_the_inflation_where_the_robot_fits_is_reached_exactly(tight):
    """Reached whether the goal's cell is tight (the default) or impassable (no tight tier)."""
    cm = build_costmap(hallway(3.0), Footprint(), CostmapConfig(tight_clearance=tight))
    goal = (8.0, 0.1 + Footprint().inscribed_radius + 0.03)  # 3 cm more than half the width
    assert math.isinf(cm.cost[cm.world_to_cell(*goal)]) is (tight > 0.4)
    path = MCPPlanner().plan(cm, (1.0, 1.6), goal)
    assert path is not None
    assert path.exact_goal
    assert np.allclose(path.points[-1], goal)
