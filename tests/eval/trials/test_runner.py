from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from tests.eval.trials.conftest import NORTH, Building, FakeRun

from dialnav.dialogue import DialogueManager, RuleParser
from dialnav.eval.trials.person import PersonSpec, SimulatedPerson
from dialnav.eval.trials.report import report_json, summarise, to_markdown, write_report
from dialnav.eval.trials.runner import run_suite, run_trial
from dialnav.eval.trials.scoring import Outcome, intended_outcome
from dialnav.eval.trials.spec import TrialSpec, WorldRef
from dialnav.plan import plan_to_commands
from dialnav.types import OccupancyGrid, Pose2D
from dialnav.world import World, execute_plan, extract_topology, route_plan, save_map

START = Pose2D(15.0, 6.0, NORTH)
GOAL = (6.0, 15.6)


@dataclass(frozen=True)
class FakeAgent:
    """Talks with the real person and parser, then 'drives' by jumping to where its plan leads
    (1.5 m into that hallway). ``mode``: ``ok``, ``raise``, ``sleep`` or ``die`` (the worker
    process exits) for the destination named ``doomed``."""

    mode: str = "ok"

    def __call__(self) -> FakeAgent:
        return self

    def run(self, truth: OccupancyGrid, start: Pose2D, person: SimulatedPerson, destination: str):
        if destination == "doomed":
            if self.mode == "raise":
                raise RuntimeError("the fake agent broke")
            if self.mode == "sleep":
                time.sleep(5)
            if self.mode == "die":
                os._exit(3)
        manager = DialogueManager(RuleParser(), destination)
        said = manager.opening()
        while not manager.done:
            said = manager.reply(person.reply(said)).say
        graph = extract_topology(World("truth", truth))
        outcome = intended_outcome(graph, start, manager.plan)
        pose, report = start, "incomplete_plan"
        if outcome is not None and outcome.ok:
            edge = graph.edges[outcome.edge]
            s = 1.5 if outcome.toward == edge.b else edge.length - 1.5
            pose = Pose2D(*edge.point_at(s))
            report = "done" if manager.plan.is_complete else "incomplete_plan"
        elif outcome is not None:
            report = "cannot_follow"
        return FakeRun(
            manager.plan,
            pose,
            report,
            transcript=tuple(manager.transcript),
            commands=tuple(c.name for c in plan_to_commands(manager.plan)),
            trajectory=np.array([start.as_tuple(), pose.as_tuple()]),
            sim_time=12.0,
        )


@pytest.fixture(scope="module")
def tee_map(tmp_path_factory: pytest.TempPathFactory, tee: Building) -> WorldRef:
    path = save_map(tee.world, tmp_path_factory.mktemp("maps"), "tee")
    return WorldRef(map_path=str(path))


def spec(
    tee: Building, ref: WorldRef, n: int, destination: str = "room 210", **person
) -> TrialSpec:
    plan = route_plan(tee.graph, START, GOAL, minimal=True)
    outcome = execute_plan(tee.graph, START, plan)
    return TrialSpec(
        id=f"test/tee/{n:02d}",
        building="tee",
        world=ref,
        start=START,
        goal=GOAL,
        destination=destination,
        person=PersonSpec(person.pop("speaker", "tia"), n, **person),
        true_plan=plan,
        turns=1,
        goal_edge=outcome.edge,
        goal_entry=outcome.entry,
    )


def test_a_trial_runs_scores_and_draws(tee: Building, tee_map: WorldRef, tmp_path: Path):
    result = run_trial(spec(tee, tee_map, 0), FakeAgent(), tmp_path)
    assert str(result.spec.true_plan) == "[forward, end, left, goal-R]"
    assert result.error == ""
    assert result.transcript[0] == ("robot", "How do I get to room 210?")
    assert result.score.outcome in set(Outcome)
    if result.plan == result.spec.true_plan:
        assert result.score.complete_success
        # 1.5 m into the west arm from the junction node; the arm starts 1 m from the node.
        assert result.score.nav_error_m == pytest.approx(0.5, abs=0.2)
    pytest.importorskip("PIL")
    from PIL import Image

    assert result.image is not None
    with Image.open(tmp_path / result.image) as img:
        assert img.size == (tee.world.grid.width, tee.world.grid.height)
        assert img.getpixel((round(15 / 0.05), tee.world.grid.height - round(6 / 0.05))) != (
            255,
            255,
            255,
        )


@pytest.mark.parametrize(("mode", "match"), [("raise", "RuntimeError"), ("sleep", "wall-clock")])
def test_a_failing_trial_is_a_scored_failure(
    tee: Building, tee_map: WorldRef, mode: str, match: str
):
    result = run_trial(spec(tee, tee_map, 1, "doomed"), FakeAgent(mode), wall_limit_s=0.5)
    assert result.score.outcome is Outcome.COMPLETE_FAILURE
    assert match in result.error
    assert result.score.reasons == (result.error,)


def test_a_suite_survives_a_dying_worker(tee: Building, tee_map: WorldRef):
    specs = [spec(tee, tee_map, n, "doomed" if n == 2 else "room 210") for n in range(4)]
    seen: list[str] = []
    run = run_suite(specs, FakeAgent("die"), workers=2, on_result=lambda r: seen.append(r.spec.id))
    assert not run.interrupted
    assert [r.spec.id for r in run.results] == [s.id for s in specs]
    assert sorted(seen) == sorted(s.id for s in specs)
    died = run.results[2]
    assert "worker process" in died.error
    assert died.score.outcome is Outcome.COMPLETE_FAILURE
    assert all(r.error == "" for i, r in enumerate(run.results) if i != 2)


def test_report(tee: Building, tee_map: WorldRef, tmp_path: Path):
    specs = [spec(tee, tee_map, 0), spec(tee, tee_map, 1, "doomed")]
    run = run_suite(specs, FakeAgent("raise"), workers=1, image_dir=tmp_path / "paths")
    summary = summarise(run.results)
    assert summary["trials"] == 2
    assert summary["crashes"] == 1
    assert sum(summary["table_vii"].values()) == 2
    assert summary["table_vii"]["complete failure"] >= 1
    report = report_json("test", {"parser": "rule"}, run.results, interrupted=False, wall_time=1.0)
    js, md = write_report(tmp_path, report)
    loaded = json.loads(js.read_text())
    assert loaded["summary"]["trials"] == 2
    assert set(loaded["buildings"]) == {"tee"}
    assert loaded["trials"][1]["error"].startswith("crash: RuntimeError")
    text = md.read_text()
    assert text == to_markdown(loaded)
    assert "## Table VII per building" in text
    assert "**robot:** How do I get to room 210?" in text
    assert not math.isnan(loaded["summary"]["wall_time_per_trial_s"])


def test_one_real_trial_with_the_agent(tee: Building, tee_map: WorldRef, tmp_path: Path):
    """The whole stack once, on the T: the rule parser and the geometric policy."""
    from dialnav.eval.trials.runner import AgentSpec

    result = run_trial(spec(tee, tee_map, 3), AgentSpec(deadline_s=120.0).build(), tmp_path)
    assert result.error == ""
    assert result.trajectory.shape[1] == 3
    assert result.trajectory.shape[0] > 10
    assert result.score.collisions == 0
    assert result.score.robot_report in {"done", "cannot_follow", "incomplete_plan", "blocked"}
    if result.score.dialogue_success and result.score.navigation_success:
        assert result.score.nav_error_m is not None
        assert result.score.nav_error_m < 5.0
