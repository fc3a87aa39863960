"""The mirrored reading of the CNN policy: a crop read together with its mirror image (columns
reversed, command mirrored left ↔ right, goal mirrored back) is exactly mirror-symmetric."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from tests.nav.conftest import CFG, SCENES, scene_crop
from tests.nav.test_cnn_decision import HALLWAY, policy

from dialnav.nav import CnnPolicy, Status, make_policy
from dialnav.nav.cnn import MIRROR, mirror_crops
from dialnav.nav.cnn_decision import ARGMAX, MIRROR_ARGMAX, CnnDecision
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

MIRRORED = {
    "end_left": "end_right",
    "int-L_forward": "int-R_forward",
    "int-L_left": "int-R_right",
    "int-B_backward": "int-B_backward",
    "elbow_left": "elbow_right",
    "elbow_either": "elbow_either",
}


def test_mirror_swaps_left_and_right_commands_and_is_its_own_inverse() -> None:
    pairs = {**MIRRORED, **{b: a for a, b in MIRRORED.items()}}
    assert [COMMAND_NAMES[MIRROR[i]] for i in range(10)] == [pairs[n] for n in COMMAND_NAMES]
    assert all(MIRROR[MIRROR[i]] == i for i in range(10))


def test_mirrored_crop_is_the_crop_of_the_mirror_world() -> None:
    # The same T-branch driven both ways: on the left, then on the right of the robot.
    left, right = scene_crop("branch-left"), scene_crop("branch-right")
    assert np.abs(mirror_crops(left) - right).mean() < 0.01
    assert np.abs(left - right).mean() > 0.05  # (not a symmetric picture)
    assert np.array_equal(mirror_crops(mirror_crops(left)), left)


def _batch() -> tuple[np.ndarray, list[Command]]:
    names = sorted(SCENES)
    crops = np.stack([scene_crop(n) for n in names for _ in COMMAND_NAMES])
    return crops, [Command.from_name(c) for _ in names for c in COMMAND_NAMES]


def _mirrored(commands: list[Command]) -> list[Command]:
    return [Command.from_name(COMMAND_NAMES[MIRROR[c.index]]) for c in commands]


@pytest.mark.parametrize("decision", [MIRROR_ARGMAX, replace(MIRROR_ARGMAX, fire_ahead=1.5)])
def test_mirror_reading_is_exactly_mirror_symmetric(
    random_cnn: Path, decision: CnnDecision
) -> None:
    p = CnnPolicy.load(random_cnn, decision=decision)
    crops, commands = _batch()
    out = p.predict_batch(crops, commands)
    back = p.predict_batch(mirror_crops(crops), _mirrored(commands))
    for a, b in zip(out, back, strict=True):
        assert b.status is a.status
        assert b.probs == pytest.approx(a.probs, abs=1e-5)
        assert (b.goal_x, -b.goal_y) == pytest.approx((a.goal_x, a.goal_y), abs=1e-5)


def test_the_plain_network_is_not_mirror_symmetric(random_cnn: Path) -> None:
    # What the mirrored reading buys: random weights read a mirror image differently.
    p = CnnPolicy.load(random_cnn, decision=ARGMAX)
    crops, commands = _batch()
    out = p.predict_batch(crops, commands)
    back = p.predict_batch(mirror_crops(crops), _mirrored(commands))
    gap = max(
        abs(a.goal_y + b.goal_y) + abs(a.probs[0] - b.probs[0])
        for a, b in zip(out, back, strict=True)
    )
    assert gap > 1e-3


def test_mirror_reading_averages_goals_and_logits_of_the_two_readings() -> None:
    answers = {
        "int-L_left": ((1.0, 2.0), (0.2, 0.7, 0.1)),
        "int-R_right": ((3.0, -4.0), (0.6, 0.3, 0.1)),  # what the mirror image says
    }
    p = policy(answers, MIRROR_ARGMAX)
    out = p.predict(HALLWAY, Command.from_name("int-L_left"))
    assert out.goal == pytest.approx((2.0, 3.0))  # (1, 2) and (3, 4) mirrored back
    logits = 0.5 * (np.log([0.2, 0.7, 0.1]) + np.log([0.6, 0.3, 0.1]))
    want = np.exp(logits) / np.exp(logits).sum()
    assert out.probs == pytest.approx(tuple(want), abs=1e-6)
    assert out.status is Status.TRANSITION
    seen = p._session.crops
    assert len(seen) == 2  # one network call of two crops: the crop and its mirror image
    assert np.array_equal(seen[1], HALLWAY[..., ::-1])


def test_cnn_mirror_is_registered_as_the_mirrored_arg_max(random_cnn: Path) -> None:
    p = make_policy("cnn-mirror", model=random_cnn)
    assert isinstance(p, CnnPolicy)
    assert p.decision == MIRROR_ARGMAX
    assert make_policy("cnn-argmax", model=random_cnn).decision == ARGMAX  # type: ignore[attr-defined]
    assert p.crop_config == CFG
