"""The path follower: what it commands next to obstacles."""

from __future__ import annotations

import numpy as np
import pytest

from dialnav.navigation import ControlStatus, NavigatorConfig, PurePursuit
from dialnav.types import Pose2D, Twist


@pytest.mark.parametrize(("gap", "moves"), [(0.02, False), (0.06, True)])
def test_creeping_past_an_obstacle_keeps_a_few_centimetres_of_margin(gap, moves):
    """Creeping (below the normal padded check) still keeps 0.04 m: map cells' centres and the
    SLAM pose are a few centimetres off, and unpadded creeping grazed walls in willow."""
    footprint = NavigatorConfig().footprint
    controller = PurePursuit(NavigatorConfig().controller, footprint, 0.06)
    path = np.array([[x, 0.0] for x in np.arange(0.0, 5.0, 0.1)])
    # A point just ahead of the front edge, ``gap`` outside the right side's line of travel.
    post = np.array([[0.5 * footprint.length + 0.1, -(0.5 * footprint.width + gap)]])
    control = controller.compute(
        Pose2D(0.0, 0.0, 0.0), path, post, current=Twist(), goal_gap=5.0, dt=0.1
    )
    if moves:
        assert control.status is ControlStatus.TRACKING
        assert control.twist.linear > 0
    else:
        assert control.status is ControlStatus.BLOCKED
        assert control.twist == Twist()
