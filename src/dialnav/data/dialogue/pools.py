"""Phrase pools and how they are split across speaker folds.

A :class:`Pool` holds the paraphrases of one slot (e.g. "turn at an intersection"). Its ``shared``
variants are ordinary English every speaker may use; its ``rare`` variants are dealt round-robin to
the five folds, so a held-out fold's speakers talk in ways no training fold has heard (the way real
test speakers do). Templates use ``{placeholders}`` filled by the realiser; a leading ``!`` marks an
imperative that may take the speaker's modal lead-in ("you'll want to …").
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["HELD_OUT_FOLD", "N_FOLDS", "Pool"]

N_FOLDS = 5
# The test fold: the shipped parser never trains, calibrates or fits its ASR channel on it.
HELD_OUT_FOLD = 4


@dataclass(frozen=True, slots=True)
class Pool:
    """Paraphrases of one slot: ``shared`` by every fold, ``rare`` split between folds."""

    shared: tuple[str, ...]
    rare: tuple[str, ...] = ()

    def for_fold(self, fold: int) -> tuple[str, ...]:
        """The variants speakers of ``fold`` may draw from (shared + that fold's share of rare)."""
        return self.shared + self.rare[fold % N_FOLDS :: N_FOLDS]
