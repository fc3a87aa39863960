"""Speaker styles ("subjects"): each a consistent way of giving directions.

A speaker is built once from its name (independent of the corpus seed, so the speaker list is
stable): an archetype sets the ranges of its habits (verbosity, hesitation, counting, landmark
chatter, partial knowledge, speech vs typing), and its own draw picks which paraphrases of every
slot it uses and how often. Speaker ``i`` is in fold ``i % 5``; it only draws from its fold's pools.
"""

from __future__ import annotations

import bisect
import random
import zlib
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Final

from dialnav.data.dialogue.pools import N_FOLDS, Pool
from dialnav.data.dialogue.route_phrases import ROUTE
from dialnav.data.dialogue.talk_phrases import TALK
from dialnav.errors import ConfigError

__all__ = ["ARCHETYPES", "SPEAKER_NAMES", "Speaker", "make_speaker", "make_speakers"]

SPEAKER_NAMES: Final = (
    "ada", "bea", "cal", "dev", "eli", "fay", "gus", "hal", "ivy", "jon",
    "kai", "lea", "max", "nia", "oto", "pam", "quin", "ray", "sam", "tia",
    "uma", "vic", "wes", "xan", "yas", "zoe", "abe", "bo", "cy", "dot",
    "ed", "flo", "gia", "hub", "ida", "jay", "kit", "lou", "mo", "ned",
    "oli", "pia", "rex", "sue", "ted", "ula", "val", "wyn", "yul", "zed",
)  # fmt: skip

# Habit ranges per archetype: (low, high) drawn uniformly per speaker.
ARCHETYPES: Final[dict[str, dict[str, tuple[float, float]]]] = {
    "terse": {"talk": (0.0, 0.15), "fix": (0.0, 0.03), "count": (0.6, 0.9), "part": (0.05, 0.15)},
    "chatty": {"talk": (0.55, 0.9), "fix": (0.03, 0.08), "count": (0.3, 0.6), "part": (0.1, 0.2)},
    "hesitant": {"talk": (0.3, 0.6), "fix": (0.12, 0.25), "count": (0.2, 0.5), "part": (0.15, 0.3)},
    "precise": {"talk": (0.1, 0.3), "fix": (0.0, 0.04), "count": (0.1, 0.35), "part": (0.02, 0.1)},
    "landmark": {"talk": (0.5, 0.8), "fix": (0.02, 0.06), "count": (0.3, 0.7), "part": (0.1, 0.2)},
    "unsure": {"talk": (0.25, 0.5), "fix": (0.05, 0.12), "count": (0.3, 0.6), "part": (0.3, 0.5)},
    "casual": {"talk": (0.3, 0.6), "fix": (0.03, 0.1), "count": (0.5, 0.8), "part": (0.1, 0.25)},
    "formal": {"talk": (0.15, 0.4), "fix": (0.0, 0.03), "count": (0.4, 0.7), "part": (0.05, 0.12)},
}  # fmt: skip

_HALLS: Final = (
    ("hallway", "hallways"),
    ("hall", "halls"),
    ("corridor", "corridors"),
    ("hallway", "hallways"),
    ("passage", "passages"),
    ("hall", "halls"),
    ("walkway", "walkways"),
    ("aisle", "aisles"),
)
_MODALS: Final = (
    "you'll want to ",
    "you're gonna ",
    "just ",
    "go ahead and ",
    "you need to ",
    "you have to ",
    "you wanna ",
    "you should ",
    "you gotta ",
    "please ",
    "you'll ",
    "you can ",
    "you're going to ",
    "I'd ",
)
# How a speaker names floor N: "three", "the third floor", "floor three", "level three".
FLOOR_STYLES: Final = ("{n}", "the {o} floor", "floor {n}", "level {n}", "the {o}")
TEXT_STYLES: Final = ("clean", "lower", "ramble")


@dataclass(frozen=True, slots=True)
class Slot:
    """A speaker's own variants of one slot, with cumulative weights for sampling."""

    variants: tuple[str, ...]
    cum: tuple[float, ...]

    def pick(self, rng: random.Random) -> str:
        """One variant, drawn by the speaker's preferences."""
        return self.variants[bisect.bisect_right(self.cum, rng.random() * self.cum[-1])]


