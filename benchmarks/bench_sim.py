"""Simulator speed with SLAM on, on a 60 × 60 m office floor, against ir-sim as the anchor.

Prints simulated seconds per wall-clock second (× real time) on one CPU core for: the dialnav
simulator alone, the simulator with SLAM updating at 10 Hz, and ir-sim (``pip install
ir-sim``) driving the same robot with a 360-beam LiDAR along the same route.
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from benchmarks.common import machine_note
from dialnav.mapping import Slam, SlamConfig
from dialnav.sim import Simulator, WaypointFollower
from dialnav.types import OccupancyGrid, Pose2D

RES = 0.05
SIZE = 60.0  # m, the floor is SIZE × SIZE
CORRIDOR = 2.4  # m
PITCH = (SIZE - CORRIDOR) / 3  # m between corridor edges: a 4 × 4 grid of hallways
CENTRES = [i * PITCH + CORRIDOR / 2 for i in range(4)]  # hallway centre lines, m
START = Pose2D(CENTRES[0], CENTRES[0], 0.0)
# A serpentine through the hallways and back down the west one (345 m a lap).
ROUTE = [
    (CENTRES[3], CENTRES[0]),
    (CENTRES[3], CENTRES[1]),
    (CENTRES[0], CENTRES[1]),
    (CENTRES[0], CENTRES[2]),
    (CENTRES[3], CENTRES[2]),
    (CENTRES[3], CENTRES[3]),
    (CENTRES[0], CENTRES[3]),
    (CENTRES[0], CENTRES[0]),
]


def office_floor() -> OccupancyGrid:
    """A 60 × 60 m floor: a 4 × 4 grid of 2.4 m hallways between solid blocks, with door
    recesses along the block faces and a few pillars; unknown outside the walls."""
    margin = 1.0
    n = round((SIZE + 2 * margin) / RES)
    data = np.full((n, n), OccupancyGrid.UNKNOWN, dtype=np.int8)

    def fill(x0: float, y0: float, x1: float, y1: float, value: int) -> None:
        c0, c1 = round((x0 + margin) / RES), round((x1 + margin) / RES)
        r0, r1 = round((y0 + margin) / RES), round((y1 + margin) / RES)
        data[r0:r1, c0:c1] = value

    fill(-0.2, -0.2, SIZE + 0.2, SIZE + 0.2, OccupancyGrid.OCCUPIED)
    fill(0, 0, SIZE, SIZE, OccupancyGrid.FREE)
    rng = np.random.default_rng(60)
    for i in range(3):
        for j in range(3):
            x0, y0 = i * PITCH + CORRIDOR, j * PITCH + CORRIDOR
            x1, y1 = x0 + PITCH - CORRIDOR, y0 + PITCH - CORRIDOR
            fill(x0, y0, x1, y1, OccupancyGrid.OCCUPIED)
            for side in range(4):  # door recesses, 1 m wide and 0.4 m deep, irregularly spaced
                for t in np.sort(rng.uniform(1.5, PITCH - CORRIDOR - 2.5, 3)):
                    if side == 0:
                        fill(x0 + t, y0, x0 + t + 1.0, y0 + 0.4, OccupancyGrid.FREE)
                    elif side == 1:
                        fill(x0 + t, y1 - 0.4, x0 + t + 1.0, y1, OccupancyGrid.FREE)
                    elif side == 2:
                        fill(x0, y0 + t, x0 + 0.4, y0 + t + 1.0, OccupancyGrid.FREE)
                    else:
                        fill(x1 - 0.4, y0 + t, x1, y0 + t + 1.0, OccupancyGrid.FREE)
    for cx in CENTRES[1:3]:  # bins against hallway walls
        fill(cx + 0.7, 6.0, cx + 1.1, 6.4, OccupancyGrid.OCCUPIED)
        fill(8.0, cx - 1.1, 8.4, cx - 0.7, OccupancyGrid.OCCUPIED)
    return OccupancyGrid(data, RES, Pose2D(-margin, -margin, 0.0))


@dataclass
class DriveResult:
    """What a scripted drive produced; poses are sampled at every LiDAR sweep."""

    sim_time: float  # s, simulated
    wall_time: float  # s
    distance: float  # m, true
    collisions: int
    estimate: list[Pose2D] = field(default_factory=list)
    truth: list[Pose2D] = field(default_factory=list)
    odometry: list[Pose2D] = field(default_factory=list)
    stamps: list[float] = field(default_factory=list)
    slam: Slam | None = None

    @property
    def real_time_factor(self) -> float:
        """Simulated seconds per wall-clock second."""
        return self.sim_time / self.wall_time


def drive(
    world: OccupancyGrid,
    distance: float,
    *,
    slam_config: SlamConfig | None = None,
    with_slam: bool = True,
    seed: int = 1,
    on_sweep: Callable[[Simulator, Slam | None], None] | None = None,
) -> DriveResult:
    """Drive the route for ``distance`` m at 10 Hz control, SLAM updated on every sweep."""
    sim = Simulator(world, START, seed=seed)
    slam = Slam(slam_config) if with_slam else None
    driver = WaypointFollower(ROUTE)
    out = DriveResult(0.0, 0.0, 0.0, 0)
    start = time.perf_counter()
    while sim.distance < distance:
        for scan in sim.step(driver.command(sim.true_pose), 0.1):
            odom = sim.odometry()
            if slam is not None:
                out.estimate.append(slam.update(scan, odom))
            out.truth.append(sim.true_pose)
            out.odometry.append(odom)
            out.stamps.append(scan.stamp)
            if on_sweep is not None:
                on_sweep(sim, slam)
    out.wall_time = time.perf_counter() - start
    out.sim_time, out.distance, out.collisions, out.slam = (
        sim.time,
        sim.distance,
        sim.collisions,
        slam,
    )
    return out


def _irsim_world(world: OccupancyGrid, folder: Path, seconds: float) -> Path:
    """Write the floor as an ir-sim world (YAML + PNG obstacle map) with the same robot."""
    from PIL import Image

    # Only the walls' skin (blocked cells beside free ones): ir-sim turns every occupied cell into
    # a shapely outline, and a solid 60 m floor takes it minutes to build. The skin stops every
    # ray and every robot the solid walls would.
    free = world.data == OccupancyGrid.FREE
    padded = np.pad(free, 1)
    beside = padded[:-2, 1:-1] | padded[2:, 1:-1] | padded[1:-1, :-2] | padded[1:-1, 2:]
    wall = ~free & beside
    Image.fromarray(np.where(wall[::-1], 0, 255).astype(np.uint8)).save(folder / "floor.png")
    width, height = world.width * world.resolution, world.height * world.resolution
    steps = round(seconds / 0.1)
    text = f"""
