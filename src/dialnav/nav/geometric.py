"""A non-learned policy that reads the crop directly: ray casting for openings (the baseline).

Rays from the robot find how far free space reaches in each bearing. On circles of growing radius
the free bearings form runs; a run narrow enough to be a hallway's cross-section and wide enough for
the robot marks a hallway, and its midpoint approximates the hallway centre there. Each direction's
goal is its best hallway-centre point (the same score the training labels use), and the paper's rule
(:func:`dialnav.nav.semantics.decide`) turns available directions into a status.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError
from dialnav.nav.crop import CropConfig, local_to_crop
from dialnav.nav.output import NavOutput
from dialnav.nav.policy import check_crops, one_hot, register_policy
from dialnav.nav.semantics import (
    FORWARD_HALF_ANGLE,
    SIDE_LIMIT,
    Direction,
    decide,
    direction_of,
    goal_score,
)
from dialnav.plan import Command

__all__ = ["GeometricConfig", "GeometricPolicy"]

F32Array = npt.NDArray[np.float32]


@dataclass(frozen=True, slots=True)
class GeometricConfig:
    """Thresholds of the ray-casting policy."""

    n_rays: int = 120  # bearings, evenly spaced (3° apart)
    max_range: float = 4.9  # metres; goals lie at most this far (labels use positions within 5 m)
    min_range: float = 1.0  # metres; nearer openings are the robot's own spot
    radius_step: float = 0.2  # metres between the circles searched for hallway cross-sections
    min_width: float = 1.0  # metres; narrower openings (doors, gaps) are not hallways
    end_clearance: float = 1.2  # metres; a hallway centre needs this much free space beyond it
    max_span: float = math.radians(100.0)  # wider free arcs are open areas, not cross-sections
    occupied_blocks: float = 0.2  # a ray stops in a cell at least this occupied …
    unknown_blocks: float = 0.6  # … or at least this unknown
    forward_half_angle: float = FORWARD_HALF_ANGLE  # radians; sectors as the labeller's
    side_limit: float = SIDE_LIMIT

    def __post_init__(self) -> None:
        if not 0.0 < self.min_range < self.max_range:
            raise ConfigError(
                f"need 0 < min_range < max_range, got {self.min_range}, {self.max_range}"
            )
        if self.n_rays < 16:
            raise ConfigError(f"n_rays must be ≥ 16, got {self.n_rays}")


@lru_cache(maxsize=8)
def _ray_cells(crop: CropConfig, cfg: GeometricConfig) -> tuple[npt.NDArray[np.intp], F32Array]:
    """Flat crop-cell index of every ray sample ``(n_rays, n_steps)`` and the sample radii."""
    step = 0.5 * crop.resolution
    far = min(cfg.max_range + cfg.end_clearance, crop.half_extent)
    radii = np.arange(step, far + step, step, dtype=np.float64)
    bearings = np.arange(cfg.n_rays) * (2.0 * math.pi / cfg.n_rays)
    x = np.cos(bearings)[:, None] * radii[None, :]
    y = np.sin(bearings)[:, None] * radii[None, :]
    row, col = local_to_crop(x, y, crop)  # works elementwise on arrays
    r = np.clip(np.floor(row).astype(np.intp), 0, crop.size - 1)
    c = np.clip(np.floor(col).astype(np.intp), 0, crop.size - 1)
    return r * crop.size + c, radii.astype(np.float32)


@register_policy("geometric")
@dataclass(frozen=True)
class GeometricPolicy:
    """Ray-casting baseline behind the :class:`~dialnav.nav.policy.NavPolicy` contract."""

    config: GeometricConfig = field(default_factory=GeometricConfig)
    crop: CropConfig = field(default_factory=CropConfig)

    @property
    def crop_config(self) -> CropConfig:
        """The crop this policy reads."""
        return self.crop

    def free_range(self, crop: F32Array) -> F32Array:
        """Metres of free space along each ray, shape ``(n_rays,)``, capped at
        ``max_range + end_clearance`` (or the crop's edge)."""
        cells, radii = _ray_cells(self.crop, self.config)
        unknown = crop[0].reshape(-1)[cells]
        occupied = crop[2].reshape(-1)[cells]
        blocked = (occupied >= self.config.occupied_blocks) | (
            unknown >= self.config.unknown_blocks
        )
        first = np.where(blocked.any(axis=1), blocked.argmax(axis=1), blocked.shape[1])
        reach = np.concatenate([[0.0], radii])[first]  # last free radius before the block
        return np.asarray(reach, dtype=np.float32)

    def goals(self, crop: F32Array) -> dict[Direction, tuple[float, float]]:
        """The best hallway-centre goal of each direction that has one."""
        cfg = self.config
        reach = self.free_range(crop)
        dtheta = 2.0 * math.pi / cfg.n_rays
        best: dict[Direction, tuple[float, tuple[float, float]]] = {}
        for radius in np.arange(cfg.min_range, cfg.max_range + 1e-6, cfg.radius_step):
            open_ = reach >= radius
            if open_.all() or not open_.any():
                continue
            # Runs of open rays on the circle: rotate so that ray 0 closes a run.
            shift = int(np.argmin(open_))
            rolled = np.roll(open_, -shift).astype(np.int8)
            edges = np.diff(np.concatenate([[0], rolled, [0]]))
            for start, stop in zip(
                np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True
            ):
                span = (stop - start) * dtheta
                if span > cfg.max_span or 2.0 * radius * math.sin(0.5 * span) < cfg.min_width:
                    continue
                mid_ray = (shift + (start + stop - 1) // 2) % cfg.n_rays
                if reach[mid_ray] < radius + cfg.end_clearance:
                    continue  # too near a wall ahead: the end of a hallway, not its centre
                mid = (shift + 0.5 * (start + stop - 1)) * dtheta
                point = (float(radius * math.cos(mid)), float(radius * math.sin(mid)))
                direction = direction_of(*point, cfg.forward_half_angle, cfg.side_limit)
                score = goal_score(direction, *point)
                if direction not in best or score > best[direction][0]:
                    best[direction] = (score, point)
        return {d: p for d, (_, p) in best.items()}

    def predict(self, crop: F32Array, command: Command) -> NavOutput:
        """Goal and status for one crop and command."""
        return self.predict_batch(crop[None], [command])[0]

    def predict_batch(self, crops: F32Array, commands: Sequence[Command]) -> list[NavOutput]:
        """Goal and status for each crop and command (one at a time; rays are cheap)."""
        arr = check_crops(crops, self.crop, len(commands))
        one_hot(commands)  # validates the commands before any work
        out: list[NavOutput] = []
        goals: dict[Direction, tuple[float, float]] = {}
        for i, (crop, command) in enumerate(zip(arr, commands, strict=True)):
            if i == 0 or not np.array_equal(crop, arr[i - 1]):  # one map, many commands: once
                goals = self.goals(crop)
            out.append(decide(command, goals))
        return out
