"""Navigation policy (SPEC §6): from a robot-centred map crop and a command to a goal and status.

``crop_grid(grid, pose)`` makes the crop; ``make_policy("cnn")`` (shipped ONNX weights) or
``make_policy("geometric")`` (ray casting, no weights) reads it::

    policy = make_policy("geometric")
    out = policy.predict(crop_grid(grid, pose, policy.crop_config), Command.from_name("end_left"))
    out.status, out.goal_pose(pose)
"""

from dialnav.nav.axis import hallway_axis
from dialnav.nav.check import check_policy, hallway_crop
from dialnav.nav.cnn import DEFAULT_MODEL, CnnPolicy
from dialnav.nav.crop import CHANNELS, CropConfig, crop_grid, crop_to_local, local_to_crop
from dialnav.nav.geometric import GeometricConfig, GeometricPolicy
from dialnav.nav.output import STATUSES, NavOutput, Status
from dialnav.nav.policy import POLICIES, NavPolicy, make_policy, one_hot, register_policy
from dialnav.nav.semantics import DIRECTIONS, Direction, decide, direction_of, intersection_types

__all__ = [
    "CHANNELS",
    "DEFAULT_MODEL",
    "DIRECTIONS",
    "POLICIES",
    "STATUSES",
    "CnnPolicy",
    "CropConfig",
    "Direction",
    "GeometricConfig",
    "GeometricPolicy",
    "NavOutput",
    "NavPolicy",
    "Status",
    "check_policy",
    "crop_grid",
    "crop_to_local",
    "decide",
    "direction_of",
    "hallway_axis",
    "hallway_crop",
    "intersection_types",
    "local_to_crop",
    "make_policy",
    "one_hot",
    "register_policy",
]
