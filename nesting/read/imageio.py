"""Image files for the raster reader: header facts first, then the pixels as grey levels.

:func:`read_header` parses just enough of a PNG, TIFF, JPEG or BMP file to learn its size,
bit depth and resolution metadata (PNG ``pHYs``, JFIF density, TIFF ``XResolution`` /
``YResolution`` / ``ResolutionUnit``, BMP pixels per metre) without decoding the pixels, so
that :func:`read_grey` can refuse an image above the pixel limit *before* OpenCV allocates
it. :func:`read_grey` then decodes with OpenCV (TIFF: first page; 8 or 16 bit; grey, colour
or with alpha, which is composited over white) and returns one grey channel (for colour: the
darkest channel, see :func:`to_grey`).

Example
-------
>>> import cv2, numpy as np, tempfile, os
>>> path = os.path.join(tempfile.mkdtemp(), "x.png")
>>> _ = cv2.imwrite(path, np.full((30, 40), 255, np.uint8))
>>> h = read_header(path)
>>> (h.format, h.width_px, h.height_px, h.bit_depth)
('png', 40, 30, 8)
"""

from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from nesting.errors import InputError

IMAGE_FORMATS = ("png", "tiff", "jpeg", "bmp")
DEFAULT_MAX_PIXELS = 150_000_000
"""Default pixel limit (width x height): 150 Mpx, ~1 GB of working memory in the reader."""
BYTES_PER_ALLOWED_PIXEL = 4
"""Decoded-size budget: ``max_pixels * 4`` bytes (600 MB by default) for width x height x
channels x bytes per sample, checked from the header; 8-bit grey, colour and RGBA fit at the
pixel limit, 16-bit colour images need fewer pixels (or a higher ``max_pixels``)."""

_MM_PER_INCH = 25.4


