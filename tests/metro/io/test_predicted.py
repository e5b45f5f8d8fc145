"""metro.io.predicted: the predicted.csv dataclass, writer and reader (round trip, errors).

The reader's line-by-line refusals are tested in tests/metro/compare/test_compare.py; here the
writer, the dataclass's validation, the ``cut`` column and the first-version format.
"""

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.io.predicted import (
    COLUMNS,
    PredictedContour,
    predicted_csv_text,
    read_predicted_csv,
    write_predicted_csv,
)


def sample(n=5):
    t = np.arange(n) * 1e-3
    return PredictedContour(t_s=t, x_ref_mm=np.cos(t), y_ref_mm=np.sin(t),
                            x_mm=np.cos(t) - 1e-3, y_mm=np.sin(t), segment=np.arange(n) // 2,
                            contour_error_um=np.linspace(-1, 1, n),
                            cut=np.arange(n) % 3 != 0)


def test_header_and_round_trip_file(tmp_path):
    p = sample()
    write_predicted_csv(tmp_path / "predicted.csv", p)
    text = (tmp_path / "predicted.csv").read_text()
    assert text.splitlines()[0] == ",".join(COLUMNS) == \
        "t,x_ref,y_ref,x,y,segment,contour_error,cut"
    assert text.splitlines()[1].endswith(",0") and text.splitlines()[2].endswith(",1")
    back = read_predicted_csv(tmp_path / "predicted.csv")
    # written with 9 decimals (mm) and 6 (s, um): round trip within half a unit of those
    np.testing.assert_allclose(back.x_mm, p.x_mm, atol=5e-10)
    np.testing.assert_allclose(back.t_s, p.t_s, atol=5e-7)
    assert back.segment.tolist() == [0, 0, 1, 1, 2]
    assert back.cut.tolist() == [False, True, True, False, True]
    assert back.to_dict()["cut_samples"] == 3


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e4, 1e4), st.floats(-1e3, 1e3), st.integers(0, 10**6),
                          st.booleans()), min_size=1, max_size=20))
def test_round_trip_property(rows):
    x = np.array([r[0] for r in rows])
    e = np.array([r[1] for r in rows])
    seg = np.array([r[2] for r in rows])
    cut = np.array([r[3] for r in rows])
    p = PredictedContour(t_s=np.arange(len(rows)) * 1e-3, x_ref_mm=x, y_ref_mm=-x, x_mm=x,
                         y_mm=x, segment=seg, contour_error_um=e, cut=cut)
    back = read_predicted_csv(io.StringIO(predicted_csv_text(p)))
    np.testing.assert_allclose(back.x_mm, x, atol=5e-10 + 1e-15 * np.abs(x).max())
    np.testing.assert_allclose(back.contour_error_um, e, atol=5e-7 + 1e-15 * np.abs(e).max())
    assert back.segment.tolist() == seg.tolist()
    assert back.cut.tolist() == cut.tolist()


def test_first_version_files_are_read_with_cut_unknown():
    text = "t,x_ref,y_ref,x,y,segment,contour_error\n0,0,0,0,0,0,0\n0.001,1,0,1,0,0,0.5\n"
    p = read_predicted_csv(io.StringIO(text))
    assert p.cut is None and p.to_dict()["cut_samples"] is None
    assert p.contour_error_um.tolist() == [0.0, 0.5]
    # it cannot be written back without saying which samples are cut
    with pytest.raises(InputError, match="cut: unknown"):
        predicted_csv_text(p)


def test_validation():
    z5 = np.zeros(5)
    with pytest.raises(InputError, match="x_mm: expected 5 values like t_s, got 4"):
        PredictedContour(t_s=z5, x_ref_mm=z5, y_ref_mm=z5, x_mm=np.zeros(4), y_mm=z5,
                         segment=np.zeros(5, int), contour_error_um=z5)
    one = dict(t_s=[0.0], x_ref_mm=[0.0], y_ref_mm=[0.0], x_mm=[0.0], y_mm=[0.0],
               contour_error_um=[0.0])
    with pytest.raises(InputError, match="segment: expected non-negative integer"):
        PredictedContour(**one, segment=[0.5])
    with pytest.raises(InputError, match="segment: expected non-negative integer"):
        PredictedContour(**one, segment=[-1])
    with pytest.raises(InputError, match="y_mm: values must be finite"):
        PredictedContour(**{**one, "y_mm": [np.nan]}, segment=[0])
    with pytest.raises(InputError, match="cut: expected 0 or 1"):
        PredictedContour(**one, segment=[0], cut=[2])
    with pytest.raises(InputError, match="cut: expected 1 values like t_s, got 2"):
        PredictedContour(**one, segment=[0], cut=[True, False])


def test_reader_refuses_a_bad_cut_value():
    with pytest.raises(InputError, match="line 2: cut must be 0 or 1, got '0.5'"):
        read_predicted_csv(io.StringIO(",".join(COLUMNS) + "\n0,0,0,0,0,0,0,0.5\n"))


def test_writer_errors():
    with pytest.raises(InputError, match="expected a PredictedContour"):
        write_predicted_csv(io.StringIO(), {"t": [0]})
