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


# ----------------------------------------------------------------------------- hardening (#18)

def _file(tmp_path, text, name="predicted.csv"):
    f = tmp_path / name
    f.write_text(text, encoding="utf-8")
    return f


@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "folder"])
def test_what_is_not_a_regular_file_is_refused(tmp_path, kind):
    import os
    import pathlib

    if kind == "fifo":
        path = tmp_path / "predicted.csv"
        os.mkfifo(path)
    else:
        path = pathlib.Path("/dev/zero") if kind == "dev-zero" else tmp_path
    with pytest.raises(InputError, match="not a regular file") as info:
        read_predicted_csv(path)
    assert str(path) in str(info.value)


def test_bytes_read_are_capped(tmp_path, monkeypatch):
    import metro.io.predicted as mod

    f = _file(tmp_path, predicted_csv_text(sample()))
    monkeypatch.setattr(mod, "MAX_PREDICTED_BYTES", 100)
    with pytest.raises(InputError, match="more than the limit of 100 bytes"):
        read_predicted_csv(f)


def test_a_truncated_file_is_refused(tmp_path):
    # bug (#18): a predicted.csv cut short was compared as if it were the whole run
    text = predicted_csv_text(sample())
    for cut_at in (len(text) - 1, len(text) - 3, len(text) - 12):
        f = _file(tmp_path, text[:cut_at])
        with pytest.raises(InputError, match=r"line 6: .*truncated"):
            read_predicted_csv(f)
    assert len(read_predicted_csv(_file(tmp_path, text))) == 5


def _rows(tmp_path, t, seg):
    lines = [",".join(COLUMNS)] + [f"{ti},0,0,0,0,{si},0,1" for ti, si in zip(t, seg, strict=True)]
    return _file(tmp_path, "\n".join(lines) + "\n")


def test_time_going_backwards_is_refused_with_the_line(tmp_path):
    f = _rows(tmp_path, [0, 0.001, 0.002, 0.0015, 0.003], [0, 0, 0, 0, 0])
    with pytest.raises(InputError, match=r"predicted.csv line 5: t goes back"):
        read_predicted_csv(f, ordered=True)
    assert len(read_predicted_csv(f)) == 5  # the format allows it; metro compare does not


@pytest.mark.parametrize(("seg", "line"), [([0, 0, 99999, 1, 1], 4), ([0, 0, 1, 1, 99999], 6),
                                           ([0, 1, 2, 1, 2], 5),
                                           ([10001, 10001, 10002, 10002, 10003], 2)])
def test_implausible_segment_indices_are_refused_with_the_line(tmp_path, seg, line):
    # bug (#18): a segment index of 99999 was taken as it came
    f = _rows(tmp_path, [0, 0.001, 0.002, 0.003, 0.004], seg)
    with pytest.raises(InputError, match=rf"predicted.csv line {line}: segment"):
        read_predicted_csv(f, ordered=True)


def _awkward(n=3000, seed=3):
    """Values that test a formatter: ties at the 6th / 9th decimal (multiples of 2^-10,
    2^-7), negative zero and tiny negatives ("-0.000000"), big and random values."""
    rng = np.random.default_rng(seed)
    x = rng.normal(0, 500, n)
    special = [0.0, -0.0, -1e-12, 1e-12, 0.0078125, -0.0078125, 1e7, -1e7, 0.5, -0.5,
               9.9999999995, -0.9999999995, 123456.789] + [j / 1024 for j in range(-40, 40)]
    x[:len(special)] = special
    e = rng.normal(0, 50, n)
    e[:len(special)] = special
    return PredictedContour(t_s=np.arange(n) * 1e-3, x_ref_mm=x, y_ref_mm=-x[::-1],
                            x_mm=x * 1.001, y_mm=rng.uniform(-1e-8, 1e-8, n),
                            segment=rng.integers(0, 10**6, n), contour_error_um=e,
                            cut=rng.integers(0, 2, n).astype(bool))


def test_writer_text_is_np_savetxt_byte_for_byte(tmp_path, monkeypatch):
    import metro.io.predicted as mod

    p = _awkward()
    old = io.StringIO()
    np.savetxt(old, p.to_array(), fmt=mod._FORMATS, delimiter=",",
               header=",".join(COLUMNS), comments="")
    monkeypatch.setattr(mod, "CHUNK_ROWS", 1000)          # several chunks, a short last one
    write_predicted_csv(tmp_path / "p.csv", p)
    assert (tmp_path / "p.csv").read_text() == old.getvalue() == predicted_csv_text(p)


def test_thinned_rows_keep_every_element_and_the_cut_edges():
    from metro.io.predicted import thinned_rows

    seg = np.array([0] * 25 + [1] * 3 + [2] * 30)
    cut = np.zeros(seg.size, dtype=bool)
    cut[40:50] = True
    rows = thinned_rows(seg, cut, 10).tolist()
    assert set(range(0, 58, 10)) <= set(rows)
    assert {24, 25, 27, 28, 39, 40, 49, 50, 57} <= set(rows)
    assert len(rows) == len(set(rows)) and rows == sorted(rows)
    assert thinned_rows(seg, cut, 1).tolist() == list(range(seg.size))
    with pytest.raises(InputError, match="every: expected an integer >= 1"):
        thinned_rows(seg, cut, 0)
    p = sample(12)
    back = read_predicted_csv(io.StringIO(_text(p, every=5)))
    assert back.t_s.tolist() == pytest.approx(p.t_s[thinned_rows(p.segment, p.cut, 5)])


def _text(p, **kw):
    buf = io.StringIO()
    write_predicted_csv(buf, p, **kw)
    return buf.getvalue()


def test_writer_leaves_nothing_on_an_error(tmp_path, monkeypatch):
    import metro.io.predicted as mod

    def boom(*a, **k):
        raise OSError("disk full")

    monkeypatch.setattr(mod, "_format_block", boom)
    with pytest.raises(OSError, match="disk full"):
        write_predicted_csv(tmp_path / "p.csv", sample())
    assert list(tmp_path.iterdir()) == []


@given(st.lists(st.floats(-1e9, 1e9, allow_nan=False, allow_infinity=False), min_size=1,
                max_size=60),
       st.integers(-12, 9))
@settings(max_examples=200, deadline=None)
def test_the_fixed_point_text_is_np_savetxt_at_every_magnitude(values, exponent):
    # the writer's digits come from float arithmetic (exact below 2^52, ties by Python):
    # equal to np.savetxt's text for values of every size, with each column's decimals
    import metro.io.predicted as mod

    x = np.array(values) * 10.0 ** exponent
    cols = [x, x, -x, x / 3, x * 7, np.rint(np.abs(x) % 1e7), x / 11, (np.abs(x) > 1).astype(float)]
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack(cols), fmt=mod._FORMATS, delimiter=",")
    assert mod._format_block(cols, ",".join(mod._FORMATS) + "\n") == buf.getvalue()
