"""Correlative scan matching on a likelihood field: coarse-to-fine search, then Newton ascent.

The field holds, for each cell, how likely a LiDAR return is there (1 on a wall, falling off as
a Gaussian). A pose is scored by the mean field value under the scan's points; the best pose in
a window around the prediction is found by exhaustive search on a coarse lattice, again on a fine
lattice around the coarse winner, and finally polished by damped Newton steps on the bicubically
interpolated field. Featureless directions (a long hallway) keep the odometry's answer: the
lattice score is penalised by the squared distance from the prediction, and the refinement can
be tied to the prediction by a prior.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dialnav.mapping.integrate import F32Array
from dialnav.sim.jit import lazy_njit
from dialnav.types import FloatArray, Pose2D

__all__ = ["Match", "ScanMatcher", "Window"]

_LEVER = 20.0  # cells: a rotation costs as much as the shift it makes 1 m from the robot
_SEARCH_PENALTY = 2e-4  # score lost per cell² away from the prediction (featureless hallways)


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

    The score is the mean field value minus a small penalty for distance from ``centre_*``.
    """
    rows, cols = field.shape
    n = px.shape[0]
    u = np.empty(n, dtype=np.int64)
    v = np.empty(n, dtype=np.int64)
    best = np.array([cx, cy, cyaw, -math.inf])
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
                x, y = cx + ox, cy + oy
                dist2 = (x - centre_x) ** 2 + (y - centre_y) ** 2
                dist2 += ((yaw - centre_yaw) * _LEVER) ** 2
                score = total / n - _SEARCH_PENALTY * dist2
                if score > best[3]:
                    best[0], best[1], best[2], best[3] = x, y, yaw, score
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
    prior_weight: float,
    prior_weight_yaw: float,
) -> FloatArray:
    """Damped Newton ascent of ``sum M(T p)`` less a prior at ``prior_*``, bicubic ``M``.

    The score itself is maximised with its exact gradient and Hessian, not ``sum (1 - M)²``
    as in Hector SLAM: the squares let a few returns off the map outweigh many on it and drag
    the pose away from the best fit, and Gauss-Newton's curvature vanishes on the peaks where
    the answer lies. A step is only taken if it raises the objective, so the result is never
    worse than the start. Returns ``[x, y, yaw, score]`` (cells, cells, rad, mean ``M``).
    """
    rows, cols = field.shape
    n = px.shape[0]
    w_lin = prior_weight * n
    w_ang = prior_weight_yaw * n
    wu, gu, hu = np.empty(4), np.empty(4), np.empty(4)
    wv, gv, hv = np.empty(4), np.empty(4), np.empty(4)

    def weights(t: float, w: FloatArray, g: FloatArray, c: FloatArray) -> None:
        # Catmull-Rom bicubic and its first and second derivatives: unlike bilinear it has no
        # flat top between two equal samples either side of a wall.
        t2, t3 = t * t, t * t * t
        w[0], w[1] = (-t3 + 2 * t2 - t) / 2, (3 * t3 - 5 * t2 + 2) / 2
        w[2], w[3] = (-3 * t3 + 4 * t2 + t) / 2, (t3 - t2) / 2
        g[0], g[1] = (-3 * t2 + 4 * t - 1) / 2, (9 * t2 - 10 * t) / 2
        g[2], g[3] = (-9 * t2 + 8 * t + 1) / 2, (3 * t2 - 2 * t) / 2
        c[0], c[1], c[2], c[3] = (
            (-6 * t + 4) / 2,
            (18 * t - 10) / 2,
            (-18 * t + 8) / 2,
            (6 * t - 2) / 2,
        )

    def evaluate(x: float, y: float, yaw: float, a: FloatArray, b: FloatArray) -> FloatArray:
        """Objective at (x, y, yaw): ``a`` = minus its Hessian, ``b`` = its gradient;
        returns ``[objective, mean M]``."""
        c, s = math.cos(yaw), math.sin(yaw)
        a[:, :] = 0.0
        b[:] = 0.0
        total = 0.0
        for i in range(n):
            lx = (c * px[i] - s * py[i]) * inv_res
            ly = (s * px[i] + c * py[i]) * inv_res
            fu = x + lx - 0.5  # cell centres sit at +0.5
            fv = y + ly - 0.5
            i0, j0 = math.floor(fu), math.floor(fv)
            if i0 < 1 or j0 < 1 or i0 + 2 >= cols or j0 + 2 >= rows:
                continue
            weights(fu - i0, wu, gu, hu)
            weights(fv - j0, wv, gv, hv)
            m = mu = mv = muu = mvv = muv = 0.0
            for q in range(4):
                for p in range(4):
                    f = field[j0 - 1 + q, i0 - 1 + p]
                    m += wv[q] * wu[p] * f
                    mu += wv[q] * gu[p] * f
                    mv += gv[q] * wu[p] * f
                    muu += wv[q] * hu[p] * f
                    mvv += hv[q] * wu[p] * f
                    muv += gv[q] * gu[p] * f
            total += m
            b[0] += mu
            b[1] += mv
            b[2] += -ly * mu + lx * mv
            a[0, 0] -= muu
            a[0, 1] -= muv
            a[1, 1] -= mvv
            a[0, 2] -= -ly * muu + lx * muv
            a[1, 2] -= -ly * muv + lx * mvv
            a[2, 2] -= ly * ly * muu - 2 * lx * ly * muv + lx * lx * mvv - lx * mu - ly * mv
        a[1, 0], a[2, 0], a[2, 1] = a[0, 1], a[0, 2], a[1, 2]
        dx, dy, dt = x - prior_x, y - prior_y, yaw - prior_yaw
        a[0, 0] += 2 * w_lin
        a[1, 1] += 2 * w_lin
        a[2, 2] += 2 * w_ang
        b[0] -= 2 * w_lin * dx
        b[1] -= 2 * w_lin * dy
        b[2] -= 2 * w_ang * dt
        value = total - w_lin * (dx * dx + dy * dy) - w_ang * dt * dt
        return np.array([value, total / n])

    a, b = np.zeros((3, 3)), np.zeros(3)
    ac, bc = np.zeros((3, 3)), np.zeros(3)
    x, y, yaw = x0, y0, yaw0
    now = evaluate(x, y, yaw, a, b)
    damping = 1e-3
    for _ in range(iterations):
        damped = a.copy()
        for k in range(3):
            damped[k, k] += damping * (abs(a[k, k]) + 1e-6)
        delta = np.linalg.solve(damped, b)
        step = math.hypot(delta[0], delta[1])
        if step > 1.0:  # never jump more than a cell per iteration
            delta /= step
        if b[0] * delta[0] + b[1] * delta[1] + b[2] * delta[2] <= 0.0:
            damping *= 10.0  # not uphill: the Hessian is indefinite here, lean on the gradient
            if damping > 1e8:
                break
            continue
        cand = evaluate(x + delta[0], y + delta[1], yaw + delta[2], ac, bc)
        if cand[0] > now[0]:
            x, y, yaw = x + delta[0], y + delta[1], yaw + delta[2]
            now = cand
            a[:, :] = ac
            b[:] = bc
            damping *= 0.3
            if step < 1e-3 and abs(delta[2]) < 1e-5:
                break
        else:
            damping *= 10.0
            if damping > 1e8:
                break
    return np.array([x, y, yaw, now[1]])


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
        prior_weight: float = 0.0,
        prior_weight_yaw: float = 0.0,
    ) -> Match:
        """The pose near ``prediction`` (map frame) under which ``points`` fit ``field`` best.

        ``points`` has shape ``(N, 2)``; ``field[row, col]`` covers cell ``(row, col)`` of a grid
        whose cell ``(0, 0)`` has its corner at ``origin_xy``. ``prior_weight`` (per point and
        cell²) and ``prior_weight_yaw`` (per point and rad², see
        :class:`~dialnav.mapping.SlamConfig`) tie the result to ``prediction``; 0 lets the scan
        alone decide within the window.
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
            prediction.yaw, prior_weight, prior_weight_yaw,
        )  # fmt: skip
        pose = Pose2D(
            float(best[0]) * resolution + origin_xy[0],
            float(best[1]) * resolution + origin_xy[1],
            (float(best[2]) + math.pi) % (2.0 * math.pi) - math.pi,
        )
        return Match(pose, float(best[3]))
