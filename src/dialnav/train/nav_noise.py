"""Real-building SLAM artefacts drawn into training crops (``dialnav train nav --map-noise``).

The training buildings' SLAM maps are clean: straight hallways, free inside, unknown outside, so a
network trained on them can read a crop by the free/unknown outline alone. A real building's
online map is not like that (the real maps in ``../shared/maps``, driven in simulation): LiDAR
rays leak through doorways and glass as thin free spikes, furniture and people leave specks of
obstacle in free space, and the outline of what was seen is ragged. :func:`add_map_noise` adds
those three to a share of the training crops, so the network learns to read a hallway despite
them. Labels do not move: none of the three opens or closes a way the robot can drive.

Crops are ``(B, 3, S, S)`` unknown/free/occupied fractions (:mod:`dialnav.nav.crop`), the robot at
the centre facing up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError

__all__ = ["MapNoise", "add_map_noise"]

_WALL = 0.1  # occupied fraction that stops a leaking ray (a mapped wall is ≥ 0.1 of a crop cell)


@dataclass(frozen=True, slots=True)
class MapNoise:
    """Which artefacts, how many. ``share`` = 0 (the default) trains on clean crops, as v3 did."""

    share: float = 0.0  # share of maps that get artefacts (each artefact then half the time)
    rays: int = 24  # most leaked rays per map, each from the robot to the first mapped wall
    ray_min_m: float = 2.0  # a leaked ray reaches at least this far before it may stop
    clutter: float = 0.03  # most share of free cells (beyond clear_m) that become an obstacle
    clear_m: float = 1.0  # no clutter this close to the robot (it stands in free space)
    ragged: float = 0.2  # chance a cell on the free/unknown outline flips, twice over

    def __post_init__(self) -> None:
        for name in ("share", "clutter", "ragged"):
            value = getattr(self, name)
            if not 0.0 <= value <= 1.0:
                raise ConfigError(f"map noise {name} must be a share in [0, 1], got {value}")
        if self.rays < 0 or self.ray_min_m < 0 or self.clear_m < 0:
            raise ConfigError(
                "map noise rays, ray_min_m and clear_m must be ≥ 0, got "
                f"{self.rays}, {self.ray_min_m}, {self.clear_m}"
            )


def add_map_noise(
    torch: Any, crops: Any, cfg: MapNoise, resolution: float, gen: np.random.Generator
) -> Any:
    """``crops`` with artefacts drawn into ``cfg.share`` of them (a new tensor; ``resolution``
    is metres per crop cell)."""
    b = crops.shape[0]
    chosen = gen.random(b) < cfg.share
    if not chosen.any():
        return crops
    unknown, free, occ = crops[:, 0].clone(), crops[:, 1].clone(), crops[:, 2].clone()
    part = (chosen[:, None] & (gen.random((b, 3)) < 0.5)).T  # (3, B): rays, clutter, ragged
    if cfg.rays and part[0].any():
        leak = _rays(torch, occ, part[0], cfg=cfg, resolution=resolution, gen=gen)
        unknown, free = _to_free(torch, unknown, free, leak)
    if cfg.clutter and part[1].any():
        unknown, free, occ = _clutter(
            torch, (unknown, free, occ), part[1], cfg=cfg, resolution=resolution, gen=gen
        )
    if cfg.ragged and part[2].any():
        unknown, free = _ragged(torch, (unknown, free), part[2], cfg=cfg, gen=gen)
    return torch.stack([unknown, free, occ], dim=1)


@cache
def _radius_cells(size: int) -> npt.NDArray[np.float64]:
    """(S, S) distance of each crop cell's centre from the robot's, in cells (read-only)."""
    centre = (size - 1) / 2.0
    yy, xx = np.mgrid[0:size, 0:size]
    radius: npt.NDArray[np.float64] = np.hypot(yy - centre, xx - centre)
    radius.flags.writeable = False
    return radius


def _to_free(torch: Any, unknown: Any, free: Any, mask: Any) -> tuple[Any, Any]:
    """Unknown area of the cells in ``mask`` seen free (walls stay)."""
    grow = torch.where(mask, unknown, torch.zeros_like(unknown))
    return unknown - grow, free + grow


def _rays(
    torch: Any,
    occ: Any,
    maps: np.ndarray,
    *,
    cfg: MapNoise,
    resolution: float,
    gen: np.random.Generator,
) -> Any:
    """(B, S, S) cells along up to ``cfg.rays`` random rays per chosen map, each from the robot
    out to the first mapped wall past ``ray_min_m`` or a random length, whichever is nearer."""
    b, s, _ = occ.shape
    k = cfg.rays
    steps = 2 * s  # half a cell apart, out to the crop's corner
    centre = (s - 1) / 2.0
    angle = torch.from_numpy(gen.uniform(-math.pi, math.pi, (b, k)).astype(np.float32))
    reach = torch.from_numpy(gen.uniform(cfg.ray_min_m / resolution, s * 0.71, (b, k)))
    used = torch.from_numpy(maps[:, None] & (np.arange(k)[None] < gen.integers(1, k + 1, (b, 1))))
    dist = torch.arange(steps, dtype=torch.float32) * 0.5  # cells from the robot
    rows = (centre - torch.cos(angle)[..., None] * dist).round().long()  # up = robot-frame x
    cols = (centre - torch.sin(angle)[..., None] * dist).round().long()  # left = robot-frame y
    inside = (rows >= 0) & (rows < s) & (cols >= 0) & (cols < s)
    rows, cols = rows.clamp(0, s - 1), cols.clamp(0, s - 1)
    batch = torch.arange(b)[:, None, None].expand_as(rows)
    wall = (occ[batch, rows, cols] >= _WALL) & (dist >= cfg.ray_min_m / resolution)
    blocked = torch.cumsum(wall.int(), dim=-1) > 0
    lit = inside & ~blocked & (dist <= reach[..., None]) & used[..., None]
    mask = torch.zeros(b, s, s, dtype=torch.bool)
    mask[batch[lit], rows[lit], cols[lit]] = True
    return mask


def _clutter(
    torch: Any,
    chans: tuple[Any, Any, Any],
    maps: np.ndarray,
    *,
    cfg: MapNoise,
    resolution: float,
    gen: np.random.Generator,
) -> tuple[Any, Any, Any]:
    """Unknown, free and occupied fractions with specks of obstacle (one cell, some grown to
    2 × 2) on a random share of each chosen map's free cells beyond ``clear_m`` of the robot."""
    unknown, free, occ = chans
    b, s, _ = free.shape
    far = torch.from_numpy(_radius_cells(s) * resolution >= cfg.clear_m)
    density = gen.uniform(0.0, cfg.clutter, b) * maps
    seeds = torch.from_numpy(gen.random((b, s, s)) < density[:, None, None])
    grown = torch.nn.functional.max_pool2d(seeds[:, None].float(), 2, stride=1, padding=1)
    grown = grown[:, 0, :s, :s] > 0
    big = torch.from_numpy(gen.random(b) < 0.5)[:, None, None]
    speck = torch.where(big, grown, seeds) & far & (free > 0.5)
    level = torch.from_numpy(gen.uniform(0.3, 1.0, (b, 1, 1)).astype(np.float32))
    new_occ = torch.where(speck, torch.maximum(occ, level.expand_as(occ)), occ)
    new_unknown = torch.minimum(unknown, 1.0 - new_occ)
    return new_unknown, 1.0 - new_unknown - new_occ, new_occ


