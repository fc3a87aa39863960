"""Entry point of ``dialnav``: the parser comes from the registry; errors exit with status 2."""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from collections.abc import Sequence

import dialnav.cli
from dialnav import __version__
from dialnav.cli.registry import COMMANDS
from dialnav.errors import DialnavError

__all__ = ["build_parser", "main"]

EPILOG = """\
examples:
  dialnav plan "[forward, end, left, goal-R]"     category, follow-up question and commands
  dialnav plan "[?, end, right, ?]" --json        the same as JSON
  echo "[forward, int-L, left, goal-F]" | dialnav plan -
  dialnav demo                                     the main job on a built-in example

Every command takes --help. Errors print one line and exit with status 2.
"""

_INFRA = {"main", "registry", "common"}


def _load_commands() -> None:
    for info in pkgutil.iter_modules(dialnav.cli.__path__):
        if info.name not in _INFRA:
            importlib.import_module(f"dialnav.cli.{info.name}")


class _Parser(argparse.ArgumentParser):
    """argparse with its usage errors kept to one line plus a hint."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    """The full ``dialnav`` argument parser."""
    _load_commands()
    root = _Parser(
        prog="dialnav",
        description="Dialogue-driven navigation: directions in plain English to a robot's drive.",
        epilog=EPILOG,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    root.add_argument("--version", action="version", version=f"dialnav {__version__}")
    groups: dict[tuple[str, ...], argparse._SubParsersAction[argparse.ArgumentParser]] = {}
    parsers: dict[tuple[str, ...], argparse.ArgumentParser] = {(): root}

    def subparsers_of(path: tuple[str, ...]) -> argparse._SubParsersAction[argparse.ArgumentParser]:
        if path not in groups:
            if path not in parsers:
                parent = subparsers_of(path[:-1])
                parsers[path] = parent.add_parser(path[-1], help=f"{path[-1]} commands")
            groups[path] = parsers[path].add_subparsers(
                dest="_".join(("cmd", *path)), metavar="COMMAND", required=True
            )
        return groups[path]

    for path in sorted(COMMANDS):
        cmd = COMMANDS[path]
        sub = subparsers_of(path[:-1]).add_parser(
            path[-1],
            help=cmd.help,
            description=cmd.description or cmd.help,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        cmd.build(sub)
        sub.set_defaults(_run=cmd.run)
    return root


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit status (2 for any error dialnav reports)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args._run(args))
    except DialnavError as err:
        print(f"dialnav: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("dialnav: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
