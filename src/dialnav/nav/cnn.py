"""The learned policy (SPEC §6) run with onnxruntime: no torch needed at inference.

A model artefact is one ONNX file whose metadata names its format version, crop configuration and
command order, so it loads from the file alone. Inputs: ``crop`` ``(B, 3, size, size)`` float32 and
``command`` ``(B, 10)`` one-hot float32. Outputs: ``goal`` ``(B, 2)`` metres (robot frame) and
``status`` ``(B, 3)`` logits in :data:`~dialnav.nav.output.STATUSES` order.

The policy reads the network through a :class:`~dialnav.nav.cnn_decision.CnnDecision` (crops read
along the hallway axis, side turns that wait for their branch, doubted corner failures, the
training's weights divided out: see :mod:`dialnav.nav.cnn_decision`, whose names this module
re-exports). :data:`ARGMAX` (``make_policy("cnn-argmax")``) is the network's plain reading.

With :attr:`CnnDecision.mirror` each crop is also read mirrored left ↔ right with the mirrored
command (:data:`MIRROR`), and the two readings are averaged (test-time augmentation: the training
maps were mirrored the same way). :data:`MIRROR_ARGMAX` (``make_policy("cnn-mirror")``) is the
plain arg-max of that averaged reading; ``cnn`` does not use it by default.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.errors import ModelError
from dialnav.nav.axis import hallway_axis
from dialnav.nav.cnn_decision import ARGMAX, MIRROR_ARGMAX, CnnDecision, free_ahead, log_weights
from dialnav.nav.crop import CropConfig, rotate_crop
from dialnav.nav.output import STATUSES, NavOutput, Status
from dialnav.nav.policy import check_crops, one_hot, register_policy
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

# ARGMAX, MIRROR_ARGMAX, CnnDecision and free_ahead are cnn_decision's: the policy takes and uses
# them, and callers (the model card, benchmarks) name them here.
__all__ = [
    "ARGMAX",
    "DEFAULT_MODEL",
    "MIRROR",
    "MIRROR_ARGMAX",
    "MODEL_ENV",
    "MODEL_FORMAT",
    "CnnDecision",
    "CnnPolicy",
    "free_ahead",
    "mirror_crops",
    "model_metadata",
    "model_path",
]

F32Array = npt.NDArray[np.float32]

# Version of the artefact layout (inputs, outputs, metadata keys); bump when any changes.
MODEL_FORMAT = "dialnav-nav-cnn-v1"

# The shipped weights, in a source checkout.
DEFAULT_MODEL = Path(__file__).resolve().parents[1] / "assets/models/nav/nav-cnn-v7.onnx"

# Environment variable naming an ONNX file (`dialnav train nav` writes OUT/nav-cnn.onnx) to use
# instead of the shipped weights, so every command's ``--policy cnn`` can read it (as the parser's
# ``DIALNAV_PARSER_MODEL``).
MODEL_ENV = "DIALNAV_NAV_MODEL"


def model_path(path: str | Path | None = None) -> Path:
    """``path``, else the file ``$DIALNAV_NAV_MODEL`` names, else the shipped weights."""
    if path is not None:
        return Path(path)
    named = os.environ.get(MODEL_ENV, "").strip()
    return Path(named) if named else DEFAULT_MODEL


def model_metadata(crop: CropConfig, extra: dict[str, Any] | None = None) -> dict[str, str]:
    """The ONNX metadata a CNN artefact carries (written by the trainer, read by the policy)."""
    meta = {
        "dialnav.format": MODEL_FORMAT,
        "dialnav.crop": json.dumps(crop.to_dict()),
        "dialnav.commands": json.dumps(list(COMMAND_NAMES)),
        "dialnav.statuses": json.dumps([str(s) for s in STATUSES]),
    }
    for key, value in (extra or {}).items():
        meta[f"dialnav.{key}"] = json.dumps(value)
    return meta


def _mirrored_name(name: str) -> str:
    for a, b in (("left", "right"), ("int-L", "int-R")):
        name = name.replace(a, "\0").replace(b, a).replace("\0", b)
    return name


# MIRROR[i]: the command that command i becomes in the mirror image (left ↔ right); its own
# inverse. Mirroring a crop reverses its columns (they run along -y) and negates goal y; the
# trainer mirrors its maps with it, the policy its mirrored reading.
MIRROR = tuple(COMMAND_NAMES.index(_mirrored_name(n)) for n in COMMAND_NAMES)

_FLIP_Y = np.array([1.0, -1.0], dtype=np.float32)  # a robot-frame goal (x, y) mirrored


def mirror_crops(crops: F32Array) -> F32Array:
    """Crops ``(..., size, size)`` mirrored left ↔ right: columns reversed (they run along -y)."""
    return np.ascontiguousarray(crops[..., ::-1])


# The side a turn command takes at a side branch, and the command that passes the same branch.
_SIDE_TURNS = {"int-L_left": "int-L_forward", "int-R_right": "int-R_forward"}
_PASSES = {v: k for k, v in _SIDE_TURNS.items()}
_INDEX = {name: i for i, name in enumerate(COMMAND_NAMES)}


class CnnPolicy:
    """The map-reading CNN behind the :class:`~dialnav.nav.policy.NavPolicy` contract."""

    def __init__(
        self,
        session: Any,
        crop: CropConfig,
        info: dict[str, Any],
        decision: CnnDecision | None = None,
    ) -> None:
        self._session = session
        self._crop = crop
        self.info = info  # the artefact's metadata (training data, metrics, …)
        self._decision = decision or CnnDecision()
        self._prior = log_weights(info, self._decision.unweight)  # once, not per read

    @property
    def decision(self) -> CnnDecision:
        """How the network's outputs are read (fixed at construction)."""
        return self._decision

    @classmethod
    def load(
        cls,
        path: str | Path | None = None,
        *,
        threads: int = 1,
        decision: CnnDecision | None = None,
    ) -> CnnPolicy:
        """Load an ONNX artefact (default: :func:`model_path`'s); ``threads`` caps onnxruntime's
        intra-op threads."""
        ort = require("onnxruntime", "infer")
        file = model_path(path)
        if not file.is_file():
            raise ModelError(
                f"no navigation model at {file}; train one with `dialnav train nav` or pass "
                "--policy geometric"
            )
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        try:
            session = ort.InferenceSession(
                str(file), sess_options=options, providers=["CPUExecutionProvider"]
            )
        except Exception as err:  # onnxruntime raises its own untyped errors
            raise ModelError(f"{file} is not a loadable ONNX model: {err}") from err
        meta = dict(session.get_modelmeta().custom_metadata_map)
        if meta.get("dialnav.format") != MODEL_FORMAT:
            raise ModelError(
                f"{file} has model format {meta.get('dialnav.format')!r}, expected {MODEL_FORMAT!r}"
            )
        try:
            info = {
                k.removeprefix("dialnav."): json.loads(v)
                for k, v in meta.items()
                if k != "dialnav.format"
            }
            commands, crop = info["commands"], CropConfig(**info["crop"])
        except (KeyError, TypeError, ValueError) as err:  # ConfigError is a ValueError
            raise ModelError(
                f"{file} lacks readable dialnav.commands / dialnav.crop metadata: {err}"
            ) from None
        if commands != list(COMMAND_NAMES):
            raise ModelError(f"{file} was trained on other commands than {COMMAND_NAMES}")
        try:
            return cls(session, crop, info, decision)
        except ModelError as err:
            raise ModelError(f"{file}: {err}") from None

    @property
    def crop_config(self) -> CropConfig:
        """The crop the network was trained on."""
        return self._crop

    def predict(self, crop: F32Array, command: Command) -> NavOutput:
        """Goal and status for one crop and command."""
        return self.predict_batch(crop[None], [command])[0]

    def predict_batch(self, crops: F32Array, commands: Sequence[Command]) -> list[NavOutput]:
        """Goal and status for each crop and command, in one network call (two when a side
        branch's turn must wait: the pass command's goal is then the forward goal).

        The status is the arg-max of the status head, read as :attr:`decision` says."""
        arr = check_crops(crops, self._crop, len(commands))
        if not len(commands):
            return []
        names = [c.name for c in commands]
        turn = np.zeros(len(arr))
        if self.decision.align:
            arr, turn = self._aligned(arr)
        goal, logits = self.read(arr, one_hot(commands))
        probs = _softmax(logits)
        status: npt.NDArray[np.intp] = np.argmax(probs, axis=1)
        self._wait_for_branch(arr, names, goal, status)
        self._doubt_failure(arr, names, goal, status)
        cos, sin = np.cos(turn), np.sin(turn)  # goals back from the turned crop's frame
        goal = np.stack(
            [cos * goal[:, 0] - sin * goal[:, 1], sin * goal[:, 0] + cos * goal[:, 1]], 1
        )
        out = []
        for g, p, s in zip(goal.tolist(), probs.tolist(), status.tolist(), strict=True):
            x, y = (0.0, 0.0) if STATUSES[s] is Status.FAILURE else (g[0], g[1])
            out.append(NavOutput(x, y, STATUSES[s], (p[0], p[1], p[2])))
        return out

    def _aligned(self, crops: F32Array) -> tuple[F32Array, npt.NDArray[np.float64]]:
        """Each crop turned to its hallway axis, and the turn (rad); a crop repeated in a row
        (one map, several commands) is turned once."""
        out = np.empty_like(crops)
        turn = np.zeros(len(crops))
        for i, crop in enumerate(crops):
            if i and np.array_equal(crop, crops[i - 1]):
                out[i], turn[i] = out[i - 1], turn[i - 1]
                continue
            turn[i] = hallway_axis(crop, self._crop)
            out[i] = rotate_crop(crop, turn[i], self._crop)
        return out, turn

    def _wait_for_branch(
        self,
        crops: F32Array,
        names: Sequence[str],
        goal: F32Array,
        status: npt.NDArray[np.intp],
    ) -> None:
        """Turn ``transition`` into ``forward`` (in place) where the command's side branch is
        still more than ``fire_ahead`` ahead, or more than ``fire_behind`` behind: a side turn
        then drives to the forward goal (the pass command's), a pass keeps its own goal, which is
        the forward goal."""
        ahead, behind = self.decision.fire_ahead, self.decision.fire_behind
        if ahead is None and behind is None:
            return
        limit, back = math.inf if ahead is None else ahead, -math.inf if behind is None else -behind
        # A side turn's own goal says where its branch is: only one out of range needs the pass
        # command read (its way on); a pass needs the turn command read to know where it is.
        pending = [
            i
            for i, n in enumerate(names)
            if status[i] == _TRANSITION
            and (n in _PASSES or (n in _SIDE_TURNS and not back <= goal[i, 0] <= limit))
        ]
        if not pending:
            return
        other = [_SIDE_TURNS.get(names[i]) or _PASSES[names[i]] for i in pending]
        codes = np.zeros((len(pending), len(COMMAND_NAMES)), dtype=np.float32)
        codes[np.arange(len(pending)), [_INDEX[n] for n in other]] = 1.0
        goal2, logits2 = self.read(crops[pending], codes)
        status2 = np.argmax(logits2, axis=1)
        for k, i in enumerate(pending):
            if names[i] in _SIDE_TURNS:  # out of range: wait, unless there is no way on
                if status2[k] != _FAILURE:
                    status[i], goal[i] = _FORWARD, goal2[k]
            elif status2[k] == _TRANSITION and not back <= goal2[k, 0] <= limit:
                status[i] = _FORWARD

    def _doubt_failure(
        self,
        crops: F32Array,
        names: Sequence[str],
        goal: F32Array,
        status: npt.NDArray[np.intp],
    ) -> None:
        """Turn ``failure`` into ``forward`` (in place) where the way ahead is known free for at
        least :attr:`CnnDecision.failure_within`, with the goal ``doubt_goal`` straight ahead
        (the network's goal for a failure is about the robot itself); turning around needs
        nothing ahead."""
        limit, band = self.decision.failure_within, self.decision.band
        if limit is None:
            return
        for i, name in enumerate(names):
            if status[i] != _FAILURE or name not in self.decision.doubt_commands:
                continue
            if free_ahead(crops[i], band, self._crop.resolution) >= limit:
                status[i], goal[i] = _FORWARD, (self.decision.doubt_goal, 0.0)

    def read(self, crops: F32Array, commands: F32Array) -> tuple[F32Array, F32Array]:
        """Goals ``(N, 2)`` and status logits ``(N, 3)`` as :attr:`decision` reads them: the
        network's own (:meth:`raw`), or with ``mirror`` the mean of that and the mirror image's
        reading (mirrored crop and command, its goal mirrored back); less the log training
        weights of the ``unweight`` statuses."""
        prior = commands @ self._prior  # (N, 3): each sample's command's log weights
        if not self.decision.mirror:
            goal, logits = self.raw(crops, commands)
            return goal, logits - prior
        n = len(crops)
        goal, logits = self.raw(
            np.concatenate([crops, mirror_crops(crops)]),
            np.concatenate([commands, commands[:, MIRROR]]),
        )
        half = np.float32(0.5)
        return half * (goal[:n] + goal[n:] * _FLIP_Y), half * (logits[:n] + logits[n:]) - prior

    def raw(self, crops: F32Array, commands: F32Array) -> tuple[F32Array, F32Array]:
        """The network's goals ``(N, 2)`` and status logits ``(N, 3)`` for encoded inputs."""
        goal, logits = self._session.run(
            ["goal", "status"],
            {"crop": np.ascontiguousarray(crops), "command": np.ascontiguousarray(commands)},
        )
        return np.asarray(goal, np.float32), np.asarray(logits, np.float32)


_FORWARD, _TRANSITION, _FAILURE = (
    STATUSES.index(Status.FORWARD),
    STATUSES.index(Status.TRANSITION),
    STATUSES.index(Status.FAILURE),
)


def _softmax(logits: F32Array) -> F32Array:
    z = np.exp(logits - logits.max(axis=1, keepdims=True))
    return np.asarray(z / z.sum(axis=1, keepdims=True), np.float32)


@register_policy("cnn")
def _cnn(
    model: str | Path | None = None, threads: int = 1, decision: CnnDecision | None = None
) -> CnnPolicy:
    return CnnPolicy.load(model, threads=threads, decision=decision)


@register_policy("cnn-argmax")
def _cnn_argmax(model: str | Path | None = None, threads: int = 1) -> CnnPolicy:
    return CnnPolicy.load(model, threads=threads, decision=ARGMAX)


@register_policy("cnn-mirror")
def _cnn_mirror(model: str | Path | None = None, threads: int = 1) -> CnnPolicy:
    return CnnPolicy.load(model, threads=threads, decision=MIRROR_ARGMAX)
