"""One recording drive → labelled arrays: crops, every command's goal and status, and the facts
evaluation needs (true pose, nearest junction, distance driven)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.data.nav.drive import DriveConfig, MapSource
from dialnav.data.nav.labels import LabelConfig, label_drive
from dialnav.data.nav.scene import DriveScene
from dialnav.data.nav.still import StillConfig, moving_mask
from dialnav.nav.crop import CropConfig, crop_grid

__all__ = ["STORE_CROP", "Recording", "decode_crops", "encode_crops", "record_scene"]

# Stored crops are larger than the policy's 64 × 64 so that training can rotate and shift them
# (augmentation) and still cut a full crop: 96 × 0.2 m reaches 9.6 m, past the 64-crop's corner.
STORE_CROP = CropConfig(size=96, resolution=0.2)

U8Array = npt.NDArray[np.uint8]
F32Array = npt.NDArray[np.float32]


def encode_crops(crops: F32Array) -> U8Array:
    """``(N, 3, S, S)`` fractions → ``(N, 2, S, S)`` uint8 free/occupied (unknown is the rest)."""
    return np.round(np.asarray(crops)[:, 1:] * 255.0).astype(np.uint8)


def decode_crops(stored: U8Array) -> F32Array:
    """Inverse of :func:`encode_crops`: ``(N, 3, S, S)`` float32 unknown/free/occupied."""
    known = stored.astype(np.float32) * (1.0 / 255.0)
    unknown = np.clip(1.0 - known.sum(axis=1, keepdims=True), 0.0, 1.0)
    return np.concatenate([unknown, known], axis=1)


@dataclass(frozen=True, slots=True, eq=False)
class Recording:
    """Arrays of one drive, ``T`` frames; the commands follow ``COMMAND_NAMES``."""

    crops: U8Array = field(repr=False)  # (T, 2, S, S) see encode_crops
    goals: F32Array = field(repr=False)  # (T, 10, 2) metres, robot frame
    status: npt.NDArray[np.int8] = field(repr=False)  # (T, 10) index into STATUSES
    pose: F32Array = field(repr=False)  # (T, 3) estimate x, y, yaw in the map frame
    true_pose: F32Array = field(repr=False)  # (T, 3) ground truth
    stamp: F32Array = field(repr=False)  # (T,) seconds
    odometer: F32Array = field(repr=False)  # (T,) metres driven so far (true path)
    junction: npt.NDArray[np.int16] = field(repr=False)  # (T,) nearest junction index, -1 none
    junction_dist: F32Array = field(repr=False)  # (T,) metres to it (inf when none)

    def arrays(self) -> dict[str, Any]:
        """Name → array, as stored in a shard."""
        return {name: getattr(self, name) for name in self.__slots__}

    def __len__(self) -> int:
        return int(self.crops.shape[0])

    def take(self, keep: npt.NDArray[np.bool_]) -> Recording:
        """The frames where ``keep`` (bool ``(T,)``) is true."""
        return Recording(**{name: value[keep] for name, value in self.arrays().items()})

    def drop_still(self, cfg: StillConfig) -> tuple[Recording, int]:
        """Without the frames that repeat a robot standing still (:func:`moving_mask`, true path
        and heading); also how many were dropped."""
        keep = moving_mask(self.odometer, self.true_pose[:, 2], cfg)
        return self.take(keep), int(np.count_nonzero(~keep))


def record_scene(
    scene: DriveScene,
    source: MapSource,
    *,
    drive: DriveConfig | None = None,
    label: LabelConfig | None = None,
    crop: CropConfig = STORE_CROP,
    tick: Callable[[], None] | None = None,
) -> Recording:
    """Drive ``scene``'s route with ``source``, crop every frame, then label every frame.

    Labels need the whole drive (positions recorded later count too), so they come after the
    drive; ``tick`` is called once per frame recorded (progress).
    """
    crops, poses, truths, stamps = [], [], [], []
    for frame in source.frames(scene, drive or DriveConfig()):
        crops.append(encode_crops(crop_grid(frame.grid, frame.pose, crop)[None])[0])
        poses.append(frame.pose.as_tuple())
        truths.append(frame.true_pose.as_tuple())
        stamps.append(frame.stamp)
        if tick is not None:
            tick()
    pose = np.asarray(poses, dtype=np.float64)
    true_pose = np.asarray(truths, dtype=np.float64)
    goals, status = label_drive(pose, label)
    step = np.hypot(*np.diff(true_pose[:, :2], axis=0).T)
    junctions = scene.junctions.reshape(-1, 2)
    if len(junctions):
        d = np.hypot(
            true_pose[:, None, 0] - junctions[None, :, 0],
            true_pose[:, None, 1] - junctions[None, :, 1],
        )
        nearest = d.argmin(axis=1)
        near_dist = d[np.arange(len(d)), nearest]
    else:
        nearest = np.full(len(pose), -1)
        near_dist = np.full(len(pose), np.inf)
    return Recording(
        crops=np.stack(crops),
        goals=goals,
        status=status,
        pose=pose.astype(np.float32),
        true_pose=true_pose.astype(np.float32),
        stamp=np.asarray(stamps, dtype=np.float32),
        odometer=np.concatenate([[0.0], np.cumsum(step)]).astype(np.float32),
        junction=nearest.astype(np.int16),
        junction_dist=near_dist.astype(np.float32),
    )
