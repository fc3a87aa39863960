"""``dialnav data dialogue``: generate the dialogue corpus (shards, manifest, statistics report)."""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

from dialnav.cli.registry import Runner, command
from dialnav.data.dialogue.asr_collect import CollectConfig
from dialnav.data.dialogue.corpus import build_corpus
from dialnav.data.dialogue.generate import CorpusConfig
from dialnav.data.dialogue.phrasings import load_phrasings
from dialnav.data.dialogue.sample import Sample
from dialnav.data.dialogue.shards import prepare_dir
from dialnav.data.dialogue.speakers import SPEAKER_NAMES
from dialnav.errors import ConfigError

DESCRIPTION = f"""\
Generate the dialogue corpus: (current plan, transcript) → (updated plan, follow-up question)
samples from {len(SPEAKER_NAMES)} speaker styles in 5 folds, with the paper's augmentation,
follow-on turns and ASR noise, as JSONL shards with a manifest and a statistics report
(stats.md and stats.json).
The same seed gives byte-identical files.

examples:
  dialnav data dialogue --out data/dialogue
  dialnav data dialogue --out /tmp/small --samples 2000 --seed 7 --force
  dialnav data dialogue --out /tmp/two --speakers ada bea --samples 500
  dialnav data dialogue --out /tmp/new-phrasing --samples 12000 --seed 20 \
      --phrasings eval_sets/phrasings-v1.json --phrasings-set i
"""


@command("data", "dialogue", help="generate the dialogue corpus", description=DESCRIPTION)
def _setup(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--out", required=True, type=Path, help="output folder")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument(
        "--samples", type=int, default=60_000, help="generated samples (default 60000)"
    )
    parser.add_argument("--speakers", nargs="+", metavar="NAME", help="only these speakers")
    parser.add_argument("--no-noise", action="store_true", help="typed text only (no ASR channel)")
    parser.add_argument("--force", action="store_true", help="overwrite a non-empty output folder")
    parser.add_argument(
        "--phrasings",
        type=Path,
        metavar="FILE",
        help="hand-written phrasings (JSON) that replace the rare variants of the slots they name",
    )
    parser.add_argument("--phrasings-set", metavar="NAME", help="which set of --phrasings")

    def run(args: argparse.Namespace) -> int:
        if str(args.out).strip() in ("", "."):
            raise ConfigError("--out must name a folder for the corpus, e.g. data/dialogue")
        if (args.phrasings is None) != (args.phrasings_set is None):
            raise ConfigError("--phrasings and --phrasings-set go together")
        phrasings = load_phrasings(args.phrasings, args.phrasings_set) if args.phrasings else ()
        config = CorpusConfig(
            samples=args.samples,
            seed=args.seed,
            speakers=tuple(args.speakers) if args.speakers else None,
            noise=not args.no_noise,
            phrasings=phrasings,
        )
        config.speaker_styles()  # an unknown speaker fails before the bar
        prepare_dir(args.out, force=args.force)
        console = Console(stderr=True)
        columns = (
            TextColumn("[bold]dialogue corpus"),
            BarColumn(),
            MofNCompleteColumn(),
            TimeRemainingColumn(),
        )
        with Progress(*columns, console=console, transient=True) as bar:
            task = bar.add_task("generate", total=config.samples)

            done = [0]

            def tick(_: Sample) -> None:
                done[0] += 1
                if done[0] % 500 == 0:
                    bar.update(task, completed=done[0])

            manifest = build_corpus(config, args.out, force=args.force, on_sample=tick)
        print((args.out / "stats.md").read_text(encoding="utf-8"))
        n, shards = manifest["counts"]["samples"], len(manifest["shards"])
        print(f"wrote {n:,} samples in {shards} shards to {args.out}")
        return 0

    return run


ASR_DESCRIPTION = """\
Measure the ASR noise channel: speak generated utterances with real voices (piper joe, espeak-ng;
clean and with 15/8 dB white noise), recognise them with Whisper base as dialnav hears (with its
directions prompt), and fit substitution, deletion and insertion rates by word alignment on the
pairs of folds 0-3 (fold 4's are its held-out tts-asr shard). Writes asr_pairs.jsonl,
tts_asr.jsonl (the real TTS → ASR samples, a shard of their own in every corpus) and
asr_channel.json. Needs the [speech] extra; downloads nothing.

examples:
  dialnav data dialogue-asr --out src/dialnav/data/dialogue/assets --force
  dialnav data dialogue-asr --out /tmp/asr --utterances 30
"""


@command(
    "data",
    "dialogue-asr",
    help="fit the ASR noise channel on real TTS → ASR pairs",
    description=ASR_DESCRIPTION,
)
def _setup_asr(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--out", required=True, type=Path, help="output folder for the assets")
    parser.add_argument(
        "--utterances", type=int, default=CollectConfig().utterances, help="how many (default 1200)"
    )
    parser.add_argument("--force", action="store_true", help="overwrite existing assets")

    def run(args: argparse.Namespace) -> int:
        from dialnav.data.dialogue.asr_collect import collect, write_assets

        if args.utterances < 1:
            raise ConfigError(f"--utterances must be at least 1, got {args.utterances}")
        if (args.out / "asr_channel.json").exists() and not args.force:
            raise ConfigError(
                f"{args.out} already has asr_channel.json; pass --force to replace it"
            )
        config = CollectConfig(utterances=args.utterances)
        with Progress(
            TextColumn("[bold]TTS → ASR"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
            console=Console(stderr=True), transient=True,
        ) as bar:  # fmt: skip
            task = bar.add_task("speak", total=config.utterances)
            pairs, samples = collect(config, lambda n: bar.update(task, completed=n))
        table = write_assets(args.out, pairs, samples)
        g = table["global"]
        print(
            f"{table['utterances']} utterances, {table['ref_words']} words: WER {table['wer']:.3f} "
            f"(sub {g['sub']:.3f}, del {g['del']:.3f}, ins {g['ins']:.3f}); "
            f"exact {table['exact_utterances']}/{table['utterances']}"
        )
        for name, c in table["conditions"].items():
            print(f"  {name}: {c['utterances']} utterances, WER {c['wer']:.3f}")
        return 0

    return run
