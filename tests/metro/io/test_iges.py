"""IGES reader and writer on hand-built files: sections, delimiters, entities, errors."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from metro.errors import InputError, UnitsError
from metro.io import read_points, write_iges
from metro.io.iges import read_iges
from metro.io.iges_format import tokenize
from metro.io.iges_write import iges_text
from metro.io.nurbs import bspline_points


def _global(pd=",", rd=";", units_flag=2, units_name="2HMM", product="4Htest"):
    f = [f"1H{pd}", f"1H{rd}", product, "6Ht.igs", "4Hmine", "3H1.0", "32", "38", "6", "308",
         "15", product, "1.", str(units_flag), units_name, "1", "0.", "15H20000101.000000",
         "1.E-08", "1000.", "2Hme", "2Hus", "11", "0", "15H20000101.000000"]
    return pd.join(f) + rd


def _iges(entities, *, gtext=None, pd=",", rd=";"):
    """Hand-built IGES text: entities are (type, form, params-without-type, xform_ptr)."""
    gtext = gtext or _global(pd, rd)
    s = ["hand-made test file"]
    g = [gtext[i:i + 72] for i in range(0, len(gtext), 72)]
    d, p = [], []
    for k, (etype, form, params, xform) in enumerate(entities):
        dseq = 2 * k + 1
        text = f"{etype}{pd}{params}{rd}"
        chunks = []
        # cut only after a delimiter so that no parameter is split across lines
        while text:
            if len(text) <= 64:
                chunks.append(text)
                break
            cut = max(text.rfind(pd, 0, 64), text.rfind(rd, 0, 64)) + 1
            chunks.append(text[:cut])
            text = text[cut:]
        start = len(p) + 1
        p += [f"{c:<64} {dseq:>7}" for c in chunks]
        d.append(f"{etype:>8}{start:>8}{0:>8}{0:>8}{0:>8}{0:>8}{xform:>8}{0:>8}00000000")
        d.append(f"{etype:>8}{0:>8}{0:>8}{len(chunks):>8}{form:>8}" + " " * 32)
    out = []
    for letter, lines in (("S", s), ("G", g), ("D", d), ("P", p)):
        out += [f"{line:<72}{letter}{i:>7}" for i, line in enumerate(lines, 1)]
    out.append(f"{f'S{len(s):>7}G{len(g):>7}D{len(d):>7}P{len(p):>7}':<72}T{1:>7}")
    return "\n".join(out) + "\n"


def _read(tmp_path, text, **kw):
    f = tmp_path / "t.igs"
    f.write_text(text)
    return read_iges(f, **kw)


def test_points_and_units(tmp_path):
    cloud = _read(tmp_path, _iges([(116, 0, "1.,2.,3.,0", 0), (116, 0, "4.,5.,6.", 0)]))
    assert cloud.points_3d.tolist() == [[1, 2, 3], [4, 5, 6]]
    assert cloud.units == "mm" and cloud.units_source == "file"
    inch = _iges([(116, 0, "1.,2.,0.", 0)], gtext=_global(units_flag=1, units_name="4HINCH"))
    assert _read(tmp_path, inch).points.tolist() == [[25.4, 50.8]]
    by_name = _iges([(116, 0, "1.,2.,0.", 0)], gtext=_global(units_flag=3, units_name="2HUM"))
    assert _read(tmp_path, by_name).points.tolist() == [[1e-3, 2e-3]]
    over = _read(tmp_path, inch, units="mm")
    assert over.points.tolist() == [[1.0, 2.0]] and over.skipped[0].code == "units-override"


def test_unknown_unit_name_refused(tmp_path):
    text = _iges([(116, 0, "1.,2.,0.", 0)], gtext=_global(units_flag=3, units_name="4HYARD"))
    with pytest.raises(UnitsError, match="unit name \\(field 15\\) 'YARD' unknown"):
        _read(tmp_path, text)


def test_custom_delimiters_and_hollerith_holding_them(tmp_path):
    g = _global(pd="/", rd="#", product="7HA/B#C,D")
    text = _iges([(116, 0, "1.5/-.5/1.", 0)], gtext=g, pd="/", rd="#")
    assert _read(tmp_path, text).points_3d.tolist() == [[1.5, -0.5, 1.0]]
    assert tokenize("3HA,B,,2.;") == ["\x00A,B", "", "2."]
    assert tokenize("2H;;,1;") == ["\x00;;", "1"]


def _number():
    digits = st.text("0123456789", min_size=0, max_size=5)
    return st.tuples(st.sampled_from(["", "-", "+"]), digits, st.booleans(), digits,
                     st.sampled_from(["", "E", "D", "e", "d"]), st.sampled_from(["", "-", "+"]),
                     st.integers(0, 20)).filter(
        lambda t: (t[1] or t[3]) and (t[2] or not t[3])).map(
        lambda t: t if abs(_text(t)[1]) <= 1e6 else (*t[:5], "-", t[6]))  # coordinate limit


def _text(t):
    sign, ip, dot, fp, exp, esign, e = t
    text = sign + ip + ("." if dot else "") + fp + (f"{exp}{esign}{e}" if exp else "")
    return text, float(f"{sign}{ip or '0'}.{fp or '0'}e{esign if exp else ''}{e if exp else 0}")


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(_number(), _number(), _number()), min_size=1, max_size=6))
def test_number_formats(tmp_path_factory, rows):
    entities, expected = [], []
    for row in rows:
        texts = [_text(t) for t in row]
        entities.append((116, 0, ",".join(t for t, _ in texts), 0))
        expected.append([v for _, v in texts])
    f = tmp_path_factory.getbasetemp() / "iges-numbers.igs"
    f.write_text(_iges(entities))
    np.testing.assert_array_equal(read_iges(f).points_3d, np.array(expected))


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(*[st.floats(-9.99e5, 9.99e5, allow_subnormal=False)] * 3), min_size=1,
                max_size=30),
       st.sampled_from(["points", "copious", "polyline"]), st.sampled_from(["mm", "inch"]))
def test_writer_round_trip(tmp_path_factory, pts, kind, units):
    f = tmp_path_factory.getbasetemp() / "iges-writer.igs"
    write_iges(f, pts, kind=kind, units=units)
    cloud = read_points(f, plane="xy")
    # the writer stores the shortest exact decimal; inch -> mm conversion costs 1 ulp-ish
    np.testing.assert_allclose(cloud.points_3d, np.array(pts), rtol=1e-15, atol=1e-9)
    assert cloud.units == units and all(len(line) == 80 for line in f.read_text().splitlines())


def test_copious_forms_and_lines(tmp_path):
    text = _iges([
        (106, 1, "1,3,7.,0.,0.,1.,0.,1.,1.", 0),
        (106, 2, "2,2,1.,2.,3.,4.,5.,6.", 0),
        (106, 3, "3,1,1.,1.,1.,0.,0.,1.", 0),
        (106, 11, "1,2,0.,9.,9.,8.,8.", 0),
        (106, 12, "2,2,0.,0.,0.,1.,1.,1.", 0),
        (106, 63, "1,4,0.,0.,0.,1.,0.,0.,1.,0.,0.", 0),   # closed: last = first, dropped
        (110, 0, "0.,0.,0.,1.,0.,0.", 0), (110, 0, "1.,0.,0.,1.,1.,0.", 0),  # shared end
        (106, 20, "1,2,0.,0.,0.,1.,1.", 0),
        (100, 0, "0.,0.,0.,1.,0.,1.,0.", 0),
    ])
    cloud = _read(tmp_path, text)
    assert [e.n_points for e in cloud.entities] == [3, 2, 1, 2, 2, 3, 2, 1]
    assert cloud.points_3d[:3].tolist() == [[0, 0, 7], [1, 0, 7], [1, 1, 7]]
    assert cloud.points_3d[-3:].tolist() == [[0, 0, 0], [1, 0, 0], [1, 1, 0]]
    assert [(p.code, p.where) for p in cloud.skipped] == [("annotation-entity", "D 17"),
                                                          ("skipped-entity", "D 19")]
    assert "100 (circular arc)" in cloud.skipped[1].message
    assert cloud.curve_ids.tolist() == [0, 0, 0, 1, 1, 2, 3, 3, 4, 4, 5, 5, 5, 6, 6, 7]


def test_transformation_matrices_chain(tmp_path):
    rot90 = "0.,-1.,0.,10.,1.,0.,0.,20.,0.,0.,1.,30."     # rotate 90 deg about z, then shift
    scale2 = "2.,0.,0.,0.,0.,2.,0.,0.,0.,0.,2.,0."
    text = _iges([(124, 0, rot90, 3), (124, 0, scale2, 0), (116, 0, "1.,0.,0.", 1),
                  (116, 0, "1.,0.,0.", 3)])
    cloud = _read(tmp_path, text)
    # first point: 2 * (R p + t) = 2 * ((0, 1, 0) + (10, 20, 30)); second: 2 p
    assert cloud.points_3d.tolist() == [[20, 42, 60], [2, 0, 0]]
    bad = _iges([(116, 0, "0.,0.,0.", 0), (116, 0, "1.,0.,0.", 1)])
    with pytest.raises(InputError, match="D section sequence 3: transformation pointer 1 is "
                                         "entity 116, not 124"):
        _read(tmp_path, bad)


def _bspline_params(knots, w, cp, deg, t0, t1, closed=0):
    k = len(w) - 1
    vals = [k, deg, 0, closed, 0, 0, *knots, *w, *np.ravel(cp), t0, t1]
    return ",".join(repr(float(v)) if isinstance(v, float) else str(v) for v in vals)


@pytest.mark.parametrize("deg", [1, 2, 3, 5])
def test_bspline_matches_scipy(tmp_path, deg):
    rng = np.random.default_rng(deg)
    n = deg + 6
    inner = np.sort(rng.uniform(0, 1, n - deg - 1))
    knots = np.r_[[0.0] * (deg + 1), inner, [1.0] * (deg + 1)]
    w = rng.uniform(0.5, 2.0, n)
    cp = rng.normal(size=(n, 3)) * 10
    text = _iges([(126, 0, _bspline_params(knots.tolist(), w.tolist(), cp, deg, 0.0, 1.0), 0)])
    cloud = _read(tmp_path, text, curve_points=57)
    t = np.linspace(0, 1, 57)
    # independent: scipy's B-spline of the homogeneous coordinates, divided by the weights
    ref = BSpline(knots, cp * w[:, None], deg)(t) / BSpline(knots, w, deg)(t)[:, None]
    np.testing.assert_allclose(cloud.points_3d, ref, rtol=0, atol=1e-9)


def test_rational_full_circle_is_exact(tmp_path):
    # the classic 9-point rational quadratic circle, radius 22 about (5, -3)
    s = np.sqrt(0.5)
    cp = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1],
                   [1, 0]], float) * 22 + [5, -3]
    cp = np.column_stack([cp, np.zeros(9)])
    w = [1, s, 1, s, 1, s, 1, s, 1]
    knots = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    params = _bspline_params([float(k) for k in knots], [float(x) for x in w], cp, 2, 0.0, 1.0,
                             closed=1)
    cloud = _read(tmp_path, _iges([(126, 0, params, 0)]), curve_points=101)
    r = np.hypot(cloud.points[:, 0] - 5, cloud.points[:, 1] + 3)
    np.testing.assert_allclose(r, 22.0, rtol=0, atol=1e-12)   # exact circle, rounding only
    assert cloud.n_points == 100  # closed curve: the repeated end point is dropped
    step = _read(tmp_path, _iges([(126, 0, params, 0)]), curve_step_mm=0.5)
    gaps = np.linalg.norm(np.diff(step.points, axis=0), axis=1)
    assert gaps.max() < 0.5 and gaps.min() > 0.49   # arc-length sampling, chord < arc


def test_bspline_points_clamped_ends():
    knots = [0, 0, 1, 1]
    out = bspline_points(knots, [1, 1], [[0, 0, 0], [2, 4, 0]], 1, [0.0, 0.5, 1.0])
    assert out.tolist() == [[0, 0, 0], [1, 2, 0], [2, 4, 0]]


# ----------------------------------------------------------------------------- errors

def _lines(text):
    return text.splitlines()


def _join(lines):
    return "\n".join(lines) + "\n"


GOOD = _iges([(116, 0, "1.,2.,3.", 0), (106, 2, "2,3,1.,2.,3.,4.,5.,6.,7.,8.,9.", 0)])


def _variants():
    lines = _lines(GOOD)
    n = len(lines)
    p_first = next(i for i, line in enumerate(lines) if line[72] == "P")
    t = lines[-1]
    yield "no T", _join(lines[:-1]), "P section sequence 2: file ends here without a T section"
    yield "T count", _join(lines[:-1] + [t[:23] + "9" + t[24:]]), \
        "T section sequence 1: says 9 D lines, the file has 4"
    back = list(lines)
    back[p_first] = back[p_first][:64] + f"{3:>8}" + back[p_first][72:]
    yield "back pointer", _join(back), "P section sequence 1: belongs to D 3, expected D 1"
    yield "seq", _join(lines[:p_first] + [lines[p_first][:73] + "      5"] + lines[p_first + 1:]), \
        "P section sequence 5: expected sequence number 1"
    d_odd = [x for i, x in enumerate(lines) if i != p_first - 1]
    yield "odd D", _join(d_odd), "D section sequence 3: directory entry has only its first line"
    short = lines[:2] + ["abc"] + lines[3:]
    yield "short", _join(short), "line 3: shorter than 73 columns"
    letters = lines[:2] + [lines[2][:72] + "X" + lines[2][73:]] + lines[3:]
    yield "letter", _join(letters), "column 73 is 'X'"
    order = lines[1:3] + [lines[0]] + lines[3:n]
    yield "order", _join(order), "S line after the G section"
    few = _iges([(106, 2, "2,3,1.,2.,3.,4.", 0)])
    yield "few values", few, "P section sequence 1: entity 106 \\(D 1\\) needs 9 values"
    many = ",".join(["1.5"] * 100)       # long plain-number data: the numpy fast path
    yield "few values, long", _iges([(106, 2, f"2,40,{many}", 0)]), \
        "P section sequence 1: entity 106 \\(D 1\\) needs 120 values from parameter 4, got 100"
    ptr = _lines(GOOD)
    ptr[3] = ptr[3][:8] + f"{40:>8}" + ptr[3][16:]
    yield "pointer", _join(ptr), "D section sequence 1: parameter data pointer 40"
    bad_num = _iges([(116, 0, "1.,2.,x", 0)])
    yield "number", bad_num, "P section sequence 1: entity 116 \\(D 1\\): not a number: 'x'"


@pytest.mark.parametrize(("label", "text", "message"), list(_variants()),
                         ids=[v[0] for v in _variants()])
def test_truncated_or_inconsistent_files_name_section_and_sequence(tmp_path, label, text,
                                                                   message):
    with pytest.raises(InputError, match=message):
        _read(tmp_path, text)


def test_compressed_and_binary_refused(tmp_path):
    with pytest.raises(InputError, match="compressed IGES"):
        _read(tmp_path, " " * 72 + "C      1\n")
    f = tmp_path / "b.igs"
    f.write_bytes(b"\x00\x01binary")
    with pytest.raises(InputError, match="binary IGES is not supported"):
        read_iges(f)


def test_writer_rejects_bad_input(tmp_path):
    with pytest.raises(InputError, match="expected one of points, copious, polyline"):
        iges_text([[0, 0]], kind="spline")
    with pytest.raises(InputError, match="shape"):
        iges_text(np.zeros((3, 4)))
    with pytest.raises(InputError, match="NaN"):
        iges_text([[0, np.nan]])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=12),
                min_size=1, max_size=5), st.sampled_from([(",", ";"), ("/", "#")]))
def test_hollerith_strings_may_hold_any_character(strings, delims):
    pd, rd = delims
    text = pd.join(f"{len(x)}H{x}" for x in strings) + f"{pd}1.5{rd}junk after the record"
    fields = tokenize(text, pd, rd)
    assert fields == ["\x00" + x for x in strings] + ["1.5"]


@pytest.mark.parametrize("variant", ["crlf", "no-final-newline", "crlf-no-final-newline",
                                     "trailing-blank-line"])
def test_line_endings(tmp_path, variant):
    text = _iges([(116, 0, "1.,2.,3.", 0), (106, 2, "2,2,1.,2.,3.,4.,5.,6.", 0)])
    if "crlf" in variant:
        text = text.replace("\n", "\r\n")
    if "no-final-newline" in variant:
        text = text.rstrip("\r\n")
    if variant == "trailing-blank-line":
        text += "\n"
    f = tmp_path / "e.igs"
    f.write_bytes(text.encode())
    assert read_iges(f).points_3d.tolist() == [[1, 2, 3], [1, 2, 3], [4, 5, 6]]


def test_many_points_fast_path_agrees_and_still_reports_bad_fields(tmp_path):
    rng = np.random.default_rng(1234)
    pts = rng.normal(size=(100, 3)) * 50
    ents = [(116, 0, ",".join(repr(float(v)) for v in p), 0) for p in pts]
    cloud = _read(tmp_path, _iges(ents))
    np.testing.assert_array_equal(cloud.points_3d, pts)     # exact: shortest repr read back
    ents[57] = (116, 0, "1.,nan,2.", 0)
    with pytest.raises(InputError, match="P section sequence 58: entity 116 \\(D 115\\): "
                                         "not a number: 'nan'"):
        _read(tmp_path, _iges(ents))
