"""Fuzz the nesting image reader with valid and damaged PNG, JPEG, TIFF and BMP files
(issue #18; strategies in :mod:`tests.fuzz.image_strategies`).

Every file is either read or refused with ``InputError`` (exit 3) on one line that names
the file; nothing is printed (the decoders' own lines are caught); never another exception.
Two properties go further:

- valid synthetic plans of every layout decode to the grey level an independent reference
  computes (lossless formats exactly; the darkest channel; alpha over white);
- a damaged PNG that is read without a decoder message has exactly the pixels of the
  original: PNG's CRCs leave no silent change. The other formats have no checksum, so a
  damaged file can be read silently with other pixels (measured in docs/guide/limits.md):
  the reader says so with the warning ``no_checksum``.

Derandomized in CI (``tests/conftest.py``); about 10 s on two cores.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz.image_strategies import (
    FORMATS,
    SUFFIX,
    damaged_image,
    plan_pixels,
    sample_image,
    synthetic_plan,
)

# inputs are whole files: hypothesis warns that their repr (for its report) is large
pytestmark = pytest.mark.filterwarnings(
    "ignore:Generating overly large repr:hypothesis.errors.HypothesisWarning")

FUZZ = settings(max_examples=30, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])


def _expected_grey(img: np.ndarray) -> np.ndarray:
    """The reader's grey level, computed here independently: the darkest of B, G, R; alpha
    composited over white (paper) in float64 and rounded half to even."""
    if img.ndim == 2:
        return img
    full = 255.0 if img.dtype == np.uint8 else 65535.0
    darkest = img[:, :, :3].min(axis=2).astype(np.float64)
    if img.shape[2] == 3:
        return darkest.astype(img.dtype)
    alpha = img[:, :, 3] / full
    return np.round(darkest * alpha + full * (1 - alpha)).astype(img.dtype)


def _read_or_refused(path, capfd, reader):
    """``reader(path)``, or None when refused as the contract says; nothing printed."""
    from nesting.errors import InputError

    capfd.readouterr()
    try:
        got = reader(path)
    except InputError as exc:
        got = None
        message = str(exc)
        assert exc.exit_code == 3
        assert message.startswith(f"{path}: ") and "\n" not in message, message
    assert capfd.readouterr() == ("", ""), "a decoder printed on its own"
    return got


@pytest.mark.parametrize("fmt", FORMATS)
def test_valid_synthetic_plans_decode_to_the_reference(tmp_path_factory, capfd, fmt):
    from nesting.read.imageio import decode_grey

    @FUZZ
    @given(synthetic_plan(fmt))
    def run(plan):
        img, data = plan
        path = tmp_path_factory.mktemp("img") / f"plan{SUFFIX[fmt]}"
        path.write_bytes(data)
        got = _read_or_refused(path, capfd, decode_grey)
        assert got is not None, "a valid image was refused"
        assert got.grey.shape == img.shape[:2]
        assert got.header.width_px == img.shape[1] and got.header.height_px == img.shape[0]
        # OpenCV writes RGBA TIFFs without ExtraSamples: libtiff warns, the pixels are right
        assert all(fmt == "tiff" and m.startswith("libtiff warning: ")
                   for m in got.decoder_messages), got.decoder_messages
        want = _expected_grey(img)
        if fmt == "jpeg":  # lossy: the grey level within the quantisation's reach
            err = np.abs(got.grey.astype(float) - want.astype(float))
            assert got.grey.dtype == np.uint8 and float(np.median(err)) <= 64
        else:
            assert got.grey.dtype == want.dtype
            assert np.array_equal(got.grey, want), "a lossless image decoded to other values"

    run()


@pytest.mark.parametrize("fmt", FORMATS)
def test_damaged_synthetic_plans(tmp_path_factory, capfd, fmt):
    from nesting.read.imageio import decode_grey

    @FUZZ
    @given(synthetic_plan(fmt).flatmap(lambda p: damaged_image(p[1])))
    def run(data):
        path = tmp_path_factory.mktemp("img") / f"bad{SUFFIX[fmt]}"
        path.write_bytes(data)
        _read_or_refused(path, capfd, decode_grey)

    run()


SAMPLES = [("png", "lzw"), ("jpeg", "lzw"), ("tiff", "lzw"), ("tiff", "none"), ("bmp", "lzw")]


@pytest.mark.parametrize(("fmt", "compression"), SAMPLES,
                         ids=["png", "jpeg", "tiff-lzw", "tiff-none", "bmp"])
def test_damaged_sample_plan(tmp_path_factory, capfd, fmt, compression):
    """The bundled plan, damaged, through the whole image reader (``read_plan_image``)."""
    from nesting.read.raster import read_plan_image

    original = plan_pixels()
    original_grey = original if original.ndim == 2 else original.min(axis=2)

    @settings(FUZZ, max_examples=12)
    @given(damaged_image(sample_image(fmt, compression)))
    def run(data):
        path = tmp_path_factory.mktemp("img") / f"plan{SUFFIX[fmt]}"
        path.write_bytes(data)
        plan = _read_or_refused(path, capfd,
                                lambda p: read_plan_image(p, sheet_mm=(600.0, 400.0)))
        if plan is None:
            return
        codes = {p.code for p in plan.problems}
        assert ("no_checksum" in codes) == (fmt != "png")
        if fmt == "png" and "decoder_warning" not in codes:
            from nesting.read.imageio import decode_grey

            grey = decode_grey(path).grey
            assert grey.shape == original_grey.shape and np.array_equal(grey, original_grey), \
                "a damaged PNG read without a word has other pixels"

    run()


@settings(FUZZ, max_examples=40)
@given(st.sampled_from(FORMATS), st.binary(max_size=300))
def test_signature_and_garbage(tmp_path_factory, capfd, fmt, tail):
    """A valid signature followed by anything: read or refused, never a crash."""
    from nesting.read.imageio import decode_grey

    head = sample_image(fmt)[:int.from_bytes(tail[:1] or b"\x08", "big") % 64 + 2]
    path = tmp_path_factory.mktemp("img") / f"g{SUFFIX[fmt]}"
    path.write_bytes(head + tail)
    _read_or_refused(path, capfd, decode_grey)
