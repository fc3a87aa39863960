"""Ensembles: networks of several seeds exported as one ONNX graph that averages them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from tests.nav.conftest import SCENES, scene_crop

from dialnav.cli.main import main
from dialnav.data.nav import NavDataConfig, build_dataset
from dialnav.errors import ConfigError
from dialnav.nav import CnnPolicy, check_policy
from dialnav.plan.commands import COMMAND_NAMES

pytest.importorskip("torch")
pytest.importorskip("onnx")
pytest.importorskip("onnxruntime")

from dialnav.train.nav import EXPORT_NAME, TrainConfig
from dialnav.train.nav_ensemble import member_dir, train_ensemble

CFG = TrainConfig(epochs=1, batch_maps=16, max_steps=2, threads=1)


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("navdata")
    build_dataset(out, NavDataConfig(suite="drawn-v0", buildings=2, source="true"))
    return out


def _inputs() -> tuple[np.ndarray, np.ndarray]:
    crops = np.stack([scene_crop(n) for n in sorted(SCENES) for _ in COMMAND_NAMES])
    codes = np.tile(np.eye(len(COMMAND_NAMES), dtype=np.float32), (len(SCENES), 1))
    return crops, codes


def test_ensemble_is_the_average_of_its_members(tiny_data: Path, tmp_path: Path) -> None:
    summary = train_ensemble(tiny_data, tmp_path, [0, 1], CFG)
    ensemble = CnnPolicy.load(tmp_path / EXPORT_NAME)
    check_policy(ensemble)
    members = [CnnPolicy.load(member_dir(tmp_path, s) / EXPORT_NAME) for s in (0, 1)]
    crops, codes = _inputs()
    goal, logits = ensemble.raw(crops, codes)
    parts = [m.raw(crops, codes) for m in members]
    assert not np.allclose(parts[0][1], parts[1][1], atol=1e-3)  # the seeds differ
    assert goal == pytest.approx(0.5 * (parts[0][0] + parts[1][0]), abs=1e-5)
    assert logits == pytest.approx(0.5 * (parts[0][1] + parts[1][1]), abs=1e-5)
    member_seconds = [m["train_seconds"] for m in summary["members"]]
    assert summary["train_seconds"] == pytest.approx(sum(member_seconds))
    assert [e["seed"] for e in ensemble.info["ensemble"]] == [0, 1]
    assert ensemble.info["val_metrics"] == summary["best"]
    assert 0.0 <= summary["best"]["status_accuracy"] <= 1.0
    size = (tmp_path / EXPORT_NAME).stat().st_size
    assert size == pytest.approx(
        2 * (member_dir(tmp_path, 0) / EXPORT_NAME).stat().st_size, rel=0.05
    )


def test_a_finished_member_is_reused_not_retrained(tiny_data: Path, tmp_path: Path) -> None:
    first = train_ensemble(tiny_data, tmp_path, [3, 4], CFG)
    again = train_ensemble(tiny_data, tmp_path, [3, 4], CFG)
    assert [m["step"] for m in again["members"]] == [2, 2]
    assert again["train_seconds"] == first["train_seconds"]


@pytest.mark.parametrize("seeds", [[0], [1, 1]])
def test_an_ensemble_needs_two_different_seeds(
    tiny_data: Path, tmp_path: Path, seeds: list[int]
) -> None:
    with pytest.raises(ConfigError, match="different seeds"):
        train_ensemble(tiny_data, tmp_path, seeds, CFG)


def test_cli_trains_an_ensemble(
    tiny_data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    args = ["train", "nav", "--data", str(tiny_data), "--out", str(tmp_path), "--epochs", "1"]
    assert main([*args, "--max-steps", "1", "--batch", "8", "--seeds", "5", "6"]) == 0
    assert "ensemble of seeds 5 6" in capsys.readouterr().out
    assert json.loads((tmp_path / "summary.json").read_text())["seeds"] == [5, 6]
    assert (member_dir(tmp_path, 6) / "best.pt").is_file()
