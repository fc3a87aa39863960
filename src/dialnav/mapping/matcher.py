"""Correlative scan matching on a likelihood field: coarse-to-fine search, then Gauss-Newton.

The field holds, for each cell, how likely a LiDAR return is there (1 on a wall, falling off as
a Gaussian). A pose is scored by the mean field value under the scan's points; the best pose in
a window around the prediction is found by exhaustive search on a coarse lattice, again on a fine
lattice around the coarse winner, and finally polished by Gauss-Newton on the bilinearly
interpolated field (as Hector SLAM does), with a weak pull towards the prediction so that
featureless directions (a long hallway) keep the odometry's answer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dialnav.mapping.integrate import F32Array
from dialnav.sim.jit import lazy_njit
from dialnav.types import FloatArray, Pose2D

__all__ = ["Match", "ScanMatcher", "Window"]

_PRIOR_LINEAR = 1e-5  # per point, per cell²: pull towards the prediction in Gauss-Newton
_PRIOR_ANGULAR = 1e-3  # per point, per rad²


@dataclass(frozen=True, slots=True)
class Window:
    """Where to search: half-widths around the prediction and the coarse lattice's steps."""

    linear: float  # m
    angular: float  # rad
    coarse_linear_step: float  # m
    coarse_angular_step: float  # rad
    fine_angular_step: float  # rad


@dataclass(frozen=True, slots=True)
class Match:
    """A matched pose and its score (mean likelihood under the points, 0..1)."""

    pose: Pose2D
    score: float


@lazy_njit
def _search(  # noqa: PLR0917 - a numba kernel takes its arguments positionally
    field: F32Array,
    px: FloatArray,
    py: FloatArray,
    cx: float,
    cy: float,
    cyaw: float,
    inv_res: float,
    lin_half: int,
    lin_step: int,
    ang_half: int,
    ang_step: float,
    centre_x: float,
    centre_y: float,
    centre_yaw: float,
) -> FloatArray:
    """Best ``[x, y, yaw, score]`` (cells, cells, rad) on a lattice around ``(cx, cy, cyaw)``.

    Ties (flat score along a hallway) go to the lattice pose nearest ``centre_*``.
    """
    rows, cols = field.shape
    n = px.shape[0]
    u = np.empty(n, dtype=np.int64)
    v = np.empty(n, dtype=np.int64)
    best = np.array([cx, cy, cyaw, -1.0])
    best_cost = math.inf
    for j in range(-ang_half, ang_half + 1):
        yaw = cyaw + j * ang_step
        c, s = math.cos(yaw), math.sin(yaw)
        for i in range(n):
            u[i] = math.floor(cx + (c * px[i] - s * py[i]) * inv_res)
            v[i] = math.floor(cy + (s * px[i] + c * py[i]) * inv_res)
        for ty in range(-lin_half, lin_half + 1):
            oy = ty * lin_step
            for tx in range(-lin_half, lin_half + 1):
                ox = tx * lin_step
                total = 0.0
                for i in range(n):
                    r, q = v[i] + oy, u[i] + ox
                    if 0 <= r < rows and 0 <= q < cols:
                        total += field[r, q]
                score = total / n
                x, y = cx + ox, cy + oy
                dist = ((x - centre_x) ** 2 + (y - centre_y) ** 2) * 1e-6 + (
                    yaw - centre_yaw
                ) ** 2 * 1e-4
                if score > best[3] + 1e-6 or (abs(score - best[3]) <= 1e-6 and dist < best_cost):
                    best[0], best[1], best[2], best[3] = x, y, yaw, score
                    best_cost = dist
    return best


