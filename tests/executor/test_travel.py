"""Travelling in reverse after a turn with no room to face the new way."""

import math

import pytest

from dialnav.executor.travel import FACES, Travel
from dialnav.types import Pose2D


@pytest.mark.parametrize(
    ("yaw", "reverses"), [(0.0, True), (0.5 * math.pi, True), (math.pi - 0.5 * FACES, False)]
)
def test_a_turn_ending_facing_away_travels_in_reverse(yaw, reverses):
    travel = Travel()
    travel.after_turn(yaw, math.pi)
    assert (travel.heading is not None) is reverses


def test_view_faces_the_way_it_travels_until_the_robot_has_turned():
    travel = Travel()
    travel.after_turn(0.0, math.pi)
    view = travel.view(Pose2D(1.0, 2.0, 0.1))
    assert (view.x, view.y, view.yaw) == (1.0, 2.0, math.pi)
    travel.follow(view, -0.05)  # the hallway's axis is a little to the right
    assert travel.heading == pytest.approx(math.pi - 0.05)
    turned = Pose2D(1.0, 2.0, math.pi - 0.3)
    assert travel.view(turned) == turned
    assert travel.heading is None


def test_follow_does_nothing_while_facing_the_way_it_travels():
    travel = Travel()
    travel.follow(Pose2D(0.0, 0.0, 1.0), 0.2)
    assert travel.heading is None
