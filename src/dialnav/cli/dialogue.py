"""``dialnav talk`` (a text dialogue on the terminal) and ``dialnav parse`` (a turn or a batch)."""

from __future__ import annotations

import argparse
import json
import logging
import os
import select
import sys
from pathlib import Path
from typing import Any, TextIO

from dialnav._atomic import write_atomic
from dialnav.cli.common import print_json, print_plan_summary, read_text_arg
from dialnav.cli.registry import Runner, command
from dialnav.cli.speech import add_talk_audio_args, talk_with_audio, wants_audio
from dialnav.dialogue import (
    PARSERS,
    DialogueConfig,
    DialogueManager,
    Parser,
    default_parser,
    make_parser,
)
from dialnav.errors import DialnavError, PlanError
from dialnav.plan import Plan, follow_up, plan_to_commands

__all__ = ["parse_batch", "parse_line"]

# Longest batch input line (bytes); a real line is a few hundred.
MAX_LINE_BYTES = 1_000_000

PARSE_DESCRIPTION = """\
Parse one reply into an updated plan: the plan, its category, the follow-up question and the
robot commands of its usable part. --plan is the current plan (default [?], a first turn).

examples:
  dialnav parse "go straight and turn left at the end"
  dialnav parse "then it's on your right" --plan "[forward, end, left, ?]" --json
  echo "turn around" | dialnav parse - --plan "[?, end, left, goal-R]"
  dialnav parse --jsonl turns.jsonl --out parsed.jsonl   # lines {"id","plan_in","text"}
"""

TALK_DESCRIPTION = """\
Talk to the robot on the terminal: it asks the way, you type directions, it asks follow-ups until
the plan is complete (or two replies change nothing), then prints the plan and its commands.
An empty line, end of input (Ctrl-D) or --timeout seconds without an answer count as silence.

examples:
  dialnav talk --to "room 210"
  printf 'go straight\\nit is on your left\\n' | dialnav talk
  dialnav talk --voice                                   # microphone and speaker
  dialnav talk --audio-in turns/ --audio-out robot/      # one WAV per turn, in and out
"""


def _parser_arg(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--parser",
        default=default_parser(),
        choices=sorted(PARSERS),
        help="which parser reads the replies (default: neural where its weights are installed, "
        "else rule; now %(default)s)",
    )


class _ToStderr(logging.Handler):
    """Warnings as one ``dialnav: warning: …`` line on whatever ``sys.stderr`` is now."""

    def emit(self, record: logging.LogRecord) -> None:
        print(f"dialnav: warning: {record.getMessage()}", file=sys.stderr)


def _warnings_to_stderr() -> None:
    log = logging.getLogger("dialnav")
    if not any(isinstance(h, _ToStderr) for h in log.handlers):
        log.addHandler(_ToStderr(logging.WARNING))


def describe_parse(parser: Parser, plan_in: Plan, text: str, destination: str) -> dict[str, Any]:
    """The JSON-ready result of one turn (what ``dialnav parse --json`` prints)."""
    result = parser.parse(plan_in, text)
    return {
        "plan_in": plan_in.to_json(),
        "plan": result.plan.to_json(),
        "category": str(result.category),
        "question": follow_up(result.plan, destination),
        "commands": [c.name for c in plan_to_commands(result.plan)],
    }


@command("parse", help="parse a reply into an updated plan", description=PARSE_DESCRIPTION)
def _parse_setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("text", nargs="?", help="what the person said, or - for stdin")
    parser.add_argument("--plan", default="[?]", help="current plan (default [?])")
    parser.add_argument("--to", default="the destination", help="destination named in questions")
    parser.add_argument("--json", action="store_true", help="print one line of JSON")
    parser.add_argument("--jsonl", type=Path, metavar="IN", help="batch: one turn per JSON line")
    parser.add_argument("--out", type=Path, help="batch output (written atomically)")
    _parser_arg(parser)

    def run(args: argparse.Namespace) -> int:
        _warnings_to_stderr()
        if (args.text is None) == (args.jsonl is None):
            raise DialnavError("give either TEXT or --jsonl IN (see dialnav parse --help)")
        chosen = make_parser(args.parser)
        if args.jsonl is not None:
            if args.out is None:
                raise DialnavError("--jsonl needs --out OUT, the file to write")
            count = parse_batch(chosen, args.jsonl, args.out, args.to)
            print(f"parsed {count} turns → {args.out}", file=sys.stderr)
            return 0
        plan_in = Plan.parse(args.plan)
        info = describe_parse(chosen, plan_in, read_text_arg(args.text, "text"), args.to)
        if args.json:
            print_json(info)
        else:
            print_plan_summary(info)
        return 0

    return run


