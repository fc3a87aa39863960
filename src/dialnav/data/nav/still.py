"""Frames of a robot standing still: repeats that carry no new information, dropped from datasets.

A recording drive that gets stuck (against a wall, in a turn it cannot finish) goes on recording
at 10 Hz: the same place, the same map, the same labels, thousands of times. Kept, those repeats
outweigh whole buildings — one stuck spot taught a network most of its corner transitions. A frame
is kept only when the robot has driven or turned enough since the last *kept* frame, so a slow
creep still adds a frame every ``min_move_m`` while a stuck robot adds none.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError, DataError

__all__ = ["StillConfig", "moving_mask"]


@dataclass(frozen=True, slots=True)
class StillConfig:
    """When a frame repeats the last kept one. The defaults keep every frame of the recording
    drive in motion (1 m/s and 1 rad/s at 10 Hz move 0.1 m or 5.7° a frame); 0 and 0 keep all."""

    min_move_m: float = 0.05  # true path driven since the last kept frame (odometer)
    min_turn_deg: float = 2.0  # true heading change since the last kept frame

    def __post_init__(self) -> None:
        if not (self.min_move_m >= 0 and self.min_turn_deg >= 0):
            raise ConfigError(
                f"min_move_m and min_turn_deg must be ≥ 0, got {self.min_move_m}, "
                f"{self.min_turn_deg}"
            )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (recorded in a dataset's manifest)."""
        return asdict(self)


def moving_mask(
    odometer: npt.ArrayLike, yaw: npt.ArrayLike, cfg: StillConfig | None = None
) -> npt.NDArray[np.bool_]:
    """Which of ``T`` frames to keep: the first, then each that lies ``cfg.min_move_m`` of path
    (``odometer``, m) or ``cfg.min_turn_deg`` of heading (``yaw``, rad) past the last kept one."""
    cfg = cfg or StillConfig()
    odo = np.asarray(odometer, dtype=np.float64)
    heading = np.unwrap(np.asarray(yaw, dtype=np.float64))
    if odo.shape != heading.shape or odo.ndim != 1:
        raise DataError(
            f"odometer and yaw must be (T,) arrays of one length, got {odo.shape}, {heading.shape}"
        )
    keep = np.zeros(len(odo), dtype=bool)
    if not len(odo):
        return keep
    turn = math.radians(cfg.min_turn_deg)
    last = 0
    keep[0] = True
    for i in range(1, len(odo)):
        if odo[i] - odo[last] >= cfg.min_move_m or abs(heading[i] - heading[last]) >= turn:
            keep[i] = True
            last = i
    return keep
