"""``dialnav plan`` and the CLI's handling of bad input (one line, exit 2, no traceback)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from dialnav.cli.main import main


def run_cli(*args: str, stdin: bytes | None = None) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(
        [sys.executable, "-m", "dialnav.cli.main", *args],
        input=stdin,
        capture_output=True,
        check=False,
        timeout=120,
    )


def test_plan_prints_category_question_commands(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plan", "[?, end, right, ?]", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out == {
        "plan": ["?", "end", "right", "?"],
        "category": "need-first",
        "question": "Which way do I start out going to get to the end of the hallway?",
        "commands": [],
    }


def test_plan_text_output(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plan", "[forward, end, left, goal-R]"]) == 0
    out = capsys.readouterr().out
    assert "category: complete" in out
    assert "commands: end_left" in out


def test_plan_from_stdin() -> None:
    res = run_cli("plan", "-", "--json", stdin=b"[turn-around, end, left, goal-R]\n")
    assert res.returncode == 0
    assert json.loads(res.stdout)["commands"] == ["int-B_backward", "end_left"]


@pytest.mark.parametrize(
    ("args", "stdin"),
    [
        (("plan", ""), None),
        (("plan", "[forward, hallway, goal-F]"), None),
        (("plan", "[forward, goal-F"), None),
        (("plan", "[forward, int-L, right, goal-F]"), None),
        (("plan", "-"), b"[" + b"forward, " * 1_200_000 + b"goal-F]"),  # ~10 MB
        (("plan", "-"), b"[forward, \xff\xfe goal-F]"),
        (("plan", b"[forward, \xff goal-F]".decode("utf-8", "surrogateescape")), None),
        (("no-such-command",), None),
        (("plan",), None),
    ],
)
def test_bad_input_is_one_line_and_exit_2(args: tuple[str, ...], stdin: bytes | None) -> None:
    res = run_cli(*args, stdin=stdin)
    assert res.returncode == 2
    err = res.stderr.decode("utf-8", "replace").strip()
    assert len(err.splitlines()) <= 3  # argparse prints usage + error; ours print one line
    assert "Traceback" not in err
    assert "error" in err


def test_help_has_worked_examples() -> None:
    res = run_cli("--help")
    assert res.returncode == 0
    assert b"examples:" in res.stdout
    assert b"dialnav plan" in res.stdout
