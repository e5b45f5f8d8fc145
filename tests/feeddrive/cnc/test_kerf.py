"""Tests of feeddrive.cnc.kerf (G41/G42 cutter compensation) against LinuxCNC's rs274.

The fixtures in tests/data/gcode/kerf/ are small mm programs (every line carries
N<line number>) and the canonical calls LinuxCNC's standalone interpreter printed for them
(NAME.canon; NAME.err holds rs274's error for the err_* programs). regenerate.sh there says
how they were made; this test does not need rs274.

Precision: rs274 prints every coordinate with 4 decimals (``%.4f``) in the program's
units, here mm, so a printed value is the exact one rounded to 1e-4 mm. Our values are
compared with it to within half the last printed digit, ``TOL_MM`` = 5e-5 mm (plus 1e-9
for floating-point noise).

Mapping canonical calls back to moves: rs274 labels each call with the N word of the block
being executed when the call leaves its queue, and under compensation the last move stays
queued until the next block. So, within a compensated span, the first motion call labelled
N<k> is the main element of the move *before* block k (the G40 block flushes the last one);
further calls labelled N<k> are what LinuxCNC inserted before move k (a corner arc, or the
first traverse of a G0 round a convex corner), which belong to move k.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.kerf import Programmed, compensate
from feeddrive.cnc.path import Arc, Line
from feeddrive.errors import InputError

DATA = Path(__file__).resolve().parents[2] / "data" / "gcode" / "kerf"
TOL_MM = 5e-5 + 1e-9  # half the last digit rs274 prints (%.4f mm)
PROGRAMS = sorted(p.stem for p in DATA.glob("*.ngc") if not p.stem.startswith("err_"))
ERRORS = sorted(p.stem for p in DATA.glob("err_*.ngc"))

# ---------------------------------------------------------------------------- rs274 output
_CANON = re.compile(r"^\s*(\d+) (N\S*)\s+([A-Z_0-9]+)\((.*)\)$")
_MOTION = ("STRAIGHT_FEED", "STRAIGHT_TRAVERSE", "ARC_FEED")


def read_canon(name: str) -> list[list[tuple[int, str, list[float]]]]:
    """Compensated spans of NAME.canon: per span, (N, call, numbers) of each motion call."""
    spans: list[list[tuple[int, str, list[float]]]] = []
    span = None
    for raw in (DATA / f"{name}.canon").read_text().splitlines():
        m = _CANON.match(raw)
        assert m, raw
        _, n_word, call, args = m.groups()
        if call == "COMMENT" and "cutter radius compensation on" in args:
            span = []
            spans.append(span)
        elif call == "COMMENT" and "cutter radius compensation off" in args:
            span = None
        elif call in _MOTION and span is not None:
            span.append((int(n_word[1:]), call, [float(v) for v in args.split(",")]))
    return spans


# ---------------------------------------------------------------------------- the programs
_WORD = re.compile(r"([A-Z])\s*([-+]?(?:\d+\.?\d*|\.\d+))")


def read_program(name: str) -> list[dict]:
    """Compensated spans of NAME.ngc (G0-G3 with X Y I J, absolute mm, G41/G42[.1], G40)."""
    pos, motion, radius = (0.0, 0.0), 0, 0.0
    spans: list[dict] = []
    span = None
    for lineno, raw in enumerate((DATA / f"{name}.ngc").read_text().splitlines(), 1):
        words = [(k, float(v)) for k, v in _WORD.findall(re.sub(r"\(.*?\)", "", raw.upper()))]
        assert words[0] == ("N", lineno), "every fixture line carries N<its line number>"
        w = dict(words[1:])
        gs = [v for k, v in words if k == "G"]
        if 10 in gs:
            radius = w["R"]
            continue
        for g in gs:
            if g in (0, 1, 2, 3):
                motion = int(g)
        comp = next((g for g in gs if g in (40, 41, 42, 41.1, 42.1)), None)
        if comp == 40:
            span = None
        elif comp is not None:
            r = w["D"] / 2.0 if comp in (41.1, 42.1) else radius
            span = {"side": "left" if int(comp) == 41 else "right", "radius": r,
                    "start": pos, "moves": []}
            spans.append(span)
        if "X" not in w and "Y" not in w:
            continue
        end = (w.get("X", pos[0]), w.get("Y", pos[1]))
        if end == pos and motion in (0, 1):
            continue
        if motion in (2, 3):
            seg = Arc.from_centre(start_mm=pos, end_mm=end, direction="cw" if motion == 2
                                  else "ccw", centre_mm=(pos[0] + w.get("I", 0.0),
                                                         pos[1] + w.get("J", 0.0)))
        else:
            seg = Line(start_mm=pos, end_mm=end)
        if span is not None:
            span["moves"].append(Programmed(segment=seg, rapid=motion == 0, line=lineno))
        pos = end
    return spans


def expected_groups(calls, moves: list[Programmed]) -> list[list[tuple[str, list[float]]]]:
    """rs274's calls of one span, grouped by move (see the module docstring)."""
    index = {m.line: i for i, m in enumerate(moves)}
    groups: list[list[tuple[str, list[float]]]] = [[] for _ in moves]
    mains: list[tuple[str, list[float]] | None] = [None] * len(moves)
    seen: set[int] = set()
    for n, call, nums in calls:
        if n not in seen:  # the main element of the move before block n
            seen.add(n)
            before = index[n] - 1 if n in index else len(moves) - 1
            assert mains[before] is None
            mains[before] = (call, nums)
        else:
            groups[index[n]].append((call, nums))
    assert all(m is not None for m in mains)
    return [g + [m] for g, m in zip(groups, mains, strict=True)]