@dataclass(frozen=True, slots=True)
class Speaker:
    """One speaker style; rates are probabilities per utterance, clause or step as named."""

    name: str
    fold: int
    archetype: str
    slots: dict[str, Slot]
    halls: tuple[tuple[str, str], ...]  # (singular, plural) words the speaker uses for hallway
    modals: tuple[str, ...]
    floor_style: str
    text_style: str  # clean | lower | ramble (how typed text looks)
    talk: float  # openers, closers, chatter per clause
    fix: float  # self-corrections per turn
    count: float  # "the second left" rather than "pass the first left, take the next"
    partial: float  # stops early: "after that I'm not sure"
    hedge: float
    filler: float
    modal: float
    dest: float  # names the destination
    digits: float  # typed numbers as digits ("the 2nd left", "up to 3")
    spoken: float  # share of utterances that went through speech recognition
    noise: float  # multiplier of the fitted ASR error rates for this speaker's audio

    def pick(self, rng: random.Random, slot: str) -> str:
        """One of the speaker's variants of ``slot``."""
        return self.slots[slot].pick(rng)


def _slot(rng: random.Random, pool: Pool, fold: int, variants: tuple[str, ...] | None) -> Slot:
    options = list(pool.for_fold(fold) if variants is None else pool.shared + variants)
    rng.shuffle(options)
    frac = rng.uniform(0.3, 0.75)
    k = min(len(options), max(2, round(len(options) * frac)))
    chosen = options[:k]
    skew = rng.uniform(0.3, 1.3)
    cum, total = [], 0.0
    for rank in range(k):
        total += 1.0 / (rank + 1) ** skew
        cum.append(total)
    return Slot(tuple(chosen), tuple(cum))


def make_speaker(index: int, phrasings: Mapping[str, tuple[str, ...]] | None = None) -> Speaker:
    """The speaker at ``index`` of :data:`SPEAKER_NAMES` (its style depends only on its name).

    ``phrasings`` (slot → templates, :mod:`phrasings`) replace the fold's rare variants of the
    slots they name."""
    if not 0 <= index < len(SPEAKER_NAMES):
        raise ConfigError(f"speaker index {index} out of range 0..{len(SPEAKER_NAMES) - 1}")
    name = SPEAKER_NAMES[index]
    rng = random.Random(zlib.crc32(f"dialnav-speaker-{name}".encode()))
    fold = index % N_FOLDS
    archetype = sorted(ARCHETYPES)[(index // N_FOLDS + index) % len(ARCHETYPES)]
    ranges = ARCHETYPES[archetype]
    habit = {k: rng.uniform(*v) for k, v in ranges.items()}
    extra = phrasings or {}
    slots = {k: _slot(rng, p, fold, extra.get(k)) for k, p in sorted({**ROUTE, **TALK}.items())}
    halls = tuple(rng.sample(_HALLS, rng.choice((1, 1, 2, 3))))
    modals = tuple(rng.sample(_MODALS, rng.randint(1, 4)))
    talk = habit["talk"]
    return Speaker(
        name=name,
        fold=fold,
        archetype=archetype,
        slots=slots,
        halls=halls,
        modals=modals,
        floor_style=rng.choice(FLOOR_STYLES),
        text_style=rng.choice(TEXT_STYLES),
        talk=talk,
        fix=habit["fix"],
        count=habit["count"],
        partial=habit["part"],
        hedge=rng.uniform(0.0, 0.25) * (0.5 + talk),
        filler=rng.uniform(0.0, 0.3) * (0.3 + talk),
        modal=rng.uniform(0.0, 0.5),
        dest=rng.uniform(0.05, 0.5),
        digits=rng.choice((0.0, 0.0, 0.3, 0.8)),
        spoken=rng.uniform(0.35, 0.85),
        noise=rng.uniform(0.3, 1.6),
    )


def make_speakers(
    names: list[str] | None = None, phrasings: Mapping[str, tuple[str, ...]] | None = None
) -> tuple[Speaker, ...]:
    """All speakers, or those named (raises :class:`ConfigError` for an unknown name)."""
    if names is None:
        return tuple(make_speaker(i, phrasings) for i in range(len(SPEAKER_NAMES)))
    out = []
    for name in names:
        if name not in SPEAKER_NAMES:
            raise ConfigError(f"unknown speaker {name!r}; speakers are: {', '.join(SPEAKER_NAMES)}")
        out.append(make_speaker(SPEAKER_NAMES.index(name), phrasings))
    if not out:
        raise ConfigError("no speakers selected; name at least one of: " + ", ".join(SPEAKER_NAMES))
    return tuple(out)
