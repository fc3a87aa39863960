"""How the navigation CNN's outputs become a status the executor can drive (SPEC §6).

The policy (:class:`~dialnav.nav.cnn.CnnPolicy`) reads the network through a :class:`CnnDecision`.
Its labels (``data.nav.labels``, the ``executor`` rule) say ``transition`` where the executor
turns: at a side branch once the branch is beside the robot, at a corner 1.5 m before it. Two
things remain between the network's arg-max and a status the executor can drive: the recording
drives face along hallways while a robot on the planner's path is turned, so each crop is read
along the hallway axis; and a side turn waits until its branch is within ``fire_ahead`` and no
more than ``fire_behind`` behind (see the model card). A corner command's failure is doubted
where the way ahead is seen free (:func:`free_ahead`). :data:`ARGMAX`
(``make_policy("cnn-argmax")``) is the network's plain reading, with the weights of its weighted
training divided back out of the posterior (:attr:`CnnDecision.unweight`, the prior of
:func:`log_weights`); :data:`MIRROR_ARGMAX` (``make_policy("cnn-mirror")``) the same of each
crop and its mirror image read together.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from dialnav.errors import ModelError
from dialnav.nav.crop import CHANNELS
from dialnav.nav.output import STATUSES, Status
from dialnav.plan.commands import COMMAND_NAMES

__all__ = ["ARGMAX", "MIRROR_ARGMAX", "CnnDecision", "free_ahead", "log_weights"]

F32Array = npt.NDArray[np.float32]

# The corner commands: the hallway ends at their intersection, so failure means "it ended here".
_CORNERS = tuple(n for n in COMMAND_NAMES if n.startswith(("elbow", "end")))


@dataclass(frozen=True, slots=True)
class CnnDecision:
    """How the network's outputs become a status (see
    :meth:`~dialnav.nav.cnn.CnnPolicy.predict_batch`); :data:`ARGMAX` is the plain arg-max of
    the unweighted status posterior on the crop as given."""

    align: bool = True  # read each crop turned to the hallway axis nearest the heading (the
    # recording drives face along hallways; a robot cutting a corner is turned up to 45°)
    fire_ahead: float | None = 1.5  # m; a side branch whose transition goal is farther ahead
    # than this is not beside the robot yet: its turn (int-L_left, int-R_right) and its pass
    # (int-L_forward, int-R_forward) wait, driving on (without it, 168 of 207 development
    # trials instead of 197: turns fired early enough to aim at a wall)
    fire_behind: float | None = 1.0  # m; … and one whose goal is farther behind than this was
    # passed already: its turn and its pass wait too. Just past the corner of a T, the hallway
    # the robot came up lies ~1.7 m behind it on the side it turned to, and networks trained on
    # turned crops call it that side's branch (with it, their 3 seeds drive 1,073 of 3 × 363
    # development trials instead of 1,060; v5 358 either way; see the model card, round 11)
    failure_within: float | None = 6.2  # m; a corner command's failure (the hallway ends
    # without its corner) counts only where the way straight ahead (``2 × band`` crop cells
    # about the centre, along the hallway axis) is known free for less than this; farther (6.2
    # m: free to the crop's edge) the hallway is not seen to end and the output reads forward.
    # v3 voted failure with the hallway free to the crop's edge at the 2 development
    # cannot_follow elbow_right failures of the rotated suite (see the model card, round 7)
    doubt_goal: float = 2.0  # m straight ahead along the hallway axis: where such a doubted
    # failure drives (the network's goal there is about the robot: it would stand still)
    doubt_commands: tuple[str, ...] = _CORNERS  # whose failure is doubted so; with every
    # command but int-B_backward and 5 m, dead-end failure recall per frame fell below 95%
    band: int = 2  # crop cells each side of the centre column (2 × 0.2 m: the robot's width)
    mirror: bool = False  # also read each crop mirrored left ↔ right with the mirrored command
    # and average the two readings' status logits and goals (one network call of twice the
    # batch). Off by default: with v3 it gains per frame, but held out it navigated one real-map
    # trial fewer (8 of 26 against 9) and as many test-building trials (see the model card)
    unweight: tuple[Status, ...] = ()  # statuses whose training cross-entropy weight (the
    # artefact's ``status_weights``, per command) is divided back out of the network's posterior:
    # logit − log w. Weighted training makes the arg-max say an up-weighted status (transition)
    # too often per frame; :data:`ARGMAX` divides forward's and transition's out (failure keeps
    # its weight: it buys dead-end recall). Driving does not: the executor needs its transition
    # votes early, and with them divided out 3 development trials fewer reached their hallway
    # (see the model card, round 8). An artefact without ``status_weights`` is read as it is.


# The network's own reading: arg-max of its unweighted posterior, crops as given
# (``make_policy("cnn-argmax")``).
_UNWEIGHTED = (Status.FORWARD, Status.TRANSITION)
ARGMAX = CnnDecision(
    align=False, fire_ahead=None, fire_behind=None, failure_within=None, unweight=_UNWEIGHTED
)
# The same of the crop and its mirror image read together (``make_policy("cnn-mirror")``).
MIRROR_ARGMAX = replace(ARGMAX, mirror=True)


def free_ahead(crop: F32Array, band: int, resolution: float) -> float:
    """How far (m) the way straight ahead of the robot is known free: crop rows above the
    centre, nearest first, while one of the ``2 × band`` cells about the centre column is mostly
    free (walls are not looked for: one two map cells thick fills only part of a crop cell, and
    a slightly turned hallway's side wall crosses the band). The crop's half size when free to
    its edge."""
    n = crop.shape[-1] // 2
    ahead = crop[CHANNELS.index("free"), n - 1 :: -1, n - band : n + band]  # rows nearest first
    blocked = np.flatnonzero(~(ahead > 0.5).any(axis=1))
    return float(blocked[0] if len(blocked) else n) * resolution


def log_weights(info: dict[str, Any], unweight: Sequence[Status]) -> F32Array:
    """``(10, 3)``: log of the training's status weight (``info["status_weights"]``) of each
    command × status for the statuses in ``unweight``, 0 elsewhere (and for an artefact without
    them); a :class:`ModelError` for weights of another shape or not all > 0."""
    out = np.zeros((len(COMMAND_NAMES), len(STATUSES)), dtype=np.float32)
    if "status_weights" not in info:
        return out
    weights = np.asarray(info["status_weights"], dtype=np.float32)
    if weights.shape != out.shape or not (weights > 0).all():
        raise ModelError(
            f"status_weights of shape {weights.shape} (or not all > 0), expected positive"
            f" weights of shape {out.shape}"
        )
    cols = [STATUSES.index(s) for s in unweight]
    out[:, cols] = np.log(weights)[:, cols]
    return out
