"""The start of the goal hallway: past the junction, walls on both sides."""

import math

import pytest

from dialnav.executor.hallway import in_goal_hallway, walled_in
from dialnav.nav import CropConfig
from dialnav.types import Pose2D

from .conftest import t_world

CROP = CropConfig()


@pytest.mark.parametrize(
    ("x", "y", "heading", "inside"),
    [
        (4.0, 0.0, 0.0, True),  # the main hallway, far from the branch
        (10.0, 0.0, 0.0, False),  # in the junction: the branch opens to the left
        (10.0, 5.0, 0.5 * math.pi, True),  # down the branch
    ],
)
def test_walled_in(x, y, heading, inside):
    assert walled_in(Pose2D(x, y, heading), t_world(), heading, CROP, 1.5) is inside


@pytest.mark.parametrize(("y", "inside"), [(0.5, False), (2.5, True), (5.0, True)])
def test_in_goal_hallway_needs_depth_past_the_junction_and_walls(y, inside):
    junction = Pose2D(10.0, 0.0, 0.5 * math.pi)  # facing down the branch
    pose = Pose2D(10.0, y, 0.5 * math.pi)
    assert in_goal_hallway(pose, t_world(), (junction, 1.2), CROP, 1.5) is inside
