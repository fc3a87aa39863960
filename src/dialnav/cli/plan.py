"""``dialnav plan``: category, follow-up question and commands of a plan."""

from __future__ import annotations

import argparse
from typing import Any

from dialnav.cli.common import print_json, print_plan_summary, read_text_arg
from dialnav.cli.registry import Runner, command
from dialnav.plan import Plan, category, follow_up, plan_to_commands

DESCRIPTION = """\
Show what dialnav makes of a plan: its category (complete, empty, need-elevator, need-first,
need-last), the follow-up question the robot would ask, and the robot commands of its known part.

examples:
  dialnav plan "[forward, end, left, goal-R]"
  dialnav plan "[?, end, right, ?]" --json
  dialnav plan '["forward", "int-L", "left", "goal-F"]'
  echo "[?, change-floor, right, goal-L]" | dialnav plan -
"""


def describe(plan: Plan, destination: str) -> dict[str, Any]:
    """The JSON-ready summary ``dialnav plan`` prints."""
    return {
        "plan": plan.to_json(),
        "category": str(category(plan)),
        "question": follow_up(plan, destination),
        "commands": [c.name for c in plan_to_commands(plan)],
    }


@command(
    "plan", help="category, follow-up question and commands of a plan", description=DESCRIPTION
)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument(
        "plan", help='plan text such as "[forward, end, left, goal-R]", or - for stdin'
    )
    parser.add_argument("--to", default="the destination", help="destination named in questions")
    parser.add_argument("--json", action="store_true", help="print one line of JSON")

    def run(args: argparse.Namespace) -> int:
        plan = Plan.parse(read_text_arg(args.plan, "plan text"))
        info = describe(plan, args.to)
        if args.json:
            print_json(info)
        else:
            print_plan_summary(info)
        return 0

    return run
