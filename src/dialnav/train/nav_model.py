"""The navigation CNN (SPEC §6, paper §VI-A) and its checkpoints.

4 convolutions (3×3, stride 2, batch norm, ReLU) on the ``(3, 64, 64)`` crop; their features
concatenated with the one-hot command; 2 fully-connected layers; two heads — goal ``(x, y)`` in
metres and 3-way status logits.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dialnav._optional import require
from dialnav.errors import ModelError
from dialnav.plan.commands import COMMAND_NAMES

__all__ = [
    "CHECKPOINT_FORMAT",
    "N_COMMANDS",
    "ModelArgs",
    "build_ensemble",
    "build_model",
    "load_checkpoint",
    "model_args_of",
]

CHECKPOINT_FORMAT = "dialnav-nav-ckpt-v1"
N_COMMANDS = len(COMMAND_NAMES)


@dataclass(frozen=True, slots=True)
class ModelArgs:
    """Shape of the network."""

    crop: int = 64  # input crop side, cells
    channels: tuple[int, ...] = (16, 32, 48, 64)  # the 4 convolutions (3×3, stride 2)
    hidden: int = 128  # width of the 2 fully-connected layers


def _torch() -> Any:
    return require("torch", "train")


def build_model(args: ModelArgs) -> Any:
    """The network as a ``torch.nn.Module`` with ``features(crop)`` and ``head(feat, onehot)``."""
    torch = _torch()
    nn = torch.nn

    class NavNet(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            layers: list[Any] = []
            c_in = 3
            for c_out in args.channels:
                layers += [nn.Conv2d(c_in, c_out, 3, stride=2, padding=1), nn.BatchNorm2d(c_out)]
                layers.append(nn.ReLU(inplace=True))
                c_in = c_out
            self.conv = nn.Sequential(*layers, nn.Flatten())
            side = args.crop // 2 ** len(args.channels)
            self.fc = nn.Sequential(
                nn.Linear(c_in * side * side + N_COMMANDS, args.hidden),
                nn.ReLU(inplace=True),
                nn.Linear(args.hidden, args.hidden),
                nn.ReLU(inplace=True),
            )
            self.goal = nn.Linear(args.hidden, 2)
            self.status = nn.Linear(args.hidden, 3)

        def features(self, crop: Any) -> Any:  # (B, 3, S, S) → (B, F)
            return self.conv(crop)

        def head(self, feat: Any, onehot: Any) -> tuple[Any, Any]:  # (B, F), (B, 10)
            h = self.fc(torch.cat([feat, onehot], dim=1))
            return self.goal(h), self.status(h)

        def forward(self, crop: Any, onehot: Any) -> tuple[Any, Any]:
            return self.head(self.features(crop), onehot)

    return NavNet()


def build_ensemble(members: list[Any]) -> Any:
    """One network averaging ``members`` (trained :func:`build_model` networks of one shape): the
    mean goal and the mean status logits. It has the members' ``features`` (concatenated) and
    ``head``, so it is evaluated and exported like one of them."""
    torch = _torch()
    nn = torch.nn
    if not members:
        raise ModelError("an ensemble needs at least one network")

    class NavEnsemble(nn.Module):  # type: ignore[misc, name-defined]
        def __init__(self) -> None:
            super().__init__()
            self.members = nn.ModuleList(members)

        def features(self, crop: Any) -> Any:  # (B, 3, S, S) → (B, members × F)
            return torch.cat([m.features(crop) for m in self.members], dim=1)

        def head(self, feat: Any, onehot: Any) -> tuple[Any, Any]:
            parts = feat.chunk(len(self.members), dim=1)
            outs = [m.head(f, onehot) for m, f in zip(self.members, parts, strict=True)]
            goal = torch.stack([g for g, _ in outs]).mean(dim=0)
            return goal, torch.stack([s for _, s in outs]).mean(dim=0)

        def forward(self, crop: Any, onehot: Any) -> tuple[Any, Any]:
            return self.head(self.features(crop), onehot)

    return NavEnsemble()


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    """A checkpoint written by :func:`train_nav`, checked for its format."""
    torch = _torch()
    try:
        state: dict[str, Any] = torch.load(Path(path), map_location="cpu", weights_only=False)
    except (OSError, RuntimeError, EOFError) as err:
        raise ModelError(f"cannot read checkpoint {path}: {err}") from err
    if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
        raise ModelError(f"{path} is not a {CHECKPOINT_FORMAT} checkpoint")
    return state


def model_args_of(state: dict[str, Any]) -> ModelArgs:
    """The :class:`ModelArgs` a checkpoint was trained with."""
    raw = state["model_args"]
    return ModelArgs(int(raw["crop"]), tuple(int(c) for c in raw["channels"]), int(raw["hidden"]))