@lazy_njit
def _refine(  # noqa: PLR0917 - a numba kernel takes its arguments positionally
    field: F32Array,
    px: FloatArray,
    py: FloatArray,
    x0: float,
    y0: float,
    yaw0: float,
    inv_res: float,
    iterations: int,
    prior_x: float,
    prior_y: float,
    prior_yaw: float,
) -> FloatArray:
    """Gauss-Newton on ``sum (1 - M(T p))²`` with bilinear ``M``.

    Returns the best ``[x, y, yaw, score]`` seen over the iterations (the start included).
    """
    rows, cols = field.shape
    n = px.shape[0]
    x, y, yaw = x0, y0, yaw0
    w_lin = _PRIOR_LINEAR * n
    w_ang = _PRIOR_ANGULAR * n
    best = np.array([x0, y0, yaw0, -1.0])
    for it in range(iterations + 1):
        c, s = math.cos(yaw), math.sin(yaw)
        h = np.zeros((3, 3))
        b = np.zeros(3)
        total = 0.0
        for i in range(n):
            lx = (c * px[i] - s * py[i]) * inv_res
            ly = (s * px[i] + c * py[i]) * inv_res
            fu = x + lx - 0.5  # cell centres sit at +0.5
            fv = y + ly - 0.5
            i0, j0 = math.floor(fu), math.floor(fv)
            if i0 < 0 or j0 < 0 or i0 + 1 >= cols or j0 + 1 >= rows:
                continue
            au, av = fu - i0, fv - j0
            f00, f10 = field[j0, i0], field[j0, i0 + 1]
            f01, f11 = field[j0 + 1, i0], field[j0 + 1, i0 + 1]
            m = (1 - av) * ((1 - au) * f00 + au * f10) + av * ((1 - au) * f01 + au * f11)
            total += m
            du = (1 - av) * (f10 - f00) + av * (f11 - f01)
            dv = (1 - au) * (f01 - f00) + au * (f11 - f10)
            jx, jy, jt = du, dv, du * (-ly) + dv * lx
            r = 1.0 - m
            h[0, 0] += jx * jx
            h[0, 1] += jx * jy
            h[0, 2] += jx * jt
            h[1, 1] += jy * jy
            h[1, 2] += jy * jt
            h[2, 2] += jt * jt
            b[0] += jx * r
            b[1] += jy * r
            b[2] += jt * r
        score = total / n
        if score > best[3]:
            best[0], best[1], best[2], best[3] = x, y, yaw, score
        if it == iterations:
            break
        h[1, 0], h[2, 0], h[2, 1] = h[0, 1], h[0, 2], h[1, 2]
        h[0, 0] += w_lin
        h[1, 1] += w_lin
        h[2, 2] += w_ang
        b[0] -= w_lin * (x - prior_x)
        b[1] -= w_lin * (y - prior_y)
        b[2] -= w_ang * (yaw - prior_yaw)
        delta = np.linalg.solve(h, b)
        step = math.hypot(delta[0], delta[1])
        if step > 1.0:  # never jump more than a cell per iteration
            delta /= step
        x += delta[0]
        y += delta[1]
        yaw += delta[2]
        if step < 1e-3 and abs(delta[2]) < 1e-5:
            break
    return best


class ScanMatcher:
    """Matches scan points (sensor frame, metres) against a likelihood field grid."""

    def __init__(self, window: Window, refine_iterations: int) -> None:
        self.window = window
        self.refine_iterations = refine_iterations

    def match(
        self,
        field: F32Array,
        resolution: float,
        origin_xy: tuple[float, float],
        points: FloatArray,
        prediction: Pose2D,
        *,
        window: Window | None = None,
    ) -> Match:
        """The pose near ``prediction`` (map frame) under which ``points`` fit ``field`` best.

        ``points`` has shape ``(N, 2)``; ``field[row, col]`` covers cell ``(row, col)`` of a grid
        whose cell ``(0, 0)`` has its corner at ``origin_xy``.
        """
        win = window if window is not None else self.window
        inv = 1.0 / resolution
        px = np.ascontiguousarray(points[:, 0])
        py = np.ascontiguousarray(points[:, 1])
        cx = (prediction.x - origin_xy[0]) * inv
        cy = (prediction.y - origin_xy[1]) * inv
        coarse_cells = max(1, round(win.coarse_linear_step * inv))
        coarse = _search(
            field,
            px,
            py,
            cx,
            cy,
            prediction.yaw,
            inv,
            math.ceil(win.linear * inv / coarse_cells),
            coarse_cells,
            math.ceil(win.angular / win.coarse_angular_step),
            win.coarse_angular_step,
            cx,
            cy,
            prediction.yaw,
        )
        fine = _search(
            field,
            px,
            py,
            coarse[0],
            coarse[1],
            coarse[2],
            inv,
            coarse_cells,
            1,
            math.ceil(win.coarse_angular_step / win.fine_angular_step),
            win.fine_angular_step,
            cx,
            cy,
            prediction.yaw,
        )
        best = _refine(
            field, px, py, fine[0], fine[1], fine[2], inv, self.refine_iterations, cx, cy,
            prediction.yaw,
        )  # fmt: skip
        pose = Pose2D(
            float(best[0]) * resolution + origin_xy[0],
            float(best[1]) * resolution + origin_xy[1],
            (float(best[2]) + math.pi) % (2.0 * math.pi) - math.pi,
        )
        return Match(pose, float(best[3]))
