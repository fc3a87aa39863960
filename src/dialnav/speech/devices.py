"""Microphone and speaker through ``sounddevice`` (PortAudio), when the machine has them.

Opening either checks the device first and raises :class:`SpeechError` with what to do instead
(``--audio-in DIR`` / ``--audio-out DIR`` read and write WAV files), never a PortAudio traceback.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

import numpy as np

from dialnav._optional import require
from dialnav.errors import SpeechError
from dialnav.speech.audio import ASR_SAMPLE_RATE, Audio
from dialnav.speech.vad import Endpointer, Event, VadConfig, frame_energy_db

__all__ = ["Microphone", "Speaker", "audio_device", "sounddevice_module"]

_WAV_HINT = {"input": "--audio-in DIR, or a WAV file", "output": "--audio-out DIR, --out FILE"}
_CALIBRATION_MS = 300.0  # first stretch of a turn used to measure the room's noise floor


def sounddevice_module() -> ModuleType:
    """The ``sounddevice`` module, or a :class:`SpeechError` saying what is missing."""
    try:
        return require("sounddevice", "speech")
    except OSError as err:  # the wheel is there but the PortAudio C library is not
        raise SpeechError(
            f"{err}; install it with: apt-get install libportaudio2 (or use WAV files)"
        ) from err


def audio_device(kind: str, device: int | str | None = None) -> dict[str, Any]:
    """PortAudio's description of the ``kind`` ("input" or "output") device to use."""
    sd = sounddevice_module()
    try:
        info = sd.query_devices(device, kind=kind)
    except (ValueError, sd.PortAudioError) as err:
        which = "default" if device is None else repr(device)
        raise SpeechError(
            f"no audio {kind} device ({which}: {err}); use WAV files instead ({_WAV_HINT[kind]})"
        ) from err
    return dict(info)


@dataclass(frozen=True, slots=True)
class Speaker:
    """Plays audio on an output device (``None``: the system default)."""

    device: int | str | None = None

    def play(self, audio: Audio) -> None:
        """Play ``audio`` and return when it has finished."""
        sd = sounddevice_module()
        audio_device("output", self.device)
        try:
            sd.play(audio.samples, audio.sample_rate, device=self.device, blocking=True)
        except sd.PortAudioError as err:
            raise SpeechError(f"cannot play audio: {err}") from err


@dataclass(frozen=True, slots=True)
class Microphone:
    """Records one utterance at a time from an input device, ended by voice activity."""

    device: int | str | None = None
    config: VadConfig = field(default_factory=VadConfig)
    sample_rate: int = ASR_SAMPLE_RATE

    def listen(self) -> Audio | None:
        """The next utterance, or None when nobody spoke within the silence timeout.

        The first 300 ms calibrate the noise floor (and count towards the timeout).
        """
        sd = sounddevice_module()
        audio_device("input", self.device)
        cfg = self.config
        hop = cfg.frame_length(self.sample_rate)
        calibration = cfg.frames(_CALIBRATION_MS)
        frames: list[np.ndarray] = []  # every frame of this turn; at most timeout + max length
        endpointer: Endpointer | None = None
        try:
            with sd.InputStream(
                samplerate=self.sample_rate,
                channels=1,
                dtype="float32",
                blocksize=hop,
                device=self.device,
            ) as stream:
                while True:
                    block, _overflowed = stream.read(hop)
                    frames.append(np.asarray(block, dtype=np.float32).reshape(-1))
                    if endpointer is None:
                        if len(frames) >= calibration:  # calibrated: start listening
                            energies = frame_energy_db(np.concatenate(frames), hop)
                            floor = float(np.median(energies))
                            endpointer = Endpointer(cfg, floor, elapsed_frames=len(frames))
                        continue
                    event = endpointer.push(float(frame_energy_db(frames[-1], hop)[0]))
                    if event is Event.TIMEOUT:
                        return None
                    if event is Event.END:
                        start, end = endpointer.start_frame, endpointer.end_frame
                        return Audio(np.concatenate(frames[start:end]), self.sample_rate)
        except sd.PortAudioError as err:
            raise SpeechError(f"cannot record from the microphone: {err}") from err
