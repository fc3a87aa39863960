"""``check_policy``: the conformance checker every :class:`NavPolicy` implementation must pass.

Like Gymnasium's ``check_env``: it checks the contract (shapes, types, determinism, batch form,
input validation, no mutation), not how well the policy navigates.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from dialnav.errors import NavigationError
from dialnav.nav.crop import CropConfig, local_to_crop
from dialnav.nav.output import NavOutput, Status
from dialnav.nav.policy import NavPolicy
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

__all__ = ["check_policy", "hallway_crop"]

F32Array = npt.NDArray[np.float32]


def hallway_crop(
    config: CropConfig, width: float = 2.0, wall_ahead: float | None = None
) -> F32Array:
    """A crop of a straight hallway along the robot's heading, ``width`` metres wide.

    With ``wall_ahead`` (metres) the hallway is closed by a wall that far ahead (a dead end).
    Space beyond the walls is unknown, as in a SLAM map.
    """
    n = config.size
    rows, cols = np.mgrid[0:n, 0:n].astype(np.float64) + 0.5
    half = 0.5 * n
    x = (half - rows) * config.resolution
    y = (half - cols) * config.resolution
    end = math.inf if wall_ahead is None else wall_ahead
    inside = (np.abs(y) < 0.5 * width) & (x < end)
    wall = (np.abs(y) < 0.5 * width + config.resolution) & (x < end + config.resolution) & ~inside
    crop = np.zeros((3, n, n), dtype=np.float32)
    crop[1][inside] = 1.0
    crop[2][wall] = 1.0
    crop[0][~inside & ~wall] = 1.0
    return crop


def _same(a: NavOutput, b: NavOutput) -> bool:
    return (
        a.status == b.status
        and math.isclose(a.goal_x, b.goal_x, abs_tol=1e-4)
        and math.isclose(a.goal_y, b.goal_y, abs_tol=1e-4)
    )


def _expect_error(fn: object, what: str) -> None:
    try:
        fn()  # type: ignore[operator]
    except NavigationError:
        return
    raise AssertionError(f"{what} must raise NavigationError")


def check_policy(policy: NavPolicy) -> None:
    """Raise ``AssertionError`` naming the first broken promise of the ``NavPolicy`` contract."""
    assert isinstance(policy, NavPolicy), f"{type(policy).__name__} lacks NavPolicy's methods"
    cfg = policy.crop_config
    assert isinstance(cfg, CropConfig), "crop_config must be a CropConfig"
    assert cfg.half_extent >= 5.0, f"crop must see ≥ 5 m around the robot, sees {cfg.half_extent}"
    commands = [Command.from_name(n) for n in COMMAND_NAMES]
    crops = np.stack(
        [
            hallway_crop(cfg),
            hallway_crop(cfg, width=3.0, wall_ahead=1.5),
            np.concatenate([np.ones((1, cfg.size, cfg.size)), np.zeros((2, cfg.size, cfg.size))]),
        ]
    ).astype(np.float32)
    before = crops.copy()
    bound = cfg.half_extent * math.sqrt(2.0) + 1e-6
    singles: list[NavOutput] = []
    for crop in crops:
        for command in commands:
            out = policy.predict(crop, command)
            assert isinstance(out, NavOutput), f"predict returned {type(out).__name__}"
            assert isinstance(out.status, Status), f"status {out.status!r} is not a Status"
            assert math.hypot(*out.goal) <= bound, f"goal {out.goal} lies outside the crop"
            if out.status is Status.FAILURE:
                assert out.goal == (0.0, 0.0), (
                    f"a failure output must have goal (0, 0), got {out.goal}"
                )
            if out.probs is not None:
                assert len(out.probs) == 3, "probs must hold three statuses"
                assert math.isclose(sum(out.probs), 1.0, abs_tol=1e-4), "probs must sum to 1"
                assert min(out.probs) >= 0.0, "probs must be non-negative"
            assert _same(out, policy.predict(crop, command)), "predict must be deterministic"
            singles.append(out)
    assert np.array_equal(crops, before), "predict must not modify its input"
    batch_crops = np.repeat(crops, len(commands), axis=0)
    batch = policy.predict_batch(batch_crops, commands * len(crops))
    assert len(batch) == len(singles), "predict_batch must return one output per input"
    for i, (a, b) in enumerate(zip(singles, batch, strict=True)):
        assert _same(a, b), f"predict_batch[{i}] = {b} differs from predict = {a}"
    assert policy.predict_batch(crops[:0], []) == [], "an empty batch gives an empty list"
    wrong = np.zeros((3, cfg.size + 2, cfg.size + 2), dtype=np.float32)
    _expect_error(lambda: policy.predict(wrong, commands[0]), "a crop of the wrong shape")
    _expect_error(
        lambda: policy.predict_batch(crops, commands[:1]), "crops and commands of different lengths"
    )
    floor = Command("change-floor", goal="goal-L")
    _expect_error(lambda: policy.predict(crops[0], floor), "a change-floor command")
    # A crop is within what the policy is for: a point ahead is ahead (frame sanity).
    row, col = local_to_crop(1.0, 0.0, cfg)
    assert row < 0.5 * cfg.size, "crop frame is broken: ahead must be up"
    assert math.isclose(col, 0.5 * cfg.size), "crop frame is broken: ahead must be centred"
