"""Planner benchmark: replanning cost, and driving to random goals in the simulator with SLAM.

1. Replanning cost on a fully known 60 × 60 m test building (costmap + MCP search per replan) at
   the default planning resolution, against the baseline of planning on the full-resolution
   (0.05 m) costmap in the same process.
2. Driving: random reachable goals in ``office-test-v0`` buildings (one per building) and in the
   two real maps from ``../shared/maps`` (skipped when absent), each driven by the navigator on the
   robot's own SLAM map. Prints the success rate, collisions, mean simulated and wall time per
   goal, and the driven distance against the baseline of the shortest path on the true map
   (planned in the same process). A goal is *reachable* when a path joins it to the start through
   free cells at least ``CLEARANCE`` m from any wall or unknown cell (passages >= 1.0 m wide for
   a 0.67 m wide robot), and start and goal have ``START_CLEARANCE`` (the robot fits at any yaw).
3. Unreachable goals (free cells cut off from the start even for a path that grazes the walls,
   i.e. through no gap as wide as the robot): the share reported ``blocked``.

``python -m benchmarks planner`` runs a reduced count; ``python -m benchmarks.bench_planner
--goals 200`` runs the full measurement (``--sets`` picks office / willow / gdc).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage

from benchmarks.common import report_ratio
from dialnav.navigation import (
    CostmapConfig,
    MCPPlanner,
    NavigatorConfig,
    NavStatus,
    build_costmap,
    drive,
)
from dialnav.types import OccupancyGrid, Pose2D
from dialnav.world import load_map, make_world

MAPS = Path(__file__).resolve().parents[1] / "../shared/maps"
REAL = {
    "willow": MAPS / "willow_garage/willow.yaml",
    "gdc": MAPS / "ut_gdc_floor2/gdc2.yaml",
}
CLEARANCE = 0.5  # m, free space around a reachable path
# m around a start and a goal: the robot's circumscribed radius, so it fits there at any yaw.
START_CLEARANCE = 0.6
# An unreachable goal is cut off even for paths this close to walls: narrower than the robot.
CUT_OFF = 0.5 * NavigatorConfig().footprint.width
MIN_DISTANCE = 5.0  # m between start and goal
TIMEOUT = 600.0  # s of simulated time per goal
MAX_BUILDINGS_PER_GOAL = 10  # buildings tried per office goal wanted, at most


@dataclass(frozen=True)
class Trial:
    """One start/goal pair in one truth grid."""

    name: str
    grid: OccupancyGrid
    start: Pose2D
    goal: Pose2D


def _clearance(grid: OccupancyGrid) -> np.ndarray:
    """Metres from each free cell's centre to the nearest edge of a wall or unknown cell."""
    free = grid.data == OccupancyGrid.FREE
    return np.maximum(ndimage.distance_transform_edt(free) - 0.5, 0.0) * grid.resolution


def sample_trials(
    name: str, grid: OccupancyGrid, rng: np.random.Generator, count: int, *, reachable: bool
) -> list[Trial]:
    """``count`` start/goal pairs, goals reachable from the start or (``reachable=False``) not."""
    clear = _clearance(grid)
    passable = clear >= (CLEARANCE if reachable else CUT_OFF)
    labels, _ = ndimage.label(passable, structure=np.ones((3, 3)))
    starts = np.argwhere(clear >= START_CLEARANCE)
    goals = np.argwhere(clear >= START_CLEARANCE)
    trials: list[Trial] = []
    for _ in range(200_000):
        if len(trials) == count or not starts.size:
            break
        a, b = starts[rng.integers(len(starts))], goals[rng.integers(len(goals))]
        same = labels[a[0], a[1]] == labels[b[0], b[1]]
        if same != reachable:
            continue
        sx, sy = grid.cell_to_world(int(a[0]), int(a[1]))
        gx, gy = grid.cell_to_world(int(b[0]), int(b[1]))
        if math.hypot(gx - sx, gy - sy) < MIN_DISTANCE:
            continue
        start = Pose2D(sx, sy, float(rng.uniform(-math.pi, math.pi)))
        trials.append(Trial(name, grid, start, Pose2D(gx, gy)))
    return trials


