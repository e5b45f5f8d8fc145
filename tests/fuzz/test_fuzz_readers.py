"""Fuzz the toolkit's text readers with damaged copies of valid samples (issue #18).

Every damaged input must either be read or be refused with the package's ``InputError``
(exit 3) on one line naming the file: never another exception (an internal error, exit 70),
never a hang. Inputs: G-code (``data/samples/*.nc`` and a few programs of
``tests/data/gcode/programs``), metro point CSV (``data/samples/*.csv``), ``predicted.csv``
(written with :mod:`metro.io.predicted`), machine preset TOML and shop TOML. The CLIs are
fuzzed in a subprocess under memory and CPU limits in ``test_fuzz_cli.py``.

Derandomized in CI (``tests/conftest.py``); the example counts keep the whole suite near a
minute on two cores.

IGES, DXF and the raster images have their own modules (test_fuzz_iges.py, test_fuzz_dxf.py,
test_fuzz_images.py); the commands that read them are fuzzed in a subprocess under resource
limits (test_fuzz_cli.py).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from tests.fuzz.strategies import GCODE_PROGRAMS, ROOT, SAMPLES, damaged

FUZZ = settings(max_examples=25, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])

GCODE = sorted(SAMPLES.glob("*.nc")) + [GCODE_PROGRAMS / n for n in (
    "escriba_calibration_grbl.gcode", "laserweb_four_squares.gcode",
    "qtplasmac_metric_squares.ngc")]
CSV = sorted(SAMPLES.glob("*.csv"))
PRESETS = sorted((ROOT / "data" / "machines").glob("*.toml"))
SHOP = SAMPLES / "shop-example.toml"


def predicted_sample() -> bytes:
    from metro.io.predicted import PredictedContour, predicted_csv_text

    t = np.arange(40) * 1e-3
    a = t * 50
    p = PredictedContour(t_s=t, x_ref_mm=22 * np.cos(a), y_ref_mm=22 * np.sin(a),
                         x_mm=22 * np.cos(a) - 1e-3, y_mm=22 * np.sin(a),
                         segment=np.arange(40) // 10, contour_error_um=np.sin(a),
                         cut=np.arange(40) > 3)
    return predicted_csv_text(p).encode("utf-8")


def check_read(tmp_path, name, data, reader, error):
    """Run ``reader`` on ``data`` written as ``name``: read, or refused naming the file."""
    path = tmp_path / name
    path.write_bytes(data)
    try:
        reader(path)
    except error as exc:
        assert getattr(exc, "exit_code", None) == 3
        message = str(exc)
        assert name in message, message
        assert "\n" not in message.strip(), message


def _gcode_reader(path):
    from feeddrive.cnc.gcode import read_gcode

    return read_gcode(path)


def _feed_error():
    from feeddrive.errors import InputError

    return InputError


@pytest.mark.parametrize("sample", GCODE, ids=lambda p: p.name)
def test_gcode_reader(tmp_path_factory, sample):
    raw = sample.read_bytes()

    @FUZZ
    @given(damaged(raw))
    def run(data):
        check_read(tmp_path_factory.mktemp("g"), sample.name, data, _gcode_reader,
                   _feed_error())

    run()


@pytest.mark.parametrize("sample", CSV, ids=lambda p: p.name)
def test_point_csv_reader(tmp_path_factory, sample):
    from metro.errors import InputError
    from metro.io import read_points

    raw = sample.read_bytes()

    @settings(FUZZ, max_examples=40)
    @given(damaged(raw))
    def run(data):
        check_read(tmp_path_factory.mktemp("c"), sample.name, data, read_points, InputError)

    run()


def test_predicted_csv_reader(tmp_path_factory):
    from metro.errors import InputError
    from metro.io.predicted import read_predicted_csv

    raw = predicted_sample()

    @settings(FUZZ, max_examples=60)
    @given(damaged(raw))
    def run(data):
        check_read(tmp_path_factory.mktemp("p"), "predicted.csv", data,
                   lambda p: read_predicted_csv(p, ordered=True), InputError)

    run()


@pytest.mark.parametrize("sample", PRESETS, ids=lambda p: p.name)
def test_preset_loader(tmp_path_factory, sample):
    from feeddrive.machine.params import load_machine

    raw = sample.read_bytes()

    @settings(FUZZ, max_examples=30)
    @given(damaged(raw))
    def run(data):
        check_read(tmp_path_factory.mktemp("m"), sample.name, data, load_machine,
                   _feed_error())

    run()


def test_shop_loader(tmp_path_factory):
    from nesting.errors import InputError
    from nesting.quote import load_shop_config

    raw = SHOP.read_bytes()

    @settings(FUZZ, max_examples=60)
    @given(damaged(raw))
    def run(data):
        check_read(tmp_path_factory.mktemp("s"), "shop.toml", data, load_shop_config,
                   InputError)

    run()
