"""The command executor (paper §VI-C): runs a plan's commands with a policy and a navigator."""

from dialnav.executor.config import ExecutorConfig
from dialnav.executor.executor import FINISH_COMMAND, CommandExecutor
from dialnav.executor.result import (
    CommandLog,
    ExecPhase,
    ExecStatus,
    ExecutionFeedback,
    ExecutionResult,
)

__all__ = [
    "FINISH_COMMAND",
    "CommandExecutor",
    "CommandLog",
    "ExecPhase",
    "ExecStatus",
    "ExecutionFeedback",
    "ExecutionResult",
    "ExecutorConfig",
]
