"""How good a SLAM run is: trajectory error against ground truth and agreement with true walls."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav.errors import DataError
from dialnav.types import FloatArray, OccupancyGrid, Pose2D

__all__ = ["MapAgreement", "absolute_trajectory_error", "align_se2", "map_agreement"]

OCCUPIED_PERCENT = 65  # map_server's default occupied threshold
FREE_PERCENT = 25  # map_server's default free threshold


def _xy(poses: Sequence[Pose2D]) -> FloatArray:
    return np.array([[p.x, p.y] for p in poses], dtype=np.float64).reshape(-1, 2)


def align_se2(estimate: Sequence[Pose2D], truth: Sequence[Pose2D]) -> Pose2D:
    """The rigid transform ``T`` that best maps the estimate's positions onto the truth's.

    Least squares over poses paired by index (Kabsch/Umeyama without scale, as
    ``evo_ape --align`` in 3D): ``T.compose(e)`` is the estimate ``e`` in the truth's frame.
    A SLAM map's frame is wherever the robot believed it started, so comparing with ground
    truth first removes that freedom.
    """
    if len(estimate) != len(truth) or len(truth) == 0:
        raise DataError(
            f"alignment needs equally long, non-empty trajectories, got {len(estimate)} and "
            f"{len(truth)}"
        )
    est, ref = _xy(estimate), _xy(truth)
    if len(truth) < 2:
        d = ref[0] - est[0]
        return Pose2D(float(d[0]), float(d[1]), 0.0)
    me, mr = est.mean(axis=0), ref.mean(axis=0)
    u, _, vt = np.linalg.svd((est - me).T @ (ref - mr))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    rot = vt.T @ np.diag([1.0, d]) @ u.T
    t = mr - rot @ me
    return Pose2D(float(t[0]), float(t[1]), math.atan2(rot[1, 0], rot[0, 0]))


def absolute_trajectory_error(
    estimate: Sequence[Pose2D], truth: Sequence[Pose2D], *, align: bool = True
) -> float:
    """ATE RMSE of positions, metres, over poses paired by index.

    With ``align`` the estimate is first moved by :func:`align_se2`.
    """
    if len(estimate) != len(truth) or len(truth) == 0:
        raise DataError(
            f"ATE needs equally long, non-empty trajectories, got {len(estimate)} and {len(truth)}"
        )
    if align:
        t = align_se2(estimate, truth)
        estimate = [t.compose(p) for p in estimate]
    err = _xy(estimate) - _xy(truth)
    return float(math.sqrt(np.mean(np.sum(err**2, axis=1))))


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


def _resample(
    grid: OccupancyGrid, onto: OccupancyGrid, grid_to_onto: Pose2D
) -> npt.NDArray[np.int8]:
    """``grid``'s value at each cell centre of ``onto`` (-1 outside ``grid``).

    ``grid_to_onto`` is the pose of ``grid``'s frame in ``onto``'s frame.
    """
    xs = onto.origin.x + (np.arange(onto.width) + 0.5) * onto.resolution
    ys = onto.origin.y + (np.arange(onto.height) + 0.5) * onto.resolution
    gx, gy = np.meshgrid(xs - grid_to_onto.x, ys - grid_to_onto.y)
    c, s = math.cos(grid_to_onto.yaw), math.sin(grid_to_onto.yaw)
    lx, ly = c * gx + s * gy, -s * gx + c * gy  # into grid's frame
    cols = np.floor((lx - grid.origin.x) / grid.resolution).astype(np.intp)
    rows = np.floor((ly - grid.origin.y) / grid.resolution).astype(np.intp)
    inside = (cols >= 0) & (cols < grid.width) & (rows >= 0) & (rows < grid.height)
    out = np.full((onto.height, onto.width), OccupancyGrid.UNKNOWN, dtype=np.int8)
    out[inside] = grid.data[rows[inside], cols[inside]]
    return out


def map_agreement(
    estimate: OccupancyGrid,
    truth: OccupancyGrid,
    tolerance: int = 1,
    estimate_to_truth: Pose2D | None = None,
) -> MapAgreement:
    """Compare a SLAM map with the truth world; see :class:`MapAgreement`.

    ``estimate_to_truth`` is the pose of the map's frame in the truth's (e.g. from
    :func:`align_se2` on the trajectories); by default the frames coincide. A cell of
    ``estimate`` is occupied at >= 65 % and known free at <= 25 % (map_server's thresholds);
    every truth cell that is not free is wall.
    """
    frame = estimate_to_truth if estimate_to_truth is not None else Pose2D(0.0, 0.0, 0.0)
    est = _resample(estimate, truth, frame)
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
