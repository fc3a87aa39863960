"""Speech-recognition noise channel: clean text → what an offline ASR engine writes.

The channel lower-cases, drops punctuation (sentences run on), and applies per-word substitution,
deletion and insertion rates fitted from real TTS → ASR pairs (see :mod:`asr_fit`; the fitted
table ships as ``assets/asr_channel.json``). Words seen too rarely in the fit use the global rates.
Substitutions draw from the confusions observed for the word, mixed with a phonetic prior
(right/write, left/lift, to/two, for/four, …) so rare homophones still occur. ``level`` scales
every rate: TTS audio is cleaner than a person in a hallway, so speakers get levels above 1.
Words that carry the route (left, right, around, end, …) are never deleted, only misheard, so the
label of a noisy transcript is still the label of its clean text.
"""

from __future__ import annotations

import json
import random
from dataclasses import dataclass, field
from importlib import resources
from typing import Any, Final

from dialnav.errors import DataError
from dialnav.speech.text import spoken_form

__all__ = ["HOMOPHONES", "PROTECTED", "AsrChannel", "normalize"]


# Phonetic prior of confusions (used with the word's fitted substitution rate).
HOMOPHONES: Final[dict[str, tuple[str, ...]]] = {
    "right": ("write", "rite", "bright", "alright"),
    "left": ("lift", "lef", "laughed"),
    "to": ("two", "too", "the"),
    "two": ("to", "too", "2"),
    "too": ("to", "two"),
    "for": ("four", "far", "from"),
    "four": ("for", "4"),
    "turn": ("term", "turned", "ton", "churn"),
    "hall": ("haul", "whole", "hol"),
    "through": ("threw", "thru"),
    "there": ("their", "they're"),
    "your": ("you're", "you"),
    "straight": ("strait", "straighten", "state"),
    "way": ("weigh", "we"),
    "floor": ("flour", "flow", "for"),
    "then": ("than", "and", "them"),
    "and": ("an", "in", "then"),
    "the": ("a", "that", "uh"),
    "a": ("the", "uh"),
    "it's": ("its", "it", "is"),
    "it'll": ("it", "it will"),
    "end": ("ends", "an end"),
    "corner": ("corners", "coroner"),
    "around": ("round", "a round"),
    "elevator": ("elevators", "alligator"),
    "hallway": ("hall way", "hallways"),
    "second": ("2nd", "seconds"),
    "third": ("3rd", "thirds"),
    "u": ("you", "a"),
    "past": ("passed", "pass"),
    "take": ("takes", "taken"),
    "go": ("goal", "so"),
}

# Words that carry a route step: misheard at most, never dropped.
PROTECTED: Final = frozenset(
    (
        "left", "right", "around", "back", "straight", "forward", "end", "corner", "bend",
        "elevator", "elevators", "lift", "stairs", "floor", "first", "second", "third", "fourth",
        "fifth", "two", "three", "four", "one", "five", "u", "hallway", "hall", "corridor",
        "pass", "past", "not", "no", "don't", "ahead", "front",
    )
)  # fmt: skip


def normalize(text: str) -> str:
    """The spoken form of ``text`` (as the runtime recogniser writes it): lower-case words, no
    punctuation, numbers spelled out — :func:`dialnav.speech.text.spoken_form`."""
    return spoken_form(text)


@dataclass(frozen=True, slots=True)
class WordRates:
    """Fitted error rates of one word, and what it was misheard as (counts)."""

    sub: float
    dele: float
    subs: tuple[tuple[str, ...], tuple[float, ...]] = ((), ())


@dataclass(frozen=True, slots=True)
class AsrChannel:
    """A fitted noise channel (see the module docstring); :meth:`load` or :meth:`default`."""

    sub: float  # global substitution rate per word
    dele: float  # global deletion rate per word
    ins: float  # insertions per word
    words: dict[str, WordRates] = field(default_factory=dict)
    ins_words: tuple[tuple[str, ...], tuple[float, ...]] = (("uh",), (1.0,))
    meta: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> AsrChannel:
        """Build from the JSON written by :func:`dialnav.data.dialogue.asr_fit.fit_channel`."""
        try:
            g = data["global"]
            words = {
                w: WordRates(
                    float(r["sub"]),
                    float(r["del"]),
                    (tuple(r.get("subs", {})), _cum(r.get("subs", {}).values())),
                )
                for w, r in data["words"].items()
            }
            ins = data.get("ins_words") or {"uh": 1}
            return cls(
                float(g["sub"]),
                float(g["del"]),
                float(g["ins"]),
                words,
                (tuple(ins), _cum(ins.values())),
                {k: v for k, v in data.items() if k not in ("words", "ins_words")},
            )
        except (KeyError, TypeError, ValueError) as err:
            raise DataError(f"ASR channel table is malformed: {err!r}") from err

    @classmethod
    def load(cls, path: str | None = None) -> AsrChannel:
        """The channel fitted to real TTS → ASR pairs (the shipped asset unless ``path``)."""
        try:
            if path is None:
                ref = resources.files("dialnav.data.dialogue") / "assets" / "asr_channel.json"
                raw = ref.read_text(encoding="utf-8")
            else:
                with open(path, encoding="utf-8") as fh:
                    raw = fh.read()
            return cls.from_json(json.loads(raw))
        except FileNotFoundError:
            return cls.default()
        except (OSError, json.JSONDecodeError) as err:
            raise DataError(f"cannot read the ASR channel table: {err}") from err

    @classmethod
    def default(cls) -> AsrChannel:
        """A prior channel (used only where no fitted table exists)."""
        return cls(0.03, 0.02, 0.01, meta={"source": "prior"})

    def apply(self, text: str, rng: random.Random, level: float = 1.0) -> str:
        """What the ASR engine would write for ``text`` spoken clearly (``level`` scales rates)."""
        out: list[str] = []
        words = self.words
        p_ins = self.ins * level
        for w in normalize(text).split():
            rates = words.get(w)
            p_sub = (rates.sub if rates else self.sub) * level
            p_del = 0.0 if w in PROTECTED else (rates.dele if rates else self.dele) * level
            x = rng.random()  # one draw decides: deleted, misheard, followed by an insertion, kept
            if x < p_del:
                continue
            x -= p_del
            if x < p_sub:
                out.append(self._confuse(w, rates, rng))
            elif x - p_sub < p_ins:
                out.append(w)
                out.append(_draw(self.ins_words, rng))
            else:
                out.append(w)
        return " ".join(out) if out else normalize(text)

    def _confuse(self, w: str, rates: WordRates | None, rng: random.Random) -> str:
        prior = HOMOPHONES.get(w)
        seen = rates is not None and rates.subs[0]
        if seen and (prior is None or rng.random() < 0.7):
            assert rates is not None
            return _draw(rates.subs, rng)
        if prior:
            return rng.choice(prior)
        return w


def _cum(values: Any) -> tuple[float, ...]:
    out, total = [], 0.0
    for v in values:
        total += float(v)
        out.append(total)
    return tuple(out)


def _draw(table: tuple[tuple[str, ...], tuple[float, ...]], rng: random.Random) -> str:
    words, cum = table
    x = rng.random() * cum[-1]
    for w, c in zip(words, cum, strict=True):
        if x < c:
            return w
    return words[-1]
