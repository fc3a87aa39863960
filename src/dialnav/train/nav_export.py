"""ONNX export of the navigation CNN: the artefact :class:`~dialnav.nav.cnn.CnnPolicy` loads."""

from __future__ import annotations

import io
import warnings
from pathlib import Path
from typing import Any

from dialnav._optional import require
from dialnav.data.nav.record import STORE_CROP
from dialnav.data.nav.shards import atomic_write
from dialnav.nav.cnn import model_metadata
from dialnav.nav.crop import CropConfig
from dialnav.train.nav_model import (
    N_COMMANDS,
    ModelArgs,
    build_model,
    load_checkpoint,
    model_args_of,
)

__all__ = ["checkpoint_metadata", "export_model", "export_onnx", "network_of"]


def network_of(state: dict[str, Any]) -> Any:
    """The network a loaded checkpoint holds, with its weights."""
    model = build_model(model_args_of(state))
    model.load_state_dict(state["model"])
    return model


def checkpoint_metadata(state: dict[str, Any]) -> dict[str, Any]:
    """What an artefact records of the checkpoint it comes from: network shape, training data,
    the status weights of its cross-entropy (a checkpoint older than them has none), and the
    best epoch's validation metrics and training time."""
    return {
        "model_args": state["model_args"],
        "data_manifest_hash": state["data"]["manifest_hash"],
        "train_buildings": len(state["data"]["train"]),
        "val_buildings": state["data"]["val"],
        **({"status_weights": state["status_weights"]} if "status_weights" in state else {}),
        "val_metrics": state["best"],
        "train_seconds": round(state["train_seconds"], 1),
    }


def export_onnx(checkpoint: str | Path, onnx_path: str | Path) -> Path:
    """Export a checkpoint to the ONNX artefact :class:`~dialnav.nav.cnn.CnnPolicy` loads."""
    state = load_checkpoint(checkpoint)
    extra = checkpoint_metadata(state) | {"epoch": state["epoch"]}
    return export_model(network_of(state), model_args_of(state), extra, onnx_path)


def export_model(model: Any, args: ModelArgs, extra: dict[str, Any], onnx_path: str | Path) -> Path:
    """Write ``model`` as an ONNX artefact with dialnav's metadata (crop, commands, ``extra``)."""
    torch = require("torch", "train")
    onnx = require("onnx", "train")
    model.eval()
    crop = torch.zeros(1, 3, args.crop, args.crop)
    onehot = torch.zeros(1, N_COMMANDS)
    buf = io.BytesIO()
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the TorchScript exporter needs no
        torch.onnx.export(  # onnxscript, which the torch.export-based one does
            model,
            (crop, onehot),
            buf,
            dynamo=False,
            input_names=["crop", "command"],
            output_names=["goal", "status"],
            dynamic_axes={
                "crop": {0: "batch"},
                "command": {0: "batch"},
                "goal": {0: "batch"},
                "status": {0: "batch"},
            },
            opset_version=17,
        )
    proto = onnx.load_from_string(buf.getvalue())
    crop_cfg = CropConfig(size=args.crop, resolution=STORE_CROP.resolution)
    for key, value in model_metadata(crop_cfg, extra).items():
        entry = proto.metadata_props.add()
        entry.key, entry.value = key, value
    path = Path(onnx_path)
    atomic_write(path, proto.SerializeToString())
    return path
