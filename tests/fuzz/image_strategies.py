"""Hypothesis strategies for raster plans: valid PNG/JPEG/TIFF/BMP bytes (synthetic plans
and the bundled sample ``data/samples/thesis-plan.png`` re-encoded) and their damaged copies
(issue #18).

The damages are those of a disk, a transfer or a careless tool, aimed at what each format
keeps where: a bit flipped in the header or in the pixel data, a file cut short, a run of
bytes zeroed or repeated, and the image size rewritten in the header (PNG ``IHDR`` with its
CRC recomputed, so that libpng's check does not hide it; JPEG ``SOF``; BMP; TIFF tags 256 and
257) so that header and data disagree. The generic text damages of
:mod:`tests.fuzz.strategies` are mixed in too.
"""

from __future__ import annotations

import functools
import struct
import zlib

import numpy as np
from hypothesis import strategies as st

from tests.fuzz.strategies import SAMPLES, mutation

SUFFIX = {"png": ".png", "jpeg": ".jpg", "tiff": ".tif", "bmp": ".bmp"}
FORMATS = tuple(SUFFIX)
PLAN_PNG = SAMPLES / "thesis-plan.png"
TIFF_COMPRESSION = {"none": 1, "lzw": 5, "deflate": 8, "packbits": 32773}


def encode(pixels: np.ndarray, fmt: str, **options: int) -> bytes:
    """``pixels`` encoded by OpenCV as ``fmt`` (``quality`` for JPEG, ``compression`` for
    TIFF: a libtiff code)."""
    import cv2

    params: list[int] = []
    if fmt == "jpeg":
        params = [cv2.IMWRITE_JPEG_QUALITY, options.get("quality", 95)]
    elif fmt == "tiff":
        params = [cv2.IMWRITE_TIFF_COMPRESSION, options.get("compression", 5)]
    ok, buf = cv2.imencode(SUFFIX[fmt], pixels, params)
    assert ok, (fmt, pixels.shape, pixels.dtype)
    return buf.tobytes()


@functools.cache
def plan_pixels() -> np.ndarray:
    """The bundled plan image's pixels (read only)."""
    import cv2

    img = cv2.imread(str(PLAN_PNG), cv2.IMREAD_UNCHANGED)
    img.setflags(write=False)
    return img


@functools.cache
def sample_image(fmt: str, compression: str = "lzw") -> bytes:
    """The bundled plan encoded as ``fmt`` (TIFF with ``compression``)."""
    if fmt == "png":
        return PLAN_PNG.read_bytes()
    return encode(plan_pixels(), fmt, compression=TIFF_COMPRESSION[compression])


@st.composite
def synthetic_plan(draw: st.DrawFn, fmt: str) -> tuple[np.ndarray, bytes]:
    """A small plan (dark rectangles on white paper) in any layout the format takes: grey,
    colour or with alpha; 8 or 16 bit where the format has it. Returns the pixels (as
    encoded; for JPEG before the lossy step) and the file's bytes."""
    h, w = draw(st.integers(8, 96)), draw(st.integers(8, 96))
    layouts = {"png": [1, 3, 4], "tiff": [1, 3, 4], "jpeg": [1, 3], "bmp": [1, 3]}[fmt]
    channels = draw(st.sampled_from(layouts))
    deep = fmt in ("png", "tiff") and draw(st.booleans())
    full = 65535 if deep else 255
    img = np.full((h, w, channels), full, np.uint16 if deep else np.uint8)
    for _ in range(draw(st.integers(0, 5))):
        r0, c0 = draw(st.integers(0, h - 1)), draw(st.integers(0, w - 1))
        r1, c1 = draw(st.integers(r0, h)), draw(st.integers(c0, w))
        img[r0:r1 + 1, c0:c1 + 1, :min(channels, 3)] = draw(st.integers(0, full))
        if channels == 4:
            img[r0:r1 + 1, c0:c1 + 1, 3] = draw(st.integers(0, full))
    img = img[:, :, 0] if channels == 1 else img
    options = {}
    if fmt == "jpeg":
        options["quality"] = draw(st.integers(30, 100))
    if fmt == "tiff":
        options["compression"] = TIFF_COMPRESSION[draw(st.sampled_from(list(TIFF_COMPRESSION)))]
    return img, encode(img, fmt, **options)


