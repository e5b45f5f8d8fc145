"""Image headers and grey decoding (nesting.read.imageio): formats, bit depths, DPI, pixel limit."""

import struct
import zlib

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nesting.errors import InputError
from nesting.read.imageio import check_size, parse_header, read_grey, read_header, to_grey
from nesting.report.render import png_bytes


def _ramp(rows=20, cols=30, dtype=np.uint8):
    full = 255 if dtype == np.uint8 else 65535
    return (np.arange(rows * cols).reshape(rows, cols) * full // (rows * cols)).astype(dtype)


@pytest.mark.parametrize("suffix,fmt", [(".png", "png"), (".tif", "tiff"), (".jpg", "jpeg"),
                                        (".bmp", "bmp")])
def test_header_size_matches_written_image(tmp_path, suffix, fmt):
    img = _ramp(23, 41)
    path = tmp_path / f"x{suffix}"
    assert cv2.imwrite(str(path), img)
    h = read_header(path)
    assert (h.format, h.width_px, h.height_px, h.bit_depth) == (fmt, 41, 23, 8)
    grey, h2 = read_grey(path)
    assert grey.shape == (23, 41) and grey.dtype == np.uint8 and h2 == h
    if fmt != "jpeg":  # lossless formats give the pixels back exactly
        assert np.array_equal(grey, img)


def test_sixteen_bit_tiff_and_png_keep_their_depth(tmp_path):
    img = _ramp(20, 30, np.uint16)
    for suffix in (".tif", ".png"):
        path = tmp_path / f"x16{suffix}"
        cv2.imwrite(str(path), img)
        grey, h = read_grey(path)
        assert h.bit_depth == 16 and grey.dtype == np.uint16
        assert np.array_equal(grey, img)


def test_tiff_dpi_and_first_page(tmp_path):
    path = tmp_path / "dpi.tif"
    cv2.imwrite(str(path), _ramp(), [cv2.IMWRITE_TIFF_XDPI, 300, cv2.IMWRITE_TIFF_YDPI, 150,
                                     cv2.IMWRITE_TIFF_RESUNIT, 2])
    h = read_header(path)
    assert (h.dpi_x, h.dpi_y) == (300.0, 150.0)
    multi = tmp_path / "multi.tif"
    white, black = np.full((10, 12), 255, np.uint8), np.zeros((10, 12), np.uint8)
    assert cv2.imwritemulti(str(multi), [white, black])
    grey, _ = read_grey(multi)
    assert grey.min() == 255  # the first page, not the second


def test_png_phys_written_and_read_back(tmp_path):
    path = tmp_path / "p.png"
    path.write_bytes(png_bytes(_ramp(), px_per_mm=1.45))
    h = read_header(path)
    # pHYs stores integer pixels per metre: 1450 px/m = 36.83 dpi
    assert h.dpi_x == pytest.approx(1450 * 0.0254, abs=1e-12) and h.dpi_y == h.dpi_x
    grey, _ = read_grey(path)  # the inserted chunk keeps the file valid
    assert np.array_equal(grey, _ramp())


def test_bmp_and_jfif_density():
    # BMP with BITMAPINFOHEADER: 2835 px/m = 72.009 dpi
    bmp = b"BM" + bytes(12) + struct.pack("<IiiHHIIiiII", 40, 7, -5, 1, 24, 0, 0, 2835, 2835, 0, 0)
    h = parse_header(bmp)
    assert (h.width_px, h.height_px) == (7, 5) and h.dpi_x == pytest.approx(72.009, abs=1e-3)
    # JPEG: APP0 JFIF with 300 dpi, then SOF0 with 16 x 9
    app0 = b"JFIF\x00" + bytes([1, 2, 1]) + struct.pack(">HH", 300, 300) + bytes(2)
    sof = bytes([8]) + struct.pack(">HH", 9, 16) + bytes([1, 1, 0x11, 0])
    jpg = (b"\xff\xd8" + b"\xff\xe0" + struct.pack(">H", len(app0) + 2) + app0
           + b"\xff\xc0" + struct.pack(">H", len(sof) + 2) + sof)
    h = parse_header(jpg)
    assert (h.format, h.width_px, h.height_px, h.dpi_x) == ("jpeg", 16, 9, 300.0)


def test_colour_and_alpha_become_grey():
    bgr = np.zeros((4, 5, 3), np.uint8)
    bgr[..., 2] = 255  # pure red: its darkest channel is 0, full ink
    assert np.all(to_grey(bgr) == 0)
    # a 30 % anti-aliased green line pixel on white: 255 - 0.3 * 255 in the darkest channel
    px = np.array([[[178, 255, 178]]], np.uint8)
    assert to_grey(px)[0, 0] == 178
    bgra = np.zeros((4, 5, 4), np.uint8)  # black but fully transparent: reads as white paper
    assert np.all(to_grey(bgra) == 255)
    bgra[..., 3] = 255
    assert np.all(to_grey(bgra) == 0)


def _png_header_only(width, height):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)
    chunk = struct.pack(">I", 13) + b"IHDR" + ihdr + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr))
    return b"\x89PNG\r\n\x1a\n" + chunk


