"""Trials in unseen buildings (paper §VII, Table VII): a simulated person tells the robot the way,
the robot asks, then drives; every trial is scored automatically.

    from dialnav.eval.trials import AgentSpec, make_trials, run_suite, summarise
    specs = make_trials("trials-office-test-v0")          # 3 held-out buildings x 13 trials
    run = run_suite(specs, AgentSpec("rule", "geometric"), workers=2)
    summarise(run.results)["complete_success"]
"""

from dialnav.eval.trials.person import (
    HELD_OUT_FOLD,
    HELD_OUT_SPEAKERS,
    PersonSpec,
    SimulatedPerson,
    believed_plan,
)
from dialnav.eval.trials.placement import PlacementConfig, place_trials
from dialnav.eval.trials.report import report_json, summarise, to_markdown, write_report
from dialnav.eval.trials.runner import AgentSpec, SuiteRun, TrialResult, run_suite, run_trial
from dialnav.eval.trials.scoring import Outcome, TrialScore, driving_distance, score_run
from dialnav.eval.trials.spec import TrialSpec, WorldRef
from dialnav.eval.trials.suites import TRIAL_SUITES, TrialSuite, make_trials, trial_suite_ids

__all__ = [
    "HELD_OUT_FOLD",
    "HELD_OUT_SPEAKERS",
    "TRIAL_SUITES",
    "AgentSpec",
    "Outcome",
    "PersonSpec",
    "PlacementConfig",
    "SimulatedPerson",
    "SuiteRun",
    "TrialResult",
    "TrialScore",
    "TrialSpec",
    "TrialSuite",
    "WorldRef",
    "believed_plan",
    "driving_distance",
    "make_trials",
    "place_trials",
    "report_json",
    "run_suite",
    "run_trial",
    "score_run",
    "summarise",
    "to_markdown",
    "trial_suite_ids",
    "write_report",
]
