"""Pictures of navigation-policy crops: the map around the robot, its true and predicted goals.

Crops are drawn as the policy sees them — robot at the centre facing up, free white, occupied
black, unknown grey — with the robot as a blue triangle, the true goal as a green disc and the
predicted goal as a red ring; the caption names the command and the true → predicted status.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from dialnav._optional import require
from dialnav.nav.crop import CropConfig, local_to_crop

__all__ = ["CropExample", "render_crop", "render_examples"]

RGB = npt.NDArray[np.uint8]


@dataclass(frozen=True, slots=True, eq=False)
class CropExample:
    """One crop with the command, true and predicted goals (m, robot frame) and statuses."""

    crop: npt.NDArray[np.float32]  # (3, S, S) unknown / free / occupied
    command: str
    true_goal: tuple[float, float]
    true_status: str
    pred_goal: tuple[float, float]
    pred_status: str


def render_crop(crop: npt.NDArray[np.float32], scale: int = 4) -> RGB:
    """An ``(S·scale, S·scale, 3)`` image of a crop (grey unknown, white free, black occupied)."""
    unknown, free = crop[0], crop[1]
    grey = np.clip(160.0 * unknown + 255.0 * free, 0, 255).astype(np.uint8)
    img = np.repeat(grey[:, :, None], 3, axis=2)
    return np.ascontiguousarray(np.repeat(np.repeat(img, scale, axis=0), scale, axis=1))


def render_examples(
    examples: Sequence[CropExample], config: CropConfig, columns: int = 6, scale: int = 4
) -> RGB:
    """A grid of annotated crops, ``columns`` per row."""
    image = require("PIL.Image", "sim")
    draw_mod = require("PIL.ImageDraw", "sim")
    side = config.size * scale
    caption = 30
    rows = max(1, -(-len(examples) // columns))
    canvas = image.new("RGB", (columns * side, rows * (side + caption)), (255, 255, 255))
    draw = draw_mod.Draw(canvas)

    def px(x: float, y: float, ox: int, oy: int) -> tuple[float, float]:
        row, col = local_to_crop(x, y, config)
        return ox + col * scale, oy + row * scale

    for k, ex in enumerate(examples):
        ox, oy = (k % columns) * side, (k // columns) * (side + caption)
        canvas.paste(image.fromarray(render_crop(ex.crop, scale), mode="RGB"), (ox, oy))
        tri = [px(0.5, 0.0, ox, oy), px(-0.3, 0.3, ox, oy), px(-0.3, -0.3, ox, oy)]
        draw.polygon(tri, fill=(40, 110, 255))
        gx, gy = px(*ex.true_goal, ox, oy)
        draw.ellipse([gx - 6, gy - 6, gx + 6, gy + 6], fill=(0, 170, 0))
        px_, py_ = px(*ex.pred_goal, ox, oy)
        draw.ellipse([px_ - 8, py_ - 8, px_ + 8, py_ + 8], outline=(230, 0, 0), width=3)
        ok = ex.true_status == ex.pred_status
        colour = (0, 120, 0) if ok else (200, 0, 0)
        draw.text((ox + 4, oy + side + 2), ex.command, fill=(0, 0, 0))
        draw.text((ox + 4, oy + side + 15), f"{ex.true_status} -> {ex.pred_status}", fill=colour)
        draw.rectangle([ox, oy, ox + side - 1, oy + side + caption - 1], outline=(200, 200, 200))
    return np.asarray(canvas, dtype=np.uint8)
