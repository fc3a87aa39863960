"""Random complete plans over the plan language (SPEC §2), with a realistic length distribution.

A route is a list of :class:`Leg` (one per floor); every leg but the last ends at the elevator.
Most routes have 0–2 steps on one floor (plans of 2–6 tokens); a few ride the elevator.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from dialnav.plan import CHANGE_FLOOR, UNKNOWN

__all__ = ["Leg", "Step", "legs_tokens", "sample_route"]

Step = tuple[str, ...]  # ("int-L", "left"), ("end", "right"), ("turn-around",), …

_STARTS = (("forward", 0.55), ("turn-around", 0.13), ("left", 0.16), ("right", 0.16))
_N_STEPS = (0.13, 0.37, 0.29, 0.13, 0.06, 0.02)  # P(0..5 steps in one leg)
_GOALS = (("goal-F", 0.34), ("goal-L", 0.33), ("goal-R", 0.33))
_N_LEGS = (0.86, 0.13, 0.01)  # P(1..3 floors)


@dataclass(frozen=True, slots=True)
class Leg:
    """One floor of a route: start direction, steps, and goal (``?`` where unknown)."""

    start: str
    steps: tuple[Step, ...]
    goal: str

    @property
    def tokens(self) -> tuple[str, ...]:
        """The leg as plan tokens."""
        out = [self.start]
        for step in self.steps:
            out.extend(step)
        out.append(self.goal)
        if out == [UNKNOWN, UNKNOWN]:
            return (UNKNOWN,)
        return tuple(out)


def legs_tokens(legs: list[Leg] | tuple[Leg, ...]) -> tuple[str, ...]:
    """The plan tokens of a list of legs joined by ``change-floor``."""
    out: list[str] = []
    for i, leg in enumerate(legs):
        if i:
            out.append(CHANGE_FLOOR)
        out.extend(leg.tokens)
    return tuple(out)


def _weighted(rng: random.Random, table: tuple[tuple[str, float], ...]) -> str:
    x = rng.random()
    for value, p in table:
        x -= p
        if x < 0:
            return value
    return table[-1][0]


def _index(rng: random.Random, probs: tuple[float, ...]) -> int:
    x = rng.random()
    for i, p in enumerate(probs):
        x -= p
        if x < 0:
            return i
    return len(probs) - 1


def _steps(rng: random.Random, n: int, start: str) -> list[Step]:
    steps: list[Step] = []
    prev = start
    while len(steps) < n:
        x = rng.random()
        side = rng.choice(("L", "R"))
        turn = "left" if side == "L" else "right"
        if x < 0.34:
            steps.append((f"int-{side}", turn))
        elif x < 0.56:
            # Passing branches, usually then taking one on the same side ("the second left").
            for _ in range(rng.choice((1, 1, 1, 2, 2, 3))):
                steps.append((f"int-{side}", "forward"))
            if rng.random() < 0.75:
                steps.append((f"int-{side}", turn))
        elif x < 0.8:
            steps.append(("end", turn))
        elif x < 0.9:
            steps.append(("elbow", turn))
        elif x < 0.97:
            steps.append(("elbow", "either"))
        elif prev != "turn-around":
            steps.append(("turn-around",))
        prev = steps[-1][-1] if steps else start
    return steps[:n]


def sample_route(rng: random.Random) -> list[Leg]:
    """A random complete route (one or more legs)."""
    n_legs = _index(rng, _N_LEGS) + 1
    legs = []
    for _ in range(n_legs):
        start = _weighted(rng, _STARTS)
        n = _index(rng, _N_STEPS)
        if n_legs > 1:
            n = min(n, 2)
        legs.append(Leg(start, tuple(_steps(rng, n, start)), _weighted(rng, _GOALS)))
    return legs
