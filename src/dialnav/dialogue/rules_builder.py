"""From route cues to a plan: the rule parser's grammar (SPEC §2 and the labelling conventions).

The cues of one utterance (:func:`rules_scan.scan`) are read in order into segments:

- the first movement sets a segment's start: "go straight" → ``forward``, "turn left" →
  ``left``, "turn around" → ``turn-around``; a turn *at* a place with no earlier movement leaves
  the start unknown ("turn right at the end" → ``[?, end, right, ?]``); counting ("the second
  left") or passing implies driving ``forward`` first;
- a turn is bound to the place it happens at (:mod:`rules_bind`), said before it in the same or an
  earlier clause ("at the end, turn right") or after it in the same clause ("turn right at the
  end"); unbound, it takes the next branch on that side (``int-L, left``); ordinals pass branches
  first; a single moving word just before a bare side is that turn's verb ("head here left");
- goals: a side named for the destination (``goal-L``/``goal-R``) wins over "ahead"; a route that
  ends on a turn or an open "go straight" ends in ``?``; "I'm not sure" drops a guessed goal;
- a ride in an elevator (or up/down stairs) closes the segment, with the elevator as its goal;
  getting out ("when you step out") after nothing but moving says a ride the words did not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from dialnav.dialogue.rules_bind import STEPISH, bind
from dialnav.dialogue.rules_cues import Cue, CueKind
from dialnav.errors import PlanError
from dialnav.plan import CHANGE_FLOOR, UNKNOWN, Plan

__all__ = ["build_plan"]

_NOT_ROUTE = frozenset({CueKind.BOUNDARY, CueKind.IGNORE, CueKind.ELEVATOR_AT})
_INT = {"left": "int-L", "right": "int-R"}
_GOAL = {"left": "goal-L", "right": "goal-R", "F": "goal-F"}


@dataclass
class _Segment:
    """One floor's route as it is read: start, steps and the goal evidence since the last step."""

    start: str | None = None
    steps: list[tuple[str, ...]] = field(default_factory=list)
    goal: str | None = None  # "left", "right" or "F"
    goal_strong: bool = False
    unsure: bool = False
    elevator: bool = False  # the segment leads to an elevator ("the elevator is on your left")
    start_clause: int = -1  # clause in which a MOVE set the start

    @property
    def empty(self) -> bool:
        return self.start is None and not self.steps and self.goal is None

    def begin(self, start: str) -> None:
        if self.start is None:
            self.start = start

    def add(self, *step: str) -> None:
        self.steps.append(step)
        self.goal, self.goal_strong, self.unsure = None, False, False

    def passed(self, side: str) -> int:
        """Branches on ``side`` passed since the last other step ("skip the first right")."""
        count = 0
        for step in reversed(self.steps):
            if step != (_INT[side], "forward"):
                break
            count += 1
        return count

    def branches(self, side: str, passed: int, take: bool) -> None:
        for _ in range(max(passed, 0)):
            self.add(_INT[side], "forward")
        if take:
            self.add(_INT[side], side)

    def see_goal(self, where: str, strong: bool) -> None:
        if where == "F" and self.goal in {"left", "right"} and self.goal_strong:
            return  # "the last room on the right … stop in front of the sink"
        self.goal, self.goal_strong = where, strong

    def tokens(self, at_elevator: bool) -> tuple[str, ...]:
        goal = UNKNOWN
        if self.goal is not None and not (
            self.unsure and self.goal == "F" and not self.goal_strong
        ):
            goal = _GOAL[self.goal]
        elif at_elevator and not self.empty:
            goal = _GOAL["F"]
        start = self.start or UNKNOWN
        if start == UNKNOWN and not self.steps and goal == UNKNOWN:
            return (UNKNOWN,)
        return (start, *(t for step in self.steps for t in step), goal)


def build_plan(cues: list[Cue]) -> Plan:
    """The plan the cues of one utterance describe, read from ``[?]``; always a valid plan."""
    return _Reader(cues).read()


