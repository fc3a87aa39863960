"""Training: augmentation geometry, a smoke run (few steps, tiny data), resume, ONNX export."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.data.nav import (
    STORE_CROP,
    DriveScene,
    Hall,
    NavDataConfig,
    TrueMapSource,
    build_dataset,
    decode_crops,
    draw_halls,
    drawn_scene,
    encode_crops,
    record_scene,
)
from dialnav.data.nav.shards import load_manifest
from dialnav.errors import DataError, ModelError
from dialnav.nav import CnnPolicy, CropConfig, check_policy, crop_grid
from dialnav.nav.cnn import MIRROR
from dialnav.types import Pose2D

torch = pytest.importorskip("torch")
pytest.importorskip("onnx")
pytest.importorskip("onnxruntime")

from dialnav.train.nav import (  # noqa: E402 - after the skips
    MapNoise,
    TrainConfig,
    load_checkpoint,
    load_splits,
    status_weights,
    train_nav,
)
from dialnav.train.nav_augment import cut_crops, mirror_maps, move_goals  # noqa: E402


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("navdata")
    build_dataset(out, NavDataConfig(suite="drawn-v0", buildings=2, source="true"))
    return out


@pytest.mark.parametrize(
    ("rot_deg", "shift"), [(0.0, 0.0), (12.0, 0.0), (0.0, 0.35), (-10.0, -0.3)]
)
def test_augmented_crop_is_the_crop_of_the_moved_robot(rot_deg: float, shift: float) -> None:
    grid = drawn_scene("tee").grid
    pose = Pose2D(12.0, 0.0, 0.2)
    stored = encode_crops(crop_grid(grid, pose, STORE_CROP)[None])
    from dialnav.data.nav import decode_crops

    rot = math.radians(rot_deg)
    cut = cut_crops(
        torch,
        torch.from_numpy(decode_crops(stored)),
        CropConfig(),
        torch.tensor([rot]),
        torch.tensor([shift]),
    )
    moved = pose.compose(Pose2D(0.0, shift, rot))
    want = crop_grid(grid, moved, CropConfig())
    assert np.abs(cut[0].numpy() - want).mean() < 0.03


def test_goals_move_with_the_robot_and_failures_stay_put() -> None:
    goals = torch.tensor([[[5.0, 0.0], [0.0, 0.0]]])
    status = torch.tensor([[0, 2]])
    moved = move_goals(torch, goals, status, torch.tensor([math.pi / 2]), torch.tensor([1.0]))
    # Robot 1 m to the left, turned left: the goal 5 m ahead is now 5 m to its right, 1 m on.
    assert moved[0, 0].tolist() == pytest.approx([-1.0, -5.0], abs=1e-5)
    assert moved[0, 1].tolist() == [0.0, 0.0]


def test_smoke_training_checkpoints_exports_and_resumes(tiny_data: Path, tmp_path: Path) -> None:
    cfg = TrainConfig(epochs=2, batch_maps=16, max_steps=3, threads=1)
    summary = train_nav(tiny_data, tmp_path, cfg)
    assert summary["step"] == 3
    assert len(summary["history"]) == 1
    state = load_checkpoint(tmp_path / "checkpoint.pt")
    assert state["data"]["manifest_hash"] == summary["data"]["manifest_hash"]
    assert state["model_args"]["channels"] == [16, 32, 48, 64] or state["model_args"][
        "channels"
    ] == (16, 32, 48, 64)
    assert 0.0 <= state["best"]["status_accuracy"] <= 1.0
    policy = CnnPolicy.load(tmp_path / "nav-cnn.onnx")
    check_policy(policy)
    assert policy.info["data_manifest_hash"] == summary["data"]["manifest_hash"]
    # The artefact carries the status weights its cross-entropy used (the policy divides them out).
    assert np.allclose(policy.info["status_weights"], state["status_weights"])
    assert np.asarray(state["status_weights"]).shape == (10, 3)
    assert (tmp_path / "nav-cnn.onnx").stat().st_size < 5_000_000
    # Resume: two more steps continue from step 3 in a second epoch.
    more = train_nav(
        tiny_data, tmp_path, TrainConfig(epochs=2, batch_maps=16, max_steps=5, threads=1)
    )
    assert more["step"] == 5
    assert [h["epoch"] for h in more["history"]] == [1, 2]


def test_batches_made_ahead_train_the_same_network(tiny_data: Path, tmp_path: Path) -> None:
    # The worker thread makes the same batches in the same order (one shared random generator,
    # with map noise, turned labels and mirroring all drawing from it), so the weights match.
    states = []
    for prefetch in (False, True):
        cfg = TrainConfig(
            epochs=2,
            batch_maps=8,
            max_steps=5,
            threads=1,
            noise=MapNoise(share=0.5),
            turn_labels=True,
            prefetch=prefetch,
        )
        out = tmp_path / f"prefetch-{prefetch}"
        summary = train_nav(tiny_data, out, cfg)
        assert summary["step"] == 5
        states.append(load_checkpoint(out / "checkpoint.pt")["model"])
    assert states[0].keys() == states[1].keys()
    for name in states[0]:
        assert torch.equal(states[0][name], states[1][name]), name


def test_resuming_on_other_data_is_refused(tiny_data: Path, tmp_path: Path) -> None:
    train_nav(tiny_data, tmp_path, TrainConfig(epochs=1, batch_maps=16, max_steps=1, threads=1))
    other = tmp_path / "other"
    build_dataset(other, NavDataConfig(suite="drawn-v0", buildings=1, source="true"))
    with pytest.raises(ModelError, match="other data"):
        train_nav(other, tmp_path, TrainConfig(epochs=1, batch_maps=16, max_steps=1, threads=1))


def test_turned_labels_need_the_datasets_labelling_rule(tiny_data: Path) -> None:
    doc = load_manifest(tiny_data)
    doc["config"] = {k: v for k, v in doc["config"].items() if k != "label"}
    train, _ = load_splits(tiny_data, doc, TrainConfig())  # stored labels need no rule
    assert train.label is None
    with pytest.raises(DataError, match="labelling rule"):
        load_splits(tiny_data, doc, TrainConfig(turn_labels=True))


def test_cli_trains(tiny_data: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    args = ["train", "nav", "--data", str(tiny_data), "--out", str(tmp_path), "--epochs", "1"]
    assert main([*args, "--max-steps", "2", "--batch", "8", "--threads", "1"]) == 0
    assert "best epoch 1" in capsys.readouterr().out
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["step"] == 2
    assert summary["config"]["turn_labels"] is False
    assert summary["config"]["prefetch"] is True
    turned = tmp_path / "turned"
    args = ["train", "nav", "--data", str(tiny_data), "--out", str(turned), "--epochs", "1"]
    assert main([*args, "--max-steps", "1", "--batch", "8", "--turn-labels", "--no-prefetch"]) == 0
    config = json.loads((turned / "summary.json").read_text())["config"]
    assert config["turn_labels"] is True
    assert config["prefetch"] is False
    noisy = tmp_path / "noisy"
    args = ["train", "nav", "--data", str(tiny_data), "--out", str(noisy), "--epochs", "1"]
    assert main([*args, "--max-steps", "2", "--batch", "8", "--map-noise", "0.5"]) == 0
    assert json.loads((noisy / "summary.json").read_text())["config"]["noise"]["share"] == 0.5
    assert main([*args, "--map-noise", "2"]) == 2  # not a share: a clear error, no traceback
    assert main(["train", "nav", "--data", str(tmp_path / "none"), "--out", str(tmp_path)]) == 2


def _elbow(side: float) -> DriveScene:
    """The drawn elbow turning left (``side`` 1) or its mirror image, turning right (-1)."""
    halls = [Hall(0, 0, 12, 0, 1.8), Hall(12, 0, 12, 10 * side, 1.8)]
    route = np.array([(1, 0), (12, 0), (12, 9 * side), (12, 0), (1, 0)], dtype=np.float64)
    return DriveScene("elbow", draw_halls(halls), route, np.zeros((0, 2)), ())


def test_mirrored_maps_carry_the_labels_of_the_mirror_world() -> None:
    left, right = (record_scene(_elbow(s), TrueMapSource()) for s in (1.0, -1.0))
    assert len(left) == len(right)
    assert (left.status != right.status).any()  # the two worlds disagree on left/right commands
    crops, goals, status = mirror_maps(
        torch,
        torch.from_numpy(decode_crops(left.crops)),
        torch.from_numpy(left.goals),
        torch.from_numpy(left.status.astype(np.int64)),
        torch.ones(len(left), dtype=torch.bool),
    )
    assert np.abs(crops.numpy() - decode_crops(right.crops)).mean() < 0.03
    assert (status.numpy() == right.status).mean() > 0.99  # a few frames at sector edges
    same = status.numpy() == right.status
    err = np.hypot(*(goals.numpy() - right.goals)[same].T)
    assert (err < 0.2).mean() > 0.98  # (a few goals are ties between positions, picked apart)
    assert sorted(MIRROR) == list(range(10))
    assert all(MIRROR[MIRROR[i]] == i for i in range(10))


def test_status_weights_favour_each_commands_rare_statuses() -> None:
    status = np.zeros((100, 10), dtype=np.int64)
    status[:2, 0] = 1  # end_left: 2 transitions, 18 failures, 80 forward
    status[2:20, 0] = 2
    status[:50, 6] = 1  # int-B_backward: half transitions
    w = status_weights(status, mirrored=False)
    assert w.shape == (10, 3)
    assert w[0, 1] > w[0, 2] > w[0, 0]  # the rarer, the heavier — per command
    assert w[0, 1] == pytest.approx(np.sqrt(100 / (3 * 2)))
    assert w[6, 0] == pytest.approx(w[6, 1])
    assert status_weights(status, mirrored=False, cap=3.0)[1].max() == 3.0  # never seen: capped
    both = status_weights(status, mirrored=True)  # end_left and end_right share their counts
    assert both[0].tolist() == both[1].tolist()
    assert both[0, 1] == pytest.approx(np.sqrt(200 / (3 * 2)))
