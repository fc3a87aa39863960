"""Frames of a robot standing still are dropped from datasets (built or relabelled)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialnav.cli.main import main
from dialnav.data.nav import (
    LabelConfig,
    NavDataConfig,
    Recording,
    StillConfig,
    build_dataset,
    load_manifest,
    load_shard,
    moving_mask,
    relabel_dataset,
)
from dialnav.data.nav.shards import write_manifest, write_shard
from dialnav.errors import ConfigError, DataError


def test_a_stuck_robot_keeps_one_frame_and_a_creep_one_per_min_move() -> None:
    # 10 frames driving 0.125 m each, 20 stuck, 12 creeping 1/64 m each, then 5 turning in place
    # (binary fractions, so the sums are exact).
    odo = np.concatenate(
        [np.arange(10) / 8, np.full(20, 9 / 8), 9 / 8 + np.arange(1, 13) / 64, np.full(5, 1.5)]
    )
    yaw = np.concatenate([np.zeros(42), np.radians(np.arange(1, 6) * 5.0)])
    keep = moving_mask(odo, yaw, StillConfig(min_move_m=1 / 16, min_turn_deg=2.0))
    assert keep[:10].all()
    assert not keep[10:30].any()  # the stuck frames repeat frame 9
    assert np.flatnonzero(keep[30:42]).tolist() == [3, 7, 11]  # every 4th frame of the creep
    assert keep[42:].all()  # 5° a frame
    assert moving_mask(odo, yaw, StillConfig(0.0, 0.0)).all()


@settings(max_examples=60, deadline=None)
@given(
    steps=st.lists(st.floats(0.0, 0.2), min_size=1, max_size=60),
    turns=st.lists(st.floats(-0.1, 0.1), min_size=60, max_size=60),
    move=st.floats(0.0, 0.3),
    turn_deg=st.floats(0.0, 10.0),
)
def test_kept_frames_are_apart_and_dropped_ones_near_the_last_kept(
    steps: list[float], turns: list[float], move: float, turn_deg: float
) -> None:
    odo = np.cumsum([0.0, *steps])
    yaw = np.cumsum([0.0, *turns[: len(steps)]])
    cfg = StillConfig(move, turn_deg)
    keep = moving_mask(odo, yaw, cfg)
    assert keep[0]
    last = 0
    for i in range(1, len(odo)):
        apart = odo[i] - odo[last] >= move or abs(yaw[i] - yaw[last]) >= math.radians(turn_deg)
        assert keep[i] == apart
        last = i if keep[i] else last


def test_bad_config_and_arrays_are_typed_errors() -> None:
    with pytest.raises(ConfigError, match="min_move_m"):
        StillConfig(min_move_m=-0.1)
    with pytest.raises(DataError, match="one length"):
        moving_mask(np.zeros(3), np.zeros(4))


@pytest.fixture(scope="module")
def stuck_data(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, int]:
    """A recorded dataset (nothing dropped) and a copy whose first shard has its frame 40
    repeated 25 more times, as a stuck robot records it."""
    clean = tmp_path_factory.mktemp("clean")
    doc = build_dataset(
        clean, NavDataConfig(suite="drawn-v0", buildings=2, source="true", still=StillConfig(0, 0))
    )
    stuck = tmp_path_factory.mktemp("stuck")
    shards = []
    for k, entry in enumerate(doc["shards"]):
        rec = Recording(**load_shard(clean, entry))
        if k == 0:
            rec = rec.take(
                np.repeat(np.arange(len(rec)), np.where(np.arange(len(rec)) == 40, 26, 1))
            )
        meta = {
            key: v for key, v in entry.items() if key not in ("file", "sha256", "frames", "stats")
        }
        shards.append(write_shard(stuck, entry["file"].removesuffix(".npz"), rec, meta))
    write_manifest(stuck, {**{k: v for k, v in doc.items() if k != "shards"}, "shards": shards})
    return clean, stuck, 25


def test_relabel_drops_the_repeats_and_labels_as_without_them(
    stuck_data: tuple[Path, Path, int], tmp_path: Path
) -> None:
    clean, stuck, repeats = stuck_data
    doc = relabel_dataset(stuck, tmp_path / "new", LabelConfig())
    ref = relabel_dataset(clean, tmp_path / "ref", LabelConfig())
    assert doc["config"]["still"] == StillConfig().to_dict()
    assert doc["still_dropped"] == repeats == doc["shards"][0]["still_dropped"]
    assert doc["frames"] == ref["frames"] == load_manifest(clean)["frames"]
    assert doc["stats"] == ref["stats"]
    for a, b in zip(doc["shards"], ref["shards"], strict=True):
        new, want = load_shard(tmp_path / "new", a), load_shard(tmp_path / "ref", b)
        np.testing.assert_array_equal(new["status"], want["status"])
        np.testing.assert_array_equal(new["crops"], want["crops"])
        np.testing.assert_allclose(new["goals"], want["goals"], atol=0.11)  # float32 ties
    kept_all = relabel_dataset(stuck, tmp_path / "all", LabelConfig(), still=StillConfig(0, 0))
    assert kept_all["frames"] == doc["frames"] + repeats
    assert kept_all["still_dropped"] == 0


def test_build_records_the_still_rule_and_the_cli_takes_it(
    stuck_data: tuple[Path, Path, int], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    clean, stuck, repeats = stuck_data
    doc = load_manifest(clean)
    assert doc["config"]["still"] == StillConfig(0, 0).to_dict()
    assert doc["still_dropped"] == 0
    out = tmp_path / "cli"
    argv = ["data", "nav", "--relabel", str(stuck), "--out", str(out), "--still-m", "0.05"]
    assert main(argv) == 0
    assert f"{repeats} still frames dropped" in capsys.readouterr().out
    assert load_manifest(out)["config"]["still"] == StillConfig(0.05, 2.0).to_dict()