def _ragged(
    torch: Any,
    chans: tuple[Any, Any],
    maps: np.ndarray,
    *,
    cfg: MapNoise,
    gen: np.random.Generator,
) -> tuple[Any, Any]:
    """Unknown and free fractions with the outline of what was seen gnawed and frayed: twice,
    each unknown cell beside a free one is seen free, and each free cell beside an unknown one
    is lost to unknown, with chance ``cfg.ragged`` (walls stay)."""
    unknown, free = chans
    b, s, _ = free.shape
    chosen = torch.from_numpy(maps)[:, None, None]
    for _ in range(2):
        is_free = (free > 0.5)[:, None].float()
        is_unknown = (unknown > 0.5)[:, None].float()
        near_free = torch.nn.functional.max_pool2d(is_free, 3, stride=1, padding=1)[:, 0] > 0
        near_unknown = torch.nn.functional.max_pool2d(is_unknown, 3, stride=1, padding=1)[:, 0] > 0
        flip = torch.from_numpy(gen.random((b, s, s)) < cfg.ragged) & chosen
        grow = flip & near_free & (is_unknown[:, 0] > 0)
        lose = flip & near_unknown & (is_free[:, 0] > 0) & ~grow
        unknown, free = _to_free(torch, unknown, free, grow)
        gone = torch.where(lose, free, torch.zeros_like(free))
        unknown, free = unknown + gone, free - gone
    return unknown, free
