"""Read and write PGM images (binary P5 and ASCII P2, 8 or 16 bit) without extra packages.

Errors name what is wrong with the file: a bad magic number, a malformed header, a maxval out of
range, or pixel data shorter than the header promises (a truncated file).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from dialnav.errors import MapFormatError

__all__ = ["encode_pgm", "parse_pgm"]

UInt16Array = npt.NDArray[np.uint16]


def _header(raw: bytes, name: str) -> tuple[list[int], int]:
    """The three header numbers (width, height, maxval) and the offset of the pixel data."""
    values: list[int] = []
    i, n = 2, len(raw)
    while len(values) < 3:
        while i < n and raw[i : i + 1].isspace():
            i += 1
        if i < n and raw[i : i + 1] == b"#":
            while i < n and raw[i : i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        j = i
        while j < n and not raw[j : j + 1].isspace() and raw[j : j + 1] != b"#":
            j += 1
        if j == i:
            raise MapFormatError(f"{name}: PGM header ends early (expected width, height, maxval)")
        token = raw[i:j]
        if not token.isdigit():
            raise MapFormatError(f"{name}: PGM header has {token[:20]!r} where a number belongs")
        values.append(int(token))
        i = j
    if i >= n or not raw[i : i + 1].isspace():
        raise MapFormatError(f"{name}: PGM header is not followed by whitespace and pixel data")
    return values, i + 1


def parse_pgm(raw: bytes, name: str = "image") -> tuple[UInt16Array, int]:
    """Pixels of a PGM file as ``(H, W)`` uint16 (image row 0 at the top) and its maxval."""
    magic = raw[:2]
    if magic not in (b"P5", b"P2"):
        raise MapFormatError(f"{name}: not a PGM file (magic {magic!r}, expected b'P5' or b'P2')")
    (width, height, maxval), start = _header(raw, name)
    if width <= 0 or height <= 0:
        raise MapFormatError(f"{name}: PGM size {width}×{height} must be positive")
    if not 0 < maxval < 65536:
        raise MapFormatError(f"{name}: PGM maxval {maxval} must be in 1..65535")
    count = width * height
    if magic == b"P5":
        itemsize = 1 if maxval < 256 else 2
        body = raw[start : start + count * itemsize]
        if len(body) < count * itemsize:
            raise MapFormatError(
                f"{name}: PGM is truncated: {len(body)} bytes of pixel data, "
                f"expected {count * itemsize} for {width}×{height}"
            )
        dtype = np.uint8 if itemsize == 1 else np.dtype(">u2")
        pixels = np.frombuffer(body, dtype=dtype).astype(np.uint16)
    else:
        try:
            pixels = np.array(raw[start:].split(), dtype=np.int64)
        except ValueError as err:
            raise MapFormatError(f"{name}: ASCII PGM (P2) has a non-numeric pixel") from err
        if pixels.size < count:
            raise MapFormatError(
                f"{name}: PGM is truncated: {pixels.size} pixels, expected {count} "
                f"for {width}×{height}"
            )
        pixels = pixels[:count]
        if pixels.size and (pixels.min() < 0 or pixels.max() > maxval):
            raise MapFormatError(f"{name}: ASCII PGM pixel outside 0..{maxval}")
        pixels = pixels.astype(np.uint16)
    if int(pixels.max(initial=0)) > maxval:
        raise MapFormatError(f"{name}: PGM pixel value above maxval {maxval}")
    return pixels.reshape(height, width), maxval


def encode_pgm(pixels: npt.NDArray[np.uint8]) -> bytes:
    """A binary (P5) 8-bit PGM of ``(H, W)`` uint8 pixels, image row 0 at the top."""
    h, w = pixels.shape
    return f"P5\n# dialnav\n{w} {h}\n255\n".encode("ascii") + np.ascontiguousarray(pixels).tobytes()
