from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from dialnav.cli.main import main
from dialnav.world import load_map, make_world


def test_gen_writes_maps_previews_and_manifest(tmp_path, capsys):
    out = tmp_path / "maps"
    assert (
        main(
            [
                "world",
                "gen",
                "--suite",
                "office-train-v0",
                "--out",
                str(out),
                "--count",
                "2",
                "--index",
                "3",
            ]
        )
        == 0
    )
    assert "wrote 2 building(s)" in capsys.readouterr().out
    names = sorted(p.name for p in out.iterdir())
    assert names == [
        "manifest.json",
        *(f"office-train-v0-000{i}.{ext}" for i in (3, 4) for ext in ("pgm", "png", "yaml")),
    ]
    manifest = json.loads((out / "manifest.json").read_text())
    assert [b["index"] for b in manifest["buildings"]] == [3, 4]
    assert manifest["config"]["max_rotation_deg"] == 0.0
    world = load_map(out / "office-train-v0-0003.yaml")
    assert np.array_equal(world.grid.data, make_world("office-train-v0", 3).grid.data)
    png = Image.open(out / "office-train-v0-0003.png")
    assert png.size == (world.grid.width, world.grid.height)


def test_gen_unknown_suite_lists_suites(tmp_path, capsys):
    assert main(["world", "gen", "--suite", "office-v9", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "office-train-v0" in err
    assert "office-test-v0" in err


def test_gen_rejects_negative_count(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["world", "gen", "--suite", "office-test-v0", "--out", str(tmp_path), "--count", "-1"])
    assert ">= 0" in capsys.readouterr().err


def test_info_json_and_png(tmp_path, capsys):
    main(["world", "gen", "--suite", "office-test-v0", "--out", str(tmp_path), "--index", "2"])
    capsys.readouterr()
    yaml_path = tmp_path / "office-test-v0-0002.yaml"
    assert main(["world", "info", str(yaml_path), "--json", "--png", str(tmp_path / "g.png")]) == 0
    info = json.loads(capsys.readouterr().out)
    truth = make_world("office-test-v0", 2).junctions
    for kind in ("T", "4-way", "dead-end", "elbow"):
        assert info["junctions"][kind] >= sum(j.kind == kind for j in truth)
    assert info["resolution"] == 0.05
    assert info["free_area_m2"] > 100
    assert (tmp_path / "g.png").stat().st_size > 0


def test_info_text(tmp_path, capsys):
    main(["world", "gen", "--suite", "office-train-v0", "--out", str(tmp_path)])
    capsys.readouterr()
    assert main(["world", "info", str(tmp_path / "office-train-v0-0000.yaml")]) == 0
    out = capsys.readouterr().out
    assert "free area:" in out
    assert "junctions:  dead-end" in out


def test_info_bad_map_is_one_line(tmp_path, capsys):
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\n")
    assert main(["world", "info", str(tmp_path / "m.yaml")]) == 2
    err = capsys.readouterr().err
    assert "missing key(s) origin, negate" in err
    assert len(err.strip().splitlines()) == 1
