"""``dialnav data dialogue``: the report, and one-line errors for bad input."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dialnav.cli.main import main


def test_generates_and_prints_the_report(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "c"
    assert main(["data", "dialogue", "--out", str(out), "--samples", "300", "--seed", "1"]) == 0
    printed = capsys.readouterr().out
    assert "Categories (paper Table II)" in printed
    assert "distinct transcripts / samples" in printed
    assert (out / "manifest.json").is_file()


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--speakers", "ada", "zork"], "unknown speaker 'zork'"),
        (["--samples", "0"], "samples must be at least 1"),
        (["--phrasings", "eval_sets/phrasings-v1.json"], "--phrasings and --phrasings-set go"),
        (["--phrasings", "nowhere.json", "--phrasings-set", "a"], "cannot read phrasings file"),
    ],
)
def test_bad_input_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], needle: str
) -> None:
    code = main(["data", "dialogue", "--out", str(tmp_path / "c"), *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert needle in err
    assert len(err.strip().splitlines()) == 1


def test_non_empty_folder_without_force(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "old.txt").write_text("x")
    assert main(["data", "dialogue", "--out", str(tmp_path), "--samples", "10"]) == 2
    assert "--force" in capsys.readouterr().err
    assert main(["data", "dialogue", "--out", str(tmp_path), "--samples", "10", "--force"]) == 0


def test_empty_out_is_an_error(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["data", "dialogue", "--out", "", "--samples", "10"]) == 2
    assert "--out" in capsys.readouterr().err


def test_a_phrasing_set_is_recorded_in_the_manifest(tmp_path: Path) -> None:
    shipped = Path(__file__).resolve().parents[3] / "eval_sets" / "phrasings-v1.json"
    out = tmp_path / "c"
    args = ["--samples", "200", "--phrasings", str(shipped), "--phrasings-set", "i"]
    assert main(["data", "dialogue", "--out", str(out), *args]) == 0
    config = json.loads((out / "manifest.json").read_text(encoding="utf-8"))["config"]
    assert dict(config["phrasings"])["goal-F"][0] == ("it's straight ahead at the end")
