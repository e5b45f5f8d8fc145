"""Image scale bounds (issue #18): --px-per-mm 1e-300 is refused, not a ZeroDivisionError."""

import pytest

from metro.resources import data_path
from nesting.errors import InputError
from nesting.read import raster_scale
from nesting.read.raster import read_plan_image


@pytest.mark.parametrize("value", [1e-300, 1e-9, 1e9, float("inf"), float("nan")])
def test_px_per_mm_bounded(value):
    with pytest.raises(InputError, match="px_per_mm: expected a number"):
        read_plan_image(data_path("samples/thesis-plan.png"), px_per_mm=value)


def test_px_per_mm_option_bounded():
    from click.testing import CliRunner

    from nesting.cli import cli as main

    res = CliRunner().invoke(main, ["analyze", str(data_path("samples/thesis-plan.png")),
                                    "--px-per-mm", "1e-300"])
    assert res.exit_code == 2 and f"{raster_scale.MIN_PX_PER_MM:g}" in res.output


def _png_header(width, height, depth, colour_type):
    import struct
    import zlib

    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + b"IHDR" + ihdr
            + struct.pack(">I", zlib.crc32(b"IHDR" + ihdr)))


@pytest.mark.parametrize("colour_type,channels", [(2, 3), (6, 4)])
def test_decoded_bytes_bounded_from_the_header(tmp_path, colour_type, channels):
    # issue #18: a 16-bit RGB/RGBA 12000^2 image is under the pixel limit but took 2.5-3.9 GB;
    # the decoded size (pixels x channels x bytes per sample) is bounded before decoding
    from nesting.read.imageio import DEFAULT_MAX_PIXELS, check_size, read_header

    path = tmp_path / "deep.png"
    path.write_bytes(_png_header(12000, 12000, 16, colour_type))  # no pixel data at all
    h = read_header(path)
    assert h.channels == channels and h.bit_depth == 16
    need = 12000 * 12000 * channels * 2
    with pytest.raises(InputError, match=rf"{path}: image is 12000x12000 with {channels} "
                                         rf"channels of 16 bit = {need} bytes decoded, more "
                                         r"than the limit of 600000000 .*--max-pixels"):
        read_plan_image(path, px_per_mm=1.0)
    check_size(h, DEFAULT_MAX_PIXELS * 2, name=str(path))  # the option raises the byte limit
    grey8 = tmp_path / "grey8.png"  # 8-bit grey at the pixel limit stays accepted
    grey8.write_bytes(_png_header(15000, 10000, 8, 0))
    check_size(read_header(grey8), DEFAULT_MAX_PIXELS, name=str(grey8))
