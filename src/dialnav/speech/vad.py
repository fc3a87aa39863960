"""Energy-based voice-activity detection: where an utterance starts and ends, and silence.

A frame is speech when its energy is a margin above the noise floor (and above an absolute
floor). An utterance starts after ``min_speech_ms`` of speech frames and ends after
``hangover_ms`` without one; if none starts within ``silence_timeout_s`` the turn is silence
(the dialogue's 5 s rule, SPEC §4). The same :class:`Endpointer` serves a live microphone (frame
by frame) and a WAV file (:func:`find_utterance`), so both follow one rule.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError, require_positive
from dialnav.speech.audio import Audio

__all__ = [
    "Endpointer",
    "Event",
    "Utterance",
    "VadConfig",
    "cut_utterance",
    "find_utterance",
    "frame_energy_db",
]

_SILENT_DB = -100.0  # energy reported for digital silence (dBFS)


@dataclass(frozen=True, slots=True)
class VadConfig:
    """Settings of the endpointer; the defaults suit a close microphone and TTS audio."""

    frame_ms: float = 30.0  # analysis frame length
    threshold_db: float = -45.0  # frames quieter than this (dBFS RMS) are never speech
    margin_db: float = 10.0  # speech is at least this far above the noise floor
    min_speech_ms: float = 90.0  # shorter bursts (clicks, taps) do not start an utterance
    hangover_ms: float = 800.0  # this much silence after speech ends the utterance
    pre_roll_ms: float = 150.0  # kept before the detected start (soft onsets)
    tail_ms: float = 150.0  # kept after the last speech frame (soft endings)
    silence_timeout_s: float = 5.0  # no speech starting within this → a silent turn
    max_utterance_s: float = 30.0  # an utterance is cut here even if speech goes on
    noise_percentile: float = 10.0  # a file's noise floor: this percentile of frame energies

    def __post_init__(self) -> None:
        require_positive(self, ("frame_ms", "min_speech_ms", "hangover_ms", "silence_timeout_s"))
        if self.max_utterance_s <= self.min_speech_ms / 1000:
            raise ConfigError(f"VadConfig.max_utterance_s={self.max_utterance_s} is too short")

    def frames(self, ms: float) -> int:
        """``ms`` milliseconds as a whole number of frames (at least one)."""
        return max(1, round(ms / self.frame_ms))

    def frame_length(self, sample_rate: int) -> int:
        """Samples per frame at ``sample_rate`` Hz."""
        return max(1, round(sample_rate * self.frame_ms / 1000))


class Event(enum.Enum):
    """What one frame told the endpointer."""

    START = "start"  # an utterance began (at ``Endpointer.start_frame``)
    END = "end"  # the utterance ended (at ``Endpointer.end_frame``)
    TIMEOUT = "timeout"  # no speech within the silence timeout


@dataclass(frozen=True, slots=True)
class Utterance:
    """Samples ``start:end`` of the audio hold the utterance; ``cut`` says why it ended."""

    start: int
    end: int
    cut: bool = False  # True when max_utterance_s (or the audio's end) cut it mid-speech


def frame_energy_db(samples: npt.NDArray[np.float32], frame_length: int) -> npt.NDArray[np.float64]:
    """RMS energy in dBFS of each whole frame of ``samples``, shape (N // frame_length,)."""
    n = len(samples) // frame_length
    frames = samples[: n * frame_length].reshape(n, frame_length).astype(np.float64)
    power = np.mean(np.square(frames), axis=1)
    energy: npt.NDArray[np.float64] = np.maximum(
        10.0 * np.log10(np.maximum(power, 1e-30)), _SILENT_DB
    )
    return energy


class Endpointer:
    """Frame-by-frame utterance detector (pure state machine: energies in, events out).

    ``noise_floor_db`` is the starting estimate of the background level; while no one speaks it
    follows the background down at once and up slowly, so a fan switching on is learnt, not
    taken for speech. ``elapsed_frames`` frames of the turn went by before the first push (they
    count towards the silence timeout); frame indices count from the turn's start. Without
    ``timeout`` it waits for speech for ever.
    """

    _FLOOR_RISE = 0.02  # fraction of the gap the floor moves up per non-speech frame

    def __init__(
        self,
        config: VadConfig,
        noise_floor_db: float = _SILENT_DB,
        *,
        timeout: bool = True,
        elapsed_frames: int = 0,
    ) -> None:
        self.config = config
        self.noise_floor_db = noise_floor_db
        self.frame = elapsed_frames  # frames of the turn seen so far (calibration included)
        self.start_frame: int | None = None
        self.end_frame: int | None = None
        self._run = 0  # consecutive speech frames while waiting
        self._quiet = 0  # consecutive non-speech frames while in speech
        self._last_speech = 0
        self._min_speech = config.frames(config.min_speech_ms)
        self._hangover = config.frames(config.hangover_ms)
        self._timeout = config.frames(config.silence_timeout_s * 1000) if timeout else None
        self._max_len = config.frames(config.max_utterance_s * 1000)

    @property
    def in_speech(self) -> bool:
        """Whether an utterance has started and not yet ended."""
        return self.start_frame is not None and self.end_frame is None

    def is_speech(self, energy_db: float) -> bool:
        """Whether a frame of this energy counts as speech now."""
        cfg = self.config
        return energy_db > max(cfg.threshold_db, self.noise_floor_db + cfg.margin_db)

    def push(self, energy_db: float) -> Event | None:
        """Feed one frame's energy; returns the event it caused, if any."""
        index, self.frame = self.frame, self.frame + 1
        if self.end_frame is not None:
            return None
        speech = self.is_speech(energy_db)
        if self.start_frame is None:
            return self._waiting(index, energy_db, speech)
        if speech:
            self._quiet, self._last_speech = 0, index
        else:
            self._quiet += 1
        if self._quiet >= self._hangover or index + 1 - self.start_frame >= self._max_len:
            self.end_frame = min(
                self._last_speech + 1 + self.config.frames(self.config.tail_ms), index + 1
            )
            return Event.END
        return None

    def _waiting(self, index: int, energy_db: float, speech: bool) -> Event | None:
        if speech:
            self._run += 1
            if self._run >= self._min_speech:
                first = index + 1 - self._run
                self.start_frame = max(0, first - self.config.frames(self.config.pre_roll_ms))
                self._last_speech = index
                return Event.START
        else:
            self._run = 0
            floor = self.noise_floor_db
            self.noise_floor_db = min(energy_db, floor + self._FLOOR_RISE * (energy_db - floor))
        if self._timeout is not None and index + 1 >= self._timeout:
            return Event.TIMEOUT
        return None


def _next_utterance(
    energies: npt.NDArray[np.float64], endpointer: Endpointer
) -> tuple[int, int, bool] | None:
    """(start frame, end frame, cut) of the first utterance in ``energies``, or None."""
    for energy in energies:
        event = endpointer.push(float(energy))
        if event is Event.TIMEOUT:
            return None
        if event is Event.END:
            break
    start, end = endpointer.start_frame, endpointer.end_frame
    if start is None:
        return None
    if end is None:  # the audio ran out while speaking
        return start, len(energies), True
    return (
        start,
        end,
        end - start >= endpointer.config.frames(endpointer.config.max_utterance_s * 1000),
    )


def find_utterance(
    audio: Audio, config: VadConfig | None = None, *, whole_turn: bool = False
) -> Utterance | None:
    """The first utterance in ``audio``, or None when no speech starts within the timeout.

    With ``whole_turn`` (a WAV file holding one dialogue turn) the span runs on to the end of
    the last utterance in the file, so a pause longer than the hangover does not lose the rest.
    The noise floor is the ``noise_percentile`` of the file's frame energies, so a steady
    background (fan, 20 dB SNR noise) is not speech. Audio that ends mid-speech ends the
    utterance there (``cut=True``).
    """
    cfg = config or VadConfig()
    hop = cfg.frame_length(audio.sample_rate)
    energies = frame_energy_db(audio.samples, hop)
    if len(energies) == 0:
        return None
    floor = float(np.percentile(energies, cfg.noise_percentile))
    found = _next_utterance(energies, Endpointer(cfg, floor))
    if found is None:
        return None
    start, end, cut = found
    while whole_turn and not cut and end < len(energies):
        more = _next_utterance(energies[end:], Endpointer(cfg, floor, timeout=False))
        if more is None:
            break
        end, cut = end + more[1], more[2]
    return Utterance(start * hop, min(end * hop, len(audio)), cut)


def cut_utterance(
    audio: Audio, config: VadConfig | None = None, *, whole_turn: bool = False
) -> Audio | None:
    """The samples of the first utterance (or whole turn) in ``audio``; None for silence."""
    found = find_utterance(audio, config, whole_turn=whole_turn)
    return None if found is None else audio.slice(found.start, found.end)
