"""``dialnav parse`` and ``dialnav talk``: results, batch files, bad input → exit 2, one line."""

from __future__ import annotations

import io
import json
import os
import sys
from pathlib import Path

import pytest

from dialnav.cli.main import main


def run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_parse_prints_plan_category_question_commands(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["parse", "go straight and turn left at the end"], capsys)
    assert code == 0
    assert out.splitlines() == [
        "plan:     [forward, end, left, ?]",
        "category: need-last",
        "question: What do I do after turning left at the end of the hallway?",
        "commands: end_left",
    ]


def test_parse_json_with_current_plan(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["parse", "then it's on your right", "--plan", "[forward, end, left, ?]", "--json"]
    code, out, _ = run(argv, capsys)
    assert code == 0
    info = json.loads(out)
    assert info["plan"] == ["forward", "end", "left", "goal-R"]
    assert info["category"] == "complete"
    assert info["question"] == "Got it. Thanks!"


@pytest.mark.parametrize(
    "text",
    ["", "   ", "\x00\x01\x1b[2J", "🙂🤖🚀", "Gehen Sie geradeaus", "直走然后左转"],
)
def test_parse_input_with_nothing_usable_is_empty(
    text: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run(["parse", text, "--json"], capsys)
    assert code == 0
    assert json.loads(out)["plan"] == ["?"]


def test_parse_100kb_of_text_from_stdin_is_truncated(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    data = ("turn left " + "and keep going " * 7000).encode()
    assert len(data) > 100_000
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data)))
    code, out, err = run(["parse", "-", "--json"], capsys)
    assert code == 0
    assert json.loads(out)["plan"] == ["left", "?"]
    assert "only the first 200 are read" in err


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["parse", "go left", "--plan", "[forward"], "bracketed list"),
        (["parse", "go left", "--plan", "[forward, banana]"], "unknown concept"),
        (["parse", "go left", "--plan", "[int-L, right]"], "position 0"),
        (["parse"], "either TEXT or --jsonl"),
        (["parse", "go", "--jsonl", "x.jsonl", "--out", "y"], "either TEXT or --jsonl"),
        (["parse", "--jsonl", "missing.jsonl"], "needs --out"),
        (["talk", "--timeout", "0"], "silence_timeout_s"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(
    argv: list[str], message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run(argv, capsys)
    assert code == 2
    assert message in err
    assert len(err.strip().splitlines()) == 1
    assert "Traceback" not in err


def test_batch_adds_plan_category_question(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    rows = [
        {"id": "a", "plan_in": ["?"], "text": "turn around"},
        {"id": "b", "plan_in": "[forward, end, left, ?]", "text": "it's on the left", "x": 1},
    ]
    src.write_text("\n".join(json.dumps(r) for r in rows) + "\n\n")
    code, _, err = run(["parse", "--jsonl", str(src), "--out", str(dst)], capsys)
    assert code == 0
    assert "parsed 2 turns" in err
    out = [json.loads(line) for line in dst.read_text().splitlines()]
    assert [o["id"] for o in out] == ["a", "b"]
    assert out[0]["plan"] == ["turn-around", "?"]
    assert out[0]["category"] == "need-last"
    assert out[1]["plan"] == ["forward", "end", "left", "goal-L"]
    assert out[1]["x"] == 1
    assert out[1]["question"] == "Got it. Thanks!"


@pytest.mark.parametrize(
    ("line", "message"),
    [
        ("not json", "in.jsonl:2: not JSON"),
        ("[1, 2]", "in.jsonl:2: expected a JSON object"),
        ('{"id": 1}', "in.jsonl:2: 'text' must be a string"),
        ('{"id": 1, "text": "go", "plan_in": ["forward"]}', "in.jsonl:2: bad plan_in"),
        ('{"id": 1, "text": "go", "plan_in": 7}', "in.jsonl:2: bad plan_in"),
    ],
)
def test_batch_bad_line_names_it_and_leaves_output_alone(
    line: str, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text('{"id": 0, "text": "go straight"}\n' + line + "\n")
    dst.write_text("previous results\n")
    code, _, err = run(["parse", "--jsonl", str(src), "--out", str(dst)], capsys)
    assert code == 2
    assert message in err
    assert dst.read_text() == "previous results\n"  # atomic: nothing half-written
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.jsonl", "out.jsonl"]


def test_batch_missing_and_non_utf8_inputs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run(
        ["parse", "--jsonl", str(tmp_path / "nope"), "--out", str(tmp_path / "o")], capsys
    )
    assert code == 2
    assert "cannot read" in err
    bad = tmp_path / "bad.jsonl"
    bad.write_bytes(b'{"text": "go \xff"}\n')
    code, _, err = run(["parse", "--jsonl", str(bad), "--out", str(tmp_path / "o")], capsys)
    assert code == 2
    assert "bad.jsonl:1: not valid UTF-8" in err


def _stdin_from(monkeypatch: pytest.MonkeyPatch, text: str) -> None:
    read, write = os.pipe()
    os.write(write, text.encode())
    os.close(write)
    monkeypatch.setattr(sys, "stdin", os.fdopen(read, "r"))


def test_talk_runs_a_dialogue_to_a_plan(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin_from(monkeypatch, "go straight and turn left at the end\n\nit's on your right\n")
    code, out, _ = run(["talk", "--to", "room 210"], capsys)
    assert code == 0
    assert out.splitlines() == [
        "robot: How do I get to room 210?",
        "robot: What do I do after turning left at the end of the hallway?",
        "robot: I didn't hear anything. What do I do after turning left at the end of the hallway?",
        "robot: Got it. Thanks!",
        "plan:     [forward, end, left, goal-R]",
        "commands: end_left",
    ]


def test_talk_end_of_input_is_silence_and_ends_the_dialogue(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin_from(monkeypatch, "turn around")
    code, out, _ = run(["talk"], capsys)
    assert code == 0
    lines = out.splitlines()
    assert lines[1] == "robot: What do I do after turning around?"
    assert "I'll go with what I have: turn around, and stop there." in lines[-3]
    assert lines[-2:] == ["plan:     [turn-around, ?]", "commands: int-B_backward"]
