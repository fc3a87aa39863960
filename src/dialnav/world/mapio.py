"""ROS map_server maps: ``load_map(yaml)`` → :class:`World`, ``save_map(world, dir, stem)``.

The YAML keys are map_server's: ``image`` (relative to the YAML file), ``resolution`` (m/pixel),
``origin`` ``[x, y, yaw]`` of the bottom-left pixel, ``negate``, ``occupied_thresh``,
``free_thresh`` and optionally ``mode`` (``trinary`` default, ``scale``, ``raw``). Pixel ``p`` of
a ``maxval`` image has occupancy ``(maxval - p) / maxval`` (``p / maxval`` when negated); above
``occupied_thresh`` it is occupied, below ``free_thresh`` free, otherwise unknown (``trinary``) or
scaled to 1..99 (``scale``). Image row 0 is the top; grid row 0 is the bottom, as in ROS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml

from dialnav._atomic import write_atomic
from dialnav._optional import require
from dialnav.errors import MapFormatError
from dialnav.types import Int8Array, OccupancyGrid, Pose2D
from dialnav.world.pgm import encode_pgm, parse_pgm
from dialnav.world.world import World

__all__ = [
    "MODES",
    "MapMetadata",
    "exterior_mask",
    "load_map",
    "pixels_to_grid",
    "read_map_yaml",
    "save_map",
]

MODES = ("trinary", "scale", "raw")
_REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
# map_saver's pixel values and the thresholds that read them back unchanged.
FREE_PX, UNKNOWN_PX, OCCUPIED_PX = 254, 205, 0


@dataclass(frozen=True, slots=True)
class MapMetadata:
    """The validated contents of a map_server YAML file."""

    image: Path
    resolution: float
    origin: Pose2D
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: str = "trinary"


def _number(doc: dict[str, Any], key: str, where: str) -> float:
    value = doc[key]
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise MapFormatError(f"{where}: {key} must be a finite number, got {value!r}")
    return float(value)


def read_map_yaml(path: Path) -> MapMetadata:
    """Parse and validate a map_server YAML file (the image is not read)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise MapFormatError(f"cannot read map YAML {path}: {err}") from err
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise MapFormatError(f"{path}: not valid YAML ({err})") from err
    if not isinstance(doc, dict):
        raise MapFormatError(f"{path}: expected a mapping with keys {', '.join(_REQUIRED)}")
    missing = [k for k in _REQUIRED if k not in doc]
    if missing:
        raise MapFormatError(f"{path}: missing key(s) {', '.join(missing)}")
    res = _number(doc, "resolution", str(path))
    if res <= 0:
        raise MapFormatError(f"{path}: resolution must be > 0 m/pixel, got {res}")
    origin = doc["origin"]
    if (
        not isinstance(origin, list | tuple)
        or len(origin) != 3
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in origin)
        or not all(math.isfinite(v) for v in origin)
    ):
        raise MapFormatError(
            f"{path}: origin must be [x, y, yaw] (3 finite numbers), got {origin!r}"
        )
    if abs(float(origin[2])) > 1e-9:
        raise MapFormatError(f"{path}: origin yaw {origin[2]} is not supported; expected 0")
    occ, free = _number(doc, "occupied_thresh", str(path)), _number(doc, "free_thresh", str(path))
    if not 0.0 <= free <= occ <= 1.0:
        raise MapFormatError(
            f"{path}: thresholds must satisfy 0 <= free_thresh ({free}) <= occupied_thresh "
            f"({occ}) <= 1"
        )
    negate = doc["negate"]
    if negate not in (0, 1) or isinstance(negate, float):
        raise MapFormatError(f"{path}: negate must be 0 or 1, got {negate!r}")
    mode = doc.get("mode", "trinary")
    if mode not in MODES:
        raise MapFormatError(f"{path}: mode {mode!r} is not one of {', '.join(MODES)}")
    image = doc["image"]
    if not isinstance(image, str) or not image:
        raise MapFormatError(f"{path}: image must be a file name, got {image!r}")
    return MapMetadata(
        image=(path.parent / image) if not Path(image).is_absolute() else Path(image),
        resolution=res,
        origin=Pose2D(float(origin[0]), float(origin[1]), 0.0),
        negate=bool(negate),
        occupied_thresh=occ,
        free_thresh=free,
        mode=str(mode),
    )


def pixels_to_grid(
    pixels: npt.NDArray[Any], maxval: int, meta: MapMetadata, alpha: npt.NDArray[Any] | None = None
) -> Int8Array:
    """map_server's conversion of ``(H, W)`` grey pixels (row 0 at the top) to grid values."""
    grey = pixels.astype(np.float64)
    if meta.negate:
        grey = maxval - grey
    if meta.mode == "raw":
        raw = np.where(grey <= 100, grey, -1).astype(np.int8)
        return np.ascontiguousarray(raw[::-1])
    occ = (maxval - grey) / maxval
    out = np.full(grey.shape, -1, dtype=np.int8)
    if meta.mode == "scale":
        span = max(meta.occupied_thresh - meta.free_thresh, 1e-12)
        scaled = np.rint(1 + 98 * (occ - meta.free_thresh) / span).clip(1, 99).astype(np.int8)
        mid = alpha is None or alpha
        out = np.where(mid, scaled, out).astype(np.int8)
    out[occ > meta.occupied_thresh] = 100
    out[occ < meta.free_thresh] = 0
    return np.ascontiguousarray(out[::-1])


