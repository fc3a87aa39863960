"""Navigation evaluation: metrics on known predictions, the executor's vote, timing, the report."""

from __future__ import annotations

import json
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.data.nav import LabelConfig, TrueMapSource, drawn_scene, record_scene
from dialnav.errors import ConfigError
from dialnav.eval.nav import Drive, Predictions, _majority, evaluate, markdown, score
from dialnav.eval.nav_run import run_eval
from dialnav.nav import make_policy
from dialnav.world import World, save_map


@pytest.fixture(scope="module")
def tee() -> Drive:
    scene = drawn_scene("tee")
    return Drive("tee", "suite", scene.kinds, record_scene(scene, TrueMapSource()))


def perfect(drive: Drive) -> Predictions:
    return Predictions(drive.recording.status.copy(), drive.recording.goals.copy())


def test_perfect_predictions_score_perfectly(tee: Drive) -> None:
    rep = score([tee.recording], [perfect(tee)], [tee.kinds])
    assert rep["status_accuracy"] == 1.0
    assert rep["decision_accuracy"] == 1.0
    assert rep["failure_recall_dead_ends"] == 1.0
    assert rep["goal_error_median_m"] == 0.0
    counts = np.asarray(rep["confusion"]["counts"])
    assert counts.sum() == rep["samples"] == 10 * rep["frames"]
    assert np.count_nonzero(counts - np.diag(np.diag(counts))) == 0
    timing = rep["transition_fire_m"]
    assert timing["policy_minus_label"]["median"] >= 0.0  # the vote lags the labels a little
    assert timing["missed_visits"] == 0


def test_errors_show_where_they_are_made(tee: Drive) -> None:
    wrong = perfect(tee)
    fail = tee.recording.status == 2
    wrong.status[fail] = 0  # never says failure
    wrong.goals[..., 0] += 1.0  # every goal 1 m too far ahead
    rep = score([tee.recording], [wrong], [tee.kinds])
    assert rep["failure_recall"] == 0.0
    assert rep["failure_recall_dead_ends"] == 0.0
    assert rep["per_true_status"]["forward"]["recall"] == 1.0
    assert rep["status_accuracy"] == pytest.approx(1.0 - fail.mean())
    assert rep["goal_error_median_m_status_right"] == pytest.approx(1.0, abs=1e-5)
    assert rep["confusion"]["counts"][2][0] == int(fail.sum())


def test_majority_is_the_executors_ten_output_vote() -> None:
    seq = np.array([0] * 10 + [1] * 5 + [1] * 5, dtype=np.int8)
    vote = _majority(seq, 10)
    assert vote[9] == 0
    assert vote[14] == 0 or vote[14] == 1  # a tie: either
    assert vote[15] == 1
    assert vote[19] == 1


def test_report_compares_policies_and_renders(tee: Drive) -> None:
    report, preds = evaluate([tee], {"geometric": make_policy("geometric")})
    g = report["policies"]["geometric"]["groups"]["suite"]
    assert 0.5 < g["status_accuracy"] <= 1.0
    assert len(preds["geometric"]) == 1
    text = markdown(report)
    assert "| status accuracy at decision points |" in text
    assert "confusion" in text


