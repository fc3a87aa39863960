"""The speech commands: say, transcribe, speech-lm (real engines when installed)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dialnav.cli.main import main
from dialnav.speech import Audio, read_wav, write_wav

from .conftest import needs_espeak, needs_sphinx


def test_transcribe_silence_never_loads_a_recogniser(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    wav = write_wav(tmp_path / "quiet.wav", Audio.silence(8.0))
    assert main(["transcribe", str(wav), "--json", "--model-cache", str(tmp_path / "none")]) == 0
    assert json.loads(capsys.readouterr().out) == {
        "silence": True,
        "text": None,
        "engine": "whisper",
    }
    assert not (tmp_path / "none").exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["transcribe", "{dir}/bad.wav"], "not a PCM WAV file"),
        (["transcribe", "{dir}/missing.wav"], "no such WAV file"),
        (["say", "  ", "--out", "{dir}/x.wav"], "nothing to say"),
    ],
)
def test_errors_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str
) -> None:
    (tmp_path / "bad.wav").write_bytes(b"RIFF\x00\x00\x00\x00WAVEjunk")
    assert main([a.format(dir=tmp_path) for a in args]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert len(err.strip().splitlines()) == 1


def test_transcribe_wants_a_file_or_the_mic(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["transcribe", "--mic", "x.wav"])
    assert exit_info.value.code == 2
    assert "not both" in capsys.readouterr().err


@needs_espeak
@needs_sphinx
def test_say_then_transcribe(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "turn.wav"
    assert main(["say", "go straight", "--voice", "espeak", "--out", str(out)]) == 0
    assert read_wav(out).sample_rate == 22_050
    assert main(["transcribe", str(out), "--engine", "pocketsphinx", "--json"]) == 0
    info = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert info["silence"] is False
    assert info["engine"] == "pocketsphinx"
    assert 0.0 <= info["speech_s"][0] < info["speech_s"][1] <= 2.0


@needs_sphinx
def test_speech_lm_builds_an_arpa_file(tmp_path: Path) -> None:
    out = tmp_path / "lm" / "nav.arpa"
    assert main(["speech-lm", "--out", str(out), "-n", "200"]) == 0
    text = out.read_text()
    assert text.count("\\data\\") == 1
    assert " left" in text


@pytest.mark.parametrize("denoised", [True, False])
def test_denoise_flag_sets_the_whisper_config(denoised: bool) -> None:
    from dialnav.cli.speech import build_asr
    from dialnav.speech import WhisperASR

    asr = build_asr("whisper", None, denoise=denoised)
    assert isinstance(asr, WhisperASR)
    assert (asr.config.denoise is not None) == denoised
    assert asr.name == ("whisper+prompt" if denoised else "whisper+prompt+raw")


def test_denoise_is_a_flag_of_transcribe_talk_and_eval_speech() -> None:
    from dialnav.cli.main import build_parser

    for argv in (["transcribe", "x.wav"], ["talk"], ["eval", "speech", "--out", "o"]):
        assert build_parser().parse_args([*argv, "--no-denoise"]).denoise is False
        assert build_parser().parse_args(argv).denoise is True
