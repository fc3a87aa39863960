"""pocketsphinx recognition (CMU Sphinx, its bundled US English model): the light fallback.

Far less accurate than Whisper on open speech, but small, quick and a different kind of model, so
it is the second opinion and the fallback.
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from dialnav._optional import require
from dialnav.errors import SpeechError
from dialnav.speech.audio import ASR_SAMPLE_RATE, Audio, resample
from dialnav.speech.protocols import Transcript
from dialnav.speech.text import spoken_form

__all__ = ["PocketsphinxASR", "SphinxConfig", "build_language_model"]

_NOT_A_WORD = re.compile(r"^(<.*>|\[.*\]|\+\+.*\+\+)$")  # <s>, <sil>, [NOISE], ++UH++


@dataclass(frozen=True, slots=True)
class SphinxConfig:
    """Settings of the pocketsphinx recogniser (acoustic model: the package's bundled en-us).

    ``language_model`` is an ARPA (or pocketsphinx binary) n-gram file; None means the bundled
    general English model. A model of spoken directions (:func:`build_language_model`, or
    ``dialnav speech-lm``) cuts pocketsphinx's errors on directions several times over.
    """

    language_model: Path | None = None
    # Language-model weight (pocketsphinx -lw); higher trusts word statistics over the sound.
    language_weight: float = 6.5
    # Add 1-bit noise before features: digital silence (exact zeros, e.g. espeak-ng's pauses)
    # otherwise derails pocketsphinx (WER 50% → 23% on 8 espeak directions with the LM).
    dither: bool = True


class PocketsphinxASR:
    """Recognises an utterance with pocketsphinx; the decoder is built on the first call."""

    def __init__(self, config: SphinxConfig | None = None) -> None:
        self.config = config or SphinxConfig()
        # Reports tell the two language models apart by name.
        self.name = "pocketsphinx" if self.config.language_model is None else "pocketsphinx+lm"
        self._decoder: Any = None

    def _load(self) -> Any:
        if self._decoder is None:
            ps = require("pocketsphinx", "speech")
            options: dict[str, Any] = {
                "loglevel": "FATAL",
                "lw": self.config.language_weight,
                "dither": self.config.dither,
            }
            lm = self.config.language_model
            if lm is not None:
                if not lm.is_file():
                    raise SpeechError(f"pocketsphinx language model {lm} does not exist")
                options["lm"] = str(lm)
            try:
                decoder = ps.Decoder(**options)
            except (RuntimeError, ValueError) as err:
                raise SpeechError(
                    f"cannot set up pocketsphinx (language model {lm}): {err}"
                ) from err
            self._decoder = decoder
        return self._decoder

    def transcribe(self, audio: Audio) -> Transcript:
        """What was said in ``audio`` (any rate; resampled to 16 kHz)."""
        decoder = self._load()
        pcm = resample(audio, ASR_SAMPLE_RATE).to_pcm16()
        try:
            decoder.start_utt()
            decoder.process_raw(pcm, no_search=False, full_utt=True)
            decoder.end_utt()
            hyp = decoder.hyp()
            # seg.prob is the word's posterior probability (linear, in [0, 1]).
            posteriors = [s.prob for s in decoder.seg() if not _NOT_A_WORD.match(s.word)]
        except RuntimeError as err:
            raise SpeechError(f"pocketsphinx failed on {audio.duration:.1f} s: {err}") from err
        raw = hyp.hypstr if hyp is not None else ""
        if not raw.strip() or not posteriors:
            return Transcript("", 0.0, raw)
        # Geometric mean of the word posteriors: one doubtful word lowers the whole.
        confidence = math.exp(sum(math.log(max(p, 1e-6)) for p in posteriors) / len(posteriors))
        return Transcript(spoken_form(raw), min(1.0, max(0.0, confidence)), raw)


def build_language_model(sentences: Iterable[str]) -> str:
    """An ARPA trigram model (text) of ``sentences`` in spoken form, for :class:`SphinxConfig`.

    Pure: text in, text out (pocketsphinx's own ``ArpaBoLM``, absolute discounting 0.5).
    """
    lm_module = require("pocketsphinx.lm", "speech")
    corpus = "\n".join(filter(None, (spoken_form(s) for s in sentences)))
    if not corpus:
        raise SpeechError("no sentences to build a language model from")
    model = lm_module.ArpaBoLM(text=corpus + "\n", add_start=True)
    model.compute()
    out = io.StringIO()
    model.write(out)
    return out.getvalue()
