"""The navigator driving a unicycle in tiny worlds: reached, blocked, timed out, canceled."""

from __future__ import annotations

import math

import numpy as np
import pytest
from tests.navigation.fakeworld import FakeWorld, block, walls

from dialnav.errors import NavigationError
from dialnav.navigation import Navigator, NavigatorConfig, NavPhase, NavStatus
from dialnav.types import OccupancyGrid, Pose2D, Twist


def corner_world() -> FakeWorld:
    """An L-shaped 2 m hallway: east along y in [1, 3], then north along x in [9, 11]."""
    occ = walls(12.0, 12.0)
    block(occ, 0.0, 3.0, 9.0, 12.0)  # everything above the east leg, left of the north leg
    block(occ, 0.0, 0.0, 12.0, 1.0)
    block(occ, 11.0, 0.0, 12.0, 12.0)
    return FakeWorld(occ)


def corridor_world() -> FakeWorld:
    """A 1.5 m wide corridor with two bends (a Z), walls 0.1 m thick."""
    occ = np.ones((round(10 / 0.05), round(14 / 0.05)), dtype=bool)

    def carve(x0: float, y0: float, x1: float, y1: float) -> None:
        occ[round(y0 / 0.05) : round(y1 / 0.05), round(x0 / 0.05) : round(x1 / 0.05)] = False

    carve(0.5, 1.0, 7.0, 2.5)  # east leg, 1.5 m wide
    carve(5.5, 1.0, 7.0, 8.0)  # north leg
    carve(5.5, 6.5, 13.5, 8.0)  # east again
    return FakeWorld(occ)


def test_reaches_goal_around_a_corner(drive):
    world = corner_world()
    d = drive(world, Pose2D(1.5, 2.0, 0.0), Pose2D(10.0, 10.5), timeout=90.0)
    assert d.result is not None
    assert d.result.status is NavStatus.REACHED, d.result.reason
    assert d.collisions == 0
    end = d.poses[-1]
    assert math.hypot(end.x - 10.0, end.y - 10.5) <= NavigatorConfig().controller.xy_tolerance
    # It drove around the corner: at least the two legs, not much more.
    assert 16.0 <= d.result.distance_travelled <= 19.0
    assert d.result.path_length > 0


def test_never_collides_in_a_narrow_corridor(drive):
    world = corridor_world()
    d = drive(world, Pose2D(1.2, 1.75, 0.0), Pose2D(13.0, 7.25), timeout=120.0)
    assert d.result is not None
    assert d.result.status is NavStatus.REACHED, d.result.reason
    assert d.collisions == 0


@pytest.mark.parametrize("reveal", [False, True], ids=["known-map", "explored-map"])
def test_blocked_behind_a_wall(drive, reveal):
    occ = walls(10.0, 6.0)
    block(occ, 5.0, 0.0, 5.2, 6.0)  # a wall from side to side
    world = FakeWorld(occ, reveal=reveal)
    d = drive(world, Pose2D(2.0, 3.0, 0.0), Pose2D(8.0, 3.0), timeout=200.0)
    assert d.result is not None
    assert d.result.status is NavStatus.BLOCKED
    assert "no path" in d.result.reason
    assert d.collisions == 0
    assert d.result.elapsed < 150.0
    assert all(cmd == Twist() for cmd in d.commands[-1:])


def test_goal_inside_a_wall_is_blocked_near_it(drive):
    occ = walls(10.0, 6.0)
    block(occ, 7.0, 0.0, 10.0, 6.0)
    world = FakeWorld(occ, reveal=False)
    d = drive(world, Pose2D(2.0, 3.0, 0.0), Pose2D(7.3, 3.0), timeout=60.0)
    assert d.result is not None
    assert d.result.status is NavStatus.BLOCKED
    assert "obstacle" in d.result.reason
    assert d.collisions == 0
    assert d.poses[-1].x > 5.5  # it went as close as it safely could


