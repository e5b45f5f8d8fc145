"""feeddrive.contour.loops: loops, holes, material side and corner kinds of cut contours."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.path import Line
from feeddrive.contour.loops import corner_kind, cut_contours, material_sign


def L(a, b):
    return Line(start_mm=a, end_mm=b)


def polygon(points):
    return [L(tuple(points[i]), tuple(points[(i + 1) % len(points)]))
            for i in range(len(points))]


def square(x0, y0, size, *, ccw=True):
    pts = [(x0, y0), (x0 + size, y0), (x0 + size, y0 + size), (x0, y0 + size)]
    return polygon(pts if ccw else pts[::-1])


def turns(segs):
    out = []
    for a, b in zip(segs, segs[1:] + segs[:1], strict=True):
        ta, tb = a.tangent_at(a.length_mm), b.tangent_at(0.0)
        out.append(math.atan2(ta[0] * tb[1] - ta[1] * tb[0], ta @ tb))
    return out


@pytest.mark.parametrize("ccw", [True, False])
def test_outline_and_hole_sides(ccw):
    outline = square(0, 0, 100, ccw=ccw)
    hole = square(40, 40, 10, ccw=not ccw)
    # a rapid (not cutting) between them
    segs = [*outline, L((0, 0), (40, 40)), *hole]
    cut = [True] * 4 + [False] + [True] * 4
    a, b = cut_contours(segs, cut)
    assert a.loop == (0, 1, 2, 3) and b.loop == (5, 6, 7, 8)
    assert a.hole is False and b.hole is True
    assert a.area_mm2 == pytest.approx(1e4 if ccw else -1e4)
    # the material is inside the outline and outside the hole: on the left of a ccw
    # outline and of a cw hole
    assert a.material_side == ("left" if ccw else "right")
    assert b.material_side == a.material_side
    # every corner of a square outline is convex (outer), of a square hole concave
    assert [corner_kind(t, a.material_side) for t in turns(outline)] == ["outer"] * 4
    assert [corner_kind(t, b.material_side) for t in turns(hole)] == ["inner"] * 4


def test_lead_in_lead_out_and_open_chains():
    sq = square(0, 0, 10)
    segs = [L((5, -3), (5, 0)), L((5, 0), (10, 0)), *sq[1:], L((0, 0), (5, 0)),
            L((5, 0), (7, -2)), L((50, 0), (60, 0))]
    cut = [True] * len(segs)
    closed, open_ = cut_contours(segs, cut)
    assert closed.lead_in == (0,) and closed.loop == (1, 2, 3, 4, 5)
    assert closed.lead_out == (6,) and closed.material_side == "left"
    assert open_.moves == (7,) and not open_.closed and open_.material_side is None
    assert open_.hole is None and open_.lead_in == () and open_.lead_out == ()


def test_full_circle_hole_with_an_island():
    # even-odd nesting: a hole in an outline, and an island (material again) in the hole
    outline = square(-50, -50, 100)
    hole = Arc.from_centre(start_mm=(20.0, 0.0), end_mm=(20.0, 0.0), centre_mm=(0.0, 0.0),
                           direction="ccw")
    island = square(-5, -5, 10)
    segs = [*outline, hole, *island]
    cut = [True] * len(segs)
    # consecutive cutting moves that do not join make separate chains
    a, b, c = cut_contours(segs, cut)
    assert b.loop == (4,) and b.hole is True and b.material_side == "right"
    assert b.area_mm2 == pytest.approx(math.pi * 400, rel=2e-3)   # 2-degree chords
    assert c.hole is False and c.material_side == "left" and a.material_side == "left"


@settings(max_examples=40, deadline=None)
@given(n=st.integers(3, 9), seed=st.integers(0, 2**31 - 1), ccw=st.booleans(),
       as_hole=st.booleans())
def test_convex_polygons_have_only_outer_or_only_inner_corners(n, seed, ccw, as_hole):
    rng = np.random.default_rng(seed)
    ang = np.sort(rng.uniform(0, 2 * np.pi, n))
    # keep the vertices apart (no gap under 0.05 rad) so that every turn is clear
    ang = np.sort(ang[0] + np.cumsum(np.r_[0.0, np.diff(ang) + 0.05]) % (2 * np.pi))
    pts = np.column_stack([10 * np.cos(ang), 10 * np.sin(ang)])
    if not ccw:
        pts = pts[::-1]
    poly = polygon(pts)
    segs = [*square(-20, -20, 40), *poly] if as_hole else poly
    contours = cut_contours(segs, [True] * len(segs))
    mine = contours[-1]
    assert mine.hole is as_hole
    kinds = {corner_kind(t, mine.material_side) for t in turns(poly)}
    assert kinds == ({"inner"} if as_hole else {"outer"})


def test_material_sign():
    # left-convention + (left of travel) with the material on the left: into the part
    assert material_sign("left") == -1.0 and material_sign("right") == 1.0
    assert material_sign(None) is None and corner_kind(0.5, None) is None
