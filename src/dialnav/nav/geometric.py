"""A non-learned policy that reads the crop directly, in the frame of the hallway (the baseline).

Office walls are rectilinear, so the crop's wall edges give the hallway's axis (their gradient
orientations, averaged modulo 90°). Along that axis the policy probes free space with straight
rays, as a person looking down a hallway would:

- the *wall lines* beside the robot (lateral rays, a low percentile over a short stretch so a
  branch beside the robot does not move them) give the hallway's centreline and half width;
- *forward* (and *backward*) is available when free space runs on along the hallway far enough
  for a goal with ``end_clearance`` beyond it; its goal sits on the centreline. A passage
  narrower than ``min_width`` through a wall across the hallway (``door_depth`` and more beyond
  it) is a door, not the hallway going on; and free space ahead that ends at the far wall of the
  open space a branch leaves from (a crossing hallway, a lobby) is that junction, not forward;
- a *left* (or *right*) branch is a stretch of the hallway, at least ``min_width`` long, where
  free space reaches ``branch_depth`` past the wall line; it counts while its centre is between
  ``fire_behind`` behind and ``fire_ahead`` ahead of the robot, so the status turns to
  ``transition`` at the junction, not metres before it, and a branch just passed is gone; where
  the hallway ends (no ``forward``) a branch up to ``end_behind`` behind still counts, since
  nothing lies ahead that it could be confused with.

A branch is classified by where it leaves the hallway rather than by the bearing of its goal, so a
hallway bending round a square corner is never read as ``forward``; but where the hallway ends
ahead and a passage as wide as a hallway leaves that end at ``bend_min_deg``–``bend_max_deg``
off the axis (real buildings bend 30–45° with no junction there), the hallway *bends* on: that is
``forward`` (and an ``elbow`` command the way it bends takes a bend of ``elbow_bend_deg`` or more
as its elbow). The paper's rule
(:func:`dialnav.nav.semantics.decide`) then turns the available directions into a status; an
``elbow`` command also accepts a corner that shows an opening on the other side as well (a door or
a recess at an elbow is common; a hallway that ends is never read as going on), and an ``end`` or
``elbow`` command, where the hallway does not go on, counts the way back even where it is out of
view (the robot arrived from there: a stem entered at a slant, a back not yet mapped, would
otherwise make a T's end or a corner no end at all). Inside a junction
whose far wall is ahead, a command whose side is not there (yet: a jogged crossing's other half
lies further on) drives on into the junction instead of failing; a turn is only ever to the side
the command names.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from dialnav.errors import ConfigError, require_positive
from dialnav.nav.axis import HallwayFrame, hallway_axis
from dialnav.nav.crop import CropConfig
from dialnav.nav.output import NavOutput, Status
from dialnav.nav.policy import check_crops, one_hot, register_policy
from dialnav.nav.semantics import Direction, decide, turn_command
from dialnav.plan import Command

__all__ = ["GeometricConfig", "GeometricPolicy"]

F32Array = npt.NDArray[np.float32]
F64Array = npt.NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class GeometricConfig:
    """Thresholds of the hallway-frame probing policy (metres unless named otherwise)."""

    step: float = 0.1  # spacing of samples along a probe
    max_range: float = 4.9  # goals lie at most this far (labels use positions within 5 m)
    min_range: float = 1.0  # a forward/backward goal at least this far along the hallway
    end_clearance: float = 1.2  # free space needed beyond a forward goal: nearer walls end it
    wall_window: float = 1.5  # the wall lines are read over ± this along the hallway
    wall_percentile: float = 25.0  # low percentile of lateral reach: openings don't move walls
    max_half_width: float = 3.0  # wall lines farther than this are open space
    min_width: float = 1.0  # a branch's opening along the hallway (doors are narrower)
    branch_depth: float = 1.5  # free space past the wall line that makes a branch (not a recess)
    fire_ahead: float = 1.5  # a branch counts once its centre is this close ahead …
    fire_behind: float = 0.8  # … until it is this far behind
    end_behind: float = 2.0  # … or this far where the hallway ends: a robot that drove on to
    # the end wall (past a junction whose crossing hallway jogs) still stands at that junction
    scan_behind: float = 4.0  # openings are traced from this far behind (their full extent)
    lane_spacing: float = 0.1  # parallel forward probes across the hallway, this far apart
    passage: float = 0.6  # the narrowest band of probes that counts as the hallway going on
    door_tolerance: float = 0.4  # a narrow band walled in at equal distances (±this) is a door
    door_depth: float = 0.5  # … reaching this much farther than the wall it is in
    open_margin: float = 0.3  # free space this far past a wall line is open (a junction's)
    axis_sigma: float = 3.0  # Gaussian weight radius of wall edges for the axis estimate
    occupied_blocks: float = 0.2  # a probe stops in a cell at least this occupied …
    unknown_blocks: float = 0.6  # … or at least this unknown
    bend_min_deg: float = 10.0  # where the hallway ends ahead, a passage leaving at this …
    bend_max_deg: float = 50.0  # … to this angle off its axis is the hallway bending on
    bend_step_deg: float = 2.0  # bearings tried, this far apart
    elbow_bend_deg: float = 30.0  # a bend at least this sharp is an elbow where one is asked for

    def __post_init__(self) -> None:
        if not 0.0 < self.min_range < self.max_range:
            raise ConfigError(
                f"need 0 < min_range < max_range, got {self.min_range}, {self.max_range}"
            )
        if not 0.0 < self.step <= 0.5:
            raise ConfigError(f"step must be in (0, 0.5] m, got {self.step}")
        if not 0.0 <= self.wall_percentile <= 100.0:
            raise ConfigError(f"wall_percentile must be in [0, 100], got {self.wall_percentile}")
        require_positive(
            self,
            (
                "min_width",
                "branch_depth",
                "max_half_width",
                "lane_spacing",
                "passage",
                "axis_sigma",
                "end_behind",
                "door_depth",
                "open_margin",
            ),
        )


# Lanes beside a narrow passage that are read for the wall it is in (a door's jambs, seen
# obliquely, stop lanes nearer it at in-between distances).
_JAMB_LANES = 3


def _runs(mask: npt.NDArray[np.bool_]) -> list[tuple[int, int]]:
    """``(start, stop)`` index ranges of the True runs of a 1-D mask."""
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True))


@register_policy("geometric")
@dataclass(frozen=True)
class GeometricPolicy:
    """Hallway-frame probing baseline behind the :class:`~dialnav.nav.policy.NavPolicy` contract."""

    config: GeometricConfig = field(default_factory=GeometricConfig)
    crop: CropConfig = field(default_factory=CropConfig)

    @property
    def crop_config(self) -> CropConfig:
        """The crop this policy reads."""
        return self.crop

    def goals(self, crop: F32Array) -> dict[Direction, tuple[float, float]]:
        """The goal (robot frame) of each direction available at the robot's position."""
        return self._read(crop)[0]

    def _read(
        self, crop: F32Array
    ) -> tuple[
        dict[Direction, tuple[float, float]], tuple[float, float] | None, tuple[Direction, float]
    ]:
        """:meth:`goals`; a goal on into the junction ahead when the hallway ends in one (free
        space straight on that only leads to the junction's far wall); and, where ``forward``
        goes on round a bend, the side it bends to and by how much (radians; else ``0``)."""
        cfg = self.config
        axis = hallway_axis(crop, self.crop, cfg.axis_sigma)
        probe = HallwayFrame(
            crop,
            self.crop,
            axis,
            step=cfg.step,
            occupied_blocks=cfg.occupied_blocks,
            unknown_blocks=cfg.unknown_blocks,
        )
        vc, half = probe.wall_lines(cfg.wall_window, cfg.wall_percentile, cfg.max_half_width)
        out: dict[Direction, tuple[float, float]] = {}
        reach = {}  # free distance straight on along the hallway, per direction
        for direction, sign in ((Direction.FORWARD, 1.0), (Direction.BACKWARD, -1.0)):
            found = self._along(probe, vc, half, sign)
            if found is not None:
                out[direction], reach[direction] = found
        branches = self._branches(probe, vc, half, Direction.FORWARD in out)
        ahead = reach.get(Direction.FORWARD, math.inf)
        interior = None
        bent: tuple[Direction, float] = (Direction.FORWARD, 0.0)
        if ahead < cfg.max_range + cfg.end_clearance and any(
            closes + cfg.end_clearance >= ahead for _, closes in branches.values()
        ):
            # The free space ahead ends in the junction a branch leaves from: the wall seen
            # ahead is the far side of a crossing hallway (or of a lobby), not the hallway
            # going on. It ends here, and a branch a little behind still counts.
            interior = out.pop(Direction.FORWARD)
            branches = self._branches(probe, vc, half, False)
        if Direction.FORWARD not in out and interior is None:
            bend = self._bend(probe, vc, half)
            if bend is not None:
                # The hallway bends on: what opens on the bend's side is the bend itself.
                out[Direction.FORWARD], side, angle = bend
                branches.pop(side, None)
                bent = (side, angle)
        out.update({d: goal for d, (goal, _) in branches.items()})
        return out, interior, bent

    def _bend(
        self, probe: HallwayFrame, vc: float, half: float
    ) -> tuple[tuple[float, float], Direction, float] | None:
        """The goal on round a bend ahead, the side it bends to and by how much (radians),
        where the hallway does not go straight on: from the middle of where it ends (half its
        width short of the wall ahead), a passage at least ``min_width`` wide leaving at
        ``bend_min_deg`` to ``bend_max_deg`` off the axis runs on at least as far as a forward
        goal needs past the hallway's own half width. Square corners fail this (the far wall
        is half a width ahead, so any slanted passage meets it within
        ``half / cos(bend_max_deg)``), and so do doors seen obliquely (narrower than
        ``min_width`` across the slant)."""
        cfg = self.config
        need = cfg.min_range + cfg.end_clearance + half
        # Where the wall ahead is, across the middle half of the hallway (not through a door).
        lanes = vc + np.linspace(-0.5, 0.5, 5) * half
        ahead = float(probe.reach(np.zeros_like(lanes), lanes, 1.0, 0.0, cfg.max_range).min())
        u0 = max(0.0, ahead - half)
        n = math.floor(half / cfg.lane_spacing)
        offsets = np.arange(-n, n + 1) * cfg.lane_spacing
        best: tuple[float, float, float, float] | None = None  # width, -|angle|, angle, offset
        for deg in np.arange(cfg.bend_min_deg, cfg.bend_max_deg + 1e-9, cfg.bend_step_deg):
            for angle in (math.radians(deg), -math.radians(deg)):
                du, dv = math.cos(angle), math.sin(angle)
                # Lanes parallel to the slant, side by side across it, through the pivot.
                reach = probe.reach(u0 - dv * offsets, vc + du * offsets, du, dv, need)
                for lo, hi in _runs(reach >= need):
                    width = (hi - lo) * cfg.lane_spacing
                    key = (width, -abs(angle), angle, float(offsets[lo:hi].mean()))
                    if width >= cfg.min_width and (best is None or key[:2] > best[:2]):
                        best = key
        if best is None:
            return None
        _, _, angle, offset = best
        du, dv = math.cos(angle), math.sin(angle)
        pu, pv = u0 - dv * offset, vc + du * offset  # the passage's middle at the pivot
        far = float(probe.reach(np.array([pu]), np.array([pv]), du, dv, cfg.max_range * 2)[0])
        along = min(far - cfg.end_clearance, cfg.max_range)
        gu, gv = pu + du * along, pv + dv * along
        scale = min(1.0, cfg.max_range / max(math.hypot(gu, gv), 1e-6))
        side = Direction.LEFT if angle > 0 else Direction.RIGHT
        return probe.to_robot(gu * scale, gv * scale), side, abs(angle)

    def _branches(
        self, probe: HallwayFrame, vc: float, half: float, goes_on: bool
    ) -> dict[Direction, tuple[tuple[float, float], float]]:
        """Each side's branch at the robot: its goal and where the open space it leaves from
        ends ahead (``u``, m). Where the hallway ``goes_on`` a branch counts until
        ``fire_behind`` behind the robot, where it ends until ``end_behind``."""
        behind = self.config.fire_behind if goes_on else self.config.end_behind
        out = {}
        for direction, sign in ((Direction.LEFT, 1.0), (Direction.RIGHT, -1.0)):
            found = self._branch(probe, vc, half, sign, behind)
            if found is not None:
                out[direction] = found
        return out

    def _along(
        self, probe: HallwayFrame, vc: float, half: float, sign: float
    ) -> tuple[tuple[float, float], float] | None:
        """The goal straight along the hallway (``sign`` +1 ahead, -1 behind), if it goes on,
        and how far the free space runs that way (m).

        Parallel probes cross the hallway ``lane_spacing`` apart. The hallway goes on where a band
        of them ``passage`` wide runs on — past clutter, which narrows it from one side — unless
        that band is narrower than ``min_width`` and walled in at the same distance on both
        sides: a door in a wall across the hallway, which leads into a room, not on."""
        cfg = self.config
        n = math.floor(half / cfg.lane_spacing)
        k = np.arange(-n, n + 1)
        lanes = (vc + k * cfg.lane_spacing).astype(np.float64)
        far = cfg.max_range + cfg.end_clearance
        need = cfg.min_range + cfg.end_clearance
        reach = probe.reach(np.zeros_like(lanes), lanes, sign, 0.0, far)
        band = min(len(lanes), math.ceil(cfg.passage / cfg.lane_spacing - 1e-9) + 1)
        runs = np.lib.stride_tricks.sliding_window_view(reach, band).min(axis=1)
        mid = np.arange(len(runs)) + 0.5 * (band - 1) - n  # band centres, in lanes from vc
        best = int(np.argmax(runs - 1e-3 * np.abs(mid)))  # ties: the band nearest the centre
        if runs[best] < need:
            return None
        # Widen to every lane beside the band that runs on about as far: a wall across the
        # hallway beyond ``need`` (the far side of a wide crossing hallway) is no passage.
        deep = max(need, float(runs[best]) - cfg.door_depth)
        lo, hi = best, best + band - 1
        while lo > 0 and reach[lo - 1] >= deep:
            lo -= 1
        while hi < len(lanes) - 1 and reach[hi + 1] >= deep:
            hi += 1
        if (hi - lo) * cfg.lane_spacing < cfg.min_width and lo > 0 and hi < len(lanes) - 1:
            jamb = _JAMB_LANES  # the wall's own distance: lanes past a door's jambs
            left, right = (
                float(reach[max(lo - jamb, 0) : lo].min()),
                float(reach[hi + 1 : hi + 1 + jamb].min()),
            )
            if min(left, right) >= cfg.min_range and abs(left - right) <= cfg.door_tolerance:
                return None
        u = sign * min(float(runs[best]) - cfg.end_clearance, cfg.max_range)
        v = vc + float(mid[best]) * cfg.lane_spacing
        v += probe.centre(u, v, 0.0, 1.0, 2.0 * half + 0.5)
        return probe.to_robot(u, v), float(runs[best])

    def _branch(
        self, probe: HallwayFrame, vc: float, half: float, sign: float, behind: float
    ) -> tuple[tuple[float, float], float] | None:
        """The goal down the nearest branch on one side (``sign`` +1 left, -1 right), if one
        leaves the hallway at the robot (its centre at most ``behind`` metres behind it), and
        where the open space around its mouth ends ahead (``u``, m): past the branch's far
        side for a plain hallway, the whole junction's or lobby's far wall otherwise."""
        cfg = self.config
        us = np.arange(-cfg.scan_behind, cfg.max_range + 1e-9, cfg.step)
        far = cfg.max_half_width + cfg.branch_depth + 1.0
        side = probe.reach(us, np.full_like(us, vc), 0.0, sign, far)
        wall = half  # the wall lines' distance from the centreline
        # Open beside the hallway: past its wall line, or (in open space, whose wall lines are
        # capped) near the cap.
        opened = side >= min(wall + cfg.open_margin, cfg.max_half_width - cfg.open_margin)
        best: tuple[float, float, int] | None = None
        for start, stop in _runs(side >= wall + cfg.branch_depth):
            if (stop - start) * cfg.step < cfg.min_width:
                continue
            ub = float(0.5 * (us[start] + us[stop - 1]))
            if not -behind <= ub <= cfg.fire_ahead:
                continue
            if best is not None and abs(ub) >= abs(best[0]):
                continue
            depth = float(np.median(side[start:stop]))
            limit = math.sqrt(max(cfg.max_range**2 - ub**2, 0.0)) - abs(vc)
            v = min(limit, depth - 0.6 if depth < far else math.inf)
            v = max(v, wall + 0.5)
            u = ub + probe.centre(ub, vc + sign * v, 1.0, 0.0, 2.0 * cfg.max_half_width)
            best = (u, vc + sign * v, stop)
        if best is None:
            return None
        end = best[2]
        while end < len(us) and opened[end]:
            end += 1
        return probe.to_robot(best[0], best[1]), float(us[end - 1])

    def predict(self, crop: F32Array, command: Command) -> NavOutput:
        """Goal and status for one crop and command."""
        return self.predict_batch(crop[None], [command])[0]

    def predict_batch(self, crops: F32Array, commands: Sequence[Command]) -> list[NavOutput]:
        """Goal and status for each crop and command (one at a time; probes are cheap)."""
        arr = check_crops(crops, self.crop, len(commands))
        one_hot(commands)  # validates the commands before any work
        out: list[NavOutput] = []
        goals: dict[Direction, tuple[float, float]] = {}
        interior: tuple[float, float] | None = None
        bent: tuple[Direction, float] = (Direction.FORWARD, 0.0)
        elbow_bend = math.radians(self.config.elbow_bend_deg)
        for i, (crop, command) in enumerate(zip(arr, commands, strict=True)):
            if i == 0 or not np.array_equal(crop, arr[i - 1]):  # one map, many commands: once
                goals, interior, bent = self._read(crop)
            kind, wanted = turn_command(command)
            seen = goals
            # An end or an elbow is arrived at from behind: the way back is there even if out
            # of view (a stem entered at a slant, a back wall the scan has not filled in yet).
            back = goals.get(Direction.BACKWARD, (-self.config.min_range, 0.0))
            if kind == "elbow" and bent[0] in wanted and bent[1] >= elbow_bend:
                # A sharp bend the way an elbow command asks is that elbow.
                seen = {bent[0]: goals[Direction.FORWARD], Direction.BACKWARD: back}
            elif kind in ("elbow", "end") and Direction.FORWARD not in goals:
                seen = {**goals, Direction.BACKWARD: back}
                if kind == "elbow":
                    # A corner with an opening on its other side still bends the way it is
                    # asked.
                    seen = {d: p for d, p in seen.items() if d in wanted or d is Direction.BACKWARD}
            decided = decide(command, seen)
            if decided.status is Status.FAILURE and interior is not None:
                # Not here (a jogged crossing's other side may lie further on): drive on into
                # the junction, never out of the side the command did not ask for.
                decided = NavOutput(*interior, Status.FORWARD)
            out.append(decided)
        return out