def parse_line(parser: Parser, line: str, where: str, destination: str) -> dict[str, Any]:
    """One batch line ``{"id", "plan_in", "text"}`` → the same object plus plan/category/question.

    ``plan_in`` may be a JSON list or plan text and defaults to ``[?]``. Errors name ``where``.
    """
    try:
        item = json.loads(line)
    except json.JSONDecodeError as err:
        raise DialnavError(f"{where}: not JSON ({err.msg} at character {err.pos})") from err
    if not isinstance(item, dict):
        raise DialnavError(f"{where}: expected a JSON object, got {type(item).__name__}")
    text = item.get("text")
    if not isinstance(text, str):
        raise DialnavError(f"{where}: 'text' must be a string, got {type(text).__name__}")
    raw = item.get("plan_in", ["?"])
    try:
        if isinstance(raw, str):
            plan_in = Plan.parse(raw)
        elif isinstance(raw, list):
            plan_in = Plan(tuple(raw))
        else:
            raise PlanError(f"plan_in must be a list of concepts, got {type(raw).__name__}")
    except PlanError as err:
        raise DialnavError(f"{where}: bad plan_in: {err}") from err
    info = describe_parse(parser, plan_in, text, destination)
    return {
        **item,
        "plan": info["plan"],
        "category": info["category"],
        "question": info["question"],
    }


def parse_batch(parser: Parser, src: Path, dst: Path, destination: str = "the destination") -> int:
    """Parse every line of ``src`` into ``dst`` (written atomically); returns the line count."""
    try:
        raw = src.read_bytes()
    except OSError as err:
        raise DialnavError(f"cannot read {src}: {err.strerror}") from err
    out: list[str] = []
    for number, data in enumerate(raw.splitlines(), 1):
        where = f"{src}:{number}"
        if len(data) > MAX_LINE_BYTES:
            raise DialnavError(f"{where}: line is over {MAX_LINE_BYTES} bytes")
        try:
            line = data.decode("utf-8")
        except UnicodeDecodeError as err:
            raise DialnavError(f"{where}: not valid UTF-8 (bad byte at {err.start})") from err
        if line.strip():
            result = parse_line(parser, line, where, destination)
            out.append(json.dumps(result, ensure_ascii=False))
    write_atomic(dst, "".join(f"{line}\n" for line in out))
    return len(out)


class _Listener:
    """Lines from a file descriptor with a timeout; ``None`` for silence, EOF or a blank line."""

    def __init__(self, stream: TextIO, timeout_s: float) -> None:
        self.fd = stream.fileno()
        self.timeout_s = timeout_s
        self.buffer = b""
        self.eof = False

    def listen(self) -> str | None:
        while b"\n" not in self.buffer and not self.eof:
            ready, _, _ = select.select([self.fd], [], [], self.timeout_s)
            if not ready:
                return None
            chunk = os.read(self.fd, 4096)
            self.eof = not chunk
            self.buffer += chunk
            if len(self.buffer) > MAX_LINE_BYTES:
                self.buffer = self.buffer[-MAX_LINE_BYTES:]
        line, _, self.buffer = self.buffer.partition(b"\n")
        text = line.decode("utf-8", "replace").strip()
        return text or None


@command("talk", help="talk to the robot: a text dialogue", description=TALK_DESCRIPTION)
def _talk_setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--to", default="the destination", help="where the robot wants to go")
    parser.add_argument(
        "--timeout", type=float, default=5.0, help="seconds of silence before it asks again"
    )
    _parser_arg(parser)
    add_talk_audio_args(parser)

    def run(args: argparse.Namespace) -> int:
        _warnings_to_stderr()
        manager = DialogueManager(
            make_parser(args.parser), args.to, DialogueConfig(silence_timeout_s=args.timeout)
        )
        if wants_audio(args):
            talk_with_audio(manager, args, manager.config.silence_timeout_s)
        else:
            listener = _Listener(sys.stdin, manager.config.silence_timeout_s)
            print(f"robot: {manager.opening()}", flush=True)
            while not manager.done:
                heard = listener.listen()
                turn = manager.reply(heard)
                print(f"robot: {turn.say}", flush=True)
        print(f"plan:     {manager.plan}")
        print(f"commands: {', '.join(c.name for c in manager.commands) or '(none)'}")
        return 0

    return run
