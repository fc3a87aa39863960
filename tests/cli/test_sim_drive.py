"""``dialnav sim drive``: a short drive in a tiny map, and bad input as one line with exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from dialnav.cli.main import main
from dialnav.types import OccupancyGrid, Pose2D
from dialnav.world import World, save_map

RES = 0.05


def exit_code(argv: list[str]) -> int | str | None:
    """``main``'s status, whether it returns it or argparse exits with it."""
    try:
        return main(argv)
    except SystemExit as stop:
        return stop.code


@pytest.fixture(scope="module")
def room_map(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A walled 8 x 5 m room with a wall from the bottom up to y = 3.5 m at x = 4.5 m."""
    data = np.full((round(5 / RES), round(8 / RES)), OccupancyGrid.FREE, np.int8)
    data[:3, :] = data[-3:, :] = data[:, :3] = data[:, -3:] = OccupancyGrid.OCCUPIED
    data[: round(3.5 / RES), round(4.5 / RES) : round(4.7 / RES)] = OccupancyGrid.OCCUPIED
    world = World("room", OccupancyGrid(data, RES, Pose2D(0.0, 0.0)))
    return save_map(world, tmp_path_factory.mktemp("maps"), "room")


def test_drives_around_the_wall_and_reports(room_map, capsys):
    code = main(
        [
            "sim",
            "drive",
            "--map",
            str(room_map),
            "--start",
            "2,1.5,0",
            "--goal",
            "6.5,1.5",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 0, out
    assert out["result"] == "reached"
    assert out["collisions"] == 0
    # Around the wall's end at y = 3.5: well over the 4.5 m straight line.
    assert 7.0 < out["distance_travelled_m"] < 12.0
    assert 0.0 <= out["ate_m"] < 0.2
    assert out["sim_time_s"] > 5.0
    assert out["wall_time_s"] > 0.0


def test_prints_a_readable_report(room_map, capsys):
    code = main(["sim", "drive", "--map", str(room_map), "--start", "2,4,0", "--goal", "3,4,1.57"])
    out = capsys.readouterr().out
    assert code == 0
    for label in ("result:      reached", "path length:", "collisions:  0", "ATE:", "sim time:"):
        assert label in out


def test_unreachable_goal_is_blocked_with_exit_1(room_map, capsys):
    code = main(
        [
            "sim",
            "drive",
            "--map",
            str(room_map),
            "--start",
            "2,1.5,0",
            "--goal",
            "4.6,1.0",
            "--json",
        ]
    )
    out = json.loads(capsys.readouterr().out)
    assert code == 1
    assert out["result"] == "blocked"
    assert out["collisions"] == 0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--start", "2,1.5", "--goal", "6,1"], "expected x,y,yaw"),
        (["--start", "2,b,0", "--goal", "6,1"], "as numbers"),
        (["--start", "2,1.5,0", "--goal", "nan,1"], "finite"),
        (["--start", "4.6,1.0,0", "--goal", "6,1"], "footprint on a wall"),
        (["--start", "2,1.5,0", "--goal", "60,1"], "off the map"),
    ],
)
def test_bad_input_is_one_line_with_exit_2(room_map, capsys, args, message):
    assert exit_code(["sim", "drive", "--map", str(room_map), *args]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("content", ["image: nothing.pgm\nresolution: 0.05\n", "::: not yaml"])
def test_map_that_fails_to_load_exits_2(tmp_path, capsys, content):
    bad = tmp_path / "bad.yaml"
    bad.write_text(content)
    assert main(["sim", "drive", "--map", str(bad), "--start", "1,1,0", "--goal", "2,2"]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err
    assert len(err.strip().splitlines()) == 1