def _sets(names: list[str], count: int, seed: int, *, reachable: bool) -> dict[str, list[Trial]]:
    rng = np.random.default_rng(seed)
    out: dict[str, list[Trial]] = {}
    if "office" in names:
        # One goal per building, building after building, until there are ``count`` (not every
        # building has a place cut off from the rest, so unreachable goals may need more).
        trials: list[Trial] = []
        for i in range(MAX_BUILDINGS_PER_GOAL * count):
            if len(trials) == count:
                break
            grid = make_world("office-test-v0", i).grid
            trials += sample_trials(f"office-test-v0-{i}", grid, rng, 1, reachable=reachable)
        out["office-test-v0"] = trials
    for key, path in REAL.items():
        if key in names and path.is_file():
            grid = load_map(path).grid
            out[key] = sample_trials(key, grid, rng, count, reachable=reachable)
    return out


def _shortest(trial: Trial) -> float:
    """Length (m) of the planner's path on the true map: the baseline for the driven distance."""
    cfg = NavigatorConfig()
    points = ((trial.start.x, trial.start.y), (trial.goal.x, trial.goal.y))
    costmap = build_costmap(trial.grid, cfg.footprint, cfg.costmap, include=points)
    path = MCPPlanner().plan(costmap, *points)
    return path.length if path is not None else math.nan


def bench_replanning(seed: int) -> None:
    """Mean ms per replan on a fully known building: default resolution vs full resolution."""
    grid = make_world("office-test-v0", 5).grid
    rng = np.random.default_rng(seed)
    pairs = [(t.start, t.goal) for t in sample_trials("b5", grid, rng, 15, reachable=True)]
    cfg = NavigatorConfig()
    print(
        f"replanning on a fully known {grid.width * grid.resolution:.0f} x "
        f"{grid.height * grid.resolution:.0f} m floor at {grid.resolution} m, {len(pairs)} plans:"
    )
    # CPU time of this process, so that other load on the machine does not count.
    times = {}
    for res in (cfg.costmap.resolution, grid.resolution):
        costmap_cfg = CostmapConfig(resolution=res)
        began = time.process_time()
        for s, g in pairs:
            points = ((s.x, s.y), (g.x, g.y))
            cm = build_costmap(grid, cfg.footprint, costmap_cfg, include=points)
            MCPPlanner().plan(cm, *points)
        times[res] = (time.process_time() - began) / len(pairs) * 1e3
    fast, full = times[cfg.costmap.resolution], times[grid.resolution]
    report_ratio(
        f"replan (costmap + search) at {cfg.costmap.resolution} m vs baseline at "
        f"{grid.resolution} m (CPU ms, lower is better)",
        fast,
        full,
        "ms",
    )
    print(f"  -> {1e3 / fast:.0f} replans per CPU-second at {cfg.costmap.resolution} m")


@dataclass(frozen=True)
class Outcome:
    """What driving one trial gave."""

    trial: Trial
    status: NavStatus
    reason: str
    collisions: int
    sim: float  # s simulated
    wall: float  # s
    cpu: float  # s of the driving process's CPU
    driven: float  # m, ground truth
    shortest: float  # m, the baseline path on the true map (reached goals only; else nan)


def drive_trial(job: tuple[Trial, int]) -> Outcome:
    """Drive one trial with the simulator seeded by ``job[1]`` (a worker process runs this)."""
    trial, seed = job
    began, began_cpu = time.perf_counter(), time.process_time()
    report = drive(trial.grid, trial.start, trial.goal, seed=seed, timeout=TIMEOUT)
    wall, cpu = time.perf_counter() - began, time.process_time() - began_cpu
    status = report.result.status
    return Outcome(
        trial,
        status,
        report.result.reason,
        report.collisions,
        report.sim_time,
        wall,
        cpu,
        report.true_distance,
        _shortest(trial) if status is NavStatus.REACHED else math.nan,
    )


