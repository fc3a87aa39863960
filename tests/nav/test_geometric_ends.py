"""The geometric policy at the end of a hallway whose way back it cannot see: an end or an elbow
is arrived at from behind, so its turn is taken (and a missing side still fails)."""

from __future__ import annotations

import numpy as np
import pytest
from tests.nav.conftest import CFG, SCENES

from dialnav.data.nav.scene import draw_halls
from dialnav.nav import Direction, GeometricPolicy, Status, crop_grid
from dialnav.plan import Command
from dialnav.types import OccupancyGrid


def back_unseen(name: str) -> np.ndarray:
    """The crop of scene ``name`` with everything more than 0.3 m behind the robot unknown (a
    stem entered at a slant, a back the scan has not filled in)."""
    halls, pose = SCENES[name]
    grid = draw_halls(halls)
    xs = grid.origin.x + (np.arange(grid.data.shape[1]) + 0.5) * grid.resolution
    data = grid.data.copy()
    data[:, xs < pose.x - 0.3] = -1
    return crop_grid(OccupancyGrid(data, grid.resolution, grid.origin), pose, CFG)


@pytest.mark.parametrize(
    ("scene", "command", "status", "side"),
    [
        ("t-end", "end_left", Status.TRANSITION, 1.0),
        ("t-end", "end_right", Status.TRANSITION, -1.0),
        ("elbow-right", "end_right", Status.TRANSITION, -1.0),
        ("elbow-right", "elbow_right", Status.TRANSITION, -1.0),
        ("elbow-right", "end_left", Status.FAILURE, 0.0),
        ("elbow-right", "elbow_left", Status.FAILURE, 0.0),
        ("dead-end", "end_right", Status.FAILURE, 0.0),
    ],
)
def test_an_end_is_arrived_at_from_behind(
    scene: str, command: str, status: Status, side: float
) -> None:
    crop = back_unseen(scene)
    policy = GeometricPolicy()
    assert Direction.BACKWARD not in policy.goals(crop)  # the premise: the way back is unseen
    out = policy.predict(crop, Command.from_name(command))
    assert out.status is status
    assert np.sign(out.goal_y) == side


def test_a_side_branch_command_still_needs_its_junction() -> None:
    # int-R asks for a branch off a hallway: at a T's end with the back unseen (no forward, no
    # backward) the T is still an int-R, so it turns; but a dead end stays a failure.
    policy = GeometricPolicy()
    assert policy.predict(back_unseen("t-end"), Command.from_name("int-R_right")).status is (
        Status.TRANSITION
    )
    out = policy.predict(back_unseen("dead-end"), Command.from_name("int-R_right"))
    assert out.status is Status.FAILURE
