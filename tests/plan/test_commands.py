"""Plans to commands (SPEC §3, paper Table V)."""

from __future__ import annotations

import pytest
from hypothesis import given
from tests.plan.strategies import plans

from dialnav.errors import PlanError
from dialnav.plan import COMMAND_NAMES, Command, CommandKind, Plan, plan_to_commands

TABLE_V = [
    (("end", "left"), "end_left"),
    (("end", "right"), "end_right"),
    (("int-L", "forward"), "int-L_forward"),
    (("int-L", "left"), "int-L_left"),
    (("int-R", "forward"), "int-R_forward"),
    (("int-R", "right"), "int-R_right"),
    (("elbow", "left"), "elbow_left"),
    (("elbow", "right"), "elbow_right"),
    (("elbow", "either"), "elbow_either"),
]


@pytest.mark.parametrize(("pair", "name"), TABLE_V)
def test_table_v_pairs(pair: tuple[str, str], name: str) -> None:
    (cmd,) = plan_to_commands(("forward", *pair, "goal-F"))
    assert cmd.name == name
    assert (cmd.intersection, cmd.direction) == pair
    assert cmd.kind is CommandKind.TURN


def test_all_ten_commands_exist() -> None:
    assert len(COMMAND_NAMES) == 10
    assert {Command.from_name(n).name for n in COMMAND_NAMES} == set(COMMAND_NAMES)
    assert sorted(Command.from_name(n).index for n in COMMAND_NAMES) == list(range(10))


CONVERSIONS = [
    ("[forward, goal-F]", []),
    ("[turn-around, end, left, goal-R]", ["int-B_backward", "end_left"]),
    ("[left, goal-F]", ["int-L_left"]),
    ("[right, end, left, goal-L]", ["int-R_right", "end_left"]),
    ("[forward, int-L, forward, int-L, left, goal-F]", ["int-L_forward", "int-L_left"]),
    ("[forward, end, right, turn-around, goal-F]", ["end_right", "int-B_backward"]),
    ("[forward, int-R, right, ?]", ["int-R_right"]),  # usable prefix
    ("[?, end, left, goal-R]", []),  # unknown start: nothing usable
    ("[forward, goal-L, change-floor, right, goal-L]", ["change-floor", "int-R_right"]),
]


@pytest.mark.parametrize(("text", "names"), CONVERSIONS)
def test_plan_to_commands(text: str, names: list[str]) -> None:
    assert [c.name for c in plan_to_commands(Plan.parse(text))] == names


def test_change_floor_carries_elevator_side() -> None:
    cmds = plan_to_commands(Plan.parse("[forward, goal-L, change-floor, right, goal-L]"))
    assert cmds[0].kind is CommandKind.CHANGE_FLOOR
    assert cmds[0].goal == "goal-L"


@pytest.mark.parametrize("pair", [("int-L", "right"), ("int-R", "left"), ("end", "either")])
def test_unsupported_pair_raises_naming_it(pair: tuple[str, str]) -> None:
    with pytest.raises(PlanError) as info:
        plan_to_commands(("forward", *pair, "goal-F"))
    assert info.value.token == ", ".join(pair)
    with pytest.raises(PlanError, match="no command"):
        Command.turn(*pair)


@given(plans())
def test_every_valid_plan_converts(tokens: tuple[str, ...]) -> None:
    cmds = plan_to_commands(Plan(tokens))
    assert all(c.name in COMMAND_NAMES or c.kind is CommandKind.CHANGE_FLOOR for c in cmds)
