"""Unreachable goals behind space the robot cannot see end ``blocked`` in bounded time.

The robot drives a corridor; the goal lies in a hall north of it, behind a solid wall. The map it
is given shows the corridor and the hall, and one patch of unknown space joining them, which
moves from the west end to the east end and back every 10 s (as when SLAM cells at a gap flicker
between free and occupied): the navigator always has a path through unknown space, so it never
runs out of plans, and it keeps moving, so it is never stuck. Only the goal-progress check (the
path to the goal gets no shorter) can end it before the deadline.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from tests.navigation.fakeworld import RES, FakeWorld, unicycle

from dialnav.navigation import Navigator, NavigatorConfig, NavStatus
from dialnav.types import OccupancyGrid, Pose2D, Twist

W, H = 40.0, 12.0  # m
FLIP = 10.0  # s between the two maps


def truth() -> np.ndarray:
    """Solid rock with a corridor (y in [4, 6]) and, cut off from it, a hall (y in [8, 11])."""
    occ = np.ones((round(H / RES), round(W / RES)), dtype=bool)
    occ[round(4 / RES) : round(6 / RES), round(1 / RES) : round(39 / RES)] = False
    occ[round(8 / RES) : round(11 / RES), round(1 / RES) : round(39 / RES)] = False
    return occ


def shown(t: float) -> OccupancyGrid:
    """The map handed to the navigator at ``t``: the truth, with an unknown patch joining the
    corridor to the hall at the west end, or (every other period) at the east end."""
    data = np.where(truth(), 100, 0).astype(np.int8)
    x0 = 1.0 if int(t // FLIP) % 2 == 0 else 36.0
    data[round(6 / RES) : round(8 / RES), round(x0 / RES) : round((x0 + 3) / RES)] = -1
    return OccupancyGrid(data, RES, Pose2D(0.0, 0.0), stamp=t)


def run(navigator: Navigator, timeout: float) -> tuple[NavStatus, str, float, int]:
    world = FakeWorld(truth(), reveal=False)
    navigator.go_to(Pose2D(20.0, 9.5), timeout=timeout)
    pose, vel, t, collisions = Pose2D(20.0, 5.0, 0.0), Twist(), 0.0, 0
    while not navigator.is_done():
        cmd = navigator.step(pose, shown(t), world.scan(pose, t), t)
        for _ in range(5):
            pose, vel = unicycle(pose, vel, cmd, 0.02)
            collisions += world.collides(pose, navigator.config.footprint)
        t += 0.1
        assert t < timeout + 1.0, "the navigator outlived its deadline"
    result = navigator.result()
    assert result is not None
    return result.status, result.reason, result.elapsed, collisions


def navigator(progress_timeout: float, at_deadline: float = 240.0) -> Navigator:
    cfg = NavigatorConfig()
    recovery = dataclasses.replace(
        cfg.recovery, goal_progress_timeout=progress_timeout, goal_progress_at_deadline=at_deadline
    )
    return Navigator(dataclasses.replace(cfg, recovery=recovery))


def test_flip_flopping_routes_end_blocked_after_the_progress_timeout():
    status, reason, elapsed, collisions = run(navigator(30.0), timeout=200.0)
    assert status is NavStatus.BLOCKED
    assert "no way to the goal" in reason
    # The path was shortest about one flip in; 30 s later the search ends.
    assert 30.0 < elapsed < 30.0 + 2 * FLIP + 1.0
    assert collisions == 0


def test_without_the_progress_check_the_same_drive_runs_to_its_deadline():
    """The control: nothing else in the navigator ends this search (so the check above is what
    ended it)."""
    status, _, elapsed, collisions = run(navigator(1e9), timeout=60.0)
    assert status is NavStatus.TIMED_OUT
    assert elapsed == pytest.approx(60.0, abs=0.11)
    assert collisions == 0


def test_a_search_stalled_long_enough_at_the_deadline_ends_blocked():
    """With the progress timeout out of reach, a deadline that finds the path no shorter for
    longer than goal_progress_at_deadline reports blocked, not timed out."""
    status, reason, elapsed, collisions = run(navigator(1e9, at_deadline=30.0), timeout=120.0)
    assert status is NavStatus.BLOCKED
    assert "by the deadline" in reason
    assert elapsed == pytest.approx(120.0, abs=0.11)
    assert collisions == 0
