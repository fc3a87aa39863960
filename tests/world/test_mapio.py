from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from PIL import Image

from dialnav.errors import MapFormatError
from dialnav.world import load_map, make_world, save_map
from dialnav.world.pgm import encode_pgm, parse_pgm

GOOD_YAML = (
    "image: {image}\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
)
# Image rows top to bottom: top row free, middle unknown, bottom row occupied.
PIXELS = np.array([[254, 254, 254], [205, 205, 205], [0, 0, 0]], dtype=np.uint8)


def write_map(tmp_path: Path, pixels=PIXELS, yaml_text=GOOD_YAML, image="m.pgm") -> Path:
    (tmp_path / image).write_bytes(encode_pgm(pixels))
    path = tmp_path / "m.yaml"
    path.write_text(yaml_text.format(image=image))
    return path


def test_row_flip_origin_and_trinary(tmp_path):
    w = load_map(write_map(tmp_path), exterior=False)
    # Grid row 0 is the bottom of the map: the image's last row.
    assert w.grid.data.tolist() == [[100] * 3, [-1] * 3, [0] * 3]
    assert (w.grid.origin.x, w.grid.origin.y, w.resolution) == (-1.5, 2.0, 0.05)
    assert w.is_free(-1.5 + 0.025, 2.0 + 2.5 * 0.05)
    assert not w.is_free(-1.5 + 0.025, 2.0 + 0.025)
    assert w.name == "m"


def test_negate_and_scale_modes(tmp_path):
    text = GOOD_YAML.replace("negate: 0", "negate: 1") + "mode: scale\n"
    px = np.array([[0, 128, 255]], dtype=np.uint8)
    w = load_map(write_map(tmp_path, px, text), exterior=False)
    # negated: 0 → free, 255 → occupied, 128 → between the thresholds → scaled 1..99
    assert w.grid.data[0, 0] == 0
    assert w.grid.data[0, 2] == 100
    assert 1 <= w.grid.data[0, 1] <= 99


def test_raw_mode(tmp_path):
    px = np.array([[0, 42, 100, 255]], dtype=np.uint8)
    w = load_map(write_map(tmp_path, px, GOOD_YAML + "mode: raw\n"), exterior=False)
    assert w.grid.data.tolist() == [[0, 42, 100, -1]]


@pytest.mark.parametrize("magic", [b"P5", b"P2"])
def test_pgm_ascii_and_16bit(tmp_path, magic):
    if magic == b"P2":
        payload = b"P2\n# comment\n3 1\n65535\n65535 0 13000\n"
    else:
        payload = b"P5 3 1 65535\n" + np.array([65535, 0, 13000], dtype=">u2").tobytes()
    (tmp_path / "m.pgm").write_bytes(payload)
    (tmp_path / "m.yaml").write_text(GOOD_YAML.format(image="m.pgm"))
    w = load_map(tmp_path / "m.yaml", exterior=False)
    assert w.grid.data.tolist() == [[0, 100, 100]]


@pytest.mark.parametrize("mode", ["L", "RGB", "RGBA"])
def test_png_images(tmp_path, mode):
    img = Image.fromarray(PIXELS, mode="L").convert(mode)
    img.save(tmp_path / "m.png")
    (tmp_path / "m.yaml").write_text(GOOD_YAML.format(image="m.png"))
    w = load_map(tmp_path / "m.yaml", exterior=False)
    assert w.grid.data.tolist() == [[100] * 3, [-1] * 3, [0] * 3]


def test_exterior_free_space_becomes_unknown(tmp_path):
    px = np.full((60, 60), 254, dtype=np.uint8)  # a white plan with a walled room in the middle
    px[20:40, 20:40] = 0
    px[22:38, 22:38] = 254
    w = load_map(write_map(tmp_path, px))
    assert w.free_area_m2 == pytest.approx(16 * 16 * 0.05**2)
    assert w.meta["exterior_cells"] == 60 * 60 - 20 * 20


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda t: t.replace("resolution: 0.05\n", ""), "missing key.*resolution"),
        (
            lambda t: t.replace("negate: 0\n", "").replace("free_thresh: 0.196\n", ""),
            "missing key.*negate, free_thresh",
        ),
        (lambda t: t.replace("0.05", "-0.05"), "resolution must be > 0"),
        (lambda t: t.replace("0.05", "fast"), "resolution must be a finite number"),
        (lambda t: t.replace("[-1.5, 2.0, 0.0]", "[1, 2]"), "origin must be"),
        (lambda t: t.replace("[-1.5, 2.0, 0.0]", "[1, 2, 0.5]"), "yaw"),
        (lambda t: t.replace("negate: 0", "negate: 2"), "negate must be 0 or 1"),
        (lambda t: t.replace("0.196", "0.9"), "thresholds"),
        (lambda t: t + "mode: fancy\n", "mode 'fancy'"),
        (lambda _: "just a string", "expected a mapping"),
        (lambda _: "image: [unclosed", "not valid YAML"),
        (lambda t: t.replace("m.pgm", "gone.pgm"), "does not exist"),
    ],
)
def test_bad_yaml(tmp_path, edit, message):
    path = write_map(tmp_path)
    path.write_text(edit(path.read_text()))
    with pytest.raises(MapFormatError, match=message):
        load_map(path)