def _read_image(path: Path) -> tuple[npt.NDArray[Any], int, npt.NDArray[Any] | None]:
    """Grey pixels, their maxval, and an opaque-mask for images with alpha."""
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise MapFormatError(f"map image {path} cannot be read: {err.strerror or err}") from err
    if raw[:2] in (b"P5", b"P2"):
        pixels, maxval = parse_pgm(raw, str(path))
        return pixels, maxval, None
    image_mod = require("PIL.Image", "sim")
    try:
        with image_mod.open(path) as img:
            img.load()
            if img.mode in ("I;16", "I;16B", "I"):
                return np.asarray(img, dtype=np.int64).clip(0, 65535), 65535, None
            has_alpha = img.mode in ("LA", "RGBA", "PA") or "transparency" in img.info
            arr = np.asarray(img.convert("RGBA" if has_alpha else "RGB"), dtype=np.uint8)
    except (OSError, ValueError, SyntaxError) as err:
        raise MapFormatError(f"map image {path} is not a readable PGM or image: {err}") from err
    grey = arr[..., :3].mean(axis=2)
    alpha = arr[..., 3] > 0 if has_alpha else None
    return grey, 255, alpha


def exterior_mask(data: Int8Array, resolution: float, gap_m: float = 1.0) -> npt.NDArray[np.bool_]:
    """Free cells outside the building: reachable from the map border through openings wider
    than ``gap_m`` (so doorways and broken wall segments do not let the outside in)."""
    ndimage = require("scipy.ndimage", "sim")
    free = data == 0
    if not (free[0].any() or free[-1].any() or free[:, 0].any() or free[:, -1].any()):
        return np.zeros_like(free)  # nothing free on the border: nothing free is outside
    r = max(1, round(gap_m / 2 / resolution))
    size = 2 * r + 1  # square windows: separable, so cheap on big maps
    padded = np.pad(free, r + 1, constant_values=True)  # beyond the image counts as outside
    core = ndimage.minimum_filter(padded.view(np.uint8), size=size)[r + 1 : -r - 1, r + 1 : -r - 1]
    labels, _ = ndimage.label(core)
    border = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    reached = np.isin(labels, border[border > 0]).view(np.uint8)
    grown = ndimage.maximum_filter(reached, size=size + 2) > 0
    outside: npt.NDArray[np.bool_] = grown & free
    return outside


def load_map(yaml_path: str | Path, *, exterior: bool = True) -> World:
    """A map_server map (YAML + PGM/PNG) as a :class:`World` named after the YAML file.

    With ``exterior`` (the default) free space connected to the image border through openings
    wider than 1 m is marked unknown: maps drawn as plans (white outside the walls) then keep
    the outside of the building out of free space, as SLAM maps do.
    """
    path = Path(yaml_path)
    meta = read_map_yaml(path)
    if not meta.image.is_file():
        raise MapFormatError(f"{path}: image file {meta.image} does not exist")
    pixels, maxval, alpha = _read_image(meta.image)
    data = pixels_to_grid(pixels, maxval, meta, alpha)
    n_exterior = 0
    if exterior:
        outside = exterior_mask(data, meta.resolution)
        n_exterior = int(np.count_nonzero(outside))
        data[outside] = OccupancyGrid.UNKNOWN
    grid = OccupancyGrid(data, meta.resolution, meta.origin)
    info: dict[str, object] = {
        "source": str(path),
        "image": str(meta.image),
        "mode": meta.mode,
        "negate": int(meta.negate),
        "occupied_thresh": meta.occupied_thresh,
        "free_thresh": meta.free_thresh,
        "exterior_cells": n_exterior,
    }
    return World(path.stem, grid, info)


def save_map(world: World, out_dir: str | Path, stem: str) -> Path:
    """Write ``stem.pgm`` + ``stem.yaml`` (trinary, map_saver's values) into ``out_dir``.

    Cells >= 65 are written occupied, 0..25 free, the rest unknown. Each file is written to a
    temporary name and renamed, the image first, so a reader never sees a half-written map.
    Returns the YAML path.
    """
    out = Path(out_dir)
    if not stem or "/" in stem or stem.startswith("."):
        raise MapFormatError(f"map stem {stem!r} must be a plain file name")
    out.mkdir(parents=True, exist_ok=True)
    data = world.grid.data
    px = np.full(data.shape, UNKNOWN_PX, dtype=np.uint8)
    px[(data >= 0) & (data <= 25)] = FREE_PX
    px[data >= 65] = OCCUPIED_PX
    write_atomic(out / f"{stem}.pgm", encode_pgm(px[::-1]))
    o = world.grid.origin
    doc = {
        "image": f"{stem}.pgm",
        "resolution": float(world.resolution),
        "origin": [float(o.x), float(o.y), 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "mode": "trinary",
    }
    text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None)
    yaml_path = out / f"{stem}.yaml"
    write_atomic(yaml_path, text.encode("utf-8"))
    return yaml_path
