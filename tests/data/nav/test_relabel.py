"""Relabelling a recorded dataset: new labels from the shards' own poses, nothing else changed."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.data.nav import (
    LabelConfig,
    NavDataConfig,
    build_dataset,
    label_drive,
    load_manifest,
    load_shard,
    manifest_hash,
    relabel_dataset,
)
from dialnav.errors import DataError

PAPER = LabelConfig.paper()


@pytest.fixture(scope="module")
def paper_data(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("paper")
    build_dataset(out, NavDataConfig(suite="drawn-v0", buildings=2, source="true", label=PAPER))
    return out


def test_relabel_writes_a_new_dataset_with_new_labels_only(
    paper_data: Path, tmp_path: Path
) -> None:
    src = load_manifest(paper_data)
    before = {p.name: p.stat().st_mtime_ns for p in paper_data.iterdir()}
    doc = relabel_dataset(paper_data, tmp_path, LabelConfig())
    assert {
        p.name: p.stat().st_mtime_ns for p in paper_data.iterdir()
    } == before  # source only read
    assert doc["config"]["label"] == LabelConfig().to_dict()
    assert doc["config"]["suite"] == src["config"]["suite"]
    assert doc["relabelled"] == {"from": str(paper_data), "manifest_hash": manifest_hash(src)}
    assert [s["name"] for s in doc["shards"]] == [s["name"] for s in src["shards"]]
    changed = 0
    for old_entry, new_entry in zip(src["shards"], doc["shards"], strict=True):
        old, new = load_shard(paper_data, old_entry), load_shard(tmp_path, new_entry)
        for name in ("crops", "pose", "true_pose", "junction_dist", "odometer"):
            np.testing.assert_array_equal(old[name], new[name])
        goals, status = label_drive(new["pose"], LabelConfig())
        np.testing.assert_array_equal(new["status"], status)
        np.testing.assert_array_equal(new["goals"], goals)
        counts = np.bincount(new["status"][:, 3], minlength=3)  # int-L_left
        assert new_entry["stats"]["int-L_left"]["transition"] == counts[1]
        changed += int((old["status"] != new["status"]).sum())
    assert changed > 0
    assert doc["frames"] == src["frames"]


def test_relabelling_with_the_papers_rule_gives_back_the_recorded_labels(
    paper_data: Path, tmp_path: Path
) -> None:
    doc = relabel_dataset(paper_data, tmp_path, PAPER)
    src = load_manifest(paper_data)
    assert doc["stats"] == src["stats"]
    for old_entry, new_entry in zip(src["shards"], doc["shards"], strict=True):
        old, new = load_shard(paper_data, old_entry), load_shard(tmp_path, new_entry)
        np.testing.assert_array_equal(old["status"], new["status"])
        # Stored poses are float32: a tie between two positions one step apart (0.1 m at 10 Hz,
        # 1 m/s) may break the other way.
        np.testing.assert_allclose(old["goals"], new["goals"], atol=0.11)


def test_relabel_resumes_and_refuses_its_source_and_other_labellings(
    paper_data: Path, tmp_path: Path
) -> None:
    relabel_dataset(paper_data, tmp_path, LabelConfig())
    shard = tmp_path / load_manifest(tmp_path)["shards"][0]["file"]
    kept = shard.stat().st_mtime_ns
    (tmp_path / load_manifest(tmp_path)["shards"][1]["file"]).unlink()  # as if interrupted
    doc = relabel_dataset(paper_data, tmp_path, LabelConfig())
    assert len(doc["shards"]) == 2
    assert shard.stat().st_mtime_ns == kept
    with pytest.raises(DataError, match="another dataset or labelling"):
        relabel_dataset(paper_data, tmp_path, LabelConfig(side_ahead=0.5))
    with pytest.raises(DataError, match="source dataset"):
        relabel_dataset(paper_data, paper_data, LabelConfig())
    with pytest.raises(DataError, match="no manifest"):
        relabel_dataset(tmp_path / "nothing", tmp_path / "x", LabelConfig())


def test_cli_relabels(paper_data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "exec"
    assert main(["data", "nav", "--relabel", str(paper_data), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "frames from 2 buildings" in printed
    assert "int-L_left" in printed
    label = json.loads((out / "manifest.json").read_text())["config"]["label"]
    assert label == LabelConfig().to_dict()
    paper = tmp_path / "paper"
    assert (
        main(["data", "nav", "--relabel", str(out), "--out", str(paper), "--labels", "paper"]) == 0
    )
    assert load_manifest(paper)["stats"] == load_manifest(paper_data)["stats"]