@pytest.mark.parametrize(
    ("payload", "message"),
    [
        (b"GIF89a....", "not a readable PGM or image"),
        (b"P5\n3 3\n255\n" + bytes(5), "truncated: 5 bytes.*expected 9"),
        (b"P2\n3 3\n255\n1 2 3\n", "truncated: 3 pixels"),
        (b"P5\n3 x\n255\n" + bytes(9), "where a number belongs"),
        (b"P5\n3 3\n", "header ends early"),
        (b"P5\n3 3\n0\n" + bytes(9), "maxval 0"),
        (b"P2\n2 1\n10\n5 11\n", "outside 0..10"),
        (b"", "not a readable PGM or image"),
    ],
)
def test_corrupt_images(tmp_path, payload, message):
    path = write_map(tmp_path)
    (tmp_path / "m.pgm").write_bytes(payload)
    with pytest.raises(MapFormatError, match=message):
        load_map(path)


@settings(max_examples=40, deadline=None)
@given(arrays(np.uint8, st.tuples(st.integers(1, 12), st.integers(1, 12))))
def test_pgm_round_trip(pixels):
    back, maxval = parse_pgm(encode_pgm(pixels))
    assert maxval == 255
    assert np.array_equal(back, pixels)


@pytest.mark.parametrize("case", [("office-train-v0", 1), ("office-test-v0", 1)])
def test_save_then_load_is_identical(tmp_path, case):
    world = make_world(*case)
    path = save_map(world, tmp_path / "out", "floor")
    assert path == tmp_path / "out/floor.yaml"
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["floor.pgm", "floor.yaml"]
    back = load_map(path)
    assert np.array_equal(back.grid.data, world.grid.data)
    assert back.resolution == world.resolution


def test_save_rejects_bad_stem(tmp_path):
    with pytest.raises(MapFormatError, match="stem"):
        save_map(make_world("office-train-v0", 0), tmp_path, "../x")


def test_real_maps_load(real_map_path):
    w = load_map(real_map_path)
    free, unknown, occupied = (w.free_mask().sum(), w.unknown_mask().sum(), w.occupied_mask().sum())
    assert free + unknown + occupied == w.grid.data.size
    assert unknown > 0
    assert occupied > 0
    if w.name == "gdc2":
        assert w.grid.data.shape == (1400, 1800)
        assert w.resolution == 0.05
        assert (w.grid.origin.x, w.grid.origin.y) == (-53.95, -29.15)
        assert 1000 < w.free_area_m2 < 1400
    else:
        assert w.grid.data.shape == (587, 540)
        assert w.resolution == 0.1
        # the plan's white outside is exterior, not free: well under the 54 × 58.7 m image
        assert 1200 < w.free_area_m2 < 2200


values = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-5, 300),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.one_of(st.integers(-3, 3), st.floats(-3, 3), st.text(max_size=2)), max_size=4),
)
KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode")


@settings(max_examples=150, deadline=None)
@given(st.dictionaries(st.sampled_from(KEYS), values, max_size=len(KEYS)))
def test_any_yaml_is_a_map_or_a_map_format_error(tmp_path_factory, doc):
    tmp = tmp_path_factory.mktemp("fuzz")
    (tmp / "m.pgm").write_bytes(encode_pgm(PIXELS))
    (tmp / "m.yaml").write_text(yaml.safe_dump(doc))
    try:
        world = load_map(tmp / "m.yaml")
    except MapFormatError:
        return
    assert world.grid.data.shape == PIXELS.shape


@settings(max_examples=150, deadline=None)
@given(st.binary(max_size=64))
def test_any_image_bytes_are_a_map_or_a_map_format_error(tmp_path_factory, payload):
    tmp = tmp_path_factory.mktemp("fuzz")
    path = write_map(tmp)
    (tmp / "m.pgm").write_bytes(b"P5\n" + payload if payload[:1] == b"\x00" else payload)
    try:
        world = load_map(path)
    except MapFormatError:
        return
    assert world.grid.data.size > 0
