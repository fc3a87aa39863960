"""The executor's votes (paper §VI-C): one policy output per tick, with its goal in the map frame,
the majority that decides over them, and the ballot that holds them: the last ``window`` votes
cast while driving, and the ``confirm`` votes taken once stopped."""

from __future__ import annotations

from collections import Counter, deque
from collections.abc import Sequence
from dataclasses import dataclass

from dialnav.nav import NavOutput, Status
from dialnav.types import Pose2D

__all__ = ["Ballot", "Vote", "majority_of"]


@dataclass(frozen=True, slots=True)
class Vote:
    """One policy output and where its goal lies."""

    output: NavOutput
    goal: Pose2D  # the output's goal in the map frame


def majority_of(votes: Sequence[Vote] | deque[Vote]) -> Status:
    """The most common status; ties go to ``forward`` (keep driving), then ``transition``."""
    counts = Counter(v.output.status for v in votes)
    return max((Status.FORWARD, Status.TRANSITION, Status.FAILURE), key=lambda s: counts[s])


class Ballot:
    """The votes of one run of commands: a sliding ``window`` while driving, and the ``confirm``
    votes taken once stopped (:attr:`confirming`)."""

    def __init__(self, window: int, confirm: int) -> None:
        self.window: deque[Vote] = deque(maxlen=window)
        self.confirming: list[Vote] = []
        self._confirm = confirm

    @property
    def full(self) -> bool:
        """Whether the window holds ``window`` votes."""
        return len(self.window) == self.window.maxlen

    def newest_forward(self) -> Vote | None:
        """The newest ``forward`` vote in the window, if any."""
        return next((v for v in reversed(self.window) if v.output.status is Status.FORWARD), None)

    def tally(self) -> dict[str, int]:
        """How many votes in the window say each status."""
        return dict(Counter(str(v.output.status) for v in self.window))

    def confirm(self, vote: Vote) -> Status | None:
        """Take a confirming vote; the confirming votes' majority once there are ``confirm``."""
        self.confirming.append(vote)
        if len(self.confirming) < self._confirm:
            return None
        return majority_of(self.confirming)

    def resume(self) -> Vote:
        """Go back to driving with the confirming votes as the window; the newest of them."""
        self.window.clear()
        self.window.extend(self.confirming)
        return self.confirming[-1]
