"""Placing trials in a building: starts, goals and routes drawn on its hallway graph, and the
person who gives the directions.

Starts lie on hallway centrelines facing along the hallway; goals are a door on one side of a
hallway, reached with 1–4 turns, the goal hallway being the one the route's last turn enters (it
is entered at that turn's junction; scoring measures to where the hallway leaves it). Every draw
comes from the ``random.Random`` the caller passes (a suite seeds it by its id and the building's
name), so a placement is reproducible.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from dialnav._optional import require
from dialnav.data.dialogue.names import destination as destination_name
from dialnav.errors import ConfigError, DialnavError
from dialnav.eval.trials.person import HELD_OUT_SPEAKERS, PersonSpec, flippable
from dialnav.eval.trials.spec import TrialSpec, WorldRef
from dialnav.plan import Plan
from dialnav.types import FloatArray, Pose2D
from dialnav.world import HallwayGraph, World, execute_plan, route_plan, sample_goal, sample_start

__all__ = ["PlacementConfig", "place_trials"]


@dataclass(frozen=True, slots=True)
class PlacementConfig:
    """How trials are placed in a building and who gives the directions."""

    trials: int = 13  # per building
    turns: tuple[int, int] = (1, 4)  # turns on the route (passes don't count), inclusive
    start_margin_m: float = 1.5  # starts this far past the junctions at either end of a hallway
    goal_margin_m: float = 1.0  # and goals this far
    robot_clearance_m: float = 0.65  # free space around start and goal (Husky half-diagonal)
    yaw_jitter_deg: float = 10.0  # start heading off the hallway direction, uniform ±
    knows: tuple[float, float, float] = (0.5, 0.25, 0.25)  # P(all, no-start, stops-early)
    mistakes: int = 1  # trials per building whose person has one turn the wrong way round
    speech: bool = False  # replies go through the corpus's ASR noise channel
    attempts: int = 400  # draws per trial before giving up on its turn count

    def __post_init__(self) -> None:
        lo, hi = self.turns
        if not 0 <= lo <= hi:
            raise ConfigError(f"turns must be (low, high) with 0 <= low <= high, got {self.turns}")
        if self.trials < 1:
            raise ConfigError(f"trials must be >= 1, got {self.trials}")
        if abs(sum(self.knows) - 1.0) > 1e-6 or min(self.knows) < 0:
            raise ConfigError(f"knows must be three probabilities summing to 1, got {self.knows}")


def _clearance(world: World) -> FloatArray:
    ndimage = require("scipy.ndimage", "sim")
    dist: FloatArray = ndimage.distance_transform_edt(world.free_mask()) * world.resolution
    return dist


def _clear_at(world: World, clearance: FloatArray, x: float, y: float, need: float) -> bool:
    row, col = world.grid.world_to_cell(x, y)
    return world.grid.contains(row, col) and float(clearance[row, col]) >= need


def _count_turns(plan: Plan) -> int:
    return sum(1 for step in plan.segments[0].steps if step[-1] != "forward")


class _Route(NamedTuple):
    """A drawn route that the trial's plan describes."""

    start: Pose2D
    goal: tuple[float, float]
    plan: Plan  # the minimal plan from start to goal
    start_edge: int  # hallway-graph edges of the start and the goal
    goal_edge: int
    entry: tuple[float, float]  # where executing the plan enters the goal hallway
    turns: int


def place_trials(
    world: World,
    graph: HallwayGraph,
    ref: WorldRef,
    rng: random.Random,
    config: PlacementConfig,
    *,
    prefix: str = "trial",
) -> list[TrialSpec]:
    """``config.trials`` trials in ``world``; turn counts cycle through ``config.turns``.

    A trial whose turn count cannot be met in ``config.attempts`` draws takes any route within
    ``config.turns`` found on the way; one for which none is found is left out. A building with
    no hallway long enough to start in raises :class:`~dialnav.errors.NavigationError`.
    """
    clearance = _clearance(world)
    need = config.robot_clearance_m
    lo, hi = config.turns
    out: list[TrialSpec] = []
    used: set[tuple[int, int]] = set()
    wrong = set(rng.sample(range(config.trials), min(config.mistakes, config.trials)))
    gen = np.random.default_rng(rng.randrange(2**63))
    jitter = math.radians(config.yaw_jitter_deg)
    for n in range(config.trials):
        want = lo + n % (hi - lo + 1)
        best: _Route | None = None
        for attempt in range(config.attempts):
            start = sample_start(graph, gen, config.start_margin_m, jitter)
            goal = sample_goal(graph, gen, config.goal_margin_m)
            edges = (graph.project(start.x, start.y).edge, graph.project(*goal).edge)
            if edges[0] == edges[1] or edges in used:
                continue
            if not (_clear_at(world, clearance, start.x, start.y, need) and world.is_free(*goal)):
                continue
            try:
                plan = route_plan(graph, start, goal, minimal=True)
                outcome = execute_plan(graph, start, plan)
            except DialnavError:  # a route the plan language cannot describe is not drawn
                continue
            turns = _count_turns(plan)
            if not (outcome.ok and outcome.edge == edges[1] and lo <= turns <= hi):
                continue
            if turns == want or (best is None and attempt >= config.attempts // 2):
                best = _Route(start, goal, plan, edges[0], edges[1], outcome.entry, turns)
                if turns == want:
                    break
        if best is None:
            continue
        used.add((best.start_edge, best.goal_edge))
        person = _draw_person(rng, best.plan, config, n, mistaken=n in wrong)
        out.append(
            TrialSpec(
                id=f"{prefix}/{world.name}/{n:02d}",
                building=world.name,
                world=ref,
                start=best.start,
                goal=best.goal,
                destination=destination_name(rng),
                person=person,
                true_plan=best.plan,
                turns=best.turns,
                goal_edge=best.goal_edge,
                goal_entry=(float(best.entry[0]), float(best.entry[1])),
            )
        )
    return out


def _draw_person(
    rng: random.Random, plan: Plan, config: PlacementConfig, n: int, *, mistaken: bool
) -> PersonSpec:
    speaker = HELD_OUT_SPEAKERS[
        (n + rng.randrange(len(HELD_OUT_SPEAKERS))) % len(HELD_OUT_SPEAKERS)
    ]
    x = rng.random()
    steps = plan.segments[0].steps
    knows = (
        "all" if x < config.knows[0] else "no-start" if x < sum(config.knows[:2]) else "stops-early"
    )
    if knows == "no-start" and (not steps or steps[0][-1] == "forward"):
        knows = "stops-early"  # "I don't know which way you're facing, but …" names a turn
    turns = _count_turns(plan)
    stop_after = rng.randint(0, max(0, turns - 1))
    # A wrong turn: one turn's direction the other way round (not the goal's side).
    options = [i for i in flippable(plan) if plan.tokens[i] in ("left", "right")]
    mistake = rng.choice(options) if options and mistaken else None
    return PersonSpec(
        speaker=speaker,
        seed=rng.randrange(2**31),
        knows=knows,
        stop_after=stop_after,
        mistake=mistake,
        speech=config.speech,
    )
