"""``python -m dialnav`` runs the same command line as the console script."""

from __future__ import annotations

import subprocess
import sys


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "dialnav", *args], capture_output=True, text=True, check=False
    )


def test_python_dash_m_runs_the_cli() -> None:
    out = _run("plan", "[forward, end, left, ?]")
    assert out.returncode == 0, out.stderr
    assert "category: need-last" in out.stdout


def test_python_dash_m_exits_2_on_bad_input() -> None:
    out = _run("plan", "[forward, sideways]")
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
