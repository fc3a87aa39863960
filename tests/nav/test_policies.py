"""Every NavPolicy passes check_policy; the geometric baseline reads drawn junctions right."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from tests.nav.conftest import CFG, scene_crop

from dialnav.errors import ConfigError, ModelError, NavigationError
from dialnav.nav import (
    POLICIES,
    CnnPolicy,
    CropConfig,
    GeometricPolicy,
    NavOutput,
    Status,
    check_policy,
    hallway_crop,
    make_policy,
)
from dialnav.plan import Command


def test_geometric_policy_conforms() -> None:
    check_policy(make_policy("geometric"))


def test_cnn_policy_conforms(random_cnn: Path) -> None:
    policy = make_policy("cnn", model=random_cnn)
    assert isinstance(policy, CnnPolicy)
    assert policy.info["note"] == "random weights"
    check_policy(policy)


def test_every_registered_policy_is_tested() -> None:
    assert set(POLICIES) == {"cnn", "geometric"}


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