def _close(a, b) -> bool:
    return abs(a[0] - b[0]) <= TOL_MM and abs(a[1] - b[1]) <= TOL_MM


@pytest.mark.parametrize("name", PROGRAMS)
def test_matches_linuxcnc(name):
    spans, canon = read_program(name), read_canon(name)
    assert len(spans) == len(canon) >= 1
    for span, calls in zip(spans, canon, strict=True):
        moves = span["moves"]
        out = compensate(moves, side=span["side"], radius_mm=span["radius"],
                         start_mm=span["start"], source=f"{name}.ngc")
        want = expected_groups(calls, moves)
        assert [len(g) for g in out] == [len(g) for g in want], name
        prev = span["start"]  # the tool is at the uncompensated point when comp starts
        for move, got_list, want_list in zip(moves, out, want, strict=True):
            for got, (call, nums) in zip(got_list, want_list, strict=True):
                where = f"{name} line {move.line}: {got}"
                assert got.start_mm == pytest.approx(prev, abs=1e-9), where
                assert _close(got.end_mm, nums[:2]), f"{where} vs {call}{nums}"
                if call == "ARC_FEED":
                    assert got.kind == "arc", where
                    assert _close(got.centre_mm, nums[2:4]), f"{where} vs {nums}"
                    assert got.direction == ("ccw" if nums[4] > 0 else "cw"), where
                    full = _close(prev, nums[:2]) and got.radius_mm > 1e-3
                    assert got.is_full_circle == full, where
                else:
                    assert got.kind == "line", where
                    assert move.rapid == (call == "STRAIGHT_TRAVERSE"), where
                prev = got.end_mm


@pytest.mark.parametrize("name", ERRORS)
def test_errors_match_linuxcnc(name):
    message, block = (DATA / f"{name}.err").read_text().splitlines()[:2]
    line = int(re.match(r"N(\d+) ", block).group(1))
    spans = read_program(name)
    with pytest.raises(InputError) as info:
        for span in spans:
            compensate(span["moves"], side=span["side"], radius_mm=span["radius"],
                       start_mm=span["start"], source=f"{name}.ngc")
    text = str(info.value)
    assert text.startswith(f"{name}.ngc line {line}: {message}"), text
    assert "\n" not in text


# ---------------------------------------------------------------------------- API details
def _line(a, b, n=1, rapid=False) -> Programmed:
    return Programmed(segment=Line(start_mm=a, end_mm=b), rapid=rapid, line=n)


def test_zero_radius_and_empty_span_and_bad_arguments():
    moves = [_line((0, 0), (10, 0)), _line((10, 0), (10, 10), 2)]
    assert compensate(moves, side="left", radius_mm=0.0, start_mm=(0, 0)) == [
        [moves[0].segment], [moves[1].segment]]
    assert compensate([], side="right", radius_mm=1.0, start_mm=(0, 0)) == []
    with pytest.raises(InputError, match="side"):
        compensate(moves, side="up", radius_mm=1.0, start_mm=(0, 0))
    with pytest.raises(InputError, match="radius"):
        compensate(moves, side="left", radius_mm=-1.0, start_mm=(0, 0))
    with pytest.raises(InputError, match=r"p\.ngc line 2: compensated move starts 5 mm"):
        compensate([moves[0], _line((10, 5), (10, 10), 2)], side="left", radius_mm=1.0,
                   start_mm=(0, 0), source="p.ngc")


