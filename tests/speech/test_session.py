"""Spoken dialogues: the dialogue rules hold with audio turns exactly as with text."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.dialogue import DialogueManager, EndReason, RuleParser, Turn
from dialnav.speech import (
    ASR,
    TTS,
    Audio,
    SpeechChannel,
    SpokenDialogue,
    Transcript,
    WavDirSink,
    WavDirSource,
    write_wav,
)

RATE = 16_000


class ScriptedASR:
    """Says the scripted lines in order, one per call, and counts the calls."""

    name = "scripted"

    def __init__(self, lines: list[str]) -> None:
        self.lines = list(lines)
        self.calls = 0

    def transcribe(self, audio: Audio) -> Transcript:
        self.calls += 1
        return Transcript(self.lines.pop(0), 1.0)


class BeepTTS:
    name = "beep"

    def synthesize(self, text: str) -> Audio:
        return Audio(np.full(len(text) * 10, 0.1, np.float32), RATE)


def _speech(path: Path) -> None:
    t = np.arange(2 * RATE) / RATE
    voiced = 0.3 * np.sin(2 * np.pi * 200 * t) * ((t % 0.25) < 0.2)
    write_wav(path, Audio(np.concatenate([np.zeros(RATE // 2), voiced, np.zeros(RATE)]), RATE))


def _text_turns(replies: list[str | None]) -> list[Turn]:
    manager = DialogueManager(RuleParser(), "room 210")
    manager.opening()
    for reply in replies:
        if manager.done:
            break
        manager.reply(reply)
    return manager.turns


def _audio_turns(folder: Path, lines: list[str]) -> tuple[list[Turn], ScriptedASR, list[tuple]]:
    manager = DialogueManager(RuleParser(), "room 210")
    asr, said = ScriptedASR(lines), []
    sink = WavDirSink(folder / "robot")
    SpokenDialogue(WavDirSource(folder), asr, BeepTTS(), sink, lambda *x: said.append(x)).run(
        manager
    )
    assert len(sink.written) == 1 + len(manager.turns)  # the opening, then one line per turn
    return manager.turns, asr, said


@pytest.mark.parametrize("silence", ["missing", "ten-minutes", "empty"])
def test_silence_then_complete_matches_text_mode(tmp_path: Path, silence: str) -> None:
    first, last = "go straight and turn left at the end of the hall", "it's on your right"
    _speech(tmp_path / "turn_01.wav")
    if silence == "ten-minutes":
        write_wav(tmp_path / "turn_02.wav", Audio.silence(600.0, RATE))
    elif silence == "empty":
        (tmp_path / "turn_02.wav").write_bytes(b"")  # a recorder that wrote nothing
    _speech(tmp_path / "turn_03.wav")
    turns, asr, said = _audio_turns(tmp_path, [first, last])
    assert turns == _text_turns([first, None, last])
    assert asr.calls == 2  # silent turns never reach the recogniser
    assert turns[1].say.startswith("I didn't hear anything.")
    assert turns[-1].reason is EndReason.COMPLETE
    assert str(turns[-1].plan) == "[forward, end, left, goal-R]"
    assert said[0] == ("robot", "How do I get to room 210?")
    assert said[3] == ("person", None)


def test_two_turns_without_change_end_the_dialogue(tmp_path: Path) -> None:
    _speech(tmp_path / "turn_01.wav")
    _speech(tmp_path / "turn_02.wav")
    _speech(tmp_path / "turn_03.wav")
    lines = ["go straight", "what a lovely day", "I am not sure"]
    turns, asr, _ = _audio_turns(tmp_path, lines)
    assert turns == _text_turns(list(lines))
    assert turns[-1].reason is EndReason.STALLED
    assert asr.calls == 3


def test_files_running_out_is_silence_until_the_dialogue_ends(tmp_path: Path) -> None:
    _speech(tmp_path / "turn_01.wav")
    turns, _, _ = _audio_turns(tmp_path, ["go straight"])
    assert turns == _text_turns(["go straight", None, None])
    assert turns[-1].reason is EndReason.STALLED


def test_real_voice_and_recogniser_fill_the_plan(piper: TTS, whisper: ASR, tmp_path: Path) -> None:
    write_wav(tmp_path / "turn_01.wav", piper.synthesize("Turn left at the end of the hall."))
    manager = DialogueManager(RuleParser(), "room 210")
    SpokenDialogue(WavDirSource(tmp_path), whisper).run(manager)
    assert manager.turns[0].heard == "turn left at the end of the hall"
    assert str(manager.turns[0].plan) == "[?, end, left, ?]"


def test_talk_cli_audio_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["talk", "--audio-out", str(tmp_path)]) == 2
    assert "needs an audio input too" in capsys.readouterr().err
    assert main(["talk", "--audio-in", str(tmp_path / "none")]) == 2
    assert "no such folder" in capsys.readouterr().err


def test_speech_channel_speaks_and_recognises() -> None:
    heard: list[int] = []

    class LengthASR:
        name = "length"

        def transcribe(self, audio: Audio) -> Transcript:
            heard.append(len(audio))
            return Transcript("go straight", 0.9)

    channel = SpeechChannel(BeepTTS(), LengthASR(), snr_db=20.0)
    assert channel("go straight") == "go straight"
    assert heard == [len("go straight") * 10]
    assert channel(None) is None
    assert channel("   ") is None
    assert len(heard) == 1  # silence is never spoken nor recognised


def test_speech_channel_with_real_engines(piper: TTS, whisper: ASR) -> None:
    # Beam 5 with the directions prompt ("it is on your right") writes the contraction out.
    assert SpeechChannel(piper, whisper)("It's on your left.") in {
        "it's on your left",
        "it is on your left",
    }
