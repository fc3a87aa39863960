"""``dialnav say``, ``dialnav transcribe`` and ``dialnav eval speech``: offline speech."""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.progress import Progress

from dialnav.cli.common import print_json, read_text_arg
from dialnav.cli.registry import Runner, command
from dialnav.speech import (
    ASR,
    ASR_ENGINES,
    DEFAULT_ASR,
    DEFAULT_TTS,
    TTS_ENGINES,
    Microphone,
    Speaker,
    VadConfig,
    WhisperConfig,
    find_utterance,
    make_asr,
    make_tts,
    read_wav,
    write_wav,
)

SAY_DESCRIPTION = """\
Speak TEXT with an offline voice: to the speaker, or into a WAV file with --out.

examples:
  dialnav say "Which way do I go first?" --out question.wav
  dialnav say "Got it. Thanks!" --voice espeak --out done.wav
  echo "turn left at the end of the hall" | dialnav say - --out turn.wav
"""

TRANSCRIBE_DESCRIPTION = """\
Recognise what is said in a WAV file (or, with --mic, one utterance from the microphone).
Voice-activity detection cuts the speech out first; a file with no speech in its first 5 s is
reported as silence and never reaches the recogniser.

examples:
  dialnav transcribe turn.wav
  dialnav transcribe turn.wav --engine pocketsphinx --json
  dialnav transcribe --mic
"""

EVAL_DESCRIPTION = """\
Speech round trip: generated directions spoken by every voice (clean and with white noise),
recognised by every engine; word error rate per engine x voice x condition, and plan accuracy
after recognition vs on the clean text when a parser is available. Writes speech_eval.md/json.

examples:
  dialnav eval speech --out runs/speech
  dialnav eval speech -n 20 --asr whisper --voice piper --out /tmp/speech
"""


def add_model_cache(parser: argparse.ArgumentParser) -> None:
    """The ``--model-cache`` flag (where Whisper base is assembled on first use)."""
    parser.add_argument(
        "--model-cache",
        type=Path,
        default=None,
        help="folder for the assembled Whisper model (default: ~/.cache/dialnav)",
    )


def build_asr(name: str, model_cache: Path | None, beam_size: int = 1) -> ASR:
    """The recogniser ``name`` configured from the CLI flags."""
    if name == "whisper":
        return make_asr(name, WhisperConfig(cache_dir=model_cache, beam_size=beam_size))
    return make_asr(name)


@command(
    "say", help="speak text with an offline voice (speaker or WAV)", description=SAY_DESCRIPTION
)
def _say(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("text", help="what to say, or - for stdin")
    parser.add_argument("--voice", choices=sorted(TTS_ENGINES), default=DEFAULT_TTS)
    parser.add_argument("--out", type=Path, help="write a WAV file instead of playing it")

    def run(args: argparse.Namespace) -> int:
        audio = make_tts(args.voice).synthesize(read_text_arg(args.text, "text to say"))
        if args.out is None:
            Speaker().play(audio)
        else:
            write_wav(args.out, audio)
            print(f"wrote {args.out} ({audio.duration:.2f} s at {audio.sample_rate} Hz)")
        return 0

    return run


@command("transcribe", help="recognise speech in a WAV file", description=TRANSCRIBE_DESCRIPTION)
def _transcribe(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("wav", nargs="?", type=Path, help="a WAV file (any PCM rate)")
    parser.add_argument("--mic", action="store_true", help="listen to the microphone instead")
    parser.add_argument("--engine", choices=sorted(ASR_ENGINES), default=DEFAULT_ASR)
    parser.add_argument("--beam-size", type=int, default=1, help="Whisper beam width")
    parser.add_argument("--no-vad", action="store_true", help="recognise the whole file")
    parser.add_argument("--json", action="store_true", help="print one line of JSON")
    add_model_cache(parser)

    def run(args: argparse.Namespace) -> int:
        if (args.wav is None) == (not args.mic):
            parser.error("give a WAV file or --mic (not both)")
        vad = VadConfig()
        span: tuple[float, float] | None = None
        if args.mic:
            speech = Microphone(config=vad).listen()
        else:
            speech = read_wav(args.wav)
            if not args.no_vad:
                found = find_utterance(speech, vad, whole_turn=True)
                if found is None:
                    speech = None
                else:
                    span = (found.start / speech.sample_rate, found.end / speech.sample_rate)
                    speech = speech.slice(found.start, found.end)
        if speech is None:
            info: dict[str, object] = {"silence": True, "text": None}
        else:
            heard = build_asr(args.engine, args.model_cache, args.beam_size).transcribe(speech)
            info = {
                "silence": False,
                "text": heard.text,
                "raw": heard.raw,
                "confidence": round(heard.confidence, 3),
                "speech_s": span,
            }
        info["engine"] = args.engine
        if args.json:
            print_json(info)
        elif info["silence"]:
            print("(silence: no speech within the first 5 s)")
        else:
            print(f"{info['text']}    (confidence {info['confidence']})")
        return 0

    return run


@command(
    "eval", "speech", help="speech round trip: WER and plan accuracy", description=EVAL_DESCRIPTION
)
def _eval(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("-n", "--sentences", type=int, default=200, help="directions to speak")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--voice",
        action="append",
        choices=sorted(TTS_ENGINES),
        help="voices (repeatable; default all)",
    )
    parser.add_argument(
        "--asr",
        action="append",
        choices=sorted(ASR_ENGINES),
        help="recognisers (repeatable; default all)",
    )
    parser.add_argument("--snr", type=float, action="append", help="noise SNR in dB (default 20)")
    parser.add_argument("--out", type=Path, required=True, help="folder for speech_eval.md/json")
    add_model_cache(parser)

    def run(args: argparse.Namespace) -> int:
        from dialnav.eval.speech import direction_sentences, run_speech_eval

        if args.sentences < 1:
            parser.error(f"-n must be ≥ 1, got {args.sentences}")
        sentences = direction_sentences(args.sentences, args.seed)
        voices = [make_tts(v) for v in (args.voice or TTS_ENGINES)]
        asrs = [build_asr(a, args.model_cache) for a in (args.asr or ASR_ENGINES)]
        with Progress() as progress:
            task = progress.add_task("speaking and recognising", total=len(sentences) * len(voices))
            report = run_speech_eval(
                sentences,
                voices,
                asrs,
                snrs=args.snr or [20.0],
                seed=args.seed,
                on_step=lambda: progress.advance(task),
            )
        js, md = report.write(args.out)
        print(report.to_markdown())
        print(f"wrote {md} and {js}")
        return 0

    return run
