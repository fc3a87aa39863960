"""``dialnav demo``: the main job on a built-in example (grows with the pipeline)."""

from __future__ import annotations

import argparse

from dialnav.cli.registry import Runner, command
from dialnav.plan import Plan, category, follow_up, merge, plan_to_commands

# A two-turn dialogue as plans: the robot's understanding after each reply.
DIALOGUE = (
    ("go straight and turn right at the end of the hall", "[forward, end, right, ?]"),
    ("then take the first left, it's the second door on your right", "[?, int-L, left, goal-R]"),
)


@command("demo", help="run the main job on a built-in example and print the result")
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--to", default="room 210", help="destination the robot asks about")

    def run(args: argparse.Namespace) -> int:
        plan = Plan.unknown()
        print(f"robot:  {follow_up(plan, args.to)}")
        for text, answer in DIALOGUE:
            plan = merge(plan, Plan.parse(answer))
            print(f"person: {text}")
            print(f"        plan {plan} ({category(plan)})")
            print(f"robot:  {follow_up(plan, args.to)}")
        print(f"commands: {', '.join(c.name for c in plan_to_commands(plan))}")
        return 0

    return run
