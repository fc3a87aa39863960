"""Every NavPolicy passes check_policy; the geometric baseline reads drawn junctions right."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest
from tests.nav.conftest import CFG, SCENES, scene_crop

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.errors import ConfigError, ModelError, NavigationError
from dialnav.nav import (
    POLICIES,
    CnnPolicy,
    CropConfig,
    GeometricPolicy,
    NavOutput,
    Status,
    check_policy,
    crop_grid,
    hallway_axis,
    hallway_crop,
    make_policy,
)
from dialnav.plan import Command
from dialnav.types import OccupancyGrid, Pose2D


def test_geometric_policy_conforms() -> None:
    check_policy(make_policy("geometric"))


def test_cnn_policy_conforms(random_cnn: Path) -> None:
    policy = make_policy("cnn", model=random_cnn)
    assert isinstance(policy, CnnPolicy)
    assert policy.info["note"] == "random weights"
    check_policy(policy)


@pytest.mark.parametrize("name", ["cnn", "cnn-argmax", "cnn-mirror"])
def test_cnn_policies_conform(random_cnn: Path, name: str) -> None:
    policy = make_policy(name, model=random_cnn)
    assert isinstance(policy, CnnPolicy)
    check_policy(policy)


def test_every_registered_policy_is_tested() -> None:
    assert set(POLICIES) == {"cnn", "cnn-argmax", "cnn-mirror", "geometric"}


@dataclass(frozen=True)
class _Sloppy:
    """Breaks the contract: a failure with a goal somewhere."""

    crop_config: CropConfig = CFG

    def predict(self, crop: np.ndarray, command: Command) -> NavOutput:
        return self.predict_batch(crop[None], [command])[0]

    def predict_batch(self, crops: np.ndarray, commands: Sequence[Command]) -> list[NavOutput]:
        if np.asarray(crops).shape[1:] != (3, 64, 64) or len(crops) != len(commands):
            raise NavigationError("bad crops")
        if any(c.name == "change-floor" for c in commands):
            raise NavigationError("bad command")
        return [NavOutput(1.0, 0.0, Status.FAILURE) for _ in commands]


def test_check_policy_catches_a_broken_policy() -> None:
    with pytest.raises(AssertionError, match="failure output must have goal"):
        check_policy(_Sloppy())  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("scene", "command", "status", "goal"),
    [
        ("hallway", "end_left", Status.FORWARD, (4.9, 0.0)),
        ("hallway", "int-L_left", Status.FORWARD, (4.9, 0.0)),
        ("hallway", "int-B_backward", Status.TRANSITION, (-4.9, 0.0)),
        ("t-end", "end_left", Status.TRANSITION, (0.0, 4.9)),
        ("t-end", "end_right", Status.TRANSITION, (0.0, -4.9)),
        ("t-end", "elbow_either", Status.FAILURE, (0.0, 0.0)),
        ("elbow-right", "elbow_right", Status.TRANSITION, (0.0, -4.9)),
        ("elbow-right", "elbow_either", Status.TRANSITION, (0.0, -4.9)),
        ("elbow-right", "elbow_left", Status.FAILURE, (0.0, 0.0)),
        ("dead-end", "end_left", Status.FAILURE, (0.0, 0.0)),
        ("dead-end", "int-R_right", Status.FAILURE, (0.0, 0.0)),
        ("branch-left", "int-L_left", Status.TRANSITION, (0.0, 4.9)),
        ("branch-left", "int-L_forward", Status.TRANSITION, (4.9, 0.0)),
        ("branch-left", "int-R_right", Status.FORWARD, (4.9, 0.0)),
        ("branch-right", "int-R_right", Status.TRANSITION, (0.0, -4.9)),
        ("branch-right", "int-L_left", Status.FORWARD, (4.9, 0.0)),
    ],
)
def test_geometric_policy_reads_drawn_junctions(
    scene: str, command: str, status: Status, goal: tuple[float, float]
) -> None:
    out = GeometricPolicy().predict(scene_crop(scene), Command.from_name(command))
    assert out.status is status
    assert np.hypot(out.goal_x - goal[0], out.goal_y - goal[1]) < 0.3


def test_geometric_policy_sees_a_dead_end_coming_but_not_too_early() -> None:
    policy = GeometricPolicy()
    cmd = Command.from_name("end_left")
    assert policy.predict(hallway_crop(CFG, wall_ahead=5.0), cmd).status is Status.FORWARD
    assert policy.predict(hallway_crop(CFG, wall_ahead=1.5), cmd).status is Status.FAILURE


def test_unknown_policy_and_missing_model_are_typed_errors(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="unknown navigation policy"):
        make_policy("telepathy")
    with pytest.raises(ModelError, match="no navigation model"):
        make_policy("cnn", model=tmp_path / "none.onnx")
    bad = tmp_path / "bad.onnx"
    bad.write_bytes(b"not a model")
    with pytest.raises(ModelError, match="not a loadable ONNX model"):
        CnnPolicy.load(bad)


def test_nav_model_env_names_the_weights_the_cnn_policies_load(
    random_cnn: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from dialnav.nav.cnn import DEFAULT_MODEL, MODEL_ENV, model_path

    monkeypatch.delenv(MODEL_ENV, raising=False)
    assert model_path() == DEFAULT_MODEL
    monkeypatch.setenv(MODEL_ENV, str(random_cnn))
    assert model_path() == random_cnn
    assert model_path(tmp_path / "x.onnx") == tmp_path / "x.onnx"  # an explicit path wins
    for name in ("cnn", "cnn-argmax"):
        check_policy(make_policy(name))
    monkeypatch.setenv(MODEL_ENV, str(tmp_path / "missing.onnx"))
    with pytest.raises(ModelError, match=r"missing\.onnx"):
        make_policy("cnn")


def test_shipped_cnn_conforms_and_reads_drawn_junctions() -> None:
    from dialnav.nav import DEFAULT_MODEL

    if not DEFAULT_MODEL.is_file():
        pytest.skip(f"no shipped model at {DEFAULT_MODEL}")
    policy = make_policy("cnn")
    check_policy(policy)
    assert DEFAULT_MODEL.stat().st_size < 5_000_000
    out = policy.predict(scene_crop("hallway"), Command.from_name("end_left"))
    assert out.status is Status.FORWARD
    assert out.goal_x > 3.0


@pytest.mark.parametrize("turn_deg", [-40.0, -25.0, -10.0, 0.0, 15.0, 30.0, 44.0])
def test_hallway_axis_follows_the_walls(turn_deg: float) -> None:
    # The robot turned by turn_deg: the hallway's axis lies at -turn_deg in its frame.
    halls, pose = SCENES["branch-left"]
    crop = crop_grid(draw_halls(halls), Pose2D(pose.x, pose.y, math.radians(turn_deg)), CFG)
    assert math.degrees(hallway_axis(crop, CFG)) == pytest.approx(-turn_deg, abs=1.5)


@pytest.mark.parametrize("turn_deg", [-30.0, -15.0, 15.0, 30.0])
def test_geometric_policy_reads_junctions_when_not_facing_down_the_hallway(
    turn_deg: float,
) -> None:
    # A robot turned off the hallway's axis still sees the branch on its left, not "forward".
    halls, pose = SCENES["branch-left"]
    crop = crop_grid(draw_halls(halls), Pose2D(pose.x, pose.y, math.radians(turn_deg)), CFG)
    out = GeometricPolicy().predict(crop, Command.from_name("int-L_left"))
    assert out.status is Status.TRANSITION
    bearing = math.degrees(math.atan2(out.goal_y, out.goal_x)) + turn_deg  # in the map frame
    assert bearing == pytest.approx(90.0, abs=8.0)


def _elbow_with(extra: list[Hall]) -> npt.NDArray[np.float32]:
    """Crop 1.2 m before the corner of a right elbow, with ``extra`` halls drawn in."""
    halls = [Hall(0, 0, 15, 0, 2.0), Hall(15, 0, 15, -10, 2.0), *extra]
    return crop_grid(draw_halls(halls), Pose2D(14.0, 0.0, 0.0), CFG)


def test_geometric_policy_does_not_drive_on_through_a_door_at_an_elbow() -> None:
    # An open office behind a 0.8 m door in the elbow's end wall: the hallway still ends.
    door = _elbow_with([Hall(15.5, 0, 17.5, 0, 0.8), Hall(19.0, -2.0, 19.0, 2.0, 3.0)])
    out = GeometricPolicy().predict(door, Command.from_name("elbow_right"))
    assert out.status is Status.TRANSITION
    assert out.goal_y < -3.0


def test_geometric_policy_drives_on_past_clutter() -> None:
    # A bin against the left wall narrows a 2 m hallway to 1.2 m: it still goes on.
    grid = draw_halls([Hall(0, 0, 30, 0, 2.0)])
    data = grid.data.copy()
    rows = slice(*(int((y - grid.origin.y) / grid.resolution) for y in (0.2, 1.0)))
    cols = slice(*(int((x - grid.origin.x) / grid.resolution) for x in (14.5, 15.0)))
    data[rows, cols] = 100
    cluttered = OccupancyGrid(data, grid.resolution, grid.origin)
    crop = crop_grid(cluttered, Pose2D(12.0, 0.0, 0.0), CFG)
    out = GeometricPolicy().predict(crop, Command.from_name("end_left"))
    assert out.status is Status.FORWARD
    assert out.goal_x > 3.0


@pytest.mark.parametrize("x", [16.0, 16.3, 16.6])
def test_geometric_policy_turns_at_a_t_whose_stem_runs_on_into_a_stub(x: float) -> None:
    # The stem runs 2 m past the crossing hallway's centre: the robot drives on to the stub's
    # end wall, and there the crossing hallway (now 1-1.6 m behind) is still the junction.
    halls = [Hall(0, 0, 17.0, 0, 2.0), Hall(15, -10, 15, 10, 2.0)]
    crop = crop_grid(draw_halls(halls), Pose2D(x, 0.0, 0.0), CFG)
    out = GeometricPolicy().predict(crop, Command.from_name("end_left"))
    assert out.status is Status.TRANSITION
    assert out.goal_y > 4.0
    assert out.goal_x == pytest.approx(15.0 - x, abs=0.3)


@pytest.mark.parametrize("x", [16.0, 16.5, 17.0])
def test_geometric_policy_forgets_a_branch_it_drove_past(x: float) -> None:
    halls = [Hall(0, 0, 30, 0, 2.0), Hall(15, 0, 15, 10, 2.0)]
    crop = crop_grid(draw_halls(halls), Pose2D(x, 0.0, 0.0), CFG)
    assert GeometricPolicy().predict(crop, Command.from_name("int-L_left")).status is Status.FORWARD


@pytest.mark.parametrize("key", ["dialnav.crop", "dialnav.commands"])
def test_an_artefact_without_its_crop_or_commands_is_a_model_error(
    random_cnn: Path, tmp_path: Path, key: str
) -> None:
    onnx = pytest.importorskip("onnx")
    model = onnx.load(str(random_cnn))
    kept = [p for p in model.metadata_props if p.key != key]
    del model.metadata_props[:]
    model.metadata_props.extend(kept)
    path = tmp_path / "stripped.onnx"
    onnx.save(model, str(path))
    with pytest.raises(ModelError, match=r"stripped\.onnx lacks readable"):
        CnnPolicy.load(path)
