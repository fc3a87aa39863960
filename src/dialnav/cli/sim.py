"""``dialnav sim drive``: drive to a goal in the simulator, SLAM in the loop, and report."""

from __future__ import annotations

import argparse
import math
import sys
import time
from typing import Any

from dialnav.cli.common import print_json
from dialnav.cli.registry import Runner, command
from dialnav.navigation import DriveReport, DriveStep, NavigatorConfig, drive
from dialnav.types import Pose2D
from dialnav.world import load_map

DESCRIPTION = """\
Load a map_server map as the true world, put the simulated robot at --start and drive it to
--goal with the navigator (global planner + controller) on the map its own SLAM builds. Prints
the result (reached / blocked / timed_out), the distance driven, collisions, the SLAM pose error
(ATE: RMSE of SLAM vs true positions), and the simulated and wall time. Poses are x,y[,yaw] in
metres and radians in the map's frame; a goal yaw is only checked when given.

Exit status: 0 when the goal was reached, 1 when it was not (blocked or timed out), 2 for bad
input (a pose that does not parse, a start in a wall, a goal off the map, a map that fails to
load).

examples:
  dialnav sim drive --map ../shared/maps/willow_garage/willow.yaml --start 30.8,45.4,0 \\
      --goal 22.7,21.1
  dialnav sim drive --map maps/test/office-test-v0-0000.yaml --start 20,53,0 --goal 10,46.6,1.57
  dialnav sim drive --map M.yaml --start 2,3,0 --goal 8,3 --seed 4 --timeout 120 --json
"""


def parse_pose(text: str, *, yaw_required: bool) -> tuple[Pose2D, bool]:
    """``x,y`` or ``x,y,yaw`` as a pose, and whether the yaw was given."""
    parts = [p.strip() for p in text.split(",")]
    shape = "x,y,yaw" if yaw_required else "x,y or x,y,yaw"
    if len(parts) not in ((3,) if yaw_required else (2, 3)):
        raise argparse.ArgumentTypeError(f"expected {shape} (metres, radians), got {text!r}")
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected {shape} as numbers (metres, radians), got {text!r}"
        ) from None
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected finite numbers for {shape}, got {text!r}")
    yaw = values[2] if len(values) == 3 else 0.0
    return Pose2D(values[0], values[1], yaw), len(values) == 3


def _start(text: str) -> Pose2D:
    return parse_pose(text, yaw_required=True)[0]


def _goal(text: str) -> tuple[Pose2D, bool]:
    return parse_pose(text, yaw_required=False)


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text!r}")
    return value


def summary(report: DriveReport, wall: float) -> dict[str, Any]:
    """The JSON-ready summary ``dialnav sim drive`` prints."""
    r = report.result
    return {
        "result": str(r.status),
        "reason": r.reason,
        "distance_travelled_m": round(report.true_distance, 3),
        "planned_length_m": round(r.path_length, 3),
        "collisions": report.collisions,
        "ate_m": round(report.ate_rmse, 4),
        "sim_time_s": round(report.sim_time, 2),
        "wall_time_s": round(wall, 3),
        "replans": r.replans,
        "recoveries": r.recoveries,
    }


class _Progress:
    """Simulated time on standard error while driving (only on a terminal)."""

    def __init__(self) -> None:
        self.enabled = sys.stderr.isatty()
        self._last = -1.0

    def __call__(self, step: DriveStep) -> None:
        if self.enabled and step.t - self._last >= 1.0:
            self._last = step.t
            p = step.true_pose
            print(f"\r  t={step.t:6.1f} s  at ({p.x:6.2f}, {p.y:6.2f})", end="", file=sys.stderr)

    def close(self) -> None:
        if self.enabled and self._last >= 0:
            print("\r" + " " * 40 + "\r", end="", file=sys.stderr)


@command("sim", "drive", help="drive to a goal in the simulator with SLAM", description=DESCRIPTION)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--map", required=True, help="map_server YAML of the true world")
    parser.add_argument("--start", required=True, type=_start, help="start pose x,y,yaw")
    parser.add_argument("--goal", required=True, type=_goal, help="goal x,y or x,y,yaw")
    parser.add_argument("--seed", type=int, default=0, help="seed of odometry and LiDAR noise")
    parser.add_argument(
        "--timeout", type=_positive, default=None, help="deadline in simulated seconds"
    )
    parser.add_argument("--json", action="store_true", help="print one line of JSON")

    def run(args: argparse.Namespace) -> int:
        world = load_map(args.map)
        goal, use_yaw = args.goal
        progress = _Progress()
        began = time.perf_counter()
        try:
            report = drive(
                world.grid,
                args.start,
                goal,
                use_yaw=use_yaw,
                timeout=args.timeout,
                config=NavigatorConfig(),
                seed=args.seed,
                observer=progress,
            )
        finally:
            progress.close()
        info = summary(report, time.perf_counter() - began)
        if args.json:
            print_json(info)
        else:
            speed = info["sim_time_s"] / info["wall_time_s"] if info["wall_time_s"] else 0.0
            print(f"result:      {info['result']} ({info['reason']})")
            print(
                f"path length: {info['distance_travelled_m']:.2f} m driven "
                f"(first plan {info['planned_length_m']:.2f} m)"
            )
            print(f"collisions:  {info['collisions']}")
            print(f"ATE:         {info['ate_m']:.3f} m (SLAM vs true position RMSE)")
            print(f"sim time:    {info['sim_time_s']:.1f} s")
            print(f"wall time:   {info['wall_time_s']:.2f} s ({speed:.1f}x real time)")
        return 0 if report.result.reached else 1

    return run
