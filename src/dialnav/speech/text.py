"""Spoken form of text: how a recogniser's output is normalised before parsing or scoring.

Lowercase words, no punctuation, numerals spelled out ("2nd" → "second", "3" → "three"), so
"Turn left at the 2nd hallway." and "turn left at the second hallway" compare equal.
"""

from __future__ import annotations

import re

from dialnav.errors import SpeechError

__all__ = ["MAX_TTS_CHARS", "check_speakable", "spoken_form", "words"]

# Longest text spoken in one call (characters): a question is a sentence or two.
MAX_TTS_CHARS = 2_000

_ONES_TEXT = """zero one two three four five six seven eight nine ten eleven twelve thirteen
    fourteen fifteen sixteen seventeen eighteen nineteen"""
_TENS_TEXT = "_ _ twenty thirty forty fifty sixty seventy eighty ninety"
_ORDINAL_ONES_TEXT = """zeroth first second third fourth fifth sixth seventh eighth ninth tenth
    eleventh twelfth thirteenth fourteenth fifteenth sixteenth seventeenth eighteenth nineteenth"""
_ORDINAL_TENS_TEXT = (
    "_ _ twentieth thirtieth fortieth fiftieth sixtieth seventieth eightieth ninetieth"
)
_ONES, _TENS = _ONES_TEXT.split(), _TENS_TEXT.split()
_ORDINAL_ONES, _ORDINAL_TENS = _ORDINAL_ONES_TEXT.split(), _ORDINAL_TENS_TEXT.split()

_NUMBER = re.compile(r"(\d+)(st|nd|rd|th)?")
_NOT_WORD = re.compile(r"[^a-z0-9' ]+")
_SPACES = re.compile(r"\s+")


def _cardinal(n: int) -> str:
    if n < 20:
        return _ONES[n]
    if n < 100:
        tens, ones = divmod(n, 10)
        return _TENS[tens] + ("" if ones == 0 else " " + _ONES[ones])
    if n < 1000:
        hundreds, rest = divmod(n, 100)
        return _ONES[hundreds] + " hundred" + ("" if rest == 0 else " " + _cardinal(rest))
    return " ".join(_ONES[int(d)] for d in str(n))  # room numbers: "1204" → digit by digit


def _ordinal(n: int) -> str:
    if n < 20:
        return _ORDINAL_ONES[n]
    if n < 100:
        tens, ones = divmod(n, 10)
        return _ORDINAL_TENS[tens] if ones == 0 else _TENS[tens] + " " + _ORDINAL_ONES[ones]
    return _cardinal(n) + "th"


def _spell(match: re.Match[str]) -> str:
    n = int(match.group(1))
    return f" {_ordinal(n) if match.group(2) else _cardinal(n)} "


def spoken_form(text: str) -> str:
    """``text`` as lowercase words without punctuation, numbers spelled out."""
    lowered = text.lower().replace("-", " ")
    spelled = _NUMBER.sub(_spell, lowered)
    cleaned = _NOT_WORD.sub(" ", spelled).replace(" '", " ").replace("' ", " ")
    return _SPACES.sub(" ", cleaned).strip(" '")


def words(text: str) -> list[str]:
    """The words of ``text`` in spoken form."""
    return spoken_form(text).split()


def check_speakable(text: str) -> None:
    """Raise :class:`SpeechError` for text no voice should speak: empty, blank or too long."""
    if not text.strip():
        raise SpeechError("nothing to say: the text is empty")
    if len(text) > MAX_TTS_CHARS:
        raise SpeechError(f"text of {len(text)} characters is over {MAX_TTS_CHARS} to speak")
