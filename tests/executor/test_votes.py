"""The vote: ties and the ballot's window and confirmation."""

from __future__ import annotations

import pytest

from dialnav.executor.votes import Ballot, Vote, majority_of
from dialnav.nav import NavOutput, Status
from dialnav.types import Pose2D

F, T, X = Status.FORWARD, Status.TRANSITION, Status.FAILURE


def vote(status: Status, x: float = 1.0) -> Vote:
    return Vote(NavOutput(x, 0.0, status), Pose2D(x, 0.0, 0.0))


@pytest.mark.parametrize(
    ("statuses", "winner"),
    [
        ([F, T], F),  # a tie keeps driving …
        ([T, X], T),  # … then goes to transition
        ([F, T, X], F),
        ([X, X, T, F], X),
        ([T, T, F], T),
        ([], F),
    ],
)
def test_majority_of_breaks_ties_toward_driving_on(statuses: list[Status], winner: Status) -> None:
    assert majority_of([vote(s) for s in statuses]) is winner


def test_the_window_keeps_the_newest_votes_and_finds_the_newest_forward() -> None:
    ballot = Ballot(window=3, confirm=2)
    for i, s in enumerate([F, F, T, T]):
        ballot.window.append(vote(s, float(i)))
        assert ballot.full is (i >= 2)
    assert [v.output.status for v in ballot.window] == [F, T, T]
    newest = ballot.newest_forward()
    assert newest is not None
    assert newest.goal.x == 1.0
    assert ballot.tally() == {"forward": 1, "transition": 2}
    ballot.window.append(vote(T))
    assert ballot.newest_forward() is None


def test_confirmation_decides_once_there_are_enough_votes_and_resumes_from_them() -> None:
    ballot = Ballot(window=3, confirm=3)
    ballot.window.extend([vote(X), vote(X), vote(X)])
    assert ballot.confirm(vote(F, 1.0)) is None
    assert ballot.confirm(vote(X, 2.0)) is None
    assert ballot.confirm(vote(F, 3.0)) is F
    newest = ballot.resume()
    assert newest.goal.x == 3.0
    assert [v.goal.x for v in ballot.window] == [1.0, 2.0, 3.0]
