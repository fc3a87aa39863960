"""The recording drive: ideal route poses, true-map and SLAM sources, recordings, crops codec."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dialnav.data.nav import (
    STORE_CROP,
    DriveConfig,
    TrueMapSource,
    decode_crops,
    drawn_scene,
    encode_crops,
    record_scene,
    route_poses,
)
from dialnav.data.nav.drive import SOURCES
from dialnav.errors import ConfigError
from dialnav.nav import crop_grid
from dialnav.types import Pose2D


def test_route_poses_drive_at_speed_and_turn_in_place() -> None:
    poses = route_poses(np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]]), DriveConfig(rate=10.0))
    steps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
    assert steps.max() == pytest.approx(0.1, abs=1e-6)  # 1 m/s at 10 Hz
    corner = np.flatnonzero(np.hypot(poses[:, 0] - 4.0, poses[:, 1]) < 1e-9)
    assert len(corner) >= 15  # about π/2 s turning on the spot at 1 rad/s
    assert poses[corner[-1], 2] == pytest.approx(math.pi / 2, abs=0.11)
    assert len(poses) == pytest.approx(10 * (7 + math.pi / 2), abs=2)


def test_route_needs_two_distinct_points() -> None:
    with pytest.raises(ConfigError):
        route_poses(np.array([[1.0, 1.0], [1.0, 1.0]]))


def test_crop_codec_round_trips_to_a_255th() -> None:
    scene = drawn_scene("tee")
    crop = crop_grid(scene.grid, Pose2D(5.0, 0.3, 0.4), STORE_CROP)[None]
    np.testing.assert_allclose(decode_crops(encode_crops(crop)), crop, atol=1 / 255 + 1e-6)


def test_true_map_recording_is_labelled_and_located() -> None:
    scene = drawn_scene("elbow")
    rec = record_scene(scene, TrueMapSource())
    n = len(rec)
    assert rec.crops.shape == (n, 2, 96, 96)
    assert rec.goals.shape == (n, 10, 2)
    assert rec.status.shape == (n, 10)
    assert rec.odometer[-1] == pytest.approx(2 * (11 + 9), abs=0.2)  # out and back
    assert set(np.unique(rec.status)) == {0, 1, 2}  # forward, transition and failure all occur
    at_elbow = rec.junction_dist < 0.2
    assert np.all(np.asarray(scene.kinds)[rec.junction[at_elbow]] == "elbow")


def test_slam_recording_follows_the_route_and_estimates_the_pose() -> None:
    pytest.importorskip("dialnav.mapping")
    scene = drawn_scene("elbow")
    rec = record_scene(scene, SOURCES["slam"](0))
    assert len(rec) > 300
    err = np.hypot(*(rec.pose[:, :2] - rec.true_pose[:, :2]).T)
    assert np.median(err) < 0.3  # SLAM's map frame is the start's odometry frame
    assert rec.odometer[-1] > 30.0
    assert (rec.status == 1).any()


def test_slam_drive_turns_back_short_of_tight_tips_and_rejoins_past_a_block() -> None:
    from dialnav.data.nav.slam import _rejoin, _roomy

    scene = drawn_scene("elbow")  # a 1.8 m hallway: 0.9 m of room on the centreline
    kept = _roomy(scene, 0.7)
    assert 2 <= len(kept) <= len(scene.route)
    assert np.allclose(_roomy(scene, 0.5), scene.route)
    assert len(_roomy(scene, 5.0)) == len(scene.route)  # nothing roomy enough: keep the route
    # A spur out and back: blocked on the way out, the robot goes on where the route returns.
    out_back = [(float(x), 0.0) for x in range(6)] + [(float(x), 0.0) for x in range(4, -1, -1)]
    here = Pose2D(1.0, 0.0, 0.0)
    assert _rejoin(out_back, 2, here) == out_back.index((2.0, 0.0), 6)  # back within 1 m
    assert _rejoin([(0.0, 0.0), (5.0, 0.0), (9.0, 0.0)], 0, here) == 1  # no way back: next
