"""How good a SLAM run is: trajectory error against ground truth and agreement with true walls."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav.errors import DataError
from dialnav.types import FloatArray, OccupancyGrid, Pose2D

__all__ = ["MapAgreement", "absolute_trajectory_error", "map_agreement"]

OCCUPIED_PERCENT = 65  # map_server's default occupied threshold
FREE_PERCENT = 25  # map_server's default free threshold


def _xy(poses: Sequence[Pose2D]) -> FloatArray:
    return np.array([[p.x, p.y] for p in poses], dtype=np.float64).reshape(-1, 2)


def absolute_trajectory_error(
    estimate: Sequence[Pose2D], truth: Sequence[Pose2D], *, align: bool = True
) -> float:
    """ATE RMSE of positions, metres, over poses paired by index.

    With ``align`` the estimate is first moved by the rigid SE(2) transform that best fits it to
    the truth (Kabsch/Umeyama without scale), as ``evo_ape --align`` does in 3D.
    """
    if len(estimate) != len(truth) or len(truth) == 0:
        raise DataError(
            f"ATE needs equally long, non-empty trajectories, got {len(estimate)} and {len(truth)}"
        )
    est, ref = _xy(estimate), _xy(truth)
    if align and len(truth) >= 2:
        me, mr = est.mean(axis=0), ref.mean(axis=0)
        u, _, vt = np.linalg.svd((est - me).T @ (ref - mr))
        d = np.sign(np.linalg.det(vt.T @ u.T))
        rot = vt.T @ np.diag([1.0, d]) @ u.T
        est = (est - me) @ rot.T + mr
    return float(math.sqrt(np.mean(np.sum((est - ref) ** 2, axis=1))))


@dataclass(frozen=True, slots=True)
class MapAgreement:
    """Occupied cells of a SLAM map against the true walls, each within ``tolerance`` cells.

    ``precision``: share of the map's occupied cells that lie on a true wall. ``recall``: share of
    the true wall surface the map has seen (wall cells next to free space the map knows is free)
    that the map marks occupied.
    """

    precision: float
    recall: float
    occupied_cells: int
    seen_wall_cells: int
    tolerance: int


def _dilate(mask: npt.NDArray[np.bool_], radius: int) -> npt.NDArray[np.bool_]:
    out = mask.copy()
    h, w = mask.shape
    padded = np.pad(mask, radius)
    for dr in range(-radius, radius + 1):
        for dc in range(-radius, radius + 1):
            out |= padded[radius + dr : radius + dr + h, radius + dc : radius + dc + w]
    return out


def _resample(grid: OccupancyGrid, onto: OccupancyGrid) -> npt.NDArray[np.int8]:
    """``grid``'s value at each cell centre of ``onto`` (-1 outside ``grid``)."""
    xs = onto.origin.x + (np.arange(onto.width) + 0.5) * onto.resolution
    ys = onto.origin.y + (np.arange(onto.height) + 0.5) * onto.resolution
    cols = np.floor((xs - grid.origin.x) / grid.resolution).astype(np.intp)
    rows = np.floor((ys - grid.origin.y) / grid.resolution).astype(np.intp)
    ok_c = (cols >= 0) & (cols < grid.width)
    ok_r = (rows >= 0) & (rows < grid.height)
    out = np.full((onto.height, onto.width), OccupancyGrid.UNKNOWN, dtype=np.int8)
    sub = grid.data[np.ix_(rows[ok_r], cols[ok_c])]
    out[np.ix_(np.flatnonzero(ok_r), np.flatnonzero(ok_c))] = sub
    return out


def map_agreement(
    estimate: OccupancyGrid, truth: OccupancyGrid, tolerance: int = 1
) -> MapAgreement:
    """Compare a SLAM map with the truth world (both in the same frame); see :class:`MapAgreement`.

    A cell of ``estimate`` is occupied at >= 65 % and known free at <= 25 % (map_server's
    thresholds); every truth cell that is not free is wall.
    """
    est = _resample(estimate, truth)
    wall = truth.data != OccupancyGrid.FREE
    occupied = est >= OCCUPIED_PERCENT
    known_free = (est >= 0) & (est <= FREE_PERCENT)
    near_wall = _dilate(wall, tolerance)
    precision_hits = int((occupied & near_wall).sum())
    n_occupied = int(occupied.sum())
    # Wall surface the map has seen: wall cells with a 4-neighbour the map knows is free.
    padded = np.pad(known_free & ~wall, 1)
    h, w = wall.shape
    beside_free = (padded[:-2, 1:-1] | padded[2:, 1:-1] | padded[1:-1, :-2] | padded[1:-1, 2:])[
        :h, :w
    ]
    seen = wall & beside_free
    n_seen = int(seen.sum())
    recall_hits = int((seen & _dilate(occupied, tolerance)).sum())
    return MapAgreement(
        precision=precision_hits / n_occupied if n_occupied else 0.0,
        recall=recall_hits / n_seen if n_seen else 0.0,
        occupied_cells=n_occupied,
        seen_wall_cells=n_seen,
        tolerance=tolerance,
    )
