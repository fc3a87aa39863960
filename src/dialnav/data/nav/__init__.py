"""Training data for the navigation policy (SPEC §6, paper §VI-B): drive, record, auto-label, shard.

from dialnav.data.nav import NavDataConfig, build_dataset
manifest = build_dataset("data/nav", NavDataConfig(suite="office-train-v0", buildings=12))
"""

from dialnav.data.nav.build import SCENE_SUITES, NavDataConfig, build_dataset, scene_specs
from dialnav.data.nav.drive import (
    SOURCES,
    DriveConfig,
    Frame,
    MapSource,
    TrueMapSource,
    route_poses,
)
from dialnav.data.nav.labels import (
    LABEL_RULES,
    LabelConfig,
    available_goals,
    label_commands,
    label_drive,
)
from dialnav.data.nav.record import STORE_CROP, Recording, decode_crops, encode_crops, record_scene
from dialnav.data.nav.relabel import relabel_dataset
from dialnav.data.nav.scene import DRAWN, DriveScene, Hall, draw_halls, drawn_scene
from dialnav.data.nav.shards import DATA_FORMAT, load_manifest, load_shard, manifest_hash
from dialnav.data.nav.still import StillConfig, moving_mask

__all__ = [
    "DATA_FORMAT",
    "DRAWN",
    "LABEL_RULES",
    "SCENE_SUITES",
    "SOURCES",
    "STORE_CROP",
    "DriveConfig",
    "DriveScene",
    "Frame",
    "Hall",
    "LabelConfig",
    "MapSource",
    "NavDataConfig",
    "Recording",
    "StillConfig",
    "TrueMapSource",
    "available_goals",
    "build_dataset",
    "decode_crops",
    "draw_halls",
    "drawn_scene",
    "encode_crops",
    "label_commands",
    "label_drive",
    "load_manifest",
    "load_shard",
    "manifest_hash",
    "moving_mask",
    "record_scene",
    "relabel_dataset",
    "route_poses",
    "scene_specs",
]