def test_run_eval_on_a_map_file_writes_the_report(tmp_path: Path) -> None:
    scene = drawn_scene("loop")
    yaml_path = save_map(World("loop", scene.grid), tmp_path / "map", "loop")
    cache = tmp_path / "cache"
    run = partial(
        run_eval,
        policy="geometric",
        model=None,
        suite="office-test-v0",
        buildings=0,
        seed=0,
        maps=[yaml_path],
        source="true",
        cache=cache,
    )
    out = tmp_path / "report"
    report = run(out=out, examples=6)
    assert set(report["policies"]) == {"geometric"}
    assert "real" in report["policies"]["geometric"]["groups"]
    doc = json.loads((out / "report.json").read_text())
    assert doc["meta"]["source"] == "true"
    assert (out / "report.md").read_text().startswith("# Navigation policy evaluation")
    assert (out / "examples.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (cache / "loop-true-0.npz").is_file()
    again = run(out=tmp_path / "again", examples=0)
    assert again["policies"] == report["policies"]  # the cached drive scores the same
    paper = run(out=tmp_path / "paper", examples=0, label=LabelConfig.paper())
    # The cached drive is labelled again with the paper's rule: same frames, other labels.
    assert json.loads(paper["meta"]["labels"]) == LabelConfig.paper().to_dict()
    assert json.loads(report["meta"]["labels"]) == LabelConfig().to_dict()
    old, new = (r["policies"]["geometric"]["groups"]["real"] for r in (paper, report))
    assert old["frames"] == new["frames"]
    assert old["confusion"]["counts"] != new["confusion"]["counts"]


def test_cli_refuses_training_buildings_and_reports_missing_models(tmp_path: Path) -> None:
    assert main(["eval", "nav", "--suite", "office-train-v0", "--out", str(tmp_path)]) == 2
    args = ["eval", "nav", "--policy", "cnn", "--model", str(tmp_path / "no.onnx")]
    assert main([*args, "--out", str(tmp_path)]) == 2


def test_errors_are_broken_down_by_junction_kind_and_command_status(tee: Drive) -> None:
    wrong = perfect(tee)
    dead = np.asarray(tee.kinds)[tee.recording.junction] == "dead-end"
    wrong.status[dead & (tee.recording.junction_dist <= 2.0)] = 0  # wrong only at dead ends
    rep = score([tee.recording], [wrong], [tee.kinds])
    kinds = rep["per_junction_kind"]
    assert set(kinds) == {"T", "dead-end"}
    assert kinds["T"]["accuracy"] == 1.0
    assert kinds["dead-end"]["failure"] == 0.0
    assert kinds["dead-end"]["forward"] == 1.0
    by = rep["per_command_status_decision"]["elbow_left"]
    assert by["forward"] == 1.0
    assert by["failure"] < 1.0


@pytest.fixture(scope="module")
def drawn_data(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A dataset of the four drawn floors (true maps)."""
    from dialnav.data.nav import NavDataConfig, build_dataset

    data = tmp_path_factory.mktemp("drawn-data")
    build_dataset(data, NavDataConfig(suite="drawn-v0", buildings=4, source="true"))
    return data


def test_validation_drives_are_the_held_out_shards_of_a_dataset(drawn_data: Path) -> None:
    from dialnav.eval.nav_run import validation_drives

    drives = validation_drives(drawn_data, val_every=2)
    assert [d.name for d in drives] == ["drawn-elbow", "drawn-loop"]
    for d in drives:
        near = d.recording.junction_dist < 0.3
        assert near.any()
        assert set(np.asarray(d.kinds)[d.recording.junction[near]]) <= {
            "elbow",
            "T",
            "dead-end",
        }
    with pytest.raises(ConfigError):
        validation_drives(drawn_data, val_every=9)


def _geometric_eval(out: Path, **extra: Any) -> dict[str, Any]:
    """``run_eval`` of the geometric policy with no buildings or maps of its own."""
    return run_eval(
        policy="geometric",
        model=None,
        suite="office-test-v0",
        buildings=0,
        seed=0,
        maps=[],
        source="true",
        out=out,
        examples=0,
        **extra,
    )


def test_run_eval_scores_a_datasets_validation_shards(drawn_data: Path, tmp_path: Path) -> None:
    report = _geometric_eval(tmp_path / "report", data=drawn_data, val_every=2)
    groups = report["policies"]["geometric"]["groups"]
    assert set(groups) == {"validation"}
    assert groups["validation"]["decision_accuracy"] > 0.5
    assert "validation shards" in report["meta"]["data"]
    with pytest.raises(ConfigError):  # nothing at all to evaluate
        _geometric_eval(tmp_path / "none")