def _set_size(data: bytes, width: int, height: int) -> bytes:
    """``data`` with the header's width and height replaced (PNG: CRC recomputed)."""
    out = bytearray(data)
    if data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) >= 33:
        out[16:24] = struct.pack(">II", width, height)
        out[29:33] = struct.pack(">I", zlib.crc32(bytes(out[12:29])) & 0xFFFFFFFF)
    elif data[:2] == b"BM" and len(data) >= 26:
        out[18:26] = struct.pack("<ii", width, height)
    elif data[:2] == b"\xff\xd8":
        pos = 2
        while pos + 9 <= len(data) and data[pos] == 0xFF:
            marker, (length,) = data[pos + 1], struct.unpack(">H", data[pos + 2:pos + 4])
            if marker in (0xC0, 0xC1, 0xC2):
                out[pos + 5:pos + 9] = struct.pack(">HH", height & 0xFFFF, width & 0xFFFF)
                break
            pos += 2 + length
    elif data[:2] in (b"II", b"MM") and len(data) >= 8:
        end = "<" if data[:2] == b"II" else ">"
        (ifd,) = struct.unpack(end + "I", data[4:8])
        if ifd + 2 <= len(data):
            (n,) = struct.unpack(end + "H", data[ifd:ifd + 2])
            for k in range(n):
                pos = ifd + 2 + 12 * k
                if pos + 12 > len(data):
                    break
                tag, typ = struct.unpack(end + "HH", data[pos:pos + 4])
                value = {256: width, 257: height}.get(tag)
                if value is not None:
                    fmt = "H" if typ == 3 else "I"
                    out[pos + 8:pos + 8 + struct.calcsize(fmt)] = struct.pack(
                        end + fmt, value & (0xFFFF if typ == 3 else 0xFFFFFFFF))
    return bytes(out)


SIZES = st.one_of(st.integers(0, 4), st.integers(5, 2000), st.sampled_from([65535, 2**31 - 1]))


KINDS = ["flip"] * 5 + ["flip-header", "flip-header", "truncate", "zero", "repeat", "size",
                      "size", "text"]
"""The damages, a flip in the data the most likely (what a disk or a transfer does)."""


@st.composite
def damaged_image(draw: st.DrawFn, data: bytes) -> bytes:
    """One to three damages of the image file ``data``."""
    for _ in range(draw(st.sampled_from([1, 1, 1, 2, 3]))):  # mostly one damage
        kind = draw(st.sampled_from(KINDS))
        n = max(9, len(data))
        pos = draw(st.integers(8, n - 1))  # past the signature (damaged in test_fuzz_images)
        if kind == "flip" and pos < len(data):
            data = data[:pos] + bytes([data[pos] ^ (1 << draw(st.integers(0, 7)))]) + data[pos + 1:]
        elif kind == "flip-header" and pos < len(data):
            pos = 8 + (pos - 8) % max(1, min(n, 128) - 8)
            data = data[:pos] + bytes([data[pos] ^ (1 << draw(st.integers(0, 7)))]) + data[pos + 1:]
        elif kind == "truncate":
            data = data[:pos]
        elif kind == "zero":
            run = draw(st.integers(1, 256))
            data = data[:pos] + bytes(len(data[pos:pos + run])) + data[pos + run:]
        elif kind == "repeat":
            run = draw(st.integers(1, 512))
            data = data[:pos] + data[pos:pos + run] + data[pos:]
        elif kind == "size":
            data = _set_size(data, draw(SIZES), draw(SIZES))
        else:
            data = draw(mutation(data))
    return data
