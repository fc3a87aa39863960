"""The ``Plan`` value type: parsing, printing and validation against the plan grammar (SPEC §2).

Grammar (one plan is segments joined by ``change-floor``)::

    plan    := segment ("change-floor" segment)*
    segment := "?"                              # the whole segment is unknown
             | head step* tail
    head    := start | "?"                      # "?" = unknown start (and anything before)
    step    := intersection direction           # a pair of SPEC §3's table
             | "turn-around"                    # turning around stands alone
    tail    := goal | "?"                       # "?" = everything after the last known step

A segment with an unknown head needs at least one known token after it, and so does one with an
unknown tail before it: ``[?, ?]`` says nothing twice and is rejected.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass

from dialnav.errors import PlanError
from dialnav.plan.concepts import (
    ALL_CONCEPTS,
    CHANGE_FLOOR,
    DIRECTIONS,
    GOALS,
    INTERSECTIONS,
    PAIRS,
    START_DIRECTIONS,
    TURN_AROUND,
    UNKNOWN,
)

__all__ = ["MAX_PLAN_TEXT", "Plan", "Segment"]

# Longest plan text accepted (characters); real plans are a few dozen tokens.
MAX_PLAN_TEXT = 10_000


@dataclass(frozen=True, slots=True)
class Segment:
    """One floor's part of a plan, with ``offset`` the index of its first token in the plan."""

    tokens: tuple[str, ...]
    offset: int

    @property
    def is_unknown(self) -> bool:
        """Whether the whole segment is ``?``."""
        return self.tokens == (UNKNOWN,)

    @property
    def start(self) -> str:
        """The head token: a start direction or ``?``."""
        return self.tokens[0]

    @property
    def tail(self) -> str:
        """The last token: a goal or ``?``."""
        return self.tokens[-1]

    @property
    def steps(self) -> tuple[tuple[str, ...], ...]:
        """The middle steps: ``(intersection, direction)`` pairs or ``("turn-around",)``."""
        if self.is_unknown:
            return ()
        return tuple(_split_steps(self.tokens[1:-1], self.offset + 1))


@dataclass(frozen=True, slots=True)
class Plan:
    """A validated plan: a tuple of concept tokens that obeys the plan grammar.

    Build one with ``Plan(("forward", "end", "left", "goal-R"))``, :meth:`parse` (text form
    ``[forward, end, left, goal-R]`` or a JSON list) or :meth:`unknown` (``[?]``).
    """

    tokens: tuple[str, ...]

    def __post_init__(self) -> None:
        if not isinstance(self.tokens, tuple):
            object.__setattr__(self, "tokens", tuple(self.tokens))
        validate(self.tokens)

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def unknown(cls) -> Plan:
        """The plan ``[?]``: nothing is known yet."""
        return cls((UNKNOWN,))

    @classmethod
    def of(cls, tokens: Iterable[str]) -> Plan:
        """A plan from any iterable of tokens (validated)."""
        return cls(tuple(tokens))

    @classmethod
    def parse(cls, text: str) -> Plan:
        """Parse ``[forward, end, left, goal-R]`` or a JSON list ``["forward", ...]``.

        Raises :class:`PlanError` for empty text, unbalanced brackets, unknown concepts, text
        longer than :data:`MAX_PLAN_TEXT`, or a token sequence that breaks the grammar.
        """
        return cls(tokenize(text))

    # -- views ----------------------------------------------------------------------------------
    def __str__(self) -> str:
        return "[" + ", ".join(self.tokens) + "]"

    def __len__(self) -> int:
        return len(self.tokens)

    def __iter__(self) -> Iterator[str]:
        return iter(self.tokens)

    def to_json(self) -> list[str]:
        """The plan as a JSON-ready list of concept strings."""
        return list(self.tokens)

    @property
    def is_complete(self) -> bool:
        """Whether the plan has no ``?``."""
        return UNKNOWN not in self.tokens

    @property
    def segments(self) -> tuple[Segment, ...]:
        """The plan's segments, one per floor."""
        return tuple(_segments(self.tokens))

    @property
    def goal(self) -> str | None:
        """The final goal concept, or ``None`` when the plan's end is unknown."""
        last = self.tokens[-1]
        return last if last in GOALS else None

    def first_unknown(self) -> int | None:
        """Index of the first ``?`` (the one that decides the category), or ``None``."""
        try:
            return self.tokens.index(UNKNOWN)
        except ValueError:
            return None


def tokenize(text: str) -> tuple[str, ...]:
    """Split the text form of a plan into tokens (no grammar check beyond known concepts)."""
    if not isinstance(text, str):
        raise PlanError(f"plan text must be a string, got {type(text).__name__}")
    if len(text) > MAX_PLAN_TEXT:
        raise PlanError(
            f"plan text is {len(text)} characters long; at most {MAX_PLAN_TEXT} are accepted"
        )
    _reject_undecodable(text)
    body = text.strip()
    if not body:
        raise PlanError("plan text is empty; expected e.g. [forward, end, left, goal-R]")
    if body.startswith("[") and '"' in body:
        return _tokens_from_json(body)
    opens, closes = body.count("["), body.count("]")
    if opens != 1 or closes != 1 or not body.startswith("[") or not body.endswith("]"):
        raise PlanError(
            f"plan text must be one bracketed list like [forward, goal-L], got {_short(body)}"
        )
    inner = body[1:-1].strip()
    if not inner:
        raise PlanError("plan is empty ([]); an unknown plan is written [?]")
    tokens = tuple(t.strip() for t in inner.split(","))
    for i, tok in enumerate(tokens):
        _check_concept(tok, i)
    return tokens


