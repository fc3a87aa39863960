"""The learned policy (SPEC §6) run with onnxruntime: no torch needed at inference.

A model artefact is one ONNX file whose metadata names its format version, crop configuration and
command order, so it loads from the file alone. Inputs: ``crop`` ``(B, 3, size, size)`` float32 and
``command`` ``(B, 10)`` one-hot float32. Outputs: ``goal`` ``(B, 2)`` metres (robot frame) and
``status`` ``(B, 3)`` logits in :data:`~dialnav.nav.output.STATUSES` order.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.errors import ModelError
from dialnav.nav.crop import CropConfig
from dialnav.nav.output import STATUSES, NavOutput, Status
from dialnav.nav.policy import check_crops, one_hot, register_policy
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

__all__ = ["DEFAULT_MODEL", "MODEL_FORMAT", "CnnPolicy", "model_metadata"]

F32Array = npt.NDArray[np.float32]

# Version of the artefact layout (inputs, outputs, metadata keys); bump when any changes.
MODEL_FORMAT = "dialnav-nav-cnn-v1"

# The shipped weights, in a source checkout.
DEFAULT_MODEL = Path(__file__).resolve().parents[1] / "assets/models/nav/nav-cnn-v2.onnx"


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


class CnnPolicy:
    """The map-reading CNN behind the :class:`~dialnav.nav.policy.NavPolicy` contract."""

    def __init__(self, session: Any, crop: CropConfig, info: dict[str, Any]) -> None:
        self._session = session
        self._crop = crop
        self.info = info  # the artefact's metadata (training data, metrics, …)

    @classmethod
    def load(cls, path: str | Path = DEFAULT_MODEL, *, threads: int = 1) -> CnnPolicy:
        """Load an ONNX artefact; ``threads`` caps onnxruntime's intra-op threads."""
        ort = require("onnxruntime", "infer")
        file = Path(path)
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
        if json.loads(meta["dialnav.commands"]) != list(COMMAND_NAMES):
            raise ModelError(f"{file} was trained on other commands than {COMMAND_NAMES}")
        crop = CropConfig(**json.loads(meta["dialnav.crop"]))
        info = {
            k.removeprefix("dialnav."): json.loads(v)
            for k, v in meta.items()
            if k != "dialnav.format"
        }
        return cls(session, crop, info)

    @property
    def crop_config(self) -> CropConfig:
        """The crop the network was trained on."""
        return self._crop

    def predict(self, crop: F32Array, command: Command) -> NavOutput:
        """Goal and status for one crop and command."""
        return self.predict_batch(crop[None], [command])[0]

    def predict_batch(self, crops: F32Array, commands: Sequence[Command]) -> list[NavOutput]:
        """Goal and status for each crop and command, in one network call."""
        arr = check_crops(crops, self._crop, len(commands))
        if not len(commands):
            return []
        goal, logits = self.raw(arr, one_hot(commands))
        z = np.exp(logits - logits.max(axis=1, keepdims=True))
        probs = z / z.sum(axis=1, keepdims=True)
        out = []
        for g, p in zip(goal.tolist(), probs.tolist(), strict=True):
            status = STATUSES[int(np.argmax(p))]
            x, y = (0.0, 0.0) if status is Status.FAILURE else (g[0], g[1])
            out.append(NavOutput(x, y, status, (p[0], p[1], p[2])))
        return out

    def raw(self, crops: F32Array, commands: F32Array) -> tuple[F32Array, F32Array]:
        """The network's goals ``(N, 2)`` and status logits ``(N, 3)`` for encoded inputs."""
        goal, logits = self._session.run(
            ["goal", "status"],
            {"crop": np.ascontiguousarray(crops), "command": np.ascontiguousarray(commands)},
        )
        return np.asarray(goal, np.float32), np.asarray(logits, np.float32)


@register_policy("cnn")
def _cnn(model: str | Path = DEFAULT_MODEL, threads: int = 1) -> CnnPolicy:
    return CnnPolicy.load(model, threads=threads)
