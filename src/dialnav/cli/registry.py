"""The one registry of CLI commands: modules in ``dialnav.cli`` add theirs with :func:`command`.

A command has a path (``("plan",)`` or ``("world", "gen")``), a help line, an argument builder
and a runner that returns the exit code. Groups (``world``, ``data``, ``train``, ``eval``) are made
on demand, so commands of one group can live in different modules.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import dataclass

__all__ = ["COMMANDS", "CliCommand", "command"]

Runner = Callable[[argparse.Namespace], int]
Builder = Callable[[argparse.ArgumentParser], None]


@dataclass(frozen=True, slots=True)
class CliCommand:
    """One CLI command; ``description`` (may hold worked examples) shows in its ``--help``."""

    path: tuple[str, ...]
    help: str
    build: Builder
    run: Runner
    description: str = ""


COMMANDS: dict[tuple[str, ...], CliCommand] = {}


def command(
    *path: str, help: str, description: str = ""
) -> Callable[[Callable[[argparse.ArgumentParser], Runner]], CliCommand]:
    """Register a command; decorate a function that adds arguments and returns the runner."""

    def register(setup: Callable[[argparse.ArgumentParser], Runner]) -> CliCommand:
        holder: dict[str, Runner] = {}

        def build(parser: argparse.ArgumentParser) -> None:
            holder["run"] = setup(parser)

        def run(args: argparse.Namespace) -> int:
            return holder["run"](args)

        cmd = CliCommand(path, help, build, run, description)
        if path in COMMANDS:
            raise RuntimeError(f"CLI command {' '.join(path)!r} registered twice")
        COMMANDS[path] = cmd
        return cmd

    return register
