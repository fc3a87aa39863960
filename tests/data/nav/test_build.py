"""Datasets: shards + manifest, statistics, resuming, integrity, held-out suites refused, CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.data.nav import NavDataConfig, build_dataset, load_manifest, load_shard, scene_specs
from dialnav.errors import ConfigError, DataError

TINY = NavDataConfig(suite="drawn-v0", buildings=2, source="true")


def test_dataset_has_versioned_shards_manifest_and_stats(tmp_path: Path) -> None:
    doc = build_dataset(tmp_path, TINY)
    assert doc["format"] == "dialnav-nav-data-v1"
    assert [s["name"] for s in doc["shards"]] == ["drawn-tee", "drawn-elbow"]
    arrays = load_shard(tmp_path, doc["shards"][0])
    assert arrays["status"].shape == (doc["shards"][0]["frames"], 10)
    total = sum(sum(c.values()) for c in doc["stats"].values())
    assert total == 10 * doc["frames"]
    assert doc["stats"]["int-B_backward"]["transition"] > 0
    assert doc["stats"]["end_left"]["failure"] > 0
    counts = np.bincount(arrays["status"][:, 0], minlength=3)
    assert doc["shards"][0]["stats"]["end_left"]["forward"] == counts[0]


def test_rerun_resumes_and_keeps_finished_shards(tmp_path: Path) -> None:
    build_dataset(tmp_path, NavDataConfig(suite="drawn-v0", buildings=1, source="true"))
    first = (tmp_path / "drawn-tee.npz").stat().st_mtime_ns
    # Same configuration but more buildings would be another configuration: refused.
    with pytest.raises(DataError, match="another configuration"):
        build_dataset(tmp_path, TINY)
    specs = scene_specs(TINY)
    doc = build_dataset(
        tmp_path, NavDataConfig(suite="drawn-v0", buildings=1, source="true"), specs
    )
    assert len(doc["shards"]) == 2
    assert (tmp_path / "drawn-tee.npz").stat().st_mtime_ns == first


def test_corrupt_shard_and_manifest_are_typed_errors(tmp_path: Path) -> None:
    doc = build_dataset(tmp_path, NavDataConfig(suite="drawn-v0", buildings=1, source="true"))
    shard = tmp_path / doc["shards"][0]["file"]
    shard.write_bytes(shard.read_bytes()[:-10])
    with pytest.raises(DataError, match="checksum"):
        load_shard(tmp_path, doc["shards"][0])
    (tmp_path / "manifest.json").write_text("{not json")
    with pytest.raises(DataError, match="not a readable manifest"):
        load_manifest(tmp_path)
    with pytest.raises(DataError, match=r"no manifest\.json"):
        load_manifest(tmp_path / "nothing")


def test_held_out_suite_and_unknown_names_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="held-out"):
        build_dataset(tmp_path, NavDataConfig(suite="office-test-v0"))
    with pytest.raises(ConfigError, match="unknown scene suite"):
        build_dataset(tmp_path, NavDataConfig(suite="mars-v0"))
    with pytest.raises(ConfigError, match="unknown map source"):
        build_dataset(tmp_path, NavDataConfig(suite="drawn-v0", source="dreams"))


def test_world_suite_selects_distinct_buildings_by_seed() -> None:
    a = [n for n, _, _ in scene_specs(NavDataConfig(buildings=3, seed=0))]
    b = [n for n, _, _ in scene_specs(NavDataConfig(buildings=3, seed=1))]
    assert len(set(a)) == 3
    assert all(n.startswith("office-train-v0-") for n in a)
    assert a != b


def test_cli_writes_a_dataset(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "d"
    args = ["data", "nav", "--out", str(out), "--suite", "drawn-v0", "--buildings", "1"]
    assert main([*args, "--source", "true"]) == 0
    assert "frames from 1 buildings" in capsys.readouterr().out
    assert json.loads((out / "manifest.json").read_text())["config"]["source"] == "true"
    assert main(["data", "nav", "--out", str(tmp_path / "e"), "--suite", "office-test-v0"]) == 2
