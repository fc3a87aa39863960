"""The training augmentation's geometry (paper §VI-A): crops cut from the stored larger crops for
a robot rotated and shifted sideways from the stored pose, the stored goals seen from that robot,
and maps mirrored left ↔ right. Batched torch functions; :mod:`dialnav.train.nav` draws the
rotations, shifts and flips.
"""

from __future__ import annotations

from typing import Any

from dialnav.data.nav.record import STORE_CROP
from dialnav.nav.cnn import MIRROR
from dialnav.nav.crop import CropConfig

__all__ = ["cut_crops", "mirror_maps", "move_goals"]


def cut_crops(torch: Any, stored: Any, out: CropConfig, rot: Any, shift: Any) -> Any:
    """Crops ``(B, 3, S, S)`` cut from stored crops for robots rotated by ``rot`` (rad) and shifted
    sideways by ``shift`` (m) from the stored pose; bilinear resampling."""
    b = stored.shape[0]
    half_in = STORE_CROP.half_extent
    scale = out.half_extent / half_in
    c, s = torch.cos(rot), torch.sin(rot)
    # Normalised image coords (u right = -y, v down = -x) of the new crop → the stored crop.
    theta = torch.zeros(b, 2, 3, dtype=stored.dtype)
    theta[:, 0, 0] = c * scale
    theta[:, 0, 1] = s * scale
    theta[:, 1, 0] = -s * scale
    theta[:, 1, 1] = c * scale
    theta[:, 0, 2] = -shift / half_in
    grid = torch.nn.functional.affine_grid(theta, (b, 3, out.size, out.size), align_corners=False)
    return torch.nn.functional.grid_sample(
        stored, grid, mode="bilinear", padding_mode="border", align_corners=False
    )


def move_goals(torch: Any, goals: Any, status: Any, rot: Any, shift: Any) -> Any:
    """Goals ``(B, 10, 2)`` seen from the rotated, shifted robot (failure goals stay at 0)."""
    c, s = torch.cos(rot)[:, None], torch.sin(rot)[:, None]
    x, y = goals[..., 0], goals[..., 1] - shift[:, None]
    moved = torch.stack([c * x + s * y, -s * x + c * y], dim=-1)
    return torch.where((status == 2)[..., None], torch.zeros_like(moved), moved)


def mirror_maps(torch: Any, crops: Any, goals: Any, status: Any, flip: Any) -> tuple[Any, Any, Any]:
    """Maps ``flip`` (bool ``(B,)``) mirrored left ↔ right as :data:`~dialnav.nav.cnn.MIRROR`
    says: crop columns reversed (columns run along -y), goal y negated, each command's labels
    taken from its mirror command."""
    order = torch.tensor(MIRROR)
    crops = torch.where(flip[:, None, None, None], crops.flip(-1), crops)
    mirrored = goals[:, order] * torch.tensor([1.0, -1.0])
    goals = torch.where(flip[:, None, None], mirrored, goals)
    status = torch.where(flip[:, None], status[:, order], status)
    return crops, goals, status
