"""Training labels for turned crops: labelled again from the drive, at the turned heading."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dialnav.data.nav import LabelConfig, label_drive
from dialnav.nav.output import STATUSES
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.train.nav_turned import turned_labels

LEFT = COMMAND_NAMES.index("int-L_left")
FORWARD, TRANSITION, FAILURE = (STATUSES.index(s) for s in ("forward", "transition", "failure"))


def _tee_drive() -> np.ndarray:
    """Poses of a drive along y = 0 from x = 0 to 12, then up a left branch at x = 6 to y = 6."""
    main = [(x, 0.0, 0.0) for x in np.arange(0.0, 12.0, 0.1)]
    branch = [(6.0, y, math.pi / 2) for y in np.arange(0.1, 6.0, 0.1)]
    return np.array(main + branch)


def _one(
    pose: tuple[float, float, float], rot_deg: float, shift: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    drive = _tee_drive()
    return turned_labels(
        [drive[:, :2]],
        np.array([0]),
        np.array([pose]),
        rot=np.array([math.radians(rot_deg)], dtype=np.float32),
        shift=np.array([shift], dtype=np.float32),
        cfg=LabelConfig(),
    )


def test_unturned_crops_keep_the_stored_labels() -> None:
    drive = _tee_drive()
    stored_goals, stored_status = label_drive(drive)
    goals, status = turned_labels(
        [drive[:, :2]],
        np.zeros(len(drive), dtype=np.intp),
        drive,
        rot=np.zeros(len(drive), dtype=np.float32),
        shift=np.zeros(len(drive), dtype=np.float32),
        cfg=LabelConfig(),
    )
    np.testing.assert_array_equal(status, stored_status)
    np.testing.assert_allclose(goals, stored_goals, atol=1e-6)


def test_a_branch_still_ahead_becomes_beside_a_robot_turned_away_from_it() -> None:
    # 1.3 m before the branch the left turn is not yet due (it lies > 1 m ahead) …
    _, status = _one((4.7, 0.0, 0.0), 0.0)
    assert status[0, LEFT] == FORWARD
    # … turned 15° to the right the branch's centre line is < 1 m ahead: turn now.
    _, status = _one((4.7, 0.0, 0.0), -15.0)
    assert status[0, LEFT] == TRANSITION
    # Turned to the left, the branch lies further ahead still.
    _, status = _one((4.7, 0.0, 0.0), 15.0)
    assert status[0, LEFT] == FORWARD


@pytest.mark.parametrize("shift", [-0.5, 0.3])
def test_a_sideways_shift_keeps_statuses_and_moves_goals(shift: float) -> None:
    base_goals, base_status = _one((2.0, 0.0, 0.0), 0.0)
    goals, status = _one((2.0, 0.0, 0.0), 0.0, shift)
    np.testing.assert_array_equal(status, base_status)
    moving = base_status[0] != FAILURE
    np.testing.assert_allclose(goals[0, moving, 0], base_goals[0, moving, 0], atol=1e-6)
    np.testing.assert_allclose(goals[0, moving, 1], base_goals[0, moving, 1] - shift, atol=1e-6)
    assert np.all(goals[0, ~moving] == 0.0)
