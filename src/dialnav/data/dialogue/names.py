"""Words the realiser fills in: destinations, room numbers, floors, counts and ordinals."""

from __future__ import annotations

import random
from typing import Final

__all__ = ["COUNTS", "ORDINALS", "destination", "distance", "floor_name", "room_number"]

COUNTS: Final = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine")
ORDINALS: Final = (
    "zeroth",
    "first",
    "second",
    "third",
    "fourth",
    "fifth",
    "sixth",
    "seventh",
    "eighth",
    "ninth",
)

_SURNAMES: Final = (
    "Patel", "Nguyen", "Garcia", "Kim", "Okafor", "Schmidt", "Rossi", "Cohen", "Tanaka",
    "Silva", "Murphy", "Novak", "Haddad", "Larsen", "Moreau", "Ivanova", "Mensah", "Chen",
    "Walsh", "Dubois", "Kowalski", "Fischer", "Ortiz", "Berg", "Sato", "Abbott", "Reyes",
    "Quinn", "Lindqvist", "Adeyemi", "Horvat", "Baker", "Singh", "Yilmaz", "Costa", "Park",
)  # fmt: skip
_DEPTS: Final = (
    "physics", "chemistry", "math", "admissions", "registrar's", "financial aid", "IT",
    "graduate", "biology", "engineering", "history", "housing", "career services", "billing",
    "human resources", "facilities", "security", "payroll", "advising", "linguistics",
)  # fmt: skip
_LABS: Final = (
    "robotics", "vision", "optics", "microscopy", "wet", "computer", "electronics", "acoustics",
    "machine learning", "materials", "controls", "networking", "sensor", "power", "laser",
)  # fmt: skip
_ROOMS: Final = (
    "mail room", "copy room", "conference room", "break room", "server room", "reading room",
    "seminar room", "lounge", "library", "cafeteria", "auditorium", "classroom", "study room",
    "supply closet", "nurse's office", "dean's office", "help desk", "testing center", "gym",
)  # fmt: skip


def room_number(rng: random.Random) -> str:
    """A room number such as ``214`` or ``3142``."""
    floor = rng.randint(1, 4)
    return (
        str(floor * 100 + rng.randint(1, 60))
        if rng.random() < 0.6
        else str(floor * 1000 + rng.randint(1, 300))
    )


def destination(rng: random.Random) -> str:
    """A destination's name as a passer-by might say it."""
    x = rng.random()
    if x < 0.25:
        return f"room {room_number(rng)}"
    if x < 0.45:
        title = rng.choice(("Professor", "Dr.", "Ms.", "Mr.", "Doctor"))
        kind = rng.choice(("office", "office", "lab", "room"))
        return f"{title} {rng.choice(_SURNAMES)}'s {kind}"
    if x < 0.62:
        return f"the {rng.choice(_DEPTS)} office"
    if x < 0.78:
        return f"the {rng.choice(_LABS)} lab"
    if x < 0.9:
        return f"the {rng.choice(_ROOMS)}"
    return f"conference room {rng.choice('ABCDEFGH')}{rng.choice(('', str(rng.randint(1, 9))))}"


def floor_name(style: str, n: int) -> str:
    """Floor ``n`` in a speaker's style: ``{n}`` count word, ``{o}`` ordinal."""
    if n == 0:
        return "the basement" if "{o}" in style else "the ground floor"
    return style.format(n=COUNTS[n], o=ORDINALS[n])


_DIST_N: Final = ("ten", "fifteen", "twenty", "thirty", "forty", "fifty", "sixty", "a hundred")
_DIST_UNIT: Final = ("feet", "feet", "meters", "yards", "steps")


def distance(rng: random.Random) -> str:
    """A walking distance as people say it ("fifty feet", "ten meters")."""
    return f"{rng.choice(_DIST_N)} {rng.choice(_DIST_UNIT)}"
