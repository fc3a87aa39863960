"""Spoken form of recogniser output."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dialnav.errors import SpeechError
from dialnav.speech.text import MAX_TTS_CHARS, check_speakable, spoken_form


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Turn LEFT at the end.", "turn left at the end"),
        ("Take the 2nd right, then the 3rd door", "take the second right then the third door"),
        ("it's on floor 2", "it's on floor two"),
        ("room 1204", "room one two zero four"),
        ("the 21st office", "the twenty first office"),
        ("go 40 meters", "go forty meters"),
        ("U-turn here!", "u turn here"),
        ("  ", ""),
    ],
)
def test_spoken_form(text: str, expected: str) -> None:
    assert spoken_form(text) == expected


@given(st.text(max_size=80))
def test_spoken_form_is_idempotent_and_clean(text: str) -> None:
    once = spoken_form(text)
    assert spoken_form(once) == once
    assert all(c.isalpha() or c in " '" for c in once)


@pytest.mark.parametrize("text", ["", "   ", "x" * (MAX_TTS_CHARS + 1)])
def test_unspeakable_text(text: str) -> None:
    with pytest.raises(SpeechError):
        check_speakable(text)
