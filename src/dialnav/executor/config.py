"""Typed configuration of the command executor (paper §VI-C)."""

from __future__ import annotations

from dataclasses import dataclass

from dialnav.errors import ConfigError, require_positive

__all__ = ["ExecutorConfig"]


@dataclass(frozen=True, slots=True)
class ExecutorConfig:
    """Defaults follow the paper: a 10-output window at 10 Hz, 10 more outputs to decide."""

    window: int = 10  # policy outputs voted over while driving
    confirm: int = 10  # further outputs taken, stopped, before a transition/failure decision
    regoal_distance: float = 0.75  # m; a forward goal that moved this far replaces the active one
    regoal_period: float = 1.0  # s; the forward goal is refreshed at least this often
    approach_min: float = 0.5  # m; a failure vote farther than this from the last forward goal
    # first drives there: failure is decided where the hallway really ends
    turn_timeout: float = 60.0  # s allowed to drive to a transition goal
    turn_retries: int = 2  # unreachable turn goals retried halfway nearer before giving up
    turn_depth: float = 2.5  # m past the junction a turn into a side branch ends, so the next
    # junction is still ahead and the one just left is behind
    pass_depth: float = 2.5  # m past where a pass (a transition straight on) was decided that
    # the robot drives on before the next command reads the map, so the branch just passed is
    # behind the window a policy counts a branch in (geometric: fire_ahead + fire_behind, 2.3 m)
    final_depth: float = 1.2  # m past the junction the last turn ends at the least …
    final_walls: float = 2.5  # m; … and once both walls are nearer than this: in the goal
    # hallway proper, past the junction's open square (where the goal hallway starts)
    final_extra: float = 2.0  # m; a last turn whose goal came before the goal hallway's walls
    # drives on down it this far at most, to where they begin
    final_reach: float = 2.5  # m; a last transition straight on ends at most this far away
    turnaround_reach: float = 1.0  # m; a turn-around ends this far behind the robot
    turnaround_wait: float = 5.0  # s there trying to face back before, with no room to turn,
    # the robot travels on in reverse (reading the map facing back) until it has room
    turn_tolerance: float = 0.5  # m; a turn (not the last) ends this near its goal
    turn_near: float = 1.5  # m; a turn the navigator gave up on this near its goal still counts
    finish_distance: float = 0.0  # m driven on along the goal hallway after the last command
    finish_timeout: float = 30.0  # s allowed for that last stretch
    stuck_goals: int = 5  # forward goals in a row the navigator cannot reach before giving up
    deadline: float = 900.0  # s of simulated time for the whole plan

    def __post_init__(self) -> None:
        if self.turn_retries < 0:
            raise ConfigError(f"executor turn_retries must be ≥ 0, got {self.turn_retries!r}")
        for name in ("window", "confirm", "stuck_goals"):
            if getattr(self, name) < 1:
                raise ConfigError(f"executor {name} must be ≥ 1, got {getattr(self, name)!r}")
        require_positive(
            self,
            ("regoal_period", "turn_timeout", "turnaround_wait", "finish_timeout", "deadline"),
            "s",
        )
        if self.regoal_distance < 0 or self.finish_distance < 0:
            raise ConfigError("executor distances must be ≥ 0 m")
        require_positive(
            self,
            (
                "turn_depth",
                "pass_depth",
                "final_depth",
                "final_walls",
                "final_extra",
                "final_reach",
                "turnaround_reach",
                "turn_tolerance",
                "turn_near",
            ),
            "m",
        )