@dataclass(frozen=True, kw_only=True)
class ImageHeader:
    """What the file header says, read without decoding the pixels.

    Parameters
    ----------
    format : str
        One of :data:`IMAGE_FORMATS`.
    width_px, height_px : int
        Image size in pixels (TIFF: the first page).
    bit_depth : int
        Bits per sample (8 or 16 for the images this reader accepts).
    channels : int
        Samples per pixel once decoded (1 grey, 3 colour or palette, 4 with alpha).
    dpi_x, dpi_y : float or None
        Resolution metadata in dots per inch when the file carries a physical unit
        (PNG ``pHYs`` in metres, JFIF in inches or cm, TIFF inch/cm, BMP pixels per metre);
        None when absent or without a unit (a bare aspect ratio).
    """

    format: str
    width_px: int
    height_px: int
    bit_depth: int = 8
    channels: int = 1
    dpi_x: float | None = None
    dpi_y: float | None = None

    @property
    def pixels(self) -> int:
        """``width_px * height_px``."""
        return self.width_px * self.height_px

    @property
    def decoded_bytes(self) -> int:
        """Bytes of the decoded image: pixels x channels x bytes per sample."""
        return self.pixels * self.channels * (2 if self.bit_depth > 8 else 1)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe dict."""
        return {"format": self.format, "width_px": self.width_px, "height_px": self.height_px,
                "bit_depth": self.bit_depth, "channels": self.channels, "dpi_x": self.dpi_x,
                "dpi_y": self.dpi_y}


def _png(data: bytes, name: str) -> ImageHeader:
    if len(data) < 33 or data[12:16] != b"IHDR":
        raise InputError(f"{name}: PNG without an IHDR chunk (truncated or damaged file)")
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    channels = {0: 1, 2: 3, 3: 3, 4: 4, 6: 4}.get(colour, 4)  # grey+alpha decodes as BGRA
    dpi_x = dpi_y = None
    pos = 8
    while pos + 8 <= len(data):
        length, ctype = struct.unpack(">I4s", data[pos:pos + 8])
        if ctype == b"pHYs" and length == 9 and pos + 17 <= len(data):
            ppx, ppy, unit = struct.unpack(">IIB", data[pos + 8:pos + 17])
            if unit == 1 and ppx > 0 and ppy > 0:  # pixels per metre
                dpi_x, dpi_y = ppx * 0.0254, ppy * 0.0254
            break
        if ctype in (b"IDAT", b"IEND"):
            break
        pos += 12 + length
    return ImageHeader(format="png", width_px=int(width), height_px=int(height),
                       bit_depth=int(depth), channels=channels, dpi_x=dpi_x, dpi_y=dpi_y)


def _bmp(data: bytes, name: str) -> ImageHeader:
    if len(data) < 26:
        raise InputError(f"{name}: BMP header truncated")
    (dib,) = struct.unpack("<I", data[14:18])
    if dib == 12:
        width, height, _planes, bits = struct.unpack("<HHHH", data[18:26])
        return ImageHeader(format="bmp", width_px=width, height_px=height,
                           bit_depth=8 if bits >= 8 else bits, channels=4 if bits == 32 else 3)
    if len(data) < 46:
        raise InputError(f"{name}: BMP header truncated")
    width, height, _planes, bits = struct.unpack("<iiHH", data[18:30])
    ppm_x, ppm_y = struct.unpack("<ii", data[38:46])
    dpi = (ppm_x * 0.0254, ppm_y * 0.0254) if ppm_x > 0 and ppm_y > 0 else (None, None)
    return ImageHeader(format="bmp", width_px=abs(width), height_px=abs(height),
                       bit_depth=8 if bits >= 8 else bits, channels=4 if bits == 32 else 3,
                       dpi_x=dpi[0], dpi_y=dpi[1])


_SOF = {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC6, 0xC7, 0xC9, 0xCA, 0xCB, 0xCD, 0xCE, 0xCF}


def _jpeg(data: bytes, name: str) -> ImageHeader:
    pos = 2
    dpi_x = dpi_y = None
    while pos + 4 <= len(data):
        if data[pos] != 0xFF:
            raise InputError(f"{name}: JPEG marker expected at byte {pos}, got 0x{data[pos]:02X}")
        marker = data[pos + 1]
        if marker == 0xFF:  # fill byte
            pos += 1
            continue
        if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:
            pos += 2
            continue
        (length,) = struct.unpack(">H", data[pos + 2:pos + 4])
        seg = data[pos + 4:pos + 2 + length]
        if marker == 0xE0 and seg[:5] == b"JFIF\x00" and len(seg) >= 12:
            unit, dx, dy = struct.unpack(">BHH", seg[7:12])
            if unit in (1, 2) and dx > 0 and dy > 0:
                f = 1.0 if unit == 1 else 2.54
                dpi_x, dpi_y = dx * f, dy * f
        elif marker in _SOF:
            if len(seg) < 5:
                break
            depth, height, width = struct.unpack(">BHH", seg[:5])
            components = seg[5] if len(seg) > 5 else 3
            return ImageHeader(format="jpeg", width_px=width, height_px=height,
                               bit_depth=depth, channels=1 if components == 1 else 3,
                               dpi_x=dpi_x, dpi_y=dpi_y)
        elif marker == 0xD9:
            break
        pos += 2 + length
    raise InputError(f"{name}: JPEG without a frame header (SOF marker); truncated or damaged")


_TIFF_SIZES = {1: 1, 2: 1, 3: 2, 4: 4, 5: 8, 6: 1, 7: 1, 8: 2, 9: 4, 10: 8, 11: 4, 12: 8}
_TIFF_USED = {256: "ImageWidth", 257: "ImageLength", 258: "BitsPerSample",
              262: "PhotometricInterpretation", 277: "SamplesPerPixel", 282: "XResolution",
              283: "YResolution", 296: "ResolutionUnit"}


def _tiff(data: bytes, name: str) -> ImageHeader:
    end = "<" if data[:2] == b"II" else ">"
    (magic,) = struct.unpack(end + "H", data[2:4])
    if magic == 43:
        raise InputError(f"{name}: BigTIFF is not supported; save as a classic TIFF or PNG")
    (ifd,) = struct.unpack(end + "I", data[4:8])
    if ifd + 2 > len(data):
        raise InputError(f"{name}: TIFF directory offset {ifd} lies beyond the file end")
    (count,) = struct.unpack(end + "H", data[ifd:ifd + 2])
    tags: dict[int, Any] = {}
    for k in range(count):
        entry = data[ifd + 2 + 12 * k: ifd + 14 + 12 * k]
        if len(entry) < 12:
            raise InputError(f"{name}: TIFF directory truncated at entry {k + 1}")
        tag, typ, n = struct.unpack(end + "HHI", entry[:8])
        size = _TIFF_SIZES.get(typ, 1) * n
        raw = entry[8:12] if size <= 4 else None
        if raw is None:
            (off,) = struct.unpack(end + "I", entry[8:12])
            raw = data[off:off + size]
        if typ == 3:
            vals = struct.unpack(end + f"{len(raw) // 2}H", raw[: 2 * (len(raw) // 2)])
        elif typ == 4:
            vals = struct.unpack(end + f"{len(raw) // 4}I", raw[: 4 * (len(raw) // 4)])
        elif typ == 5 and len(raw) >= 8:
            num, den = struct.unpack(end + "II", raw[:8])
            vals = (num / den if den else 0.0,)
        else:
            continue
        vals = vals[:n] if typ in (3, 4) else vals
        if tag in _TIFF_USED and (n == 0 or not vals):
            raise InputError(f"{name}: TIFF tag {tag} ({_TIFF_USED[tag]}) in entry {k + 1} has "
                             f"no value (count {n}); the file is damaged")
        tags[tag] = vals
    if 256 not in tags or 257 not in tags:
        raise InputError(f"{name}: TIFF without ImageWidth/ImageLength tags")
    bits = int(tags.get(258, (1,))[0])
    unit = int(tags.get(296, (2,))[0])
    dpi_x = dpi_y = None
    if unit in (2, 3) and tags.get(282, (0,))[0] > 0 and tags.get(283, (0,))[0] > 0:
        f = 1.0 if unit == 2 else 2.54
        dpi_x, dpi_y = tags[282][0] * f, tags[283][0] * f
    samples = int(tags.get(277, (1,))[0])
    channels = 3 if int(tags.get(262, (1,))[0]) == 3 else (1 if samples <= 1 else max(samples, 3))
    return ImageHeader(format="tiff", width_px=int(tags[256][0]), height_px=int(tags[257][0]),
                       bit_depth=bits, channels=channels, dpi_x=dpi_x, dpi_y=dpi_y)


def parse_header(data: bytes, *, name: str = "<bytes>") -> ImageHeader:
    """Parse the header of an image held in ``data`` (the first few KB suffice for most).

    Raises
    ------
    InputError
        Not a PNG, TIFF, JPEG or BMP file, or a damaged header.
    """
    try:
        if data[:8] == b"\x89PNG\r\n\x1a\n":
            return _png(data, name)
        if data[:2] == b"BM":
            return _bmp(data, name)
        if data[:3] == b"\xff\xd8\xff":
            return _jpeg(data, name)
        if data[:4] in (b"II*\x00", b"MM\x00*", b"II+\x00", b"MM\x00+"):
            return _tiff(data, name)
    except struct.error as exc:
        raise InputError(f"{name}: image header truncated or damaged ({exc})") from None
    raise InputError(f"{name}: not a PNG, TIFF, JPEG or BMP image (unknown file signature)")


def read_header(path: str | os.PathLike) -> ImageHeader:
    """Read an image file's header (size, bit depth, DPI) without decoding the pixels."""
    path = os.fspath(path)
    try:
        with open(path, "rb") as fh:
            head = fh.read(1 << 16)
            if head[:2] in (b"II", b"MM"):  # TIFF directories may sit anywhere
                head += fh.read()
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    return parse_header(head, name=path)