def _outcomes(trials: list[Trial], workers: int) -> Iterator[Outcome]:
    """Every trial driven, in order, by ``workers`` processes (1: in this process)."""
    jobs = [(trial, i) for i, trial in enumerate(trials)]
    if workers <= 1:
        yield from map(drive_trial, jobs)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        yield from pool.map(drive_trial, jobs)


def bench_driving(
    sets: dict[str, list[Trial]], *, reachable: bool, verbose: bool, workers: int = 1
) -> None:
    """Drive every trial; print per-set outcome counts, collisions, times and distance ratio."""
    for name, trials in sets.items():
        if not trials:
            print(f"{name}: no {'reachable' if reachable else 'unreachable'} goals found")
            continue
        counts: dict[NavStatus, int] = dict.fromkeys(NavStatus, 0)
        collisions, sim, wall, cpu, driven, shortest = 0, 0.0, 0.0, 0.0, 0.0, 0.0
        want = NavStatus.REACHED if reachable else NavStatus.BLOCKED
        for out in _outcomes(trials, workers):
            counts[out.status] += 1
            collisions += out.collisions
            sim += out.sim
            wall += out.wall
            cpu += out.cpu
            if reachable and out.status is NavStatus.REACHED:
                driven += out.driven
                shortest += out.shortest
            if verbose or out.status is not want or out.collisions:
                t = out.trial
                print(
                    f"  {t.name} {t.start.as_tuple()} -> ({t.goal.x:.2f}, {t.goal.y:.2f}): "
                    f"{out.status} ({out.reason}), {out.collisions} collisions, "
                    f"{out.sim:.0f} s sim, {out.wall:.1f} s",
                    flush=True,
                )
        n = max(len(trials), 1)
        kind = "reachable" if reachable else "unreachable"
        outcome = ", ".join(f"{s} {c}" for s, c in counts.items() if c)
        print(
            f"{name}: {len(trials)} {kind} goals: {want} {counts[want]}/{len(trials)} "
            f"({100.0 * counts[want] / n:.1f}%) [{outcome}], collisions {collisions}, "
            f"mean {sim / n:.1f} s sim, {wall / n:.2f} s wall and {cpu / n:.2f} s CPU per goal "
            f"({sim / max(cpu, 1e-9):.1f}x real time per CPU second)",
            flush=True,
        )
        if reachable and shortest > 0:
            report_ratio(
                f"  {name} distance driven to reached goals vs baseline shortest path on the "
                "true map (m, lower is better)",
                driven,
                shortest,
                "m",
            )


def main(argv: list[str] | None = None) -> None:
    """Replanning cost, then reachable and unreachable goals per map set."""
    parser = argparse.ArgumentParser(prog="bench_planner")
    parser.add_argument("--goals", type=int, default=5, help="reachable goals per map set")
    parser.add_argument("--unreachable", type=int, default=2, help="unreachable goals per set")
    parser.add_argument("--sets", default="office,willow,gdc", help="map sets to drive in")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--verbose", action="store_true", help="print every goal")
    parser.add_argument(
        "--workers", type=int, default=1, help="processes driving goals in parallel"
    )
    args = parser.parse_args(argv or [])
    names = args.sets.split(",")
    bench_replanning(args.seed)
    bench_driving(
        _sets(names, args.goals, args.seed, reachable=True),
        reachable=True,
        verbose=args.verbose,
        workers=args.workers,
    )
    if args.unreachable:
        bench_driving(
            _sets(names, args.unreachable, args.seed + 1, reachable=False),
            reachable=False,
            verbose=args.verbose,
            workers=args.workers,
        )


if __name__ == "__main__":
    main(sys.argv[1:])
