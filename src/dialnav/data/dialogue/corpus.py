"""Build a corpus folder: generated shards, the real TTS → ASR shard, stats, manifest last."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Iterator
from dataclasses import asdict
from importlib import resources
from pathlib import Path
from typing import Any

from dialnav.data.dialogue.generate import GENERATOR_VERSION, CorpusConfig, GenerationLog, generate
from dialnav.data.dialogue.noise import AsrChannel
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import MANIFEST, prepare_dir, write_atomic, write_shards
from dialnav.data.dialogue.stats import corpus_stats, speaker_stats, stats_markdown
from dialnav.errors import DataError

__all__ = ["SHARD_SIZE", "TTS_ASR_SHARD", "build_corpus", "tts_asr_samples"]

SHARD_SIZE = 10_000
TTS_ASR_SHARD = "tts-asr"


def tts_asr_samples(speakers: set[str] | None = None) -> list[Sample]:
    """The shipped real TTS → ASR samples (``assets/tts_asr.jsonl``), of ``speakers`` only."""
    ref = resources.files("dialnav.data.dialogue") / "assets" / "tts_asr.jsonl"
    try:
        raw = ref.read_text(encoding="utf-8")
    except FileNotFoundError:
        return []
    out = []
    for n, row in enumerate(raw.splitlines(), 1):
        try:
            sample = Sample.from_json(json.loads(row))
        except (json.JSONDecodeError, DataError) as err:
            raise DataError(f"shipped tts_asr.jsonl line {n} is bad: {err}") from err
        if speakers is None or sample.speaker in speakers:
            out.append(sample)
    return out


def build_corpus(
    config: CorpusConfig,
    out: Path,
    *,
    force: bool = False,
    on_sample: Callable[[Sample], None] | None = None,
) -> dict[str, Any]:
    """Generate ``config`` into ``out``; returns the manifest (also written, last)."""
    prepare_dir(out, force=force)
    speakers = config.speaker_styles()
    channel = AsrChannel.load()
    log = GenerationLog()
    samples: list[Sample] = []

    def keep(sample: Sample) -> None:
        samples.append(sample)
        if on_sample is not None:
            on_sample(sample)

    stream: Iterator[Sample] = generate(config, channel, log)
    shards = write_shards(
        out, stream, prefix=GENERATOR_VERSION, shard_size=SHARD_SIZE, on_sample=keep
    )
    real = tts_asr_samples({s.name for s in speakers})
    if real:
        shards += write_shards(out, real, prefix=TTS_ASR_SHARD, shard_size=0)
        samples.extend(real)
    stats = corpus_stats(samples)
    stats["generation"] = {"remade": log.remade, "kept": log.kept_repeats}
    stats["speaker_styles"] = speaker_stats(speakers)
    write_atomic(out / "stats.json", (json.dumps(stats, indent=2) + "\n").encode())
    write_atomic(out / "stats.md", stats_markdown(stats).encode())
    manifest = {
        "generator": GENERATOR_VERSION,
        "config": {**asdict(config), "speakers": [s.name for s in speakers]},
        "seed": config.seed,
        "counts": {
            "samples": len(samples),
            "generated": len(samples) - len(real),
            TTS_ASR_SHARD: len(real),
            "categories": {c: v["after"] for c, v in stats["categories"].items()},
        },
        "speakers": [{"name": s.name, "fold": s.fold, "archetype": s.archetype} for s in speakers],
        "asr_channel": {
            "source": channel.meta.get("source", "fitted"),
            "sha256": hashlib.sha256(json.dumps(channel.meta, sort_keys=True).encode()).hexdigest(),
        },
        "shards": shards,
    }
    write_atomic(out / MANIFEST, (json.dumps(manifest, indent=2) + "\n").encode())
    return manifest