def test_pixel_limit_refused_before_decoding(tmp_path):
    # a PNG claiming 60000 x 60000 px with no pixel data: decoding would fail (or exhaust
    # memory); the limit must stop it from the header alone
    path = tmp_path / "huge.png"
    path.write_bytes(_png_header_only(60000, 60000))
    with pytest.raises(InputError, match=r"60000x60000 = 3600000000 pixels, more than the "
                                         r"limit of 150000000"):
        read_grey(path)
    small = tmp_path / "small.png"
    cv2.imwrite(str(small), _ramp(20, 30))
    with pytest.raises(InputError, match="more than the limit of 599"):
        read_grey(small, max_pixels=599)
    read_grey(small, max_pixels=600)  # exactly at the limit is accepted


def test_bad_files(tmp_path):
    bad = tmp_path / "x.png"
    bad.write_bytes(b"GIF89a....")
    with pytest.raises(InputError, match="not a PNG, TIFF, JPEG or BMP image"):
        read_header(bad)
    with pytest.raises(InputError, match="cannot read"):
        read_header(tmp_path / "missing.png")
    trunc = tmp_path / "t.png"
    trunc.write_bytes(b"\x89PNG\r\n\x1a\n" + b"\x00" * 8)
    with pytest.raises(InputError, match="without an IHDR chunk"):
        read_header(trunc)
    broken = tmp_path / "b.png"
    broken.write_bytes(_png_header_only(10, 10) + b"garbage")
    with pytest.raises(InputError, match="OpenCV could not decode"):
        read_grey(broken)
    with pytest.raises(InputError, match="image has no pixels"):
        check_size(parse_header(_png_header_only(0, 5)), 100, name="z.png")
    big = b"II+\x00" + bytes(12)
    with pytest.raises(InputError, match="BigTIFF is not supported"):
        parse_header(big)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from([b"\x89PNG\r\n\x1a\n", b"BM", b"\xff\xd8\xff", b"II*\x00", b"MM\x00*",
                        b""]),
       st.binary(max_size=200))
def test_header_parser_never_crashes(prefix, tail):
    """Any byte string gives a header or an InputError, never another exception."""
    try:
        h = parse_header(prefix + tail)
    except InputError:
        return
    assert h.width_px >= 0 and h.height_px >= 0


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 300), st.integers(1, 300), st.sampled_from([".png", ".bmp", ".tif"]))
def test_header_agrees_with_opencv(tmp_path_factory, w, h, suffix):
    path = tmp_path_factory.mktemp("hdr") / f"x{suffix}"
    cv2.imwrite(str(path), np.zeros((h, w), np.uint8))
    head = read_header(path)
    assert (head.width_px, head.height_px) == (w, h)


def _patch_tiff_entry(data: bytes, tag: int, *, count: int) -> bytes:
    """Set the value count of ``tag`` in the first IFD of a little-endian TIFF."""
    assert data[:2] == b"II"
    (ifd,) = struct.unpack("<I", data[4:8])
    (n,) = struct.unpack("<H", data[ifd:ifd + 2])
    out = bytearray(data)
    for k in range(n):
        pos = ifd + 2 + 12 * k
        if struct.unpack("<H", data[pos:pos + 2])[0] == tag:
            out[pos + 4:pos + 8] = struct.pack("<I", count)
            return bytes(out)
    raise AssertionError(f"tag {tag} not found")


