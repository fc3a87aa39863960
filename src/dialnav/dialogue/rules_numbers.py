"""Numbers in directions: spelled-out cardinals and ordinals, and their compounds."""

from __future__ import annotations

from typing import Final

__all__ = ["CARDINALS", "ORDINALS", "is_counted", "is_number", "join_numbers"]

CARDINALS: Final = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
    "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
    "twenty": 20, "thirty": 30,
    "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90,
    "hundred": 100,
}  # fmt: skip
ORDINALS: Final = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "forth": 4, "fifth": 5, "sixth": 6,
    "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10,
}  # fmt: skip


def is_number(word: str) -> bool:
    """Whether ``word`` is a number written in digits (normalised ``n<digits>``: "5" → n5)."""
    return word[:1] == "n" and word[1:].isdigit()


def is_counted(word: str) -> bool:
    """Whether ``word`` is a number or ordinal written in digits (``n<digits>``, ``o<digits>``)."""
    return word[:1] in {"n", "o"} and word[1:].isdigit()


def join_numbers(words: list[str]) -> list[str]:
    """Join spelled-out compounds: "n1 n80" (one eighty) → n180, "n20 n1" → n21."""
    out: list[str] = []
    for w in words:
        if out and w.startswith("n") and out[-1].startswith("n") and w[1:].isdigit():
            a, b = out[-1][1:], w[1:]
            if a.isdigit():
                x, y = int(a), int(b)
                if x == 1 and y in {80, 90}:
                    out[-1] = f"n{100 + y}"
                    continue
                if x < 10 and y == 100:  # "one hundred"
                    out[-1] = f"n{100 * x}"
                    continue
                if x % 100 == 0 and 0 < y < 100:  # "a hundred eighty"
                    out[-1] = f"n{x + y}"
                    continue
                if x >= 20 and x % 10 == 0 and y < 10:
                    out[-1] = f"n{x + y}"
                    continue
        out.append(w)
    return out