def check_size(header: ImageHeader, max_pixels: int, *, name: str) -> None:
    """Raise InputError when the image has more than ``max_pixels`` pixels (or none), or
    when decoding it would take more than ``max_pixels *`` :data:`BYTES_PER_ALLOWED_PIXEL`
    bytes (pixels x channels x bytes per sample)."""
    if header.width_px <= 0 or header.height_px <= 0:
        raise InputError(f"{name}: image has no pixels ({header.width_px}x{header.height_px})")
    if header.pixels > max_pixels:
        raise InputError(
            f"{name}: image is {header.width_px}x{header.height_px} = {header.pixels} pixels, "
            f"more than the limit of {max_pixels}; downscale it or raise the limit "
            "(--max-pixels)")
    limit = max_pixels * BYTES_PER_ALLOWED_PIXEL
    if header.decoded_bytes > limit:
        raise InputError(
            f"{name}: image is {header.width_px}x{header.height_px} with {header.channels} "
            f"channels of {header.bit_depth} bit = {header.decoded_bytes} bytes decoded, more "
            f"than the limit of {limit} ({BYTES_PER_ALLOWED_PIXEL} bytes per allowed pixel); "
            "save it as 8-bit or grey, downscale it, or raise the limit (--max-pixels)")


def _darkest(bgr: NDArray[Any]) -> NDArray[Any]:
    import cv2

    b, g, r = cv2.split(bgr)
    return cv2.min(cv2.min(b, g), r)


