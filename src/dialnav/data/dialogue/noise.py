"""Speech-recognition noise channel: clean text → what an offline ASR engine writes.

The channel lower-cases, drops punctuation (sentences run on), and applies per-word substitution,
deletion and insertion rates fitted from real TTS → ASR pairs (see :mod:`asr_fit`; the fitted
table ships as ``assets/asr_channel.json``). Words seen too rarely in the fit use the global rates.
Substitutions draw from the confusions observed for the word, mixed with a phonetic prior
(right/write, left/lift, to/two, for/four, …) so rare homophones still occur. ``level`` scales
every rate: TTS audio is cleaner than a person in a hallway, so speakers get levels above 1.
The label of a noisy transcript must stay the label of its clean text, so the channel never loses
or makes up a route step (route-bearing words: :data:`route_words.ROUTE_WORDS`):

- a route-bearing word is never deleted, and an insertion is never route-bearing;
- a substitution that involves a route-bearing word (misheard, or misheard *as*) is kept only when
  it is a listed sound-alike (:data:`HOMOPHONES`: right → write, hall → hole, for → four, second →
  2nd), a confusion a listener undoes from the sound and the context. Fitted confusions that turn
  one word into another ("next" → "left", "door" → "floor", "straight" → "right") are dropped from
  the word's table, so its misheard forms are drawn from the rest (or the phonetic prior, or the
  word is kept).

Everything that does not touch a route-bearing word keeps its fitted rates and confusions.
"""

from __future__ import annotations

import json
import random
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from importlib import resources
from typing import Any, Final

from dialnav.data.dialogue.route_words import ROUTE_WORDS, carries_route
from dialnav.errors import DataError
from dialnav.speech.text import spoken_form

__all__ = ["HOMOPHONES", "AsrChannel", "normalize", "sound_safe"]


# Sound-alikes: the phonetic prior of confusions (used with the word's fitted substitution rate),
# and the only confusions allowed to touch a route-bearing word. Route words' entries include the
# sound-alikes observed in the fit (right → ride, hall → hull).
HOMOPHONES: Final[dict[str, tuple[str, ...]]] = {
    "right": ("write", "rite", "bright", "alright", "ride", "light", "fright"),
    "left": ("lift", "lef", "laughed"),
    "to": ("two", "too", "the"),
    "two": ("to", "too", "2"),
    "too": ("to", "two"),
    "for": ("four", "far", "from"),
    "four": ("for", "4"),
    "turn": ("term", "turned", "ton", "churn"),
    "hall": ("haul", "whole", "hol", "hull", "hole"),
    "through": ("threw", "thru"),
    "there": ("their", "they're"),
    "your": ("you're", "you"),
    "straight": ("strait", "straighten", "state", "straighter", "trade", "trait"),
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
    "elevators": ("elevator",),
    "hallway": ("hall way", "hallways", "hole"),
    "hallways": ("always", "hallway"),
    "second": ("2nd", "seconds"),
    "third": ("3rd", "thirds"),
    "u": ("you",),
    "past": ("passed", "pass"),
    "pass": ("past", "passed"),
    "take": ("takes", "taken", "fake"),
    "ahead": ("head", "had"),
    "about": ("out", "a bout"),
    "t": ("tee", "tea"),
    "veer": ("we're", "vere"),
    "bear": ("bare",),
    "aisle": ("eye", "isle", "i'll"),
    "intersection": ("intersections",),
    "curves": ("curve",),
    "cross": ("crossed",),
    "round": ("around",),
    "room": ("rooms",),
    "doors": ("door", "door's"),
    "go": ("goal", "so"),
}


def sound_safe(word: str, heard: str) -> bool:
    """Whether hearing ``word`` as ``heard`` keeps the route recoverable: neither is route-bearing,
    or the confusion is a listed sound-alike (:data:`HOMOPHONES`)."""
    if heard in HOMOPHONES.get(word, ()):
        return True
    return word not in ROUTE_WORDS and not carries_route(heard)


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

    def __post_init__(self) -> None:
        # Drop the confusions and insertions that would change the route (module docstring); the
        # word's substitution rate is kept, its misheard forms come from what is left.
        words = {
            w: WordRates(r.sub, r.dele, _only(r.subs, partial(sound_safe, w)))
            for w, r in self.words.items()
        }
        ins = _only(self.ins_words, lambda heard: not carries_route(heard))
        object.__setattr__(self, "words", words)
        object.__setattr__(self, "ins_words", ins if ins[0] else (("uh",), (1.0,)))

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
            p_del = 0.0 if w in ROUTE_WORDS else (rates.dele if rates else self.dele) * level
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


def _only(
    table: tuple[tuple[str, ...], tuple[float, ...]], keep: Callable[[str], bool]
) -> tuple[tuple[str, ...], tuple[float, ...]]:
    """The entries of a cumulative draw table that ``keep`` accepts, re-accumulated."""
    words, cum = table
    kept = [(w, c - p) for w, c, p in zip(words, cum, (0.0, *cum), strict=False) if keep(w)]
    return tuple(w for w, _ in kept), _cum(n for _, n in kept)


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
