"""Shared fixtures for world tests: the real maps in ../shared/maps (skipped when absent)."""

from __future__ import annotations

from pathlib import Path

import pytest

MAPS = Path(__file__).resolve().parents[2] / "../shared/maps"
REAL_MAPS = {
    "willow": MAPS / "willow_garage/willow.yaml",
    "gdc2": MAPS / "ut_gdc_floor2/gdc2.yaml",
}


@pytest.fixture(params=sorted(REAL_MAPS))
def real_map_path(request: pytest.FixtureRequest) -> Path:
    path = REAL_MAPS[request.param]
    if not path.is_file():
        pytest.skip(f"real map {path} not present")
    return path
