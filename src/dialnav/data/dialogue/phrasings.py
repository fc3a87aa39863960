"""Hand-written phrasings that replace the generator's rare variants (a robustness corpus).

A phrasings file is JSON: ``{"sets": {"<name>": {"<slot>": ["<template>", ...], ...}, ...}}``, in
the template syntax of :mod:`route_phrases` / :mod:`talk_phrases`. A corpus built with one set
(:attr:`CorpusConfig.phrasings`) has every speaker draw each slot the set names from the slot's
shared variants plus the set's, instead of its fold's share of the rare ones: text in ways of
speaking the rule parser and the network were not written or trained on, with exact labels.
"""

from __future__ import annotations

import json
import string
from collections.abc import Mapping
from pathlib import Path

from dialnav.data.dialogue.route_phrases import ROUTE
from dialnav.data.dialogue.talk_phrases import TALK
from dialnav.errors import ConfigError, DataError

__all__ = ["Phrasings", "check_phrasings", "load_phrasings"]

Phrasings = tuple[tuple[str, tuple[str, ...]], ...]  # (slot, templates), sorted by slot

_POOLS = {**ROUTE, **TALK}


def _fields(template: str) -> set[str]:
    try:
        return {name for _, name, _, _ in string.Formatter().parse(template) if name}
    except ValueError as err:
        raise ConfigError(f"phrasing {template!r} is not a valid template: {err}") from err


def check_phrasings(phrasings: Mapping[str, tuple[str, ...] | list[str]]) -> Phrasings:
    """``phrasings`` as :data:`Phrasings`; a :class:`ConfigError` names an unknown slot, an empty
    one, or a placeholder the slot's own templates never use (the realiser could not fill it)."""
    out = []
    for slot, templates in sorted(phrasings.items()):
        pool = _POOLS.get(slot)
        if pool is None:
            raise ConfigError(
                f"unknown phrasing slot {slot!r}; slots are: {', '.join(sorted(_POOLS))}"
            )
        if (
            isinstance(templates, str)
            or not templates
            or not all(isinstance(t, str) and t.strip() for t in templates)
        ):
            raise ConfigError(f"phrasing slot {slot!r} needs a list of non-empty templates")
        known = set().union(*(_fields(t) for t in (*pool.shared, *pool.rare)))
        for template in templates:
            extra = _fields(template) - known
            if extra:
                raise ConfigError(
                    f"phrasing {template!r} of slot {slot!r} uses {sorted(extra)}; "
                    f"that slot's placeholders are {sorted(known) or 'none'}"
                )
        out.append((slot, tuple(templates)))
    return tuple(out)


def load_phrasings(path: Path, name: str) -> Phrasings:
    """Set ``name`` of the phrasings file at ``path`` (:class:`DataError` if unreadable)."""
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise DataError(f"cannot read phrasings file {path}: {err}") from err
    sets = raw.get("sets") if isinstance(raw, dict) else None
    if not isinstance(sets, dict):
        raise DataError(f'{path} is not a phrasings file (no "sets" object)')
    chosen = sets.get(name)
    if not isinstance(chosen, dict):
        raise ConfigError(
            f"{path} has no phrasing set {name!r}; its sets are: {', '.join(sorted(sets))}"
        )
    return check_phrasings(chosen)
