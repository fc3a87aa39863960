"""``dialnav say``, ``transcribe``, ``eval speech`` and the speech side of ``dialnav talk``."""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

from rich.progress import Progress

from dialnav.cli.common import print_json, read_text_arg
from dialnav.cli.registry import Runner, command
from dialnav.dialogue import PARSERS, default_parser, make_parser
from dialnav.errors import DialnavError
from dialnav.plan import Plan
from dialnav.speech import (
    ASR,
    ASR_ENGINES,
    DEFAULT_ASR,
    DEFAULT_TTS,
    DIRECTIONS_PROMPT,
    TTS_ENGINES,
    Microphone,
    Speaker,
    SphinxConfig,
    SpokenDialogue,
    StepDialogue,
    TurnSink,
    TurnSource,
    VadConfig,
    WavDirSink,
    WavDirSource,
    WhisperConfig,
    audio_device,
    build_language_model,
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
  dialnav eval speech --merge runs/whisper runs/sphinx --out runs/speech   # one report
"""


def add_model_cache(parser: argparse._ActionsContainer) -> None:
    """The ``--model-cache`` flag (where Whisper base is assembled on first use)."""
    parser.add_argument(
        "--model-cache",
        type=Path,
        default=None,
        help="folder for the assembled Whisper model (default: ~/.cache/dialnav)",
    )


def add_sphinx_lm(parser: argparse._ActionsContainer) -> None:
    """``--sphinx-lm`` (directions language model for pocketsphinx), ``--whisper-prompt`` and
    ``--denoise``."""
    parser.add_argument(
        "--whisper-prompt",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="tell Whisper it hears directions, a prompt of direction words (default: on)",
    )
    parser.add_argument(
        "--denoise",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="turn steady background noise down before Whisper hears it (default: on)",
    )
    parser.add_argument(
        "--sphinx-lm",
        type=Path,
        default=None,
        metavar="FILE",
        help="pocketsphinx language model (from dialnav speech-lm; default: general English)",
    )


def build_asr(
    name: str,
    model_cache: Path | None,
    beam_size: int | None = None,
    sphinx_lm: Path | None = None,
    whisper_prompt: bool = True,
    *,
    denoise: bool = True,
) -> ASR:
    """The recogniser ``name`` configured from the CLI flags."""
    if name == "whisper":
        prompt = DIRECTIONS_PROMPT if whisper_prompt else None
        config = WhisperConfig(cache_dir=model_cache, initial_prompt=prompt)
        if not denoise:
            config = dataclasses.replace(config, denoise=None)
        if beam_size is not None:
            config = dataclasses.replace(config, beam_size=beam_size)
        return make_asr(name, config)
    if name == "pocketsphinx":
        return make_asr(name, SphinxConfig(language_model=sphinx_lm))
    return make_asr(name)


def add_talk_audio_args(parser: argparse.ArgumentParser) -> None:
    """The speech flags of ``dialnav talk``: --voice, --audio-in, --audio-out, engines."""
    group = parser.add_argument_group("speech (needs pip install 'dialnav[speech]')")
    group.add_argument(
        "--voice", action="store_true", help="talk out loud: microphone in, speaker out"
    )
    group.add_argument(
        "--audio-in",
        type=Path,
        metavar="DIR",
        help="your turns from DIR/turn_01.wav, turn_02.wav, … (missing or silent file = silence)",
    )
    group.add_argument(
        "--audio-out", type=Path, metavar="DIR", help="write the robot's lines as DIR/robot_NN.wav"
    )
    group.add_argument("--asr", choices=sorted(ASR_ENGINES), default=DEFAULT_ASR)
    group.add_argument("--tts", choices=sorted(TTS_ENGINES), default=DEFAULT_TTS)
    add_model_cache(group)
    add_sphinx_lm(group)


def wants_audio(args: argparse.Namespace) -> bool:
    """Whether ``dialnav talk`` was asked to listen or speak."""
    return bool(args.voice or args.audio_in is not None or args.audio_out is not None)


def talk_with_audio(dialogue: StepDialogue, args: argparse.Namespace, timeout_s: float) -> None:
    """Run ``dialogue`` with the turns and voice chosen by the talk flags; prints the lines."""
    vad = VadConfig(silence_timeout_s=timeout_s)
    source: TurnSource
    if args.audio_in is not None:
        source = WavDirSource(args.audio_in, vad)
    elif args.voice:
        audio_device("input")  # fail before the robot speaks, not after
        source = Microphone(config=vad)
    else:
        raise DialnavError("--audio-out needs an audio input too: --voice or --audio-in DIR")
    sink: TurnSink | None = None
    if args.audio_out is not None:
        sink = WavDirSink(args.audio_out)
    elif args.voice:
        audio_device("output")
        sink = Speaker()

    def show(who: str, text: str | None) -> None:
        print(
            f"{'robot' if who == 'robot' else 'you'}: {text if text is not None else '(silence)'}",
            flush=True,
        )

    session = SpokenDialogue(
        source,
        build_asr(
            args.asr,
            args.model_cache,
            sphinx_lm=args.sphinx_lm,
            whisper_prompt=args.whisper_prompt,
            denoise=args.denoise,
        ),
        tts=make_tts(args.tts) if sink is not None else None,
        sink=sink,
        on_line=show,
    )
    session.run(dialogue)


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
    parser.add_argument(
        "--beam-size",
        type=int,
        default=None,
        help=f"Whisper beam width (default {WhisperConfig().beam_size})",
    )
    parser.add_argument("--no-vad", action="store_true", help="recognise the whole file")
    parser.add_argument("--json", action="store_true", help="print one line of JSON")
    add_model_cache(parser)
    add_sphinx_lm(parser)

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
            asr = build_asr(
                args.engine,
                args.model_cache,
                args.beam_size,
                args.sphinx_lm,
                args.whisper_prompt,
                denoise=args.denoise,
            )
            heard = asr.transcribe(speech)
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


LM_DESCRIPTION = """\
Build a pocketsphinx language model of spoken directions from the dialogue corpus generator
(clean, typed-style turns of every kind: first turns, answers to follow-ups, corrections).
Pass it to pocketsphinx with --sphinx-lm FILE (transcribe, talk, eval speech).

examples:
  dialnav speech-lm --out directions.arpa
  dialnav transcribe turn.wav --engine pocketsphinx --sphinx-lm directions.arpa
"""


@command(
    "speech-lm",
    help="build a directions language model for pocketsphinx",
    description=LM_DESCRIPTION,
)
def _speech_lm(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("--out", type=Path, required=True, help="ARPA file to write")
    parser.add_argument("-n", "--samples", type=int, default=5000, help="corpus turns to use")
    parser.add_argument("--seed", type=int, default=11, help="corpus seed (not an eval seed)")

    def run(args: argparse.Namespace) -> int:
        from dialnav.data.dialogue import CorpusConfig, generate

        if args.samples < 1:
            parser.error(f"-n must be ≥ 1, got {args.samples}")
        config = CorpusConfig(samples=args.samples, seed=args.seed, noise=False)
        arpa = build_language_model(s.text for s in generate(config))
        args.out.parent.mkdir(parents=True, exist_ok=True)
        tmp = args.out.with_name(f".{args.out.name}.tmp")
        tmp.write_text(arpa, encoding="utf-8")
        tmp.replace(args.out)
        print(f"wrote {args.out} ({len(arpa) // 1024} KiB, from {args.samples} corpus turns)")
        return 0

    return run


def _sentences(source: str, n: int, seed: int) -> list[tuple[str, Plan]]:
    """``n`` directions with gold plans: from the plan-language generator or the corpus's."""
    if source == "generated":
        from dialnav.eval.speech import direction_sentences

        return direction_sentences(n, seed)
    from dialnav.data.dialogue import CorpusConfig, generate

    config = CorpusConfig(samples=n, seed=seed, noise=False, mix={"generated": 1.0})
    return [(s.text, s.plan_out) for s in generate(config)]


@command(
    "eval", "speech", help="speech round trip: WER and plan accuracy", description=EVAL_DESCRIPTION
)
def _eval(parser: argparse.ArgumentParser) -> Runner:
    parser.add_argument("-n", "--sentences", type=int, default=200, help="directions to speak")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--source",
        choices=["generated", "corpus"],
        default="generated",
        help="plan-language generator (short, exact) or the dialogue corpus's first turns",
    )
    parser.add_argument(
        "--voice", action="append", choices=sorted(TTS_ENGINES), help="voices (default all)"
    )
    parser.add_argument(
        "--asr", action="append", choices=sorted(ASR_ENGINES), help="recognisers (default all)"
    )
    parser.add_argument("--snr", type=float, action="append", help="noise SNR in dB (default 20)")
    parser.add_argument(
        "--parser",
        default=default_parser(),
        choices=sorted(PARSERS),
        help="plan reader (default: neural where its weights are installed, else rule)",
    )
    parser.add_argument("--out", type=Path, required=True, help="folder for speech_eval.md/json")
    parser.add_argument(
        "--merge",
        type=Path,
        nargs="+",
        metavar="DIR",
        help="instead of running: merge earlier runs' reports (plans re-read with --parser)",
    )
    add_model_cache(parser)
    add_sphinx_lm(parser)

    def run(args: argparse.Namespace) -> int:
        from dialnav.eval.speech import SpeechEvalReport, run_speech_eval

        if args.sentences < 1:
            parser.error(f"-n must be ≥ 1, got {args.sentences}")
        if args.merge:
            return _merge(args.merge, args.out, args.parser)
        sentences = _sentences(args.source, args.sentences, args.seed)
        voices = [make_tts(v) for v in (args.voice or TTS_ENGINES)]
        asrs = [
            build_asr(
                a,
                args.model_cache,
                sphinx_lm=args.sphinx_lm,
                whisper_prompt=args.whisper_prompt,
                denoise=args.denoise,
            )
            for a in (args.asr or ASR_ENGINES)
        ]
        plan_parser = make_parser(args.parser)

        def read_plan(text: str) -> Plan:
            return plan_parser.parse(Plan.unknown(), text).plan

        with Progress() as progress:
            task = progress.add_task("speaking and recognising", total=len(sentences) * len(voices))
            done = [0]

            def step(partial: SpeechEvalReport) -> None:
                progress.advance(task)
                done[0] += 1
                if done[0] % 10 == 0:  # a checkpoint that an interrupted run leaves behind
                    partial.write(args.out)

            report = run_speech_eval(
                sentences,
                voices,
                asrs,
                snrs=args.snr or [20.0],
                read_plan=read_plan,
                parser_name=args.parser,
                source=args.source,
                seed=args.seed,
                on_step=step,
            )
        js, md = report.write(args.out)
        print(report.to_markdown())
        print(f"wrote {md} and {js}")
        return 0

    return run


def _merge(folders: list[Path], out: Path, parser_name: str) -> int:
    from dialnav.eval.speech import SpeechEvalReport, merge_reports, rescore_plans

    reports = []
    for folder in folders:
        path = folder / "speech_eval.json"
        try:
            reports.append(SpeechEvalReport.from_json(json.loads(path.read_text("utf-8"))))
        except (OSError, json.JSONDecodeError) as err:
            raise DialnavError(f"cannot read the report {path}: {err}") from err
    merged = merge_reports(reports)
    plan_parser = make_parser(parser_name)
    merged.parser = parser_name
    rescore_plans(
        merged,
        _sentences(merged.source, merged.sentences, merged.seed),
        lambda text: plan_parser.parse(Plan.unknown(), text).plan,
    )
    js, md = merged.write(out)
    print(merged.to_markdown())
    print(f"wrote {md} and {js}")
    return 0
