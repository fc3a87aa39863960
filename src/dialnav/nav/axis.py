"""The axis of the hallway the robot stands in, read from the walls of a map crop.

Office walls are rectilinear: the two perpendicular directions they run along are the hallway
axes. Both the geometric policy (which reads the crop in the hallway's frame) and the executor
(which places turns relative to the hallway it drove along, and ends the last one where the goal
hallway leaves that hallway's wall line) use this one estimate and :class:`HallwayFrame`.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from dialnav.nav.crop import CropConfig

__all__ = ["HallwayFrame", "hallway_axis"]

F32Array = npt.NDArray[np.float32]
F64Array = npt.NDArray[np.float64]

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


class HallwayFrame:
    """Free-space probes of a crop in the hallway frame: ``u`` along the hallway ``axis``
    (radians, robot frame, e.g. :func:`hallway_axis`), ``v`` to its left, metres.

    A probe stops in a crop cell at least ``occupied_blocks`` occupied or ``unknown_blocks``
    unknown; samples lie ``step`` metres apart."""

    def __init__(
        self,
        crop: F32Array,
        config: CropConfig,
        axis: float,
        *,
        step: float = 0.1,
        occupied_blocks: float = 0.2,
        unknown_blocks: float = 0.6,
    ):
        self.step = step
        self.size = config.size
        self.crop = config
        self.cos, self.sin = math.cos(axis), math.sin(axis)
        self.blocked = ((crop[2] >= occupied_blocks) | (crop[0] >= unknown_blocks)).ravel()

    def to_robot(self, u: float, v: float) -> tuple[float, float]:
        """Robot-frame ``(x, y)`` of a hallway-frame point."""
        return u * self.cos - v * self.sin, u * self.sin + v * self.cos

    def is_blocked(self, u: F64Array, v: F64Array) -> npt.NDArray[np.bool_]:
        """Whether each hallway-frame point is blocked (off the crop counts as blocked)."""
        x = u * self.cos - v * self.sin
        y = u * self.sin + v * self.cos
        half = 0.5 * self.size  # crop cell of each point (see local_to_crop)
        r = np.floor(half - x / self.crop.resolution).astype(np.intp)
        c = np.floor(half - y / self.crop.resolution).astype(np.intp)
        inside = (r >= 0) & (r < self.size) & (c >= 0) & (c < self.size)
        out = np.ones(np.shape(u), dtype=bool)
        out[inside] = self.blocked[r[inside] * self.size + c[inside]]
        return out

    def reach(
        self, u0: npt.ArrayLike, v0: npt.ArrayLike, du: float, dv: float, far: float
    ) -> F64Array:
        """Free distance from each start point along unit direction ``(du, dv)``, capped at
        ``far`` (``0`` when the start itself is blocked)."""
        s = np.arange(0.0, far + 1e-9, self.step)
        u = np.asarray(u0, dtype=np.float64)[:, None] + du * s[None, :]
        v = np.asarray(v0, dtype=np.float64)[:, None] + dv * s[None, :]
        hit = self.is_blocked(u, v)
        first = np.where(hit.any(axis=1), hit.argmax(axis=1), len(s))
        out: F64Array = np.where(first == len(s), far, s[np.maximum(first - 1, 0)])
        return np.where(first == 0, 0.0, out)

    def centre(self, u: float, v: float, du: float, dv: float, width: float) -> float:
        """The midpoint offset of the free interval through ``(u, v)`` along ``±(du, dv)``;
        ``0`` where that interval is wider than ``width`` (beside a branch there is no middle)."""
        pos = self.reach(np.array([u]), np.array([v]), du, dv, width)[0]
        neg = self.reach(np.array([u]), np.array([v]), -du, -dv, width)[0]
        return 0.0 if pos + neg > width else 0.5 * (pos - neg)

    def wall_lines(self, window: float, percentile: float, cap: float) -> tuple[float, float]:
        """The hallway's centreline offset ``v`` and half width beside the robot (m): lateral
        free reach (at most ``cap``) over ``±window`` along the hallway, a low ``percentile``
        of it per side, so an opening beside the robot does not move the walls."""
        us = np.arange(-window, window + 1e-9, 2 * self.step)
        zeros = np.zeros_like(us)
        left = float(np.percentile(self.reach(us, zeros, 0.0, 1.0, cap), percentile))
        right = float(np.percentile(self.reach(us, zeros, 0.0, -1.0, cap), percentile))
        return 0.5 * (left - right), 0.5 * (left + right)
