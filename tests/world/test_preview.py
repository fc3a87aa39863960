from __future__ import annotations

import numpy as np
from tests.world.shapes import TEE, corridor_world

from dialnav.viz import render_map, save_png
from dialnav.viz.maps import KIND_COLOURS
from dialnav.world.topology import extract_topology


def test_render_colours_north_up_and_graph(tmp_path):
    w = corridor_world(TEE)
    plain = render_map(w)
    assert plain.shape == (w.grid.height, w.grid.width, 3)
    data = w.grid.data[::-1]  # image row 0 is the map's top row
    assert (plain[data == 0] == 255).all()
    assert (plain[data == 100] == 0).all()
    assert (plain[data == -1] == 160).all()
    g = extract_topology(w)
    drawn = render_map(w, g, scale=2)
    assert drawn.shape == (2 * w.grid.height, 2 * w.grid.width, 3)
    tee = next(n for n in g.nodes if n.kind == "T")
    row, col = w.grid.world_to_cell(tee.x, tee.y)
    assert tuple(drawn[2 * (w.grid.height - 1 - row), 2 * col]) == KIND_COLOURS["T"]
    path = save_png(drawn, tmp_path / "p.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["p.png"]
    assert np.array_equal(render_map(w), plain)