class _Reader:
    """One pass over the cues, keeping the segments read so far."""

    def __init__(self, cues: list[Cue]) -> None:
        self.cues = cues
        self.binds = bind(cues)
        self.bound = set(self.binds.values())
        self.done: list[tuple[str, ...]] = []
        self.seg = _Segment()
        self.just_rode = False  # a floor change closed the last segment (the new one may be empty)
        self.clause = 0
        self.clause_moved = -1  # clause that had a MOVE
        self.skip = False  # ignore the rest of the clause ("don't go into the library")
        self.seg_begin = 0  # index of the current segment's first cue

    def read(self) -> Plan:
        for i, cue in enumerate(self.cues):
            if cue.kind is CueKind.BOUNDARY:
                self.clause += 1
                self.skip = False
            elif cue.kind is CueKind.NEGATION:
                self.skip = True
            elif not self.skip:
                self._cue(i, cue)
        if self.seg.elevator:
            self._ride()
        self.done.append(self.seg.tokens(at_elevator=False))
        tokens: list[str] = []
        for n, seg in enumerate(self.done):
            tokens.extend(((CHANGE_FLOOR,) if n else ()) + seg)
        try:
            return Plan(tuple(tokens))
        except PlanError:  # pragma: no cover - segments are built valid; kept as a safety net
            return Plan.unknown()

    def _cue(self, i: int, cue: Cue) -> None:
        seg, kind = self.seg, cue.kind
        if kind is CueKind.MOVE:
            self._move()
        elif kind is CueKind.TURN:
            self._turn(i, cue)
        elif kind is CueKind.BACK:
            self._back(i)
        elif kind is CueKind.PASS:
            side = cue.side or self._next_turn_side(i)
            if side is not None:
                seg.begin("forward")
                seg.branches(side, cue.n or 1, take=False)
        elif kind is CueKind.ELBOW:
            seg.begin(UNKNOWN)  # "the hallway bends left": where from is not said
            seg.add("elbow", cue.side or "either")
        elif kind is CueKind.PLACE and i not in self.bound:
            self._place(i, cue)
        elif kind is CueKind.GOAL:
            if cue.flag == "move" or (cue.flag == "weak" and cue.side == "F"):
                seg.begin("forward")  # "through the door", "until you reach …": driving on
            seg.see_goal(cue.side or "F", strong=cue.flag != "weak")
        elif kind is CueKind.UNSURE:
            seg.unsure = not seg.empty
            if seg.goal == "F":
                seg.goal = None  # "it's around there somewhere": no goal after all
            self.skip = True  # "I don't know how to get to the lab": nothing more in the clause
        elif kind is CueKind.ELEVATOR_AT and self.just_rode and seg.empty:
            pass  # "ride it up … once you're up the elevator": the same elevator
        elif kind is CueKind.ELEVATOR_AT:
            seg.elevator = True
            if cue.flag == "to":
                seg.begin("forward")
                seg.see_goal("F", strong=False)
        elif kind is CueKind.RIDE or (kind is CueKind.OFF_ELEVATOR and cue.flag == "strong"):
            if self.just_rode and not seg.steps and not seg.goal_strong:
                self.seg = _Segment()  # "ride up, you'll go by …, off the elevator": one ride
            else:
                if kind is CueKind.RIDE and self._only_going(i):
                    self.seg = _Segment()  # "go take the elevator", "going down to level 2"
                self._ride()
            self.seg_begin = i + 1
        elif kind is CueKind.OFF_ELEVATOR and cue.flag == "when":
            if not self.done and not self.just_rode and self._nothing_but_going(i):
                self.seg = _Segment()  # "go up to level for, when you step out …": a ride said
                self._ride()  # in words the rules could not read, then getting out of it
                self.seg_begin = i + 1
            # (otherwise "when you step out, turn around": says when, not where to)
        elif kind is CueKind.OFF_ELEVATOR and not (self.just_rode and seg.empty):
            self._move()  # "get out of here" when no elevator was taken

    def _move(self) -> None:
        if self.seg.start is None:
            self.seg.start = "forward"
            self.seg.start_clause = self.clause
        self.clause_moved = self.clause

    def _only_going(self, i: int) -> bool:
        """Whether the segment so far is a bare "go" said just before the ride at cue ``i``."""
        said = [c for c in self.cues[self.seg_begin : i] if c.kind is not CueKind.BOUNDARY]
        return len(said) == 1 and said[0].kind is CueKind.MOVE and said[0].flag == ""

    def _nothing_but_going(self, i: int) -> bool:
        """Whether the cues before cue ``i`` in this segment say nothing of the route but moving
        ("go up to level for", "you'll want to find an elevator and go to the fifth")."""
        said = self.cues[self.seg_begin : i]
        return all(c.kind in _NOT_ROUTE or (c.kind is CueKind.MOVE and not c.flag) for c in said)

    def _ride(self) -> None:
        self.done.append(self.seg.tokens(at_elevator=True))
        self.seg = _Segment()
        self.just_rode = True

    def _back(self, i: int) -> None:
        seg = self.seg
        if seg.start is None:
            seg.start = "turn-around"
        elif (seg.steps[-1:] or [(seg.start,)])[-1] == ("turn-around",):
            return  # said twice
        elif not seg.steps and seg.start == "forward" and self._lone_move_before(i):
            seg.start = "turn-around"  # "go … turn around" (a corrected "go straight"): one act
        else:
            seg.add("turn-around")

    def _turn(self, i: int, cue: Cue) -> None:
        seg = self.seg
        place_at = self.binds.get(i)
        if place_at is not None:
            place = self.cues[place_at]
            side = cue.side or place.side
            what = place.flag.split(":")[0]
            counted = what == "int" and (cue.n or place.n or 1) > 1
            seg.begin("forward" if counted else UNKNOWN)  # counting ("the second hall") drives on
            if what in {"elbow", "around"}:
                seg.add("elbow", side or "either")
            elif side is None:
                return
            elif what == "end":
                seg.add("end", side)
            else:
                seg.branches(side, self._to_pass(side, cue.n or place.n), take=True)
            return
        side = cue.side
        if side is None:
            if self._next_turn_side(i, adjacent=True) is not None or self._before_back(i):
                return  # "turn … turn left", "turn, face the other way": a restart
            side = self._last_pass_side(i)  # "pass the first left and take the next one"
            if side is None:
                seg.begin(UNKNOWN)  # "turn to the next doorway": which way is not said
                return
        if cue.flag == "complement" and self._after(i, CueKind.ELEVATOR_AT):
            seg.see_goal(side, strong=False)  # "there's an elevator to your right"
            return
        if cue.flag == "complement" and self.clause_moved != self.clause and i:
            return  # "a fireplace towards your right": no movement, so no turn (but "to your left")
        if cue.flag == "" and cue.n is None and self._only_a_verb_before(i):
            self.seg.start = side  # "go, uh, left", "head here left": the verb of this turn
            return
        self._take(side, cue.n, complement=cue.flag == "complement")

    def _only_a_verb_before(self, i: int) -> bool:
        """Whether the segment so far is a single moving word said just before the bare side at
        cue ``i``, in the same clause ("go, uh, left", "head here left"); not "go straight, …"
        nor "walk down the hall, take a left" (a turn said with a verb of its own)."""
        said = self.cues[self.seg_begin : i]
        return (
            len(said) == 1
            and said[0].kind is CueKind.MOVE
            and said[0].flag == ""
            and not self.seg.steps
            and self.seg.start == "forward"
        )

    def _to_pass(self, side: str, ordinal: int | None) -> int:
        """Branches to pass before taking the ``ordinal``-th one (some may be passed already)."""
        if ordinal is None:
            return 0
        return max(ordinal - 1 - self.seg.passed(side), 0)

    def _take(self, side: str, n: int | None, *, complement: bool) -> None:
        seg = self.seg
        moved_now = seg.start_clause == self.clause and not seg.steps
        if seg.start is None and n is None:
            seg.start = side
        elif complement and moved_now and seg.start == "forward":
            seg.start = side  # "head down the hall to the left"
        else:
            seg.begin("forward")
            seg.branches(side, self._to_pass(side, n), take=True)

    def _lone_move_before(self, i: int) -> bool:
        """Whether cue ``i`` follows a single MOVE word that started the utterance."""
        first = self.cues[0]
        return i == 1 and first.kind is CueKind.MOVE and first.flag == ""  # not "go straight"

    def _after(self, i: int, kind: CueKind) -> bool:
        """Whether the cue before ``i`` (in the same clause) is of ``kind``."""
        return i > 0 and self.cues[i - 1].kind is kind

    def _right_after_step(self, i: int) -> bool:
        """Whether the step-ish cue just before cue ``i`` made the last step (within a clause)."""
        clauses = 0
        for cue in reversed(self.cues[:i]):
            if cue.kind is CueKind.BOUNDARY:
                clauses += 1
            elif cue.kind in STEPISH or cue.kind is CueKind.PLACE:
                return clauses <= 1
        return False

    def _passes_at(self, i: int) -> bool:
        """Whether the place at cue ``i`` is driven past: "… keep going straight", "ignore it"."""
        before = self.cues[i - 1] if i else None
        if before is not None and before.kind is CueKind.MOVE and before.flag == "pass":
            return True  # "stay straight when a corridor opens on your left"
        clauses = 0
        for cue in self.cues[i + 1 :]:
            if cue.kind is CueKind.BOUNDARY:
                clauses += 1
                if clauses > 1:
                    return False
            elif cue.kind is CueKind.MOVE:
                return cue.flag == "pass"
            elif cue.kind is not CueKind.IGNORE:
                return False
        return False

    def _place(self, i: int, cue: Cue) -> None:
        what, _, to = cue.flag.partition(":")
        seg = self.seg
        if what == "landmark":
            return  # "at the water cooler" with no turn there says nothing
        if what == "around":
            same = to == "it" and cue.side is None and seg.steps and seg.steps[-1][0] == "elbow"
            if not (same and self._right_after_step(i)):
                seg.begin(UNKNOWN)  # (not "the hall bends left, follow it around": the same)
                seg.add("elbow", cue.side or "either")
        elif what == "int" and cue.side is not None and self._passes_at(i):
            seg.begin(UNKNOWN)  # "at the first hallway on your left keep going straight"
            seg.branches(cue.side, 1, take=False)
        elif what == "int" and cue.side is not None and self.clause_moved == self.clause:
            self._take(cue.side, None, complement=True)  # "go down the hallway on the right"
        elif what in {"end", "elbow"} or to:
            # "to the end" drives there; "at the end, …" is a place said before any movement
            seg.begin("forward" if to == "to" else UNKNOWN)
            seg.see_goal("F", strong=False)

    def _last_pass_side(self, i: int) -> str | None:
        for cue in reversed(self.cues[:i]):
            if cue.kind is CueKind.PASS and cue.side is not None:
                return cue.side
            if cue.kind in STEPISH:
                return None
        return None

    def _before_back(self, i: int) -> bool:
        """Whether a bare "turn" is followed by turning around or driving on ("turn, go on")."""
        following = [c for c in self.cues[i + 1 : i + 3] if c.kind is not CueKind.BOUNDARY]
        return bool(following) and following[0].kind in {CueKind.BACK, CueKind.MOVE}

    def _next_turn_side(self, i: int, *, adjacent: bool = False) -> str | None:
        """Side of the next turn after cue ``i`` (only the very next cue when ``adjacent``)."""
        for cue in self.cues[i + 1 :]:
            if cue.kind is CueKind.TURN and cue.side is not None:
                return cue.side
            if adjacent and cue.kind not in {CueKind.BOUNDARY, CueKind.MOVE}:
                return None
        return None
