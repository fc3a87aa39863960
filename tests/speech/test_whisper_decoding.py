"""WhisperASR decoding: greedy first, beam search where greedy is unsure (on a fake model)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest

from dialnav.errors import ConfigError
from dialnav.speech import Audio, WhisperASR, WhisperConfig


@dataclass
class _Segment:
    text: str
    avg_logprob: float
    no_speech_prob: float = 0.0


@dataclass
class _FakeWhisper:
    """Greedy hears ``greedy`` at probability ``sure``; a beam hears ``beam`` at 0.9."""

    greedy: str
    sure: float
    beam: str = "turn left"
    beams: list[int] = field(default_factory=list)

    def transcribe(self, samples: Any, *, beam_size: int, **_: Any) -> tuple[list[_Segment], None]:
        self.beams.append(beam_size)
        if beam_size == 1:
            return [_Segment(self.greedy, math.log(self.sure))], None
        return [_Segment(self.beam, math.log(0.9))], None


def _asr(fake: _FakeWhisper, **config: Any) -> WhisperASR:
    asr = WhisperASR(WhisperConfig(speech_gate=False, **config))
    asr.load = lambda: fake  # type: ignore[method-assign]
    return asr


SPEECH = Audio(np.random.default_rng(0).normal(0, 0.1, 16_000).astype(np.float32), 16_000)


def test_a_sure_greedy_transcript_is_kept_without_a_beam_search() -> None:
    fake = _FakeWhisper("turn right", sure=0.95)
    heard = _asr(fake).transcribe(SPEECH)
    assert (heard.text, fake.beams) == ("turn right", [1])
    assert heard.confidence == pytest.approx(0.95)


@pytest.mark.parametrize("greedy", ["turn right", ""])
def test_an_unsure_or_empty_greedy_transcript_is_decoded_again_with_the_beam(greedy: str) -> None:
    fake = _FakeWhisper(greedy, sure=0.6)
    assert _asr(fake).transcribe(SPEECH).text == "turn left"
    assert fake.beams == [1, 5]


def test_without_the_greedy_pass_every_utterance_gets_the_beam() -> None:
    fake = _FakeWhisper("turn right", sure=0.99)
    assert _asr(fake, sure_greedy=None).transcribe(SPEECH).text == "turn left"
    assert fake.beams == [5]
    greedy_only = _FakeWhisper("turn right", sure=0.1)
    assert _asr(greedy_only, beam_size=1).transcribe(SPEECH).text == "turn right"
    assert greedy_only.beams == [1]


@pytest.mark.parametrize("value", [-0.1, 1.5])
def test_a_bad_threshold_is_named(value: float) -> None:
    with pytest.raises(ConfigError, match="sure_greedy"):
        WhisperConfig(sure_greedy=value)
