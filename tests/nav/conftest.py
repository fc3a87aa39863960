"""Shared pieces of the policy tests: drawn crops of each junction kind, a random-weight CNN."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pytest

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import CropConfig, crop_grid
from dialnav.types import Pose2D

CFG = CropConfig()

# Each scene: halls, and the robot pose to crop at (map frame).
SCENES = {
    # mid-hallway of a long straight hallway
    "hallway": ([Hall(0, 0, 30, 0, 2.0)], Pose2D(12.0, 0.0, 0.0)),
    # at the centre of the end of a T: the hallway ends, branches left and right
    "t-end": ([Hall(0, 0, 15, 0, 2.0), Hall(15, -10, 15, 10, 2.0)], Pose2D(15.0, 0.0, 0.0)),
    # at the centre of an elbow turning right
    "elbow-right": ([Hall(0, 0, 15, 0, 2.0), Hall(15, 0, 15, -10, 2.0)], Pose2D(15.0, 0.0, 0.0)),
    # 1.8 m before the end wall of a dead end (route ends 2 m before it)
    "dead-end": ([Hall(0, 0, 15, 0, 2.0)], Pose2D(14.2, 0.0, 0.0)),
    # at the centre of a branch on the left of a straight hallway
    "branch-left": ([Hall(0, 0, 30, 0, 2.0), Hall(15, 0, 15, 10, 2.0)], Pose2D(15.0, 0.0, 0.0)),
    # the same seen driving the other way: the branch is on the right
    "branch-right": (
        [Hall(0, 0, 30, 0, 2.0), Hall(15, 0, 15, 10, 2.0)],
        Pose2D(15.0, 0.0, math.pi),
    ),
}


def scene_crop(name: str) -> npt.NDArray[np.float32]:
    """The crop of one :data:`SCENES` entry."""
    halls, pose = SCENES[name]
    return crop_grid(draw_halls(halls), pose, CFG)


def export_random_cnn(path: Path, extra: dict[str, Any]) -> Path:
    """Write an ONNX artefact of the real network with random weights and metadata ``extra``."""
    pytest.importorskip("torch")
    pytest.importorskip("onnx")
    import torch

    from dialnav.train.nav import ModelArgs, build_model, export_model

    args = ModelArgs()
    with torch.random.fork_rng():  # the same weights whatever ran before (and no seed leaks out)
        torch.manual_seed(0)
        model = build_model(args)
    return export_model(model, args, extra, path)


@pytest.fixture(scope="session")
def random_cnn(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An ONNX artefact of the real network with random weights (contract tests, no training)."""
    path = tmp_path_factory.mktemp("cnn") / "random.onnx"
    return export_random_cnn(path, {"note": "random weights"})
