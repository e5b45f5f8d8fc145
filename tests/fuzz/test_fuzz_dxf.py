"""Fuzz the DXF reader as the CLI calls it (``nesting.commands._options.load_plan``, issue #18).

Inputs, three strategies:

* **drawings**: DXF documents written by ezdxf (R12 and R2010) with a random mix of the
  entities the reader supports -- LINE, ARC, CIRCLE, ELLIPSE, LWPOLYLINE with bulges, 2-D and
  3-D POLYLINE, SPLINE, INSERT of nested blocks (scaled, rotated, mirrored), MINSERT arrays --
  plus TEXT and POINT, on random layers, with random $INSUNITS (also missing, 0 and
  unsupported codes), mirrored extrusions, degenerate pieces (zero radius, repeated vertices)
  and extreme numbers (1e308, 1e-320, -0) in the geometry;
* **tag damage**: such a drawing cut into its (group code, value) pairs, then pairs dropped,
  doubled, swapped for junk values (NaN, inf, 1e999999, text where a number belongs), group
  codes changed, the file cut at a pair, ENDSEC/EOF removed, a stray SECTION inserted;
* **byte damage**: the real corpus and samples damaged by :func:`tests.fuzz.strategies.damaged`
  (bit flips, truncation, huge and non-finite numbers, separators, BOMs).

Each input, with random reader options (``--units``, ``--sheet``, ``--open-loops``), must be
read -- and then measured by :func:`nesting.utilisation.utilisation` -- or refused with an
error of exit code 3 on one line naming the file: never another exception (an internal error,
exit 70), never a hang (each read runs under a 60 s alarm).
"""

from __future__ import annotations

import contextlib
import io
import math
import signal

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.fuzz.strategies import HUGE, NON_FINITE, ROOT, SAMPLES, damaged

FUZZ = settings(max_examples=25, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.data_too_large])
HANG_S = 60
CORPUS = ROOT / "tests" / "data" / "dxf"
BYTE_SAMPLES = [SAMPLES / "thesis-like.dxf", CORPUS / "deepnestsharp_Donut.dxf",
                CORPUS / "ezdxf_POLI-ALL210_12.dxf", CORPUS / "qcad_flange.dxf"]

# finite numbers that stress the geometry: extremes, tiny, negative zero, plain
NUMBERS = st.one_of(st.floats(-1000, 1000, allow_nan=False, allow_infinity=False),
                    st.sampled_from([0.0, -0.0, 1e-320, 1e-9, 1e6, 2e6, 1e15, 1e308, -1e308]))
SMALL = st.floats(-500, 500, allow_nan=False, allow_infinity=False)
LAYERS = st.sampled_from(["0", "PARTS", "SHEET", "Text", "holes"])


class _Hang(Exception):
    pass


@contextlib.contextmanager
def _alarm(seconds: int):
    import threading

    if threading.current_thread() is not threading.main_thread():  # signals: main thread only
        yield
        return

    def on_alarm(signum, frame):
        raise _Hang(f"the reader ran for more than {seconds} s")

    old = signal.signal(signal.SIGALRM, on_alarm)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _point(draw, big: bool) -> tuple[float, float]:
    s = NUMBERS if big else SMALL
    return draw(s), draw(s)


R12_KINDS = ["line", "arc", "circle", "polyline2d", "polyline3d", "insert", "text", "point"]
KINDS = [*R12_KINDS, "ellipse", "lwpolyline", "spline"]


