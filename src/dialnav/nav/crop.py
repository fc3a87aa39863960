"""Robot-centred crops of an occupancy grid: the navigation policy's view of the map (SPEC §6).

A crop is a ``(3, size, size)`` float32 array of the fractions of *unknown*, *free* and *occupied*
map area in each crop cell. The robot sits at the centre facing up: row 0 is the far front
(largest robot-frame x), column 0 the far left (largest robot-frame y). Each crop cell averages
``supersample²`` point samples of the map, so a wall one map cell thick never falls between samples.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.errors import ConfigError
from dialnav.types import OccupancyGrid, Pose2D

__all__ = [
    "CHANNELS",
    "CropConfig",
    "crop_grid",
    "crop_to_local",
    "local_to_crop",
    "rotate_crop",
]

F32Array = npt.NDArray[np.float32]

# Channel order of a crop.
CHANNELS = ("unknown", "free", "occupied")


@dataclass(frozen=True, slots=True)
class CropConfig:
    """Shape and resolution of a crop."""

    size: int = 64  # cells per side (even); 64 × 0.2 m sees 6.4 m ahead, behind and to each side
    resolution: float = 0.2  # metres per crop cell
    supersample: int = 4  # map samples per crop cell side (4 × 0.05 m grid = one 0.2 m cell)
    occupied_threshold: int = 50  # ROS occupancy (0..100) at or above this counts as occupied

    def __post_init__(self) -> None:
        if self.size < 8 or self.size % 2:
            raise ConfigError(f"crop size must be an even number ≥ 8, got {self.size}")
        if not 0.01 <= self.resolution <= 1.0:
            raise ConfigError(f"crop resolution must be in [0.01, 1] m, got {self.resolution}")
        if not 1 <= self.supersample <= 8:
            raise ConfigError(f"crop supersample must be in [1, 8], got {self.supersample}")
        if not 1 <= self.occupied_threshold <= 100:
            raise ConfigError(
                f"occupied threshold must be in [1, 100], got {self.occupied_threshold}"
            )

    @property
    def half_extent(self) -> float:
        """Metres from the robot to the crop's edge along x or y."""
        return 0.5 * self.size * self.resolution

    def to_dict(self) -> dict[str, float | int]:
        """JSON-ready fields (stored in datasets and model artefacts)."""
        return {
            "size": self.size,
            "resolution": self.resolution,
            "supersample": self.supersample,
            "occupied_threshold": self.occupied_threshold,
        }


def crop_to_local(row: float, col: float, config: CropConfig) -> tuple[float, float]:
    """Robot-frame ``(x, y)`` in metres of a crop position given in (fractional) cells."""
    half = 0.5 * config.size
    return (half - row) * config.resolution, (half - col) * config.resolution


def local_to_crop(x: float, y: float, config: CropConfig) -> tuple[float, float]:
    """Fractional ``(row, col)`` of a robot-frame point (inverse of :func:`crop_to_local`)."""
    half = 0.5 * config.size
    return half - x / config.resolution, half - y / config.resolution


def _kernel() -> Callable[..., None]:
    """The compiled sampling loop (numba, compiled once per process and cached on disk)."""
    global _KERNEL  # noqa: PLW0603 - one compiled kernel per process
    if _KERNEL is None:
        numba = require("numba", "sim")

        @numba.njit(cache=True, nogil=True, fastmath=True)  # type: ignore[untyped-decorator]
        def sample(  # noqa: PLR0917 - numba kernels take plain positional arguments
            data: npt.NDArray[np.int8],
            origin_col: float,
            origin_row: float,
            cos_res: float,
            sin_res: float,
            size: int,
            resolution: float,
            ss: int,
            threshold: int,
            out: F32Array,
        ) -> None:
            height, width = data.shape
            step = resolution / ss
            half = 0.5 * size * resolution
            weight = 1.0 / (ss * ss)
            for r in range(size):
                for c in range(size):
                    unknown = free = occupied = 0
                    for i in range(ss):
                        x = half - (r * ss + i + 0.5) * step  # robot frame, metres
                        for j in range(ss):
                            y = half - (c * ss + j + 0.5) * step
                            col = int(np.floor(origin_col + cos_res * x - sin_res * y))
                            row = int(np.floor(origin_row + sin_res * x + cos_res * y))
                            if row < 0 or row >= height or col < 0 or col >= width:
                                unknown += 1
                                continue
                            v = data[row, col]
                            if v < 0 or v > 100:
                                unknown += 1
                            elif v >= threshold:
                                occupied += 1
                            else:
                                free += 1
                    out[0, r, c] = unknown * weight
                    out[1, r, c] = free * weight
                    out[2, r, c] = occupied * weight

        _KERNEL = sample
    return _KERNEL


