"""``python -m dialnav`` runs the same command line as the console script."""

from __future__ import annotations

import subprocess
import sys


def test_python_dash_m_runs_the_cli() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "dialnav", "plan", "[forward, end, left, ?]"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    assert "category: need-last" in out.stdout


def test_python_dash_m_exits_2_on_bad_input() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "dialnav", "plan", "[forward, sideways]"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
