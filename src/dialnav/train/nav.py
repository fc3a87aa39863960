"""``dialnav train nav``: train the navigation CNN (SPEC §6, paper §VI-A/B) and export it to ONNX.

The network: 4 convolutions on the crop, their features concatenated with the one-hot command,
2 fully-connected layers, then two heads — goal ``(x, y)`` regression and 3-way status. Loss:
status cross-entropy weighted per command × status (:func:`status_weights`) + ``goal_weight`` ×
goal MSE. Training crops are cut from larger stored crops after a random rotation and sideways
shift (the paper's augmentation), and half of them mirrored left ↔ right; the goals move with
them (:mod:`dialnav.train.nav_augment`), and ``--turn-labels`` labels a turned crop's statuses
again at the turned heading (:mod:`dialnav.train.nav_turned`); ``--map-noise`` draws
real-building SLAM artefacts into a share of them (:mod:`dialnav.train.nav_noise`). The
convolutions run once per map and are shared by all ten commands paired with it.

Checkpoints (``checkpoint.pt`` every epoch, ``best.pt`` on the best validation score) carry the
model arguments, training config, data manifest hash and metrics, so training resumes from one
and the ONNX export (:data:`EXPORT_NAME`) is built from one alone.
"""

from __future__ import annotations

import io
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.data.nav.labels import LabelConfig
from dialnav.data.nav.record import STORE_CROP, decode_crops
from dialnav.data.nav.shards import atomic_write, iter_shards, load_manifest, manifest_hash
from dialnav.errors import ConfigError, DataError, ModelError
from dialnav.nav.cnn import MIRROR
from dialnav.nav.crop import CropConfig
from dialnav.train.nav_ahead import ahead
from dialnav.train.nav_augment import cut_crops, mirror_maps, move_goals
from dialnav.train.nav_export import export_model, export_onnx
from dialnav.train.nav_model import (
    CHECKPOINT_FORMAT,
    N_COMMANDS,
    ModelArgs,
    build_model,
    load_checkpoint,
)
from dialnav.train.nav_noise import MapNoise, add_map_noise
from dialnav.train.nav_turned import turned_labels

__all__ = [
    "CHECKPOINT_FORMAT",
    "EXPORT_NAME",
    "MapNoise",
    "ModelArgs",
    "TrainConfig",
    "build_model",
    "evaluate",
    "export_model",
    "export_onnx",
    "load_checkpoint",
    "load_splits",
    "status_weights",
    "train_nav",
]

EXPORT_NAME = "nav-cnn.onnx"  # the trained network in the run folder (copy it to the assets)


@dataclass(frozen=True, slots=True)
class TrainConfig:
    """How to train."""

    epochs: int = 5
    batch_maps: int = 64  # maps per batch; each pairs with all 10 commands
    lr: float = 2e-3  # AdamW, cosine-decayed to 5% over the run
    weight_decay: float = 1e-4
    goal_weight: float = 0.5  # goal MSE (m²) weight beside the status cross-entropy
    # Augmentation: yaw error of the robot (larger turns would move directions across the
    # label sectors; turned floors come from the data, office-train-varied-v0) …
    max_rotation_deg: float = 15.0
    max_shift_m: float = 0.5  # … and sideways offset from the hallway centre (halls to 4 m)
    mirror: float = 0.5  # share of maps mirrored left ↔ right (commands swapped to match)
    # label each turned crop again from its drive at the turned heading (True, as v6 and v7
    # were trained: model card rounds 10–12) or keep its stored status (False, as v3–v5)
    turn_labels: bool = False
    noise: MapNoise = field(default_factory=MapNoise)  # real-building SLAM artefacts (off)
    val_every: int = 6  # every n-th building (by shard order) is held out for validation
    frame_stride: int = 2  # use every n-th recorded frame (10 Hz frames are near-duplicates)
    threads: int = 1  # torch intra-op threads (more spin-wait badly on a busy machine)
    seed: int = 0
    max_steps: int = 0  # stop after this many batches in all (0: no limit; smoke runs)
    prefetch: bool = True  # cut, noise and label the next batch on a second thread meanwhile
    # (the same batches in the same order; False: one thread does everything, in turn)

    def __post_init__(self) -> None:
        if not 0.0 <= self.mirror <= 1.0:
            raise ConfigError(f"mirror must be a share in [0, 1], got {self.mirror}")
        if self.epochs < 1 or self.batch_maps < 1 or self.val_every < 2 or self.frame_stride < 1:
            raise ConfigError(
                "epochs, batch_maps, frame_stride must be ≥ 1 and val_every ≥ 2, got "
                f"{self.epochs}, {self.batch_maps}, {self.frame_stride}, {self.val_every}"
            )


