"""Running trials: one in process (:func:`run_trial`) or a suite on N worker processes
(:func:`run_suite`).

A trial that raises — in the agent, the person, scoring or drawing — or runs past its wall-clock
limit becomes a scored complete failure carrying its reason; a worker process that dies takes
only its own trial down (the rest are re-run on a fresh pool). Ctrl-C stops the workers at once
and returns the trials finished so far, marked ``interrupted``.
"""

from __future__ import annotations

import functools
import multiprocessing as mp
import os
import signal
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from dialnav.errors import ConfigError
from dialnav.eval.trials.person import SimulatedPerson
from dialnav.eval.trials.scoring import TrialScore, crash_score, score_run
from dialnav.eval.trials.spec import TrialSpec, WorldRef
from dialnav.plan import Plan
from dialnav.types import FloatArray, OccupancyGrid, Pose2D
from dialnav.world import HallwayGraph, World, extract_topology

if TYPE_CHECKING:
    from dialnav.agent import Person

__all__ = [
    "AgentLike",
    "AgentSpec",
    "SuiteRun",
    "TrialResult",
    "image_name",
    "run_suite",
    "run_trial",
]


class AgentRunLike(Protocol):
    """The fields of ``dialnav.agent.AgentRun`` a trial records."""

    @property
    def transcript(self) -> tuple[tuple[str, str], ...]: ...
    @property
    def plan(self) -> Plan: ...
    @property
    def commands(self) -> Sequence[Any]: ...
    @property
    def log(self) -> Sequence[Any]: ...
    @property
    def final_pose(self) -> Pose2D: ...
    @property
    def robot_report(self) -> str: ...
    @property
    def reason(self) -> str: ...
    @property
    def collisions(self) -> int: ...
    @property
    def trajectory(self) -> FloatArray: ...
    @property
    def sim_time(self) -> float: ...


class AgentLike(Protocol):
    """What runs a trial: ``dialnav.agent.Agent`` or a test double."""

    def run(
        self, truth: OccupancyGrid, start: Pose2D, person: Person, destination: str = ...
    ) -> AgentRunLike: ...


@dataclass(frozen=True, slots=True)
class AgentSpec:
    """Which agent runs the trials; picklable, so each worker builds its own."""

    parser: str = "rule"  # a name of dialnav.dialogue's parser registry
    policy: str = "geometric"  # a name of dialnav.nav's policy registry
    deadline_s: float = 600.0  # simulated seconds for the drive

    def __call__(self) -> AgentLike:
        """The agent (an ``AgentSpec`` is an agent factory)."""
        return self.build()

    def build(self) -> AgentLike:
        """The agent (imports the runtime stack on first use)."""
        from dialnav.agent import Agent, AgentConfig

        agent: AgentLike = Agent.default(
            self.parser, self.policy, AgentConfig(deadline=self.deadline_s)
        )
        return agent


AgentFactory = Callable[[], AgentLike]


@dataclass(frozen=True, slots=True, eq=False)
class TrialResult:
    """One trial as run and scored. ``wall_time`` covers the whole trial (loading the building,
    the dialogue, the drive, scoring); ``image`` is the PNG's path relative to the output folder.
    """

    spec: TrialSpec
    score: TrialScore
    transcript: tuple[tuple[str, str], ...] = ()
    plan: Plan | None = None
    commands: tuple[str, ...] = ()
    log: tuple[dict[str, Any], ...] = ()
    final_pose: Pose2D | None = None
    reason: str = ""
    trajectory: FloatArray = field(default_factory=lambda: np.zeros((0, 3)), repr=False)
    sim_time: float = 0.0
    wall_time: float = 0.0
    image: str | None = None
    error: str = ""

    def to_json(self) -> dict[str, Any]:
        """JSON-ready record (the trajectory is summarised by its length)."""
        return {
            "trial": self.spec.to_json(),
            "score": self.score.to_json(),
            "dialogue": [{"speaker": s, "text": t} for s, t in self.transcript],
            "final_plan": None if self.plan is None else self.plan.to_json(),
            "commands": list(self.commands),
            "execution_log": list(self.log),
            "final_pose": None if self.final_pose is None else _round(self.final_pose),
            "robot_report": self.score.robot_report,
            "reason": self.reason,
            "trajectory_points": int(self.trajectory.shape[0]),
            "sim_time_s": round(self.sim_time, 2),
            "wall_time_s": round(self.wall_time, 3),
            "image": self.image,
            "error": self.error,
        }


