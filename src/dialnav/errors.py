"""One hierarchy for every error dialnav raises on purpose.

Each error names the bad value and what was expected, so a user reading one line knows what to fix.
"""

from __future__ import annotations

from collections.abc import Iterable

__all__ = [
    "ConfigError",
    "DataError",
    "DialnavError",
    "MapFormatError",
    "MissingExtraError",
    "ModelError",
    "NavigationError",
    "PlanError",
    "RobotError",
    "SpeechError",
    "require_positive",
]


class DialnavError(Exception):
    """Base class of every error dialnav raises on purpose."""


class PlanError(DialnavError, ValueError):
    """A plan that breaks the plan grammar (SPEC §2–3).

    ``position`` is the 0-based index of the offending token (``None`` when the problem is the
    text as a whole, e.g. unbalanced brackets) and ``token`` the token itself.
    """

    def __init__(self, message: str, *, position: int | None = None, token: str | None = None):
        super().__init__(message)
        self.position = position
        self.token = token


class ConfigError(DialnavError, ValueError):
    """A configuration value out of range or of the wrong type."""


def require_positive(config: object, names: Iterable[str], unit: str = "") -> None:
    """Raise :class:`ConfigError` naming the first field of ``config`` in ``names`` not > 0."""
    for name in names:
        value = getattr(config, name)
        if not value > 0:  # also rejects NaN
            suffix = f" {unit}" if unit else ""
            raise ConfigError(f"{type(config).__name__}.{name} must be > 0{suffix}, got {value!r}")


class DataError(DialnavError):
    """A dataset, shard or manifest that is missing, corrupt or inconsistent."""


class MapFormatError(DialnavError, ValueError):
    """A map file (map_server YAML + PGM/PNG) that cannot be read as a map."""


class RobotError(DialnavError):
    """A robot or simulator asked to do something impossible (e.g. start inside a wall)."""


class NavigationError(DialnavError):
    """A navigation request that cannot be served (e.g. a goal off the map)."""


class ModelError(DialnavError):
    """A model artefact that is missing, corrupt or of the wrong version."""


class SpeechError(DialnavError):
    """Audio that cannot be read, played or recognised."""


class MissingExtraError(DialnavError, ImportError):
    """An optional feature whose packages are not installed; the message says what to install."""
