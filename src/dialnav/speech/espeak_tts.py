"""espeak-ng text-to-speech (formant synthesis): robotic, tiny and fast; a second voice."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from dialnav.errors import SpeechError
from dialnav.speech.audio import Audio, read_wav
from dialnav.speech.text import check_speakable

__all__ = ["EspeakConfig", "EspeakTTS"]


@dataclass(frozen=True, slots=True)
class EspeakConfig:
    """Settings of the espeak-ng voice (the ``espeak-ng`` program, Debian package espeak-ng)."""

    voice: str = "en-us"  # espeak-ng -v
    words_per_minute: int = 160  # espeak-ng -s (its default is 175)
    executable: str = "espeak-ng"
    timeout_s: float = 30.0  # one utterance never takes this long


class EspeakTTS:
    """Speaks text by running ``espeak-ng -w <temp.wav>`` once per utterance."""

    name = "espeak"

    def __init__(self, config: EspeakConfig | None = None) -> None:
        self.config = config or EspeakConfig()

    def synthesize(self, text: str) -> Audio:
        """``text`` spoken by espeak-ng at its native rate (22 050 Hz)."""
        check_speakable(text)
        exe = shutil.which(self.config.executable)
        if exe is None:
            raise SpeechError(
                f"{self.config.executable!r} not found; install it with: apt-get install espeak-ng"
            )
        with tempfile.TemporaryDirectory(prefix="dialnav-espeak-") as tmp:
            out = Path(tmp) / "say.wav"
            # Text goes on stdin, never the command line, so it cannot be read as an option.
            cmd = [exe, "-v", self.config.voice, "-s", str(self.config.words_per_minute)]
            try:
                done = subprocess.run(
                    [*cmd, "-w", str(out), "--stdin"],
                    input=text.encode("utf-8"),
                    capture_output=True,
                    timeout=self.config.timeout_s,
                    check=False,
                )
            except subprocess.TimeoutExpired as err:
                raise SpeechError(f"espeak-ng took over {self.config.timeout_s} s") from err
            if done.returncode != 0 or not out.is_file():
                message = done.stderr.decode("utf-8", "replace").strip() or "no output"
                raise SpeechError(f"espeak-ng failed (exit {done.returncode}): {message}")
            return read_wav(out)
