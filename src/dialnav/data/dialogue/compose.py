"""Clauses → one utterance in a speaker's manner: openers, links, chatter, fillers, and text style.

Nothing added here says a route step (see :mod:`talk_phrases`), so the plan is unchanged.
"""

from __future__ import annotations

import random
import re

from dialnav.data.dialogue.realize import Talk

__all__ = ["compose", "digitise", "repeat_word", "style"]

_SENTENCE = re.compile(r"(^|[.!?]\s+)([a-z])")
_PUNCT = re.compile(r"[^\w'\s-]+|(?<!\w)-|-(?!\w)")
_SPACES = re.compile(r"\s+")
_DIGITS = {
    "second": "2nd",
    "third": "3rd",
    "fourth": "4th",
    "fifth": "5th",
    "two": "2",
    "three": "3",
    "four": "4",
    "five": "5",
}
_NUMBER_WORD = re.compile(r"\b(" + "|".join(_DIGITS) + r")\b")


def compose(
    talk: Talk,
    clauses: list[str],
    *,
    lead: str = "",
    tail: str = "",
    closer: bool = True,
) -> str:
    """Join ``clauses`` with the speaker's links and habits; ``tail`` ends it ("I'm not sure…")."""
    spk, rng = talk.spk, talk.rng
    parts: list[str] = []
    if lead:
        parts.append(lead)
    elif rng.random() < 0.1 + 0.6 * spk.talk:
        parts.append(talk.say("opener"))
    text = ", ".join(parts)
    for n, said in enumerate(clauses):
        clause = f"{talk.say('filler')}, {said}" if rng.random() < spk.filler else said
        if n == 0:
            text = f"{text}, {clause}" if text else clause
        else:
            text += talk.say("link") + clause
        if rng.random() < spk.talk * 0.3:
            text += (", " if rng.random() < 0.6 else ". ") + talk.say("chatter")
    if tail:
        text += (", " if rng.random() < 0.5 else ". ") + tail
    elif closer and rng.random() < 0.45 * spk.talk:
        text += ". " + talk.say("closer")
    return text


def style(text: str, speaker_style: str) -> str:
    """Typed text as the speaker types it: ``clean`` (sentence case), ``lower``, ``ramble``."""
    if speaker_style == "clean":
        text = _SENTENCE.sub(lambda m: m.group(1) + m.group(2).upper(), text)
        return text if text.endswith((".", "!", "?")) else text + "."
    if speaker_style == "lower":
        return text.lower()
    return _SPACES.sub(" ", _PUNCT.sub(" ", text.lower())).strip()


def digitise(text: str) -> str:
    """Counts and ordinals typed as digits: "the second left" → "the 2nd left"."""
    return _NUMBER_WORD.sub(lambda m: _DIGITS[m.group(1)], text)


def repeat_word(text: str, rng: random.Random) -> str:
    """A spoken stumble: one early word said twice ("go go straight", "the the end")."""
    words = text.split(" ")
    if len(words) < 3:
        return text
    i = rng.randrange(len(words) // 2 + 1)
    word = words[i].strip(",.")
    return " ".join([*words[:i], word, *words[i:]]) if word else text
