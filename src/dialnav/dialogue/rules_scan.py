"""Scanning normalised words into route cues with the phrase table of :mod:`rules_lexicon`."""

from __future__ import annotations

import re

from dialnav.dialogue.rules_cues import Cue, CueKind
from dialnav.dialogue.rules_lexicon import RULES

__all__ = ["scan"]

_MOTION = re.compile(r"\b(?:down|along|past|further|farther)\b")
_DRIVE_TO = frozenset(
    {"to", "toward", "towards", "all the way to", "all the way down to", "down to", "up to"}
)
_CORNER = re.compile(r"\b(?:corner|bend|curve)\b")
_NEXT = re.compile(r"\b(?:next|another)\b")
_ORDINAL = re.compile(r"\bo(\d+)\b")
_IT = re.compile(r"(?:its|it|itll|youll see it|you will see it)\b")
_BENDING = re.compile(r"\b(?:bends|curves)\b")  # "follow it where it bends": a bend of its own
_ENDS_NOUN = re.compile(r"(?:the|that|this|a) (?:very )?(?:far )?ends")
_HALL_WORD = re.compile(r"\b(?:hallway|hall|corridor|intersection)\b")
# Whole words only; the guards sit outside the alternation so mid-word positions fail at once.
_SCANNER = re.compile(
    "(?<![a-z0-9])(?:"
    + "|".join(rf"(?P<{name}>{pattern})" for name, _, _, pattern in RULES)
    + ")(?![a-z0-9])"
)
_BY_NAME = {name: (kind, flag) for name, kind, flag, _ in RULES}
_FIELDS: dict[str, dict[str, tuple[str, ...]]] = {
    name: {
        field: tuple(
            g
            for g in _SCANNER.groupindex
            if g.startswith(f"{name}_") and g[len(name) + 1 :].rstrip("0123456789") == field
        )
        for field in ("side", "n", "to", "noun")
    }
    for name, *_ in RULES
}


def scan(words: str) -> list[Cue]:
    """The cues of normalised ``words``, in order of appearance."""
    cues: list[Cue] = []
    for m in _SCANNER.finditer(words):
        name = m.lastgroup
        if name is None:  # pragma: no cover - every alternative is a named group
            continue
        cue = _cue(name, m)
        if cue.kind is CueKind.BOUNDARY and cues and cues[-1].kind is CueKind.BOUNDARY:
            continue  # a clause with no cue ("…, sorry, …") says nothing: one break
        cues.append(cue)
    return cues


def _cue(name: str, m: re.Match[str]) -> Cue:
    """The cue of one match; some details depend on the matched words rather than on groups."""
    kind, flag = _BY_NAME[name]
    fields = {
        field: next((m.group(g) for g in names if m.group(g)), None)
        for field, names in _FIELDS[name].items()
    }
    n = int(fields["n"]) if fields["n"] else None
    side, text = fields["side"], m.group(name)
    if kind is CueKind.PASS:
        noun = fields["noun"] or ""
        if side is None and noun.startswith(("left", "right")):
            side = "left" if noun.startswith("left") else "right"
        return Cue(kind, side, n or 1)
    if kind is CueKind.PLACE:
        to = fields["to"]
        if flag == "around" and not _CORNER.search(text) and not _BENDING.search(text):
            return Cue(kind, side, n, "around:it")  # "follow it around": maybe a bend just said
        if flag == "end" and to is None and _ENDS_NOUN.fullmatch(text):
            return Cue(CueKind.IGNORE)  # "counted the ends": a hallway has one end, not a place
        if flag == "landmark":
            ordinal = _ORDINAL.search(text)
            n = int(ordinal.group(1)) if ordinal else None
        if flag == "elbow" and text.startswith(("to ", "reach ", "until ")):
            to = "to"
        if flag in {"int", "end", "elbow"} and to and to not in {"at", "into"}:
            # "to the end" says to drive there; "when you get to the end" only says when
            return Cue(kind, side, n, f"{flag}:{'to' if to in _DRIVE_TO else 'reach'}")
        return Cue(kind, side, n, flag)
    if kind is CueKind.GOAL:
        subject = text.rsplit(" on ", 1)[0]  # "the hallway is on your right", not "… on hall the"
        if name == "ga" and _HALL_WORD.search(subject) and not _IT.match(text):
            return Cue(CueKind.PLACE, side, None, "int")  # "the hallway is on your right"
        if flag != "weak" and _MOTION.search(text):
            flag = "move"  # "it's down the hall on the left": drive on to it
        return Cue(kind, side or "F", None, flag if flag in {"weak", "move"} else "")
    if kind is CueKind.TURN and n is None and _NEXT.search(text):
        n = 1  # "take the next left": the first branch from here, so drive on to it
    return Cue(kind, side, n, flag)
