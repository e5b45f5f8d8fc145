"""Tests of feeddrive.predicted: the predicted.csv writer and reader (round trip, errors)."""

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.errors import InputError
from feeddrive.predicted import COLUMNS, PredictedPath, read_predicted, write_predicted


def sample(n=5):
    t = np.arange(n) * 1e-3
    return PredictedPath(t_s=t, x_ref_mm=np.cos(t), y_ref_mm=np.sin(t), x_mm=np.cos(t) - 1e-3,
                         y_mm=np.sin(t), segment=np.arange(n) // 2,
                         contour_error_um=np.linspace(-1, 1, n))


def test_header_and_round_trip_file(tmp_path):
    p = sample()
    write_predicted(tmp_path / "predicted.csv", p)
    text = (tmp_path / "predicted.csv").read_text()
    assert text.splitlines()[0] == ",".join(COLUMNS) == "t,x_ref,y_ref,x,y,segment,contour_error"
    back = read_predicted(tmp_path / "predicted.csv")
    # written with 9 decimals (mm) and 6 (s, um): round trip within half a unit of those
    np.testing.assert_allclose(back.x_mm, p.x_mm, atol=5e-10)
    np.testing.assert_allclose(back.t_s, p.t_s, atol=5e-7)
    assert back.segment.tolist() == [0, 0, 1, 1, 2]


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e4, 1e4), st.floats(-1e3, 1e3), st.integers(0, 10**6)),
                min_size=1, max_size=20))
def test_round_trip_property(rows):
    x = np.array([r[0] for r in rows])
    e = np.array([r[1] for r in rows])
    seg = np.array([r[2] for r in rows])
    p = PredictedPath(t_s=np.arange(len(rows)) * 1e-3, x_ref_mm=x, y_ref_mm=-x, x_mm=x,
                      y_mm=x, segment=seg, contour_error_um=e)
    buf = io.StringIO()
    write_predicted(buf, p)
    back = read_predicted(io.StringIO(buf.getvalue()))
    np.testing.assert_allclose(back.x_mm, x, atol=5e-10 + 1e-15 * np.abs(x).max())
    np.testing.assert_allclose(back.contour_error_um, e, atol=5e-7 + 1e-15 * np.abs(e).max())
    assert back.segment.tolist() == seg.tolist()


def test_validation():
    with pytest.raises(InputError, match="x_mm: expected 5 values like t_s, got 4"):
        PredictedPath(t_s=np.zeros(5), x_ref_mm=np.zeros(5), y_ref_mm=np.zeros(5),
                      x_mm=np.zeros(4), y_mm=np.zeros(5), segment=np.zeros(5, int),
                      contour_error_um=np.zeros(5))
    with pytest.raises(InputError, match="segment: expected integer element indices"):
        PredictedPath(t_s=[0.0], x_ref_mm=[0.0], y_ref_mm=[0.0], x_mm=[0.0], y_mm=[0.0],
                      segment=[0.5], contour_error_um=[0.0])
    with pytest.raises(InputError, match="y_mm: values must be finite"):
        PredictedPath(t_s=[0.0], x_ref_mm=[0.0], y_ref_mm=[0.0], x_mm=[0.0], y_mm=[np.nan],
                      segment=[0], contour_error_um=[0.0])


def test_reader_errors(tmp_path):
    with pytest.raises(InputError, match="line 1: expected the predicted.csv header t,x_ref"):
        read_predicted(io.StringIO("t,x,y\n0,0,0\n"))
    with pytest.raises(InputError, match="line 3: expected 7 numbers"):
        read_predicted(io.StringIO("t,x_ref,y_ref,x,y,segment,contour_error\n"
                                   "0,0,0,0,0,0,0\n0,0,0,0,0\n"))
    with pytest.raises(InputError, match="line 2: segment must be a non-negative integer"):
        read_predicted(io.StringIO("t,x_ref,y_ref,x,y,segment,contour_error\n0,0,0,0,0,0.5,0\n"))
    with pytest.raises(InputError, match="cannot read"):
        read_predicted(tmp_path / "missing.csv")
    with pytest.raises(InputError, match="expected a PredictedPath"):
        write_predicted(io.StringIO(), {"t": [0]})