@pytest.mark.parametrize("tag", [256, 257, 258, 277, 296])
def test_tiff_zero_tag_count_is_an_input_error(tmp_path, tag):
    # issue #18: a TIFF whose tag has a count of 0 raised IndexError (exit 70)
    good = tmp_path / "good.tif"
    cv2.imwrite(str(good), _ramp(), [cv2.IMWRITE_TIFF_XDPI, 300, cv2.IMWRITE_TIFF_YDPI, 300,
                                     cv2.IMWRITE_TIFF_RESUNIT, 2])
    bad = tmp_path / "zero.tif"
    bad.write_bytes(_patch_tiff_entry(good.read_bytes(), tag, count=0))
    with pytest.raises(InputError, match=rf"^{bad}: TIFF tag {tag} .*has no value"):
        read_header(bad)


def test_tiff_zero_entry_count_is_an_input_error(tmp_path):
    good = tmp_path / "good.tif"
    cv2.imwrite(str(good), _ramp())
    data = bytearray(good.read_bytes())
    (ifd,) = struct.unpack("<I", data[4:8])
    data[ifd:ifd + 2] = b"\x00\x00"  # the IFD's entry count
    bad = tmp_path / "empty.tif"
    bad.write_bytes(bytes(data))
    with pytest.raises(InputError, match=rf"^{bad}: TIFF without ImageWidth"):
        read_grey(bad)


def test_decoder_warning_is_returned_not_printed(tmp_path, capfd):
    # issue #18: libpng printed "libpng warning: ..." on stderr; it becomes our message. An
    # ancillary chunk with a bad CRC is skipped by libpng: the pixels stay as written.
    from nesting.read.imageio import decode_grey

    good = tmp_path / "good.png"
    cv2.imwrite(str(good), np.tile(_ramp(60, 80), (4, 4)))
    data = good.read_bytes()
    at = data.find(b"IDAT") - 4
    text = struct.pack(">I", 5) + b"tEXt" + b"a\x00bcd" + b"\x00\x00\x00\x00"  # CRC 0: wrong
    path = tmp_path / "x.png"
    path.write_bytes(data[:at] + text + data[at:])
    capfd.readouterr()
    img = decode_grey(path)
    out, err = capfd.readouterr()
    assert err == "" and out == ""
    assert img.decoder_messages == ("libpng warning: tEXt: CRC error",)
    assert np.array_equal(img.grey, decode_grey(good).grey)


def test_decoder_data_loss_is_refused(tmp_path, capfd):
    # issue #18: libjpeg "premature end of data segment" (it fills the rest of the image with
    # grey) was a warning, and the plan lost ~5 pp: the file is refused with the reason
    path = tmp_path / "x.jpg"
    cv2.imwrite(str(path), np.tile(_ramp(60, 80), (4, 4)))
    data = bytearray(path.read_bytes())
    data[-10] ^= 0xFF
    path.write_bytes(bytes(data))
    capfd.readouterr()
    with pytest.raises(InputError, match=rf"^{path}: the JPEG decoder lost image data "
                       r"\(Corrupt JPEG data: premature end of data segment\); the file is "
                       "damaged or truncated"):
        read_grey(path)
    assert capfd.readouterr() == ("", "")


def test_libtiff_error_is_refused_without_opencv_prefix(tmp_path):
    # libtiff's LZW error came through OpenCV's logger as "[ERROR:0@0.2] global
    # grfmt_tiff.cpp:117 TIFF_Error ..." while the damaged image was used
    good = tmp_path / "good.tif"
    cv2.imwrite(str(good), np.tile(_ramp(60, 80), (4, 4)), [cv2.IMWRITE_TIFF_COMPRESSION, 5])
    data = good.read_bytes()
    path = tmp_path / "x.tif"
    path.write_bytes(data[:8] + bytes(200) + data[208:])  # the start of the LZW strip zeroed
    with pytest.raises(InputError) as info:
        read_grey(path)
    message = str(info.value)
    assert message.startswith(f"{path}: the TIFF decoder lost image data (libtiff error: ")
    assert "[ERROR" not in message and "grfmt_tiff" not in message


def test_decoder_error_names_the_file(tmp_path, capfd):
    path = tmp_path / "x.png"
    cv2.imwrite(str(path), np.tile(_ramp(60, 80), (4, 4)))
    data = bytearray(path.read_bytes())
    data[data.find(b"IDAT") + 30] ^= 0xFF
    path.write_bytes(bytes(data))
    capfd.readouterr()
    with pytest.raises(InputError, match=rf"^{path}: .*could not decode this PNG file"):
        read_grey(path)
    assert capfd.readouterr().err == ""