class Reporter(Protocol):
    """Progress sink of a training run (the CLI draws a rich progress bar)."""

    def epoch(self, epoch: int, steps: int) -> None:
        """An epoch of ``steps`` batches begins."""

    def step(self, loss: float) -> None:
        """One batch was trained."""

    def validated(self, epoch: int, metrics: dict[str, float]) -> None:
        """Validation metrics after an epoch."""


@dataclass
class _Split:
    crops: npt.NDArray[np.uint8]  # (N, 2, 96, 96) stored crops
    goals: npt.NDArray[np.float32]  # (N, 10, 2)
    status: npt.NDArray[np.int64]  # (N, 10)
    pose: npt.NDArray[np.float64]  # (N, 3) the pose each crop is centred on
    drive: npt.NDArray[np.intp]  # (N,) index of the frame's drive in ``paths``
    paths: list[npt.NDArray[np.float64]]  # positions recorded on each drive (every frame)
    label: LabelConfig | None  # the rule turned crops are labelled again by (None: stored kept)
    names: list[str] = field(default_factory=list)


def load_splits(data_dir: Path, doc: dict[str, Any], cfg: TrainConfig) -> tuple[_Split, _Split]:
    """The training and validation frames of a dataset (every ``val_every``-th building is
    validation), every ``frame_stride``-th frame."""
    if doc["crop"] != STORE_CROP.to_dict():
        raise DataError(
            f"dataset crops are {doc['crop']}, the trainer expects {STORE_CROP.to_dict()}"
        )
    label = None
    if cfg.turn_labels:
        rule = doc.get("config", {}).get("label")
        if rule is None:
            raise DataError(f"{data_dir}'s manifest names no labelling rule (config.label) to turn")
        label = LabelConfig.from_dict(rule)
    paths: list[npt.NDArray[np.float64]] = []
    parts: dict[bool, list[tuple[str, dict[str, np.ndarray]]]] = {True: [], False: []}
    for i, (entry, arrays) in enumerate(iter_shards(data_dir, doc)):
        is_val = len(doc["shards"]) >= 2 and i % cfg.val_every == cfg.val_every - 1
        paths.append(arrays["pose"][:, :2].astype(np.float64))
        arrays["drive"] = np.full(len(arrays["pose"]), i, dtype=np.intp)
        parts[is_val].append(
            (entry["name"], {k: v[:: cfg.frame_stride] for k, v in arrays.items()})
        )
    if not parts[False]:
        raise DataError(f"{data_dir} has no shards to train on")
    if not parts[True]:  # one building only: validate on its last tenth (smoke runs)
        name, arr = parts[False][0]
        cut = max(1, len(arr["crops"]) * 9 // 10)
        parts[True] = [(name, {k: v[cut:] for k, v in arr.items()})]
        parts[False] = [(name, {k: v[:cut] for k, v in arr.items()})]

    def join(items: list[tuple[str, dict[str, np.ndarray]]]) -> _Split:
        keys = ("crops", "goals", "status", "pose", "drive")
        cat = {k: np.concatenate([a[k] for _, a in items]) for k in keys}
        return _Split(
            cat["crops"],
            cat["goals"],
            cat["status"].astype(np.int64),
            cat["pose"].astype(np.float64),
            cat["drive"],
            paths,
            label,
            [n for n, _ in items],
        )

    return join(parts[False]), join(parts[True])


def status_weights(
    status: npt.NDArray[np.int64], *, mirrored: bool, cap: float = 10.0
) -> npt.NDArray[np.float32]:
    """Cross-entropy weight ``(10, 3)`` of each command × status: the square root of its inverse
    frequency among that command's samples, capped at ``cap``.

    Per command, not overall: an ``end_left`` transition is rarer than its failures (an end
    with a branch is seen only in the last metres before the wall), though failures are the
    rarest status overall; one weight per status would teach end and elbow commands to say
    failure. With ``mirrored`` training, a command and its mirror image share their counts.
    """
    counts = np.stack(
        [np.bincount(status[:, c], minlength=3) for c in range(status.shape[1])]
    ).astype(np.float64)
    if mirrored:
        counts = 0.5 * (counts + counts[list(MIRROR)])
    share = np.maximum(counts, 1.0) / counts.sum(axis=1, keepdims=True)
    return np.asarray(np.minimum(np.sqrt(1.0 / (3.0 * share)), cap), dtype=np.float32)


def _batch(
    torch: Any,
    split: _Split,
    idx: npt.NDArray[np.intp],
    *,
    out: CropConfig,
    augment: TrainConfig | None,
    gen: np.random.Generator,
) -> tuple[Any, Any, Any]:
    """Crops, goals and statuses of frames ``idx``, rotated and shifted at random by ``augment``."""
    stored = torch.from_numpy(decode_crops(split.crops[idx]))
    goals = torch.from_numpy(split.goals[idx])
    status = torch.from_numpy(split.status[idx])
    n = len(idx)
    if augment is not None:
        rot = torch.from_numpy(
            gen.uniform(-1, 1, n).astype(np.float32) * math.radians(augment.max_rotation_deg)
        )
        shift = torch.from_numpy(gen.uniform(-1, 1, n).astype(np.float32) * augment.max_shift_m)
    else:
        rot = shift = torch.zeros(n)
    crops = cut_crops(torch, stored, out, rot, shift)
    if augment is not None and augment.noise.share:
        crops = add_map_noise(torch, crops, augment.noise, out.resolution, gen)
    if augment is not None and split.label is not None:  # --turn-labels
        turned_goals, turned_status = turned_labels(
            split.paths,
            split.drive[idx],
            split.pose[idx],
            rot=rot.numpy(),
            shift=shift.numpy(),
            cfg=split.label,
        )
        goals, status = torch.from_numpy(turned_goals), torch.from_numpy(turned_status)
    else:
        goals = move_goals(torch, goals, status, rot, shift)
    if augment is not None and augment.mirror:
        flip = torch.from_numpy(gen.random(n) < augment.mirror)
        return mirror_maps(torch, crops, goals, status, flip)
    return crops, goals, status


def _run(torch: Any, model: Any, crops: Any) -> tuple[Any, Any]:
    """Goals ``(B, 10, 2)`` and logits ``(B, 10, 3)``: each map with all ten commands."""
    b = crops.shape[0]
    feat = model.features(crops).repeat_interleave(N_COMMANDS, dim=0)
    onehot = torch.eye(N_COMMANDS).repeat(b, 1)
    goal, logits = model.head(feat, onehot)
    return goal.view(b, N_COMMANDS, 2), logits.view(b, N_COMMANDS, 3)


def evaluate(torch: Any, model: Any, split: _Split, out: CropConfig) -> dict[str, float]:
    """Validation metrics: status accuracy, failure recall, median goal error (m, non-failure)."""
    model.eval()
    preds, errs = [], []
    gen = np.random.default_rng(0)
    with torch.no_grad():
        for start in range(0, len(split.crops), 256):
            idx = np.arange(start, min(start + 256, len(split.crops)))
            crops, goals, _ = _batch(torch, split, idx, out=out, augment=None, gen=gen)
            goal, logits = _run(torch, model, crops)
            preds.append(logits.argmax(-1).numpy())
            errs.append(torch.linalg.norm(goal - goals, dim=-1).numpy())
    pred, err = np.concatenate(preds), np.concatenate(errs)
    truth = split.status
    moving = truth != 2
    failure = truth == 2
    return {
        "status_accuracy": float((pred == truth).mean()),
        "failure_recall": float((pred[failure] == 2).mean()) if failure.any() else float("nan"),
        "goal_median_m": float(np.median(err[moving])) if moving.any() else float("nan"),
    }


def _torch() -> Any:
    return require("torch", "train")


def _save(torch: Any, path: Path, state: dict[str, Any]) -> None:
    buf = io.BytesIO()
    torch.save(state, buf)
    atomic_write(path, buf.getvalue())


def train_nav(
    data_dir: str | Path,
    out_dir: str | Path,
    cfg: TrainConfig | None = None,
    args: ModelArgs | None = None,
    reporter: Reporter | None = None,
) -> dict[str, Any]:
    """Train (or resume from ``out_dir/checkpoint.pt``), then export ``best.pt`` to ONNX.

    Returns the final checkpoint's summary: metrics per epoch, best validation metrics, timing.
    """
    torch = _torch()
    cfg = cfg or TrainConfig()
    args = args or ModelArgs()
    data, out = Path(data_dir), Path(out_dir)
    doc = load_manifest(data)
    data_hash = manifest_hash(doc)
    crop_out = CropConfig(size=args.crop, resolution=STORE_CROP.resolution)
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    train, val = load_splits(data, doc, cfg)
    model = build_model(args)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    steps_per_epoch = math.ceil(len(train.crops) / cfg.batch_maps)
    total = (
        steps_per_epoch * cfg.epochs
        if not cfg.max_steps
        else min(cfg.max_steps, steps_per_epoch * cfg.epochs)
    )
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda k: 0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(k, total) / total))
    )
    weights = torch.from_numpy(status_weights(train.status, mirrored=cfg.mirror > 0))
    state: dict[str, Any] = {
        "format": CHECKPOINT_FORMAT,
        "model_args": asdict(args),
        "config": asdict(cfg),
        "status_weights": weights.tolist(),  # the policy divides them back out (CnnDecision)
        "data": {
            "dir": str(data),
            "manifest_hash": data_hash,
            "train": train.names,
            "val": val.names,
        },
        "epoch": 0,
        "step": 0,
        "history": [],
        "best": None,
        "train_seconds": 0.0,
    }
    ckpt = out / "checkpoint.pt"
    if ckpt.exists():
        old = load_checkpoint(ckpt)
        if old["data"]["manifest_hash"] != data_hash or old["model_args"] != state["model_args"]:
            raise ModelError(f"{ckpt} was trained on other data or another model; use a new --out")
        model.load_state_dict(old["model"])
        opt.load_state_dict(old["optimizer"])
        sched.load_state_dict(old["scheduler"])
        state.update({k: old[k] for k in ("epoch", "step", "history", "best", "train_seconds")})
    gen = np.random.default_rng([cfg.seed, state["epoch"]])

    def make(idx: npt.NDArray[np.intp]) -> tuple[Any, Any, Any]:
        return _batch(torch, train, idx, out=crop_out, augment=cfg, gen=gen)

    while state["epoch"] < cfg.epochs and not (cfg.max_steps and state["step"] >= cfg.max_steps):
        started = time.perf_counter()
        model.train()
        order = gen.permutation(len(train.crops))
        if reporter is not None:
            reporter.epoch(state["epoch"] + 1, steps_per_epoch)
        steps = steps_per_epoch
        if cfg.max_steps:
            steps = min(steps, cfg.max_steps - state["step"])
        chunks = [order[k * cfg.batch_maps : (k + 1) * cfg.batch_maps] for k in range(steps)]
        for crops, goals, status in ahead(make, chunks, cfg.prefetch):
            goal, logits = _run(torch, model, crops)
            w = weights[torch.arange(N_COMMANDS), status]  # (B, 10): each sample's weight
            ce = (
                torch.nn.functional.cross_entropy(
                    logits.reshape(-1, 3), status.reshape(-1), reduction="none"
                )
                * w.reshape(-1)
            ).sum() / w.sum()
            mse = torch.nn.functional.mse_loss(goal, goals)
            loss = ce + cfg.goal_weight * mse
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            sched.step()
            state["step"] += 1
            if reporter is not None:
                reporter.step(loss.item())
        metrics = evaluate(torch, model, val, crop_out)
        state["epoch"] += 1
        state["train_seconds"] += time.perf_counter() - started
        state["history"].append({"epoch": state["epoch"], "step": state["step"], **metrics})
        score = metrics["status_accuracy"] - 0.05 * metrics["goal_median_m"]
        state.update(
            model=model.state_dict(), optimizer=opt.state_dict(), scheduler=sched.state_dict()
        )
        if state["best"] is None or score > state["best"]["score"]:
            state["best"] = {"epoch": state["epoch"], "score": score, **metrics}
            _save(torch, out / "best.pt", state)
        _save(torch, ckpt, state)
        if reporter is not None:
            reporter.validated(state["epoch"], metrics)
    export_onnx(out / "best.pt", out / EXPORT_NAME)
    summary = {
        k: state[k]
        for k in ("model_args", "config", "data", "history", "best", "train_seconds", "step")
    }
    atomic_write(out / "summary.json", (json.dumps(summary, indent=1) + "\n").encode())
    return summary
