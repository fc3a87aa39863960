"""The corpus generator: speakers × sample kinds → labelled samples, seeded and deterministic.

Each sample: a speaker (round robin), a kind drawn by :attr:`CorpusConfig.mix`, a destination,
then the kind's builder gives (plan_in, clean text, plan_out); the speaker types it in their style
or says it through the ASR noise channel. A transcript whose normalised wording another fold
already has is made again (a held-out fold must not share exact wording with training folds), and
so, for a few tries, is any exact repeat.
"""

from __future__ import annotations

import random
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field

from dialnav.data.dialogue.augment import FIRST_TURN, Turn
from dialnav.data.dialogue.compose import digitise, repeat_word, style
from dialnav.data.dialogue.followon import LATER_TURN
from dialnav.data.dialogue.names import destination
from dialnav.data.dialogue.noise import AsrChannel, normalize
from dialnav.data.dialogue.phrasings import Phrasings
from dialnav.data.dialogue.realize import Talk
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.speakers import Speaker, make_speakers
from dialnav.errors import ConfigError
from dialnav.plan import Plan

__all__ = ["BUILDERS", "DEFAULT_MIX", "GENERATOR_VERSION", "CorpusConfig", "generate"]

GENERATOR_VERSION = "dialogue-v2"
BUILDERS = {**FIRST_TURN, **LATER_TURN}

DEFAULT_MIX: dict[str, float] = {
    "generated": 0.46,  # first turns as speakers know the route
    "augmented:empty": 0.08,
    "augmented:need-first": 0.1,
    "augmented:need-last": 0.07,
    "augmented:need-elevator": 0.04,
    "follow-on": 0.22,  # later turns answering a follow-up question
    "correction": 0.03,
}
_UNKNOWN = Plan.unknown()
_RETRIES = 8  # remakes of a transcript whose wording another fold has


@dataclass(frozen=True, slots=True)
class CorpusConfig:
    """What to generate. Defaults make the full corpus (60,000 samples, 50 speakers)."""

    samples: int = 60_000
    seed: int = 0
    speakers: tuple[str, ...] | None = None  # None: all of SPEAKER_NAMES
    noise: bool = True  # spoken samples go through the ASR channel (False: typed style only)
    remake_repeats: bool = True  # remake transcripts whose wording another fold already has
    mix: dict[str, float] = field(default_factory=lambda: dict(DEFAULT_MIX))
    phrasings: Phrasings = ()  # hand-written variants replacing the rare ones (:mod:`phrasings`)

    def __post_init__(self) -> None:
        if self.samples < 1:
            raise ConfigError(f"samples must be at least 1, got {self.samples}")
        unknown = sorted(set(self.mix) - set(BUILDERS))
        if unknown:
            raise ConfigError(f"unknown sample kind(s) {unknown}; kinds are: {sorted(BUILDERS)}")
        if any(w < 0 for w in self.mix.values()) or sum(self.mix.values()) <= 0:
            raise ConfigError(f"mix weights must be >= 0 and not all zero, got {self.mix}")

    def speaker_styles(self) -> tuple[Speaker, ...]:
        """The speakers this corpus draws from, with its phrasings (:class:`ConfigError` for an
        unknown speaker name)."""
        names = list(self.speakers) if self.speakers is not None else None
        return make_speakers(names, dict(self.phrasings))


@dataclass(slots=True)
class GenerationLog:
    """What happened while generating (remakes for repeated wording), for the report."""

    remade: int = 0
    kept_repeats: int = 0
    kinds: Counter[str] = field(default_factory=Counter)


def generate(
    config: CorpusConfig,
    channel: AsrChannel | None = None,
    log: GenerationLog | None = None,
) -> Iterator[Sample]:
    """Yield ``config.samples`` samples; the same config yields the same samples in order."""
    speakers = config.speaker_styles()
    channel = channel if channel is not None else AsrChannel.load()
    log = log if log is not None else GenerationLog()
    rng = random.Random(f"dialnav-corpus-{config.seed}")
    kinds = [k for k in sorted(config.mix) if config.mix[k] > 0]
    cum, total = [], 0.0
    for k in kinds:
        total += config.mix[k]
        cum.append(total)
    seen: dict[str, int] = {}  # normalised transcript → fold of its first sample
    for i in range(config.samples):
        spk = speakers[i % len(speakers)]
        x = rng.random() * total
        kind = next(k for k, c in zip(kinds, cum, strict=True) if x < c)
        log.kinds[kind] += 1
        for attempt in range(_RETRIES + 1):
            turn = BUILDERS[kind](Talk(spk, rng, destination(rng)))
            text, key = _surface(turn, spk, rng, channel if config.noise else None)
            other = seen.get(key)
            if other is None or not config.remake_repeats:
                seen.setdefault(key, spk.fold)
                break
            if other == spk.fold and attempt >= 2:
                log.kept_repeats += 1
                break
            if attempt == _RETRIES:
                log.kept_repeats += 1
            else:
                log.remade += 1
        plan_in, _, plan_out, source = turn
        yield Sample.make(
            f"{GENERATOR_VERSION}-s{config.seed}-{i:06d}",
            spk.name,
            spk.fold,
            _UNKNOWN if plan_in == _UNKNOWN.tokens else Plan(plan_in),
            text,
            Plan(plan_out),
            source,
        )


def _surface(
    turn: Turn, spk: Speaker, rng: random.Random, channel: AsrChannel | None
) -> tuple[str, str]:
    """The transcript as it reaches the parser (ASR output or the speaker's typing), normalised."""
    if channel is not None and rng.random() < spk.spoken:
        said = repeat_word(turn[1], rng) if rng.random() < spk.filler else turn[1]
        heard = channel.apply(said, rng, spk.noise)
        return heard, heard  # ASR output is already normalised
    typed = style(turn[1], spk.text_style)
    if spk.digits and rng.random() < spk.digits:
        typed = digitise(typed)
    return typed, normalize(typed)