def _add_entity(draw, space, blocks: list[str], kinds: list[str]) -> None:
    big = draw(st.booleans()) and draw(st.booleans())  # a quarter with extreme numbers
    layer = draw(LAYERS)
    attrs = {"layer": layer}
    if draw(st.integers(0, 9)) == 0:
        attrs["extrusion"] = draw(st.sampled_from([(0, 0, -1), (0, 1, 0), (0.6, 0, 0.8)]))
    kind = draw(st.sampled_from(kinds))
    if kind == "line":
        space.add_line(_point(draw, big), _point(draw, big), dxfattribs=attrs)
    elif kind in ("arc", "circle"):
        r = draw(st.one_of(st.floats(0, 300, allow_nan=False), st.sampled_from([1e-9, 1e7])))
        if kind == "arc":
            space.add_arc(_point(draw, big), r, draw(SMALL), draw(SMALL), dxfattribs=attrs)
        else:
            space.add_circle(_point(draw, big), r, dxfattribs=attrs)
    elif kind == "ellipse":
        major = draw(st.sampled_from([(50, 0), (0, 20), (30, 30), (1e-6, 0), (1e7, 0)]))
        ratio = draw(st.sampled_from([0.2, 0.5, 1.0, 1e-6]))
        space.add_ellipse(_point(draw, big), major_axis=(*major, 0), ratio=ratio,
                          start_param=draw(st.floats(0, 7)), end_param=draw(st.floats(0, 7)),
                          dxfattribs=attrs)
    elif kind == "lwpolyline":
        n = draw(st.integers(1, 8))
        pts = [(*_point(draw, big), 0, 0, draw(st.sampled_from([0.0, 0.0, 0.4, -1.0, 1.0, 1e7])))
               for _ in range(n)]
        if n > 2 and draw(st.booleans()):
            pts.append(pts[0])  # last vertex repeats the first
        if n > 1 and draw(st.booleans()):
            pts.insert(1, pts[0])  # a repeated vertex
        space.add_lwpolyline(pts, format="xyseb", close=draw(st.booleans()), dxfattribs=attrs)
    elif kind in ("polyline2d", "polyline3d"):
        n = draw(st.integers(1, 6))
        if kind == "polyline2d":
            e = space.add_polyline2d([_point(draw, big) for _ in range(n)],
                                     close=draw(st.booleans()), dxfattribs=attrs)
            for v in e.vertices:
                v.dxf.bulge = draw(st.sampled_from([0.0, 0.5, -0.3]))
        else:
            space.add_polyline3d([(*_point(draw, big), draw(SMALL)) for _ in range(n)],
                                 close=draw(st.booleans()), dxfattribs=attrs)
    elif kind == "spline":
        n = draw(st.integers(2, 7))
        space.add_spline([(*_point(draw, big), 0) for _ in range(n)], dxfattribs=attrs)
    elif kind == "insert" and blocks:
        attrs.update(xscale=draw(st.sampled_from([1.0, -1.0, 2.5, 1e-9])),
                     yscale=draw(st.sampled_from([1.0, 0.5, -1.0])),
                     rotation=draw(st.floats(0, 360)))
        ref = space.add_blockref(draw(st.sampled_from(blocks)), _point(draw, False),
                                 dxfattribs=attrs)
        if draw(st.integers(0, 3)) == 0:  # a MINSERT array
            ref.dxf.row_count, ref.dxf.column_count = draw(st.integers(1, 4)), draw(
                st.integers(1, 4))
            ref.dxf.row_spacing, ref.dxf.column_spacing = draw(SMALL), draw(SMALL)
    elif kind == "text":
        space.add_text("7", dxfattribs={**attrs, "insert": _point(draw, big)})
    else:
        space.add_point(_point(draw, big), dxfattribs=attrs)


@st.composite
def drawings(draw) -> bytes:
    """A random drawing as DXF text (see the module docstring)."""
    import ezdxf

    version = draw(st.sampled_from(["R12", "R2010"]))
    doc = ezdxf.new(version)
    kinds = R12_KINDS if version == "R12" else KINDS
    units = draw(st.sampled_from([None, 0, 1, 4, 4, 4, 5, 6, 2, 13]))
    if units is not None:
        doc.header["$INSUNITS"] = units
    blocks: list[str] = []
    for k in range(draw(st.integers(0, 2))):
        name = f"B{k}"
        blk = doc.blocks.new(name)
        for _ in range(draw(st.integers(0, 3))):
            _add_entity(draw, blk, blocks, kinds)  # may insert an earlier block: nesting
        blocks.append(name)
    msp = doc.modelspace()
    if draw(st.booleans()):  # a sheet outline
        w, h = draw(st.sampled_from([(600, 400), (300, 200), (1e-3, 1e-3)]))
        msp.add_polyline2d([(0, 0), (w, 0), (w, h), (0, h)], close=True)
    for _ in range(draw(st.integers(0, 12))):
        _add_entity(draw, msp, blocks, kinds)
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue().encode("utf-8")


