"""CSV/TXT point reader: delimiters, decimal commas, headers, units, tolerant errors."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError, UnitsError
from metro.io import read_points
from metro.io.csv import parse_number, read_csv


def _write(tmp_path, text, name="p.csv"):
    f = tmp_path / name
    f.write_bytes(text.encode("utf-8") if isinstance(text, str) else text)
    return f


@pytest.mark.parametrize("text", [
    "1.5,2\n-3,4.25\n5,6\n",
    "1,5;2\n-3;4,25\n5;6\n",
    "1.5\t2\n-3\t4.25\n5\t6\n",
    "1,5\t2\n-3\t4,25\n5\t6\n",
    "  1.5   2\n-3 4.25\n   5 6  \n",
    "1,5 2\n-3 4,25\n5 6\n",
    "x, y\n1.5, 2\n-3, 4.25\n5, 6\n",
    "# CMM export\nX [mm];Y [mm]\n1,5;2 # first\n-3;4,25\n\n5;6\n",
    '"x","y"\n"1.5","2"\n"-3","4.25"\n"5","6"\n',
    "\ufeffX(mm)\tY(mm)\r\n1,5\t2\r\n-3\t4,25\r\n5\t6\r\n",
])
def test_delimiters_decimal_comma_header_comments(tmp_path, text):
    cloud = read_csv(_write(tmp_path, text))
    # exact: these decimal strings are parsed by float() after normalisation
    assert cloud.points.tolist() == [[1.5, 2.0], [-3.0, 4.25], [5.0, 6.0]]
    assert cloud.skipped == ()
    assert cloud.format == "csv" and cloud.n_points == 3


def test_utf16_export(tmp_path):
    f = tmp_path / "w.txt"
    f.write_bytes("X;Y\r\n1,5;2\r\n-3;4,25\r\n5;6\r\n".encode("utf-16"))
    assert read_csv(f).points.tolist() == [[1.5, 2.0], [-3.0, 4.25], [5.0, 6.0]]


def test_columns_by_header_name_in_any_order(tmp_path):
    cloud = read_csv(_write(tmp_path, "id;Z;Y;X\n1;0;2;1\n2;0;4;3\n3;0;6;5\n"))
    assert cloud.points.tolist() == [[1, 2], [3, 4], [5, 6]]
    assert cloud.header == ("id", "Z", "Y", "X")


def test_point_number_column_skipped_and_reported(tmp_path):
    cloud = read_csv(_write(tmp_path, "1 10 20 0\n2 11 21 0\n3 12 22 0\n"))
    assert cloud.points.tolist() == [[10, 20], [11, 21], [12, 22]]
    assert [p.code for p in cloud.skipped] == ["extra-columns"]


def test_units_from_comment_header_and_option(tmp_path):
    f = _write(tmp_path, "# units: inch\n1 2\n3 4\n5 6\n")
    cloud = read_csv(f)
    assert cloud.units == "inch" and cloud.units_source == "file"
    np.testing.assert_allclose(cloud.points[0], [25.4, 50.8], rtol=0, atol=1e-12)
    g = _write(tmp_path, "x_um,y_um\n1000,2000\n3000,4000\n5,6\n", "g.csv")
    assert read_csv(g).points[0].tolist() == [1.0, 2.0]
    over = read_csv(f, units="mm")
    assert over.units_source == "option" and over.points[0].tolist() == [1.0, 2.0]
    assert [p.code for p in over.skipped] == ["units-override"]
    plain = read_csv(_write(tmp_path, "1 2\n3 4\n5 6\n", "h.txt"))
    assert plain.units == "mm" and plain.units_source == "default"


def test_unknown_units_list_the_valid_ones(tmp_path):
    with pytest.raises(UnitsError, match="expected one of mm, inch, um"):
        read_csv(_write(tmp_path, "1 2\n3 4\n"), units="furlong")


def test_few_bad_lines_reported_with_line_numbers(tmp_path):
    lines = [f"{i}.5;{i}" for i in range(20)]
    lines[4] = "1;2;3"
    lines[11] = "abc;2"
    cloud = read_csv(_write(tmp_path, "\n".join(lines) + "\n"))
    assert cloud.n_points == 18
    assert [(p.code, p.where) for p in cloud.skipped] == [("bad-line", "line 5"),
                                                          ("bad-line", "line 12")]
    assert "expected 2 fields separated by semicolon, got 3" in cloud.skipped[0].message
    assert "field 1 ('abc') is not a number" in cloud.skipped[1].message


def test_mostly_garbage_refused_listing_first_problems(tmp_path):
    text = "1 2\n3 4\nhello world\nfoo bar\n1 2 x\nbaz qux\n5 nan\n"
    with pytest.raises(InputError, match=r"p.csv: 5 of 7 data lines are not points .*"
                                         r"first problems: line 3: .*; line 4: .*; line 5: "):
        read_csv(_write(tmp_path, text))


@pytest.mark.parametrize(("text", "message"), [
    ("", "no data lines"),
    ("# only a comment\n", "no data lines"),
    ("a b c\nd e f\n", "no line of 2 or more numbers"),
    ("1\n2\n3\n", "no line of 2 or more numbers"),
    (b"\x00\x01\x02binary", "binary file"),
    ("a;b\n1;2\n3;4\n", None),
])
def test_unreadable_files(tmp_path, text, message):
    f = _write(tmp_path, text)
    if message is None:  # a header without x/y names: positional columns
        assert read_csv(f).n_points == 2
        return
    with pytest.raises(InputError, match=message):
        read_csv(f)


def test_header_without_y_refused(tmp_path):
    with pytest.raises(InputError, match="line 1: header 'x z' has no x and y columns"):
        read_csv(_write(tmp_path, "x z\n1 2\n3 4\n"))


def test_3d_points_on_plane_parallel_to_yz(tmp_path):
    t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    rows = [f"7.5 {float(np.cos(a))!r} {float(np.sin(a))!r}" for a in t]
    cloud = read_points(_write(tmp_path, "\n".join(rows) + "\n", "c.txt"))
    assert cloud.plane.name == "yz" and cloud.plane.method == "coordinate"
    np.testing.assert_array_equal(cloud.points, np.column_stack([np.cos(t), np.sin(t)]))


# ----------------------------------------------------------------------------- hypothesis

def _number_text():
    """A number in the formats CMM and Fortran software write, with its canonical form."""
    digits = st.text("0123456789", min_size=0, max_size=6)

    def valid(t):
        # a number has a digit, and a fraction needs its point (mapped, not filtered: a
        # filter rejecting ~45 % of the draws trips hypothesis's health check)
        sign, ip, dot, fp, exp, esign, e = t
        if exp and esign != "-":  # stay within the reader's bound (|x| <= 1e6 mm)
            e = min(e, max(0, 5 - len(ip.lstrip("0"))))
        return sign, ip or ("" if fp else "0"), dot or bool(fp), fp, exp, esign, e

    return st.tuples(st.sampled_from(["", "-", "+"]), digits, st.booleans(), digits,
                     st.sampled_from(["", "e", "E", "d", "D"]),
                     st.sampled_from(["", "-", "+"]), st.integers(0, 30)).map(valid)


def _render(parts, decimal_comma):
    sign, ip, dot, fp, exp, esign, e = parts
    text = sign + ip + ("." if dot else "") + fp + (f"{exp}{esign}{e}" if exp else "")
    canonical = f"{sign}{ip or '0'}.{fp or '0'}e{esign if exp else ''}{e if exp else 0}"
    if decimal_comma:
        text = text.replace(".", ",")
    return text, float(canonical)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(_number_text(), _number_text(), _number_text()), min_size=3,
                max_size=8),
       st.sampled_from([(",", False), (";", True), (";", False), ("\t", True), (" ", True),
                        ("  ", False)]))
def test_number_formats_round_trip(tmp_path_factory, rows, delim_dc):
    delim, dc = delim_dc
    lines, expected = [], []
    for row in rows:
        rendered = [_render(parts, dc) for parts in row]
        lines.append(delim.join(text for text, _ in rendered))
        expected.append([value for _, value in rendered])
    f = tmp_path_factory.getbasetemp() / "csv-hypothesis.txt"
    f.write_text("\n".join(lines) + "\n")
    cloud = read_csv(f, plane="xy")
    assert cloud.skipped == ()
    # exact: the reader must give the same double as float() of the canonical text
    np.testing.assert_array_equal(cloud.points_3d, np.array(expected))


@pytest.mark.parametrize(("text", "value"), [("1.5D-3", 1.5e-3), ("-.5", -0.5), ("1.", 1.0),
                                             ("+3", 3.0), ("2,5", 2.5)])
def test_parse_number_formats(text, value):
    assert parse_number(text, decimal_comma=True) == value


@pytest.mark.parametrize("text", ["nan", "inf", "1_000", "1e", ".", "-", "1.2.3", "0x10"])
def test_parse_number_rejects(text):
    with pytest.raises(ValueError, match="not a number"):
        parse_number(text)


# ----------------------------------------------------------------------------- hardening (#18)

def _fifo(tmp_path, name="pipe.csv"):
    import os

    f = tmp_path / name
    os.mkfifo(f)
    return f


@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "folder"])
def test_what_is_not_a_regular_file_is_refused(tmp_path, kind):
    # bug (#18): a FIFO blocked forever, /dev/zero was read until memory ran out, a folder
    # gave IsADirectoryError (and '' became '.')
    import pathlib

    path = {"fifo": lambda: _fifo(tmp_path), "dev-zero": lambda: pathlib.Path("/dev/zero"),
            "folder": lambda: tmp_path}[kind]()
    for reader in (read_csv, read_points):
        with pytest.raises(InputError, match="not a regular file") as info:
            reader(path)
        assert path.name in str(info.value) and "\n" not in str(info.value)


def test_missing_and_empty_names_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        read_points(tmp_path / "nope.csv")
    with pytest.raises(InputError, match="no file name"):
        read_points("")


def test_bytes_read_are_capped(tmp_path, monkeypatch):
    import metro.io

    f = _write(tmp_path, "0,0\n1,0\n1,1\n" * 10)
    monkeypatch.setattr(metro.io, "MAX_CSV_BYTES", 64)
    with pytest.raises(InputError, match=r"p.csv: .*more than the limit of 64 bytes"):
        read_csv(f)


@pytest.mark.parametrize("bad", ["1e308", "-2e6", "1e309"])
def test_coordinates_beyond_the_bound_are_refused_with_the_line(tmp_path, bad):
    # bug (#18): 1e308 was accepted, then the plane fit failed with LinAlgError (exit 70)
    from metro.io.csv import MAX_COORDINATE_MM

    assert MAX_COORDINATE_MM == 1e6
    f = _write(tmp_path, f"x,y,z\n0,0,0\n1,0,0\n0,1,{bad}\n1,1,0\n")
    with pytest.raises(InputError, match=r"p.csv line 4: z = \S+ mm is beyond ±1e\+06 mm"):
        read_csv(f)
    g = _write(tmp_path, "# units: inch\n0 0\n50000 0\n0 1\n", name="inch.csv")
    with pytest.raises(InputError, match="inch.csv line 3: "):
        read_csv(g)  # 50000 inch = 1.27e6 mm


def test_a_header_naming_an_axis_twice_is_refused(tmp_path):
    # bug (#18): "x,x,z" style headers read y from the z column without a word
    f = _write(tmp_path, "x,y,x\n1,2,3\n4,5,6\n7,8,9\n")
    with pytest.raises(InputError, match=r"p.csv line 1: header names x twice \(columns 1 and 3\)"):
        read_csv(f)


def test_unicode_line_separators_do_not_split_a_line(tmp_path):
    # bug (#18): str.splitlines() split "0,22\u20283,4" into two lines, a point 742 m away
    lines = [f"{22 * np.cos(a):.4f},{22 * np.sin(a):.4f}" for a in np.linspace(0, 6, 30)]
    lines[5] = lines[5] + "\u2028" + "742000,0"
    cloud = read_csv(_write(tmp_path, "\n".join(lines) + "\n"))
    assert cloud.n_points == 29
    assert [p.where for p in cloud.skipped if p.code == "bad-line"] == ["line 6"]
    assert np.abs(cloud.points).max() < 23
    old_mac = read_csv(_write(tmp_path, "0,0\r1,0\r1,1\r", name="cr.csv"))
    assert old_mac.n_points == 3
