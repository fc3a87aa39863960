"""Training throughput of the navigation CNN: batches made ahead on a worker thread
(``TrainConfig.prefetch``, the default) against one thread doing everything in turn, on a small
dataset of drawn scenes built here, with v6's and v7's augmentation (map noise, turned labels,
mirroring)."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from benchmarks.common import report_ratio
from dialnav.data.nav import NavDataConfig, build_dataset
from dialnav.train.nav import MapNoise, TrainConfig, train_nav

STEPS = 120


class _Clock:
    """A training reporter that notes when each batch of each epoch finished."""

    def __init__(self) -> None:
        self.epochs: list[list[float]] = []

    def epoch(self, epoch: int, steps: int) -> None:  # noqa: ARG002 - the Reporter protocol
        self.epochs.append([])

    def step(self, loss: float) -> None:  # noqa: ARG002
        self.epochs[-1].append(time.perf_counter())

    def validated(self, epoch: int, metrics: dict[str, float]) -> None:
        pass

    def per_second(self) -> float:
        """Batches per second within epochs: each epoch's first batch (made alone) and the
        validation between epochs are left out."""
        steps = sum(len(t) - 1 for t in self.epochs if len(t) > 1)
        seconds = sum(t[-1] - t[0] for t in self.epochs if len(t) > 1)
        return steps / seconds


def _steps_per_second(data: Path, out: Path, prefetch: bool) -> float:
    cfg = TrainConfig(
        epochs=50,
        max_steps=STEPS,
        threads=1,
        noise=MapNoise(share=0.5),
        turn_labels=True,
        prefetch=prefetch,
    )
    clock = _Clock()
    train_nav(data, out, cfg, reporter=clock)
    return clock.per_second()


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "data"
        build_dataset(data, NavDataConfig(suite="drawn-v0", buildings=4, source="true"))
        plain = _steps_per_second(data, Path(tmp) / "plain", prefetch=False)
        ahead = _steps_per_second(data, Path(tmp) / "ahead", prefetch=True)
    print(f"{STEPS} training steps of 64 maps, torch 1 thread, each way")
    report_ratio("train nav, batches made ahead vs in turn", ahead, plain, "steps/s")
