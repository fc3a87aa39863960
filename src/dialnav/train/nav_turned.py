"""Labels for the rotated crops of the training augmentation, computed again from the drive.

A status depends on the robot's heading: a side branch is available only once its recorded centre
line lies at most ``side_ahead`` ahead along the heading, and a corner only once nothing recorded
lies ``forward_min`` ahead (:mod:`dialnav.data.nav.labels`). The augmentation turns a crop by up to
±15°, which moves a branch ~2.5 m to the side by up to ±0.7 m along the heading, so the stored
status kept for a turned crop differs from the labeller's at the turned heading near such
boundaries: for 4.0% of the (frame, command) samples of 600 random training frames at ±15°, 1.1% at
±5°. The stored status is the status of a robot facing along its recorded drive, i.e. along the
hallway. With ``TrainConfig.turn_labels`` each turned crop is labelled again from its drive's
recorded positions, at the stored position with the turned heading. It is off by default: a network
trained so scores better per frame and drove worse in trials (model card, round 10).

The sideways shift keeps the stored status: it moves the robot along the hallway's width, which
changes little of what is available, while the labeller (which joins the robot to the recorded
centre line on a 0.25 m raster) would see a robot 0.5 m off that line as lost.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from dialnav.data.nav.labels import LabelConfig, available_goals, label_commands
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.types import FloatArray, Pose2D

__all__ = ["turned_labels"]


def turned_labels(
    paths: Sequence[FloatArray],
    drive: npt.NDArray[np.intp],
    pose: FloatArray,
    *,
    rot: npt.NDArray[np.float32],
    shift: npt.NDArray[np.float32],
    cfg: LabelConfig,
) -> tuple[npt.NDArray[np.float32], npt.NDArray[np.int64]]:
    """Goals ``(B, 10, 2)`` and statuses ``(B, 10)`` seen by robots turned by ``rot`` (rad) and
    shifted sideways by ``shift`` (m) from the stored ``pose`` ``(B, 3)``.

    ``paths[drive[i]]`` ``(M, 2)`` are the positions recorded on frame ``i``'s drive. Goals are in
    the turned, shifted robot's frame (as :func:`dialnav.train.nav_augment.move_goals` moves
    stored ones); a failure's goal is 0.
    """
    b, n = len(pose), len(COMMAND_NAMES)
    goals = np.zeros((b, n, 2), dtype=np.float32)
    status = np.zeros((b, n), dtype=np.int64)
    for i in range(b):
        x, y, yaw = (float(v) for v in pose[i])
        goals[i], status[i] = label_commands(
            available_goals(paths[drive[i]], Pose2D(x, y, yaw + float(rot[i])), cfg)
        )
    # The shift is along the stored robot's left axis: (sin rot, cos rot) in the turned frame.
    offset = np.stack([np.sin(rot), np.cos(rot)], axis=1) * shift[:, None]
    goals = goals - offset[:, None, :].astype(np.float32)
    goals[status == 2] = 0.0
    return goals, status
