"""A turn being driven, and where it ends (paper §VI-C).

A confirmed transition heads for the mean of its confirming outputs' transition goals, turned into
a navigator goal by :func:`~dialnav.executor.turns.turn_goal` along the axis of the hallway the
robot stopped in. A turn ends just inside the new hallway (``turn_depth`` past the junction, where
the goal's branch crosses that axis), so a junction soon after it is not driven past unseen; the
last turn stops at least ``final_depth`` past its junction, where the goal hallway's walls begin on
both sides (the start of the goal hallway). A turn-around ends facing back down the hallway; where
the hallway is too narrow to turn on the spot it ends ``turnaround_wait`` s after arriving, and the
robot travels on in reverse (:class:`~dialnav.executor.travel.Travel`). A pass (a transition
straight on past a branch) may end close past its junction, where a policy still counts that
branch: the robot then drives on, reading the passed command (whose goals point ahead whether or
not a branch is there), until it is ``pass_depth`` from where the pass was decided
(:class:`Pass`), so the next command ("take the next right") does not fire on the branch just
passed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from dialnav.executor.config import ExecutorConfig
from dialnav.executor.hallway import in_goal_hallway
from dialnav.executor.turns import TurnGoal, mean_goal, turn_goal
from dialnav.executor.votes import Vote
from dialnav.nav import CropConfig, Status, crop_grid, hallway_axis
from dialnav.plan import Command
from dialnav.types import OccupancyGrid, Pose2D, wrap_angle

__all__ = ["TURN_AROUND", "Pass", "Turn", "plan_turn"]

TURN_AROUND = "int-B_backward"  # the turn that must end facing the other way …
_TURNED_AROUND = math.radians(30.0)  # … to within this of straight back down the hallway


def plan_turn(
    votes: Sequence[Vote],
    pose: Pose2D,
    yaw: float,
    grid: OccupancyGrid,
    *,
    crop: CropConfig,
    config: ExecutorConfig,
    last: bool,
) -> TurnGoal:
    """Where the transition the confirming ``votes`` decided heads, the robot stopped at ``pose``
    and having read them facing ``yaw`` (map frame, rad); ``last`` for the plan's last turn."""
    goal = mean_goal([v.goal for v in votes if v.output.status is Status.TRANSITION])
    stopped = Pose2D(pose.x, pose.y, yaw)
    image = crop_grid(grid, stopped, crop)
    axis = hallway_axis(image, crop)  # the hallway it stopped in
    along = Pose2D(pose.x, pose.y, wrap_angle(stopped.yaw + axis))
    return turn_goal(along, goal, config, last)


@dataclass(slots=True)
class Turn:
    """A confirmed transition being driven (mutable: one per turn)."""

    heading: float  # rad, map frame: the way the turn leads
    stop_line: tuple[Pose2D, float] | None  # the last turn's junction, facing down the goal
    # hallway, and how far past it to stop (m)
    around: bool  # a turn-around (:data:`TURN_AROUND`)
    retries: int = 0  # nearer turn goals tried after the navigator found no path
    there_t: float | None = None  # when a turn-around reached its goal (s)

    def over(
        self,
        pose: Pose2D,
        grid: OccupancyGrid,
        goal: Pose2D | None,
        *,
        arrived: bool,
        t: float,
        config: ExecutorConfig,
        crop: CropConfig,
    ) -> bool:
        """Whether the turn has ended, driving to ``goal`` (the navigator's, map frame); with
        ``arrived`` once the navigator has a result for it."""
        if self.stop_line is not None:
            # The last turn drives on toward a goal deeper in the hallway (a wide, smooth turn)
            # and stops once it is far enough past the junction and has left the junction's
            # open square (or lobby) for the goal hallway itself: walls on both sides.
            return in_goal_hallway(pose, grid, self.stop_line, crop, config.final_walls)
        done = goal is not None and pose.distance_to(goal) <= config.turn_tolerance
        if goal is not None and self.around:
            done = self._turned_around(pose, goal, t, there=done or arrived, config=config)
        return done

    def _turned_around(
        self, pose: Pose2D, goal: Pose2D, t: float, *, there: bool, config: ExecutorConfig
    ) -> bool:
        """Whether a turn-around is over: facing back (within ``_TURNED_AROUND`` of ``goal``'s
        heading) once ``there``; or, where the hallway is too narrow to turn in,
        ``turnaround_wait`` s after arriving: the robot then *travels* the other way (it reads
        the map facing back, see :class:`~dialnav.executor.travel.Travel`) and turns for real
        once it has room."""
        if not there:
            return False
        if abs(wrap_angle(goal.yaw - pose.yaw)) <= _TURNED_AROUND:
            return True
        if self.there_t is None:
            self.there_t = t
        return t - self.there_t >= config.turnaround_wait


@dataclass(frozen=True, slots=True)
class Pass:
    """A pass just decided: where (map frame), and the command it passed with."""

    decided: Pose2D
    command: Command

    def command_near(self, pose: Pose2D, depth: float) -> Command | None:
        """The passed command, while ``pose`` is nearer than ``depth`` (m) to where the pass was
        decided; none once it is that far."""
        return self.command if pose.distance_to(self.decided) < depth else None
