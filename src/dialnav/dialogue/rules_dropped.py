"""Small words a speech recogniser drops, restored where the phrase cannot do without them.

A recogniser on noisy audio loses short unstressed words: "take the third corridor [on] your
right", "the door is right [in] front of you", "follow this [all] the way down", "around the
corner to [the] left", "take it [to] the end", "keep following [it] around", "you'll run straight
[into] it". It also writes a near form of a route word: "ton"/"term" for "turn", "takes" for
"take", "hallways going off" for "hallway going off", "the walkway curve right" for "curves". The
phrase left behind is one no speaker says, so each gap is filled where its neighbours leave one
reading; everywhere else the words are kept ("turn right in front of the lab", "the hallways on
your left", "it takes a minute").
"""

from __future__ import annotations

from typing import Final

from dialnav.dialogue.rules_cues import rewrite, rewrites

__all__ = ["restore_dropped"]

_HALL = r"(?:hallway|hall|corridor|passage|walkway|aisle)"
_HALLISH = r"(?:hallway|hall|corridor|passage|walkway|aisle|opening|door|room|office)"
_ORDINAL = r"(?:first|second|third|fourth|fifth|sixth|o\d+)"

_PLURAL_HALLS = "hallways/halls/corridors/passages/walkways/aisles"
# (strings one of which the pattern needs, pattern, replacement) over the words joined by spaces;
# applied in order (:func:`rules_cues.rewrite`).
_RESTORE: Final = rewrites(
    (
        # "take the third corridor your right": the "on" of the branch's side
        (
            "your",
            rf"\b((?:take|at|past|pass) the (?:{_ORDINAL}|next) {_HALLISH})"
            r" (?=your (?:left|right)\b)",
            r"\1 on ",
        ),
        # "it's the door on right", "one of the rooms on uh right"
        ("on", r"\b((?:its|is|be|one|room|door|office) on) (?=(?:left|right)\b)", r"\1 the "),
        # "around the corner to left", "veers off to right": the side's "the"
        (
            "to",
            r"\b((?:corner|bend|curve|go|head|turns|bends|curves|veers|off) to)"
            r" (?=(?:left|right)\b)",
            r"\1 the ",
        ),
        # "it's right front of you"
        ("front", r"\b(right|directly|straight|just|is|its|be) front of\b", r"\1 in front of"),
        # "follow this the way down": "all the way"
        (
            "way",
            r"\b(follow (?:this|it|that|the \w+)) the way (?=down|to|along)\b",
            r"\1 all the way ",
        ),
        ("way", r"\ball way (?=down|to|along|through)\b", "all the way "),
        # "off that elevator", "out of a elevator", "go with a bend"
        ("elevator", r"\b(off|out of|of) (?:that|a) (?=elevator\b)", r"\1 the "),
        ("with", r"\bwith a (?=(?:bend|curve|corner)\b)", "with the "),
        # "as far as know", "that's as far as i"
        ("far", r"\bas far as (?:i )?know\b|\bas far as i\b(?= \||$)", "as far as i know"),
        # "hit the intersections", "when you see a hallways on your left"
        ("intersections", r"\bthe intersections\b", "the intersection"),
        (_PLURAL_HALLS, rf"\ba ({_HALL})s\b", r"a \1"),
        # "take it the end", "follow it the end"
        ("end", r"\b((?:take|follow) (?:it|this|that)) (?=the (?:very |far )?end\b)", r"\1 to "),
        # "keep following around", "where curves"
        ("around", r"\b(following|follow) (?=around\b)", r"\1 it "),
        ("where", r"\bwhere (?=(?:curves|bends|turns|hooks|swings)\b)", "where it "),
        # "you'll run straight it"
        ("straight", r"\b(run|bump) straight (?=it\b)", r"\1 straight into "),
        # "ton around", "term yourself around", "ton off to the right"
        (
            "ton/term/tern",
            r"\b(?:ton|term|tern) (?=(?:around|yourself|back|off|left|right)\b)",
            "turn ",
        ),
        ("ton/term/tern", r"\bu (?:ton|term|tern)\b", "u turn"),
        # "you're going to takes the next right" (not "it takes a while")
        ("takes", r"(?<!\bit )(?<!\bthat )\btakes (?=(?:the|a|an) )", "take "),
        # "take the hallways going off to the left": one hallway is taken
        (_PLURAL_HALLS, rf"\b(take the \w*?{_HALL})s\b", r"\1"),
        # "when you run of hallway": "run out of"
        ("run", r"\brun (?=of\b)", "run out "),
        # "branch to the left": "branch off"
        ("branch", r"\bbranch (?=to (?:the|your) (?:left|right)\b)", "branch off "),
        # "where the hallway meet": where two meet
        ("meet/cross", rf"\b(?:the|a) ({_HALL}) (?=(?:meet|cross)\b)", r"the \1s "),
        # "the walkway curve right, go with it"
        (
            "curve/bend",
            rf"\b({_HALL} )(curve|bend)"
            r"(?= (?:to the |to your |around to the )?(?:left|right)\b)",
            r"\1\2s",
        ),
    )
)


def restore_dropped(words: list[str]) -> list[str]:
    """``words`` with the small words a recogniser dropped put back (see the module docstring)."""
    return rewrite(" ".join(words), _RESTORE).split()
