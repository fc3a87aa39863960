"""``dialnav trial``: one trial on any map_server map — talk, drive, score, record."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from dialnav.agent import Agent, AgentRun, DriveTick, Person, ScriptedPerson
from dialnav.cli.common import write_json_atomic
from dialnav.cli.registry import Runner, command
from dialnav.dialogue import default_parser
from dialnav.errors import ConfigError, NavigationError
from dialnav.eval.trials.scoring import score_run
from dialnav.types import Pose2D
from dialnav.world import World, execute_plan, load_map, route_plan
from dialnav.world.topology import extract_topology

__all__ = ["InteractivePerson", "SpokenPerson", "parse_pose", "print_outcome", "trial_record"]

DESCRIPTION = """\
Run one trial: the robot asks the way to the goal, builds a plan from the replies, then drives
there in the simulator on its own SLAM map. Prints the dialogue and the outcome; --out writes the
full record as JSON and --replay an animated GIF of the drive.

examples:
  dialnav trial --map willow.yaml --start 10,20,0 --goal 25,20 \\
      --say "go straight and take the second right" --say "it's on your left"
  dialnav trial --map M.yaml --start 3,4,1.57 --goal 12,30 --interactive --out r.json
"""


def parse_pose(text: str, what: str, *, yaw: bool) -> tuple[float, ...]:
    """``x,y[,yaw]`` numbers; a :class:`ConfigError` naming ``what`` otherwise."""
    want = 3 if yaw else 2
    parts = text.split(",")
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != want or not all(math.isfinite(v) for v in values):
        shape = "x,y,yaw (metres, metres, radians)" if yaw else "x,y (metres)"
        raise ConfigError(f"{what} must be {shape}, got {text!r}")
    return values


class InteractivePerson:
    """A person on stdin/stdout: each robot line is printed as ``robot: …``; after a question
    one reply line is read (EOF means silence from then on)."""

    def __init__(self) -> None:
        self._eof = False

    def reply(self, robot_says: str) -> str | None:
        """Print the robot's line; read the answer."""
        print(f"robot: {robot_says}", flush=True)
        if self._eof or not robot_says.rstrip().endswith("?"):
            return None
        line = sys.stdin.readline()
        if not line:
            self._eof = True
            return None
        return line.rstrip("\n")


class SpokenPerson:
    """A person heard through a speech channel (TTS → ASR): the robot gets the transcript."""

    def __init__(self, person: Person, channel: Callable[[str | None], str | None]) -> None:
        self.person = person
        self.channel = channel

    def reply(self, robot_says: str) -> str | None:
        """The person's reply as the recogniser heard it."""
        return self.channel(self.person.reply(robot_says))


def trial_record(
    world: World, start: Pose2D, goal: tuple[float, float], run: AgentRun
) -> dict[str, Any]:
    """The JSON record of a trial: the run, the true route plan and the scored outcome."""
    graph = extract_topology(world)
    true_plan = route_plan(graph, start, goal)
    truth = execute_plan(graph, start, true_plan)
    if not truth.ok or truth.edge is None:
        raise NavigationError(f"the goal {goal} cannot be reached from {start}: {truth.reason}")
    score = score_run(graph, world, start, goal_edge=truth.edge, goal_entry=truth.entry, run=run)
    return {
        "map": world.name,
        "start": list(start.as_tuple()),
        "goal": list(goal),
        "true_plan": true_plan.to_json(),
        **run.to_json(),
        **score.to_json(),
    }


@command("trial", help="one trial on a map: dialogue, drive, score", description=DESCRIPTION)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--map", required=True, type=Path, help="map_server YAML")
    parser.add_argument("--start", required=True, help="start pose x,y,yaw (m, m, rad)")
    parser.add_argument("--goal", required=True, help="goal place x,y (m)")
    parser.add_argument("--to", default="the destination", help="destination named in questions")
    who = parser.add_mutually_exclusive_group()
    who.add_argument("--say", action="append", default=[], help="the person's next reply")
    who.add_argument("--interactive", action="store_true", help="talk on stdin/stdout")
    parser.add_argument(
        "--parser",
        default=default_parser(),
        help="parser name (rule, neural; default: neural where its weights are installed)",
    )
    parser.add_argument("--policy", default="geometric", help="navigation policy (geometric, cnn)")
    parser.add_argument("--seed", type=int, default=0, help="simulator noise seed")
    parser.add_argument(
        "--voice-sim",
        action="store_true",
        help="speak each reply with piper and recognise it with Whisper (needs dialnav[speech])",
    )
    parser.add_argument("--out", type=Path, help="write the trial record as JSON here")
    parser.add_argument("--replay", type=Path, help="write an animated GIF of the drive here")

    def run(args: argparse.Namespace) -> int:
        start = Pose2D(*parse_pose(args.start, "--start", yaw=True))
        goal = parse_pose(args.goal, "--goal", yaw=False)
        world = load_map(args.map)
        if not world.is_free(*goal):
            raise NavigationError(f"goal {goal} is not in free space of {args.map}")
        if any(not s.strip() for s in args.say):
            raise ConfigError("--say needs a non-empty reply")
        agent = Agent.default(parser=args.parser, policy=args.policy)
        person: Person = InteractivePerson() if args.interactive else ScriptedPerson(args.say)
        if args.voice_sim:
            from dialnav.speech import SpeechChannel, make_asr, make_tts

            person = SpokenPerson(person, SpeechChannel(make_tts("piper"), make_asr("whisper")))
        ticks: list[DriveTick] = []
        result = agent.run(world.grid, start, person, args.to, on_tick=ticks.append)
        record = trial_record(world, start, (goal[0], goal[1]), result)
        print_outcome(record, interactive=args.interactive)
        if args.out:
            write_json_atomic(args.out, record)
            print(f"record: {args.out}")
        if args.replay:
            from dialnav.viz.replay import render_replay, save_gif

            save_gif(render_replay(world.grid, ticks, result.transcript), args.replay)
            print(f"replay: {args.replay}")
        return 0

    return run


def print_outcome(record: dict[str, Any], *, interactive: bool = False) -> None:
    """The dialogue (unless it was already shown live) and the outcome, for people."""
    if not interactive:
        for turn in record["dialogue"]:
            print(f"{turn['speaker']}: {turn['text']}")
    else:
        print(f"robot: {record['dialogue'][-1]['text']}")
    print(f"plan:     {' '.join(record['final_plan'])}   (true: {' '.join(record['true_plan'])})")
    print(f"commands: {', '.join(record['commands']) or '(none)'}")
    print(f"report:   {record['robot_report']} — {record['reason']}")
    err = record["nav_error_m"]
    err_text = "n/a" if err is None else f"{err:.2f} m"
    print(
        f"outcome:  {record['outcome']} (nav error {err_text}, collisions {record['collisions']}, "
        f"{record['sim_time_s']:.0f} s simulated in {record['wall_time_s']:.1f} s)"
    )