def _round(p: Pose2D) -> list[float]:
    return [round(p.x, 3), round(p.y, 3), round(p.yaw, 4)]


def image_name(spec: TrialSpec) -> str:
    """The PNG file name of a trial's path picture."""
    return spec.id.replace("/", "__") + ".png"


@functools.lru_cache(maxsize=4)
def _building(ref: WorldRef) -> tuple[World, HallwayGraph]:
    world = ref.load()
    return world, extract_topology(world)


class TrialTimeoutError(Exception):
    """A trial ran past its wall-clock limit."""


@contextmanager
def _wall_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`TrialTimeoutError` in this (main) thread after ``seconds`` of wall time."""
    if not seconds or os.name != "posix":
        yield
        return

    def alarm(_sig: int, _frame: FrameType | None) -> None:
        raise TrialTimeoutError(f"the trial ran past its {seconds:.0f} s wall-clock limit")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def _log_entry(entry: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name in ("name", "status", "start_time", "end_time", "start_pose", "end_pose", "outputs"):
        value = getattr(entry, name, None)
        out[name] = _round(value) if isinstance(value, Pose2D) else value
    return out


def run_trial(
    spec: TrialSpec,
    agent: AgentLike,
    image_dir: Path | None = None,
    wall_limit_s: float | None = None,
) -> TrialResult:
    """Run and score one trial; never raises for a failing trial (see the module doc)."""
    t0 = time.perf_counter()
    run: AgentRunLike | None = None
    try:
        with _wall_limit(wall_limit_s):
            world, graph = _building(spec.world)
            person = SimulatedPerson(spec.true_plan, spec.person, spec.destination)
            run = agent.run(world.grid, spec.start, person, spec.destination)
            score = score_run(
                graph,
                world,
                spec.start,
                goal_edge=spec.goal_edge,
                goal_entry=spec.goal_entry,
                run=run,
            )
            image = None
            if image_dir is not None:
                from dialnav.viz.trials import render_trial, save_png

                picture = render_trial(world, spec, run.trajectory, run.final_pose)
                Path(image_dir).mkdir(parents=True, exist_ok=True)
                image = save_png(picture, Path(image_dir) / image_name(spec)).name
    except Exception as err:  # any failure of one trial is that trial's score
        where = traceback.extract_tb(err.__traceback__)[-1:]
        at = f" at {where[0].filename.rsplit('/', 1)[-1]}:{where[0].lineno}" if where else ""
        reason = f"crash: {type(err).__name__}: {err}{at}"
        return _partial(spec, run, crash_score(reason), time.perf_counter() - t0, reason)
    return TrialResult(
        spec=spec,
        score=score,
        transcript=tuple(run.transcript),
        plan=run.plan,
        commands=tuple(str(getattr(c, "name", c)) for c in run.commands),
        log=tuple(_log_entry(e) for e in run.log),
        final_pose=run.final_pose,
        reason=run.reason,
        trajectory=np.asarray(run.trajectory, dtype=np.float64).reshape(-1, 3),
        sim_time=float(run.sim_time),
        wall_time=time.perf_counter() - t0,
        image=image,
    )


def _partial(
    spec: TrialSpec, run: AgentRunLike | None, score: TrialScore, wall: float, error: str
) -> TrialResult:
    if run is None:
        return TrialResult(spec=spec, score=score, wall_time=wall, error=error)
    return TrialResult(
        spec=spec,
        score=score,
        transcript=tuple(run.transcript),
        plan=run.plan,
        final_pose=run.final_pose,
        reason=run.reason,
        wall_time=wall,
        error=error,
    )


# -- many trials ------------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class SuiteRun:
    """The results of a suite run in trial order; ``interrupted`` when Ctrl-C stopped it."""

    results: tuple[TrialResult, ...]
    interrupted: bool = False
    wall_time: float = 0.0


_AGENTS: dict[AgentFactory, AgentLike] = {}  # per worker process: the agent, built once


def _init_worker() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent handles Ctrl-C and stops us


def _work(
    spec: TrialSpec, factory: AgentFactory, image_dir: Path | None, limit: float | None
) -> TrialResult:
    if factory not in _AGENTS:  # equal factories (an AgentSpec) share one agent
        _AGENTS.clear()
        _AGENTS[factory] = factory()
    return run_trial(spec, _AGENTS[factory], image_dir, limit)


def run_suite(
    specs: Sequence[TrialSpec],
    factory: AgentFactory,
    *,
    workers: int = 1,
    image_dir: Path | None = None,
    wall_limit_s: float | None = 600.0,
    on_result: Callable[[TrialResult], None] | None = None,
) -> SuiteRun:
    """Run ``specs`` on ``workers`` processes (in this process for 1); ``on_result`` is called
    in this process as each trial finishes (for progress). ``factory`` makes the agent; for
    ``workers > 1`` it must be picklable and hashable (an :class:`AgentSpec` is)."""
    if workers < 1:
        raise ConfigError(f"workers must be >= 1, got {workers}")
    t0 = time.perf_counter()
    done: dict[int, TrialResult] = {}

    def finish(i: int, result: TrialResult) -> None:
        done[i] = result
        if on_result is not None:
            on_result(result)

    interrupted = False
    try:
        if workers == 1:
            agent = factory()
            for i, spec in enumerate(specs):
                finish(i, run_trial(spec, agent, image_dir, wall_limit_s))
        else:
            _run_pool(_Job(specs, factory, image_dir, wall_limit_s, finish), workers)
    except KeyboardInterrupt:
        interrupted = True
    results = tuple(done[i] for i in sorted(done))
    return SuiteRun(results, interrupted, time.perf_counter() - t0)


def _context() -> Any:
    methods = mp.get_all_start_methods()
    return mp.get_context("fork" if "fork" in methods else "spawn")


@dataclass(frozen=True, slots=True)
class _Job:
    """What every trial of a pooled run shares."""

    specs: Sequence[TrialSpec]
    factory: AgentFactory
    image_dir: Path | None
    limit: float | None
    finish: Callable[[int, TrialResult], None]


def _run_pool(job: _Job, workers: int) -> None:
    todo = list(range(len(job.specs)))
    suspects: set[int] = set()  # trials in flight when a worker process died
    while todo:
        # After a worker died, its possible culprits run first, one at a time, to find it.
        size = 1 if suspects else workers
        todo.sort(key=lambda i: (i not in suspects, i))
        pool = ProcessPoolExecutor(size, mp_context=_context(), initializer=_init_worker)
        try:
            suspects = _pool_round(job, pool, size, todo, suspects)
        except BaseException:
            _stop(pool)
            raise
        pool.shutdown(wait=False, cancel_futures=True)


def _pool_round(
    job: _Job, pool: ProcessPoolExecutor, size: int, todo: list[int], suspects: set[int]
) -> set[int]:
    """Run ``todo`` on ``pool`` until done or a worker dies; finished trials leave ``todo``.
    Returns the suspects for the next round (after a crash the rest run one at a time)."""
    futures = {
        pool.submit(_work, job.specs[i], job.factory, job.image_dir, job.limit): i for i in todo
    }
    order = {i: n for n, i in enumerate(todo)}
    pending = set(futures)
    broken: list[int] = []
    while pending:
        ready, pending = wait(pending, return_when=FIRST_COMPLETED)
        for fut in ready:
            i = futures[fut]
            try:
                result = fut.result()
            except BrokenProcessPool:
                broken.append(i)
                continue
            job.finish(i, result)
            todo.remove(i)
            suspects.discard(i)
    if not broken:
        return suspects
    if size > 1:
        return set(broken)
    culprit = min(broken, key=order.__getitem__)  # one worker runs trials in submission order
    reason = "crash: the worker process running this trial died"
    job.finish(culprit, TrialResult(job.specs[culprit], crash_score(reason), error=reason))
    todo.remove(culprit)
    return suspects - {culprit}


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers now."""
    pool.shutdown(wait=False, cancel_futures=True)
    for child in mp.active_children():
        child.terminate()
    for child in mp.active_children():
        child.join(timeout=5)
