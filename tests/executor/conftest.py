"""A tiny T-shaped world and scripted policies for executor tests."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pytest

from dialnav.nav import CropConfig, NavOutput, Status
from dialnav.plan import Command
from dialnav.types import OccupancyGrid, Pose2D


def t_world() -> OccupancyGrid:
    """A 20 m hallway along +x (y in [-1.25, 1.25]) with a branch to the left at x ≈ 10 m."""
    res = 0.05
    data = np.full(
        (int(20 / res), int(24 / res)), 100, dtype=np.int8
    )  # y in [-10, 10], x in [-2, 22]

    def carve(x0: float, x1: float, y0: float, y1: float) -> None:
        data[
            int((y0 + 10) / res) : int((y1 + 10) / res), int((x0 + 2) / res) : int((x1 + 2) / res)
        ] = 0

    carve(-1.0, 20.0, -1.25, 1.25)
    carve(8.75, 11.25, -1.25, 9.0)
    return OccupancyGrid(data, res, Pose2D(-2.0, -10.0, 0.0))


class ScriptedPolicy:
    """Answers by call count: ``script(i, command)`` gives the i-th output."""

    def __init__(self, script: Callable[[int, Command], NavOutput]) -> None:
        self.script = script
        self.calls = 0
        self.commands: list[str] = []

    @property
    def crop_config(self) -> CropConfig:
        return CropConfig()

    def predict(self, crop: np.ndarray, command: Command) -> NavOutput:
        self.calls += 1
        self.commands.append(command.name)
        return self.script(self.calls, command)

    def predict_batch(self, crops: np.ndarray, commands: Sequence[Command]) -> list[NavOutput]:
        return [self.predict(c, k) for c, k in zip(crops, commands, strict=True)]


FORWARD = NavOutput(2.0, 0.0, Status.FORWARD)
FAILURE = NavOutput(0.0, 0.0, Status.FAILURE)


@pytest.fixture
def world() -> OccupancyGrid:
    return t_world()
