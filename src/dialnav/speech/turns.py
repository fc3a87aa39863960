"""Where a spoken dialogue's audio comes from and goes to, one turn at a time.

A person's turn comes from a :class:`TurnSource` (the microphone, or a folder of WAV files, one
per turn) as the audio of their utterance, or None for silence (nothing said within the 5 s
timeout). The robot's turn goes to a :class:`TurnSink` (the speaker, or a folder of WAV files).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, runtime_checkable

from dialnav.errors import SpeechError
from dialnav.speech.audio import Audio, read_wav, write_wav
from dialnav.speech.protocols import ASR, TTS
from dialnav.speech.vad import VadConfig, cut_utterance

__all__ = [
    "TurnSink",
    "TurnSource",
    "WavDirSink",
    "WavDirSource",
    "hear",
    "say",
    "turn_files",
]

_TURN_NUMBER = re.compile(r"(\d+)\.wav$", re.IGNORECASE)


@runtime_checkable
class TurnSource(Protocol):
    """The person's side: each call is one turn."""

    def listen(self) -> Audio | None:
        """The next utterance, or None when the person stayed silent for the timeout."""
        ...


@runtime_checkable
class TurnSink(Protocol):
    """The robot's side: plays or stores what the robot says."""

    def play(self, audio: Audio) -> None:
        """Deliver one robot utterance."""
        ...


def turn_files(folder: Path) -> dict[int, Path]:
    """The WAV files of ``folder`` by turn number: the digits before ``.wav`` (``turn_03.wav``)."""
    if not folder.is_dir():
        raise SpeechError(f"{folder}: no such folder of turn WAV files")
    found: dict[int, Path] = {}
    for path in sorted(folder.iterdir()):
        match = _TURN_NUMBER.search(path.name)
        if match is None or not path.is_file():
            continue
        number = int(match.group(1))
        if number in found:
            raise SpeechError(f"{path} and {found[number]} are both turn {number}")
        found[number] = path
    if not found:
        raise SpeechError(f"{folder}: no turn WAV files (expected names like turn_01.wav)")
    return found


@dataclass
class WavDirSource:
    """Turns read from ``folder``: turn N is the file numbered N (1, 2, …).

    A missing number, an empty file (0 bytes or 0 samples) or a file without speech in its first
    ``silence_timeout_s`` is a silent turn; after the last file every turn is silent and
    :attr:`exhausted` is True. A corrupt file raises :class:`SpeechError` naming it.
    """

    folder: Path
    config: VadConfig = field(default_factory=VadConfig)
    turn: int = 0  # turns listened to so far

    def __post_init__(self) -> None:
        self._files = turn_files(self.folder)

    @property
    def exhausted(self) -> bool:
        """Whether every file has been listened to."""
        return self.turn >= max(self._files)

    def listen(self) -> Audio | None:
        """The next turn's speech (cut out by voice-activity detection), or None for silence."""
        self.turn += 1
        path = self._files.get(self.turn)
        if path is None or path.stat().st_size == 0:  # no file, or a recorder that wrote nothing
            return None
        return cut_utterance(read_wav(path), self.config, whole_turn=True)


@dataclass
class WavDirSink:
    """Robot utterances written to ``folder`` as ``robot_01.wav``, ``robot_02.wav``, …"""

    folder: Path
    written: list[Path] = field(default_factory=list)

    def play(self, audio: Audio) -> None:
        """Write the next robot utterance (atomically)."""
        self.written.append(
            write_wav(self.folder / f"robot_{len(self.written) + 1:02d}.wav", audio)
        )


def hear(source: TurnSource, asr: ASR) -> str | None:
    """The person's next turn as text: None for silence (no recogniser call), else the words.

    Speech the recogniser makes nothing of gives "" (the dialogue's "nothing understood").
    """
    audio = source.listen()
    if audio is None:
        return None
    return asr.transcribe(audio).text


def say(sink: TurnSink, tts: TTS, text: str) -> Audio:
    """Speak ``text`` through ``sink``; returns the audio."""
    audio = tts.synthesize(text)
    sink.play(audio)
    return audio
