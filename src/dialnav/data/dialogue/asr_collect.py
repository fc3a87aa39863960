"""Real TTS → ASR pairs: generated utterances spoken by real voices, recognised, fitted.

Voices: piper (en_US joe) and espeak-ng, through :mod:`dialnav.speech`; recogniser: Whisper base
as shipped (faster-whisper, CPU int8, denoiser, greedy and beam 5 where greedy is unsure). A
third of the audio is clean, the rest has white noise added at
15 dB and 8 dB SNR (a quiet and a busy hallway), because people are not studio recordings.
Nothing is downloaded: the voice and the model come from installed wheels (``[speech]`` extra).

The channel is fitted on the pairs of folds 0-3 only: fold 4's pairs are its held-out ``tts-asr``
shard, so no word confusion heard there reaches the corpus the shipped parser trains on.

Regenerate the shipped assets (35 minutes on 2 CPU cores)::

    dialnav data dialogue-asr --out src/dialnav/data/dialogue/assets --force
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.data.dialogue.asr_fit import fit_channel
from dialnav.data.dialogue.generate import CorpusConfig, generate
from dialnav.data.dialogue.pools import HELD_OUT_FOLD
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import write_atomic
from dialnav.errors import DataError

__all__ = ["CollectConfig", "collect", "write_assets"]

CONDITIONS: tuple[tuple[str, float | None], ...] = (
    ("piper", None),
    ("espeak", 15.0),
    ("piper", 8.0),
    ("espeak", None),
    ("piper", 15.0),
    ("espeak", 8.0),
)


@dataclass(frozen=True, slots=True)
class CollectConfig:
    """How many utterances to speak and recognise, drawn from which seed's corpus."""

    utterances: int = 1200  # 240 per fold: one sample is 0.4 points of a fold's shard
    seed: int = 1000  # not the default corpus seed: these sentences are new
    max_chars: int = 220  # long utterances take long to speak and say little more


def _utterances(config: CollectConfig) -> list[Sample]:
    """Typed (noise-free) samples, spread over speakers and kinds, short enough to speak."""
    pool = generate(CorpusConfig(samples=config.utterances * 4, seed=config.seed, noise=False))
    chosen = [s for s in pool if len(s.text) <= config.max_chars]
    return chosen[: config.utterances]


def collect(
    config: CollectConfig, on_pair: Callable[[int], None] | None = None
) -> tuple[list[dict[str, Any]], list[Sample]]:
    """Speak and recognise; returns (pairs with ``ref``/``hyp``/voice/SNR, ``tts-asr`` samples)."""
    speech = require("dialnav.speech", "speech")
    voices = {name: speech.make_tts(name) for name in ("piper", "espeak")}
    asr = speech.make_asr("whisper")
    rng = np.random.default_rng(config.seed)
    pairs: list[dict[str, Any]] = []
    samples: list[Sample] = []
    for n, sample in enumerate(_utterances(config)):
        voice, snr = CONDITIONS[n % len(CONDITIONS)]
        audio = voices[voice].synthesize(sample.text)
        if snr is not None:
            audio = speech.add_white_noise(audio, snr, rng)
        heard = asr.transcribe(audio)
        pairs.append(
            {
                "id": sample.id,
                "voice": voice,
                "snr_db": snr,
                "ref": sample.text,
                "hyp": heard.text,
                "raw": heard.raw,
            }
        )
        samples.append(
            Sample.make(
                f"tts-asr-{sample.id}",
                sample.speaker,
                sample.fold,
                sample.plan_in,
                heard.text,
                sample.plan_out,
                "tts-asr",
            )
        )
        if on_pair is not None:
            on_pair(n + 1)
    if not pairs:
        raise DataError("no utterances were collected")
    return pairs, samples


def write_assets(out: Path, pairs: list[dict[str, Any]], samples: list[Sample]) -> dict[str, Any]:
    """Write ``asr_pairs.jsonl``, ``tts_asr.jsonl`` and ``asr_channel.json``, fitted on the pairs
    of every fold but the held-out one (:class:`DataError` if none is left)."""
    fitted = [p for p, s in zip(pairs, samples, strict=True) if s.fold != HELD_OUT_FOLD]
    if not fitted:
        raise DataError(f"every pair is of held-out fold {HELD_OUT_FOLD}: nothing to fit on")
    conditions: dict[str, dict[str, Any]] = {}
    for voice, snr in sorted(set(CONDITIONS), key=str):
        sub = [(p["ref"], p["hyp"]) for p in fitted if p["voice"] == voice and p["snr_db"] == snr]
        if sub:
            fit = fit_channel(sub)
            key = f"{voice}@{'clean' if snr is None else f'{snr:g}dB'}"
            conditions[key] = {"utterances": fit["utterances"], "wer": fit["wer"]}
    table = fit_channel(
        [(p["ref"], p["hyp"]) for p in fitted],
        meta={
            "source": "tts-asr fit: piper en_US-joe-medium + espeak-ng en-us, Whisper base int8",
            "fitted_on": (
                f"the pairs of folds other than {HELD_OUT_FOLD} ({len(fitted)} of {len(pairs)})"
            ),
            "conditions": conditions,
        },
    )

    def jsonl(rows: list[dict[str, Any]]) -> bytes:
        return "".join(json.dumps(r, ensure_ascii=False) + "\n" for r in rows).encode()

    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "asr_pairs.jsonl", jsonl(pairs))
    write_atomic(out / "tts_asr.jsonl", jsonl([s.to_json() for s in samples]))
    write_atomic(out / "asr_channel.json", (json.dumps(table, indent=1) + "\n").encode())
    return table
