"""dialnav: tell a robot the way in plain English; it asks until it knows, then drives there.

The front door::

    from dialnav.plan import Plan, plan_to_commands, follow_up
    plan = Plan.parse("[forward, end, left, goal-R]")
    plan_to_commands(plan)   # (Command(name='end_left', ...),)
"""

from dialnav.errors import DialnavError, PlanError
from dialnav.plan import Category, Command, Plan, category, follow_up, merge, plan_to_commands

__version__ = "0.1.0"

__all__ = [
    "Category",
    "Command",
    "DialnavError",
    "Plan",
    "PlanError",
    "__version__",
    "category",
    "follow_up",
    "merge",
    "plan_to_commands",
]