def test_times_out_when_the_deadline_passes(drive):
    world = corner_world()
    d = drive(world, Pose2D(1.5, 2.0, 0.0), Pose2D(10.0, 10.5), timeout=4.0)
    assert d.result is not None
    assert d.result.status is NavStatus.TIMED_OUT
    assert d.result.elapsed == pytest.approx(4.0, abs=0.11)
    assert 0.5 < d.result.distance_travelled < 4.0


def test_cancel_stops_the_robot(drive):
    world = corner_world()
    nav = Navigator()
    d = drive(
        world, Pose2D(1.5, 2.0, 0.0), Pose2D(10.0, 10.5), navigator=nav, until=lambda t: t >= 3
    )
    assert not nav.is_done()
    fb = nav.feedback()
    assert fb is not None
    assert fb.phase in {NavPhase.DRIVING, NavPhase.ROTATING}
    assert 0 < fb.distance_remaining < 18
    nav.cancel()
    assert nav.is_done()
    result = nav.result()
    assert result is not None
    assert result.status is NavStatus.CANCELED
    assert nav.step(d.poses[-1], world.grid(3.0), None, 3.1) == Twist()


def test_reaches_goal_yaw_when_asked(drive):
    world = FakeWorld(walls(8.0, 8.0), reveal=False)
    d = drive(world, Pose2D(2.0, 2.0, 0.0), Pose2D(5.0, 5.0, math.pi), use_yaw=True, timeout=60)
    assert d.result is not None
    assert d.result.status is NavStatus.REACHED
    end = d.poses[-1]
    assert abs(math.remainder(end.yaw - math.pi, 2 * math.pi)) <= 0.25
    assert d.collisions == 0


@pytest.mark.parametrize(
    "goal", [Pose2D(50.0, 1.0), Pose2D(-1.0, 2.0), Pose2D(2.0, 1e9), Pose2D(math.nan, 1.0)]
)
def test_goal_off_the_map_raises(goal):
    building = OccupancyGrid(np.zeros((100, 100), np.int8), 0.05)
    with pytest.raises(NavigationError, match=r"goal .*(off the map.*x 0.00..5.00|not a finite)"):
        Navigator().go_to(goal, within=building)


def test_goal_beyond_the_slam_map_is_planned_through_unknown_space():
    """The SLAM map has not reached the goal yet: the costmap extends into unknown space."""
    nav = Navigator()
    tiny = OccupancyGrid(np.zeros((40, 40), np.int8), 0.05, Pose2D(0.5, 1.0))  # 2 x 2 m seen
    nav.go_to(Pose2D(10.0, 10.5))
    assert nav.step(Pose2D(1.5, 2.0, 0.0), tiny, None, 0.0).linear > 0
    path = nav.path
    assert path is not None
    assert np.allclose(path.points[-1], (10.0, 10.5))


def test_idle_navigator_is_done_and_still():
    nav = Navigator()
    assert nav.is_done()
    assert nav.result() is None
    assert nav.feedback() is None
    grid = OccupancyGrid(np.zeros((10, 10), np.int8), 0.05)
    assert nav.step(Pose2D(0.2, 0.2), grid, None, 0.0) == Twist()


def test_reverses_out_where_there_is_no_room_to_turn(drive):
    """In a 1.1 m corridor the robot (0.6 m turning radius) cannot turn around: it backs up."""
    occ = np.ones((round(3 / 0.05), round(12 / 0.05)), dtype=bool)
    occ[round(0.95 / 0.05) : round(2.05 / 0.05), round(0.5 / 0.05) : round(11.5 / 0.05)] = False
    world = FakeWorld(occ, reveal=False)
    d = drive(world, Pose2D(8.0, 1.5, 0.0), Pose2D(5.5, 1.5), timeout=60.0)
    assert d.result is not None
    assert d.result.status is NavStatus.REACHED, d.result.reason
    assert d.collisions == 0
    assert any(cmd.linear < 0 for cmd in d.commands)
    assert all(abs(math.remainder(p.yaw, 2 * math.pi)) < 0.6 for p in d.poses)  # never turned
