"""Flattening with exact area remainders (nesting.read.curves) against closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nesting.read import curves


def _join(pieces):
    pts = np.vstack([pieces[0].points] + [p.points[1:] for p in pieces[1:]])
    return pts, math.fsum(p.area_correction_mm2 for p in pieces), math.fsum(
        p.length_mm for p in pieces)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100), st.floats(-3, 3)),
                min_size=2, max_size=8), st.booleans(), st.sampled_from([0.001, 0.01, 0.5]))
def test_vectorised_polyline_equals_segment_by_segment(verts, closed, tol):
    pts = np.array([v[:2] for v in verts])
    bulges = np.array([v[2] for v in verts])
    n = len(pts)
    segs = n if closed else n - 1
    pieces = [curves.bulge_arc(tuple(pts[k]), tuple(pts[(k + 1) % n]), bulges[k], tol=tol)
              for k in range(segs)]
    ref_pts, ref_corr, ref_len = _join(pieces)
    flat = curves.bulge_polyline(pts, bulges, closed=closed, tol=tol)
    assert flat.points.shape == ref_pts.shape
    assert np.allclose(flat.points, ref_pts, atol=1e-9)
    assert flat.area_correction_mm2 == pytest.approx(ref_corr, rel=1e-9, abs=1e-9)
    assert flat.length_mm == pytest.approx(ref_len, rel=1e-12, abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.floats(0.01, 1000), st.floats(-2 * math.pi, 2 * math.pi).filter(lambda s: abs(s) > 1e-3),
       st.sampled_from([1e-4, 1e-3, 0.1]))
def test_arc_sector_area_exact_and_sagitta_within_tolerance(r, sweep, tol):
    f = curves.arc((3.0, -2.0), r, 0.7, sweep, tol=tol)
    # sector: polygon (centre + arc points) plus the remainders = r^2 |sweep| / 2
    poly = np.vstack([[3.0, -2.0], f.points])
    area = curves.shoelace(poly) + f.area_correction_mm2
    assert area == pytest.approx(0.5 * r * r * sweep, rel=1e-9)
    assert f.length_mm == pytest.approx(r * abs(sweep), rel=1e-12)
    mid = 0.5 * (f.points[1:] + f.points[:-1])
    sag = r - np.hypot(mid[:, 0] - 3.0, mid[:, 1] + 2.0)
    assert sag.max() <= tol * (1 + 1e-9) + 1e-12


def test_ellipse_area_and_perimeter():
    from scipy.special import ellipe

    a, b = 40.0, 15.0
    f = curves.ellipse((0, 0), (a, 0), b / a, 0, 2 * math.pi, tol=0.01)
    assert curves.shoelace(f.points) + f.area_correction_mm2 == pytest.approx(math.pi * a * b,
                                                                              rel=1e-12)
    assert f.length_mm == pytest.approx(4 * a * ellipe(1 - (b / a) ** 2), rel=1e-10)
    m = curves.ellipse((0, 0), (a, 0), b / a, 0, 2 * math.pi, tol=0.01, ccw=False)
    assert curves.shoelace(m.points) + m.area_correction_mm2 == pytest.approx(-math.pi * a * b,
                                                                              rel=1e-12)


def test_bad_tolerance():
    with pytest.raises(ValueError, match="chord tolerance: expected a number > 0 mm"):
        curves.arc((0, 0), 1, 0, 1, tol=0)
