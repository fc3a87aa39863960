from __future__ import annotations

from pathlib import Path

import pytest

from dialnav.cli.main import main


def test_real_suite_without_maps_is_skipped(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    code = main(["eval", "trials", "--suite", "trials-real-v0", "--maps", str(tmp_path)])
    assert code == 0
    assert "skipped" in capsys.readouterr().err
    assert not (tmp_path / "report.json").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--suite", "trials-nowhere-v0"], "unknown trial suite"),
        (["--workers", "0"], "--workers"),
        (["--limit", "0"], "--limit"),
    ],
)
def test_bad_arguments_are_one_line_errors(
    args: list[str], message: str, capsys: pytest.CaptureFixture[str]
):
    assert main(["eval", "trials", *args]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert "Traceback" not in err


def test_unknown_parser_fails_before_placing_trials(capsys: pytest.CaptureFixture[str]):
    assert main(["eval", "trials", "--parser", "no-such-parser"]) == 2
    assert "no-such-parser" in capsys.readouterr().err
