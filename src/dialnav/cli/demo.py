"""``dialnav demo``: the main job on a built-in test-family building and dialogue.

The robot asks the way to the laser lab, gets partial directions, asks a follow-up question,
then drives through a building of the held-out test family on its own SLAM map; the dialogue and
outcome are printed and the drive is written as an animated replay.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from dialnav.agent import Agent, DriveTick, ScriptedPerson
from dialnav.cli.common import write_json_atomic
from dialnav.cli.registry import Runner, command
from dialnav.cli.trial import print_outcome, trial_record
from dialnav.dialogue import PARSERS, default_parser
from dialnav.types import Pose2D
from dialnav.world import make_world

# The built-in trial: a test-family building, a start in a hallway, a door two turns away.
SUITE, INDEX = "office-test-v0", 2
START = Pose2D(28.07, 22.48, 2.863)
GOAL = (15.61, 15.86)
REPLIES = (
    "go straight down this hall and take the first left",
    "after that turn right at the junction, and the lab is on your left",
)


@command("demo", help="run the main job on a built-in building and dialogue")
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--out", type=Path, default=Path("out/demo"), help="output folder")
    parser.add_argument("--policy", default="geometric", help="navigation policy (geometric, cnn)")
    parser.add_argument(
        "--parser",
        default=default_parser(),
        choices=sorted(PARSERS),
        help="plan reader (default: neural where its weights are installed, else rule)",
    )

    def run(args: argparse.Namespace) -> int:
        world = make_world(SUITE, INDEX)
        print(f"building: {world.name} (held-out test family), start {START}, goal {GOAL}")
        agent = Agent.default(parser=args.parser, policy=args.policy)
        ticks: list[DriveTick] = []
        result = agent.run(
            world.grid, START, ScriptedPerson(REPLIES), "the laser lab", on_tick=ticks.append
        )
        record = trial_record(world, START, GOAL, result)
        print_outcome(record)
        write_json_atomic(args.out / "trial.json", record)
        from dialnav.viz.replay import render_replay, save_gif

        gif = save_gif(render_replay(world.grid, ticks, result.transcript), args.out / "replay.gif")
        print(f"record: {args.out / 'trial.json'}")
        print(f"replay: {gif}")
        return 0

    return run
