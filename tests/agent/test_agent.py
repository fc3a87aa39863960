"""The agent end to end on a tiny world: dialogue, plan, SLAM drive, record."""

from __future__ import annotations

import json

from tests.executor.conftest import t_world

from dialnav.agent import Agent, RobotReport, ScriptedPerson
from dialnav.types import Pose2D

START = Pose2D(1.0, 0.0, 0.0)


def test_follow_drives_into_the_left_branch() -> None:
    agent = Agent.default(parser="rule", policy="geometric")
    run = agent.follow(
        ["go straight and take the first left", "it's on your right"], t_world(), START
    )
    assert str(run.plan) == "[forward, int-L, left, goal-R]"
    assert run.robot_report is RobotReport.DONE, run.reason
    assert run.collisions == 0
    # It turned left at the junction (x = 10) and stopped just past its centre, at the start of
    # the branch (the scoring's hallway starts 0.5 m past the junction centre).
    assert run.final_pose.y > 0.5
    assert 8.5 < run.final_pose.x < 11.5
    assert run.final_pose.yaw > 0.5
    assert run.ate < 0.2
    record = json.loads(json.dumps(run.to_json()))
    assert record["robot_report"] == "done"
    assert record["commands"] == ["int-L_left"]
    assert record["dialogue"][0]["speaker"] == "robot"


def test_nothing_understood_is_incomplete_without_driving() -> None:
    agent = Agent.default()
    run = agent.run(t_world(), START, ScriptedPerson(["what a lovely day", "no idea sorry"]))
    assert str(run.plan) == "[?]"
    assert run.robot_report is RobotReport.INCOMPLETE_PLAN
    assert run.final_pose == START
    assert any(
        "didn't get" in text or "heard" in text for who, text in run.transcript if who == "robot"
    )