world:
  height: {height}
  width: {width}
  step_time: 0.1
  sample_time: 0.1
  offset: [{world.origin.x}, {world.origin.y}]
  collision_mode: stop
  obstacle_map: {folder / "floor.png"}
  max_steps: {steps + 10}
robot:
  - kinematics: {{name: diff}}
    shape: {{name: rectangle, length: 0.99, width: 0.67}}
    state: [{START.x}, {START.y}, {START.yaw}]
    vel_max: [1.0, 2.0]
    acce: [3.0, 6.0]
    sensors:
      - name: lidar2d
        range_min: 0.1
        range_max: 25
        angle_range: {2 * math.pi}
        number: 360
        noise: true
        std: 0.01
"""
    path = folder / "world.yaml"
    path.write_text(text, encoding="utf-8")
    return path


@dataclass
class Rate:
    """Simulated seconds per wall-clock second and per CPU second of this process."""

    wall: float
    cpu: float


def irsim_rate(world: OccupancyGrid, seconds: float) -> tuple[Rate | None, str]:
    """ir-sim's speed on the same drive (same robot, LiDAR and route), or None and why not."""
    try:
        import irsim
    except ImportError as err:
        return None, f"ir-sim is not installed ({err}); pip install ir-sim==2.12.0"
    driver = WaypointFollower(ROUTE)
    with tempfile.TemporaryDirectory() as tmp:
        env = irsim.make(
            str(_irsim_world(world, Path(tmp), seconds)), display=False, log_level="ERROR"
        )
        steps = round(seconds / 0.1)
        wall, cpu = time.perf_counter(), time.process_time()
        for _ in range(steps):
            x, y, yaw = (float(v) for v in np.asarray(env.get_robot_state()).ravel()[:3])
            cmd = driver.command(Pose2D(x, y, yaw))
            env.step(np.array([[cmd.linear], [cmd.angular]]))
            env.get_lidar_scan()
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    version = getattr(getattr(irsim, "version", None), "__version__", "?")
    return Rate(steps * 0.1 / wall, steps * 0.1 / cpu), f"ir-sim {version}"


def timed_drive(
    world: OccupancyGrid, distance: float, *, with_slam: bool
) -> tuple[Rate, DriveResult]:
    """:func:`drive`, timed on the wall clock and in CPU time (the machine may be shared)."""
    cpu = time.process_time()
    result = drive(world, distance, with_slam=with_slam)
    cpu = time.process_time() - cpu
    return Rate(result.real_time_factor, result.sim_time / cpu), result


def main() -> None:
    """Print × real time for dialnav (with and without SLAM) and for ir-sim, on one core."""
    print(machine_note())
    if hasattr(os, "sched_setaffinity"):
        cores = os.sched_getaffinity(0)
        os.sched_setaffinity(0, {min(cores)})
        try:
            print(f"one core: pinned to CPU {min(cores)}; load average {os.getloadavg()[0]:.1f}")
            _measure()
        finally:
            os.sched_setaffinity(0, cores)  # later benchmarks in this process get them back
    else:
        print("one core: not pinned (no sched_setaffinity here)")
        _measure()


def _measure() -> None:
    world = office_floor()
    drive(world, 3.0)  # compile the kernels (numba caches them on disk for later runs)
    sim_only, _ = timed_drive(world, 200.0, with_slam=False)
    with_slam, run = timed_drive(world, 200.0, with_slam=True)
    print(
        f"floor {world.width * RES:.0f} × {world.height * RES:.0f} m, 360-beam 25 m LiDAR at "
        f"10 Hz, 10 Hz control, {run.distance:.0f} m in {run.sim_time:.0f} s simulated"
    )
    print("× real time        wall clock   per CPU second")
    print(f"dialnav sim        {sim_only.wall:10.1f}   {sim_only.cpu:10.1f}")
    print(f"dialnav sim+SLAM   {with_slam.wall:10.1f}   {with_slam.cpu:10.1f}   (bar: 50×)")
    anchor, note = irsim_rate(world, 3.0)
    if anchor is None:
        print(f"ir-sim anchor: unavailable — {note}")
        return
    print(f"ir-sim, no SLAM    {anchor.wall:10.1f}   {anchor.cpu:10.1f}   ({note}, 3 s simulated)")
    print(
        f"dialnav sim+SLAM vs ir-sim: {with_slam.wall / anchor.wall:.0f}× (wall), "
        f"{with_slam.cpu / anchor.cpu:.0f}× (CPU)"
    )


if __name__ == "__main__":
    main()