def test_convex_corner_arc_belongs_to_the_next_move():
    moves = [_line((-5, 0), (10, 0)), _line((10, 0), (10, -10), 2)]  # right turn under G41
    first, second = compensate(moves, side="left", radius_mm=1.0, start_mm=(-5, 0))
    assert [e.kind for e in first] == ["line"] and first[0].end_mm == pytest.approx((10, 1))
    corner, main = second
    assert corner.kind == "arc" and corner.direction == "cw"
    assert corner.centre_mm == (10.0, 0.0) and corner.radius_mm == pytest.approx(1.0)
    assert main.start_mm == pytest.approx((11, 0)) and main.end_mm == pytest.approx((11, -10))


# ---------------------------------------------------------------------------- properties
SETTINGS = settings(max_examples=60, deadline=None)


@st.composite
def convex_polygons(draw):
    """CCW convex polygons inscribed in a 50 mm circle, gaps 0.3-2 rad (edges >= 15 mm)."""
    n = draw(st.integers(3, 12))
    gaps = draw(st.lists(st.floats(0.3, 2.0), min_size=n, max_size=n))
    total = sum(gaps)
    if not 2 * math.pi * 0.999 < total < 2 * math.pi / 0.999:
        gaps = [g * 2 * math.pi / total for g in gaps]
    if max(gaps) > 2.0 or min(gaps) < 0.3:
        gaps = [2 * math.pi / n] * n
    a0 = draw(st.floats(-math.pi, math.pi))
    angles = [a0 + sum(gaps[:k]) for k in range(n)]
    cx, cy = draw(st.floats(-100, 100)), draw(st.floats(-100, 100))
    return [(cx + 50 * math.cos(a), cy + 50 * math.sin(a)) for a in angles]


def _closed_span(poly):
    """Entry along the last edge from its midpoint to vertex 0, every edge, then edge 0 again.

    Only ``out[1:-1]`` is a closed offset contour: the entry starts on the contour, and
    the last move ends unclipped (G40 would follow).
    """
    last, v0 = poly[-1], poly[0]
    start = ((last[0] + v0[0]) / 2, (last[1] + v0[1]) / 2)
    moves = [_line(start, v0, 1)]
    ring = poly + poly[:2]
    moves += [_line(ring[k], ring[k + 1], k + 2) for k in range(len(poly) + 1)]
    return start, moves


def _dist_to_polygon(p, poly):
    best = math.inf
    for a, b in zip(poly, poly[1:] + poly[:1], strict=True):
        dx, dy = b[0] - a[0], b[1] - a[1]
        t = max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy))
    return best


def _inside(p, poly):
    return all((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) > 0
               for a, b in zip(poly, poly[1:] + poly[:1], strict=True))


def _samples(element, k=25):
    s = [element.length_mm * i / (k - 1) for i in range(k)]
    return [tuple(p) for p in element.point_at(s).tolist()]


@SETTINGS
@given(poly=convex_polygons(), r=st.floats(0.1, 3.0), side=st.sampled_from(["left", "right"]))
def test_compensated_polygon_is_at_tool_radius(poly, r, side):
    start, moves = _closed_span(poly)
    out = compensate(moves, side=side, radius_mm=r, start_mm=start)
    assert len(out) == len(moves)
    outward = side == "right"  # G42 on a CCW path keeps the tool outside, G41 inside
    for group in out[1:-1]:
        assert group
        for element in group:
            if element.kind == "arc":
                assert outward and element.direction == "ccw"  # corner arcs only outside
            for p in _samples(element):
                assert _dist_to_polygon(p, poly) == pytest.approx(r, abs=1e-9)
                assert _inside(p, poly) != outward
    # joins: each element starts where the previous one ended
    flat = [e for g in out for e in g]
    for a, b in zip(flat, flat[1:], strict=False):
        assert b.start_mm == pytest.approx(a.end_mm, abs=1e-9)


@SETTINGS
@given(poly=convex_polygons(), r=st.floats(0.1, 3.0))
def test_left_on_cw_path_goes_outward(poly, r):
    """G41 on a clockwise path cuts outside, like G42 on the same path run CCW."""
    cw = [poly[0]] + poly[:0:-1]
    start, moves = _closed_span(cw)
    out = compensate(moves, side="left", radius_mm=r, start_mm=start)
    for group in out[1:-1]:
        for element in group:
            assert all(not _inside(p, poly) for p in _samples(element, 9))
