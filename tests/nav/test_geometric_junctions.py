"""The geometric policy at hubs: wide crossings with a door across the end, jogged T-junctions
(the crossing hallway's two sides offset along the stem) and lobbies, each seen whole and as one
LiDAR viewpoint sees it (what lies behind walls unknown)."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
import pytest
from tests.nav.conftest import CFG

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import GeometricPolicy, Status, crop_grid, hallway_axis
from dialnav.nav.axis import HallwayFrame
from dialnav.plan import Command
from dialnav.types import OccupancyGrid, Pose2D


def seen_from(grid: OccupancyGrid, x: float, y: float, range_m: float = 20.0) -> OccupancyGrid:
    """``grid`` as one 360° scan from ``(x, y)`` maps it: cells no ray reaches are unknown."""
    res = grid.resolution
    angles = np.radians(np.arange(0.0, 360.0, 0.2))[:, None]
    s = np.arange(0.0, range_m, 0.5 * res)[None, :]
    rows = ((y + s * np.sin(angles) - grid.origin.y) / res).astype(np.intp)
    cols = ((x + s * np.cos(angles) - grid.origin.x) / res).astype(np.intp)
    inside = (rows >= 0) & (rows < grid.data.shape[0]) & (cols >= 0) & (cols < grid.data.shape[1])
    rows, cols = np.where(inside, rows, 0), np.where(inside, cols, 0)
    hit = (grid.data[rows, cols] >= 50) | ~inside
    first = np.where(hit.any(axis=1), hit.argmax(axis=1), s.shape[1] - 1)
    seen = s[0][None, :] <= s[0][first][:, None]  # up to and including the first wall
    out = np.full_like(grid.data, -1)
    out[rows[seen], cols[seen]] = grid.data[rows[seen], cols[seen]]
    return OccupancyGrid(out, res, grid.origin)


def crops(halls: list[Hall], pose: Pose2D) -> list[npt.NDArray[np.float32]]:
    """The crop at ``pose`` of the whole map and of the map one scan from there makes."""
    grid = draw_halls(halls)
    return [crop_grid(g, pose, CFG) for g in (grid, seen_from(grid, pose.x, pose.y))]


def side(out_y: float) -> str:
    return "left" if out_y > 0 else "right"


# A 2 m stem along +x ending in a 3.6 m crossing hallway at x = 15; across the end, a 0.8 m
# door into an open 4 x 4 m office.
WIDE_T_WITH_DOOR = [
    Hall(0, 0, 15, 0, 2.0),
    Hall(15, -10, 15, 10, 3.6),
    Hall(16.8, 0, 17.4, 0, 0.8),
    Hall(19.5, -1.5, 19.5, 1.5, 4.0),
]


@pytest.mark.parametrize("x", [12.0, 13.0, 14.0, 15.0])
@pytest.mark.parametrize("view", [0, 1])
def test_a_door_across_the_end_of_a_wide_crossing_is_not_the_hallway_going_on(
    x: float, view: int
) -> None:
    crop = crops(WIDE_T_WITH_DOOR, Pose2D(x, 0.0, 0.0))[view]
    goals = GeometricPolicy().goals(crop)
    assert "forward" not in {str(d) for d in goals}


@pytest.mark.parametrize("view", [0, 1])
@pytest.mark.parametrize("command", ["end_left", "end_right"])
def test_end_turn_at_a_wide_crossing_with_a_door_across(view: int, command: str) -> None:
    out = GeometricPolicy().predict(
        crops(WIDE_T_WITH_DOOR, Pose2D(14.5, 0.0, 0.0))[view], Command.from_name(command)
    )
    assert out.status is Status.TRANSITION
    assert side(out.goal_y) == command.split("_")[1]
    assert abs(out.goal_y) > 3.0


def jogged_t(offset: float) -> list[Hall]:
    """A 2 m stem along +x whose end meets a crossing hallway jogged by ``offset`` metres: its
    left part leaves at x = 15 + offset/2, its right part at x = 15 - offset/2."""
    return [
        Hall(0, 0, 15 + offset / 2, 0, 2.0),
        Hall(15 + offset / 2, 0, 15 + offset / 2, 10, 2.0),
        Hall(15 - offset / 2, 0, 15 - offset / 2, -10, 2.0),
    ]


@pytest.mark.parametrize("offset", [-1.5, -0.8, 0.8, 1.5])
@pytest.mark.parametrize("before", [1.2, 2.0, 3.0, 4.0])
@pytest.mark.parametrize("view", [0, 1])
@pytest.mark.parametrize("command", ["end_left", "end_right"])
def test_end_turn_at_a_jogged_t_never_takes_the_other_side(
    offset: float, before: float, view: int, command: str
) -> None:
    # Wherever the robot reads the jogged T from (``before`` metres short of the stem's end
    # wall), an `end, left` never goes right (nor the reverse): it drives on, fails, or turns
    # the commanded way.
    halls = jogged_t(offset)
    x = 15 + abs(offset) / 2 + 1.0 - before
    out = GeometricPolicy().predict(
        crops(halls, Pose2D(x, 0.0, 0.0))[view], Command.from_name(command)
    )
    if out.status is Status.TRANSITION:
        assert side(out.goal_y) == command.split("_")[1]


@pytest.mark.parametrize("offset", [-1.5, -0.8, 0.8, 1.5])
@pytest.mark.parametrize("view", [0, 1])
@pytest.mark.parametrize("command", ["end_left", "end_right"])
def test_end_turn_at_a_jogged_t_turns_at_the_end_wall(
    offset: float, view: int, command: str
) -> None:
    # At the stem's end wall (1.2 m short of it) both sides are there: the commanded one is taken.
    end = 15 + abs(offset) / 2 + 1.0
    halls = jogged_t(offset)
    out = GeometricPolicy().predict(
        crops(halls, Pose2D(end - 1.2, 0.0, 0.0))[view], Command.from_name(command)
    )
    assert out.status is Status.TRANSITION
    assert side(out.goal_y) == command.split("_")[1]
    assert abs(out.goal_y) > 3.0


def lobby_t(size: float, shift: float = 0.0) -> list[Hall]:
    """A 2 m stem along +x into a ``size`` m square lobby centred at (15, 0); 2 m exits leave
    its left and right sides, the left one ``shift`` metres further along x."""
    h = size / 2
    return [
        Hall(0, 0, 15 - h, 0, 2.0),
        Hall(15, 0, 15, 0, size),  # a hall of no length is a square
        Hall(15 + shift, h, 15 + shift, 12, 2.0),
        Hall(15, -h, 15, -12, 2.0),
    ]


@pytest.mark.parametrize(("size", "shift"), [(6.0, 0.0), (8.0, 0.0), (7.0, 1.2), (7.0, -1.2)])
@pytest.mark.parametrize("view", [0, 1])
@pytest.mark.parametrize("command", ["end_left", "end_right"])
def test_end_turn_in_a_lobby_never_takes_the_other_side(
    size: float, shift: float, view: int, command: str
) -> None:
    halls = lobby_t(size, shift)
    far = 15 + size / 2
    policy = GeometricPolicy()
    statuses = []
    for x in np.arange(15 - size / 2 - 1.0, far - 1.0, 0.5):
        out = policy.predict(
            crops(halls, Pose2D(float(x), 0.0, 0.0))[view], Command.from_name(command)
        )
        statuses.append(out.status)
        if out.status is Status.TRANSITION:
            assert side(out.goal_y) == command.split("_")[1], f"at x = {x}"
    # Driving in, the robot decides somewhere before the lobby's far wall stops it.
    assert Status.TRANSITION in statuses


def test_seen_from_hides_what_lies_behind_walls() -> None:
    grid = draw_halls([Hall(0, 0, 10, 0, 2.0), Hall(10, 0, 10, 8, 2.0)])
    seen = seen_from(grid, 1.0, 0.0)
    row, col = (
        int((p - o) / grid.resolution) for p, o in ((6.0, grid.origin.y), (10.0, grid.origin.x))
    )
    assert grid.data[row, col] == 0
    assert seen.data[row, col] == -1  # up the side branch, out of sight from the far end
    row0, col0 = (
        int((p - o) / grid.resolution) for p, o in ((0.0, grid.origin.y), (8.0, grid.origin.x))
    )
    assert seen.data[row0, col0] == 0
    assert math.isclose(float((seen.data >= 0).mean() <= (grid.data >= 0).mean()), 1.0)


@pytest.mark.parametrize(("width", "offset"), [(2.0, 0.0), (2.0, 0.4), (3.6, -0.8)])
def test_wall_lines_give_the_centreline_and_half_width(width: float, offset: float) -> None:
    # The robot stands ``offset`` m left of the centreline, beside a 2 m branch on its left.
    halls = [Hall(0, 0, 30, 0, width), Hall(15, 0, 15, 10, 2.0)]
    crop = crop_grid(draw_halls(halls), Pose2D(15.0, offset, 0.0), CFG)
    frame = HallwayFrame(crop, CFG, hallway_axis(crop, CFG))
    vc, half = frame.wall_lines(window=1.5, percentile=25.0, cap=3.0)
    assert vc == pytest.approx(-offset, abs=0.15)
    assert half == pytest.approx(width / 2, abs=0.15)


@pytest.mark.parametrize("view", [0, 1])
def test_in_a_jogged_lobby_the_robot_drives_on_for_the_side_further_along(view: int) -> None:
    # The right exit is beside the robot, the left one 1.2 m further on: `end, left` keeps
    # driving into the lobby (never out of the right exit, never giving up here).
    crop = crops(lobby_t(7.0, 1.2), Pose2D(13.5, 0.0, 0.0))[view]
    policy = GeometricPolicy()
    assert "right" in {str(d) for d in policy.goals(crop)}
    out = policy.predict(crop, Command.from_name("end_left"))
    assert out.status is Status.FORWARD
    assert out.goal_x > 0.5
    assert abs(out.goal_y) < 0.5
    assert policy.predict(crop, Command.from_name("end_right")).status is Status.TRANSITION
