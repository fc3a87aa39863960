"""Map noise for training crops: what each artefact may and may not change."""

from __future__ import annotations

import numpy as np
import pytest

from dialnav.errors import ConfigError

torch = pytest.importorskip("torch")

from dialnav.train.nav_noise import MapNoise, add_map_noise  # noqa: E402 - after the skip

S = 64
RES = 0.2


def _radius() -> np.ndarray:
    """Each crop cell's distance from the robot's cell, in cells."""
    yy, xx = np.mgrid[0:S, 0:S]
    return np.hypot(yy - (S - 1) / 2, xx - (S - 1) / 2)


def _room(radius_cells: float = 10.0, wall: float = 0.3) -> object:
    """Batch of 8 crops: free disc about the robot, a mapped wall ring around it, unknown beyond."""
    r = _radius()
    free = (r < radius_cells).astype(np.float32)
    ring = (r >= radius_cells) & (r < radius_cells + 1.5)
    occ = np.where(ring, wall, 0.0).astype(np.float32)
    free = np.where(ring, 1.0 - wall, free).astype(np.float32)
    unknown = 1.0 - free - occ
    crop = np.stack([unknown, free, occ])[None].repeat(8, axis=0)
    return torch.from_numpy(crop.astype(np.float32))


def test_no_share_leaves_crops_alone() -> None:
    crops = _room()
    out = add_map_noise(torch, crops, MapNoise(), RES, np.random.default_rng(0))
    assert torch.equal(out, crops)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fractions_stay_fractions_and_walls_stay(seed: int) -> None:
    crops = _room()
    out = add_map_noise(torch, crops, MapNoise(share=1.0), RES, np.random.default_rng(seed))
    assert out.shape == crops.shape
    assert float(out.min()) >= -1e-6
    assert float(out.max()) <= 1.0 + 1e-6
    assert torch.allclose(out.sum(1), torch.ones(8, S, S), atol=1e-5)
    assert bool((out[:, 2] >= crops[:, 2] - 1e-6).all())  # no mapped wall is erased
    assert not torch.equal(out, crops)


def test_leaked_rays_stop_at_a_mapped_wall() -> None:
    crops = _room()
    cfg = MapNoise(share=1.0, rays=24, ray_min_m=0.0, clutter=0.0, ragged=0.0)
    out = add_map_noise(torch, crops, cfg, RES, np.random.default_rng(3))
    beyond = torch.from_numpy(_radius() >= 11.5)
    assert torch.equal(out[:, 1][:, beyond], crops[:, 1][:, beyond])


def test_rays_past_ray_min_leak_through_walls_nearer_than_it() -> None:
    crops = _room(radius_cells=4.0)
    cfg = MapNoise(share=1.0, rays=24, ray_min_m=3.0, clutter=0.0, ragged=0.0)
    out = add_map_noise(torch, crops, cfg, RES, np.random.default_rng(4))
    beyond = torch.from_numpy(_radius() >= 6.0)
    gained = out[:, 1][:, beyond] - crops[:, 1][:, beyond]
    assert float(gained.max()) > 0.5  # a thin free spike reaches into the unknown
    assert float(gained.mean()) < 0.05  # … and stays thin


def test_clutter_keeps_the_robots_own_cell_clear() -> None:
    crops = _room(radius_cells=20.0)
    cfg = MapNoise(share=1.0, rays=0, clutter=1.0, clear_m=1.0, ragged=0.0)
    out = add_map_noise(torch, crops, cfg, RES, np.random.default_rng(5))
    near = torch.from_numpy(_radius() * RES < 1.0)
    assert torch.equal(out[:, 2][:, near], crops[:, 2][:, near])
    assert float((out[:, 2] - crops[:, 2]).max()) >= 0.3  # specks elsewhere


def test_the_same_generator_draws_the_same_noise() -> None:
    crops = _room()
    a = add_map_noise(torch, crops, MapNoise(share=0.7), RES, np.random.default_rng(9))
    b = add_map_noise(torch, crops, MapNoise(share=0.7), RES, np.random.default_rng(9))
    assert torch.equal(a, b)


@pytest.mark.parametrize(
    "kwargs", [{"share": 1.5}, {"clutter": -0.1}, {"ragged": 2.0}, {"rays": -1}, {"clear_m": -1}]
)
def test_bad_noise_config_is_refused(kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigError, match="map noise"):
        MapNoise(**kwargs)  # type: ignore[arg-type]