def _tokens_from_json(body: str) -> tuple[str, ...]:
    try:
        value = json.loads(body)
    except json.JSONDecodeError as err:
        raise PlanError(f"plan JSON does not parse: {err.msg} at character {err.pos}") from err
    if not isinstance(value, list) or not value:
        raise PlanError("plan JSON must be a non-empty list of concept strings")
    for i, tok in enumerate(value):
        if not isinstance(tok, str):
            raise PlanError(
                f"plan token {i} is {type(tok).__name__} {tok!r}, expected a concept string",
                position=i,
            )
        _check_concept(tok, i)
    return tuple(value)


def _reject_undecodable(text: str) -> None:
    # Command-line arguments that are not UTF-8 reach Python as lone surrogates.
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as err:
        raise PlanError(
            f"plan text is not valid UTF-8 (bad byte at character {err.start})",
            position=None,
        ) from err


def _short(text: str, limit: int = 40) -> str:
    return repr(text if len(text) <= limit else text[:limit] + "…")


def _check_concept(tok: str, i: int) -> None:
    if tok not in ALL_CONCEPTS:
        known = ", ".join(sorted(ALL_CONCEPTS))
        what = "an empty token" if not tok else f"unknown concept {_short(tok)}"
        raise PlanError(f"position {i}: {what}; known concepts: {known}", position=i, token=tok)


def validate(tokens: Sequence[str]) -> None:
    """Raise :class:`PlanError` naming the first position where ``tokens`` break the grammar."""
    if not tokens:
        raise PlanError("plan is empty; an unknown plan is written [?]")
    for i, tok in enumerate(tokens):
        if not isinstance(tok, str):
            raise PlanError(
                f"position {i}: token {tok!r} is not a string", position=i, token=repr(tok)
            )
        _check_concept(tok, i)
    for seg in _segments(tuple(tokens)):
        _validate_segment(seg)


def _segments(tokens: tuple[str, ...]) -> Iterator[Segment]:
    start = 0
    for i, tok in enumerate((*tokens, CHANGE_FLOOR)):
        if tok == CHANGE_FLOOR:
            if i == start:
                pos = min(i, len(tokens) - 1)
                raise PlanError(
                    f"position {pos}: change-floor needs a segment on both sides",
                    position=pos,
                    token=CHANGE_FLOOR,
                )
            yield Segment(tokens[start:i], start)
            start = i + 1


def _fail(pos: int, tok: str, expected: str) -> PlanError:
    return PlanError(
        f"position {pos}: {tok!r} where {expected} was expected", position=pos, token=tok
    )


def _validate_segment(seg: Segment) -> None:
    toks, off = seg.tokens, seg.offset
    if seg.is_unknown:
        return
    head = toks[0]
    if head != UNKNOWN and head not in START_DIRECTIONS:
        raise _fail(off, head, "a start direction (forward, turn-around, left, right) or ?")
    if len(toks) == 1:
        raise PlanError(
            f"position {off}: segment ends after its start {head!r}; a goal or ? must follow",
            position=off,
            token=head,
        )
    tail, tail_pos = toks[-1], off + len(toks) - 1
    if tail != UNKNOWN and tail not in GOALS:
        raise _fail(tail_pos, tail, "a goal (goal-F, goal-L, goal-R) or ? to end the segment")
    if head == UNKNOWN and tail == UNKNOWN and len(toks) == 2:
        raise PlanError(
            f"position {off}: [?, ?] says nothing; write a single ?", position=off, token=UNKNOWN
        )
    for _ in _split_steps(toks[1:-1], off + 1):
        pass


def _split_steps(middle: Sequence[str], off: int) -> Iterator[tuple[str, ...]]:
    i = 0
    while i < len(middle):
        tok = middle[i]
        if tok == TURN_AROUND:
            yield (TURN_AROUND,)
            i += 1
            continue
        if tok not in INTERSECTIONS:
            raise _fail(off + i, tok, "an intersection (int-L, int-R, end, elbow) or turn-around")
        if i + 1 >= len(middle):
            raise PlanError(
                f"position {off + i}: intersection {tok!r} has no direction after it",
                position=off + i,
                token=tok,
            )
        direction = middle[i + 1]
        if direction not in DIRECTIONS:
            raise _fail(off + i + 1, direction, f"a direction after {tok!r}")
        if (tok, direction) not in PAIRS:
            allowed = ", ".join(d for (x, d) in sorted(PAIRS) if x == tok)
            raise PlanError(
                f"position {off + i}: the pair ({tok}, {direction}) has no command; "
                f"after {tok} the direction must be one of: {allowed}",
                position=off + i,
                token=f"{tok}, {direction}",
            )
        yield (tok, direction)
        i += 2
