"""The axis of the hallway the robot stands in, read from the walls of a map crop.

Office walls are rectilinear: the two perpendicular directions they run along are the hallway
axes. Both the geometric policy (which reads the crop in the hallway's frame) and the executor
(which places turns relative to the hallway it drove along) use this one estimate.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from dialnav.nav.crop import CropConfig

__all__ = ["hallway_axis"]

F32Array = npt.NDArray[np.float32]

# Candidate hallway axes (radians, robot frame), 1° apart over a quarter turn.
_AXES = np.radians(np.arange(-45.0, 45.0, 1.0))


def hallway_axis(crop: F32Array, config: CropConfig, sigma: float = 3.0) -> float:
    """The hallway axis nearest the robot's heading, radians in ``[-π/4, π/4)`` (robot frame).

    The walls of a rectilinear building run along two perpendicular axes: projected across the
    right axis, occupied cells pile up in a few sharp peaks (one per wall). Each candidate axis
    (1° apart) is scored by the sum of squares of both projections' histograms, occupied cells
    weighted by occupancy and nearness. ``0`` when the crop shows no walls.
    """
    occ = crop[2]
    rows, cols = np.nonzero(occ > 0.05)
    if rows.size < 3:
        return 0.0
    half = 0.5 * config.size
    x = (half - rows - 0.5) * config.resolution  # cell centres, robot frame (see crop_to_local)
    y = (half - cols - 0.5) * config.resolution
    weight = occ[rows, cols] * np.exp(-0.5 * (x**2 + y**2) / sigma**2)
    theta = _AXES[:, None]
    bin_m = 0.5 * config.resolution
    span = math.ceil(config.half_extent * math.sqrt(2.0) / bin_m) + 1
    n_bins = 2 * span + 1
    offset = np.arange(len(_AXES))[:, None] * n_bins
    score = np.zeros(len(_AXES))
    for across in (-x * np.sin(theta) + y * np.cos(theta), x * np.cos(theta) + y * np.sin(theta)):
        idx = np.floor(across / bin_m).astype(np.intp) + span + offset
        hist = np.bincount(idx.ravel(), np.tile(weight, len(_AXES)), len(_AXES) * n_bins)
        score += (hist.reshape(len(_AXES), n_bins) ** 2).sum(axis=1)
    return float(_AXES[int(np.argmax(score))])
