"""``dialnav trial`` on a map written to disk: the record's fields and bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from tests.executor.conftest import t_world

from dialnav.world import World, save_map


@pytest.fixture(scope="module")
def t_map(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("map")
    return save_map(World("t-world", t_world()), folder, "t")


def trial(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "dialnav.cli.main", "trial", *args],
        input=stdin,
        capture_output=True,
        text=True,
        check=False,
        timeout=300,
    )


def test_trial_writes_record_with_outcome(t_map: Path, tmp_path: Path) -> None:
    out = tmp_path / "r.json"
    res = trial(
        "--map", str(t_map), "--start", "1,0,0", "--goal", "10,5",
        "--say", "go straight and take the first left", "--say", "it's straight ahead",
        "--out", str(out),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    record = json.loads(out.read_text())
    assert record["final_plan"] == ["forward", "int-L", "left", "goal-F"]
    assert record["commands"] == ["int-L_left"]
    assert record["robot_report"] == "done"
    assert record["dialogue_success"] is True
    assert len(record["final_pose"]) == 3
    assert record["final_pose"][1] > 0.5  # turned left: past the junction (y = 0), into the branch
    assert record["true_plan"][-1].startswith("goal-")
    assert record["execution_log"][0]["command"] == "int-L_left"


def test_interactive_prefixes_robot_lines_and_eof_is_silence(t_map: Path) -> None:
    res = trial(
        "--map", str(t_map), "--start", "1,0,0", "--goal", "10,5", "--interactive", stdin=""
    )
    assert res.returncode == 0, res.stderr
    robot_lines = [line for line in res.stdout.splitlines() if line.startswith("robot: ")]
    assert robot_lines[0] == "robot: How do I get to the destination?"
    assert "didn't hear" in robot_lines[1]
    assert "report:   incomplete_plan" in res.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--start", "5,5,0", "--goal", "10,5"), "wall"),
        (("--start", "1,0,0", "--goal", "300,5"), "goal"),
        (("--start", "1,0", "--goal", "10,5"), "--start"),
        (("--start", "1,0,0", "--goal", "ten,5"), "--goal"),
        (("--start", "1,0,0", "--goal", "10,5", "--say", "  "), "--say"),
    ],
)
def test_bad_input_is_one_line_exit_2(t_map: Path, args: tuple[str, ...], message: str) -> None:
    res = trial("--map", str(t_map), *args)
    assert res.returncode == 2
    assert "Traceback" not in res.stderr
    assert message in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_map_that_fails_to_load(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: missing.pgm\nresolution: 0.05\n")
    res = trial("--map", str(bad), "--start", "1,0,0", "--goal", "2,0")
    assert res.returncode == 2
    assert "Traceback" not in res.stderr


def test_voice_sim_hears_the_replies_through_tts_and_asr(t_map: Path, tmp_path: Path) -> None:
    pytest.importorskip("faster_whisper")
    pytest.importorskip("piper")
    out = tmp_path / "r.json"
    res = trial(
        "--map", str(t_map), "--start", "1,0,0", "--goal", "10,5", "--voice-sim",
        "--say", "go straight and take the first left", "--say", "it's straight ahead",
        "--out", str(out),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    record = json.loads(out.read_text())
    heard = [turn["text"].lower() for turn in record["dialogue"] if turn["speaker"] == "person"]
    assert "left" in heard[0]  # what the recogniser made of the spoken reply
    assert record["final_plan"][:3] == ["forward", "int-L", "left"]
