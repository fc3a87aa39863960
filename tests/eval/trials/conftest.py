"""Fixtures for trial tests: tiny hand-drawn buildings with their hallway graphs, fake runs."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pytest
from tests.world.shapes import PLUS, TEE, corridor_world

from dialnav.plan import Plan
from dialnav.types import FloatArray, Pose2D
from dialnav.world import HallwayGraph, World, extract_topology

NORTH = math.pi / 2


@dataclass(frozen=True)
class Building:
    world: World
    graph: HallwayGraph


@pytest.fixture(scope="session")
def tee() -> Building:
    """A T: a stem from the south (x = 15) meeting an east-west hallway at y = 15; 2 m wide."""
    world = corridor_world(TEE)
    return Building(world, extract_topology(world))


@pytest.fixture(scope="session")
def plus() -> Building:
    """A 4-way crossing of two 2 m hallways at (15, 15)."""
    world = corridor_world(PLUS)
    return Building(world, extract_topology(world))


@dataclass(frozen=True)
class FakeRun:
    """An ``AgentRun`` as scoring and the runner read it."""

    plan: Plan
    final_pose: Pose2D
    robot_report: str = "done"
    collisions: int = 0
    transcript: tuple[tuple[str, str], ...] = ()
    commands: tuple[str, ...] = ()
    log: tuple[object, ...] = ()
    reason: str = ""
    trajectory: FloatArray = field(default_factory=lambda: np.zeros((0, 3)))
    sim_time: float = 0.0
    wall_time: float = 0.0
