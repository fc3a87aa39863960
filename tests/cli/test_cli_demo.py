"""``dialnav demo`` (what ``make demo`` runs): the built-in dialogue, drive, record and replay."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path


def test_demo_asks_once_completes_and_writes_its_replay(tmp_path: Path) -> None:
    res = subprocess.run(
        [sys.executable, "-m", "dialnav.cli.main", "demo", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr
    robot_lines = [line for line in res.stdout.splitlines() if line.startswith("robot: ")]
    assert len(robot_lines) == 3  # the question, one follow-up, the thanks
    record = json.loads((tmp_path / "trial.json").read_text(encoding="utf-8"))
    assert record["robot_report"] == "done"
    assert record["outcome"] == "complete success"
    assert record["collisions"] == 0
    gif = tmp_path / "replay.gif"
    assert gif.read_bytes()[:6] in (b"GIF87a", b"GIF89a")
    assert f"replay: {gif}" in res.stdout
