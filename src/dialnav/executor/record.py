"""The executor's per-command log: when and where each command started and ended, and how many
policy outputs it read (a :class:`~dialnav.executor.result.CommandLog` each)."""

from __future__ import annotations

from dialnav.executor.result import CommandLog
from dialnav.types import Pose2D

__all__ = ["CommandRecord"]


class CommandRecord:
    """The log of one run of commands, and the command under way's start (time, pose)."""

    def __init__(self) -> None:
        self.entries: list[CommandLog] = []
        self.start_time = 0.0  # s
        self.start_pose: Pose2D | None = None
        self.outputs = 0  # policy outputs read since the command started

    def start(self, t: float, pose: Pose2D) -> None:
        """The command under way starts (again) now, at ``pose``."""
        self.start_time, self.start_pose = t, pose

    def close(self, name: str, status: str, pose: Pose2D, t: float) -> None:
        """Log the command under way as ``name`` ending with ``status``; the next starts here."""
        self.entries.append(
            CommandLog(
                name=name,
                status=status,
                start_time=self.start_time,
                end_time=t,
                start_pose=self.start_pose or pose,
                end_pose=pose,
                outputs=self.outputs,
            )
        )
        self.start_time, self.start_pose, self.outputs = t, pose, 0
