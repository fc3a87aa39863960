"""SLAM on dialnav.world buildings and on the real maps in ../shared/maps (skipped if absent)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dialnav.errors import RobotError
from dialnav.mapping import Slam, absolute_trajectory_error, align_se2, map_agreement
from dialnav.sim import Simulator, WaypointFollower
from dialnav.world import (
    World,
    coverage_route,
    extract_topology,
    load_map,
    make_world,
    sample_start,
)

MAPS = Path(__file__).resolve().parents[2] / "../shared/maps"
REAL = {
    "willow": MAPS / "willow_garage/willow.yaml",
    "gdc": MAPS / "ut_gdc_floor2/gdc2.yaml",
}


def _world(name: str) -> World:
    if name == "office-test-v0":
        return make_world("office-test-v0", 3)
    if not REAL[name].is_file():
        pytest.skip(f"real map {REAL[name]} not present")
    return load_map(REAL[name])


@pytest.mark.parametrize("name", ["office-test-v0", "willow", "gdc"])
def test_slam_along_hallways_of_a_building(name: str) -> None:
    world = _world(name)
    graph = extract_topology(world)
    for k in range(20):  # a hallway centre can be too tight for the footprint on real maps
        start = sample_start(graph, np.random.default_rng(k))
        try:
            sim = Simulator(world.grid, start, seed=2)
            break
        except RobotError:
            continue
    route = coverage_route(graph, start, spacing=1.0)
    driver = WaypointFollower([(p.x, p.y) for p in route], loop=False, tolerance=0.6)
    slam = Slam()
    estimate, truth = [], []
    while sim.distance < 20.0 and not driver.done:
        for scan in sim.step(driver.command(sim.true_pose), 0.1):
            estimate.append(slam.update(scan, sim.odometry()))
            truth.append(sim.true_pose)
    assert sim.distance > 10.0
    frame = align_se2(estimate, truth)
    assert absolute_trajectory_error(estimate, truth) < 0.05
    assert max(frame.compose(e).distance_to(t) for e, t in zip(estimate, truth, strict=True)) < 0.1
    agreement = map_agreement(slam.map(), world.grid, estimate_to_truth=frame)
    assert agreement.precision > 0.95
    assert agreement.recall > 0.3  # willow's walls are 0.1 m cells, seen only in part
