"""Numba kernels that write a scan into the log-odds grid and keep the likelihood field current.

Grid arrays are indexed ``[row, col]`` with row = y and col = x in cell units. The int8 ROS grid
and the likelihood field are updated cell by cell as log-odds change, so publishing the map or
matching against it never needs a pass over the whole grid.

The field is a Gaussian of the distance to the nearest wall cell's *mean hit position* (kept per
cell), not to its centre: a wall surface lying on a cell boundary splits its hits between two
cells, and centre-based fields would give it a flat top one cell wide on which scan matching
drifts freely. Mean hits keep the peak on the surface, to a fraction of a cell.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from dialnav.sim.jit import lazy_njit
from dialnav.types import FloatArray

__all__ = ["field_radius", "integrate_scan"]

F32Array = npt.NDArray[np.float32]


def field_radius(sigma_cells: float) -> int:
    """How many cells around a wall the likelihood field reaches (2.5 sigma)."""
    return max(1, math.ceil(2.5 * sigma_cells))


@lazy_njit
def integrate_scan(  # noqa: PLR0917 - a numba kernel takes its arguments positionally
    logodds: F32Array,
    grid: npt.NDArray[np.int8],
    field: F32Array,
    stamp: npt.NDArray[np.int32],
    scan_id: int,
    sx: float,
    sy: float,
    ex: FloatArray,
    ey: FloatArray,
    hit: npt.NDArray[np.bool_],
    hit_sum: F32Array,
    hit_count: npt.NDArray[np.int32],
    params: FloatArray,
) -> int:
    """Insert one scan; returns how many cells it visited.

    ``(sx, sy)`` is the sensor and ``(ex, ey)`` the beam ends, in cell units (col, row).
    ``hit_sum[row, col]`` sums the hits' offsets within their cell (cell units, shape
    ``(H, W, 2)``) and ``hit_count`` counts them. ``params`` = ``[miss, hit, min, max, occupied]``
    log-odds, then the field's sigma and radius in cells. Each cell is updated at most once per
    scan (``stamp`` remembers the scan), hits first, so beams grazing a wall do not erase it.
    """
    rows, cols = logodds.shape
    miss, hit_l, lo, hi, occ = params[0], params[1], params[2], params[3], params[4]
    inv_two_var = 1.0 / (2.0 * params[5] * params[5])
    radius = int(params[6])
    changed = 0

    def lend(r: int, c: int, rr: int, cc: int) -> float:
        """What wall cell (r, c) lends the field at cell (rr, cc)."""
        n = hit_count[r, c]
        mx = c + (hit_sum[r, c, 0] / n if n > 0 else 0.5)
        my = r + (hit_sum[r, c, 1] / n if n > 0 else 0.5)
        return math.exp(-((cc + 0.5 - mx) ** 2 + (rr + 0.5 - my) ** 2) * inv_two_var)

    def raise_field(r: int, c: int) -> None:
        for rr in range(max(0, r - radius), min(rows, r + radius + 1)):
            for cc in range(max(0, c - radius), min(cols, c + radius + 1)):
                k = lend(r, c, rr, cc)
                field[rr, cc] = max(field[rr, cc], k)

    def recompute_field(r: int, c: int) -> None:
        for rr in range(max(0, r - radius), min(rows, r + radius + 1)):
            for cc in range(max(0, c - radius), min(cols, c + radius + 1)):
                best = 0.0
                for qr in range(max(0, rr - radius), min(rows, rr + radius + 1)):
                    for qc in range(max(0, cc - radius), min(cols, cc + radius + 1)):
                        if logodds[qr, qc] > occ:
                            best = max(best, lend(qr, qc, rr, cc))
                field[rr, cc] = best

    def update(r: int, c: int, delta: float) -> None:
        old = logodds[r, c]
        new = min(max(old + delta, lo), hi)
        if new == old and grid[r, c] >= 0:
            return  # saturated: nothing changes (most free cells, most of the time)
        logodds[r, c] = new
        grid[r, c] = np.int8(round(100.0 / (1.0 + math.exp(-new))))
        was, now = old > occ, new > occ
        if now and (not was or (delta > 0 and (hit_count[r, c] & (hit_count[r, c] - 1)) == 0)):
            # New wall cell, or its mean hit has settled further (1, 2, 4, 8 ... hits).
            raise_field(r, c)
        elif was and not now:
            recompute_field(r, c)

    for k in range(ex.shape[0]):
        if hit[k]:
            c, r = math.floor(ex[k]), math.floor(ey[k])
            if 0 <= r < rows and 0 <= c < cols and stamp[r, c] != scan_id:
                stamp[r, c] = scan_id
                hit_sum[r, c, 0] += ex[k] - c
                hit_sum[r, c, 1] += ey[k] - r
                hit_count[r, c] += 1
                update(r, c, hit_l)
                changed += 1
    ix0, iy0 = math.floor(sx), math.floor(sy)
    for k in range(ex.shape[0]):
        dx, dy = ex[k] - sx, ey[k] - sy
        length = math.hypot(dx, dy)
        if length < 1e-9:
            continue
        dx /= length
        dy /= length
        end_c, end_r = math.floor(ex[k]), math.floor(ey[k])
        ix, iy = ix0, iy0
        step_x = 1 if dx > 0 else -1
        step_y = 1 if dy > 0 else -1
        t_dx = abs(1.0 / dx) if dx != 0.0 else math.inf
        t_dy = abs(1.0 / dy) if dy != 0.0 else math.inf
        t_x = ((ix + 1 - sx) if dx > 0 else (sx - ix)) * t_dx if dx != 0.0 else math.inf
        t_y = ((iy + 1 - sy) if dy > 0 else (sy - iy)) * t_dy if dy != 0.0 else math.inf
        t = 0.0
        while t < length and not (ix == end_c and iy == end_r):
            if 0 <= iy < rows and 0 <= ix < cols and stamp[iy, ix] != scan_id:
                stamp[iy, ix] = scan_id
                update(iy, ix, miss)
                changed += 1
            if t_x < t_y:
                t = t_x
                t_x += t_dx
                ix += step_x
            else:
                t = t_y
                t_y += t_dy
                iy += step_y
    return changed
