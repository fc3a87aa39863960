"""How the CNN policy turns the network's outputs into a status: corners, side branches, and
crops read along the hallway axis (a scripted network stands in for the ONNX session)."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from tests.nav.conftest import CFG

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import CnnPolicy, Status, crop_grid, hallway_axis
from dialnav.nav.cnn_decision import ARGMAX, CnnDecision
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES
from dialnav.types import Pose2D

HALLWAY = crop_grid(draw_halls([Hall(0, 0, 30, 0, 2.0)]), Pose2D(12.0, 0.0, 0.0), CFG)
DEAD_END = crop_grid(draw_halls([Hall(0, 0, 14, 0, 2.0)]), Pose2D(12.0, 0.0, 0.0), CFG)


class Scripted:
    """An ONNX-session stand-in: per command name, the goal and status probabilities it says."""

    def __init__(self, answers: dict[str, tuple[tuple[float, float], tuple[float, float, float]]]):
        self.answers = answers
        self.crops: list[np.ndarray] = []

    def run(self, names: list[str], feeds: dict[str, np.ndarray]) -> list[np.ndarray]:
        assert names == ["goal", "status"]
        self.crops.extend(feeds["crop"])
        commands = [COMMAND_NAMES[int(i)] for i in feeds["command"].argmax(axis=1)]
        goal = np.array([self.answers[c][0] for c in commands], dtype=np.float32)
        logits = np.log(np.array([self.answers[c][1] for c in commands], dtype=np.float32))
        return [goal, logits]


def policy(answers: dict[str, Any], decision: CnnDecision) -> CnnPolicy:
    return CnnPolicy(Scripted(answers), CFG, {}, decision)


def status(p: CnnPolicy, name: str) -> Status:
    return p.predict(HALLWAY, Command.from_name(name)).status


@pytest.mark.parametrize(
    ("name", "probs", "expected"),
    [
        ("elbow_right", (0.6, 0.35, 0.05), Status.FORWARD),  # the labels time corners: arg-max
        ("end_left", (0.3, 0.65, 0.05), Status.TRANSITION),
        ("elbow_left", (0.2, 0.1, 0.7), Status.FAILURE),
    ],
)
def test_corner_commands_take_the_networks_arg_max(
    name: str, probs: tuple[float, float, float], expected: Status
) -> None:
    answers = {name: ((1.2, 3.0), probs)}
    for decision in (CnnDecision(), ARGMAX):  # the hallway ends 2 m ahead: failure may count
        out = policy(answers, decision).predict(DEAD_END, Command.from_name(name))
        assert out.status is expected
        want = (0.0, 0.0) if expected is Status.FAILURE else (1.2, 3.0)
        assert out.goal == pytest.approx(want, abs=1e-3)


@pytest.mark.parametrize(
    ("branch_x", "expected"), [(3.0, Status.FORWARD), (1.0, Status.TRANSITION)]
)
def test_a_side_turn_waits_until_the_branch_is_beside_the_robot(
    branch_x: float, expected: Status
) -> None:
    answers = {
        "int-L_left": ((branch_x, 4.0), (0.1, 0.85, 0.05)),
        "int-L_forward": ((4.5, 0.1), (0.1, 0.85, 0.05)),  # passing the branch: the forward goal
    }
    p = policy(answers, replace(ARGMAX, fire_ahead=1.5))
    out = p.predict(HALLWAY, Command.from_name("int-L_left"))
    assert out.status is expected
    assert out.goal == pytest.approx((4.5, 0.1) if expected is Status.FORWARD else (branch_x, 4.0))
    again = p.predict(HALLWAY, Command.from_name("int-L_forward"))
    assert again.status is expected  # the pass waits for the same branch
    assert again.goal == pytest.approx((4.5, 0.1))


@pytest.mark.parametrize(
    ("branch_x", "expected"),
    [(-1.7, Status.FORWARD), (-0.5, Status.TRANSITION), (0.8, Status.TRANSITION)],
)
def test_a_branch_already_behind_the_robot_is_not_turned_into(
    branch_x: float, expected: Status
) -> None:
    # Just past a T's corner the hallway the robot came up lies behind it on the side it turned
    # to: the turn there and the pass wait, driving on; a branch beside the robot still fires.
    answers = {
        "int-R_right": ((branch_x, -4.5), (0.01, 0.97, 0.02)),
        "int-R_forward": ((4.8, 0.3), (0.02, 0.96, 0.02)),
    }
    p = policy(answers, replace(ARGMAX, fire_ahead=1.5, fire_behind=1.0))
    out = p.predict(HALLWAY, Command.from_name("int-R_right"))
    assert out.status is expected
    assert out.goal == pytest.approx((4.8, 0.3) if expected is Status.FORWARD else (branch_x, -4.5))
    assert status(p, "int-R_forward") is expected
    unlimited = policy(answers, replace(ARGMAX, fire_ahead=1.5))  # fire_behind None: any behind
    assert status(unlimited, "int-R_right") is Status.TRANSITION
    behind_only = policy(answers, replace(ARGMAX, fire_behind=1.0))  # fire_ahead None: any ahead
    assert status(behind_only, "int-R_right") is expected


def test_a_side_turn_with_no_way_on_does_not_wait() -> None:
    answers = {
        "int-R_right": ((3.0, -4.0), (0.1, 0.85, 0.05)),
        "int-R_forward": ((0.0, 0.0), (0.1, 0.1, 0.8)),  # nothing ahead to drive on to
    }
    p = policy(answers, replace(ARGMAX, fire_ahead=1.5))
    assert status(p, "int-R_right") is Status.TRANSITION


@pytest.mark.parametrize("deg", [-30.0, -10.0, 20.0, 40.0])
def test_crops_are_read_along_the_hallway_and_goals_turned_back(deg: float) -> None:
    yaw = math.radians(deg)
    crop = crop_grid(draw_halls([Hall(0, 0, 30, 0, 2.0)]), Pose2D(12.0, 0.0, yaw), CFG)
    answers = {"int-L_forward": ((4.0, 0.0), (0.9, 0.05, 0.05))}  # straight down the hallway
    p = policy(answers, replace(ARGMAX, align=True))
    out = p.predict(crop, Command.from_name("int-L_forward"))
    seen = p._session.crops[-1]
    assert abs(hallway_axis(seen, CFG)) <= math.radians(2.0)  # the network saw it straight
    # The goal, 4 m down the hallway, is at -yaw in the turned robot's frame.
    assert math.atan2(out.goal_y, out.goal_x) == pytest.approx(-yaw, abs=math.radians(2.5))
    assert math.hypot(*out.goal) == pytest.approx(4.0, abs=1e-4)