def _grey_strip(img: NDArray[Any]) -> NDArray[Any]:
    if img.shape[2] == 3:
        return _darkest(np.ascontiguousarray(img))
    full = 255 if img.dtype == np.uint8 else 65535
    grey = _darkest(np.ascontiguousarray(img[:, :, :3])).astype(np.float32)
    alpha = img[:, :, 3].astype(np.float32) / full
    out = grey * alpha + full * (1.0 - alpha)
    return np.round(out).astype(img.dtype)


def to_grey(img: NDArray[Any]) -> NDArray[Any]:
    """One grey channel from a decoded OpenCV image (BGR/BGRA/grey; 8 or 16 bit).

    Colour: the darkest channel of each pixel. An anti-aliased line of any saturated colour
    (red, blue, green CAD pens) on white then reads as full ink, and the grey value stays
    linear in the pixel's coverage (a luma conversion would give a green line a third of the
    ink of a blue one). Alpha is composited over white (a transparent background reads as
    paper). Float images are taken as 0..1 and converted to 16 bit.
    """

    if img.dtype.kind == "f":
        img = np.clip(np.nan_to_num(img, nan=1.0), 0.0, 1.0)
        img = np.round(img * 65535).astype(np.uint16)
    elif img.dtype not in (np.uint8, np.uint16):
        raise InputError(f"unsupported pixel type {img.dtype}; expected 8 or 16 bit")
    if img.ndim == 2:
        return img
    if img.ndim == 3 and img.shape[2] == 1:
        return img[:, :, 0]
    if img.ndim == 3 and img.shape[2] in (3, 4):
        # in strips of rows: the temporaries stay small next to the decoded image
        out = np.empty(img.shape[:2], img.dtype)
        step = max(1, (1 << 22) // max(1, img.shape[1]))
        for r in range(0, img.shape[0], step):
            out[r:r + step] = _grey_strip(img[r:r + step])
        return out
    raise InputError(f"unsupported image layout {img.shape}")


@dataclass(frozen=True, kw_only=True, eq=False)
class DecodedImage:
    """One grey channel, the header, and what the decoder reported while decoding.

    ``decoder_messages`` holds the lines libpng, libtiff, libjpeg or OpenCV wrote on stderr
    (caught, never shown): a corruption the decoder noticed and worked around without
    losing pixels (those that lose pixels are refused by :func:`decode_grey`).
    """

    grey: NDArray[Any]
    header: ImageHeader
    decoder_messages: tuple[str, ...] = ()
    colour: NDArray[Any] | None = None  # 8-bit BGR (alpha over white), when asked for


def _decode_quietly(data: NDArray[Any], flags: int) -> tuple[Any, tuple[str, ...]]:
    """``cv2.imdecode`` with file descriptor 2 redirected: the decoders' lines are returned."""
    import sys
    import tempfile

    import cv2

    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            img = cv2.imdecode(data, flags)
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        tmp.seek(0)
        text = tmp.read(1 << 16).decode("utf-8", "replace")
    from nesting.read.decoder_messages import clean

    lines = dict.fromkeys(clean(ln) for ln in text.splitlines())
    return img, tuple(ln for ln in lines if ln)


def _bgr8(img: NDArray[Any]) -> NDArray[Any] | None:
    """8-bit BGR of a decoded colour image (alpha over white), or None for a grey one."""
    if img.ndim != 3 or img.shape[2] not in (3, 4) or img.dtype not in (np.uint8, np.uint16):
        return None
    full = 255.0 if img.dtype == np.uint8 else 65535.0
    bgr = img[:, :, :3].astype(np.float32) * (255.0 / full)
    if img.shape[2] == 4:
        alpha = img[:, :, 3:4].astype(np.float32) / full
        bgr = bgr * alpha + 255.0 * (1.0 - alpha)
    return np.round(bgr).astype(np.uint8)


def decode_grey(path: str | os.PathLike, *, max_pixels: int = DEFAULT_MAX_PIXELS,
                colour: bool = False) -> DecodedImage:
    """Check the header against ``max_pixels``, then decode one grey channel.

    Parameters
    ----------
    path : path-like
        PNG, TIFF (first page), JPEG or BMP file.
    max_pixels : int
        Largest width x height accepted; larger images, or images whose decoded size is more
        than ``max_pixels *`` :data:`BYTES_PER_ALLOWED_PIXEL` bytes, are refused before
        decoding.
    colour : bool
        Also keep the colour image (8-bit BGR) for a colour screenshot.

    Returns
    -------
    DecodedImage
        ``grey`` (uint8 or uint16, shape (rows, cols)), ``header`` and the decoder's
        messages.

    Raises
    ------
    InputError
        Unreadable or unknown file, too large, the decoder cannot decode it, or it reports
        lost data (:func:`nesting.read.decoder_messages.lost_data`: a truncated or damaged
        stream); its message is in ours.
    """
    import cv2

    from nesting.read.decoder_messages import lost_data

    name = os.fspath(path)
    header = read_header(path)
    check_size(header, max_pixels, name=name)
    data = np.fromfile(name, dtype=np.uint8)
    img, messages = _decode_quietly(data, cv2.IMREAD_UNCHANGED)
    del data
    if img is None:
        said = f" ({'; '.join(messages)})" if messages else ""
        raise InputError(f"{name}: OpenCV could not decode this {header.format.upper()} "
                         f"file{said}")
    lost = lost_data(messages)
    if lost:  # the decoder filled in or skipped pixels: the plan would be wrong
        raise InputError(f"{name}: the {header.format.upper()} decoder lost image data "
                         f"({'; '.join(lost)}); the file is damaged or truncated: export it "
                         "again (PNG carries checksums)")
    if img.shape[0] != header.height_px or img.shape[1] != header.width_px:
        raise InputError(f"{name}: decoded size {img.shape[1]}x{img.shape[0]} differs from the "
                         f"header's {header.width_px}x{header.height_px}")
    try:
        grey = to_grey(img)
    except InputError as exc:
        raise InputError(f"{name}: {exc}") from None
    return DecodedImage(grey=grey, header=header, decoder_messages=messages,
                        colour=_bgr8(img) if colour else None)


def read_grey(path: str | os.PathLike, *, max_pixels: int = DEFAULT_MAX_PIXELS
              ) -> tuple[NDArray[Any], ImageHeader]:
    """:func:`decode_grey` as ``(grey, header)``; the decoder's messages are logged.

    Raises
    ------
    InputError
        As :func:`decode_grey`.
    """
    import logging

    got = decode_grey(path, max_pixels=max_pixels)
    for message in got.decoder_messages:
        logging.getLogger(__name__).warning("%s: decoder reported: %s", os.fspath(path), message)
    return got.grey, got.header