def _pairs(data: bytes) -> list[tuple[bytes, bytes]]:
    lines = data.split(b"\n")
    return [(lines[i], lines[i + 1]) for i in range(0, len(lines) - 1, 2)]


JUNK = [s.encode() for s in [*NON_FINITE, *HUGE, "abc", "", " ", "1,5", "0x10", "-", "1e"]]


@st.composite
def tag_damage(draw, data: bytes) -> bytes:
    """One to four tag-level damages of a DXF text."""
    pairs = _pairs(data)
    for _ in range(draw(st.integers(1, 4))):
        if not pairs:
            break
        i = draw(st.integers(0, len(pairs) - 1))
        kind = draw(st.sampled_from(["drop", "double", "junk", "code", "cut", "no-end",
                                     "section"]))
        if kind == "drop":
            del pairs[i]
        elif kind == "double":
            pairs.insert(i, pairs[i])
        elif kind == "junk":
            pairs[i] = (pairs[i][0], draw(st.sampled_from(JUNK)))
        elif kind == "code":
            pairs[i] = (draw(st.sampled_from([b"10", b"20", b"40", b"42", b"70", b"999", b"x",
                                               b"-1", b"2"])), pairs[i][1])
        elif kind == "cut":
            pairs = pairs[:i]
        elif kind == "no-end":
            pairs = [p for p in pairs if p[1].strip() not in (b"ENDSEC", b"EOF")]
        else:
            pairs.insert(i, (b"  0", b"SECTION"))
    return b"\n".join(c + b"\n" + v for c, v in pairs) + b"\n"


OPTIONS = st.fixed_dictionaries({
    "units": st.sampled_from([None, None, "mm", "inch"]),
    "sheet": st.sampled_from([None, None, (600.0, 400.0), (1.0, 1.0)]),
    "open_loops": st.sampled_from(["exclude", "close"]),
})


def check_dxf(tmp_path, name: str, data: bytes, options: dict) -> None:
    """Read ``data`` as the CLI does: a plan (then measured), or one exit-3 line naming it."""
    from nesting.commands._options import PlanOptions, load_plan
    from nesting.utilisation import utilisation

    path = tmp_path / name
    path.write_bytes(data)
    try:
        with _alarm(HANG_S):
            plan = load_plan(path, PlanOptions(**options))
            u = utilisation(plan)
    except _Hang:
        raise
    except Exception as exc:
        assert getattr(exc, "exit_code", None) == 3, f"{type(exc).__name__}: {exc}"
        message = str(exc)
        assert str(path) in message, message
        assert len(message.splitlines()) == 1, message  # no \n, \r, \x85, \u2028 either
        return
    g = u.utilisation  # parts are on the sheet and overlaps count once: 0 <= g <= 1
    assert math.isfinite(g) and 0.0 <= g <= 1.0 + 1e-9, g
    assert u.part_count == len(plan.parts)


def test_random_drawings(tmp_path_factory):
    @settings(FUZZ, max_examples=40)
    @given(drawings(), OPTIONS)
    def run(data, options):
        check_dxf(tmp_path_factory.mktemp("d"), "drawing.dxf", data, options)

    run()


def test_tag_damaged_drawings(tmp_path_factory):
    @settings(FUZZ, max_examples=40)
    @given(drawings().flatmap(tag_damage), OPTIONS)
    def run(data, options):
        check_dxf(tmp_path_factory.mktemp("t"), "damaged.dxf", data, options)

    run()


@pytest.mark.parametrize("sample", BYTE_SAMPLES, ids=lambda p: p.name)
def test_byte_damaged_real_files(tmp_path_factory, sample):
    raw = sample.read_bytes()

    @FUZZ
    @given(damaged(raw), OPTIONS)
    def run(data, options):
        check_dxf(tmp_path_factory.mktemp("b"), sample.name, data, options)

    run()


def test_the_alarm_stops_a_hang(tmp_path):
    import time

    with pytest.raises(_Hang), _alarm(1):
        time.sleep(3)
