"""A failure vote counts only where the hallway is seen to end (``CnnDecision.failure_within``):
v3 voted failure at corners with the hallway free to the crop's edge."""

from __future__ import annotations

import pytest
from tests.nav.conftest import CFG
from tests.nav.test_cnn_decision import policy

from dialnav.data.nav.scene import Hall, draw_halls
from dialnav.nav import Status, crop_grid
from dialnav.nav.cnn_decision import ARGMAX, CnnDecision, free_ahead
from dialnav.plan import Command
from dialnav.types import Pose2D

FAILS = (0.05, 0.25, 0.7)  # the network's status probabilities: failure
DOUBT = CnnDecision(failure_within=6.2)


def hallway(end: float, x: float = 12.0):
    """A 2 m wide hallway along +x ending at ``end`` (its free part reaches 1 m past it), seen
    from ``x`` facing +x."""
    return crop_grid(draw_halls([Hall(0, 0, end, 0, 2.0)]), Pose2D(x, 0.0, 0.0), CFG)


@pytest.mark.parametrize(("end", "expected"), [(14.0, 3.0), (16.0, 5.0), (30.0, 6.4)])
def test_free_ahead_measures_the_known_free_way_to_the_hallway_end_or_the_crop_edge(
    end: float, expected: float
) -> None:
    assert free_ahead(hallway(end), 2, CFG.resolution) == pytest.approx(expected, abs=0.21)


@pytest.mark.parametrize(
    ("end", "expected"),
    [
        (14.0, Status.FAILURE),  # the end 3 m ahead: the hallway is seen to end
        (16.0, Status.FAILURE),  # 5 m ahead: still inside the crop
        (30.0, Status.FORWARD),  # free to the crop edge: drive on 2 m
    ],
)
def test_a_failure_vote_counts_only_where_the_hallway_is_seen_to_end(
    end: float, expected: Status
) -> None:
    p = policy({"elbow_right": ((1.6, -0.3), FAILS)}, DOUBT)
    out = p.predict(hallway(end), Command.from_name("elbow_right"))
    assert out.status is expected
    assert out.goal == pytest.approx((0.0, 0.0) if expected is Status.FAILURE else (2.0, 0.0))


def test_other_commands_and_the_plain_reading_keep_the_networks_failure() -> None:
    open_crop = hallway(30.0)
    for name in ("int-B_backward", "int-L_left"):  # not corners: the network's failure stands
        p = policy({name: ((-2.0, 0.0), FAILS)}, DOUBT)
        assert p.predict(open_crop, Command.from_name(name)).status is Status.FAILURE
    plain = policy({"elbow_right": ((1.6, -0.3), FAILS)}, ARGMAX)
    assert plain.predict(open_crop, Command.from_name("elbow_right")).status is Status.FAILURE
