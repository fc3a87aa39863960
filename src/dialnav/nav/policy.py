"""The ``NavPolicy`` contract and the one registry of its implementations."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, Protocol, TypeVar, runtime_checkable

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError, NavigationError
from dialnav.nav.crop import CropConfig
from dialnav.nav.output import NavOutput
from dialnav.plan import Command
from dialnav.plan.commands import COMMAND_NAMES

__all__ = [
    "POLICIES",
    "NavPolicy",
    "check_crops",
    "make_policy",
    "one_hot",
    "register_policy",
]

F32Array = npt.NDArray[np.float32]


@runtime_checkable
class NavPolicy(Protocol):
    """Reads a robot-centred map crop and the current command; says where to drive and whether
    the command's intersection has been reached (SPEC §6, paper §VI).

    ``crop`` is a ``(3, size, size)`` float32 array as made by
    :func:`dialnav.nav.crop.crop_grid` with the policy's :attr:`crop_config` (channels unknown /
    free / occupied, robot at the centre facing up). ``command`` is one of the ten turn commands of
    Table V (:data:`dialnav.plan.commands.COMMAND_NAMES`); a change-floor command raises
    :class:`~dialnav.errors.NavigationError`, as does a crop of the wrong shape.

    The output goal is in metres in the robot frame (+x ahead, +y left); a ``failure`` output has
    goal ``(0, 0)``. Policies are deterministic and never modify their inputs.
    ``predict_batch(crops, commands)`` with ``crops`` of shape ``(N, 3, size, size)`` returns
    exactly what ``N`` calls of ``predict`` would, in order, typically faster.
    """

    @property
    def crop_config(self) -> CropConfig:
        """The crop shape and resolution this policy reads."""
        ...

    def predict(self, crop: F32Array, command: Command) -> NavOutput:
        """Goal and status for one crop and command."""
        ...

    def predict_batch(self, crops: F32Array, commands: Sequence[Command]) -> list[NavOutput]:
        """Goal and status for each ``(crops[i], commands[i])``."""
        ...


def check_crops(crops: F32Array, config: CropConfig, n_commands: int) -> F32Array:
    """``crops`` as a float32 ``(N, 3, size, size)`` array, or a typed error naming the mismatch."""
    arr = np.asarray(crops)
    want = (3, config.size, config.size)
    if arr.ndim != 4 or arr.shape[1:] != want:
        raise NavigationError(
            f"crops must have shape (N, {', '.join(map(str, want))}), got {arr.shape}"
        )
    if arr.shape[0] != n_commands:
        raise NavigationError(f"{arr.shape[0]} crops but {n_commands} commands")
    return arr.astype(np.float32, copy=False)


def one_hot(commands: Sequence[Command]) -> F32Array:
    """``(N, 10)`` one-hot encodings in :data:`COMMAND_NAMES` order; typed error for others."""
    out = np.zeros((len(commands), len(COMMAND_NAMES)), dtype=np.float32)
    for i, command in enumerate(commands):
        if command.name not in COMMAND_NAMES:
            raise NavigationError(
                f"the navigation policy runs turn commands only ({', '.join(COMMAND_NAMES)}), "
                f"not {command.name!r}"
            )
        out[i, command.index] = 1.0
    return out


PolicyFactory = Callable[..., NavPolicy]

# Name → factory; ``make_policy("geometric")``, ``make_policy("cnn", model=path)``.
POLICIES: dict[str, PolicyFactory] = {}


FactoryT = TypeVar("FactoryT", bound=PolicyFactory)


def register_policy(name: str) -> Callable[[FactoryT], FactoryT]:
    """Register a policy factory (a class or function) under ``name``."""

    def register(factory: FactoryT) -> FactoryT:
        if name in POLICIES:
            raise RuntimeError(f"navigation policy {name!r} registered twice")
        POLICIES[name] = factory
        return factory

    return register


def make_policy(name: str, **kwargs: Any) -> NavPolicy:
    """Build the policy registered as ``name`` (keyword arguments go to its factory)."""
    factory = POLICIES.get(name)
    if factory is None:
        raise ConfigError(
            f"unknown navigation policy {name!r}; known: {', '.join(sorted(POLICIES))}"
        )
    return factory(**kwargs)