_KERNEL: Callable[..., None] | None = None


def crop_grid(grid: OccupancyGrid, pose: Pose2D, config: CropConfig | None = None) -> F32Array:
    """The ``(3, size, size)`` crop of ``grid`` centred on ``pose`` (map frame), robot facing up.

    Map area outside the grid is unknown. Channels follow :data:`CHANNELS` and sum to 1 per cell.
    """
    cfg = config or CropConfig()
    out = np.empty((3, cfg.size, cfg.size), dtype=np.float32)
    inv_res = 1.0 / grid.resolution
    _kernel()(
        np.ascontiguousarray(grid.data, dtype=np.int8),
        (pose.x - grid.origin.x) * inv_res,  # robot position in fractional cells
        (pose.y - grid.origin.y) * inv_res,
        math.cos(pose.yaw) * inv_res,
        math.sin(pose.yaw) * inv_res,
        cfg.size,
        cfg.resolution,
        cfg.supersample,
        cfg.occupied_threshold,
        out,
    )
    return out


def rotate_crop(crop: F32Array, angle: float, config: CropConfig) -> F32Array:
    """The crop seen by a robot turned ``angle`` radians (counter-clockwise) on the spot.

    Bilinear resampling of ``crop`` ``(3, size, size)``; cells that come from outside it are
    unknown. A robot-frame point ``p`` of the turned crop is ``R(angle) p`` in the given one.
    """
    size = config.size
    half = 0.5 * size
    centres = (half - np.arange(size) - 0.5) * config.resolution  # m, row → x and col → y
    xs, ys = centres[:, None], centres[None, :]  # the turned crop's cell centres
    c, s = math.cos(angle), math.sin(angle)
    # Fractional (row, col) of each turned cell's centre in the given crop (see local_to_crop),
    # + 1 for a border of unknown cells that every sample from outside the crop lands on.
    rows = half - (c * xs - s * ys) / config.resolution + 0.5
    cols = half - (s * xs + c * ys) / config.resolution + 0.5
    r0, c0 = np.floor(rows).astype(np.intp), np.floor(cols).astype(np.intp)
    fr, fc = (rows - r0).astype(np.float32), (cols - c0).astype(np.float32)
    padded = np.zeros((3, size + 2, size + 2), dtype=np.float32)
    padded[0] = 1.0
    padded[:, 1:-1, 1:-1] = crop
    flat = padded.reshape(3, -1)
    r0, r1 = np.clip(r0, 0, size + 1), np.clip(r0 + 1, 0, size + 1)
    c0, c1 = np.clip(c0, 0, size + 1), np.clip(c0 + 1, 0, size + 1)
    w = size + 2  # padded row length

    def at(r: npt.NDArray[np.intp], c: npt.NDArray[np.intp]) -> F32Array:
        return np.take(flat, (r * w + c).ravel(), axis=1).reshape(3, size, size)

    top = at(r0, c0) * (1 - fc) + at(r0, c1) * fc
    bottom = at(r1, c0) * (1 - fc) + at(r1, c1) * fc
    return np.asarray(top * (1 - fr) + bottom * fr, dtype=np.float32)
