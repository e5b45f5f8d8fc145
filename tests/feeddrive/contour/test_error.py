"""Tests of feeddrive.contour.error: signed distance to the programmed path (exact geometry)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.path import Line, circle
from feeddrive.contour.error import contour_error, distance_to_segment
from feeddrive.errors import InputError

SETTINGS = settings(max_examples=40, deadline=None)


def rounded_rectangle(w=40.0, h=20.0, r=5.0, direction="ccw"):
    """Closed ccw contour: 4 lines and 4 quarter arcs (a typical cut part)."""
    els = [
        Line(start_mm=(r, 0), end_mm=(w - r, 0)),
        Arc(centre_mm=(w - r, r), radius_mm=r, start_angle_rad=-math.pi / 2,
            end_angle_rad=0, direction="ccw"),
        Line(start_mm=(w, r), end_mm=(w, h - r)),
        Arc(centre_mm=(w - r, h - r), radius_mm=r, start_angle_rad=0,
            end_angle_rad=math.pi / 2, direction="ccw"),
        Line(start_mm=(w - r, h), end_mm=(r, h)),
        Arc(centre_mm=(r, h - r), radius_mm=r, start_angle_rad=math.pi / 2,
            end_angle_rad=math.pi, direction="ccw"),
        Line(start_mm=(0, h - r), end_mm=(0, r)),
        Arc(centre_mm=(r, r), radius_mm=r, start_angle_rad=math.pi,
            end_angle_rad=3 * math.pi / 2, direction="ccw"),
    ]
    if direction == "cw":
        els = [e.reversed() for e in reversed(els)]
    return els


def s_path():
    """Open path: a line, a cw half-turn of radius 8 and a ccw arc of 270 degrees."""
    return [
        Line(start_mm=(0, 0), end_mm=(20, 0)),
        Arc.from_centre(start_mm=(20, 0), end_mm=(20, -16), centre_mm=(20, -8), direction="cw"),
        Arc.from_centre(start_mm=(20, -16), end_mm=(26, -22), centre_mm=(20, -22),
                        direction="ccw"),
    ]


PATHS = {"rounded": rounded_rectangle(), "rounded_cw": rounded_rectangle(direction="cw"),
         "s": s_path()}


def brute_force_unsigned(points, elements, n=2001):
    """Nearest distance by dense sampling refined with a bounded 1-D minimisation
    (scipy), independent of contour.py's closed-form projections."""
    from scipy.optimize import minimize_scalar

    out = np.full(len(points), np.inf)
    for e in elements:
        s = np.linspace(0, e.length_mm, n)
        dense = e.point_at(s)
        for i, p in enumerate(points):
            j = int(np.argmin(np.hypot(*(dense - p).T)))
            lo, hi = s[max(j - 1, 0)], s[min(j + 1, n - 1)]
            r = minimize_scalar(lambda u, p=p, e=e: float(np.hypot(*(e.point_at(u) - p))),
                                bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
            out[i] = min(out[i], r.fun, float(np.hypot(*(dense[j] - p))))
    return out


@pytest.mark.parametrize("name", list(PATHS))
def test_zero_on_the_path(name):
    els = PATHS[name]
    pts = np.concatenate([e.point_at(np.linspace(0, e.length_mm, 50)) for e in els])
    res = contour_error(pts, els)
    assert res.max_abs_um < 1e-9  # points from the exact parametrisation: rounding only


@SETTINGS
@given(idx=st.integers(0, 2), frac=st.floats(0.02, 0.98), offset=st.floats(-2.0, 2.0))
def test_exact_distance_along_normals(idx, frac, offset):
    els = s_path()
    e = els[idx]
    s = frac * e.length_mm
    p = e.point_at(s)
    t = e.tangent_at(s)
    normal_left = np.array([-t[1], t[0]])
    q = p + offset * normal_left
    # single element: the foot of the normal is the nearest point (|offset| < R/4)
    res = contour_error(q[None, :], e)
    assert res.error_mm[0] == pytest.approx(offset, abs=1e-12)
    # whole path: nearest element may be another one, but never farther than |offset|
    full = contour_error(q[None, :], els)
    assert abs(full.error_mm[0]) <= abs(offset) + 1e-12


def test_against_dense_sampling():
    rng = np.random.default_rng(1234)
    els = s_path()
    pts = rng.uniform([-5, -30], [35, 5], size=(200, 2))
    res = contour_error(pts, els)
    ref = brute_force_unsigned(pts, els)
    # the minimiser stops within xatol = 1e-10 mm of the foot point: distance error
    # ~ xatol^2 / d, far below 1e-9 mm
    np.testing.assert_allclose(np.abs(res.error_mm), ref, atol=1e-9)


def test_corner_vertex_and_sides():
    square = [Line(start_mm=(0, 0), end_mm=(10, 0)), Line(start_mm=(10, 0), end_mm=(10, 10))]
    res = contour_error([[13, -4], [9, 1], [5, -1]], square)
    np.testing.assert_allclose(res.error_mm, [-5.0, 1.0, -1.0], atol=1e-12)  # 3-4-5 to vertex
    assert res.element.tolist()[2] == 0


def test_circle_signs_follow_direction():
    pts = [[29.99, 0.0], [0.0, -30.01]]
    ccw = contour_error(pts, circle(radius_mm=30))
    cw = contour_error(pts, circle(radius_mm=30, direction="cw"))
    np.testing.assert_allclose(ccw.error_mm, [0.01, -0.01], atol=1e-12)
    np.testing.assert_allclose(cw.error_mm, [-0.01, 0.01], atol=1e-12)


def test_material_convention():
    # outer contour cut ccw: the part is on the left; a point inside the part is "into
    # the material" (-), outside it is away from the material (+)
    els = rounded_rectangle()
    pts = [[20, 0.5], [20, -0.5]]
    left = contour_error(pts, els)
    mat = contour_error(pts, els, convention="material", material_side="left")
    np.testing.assert_allclose(left.error_mm, [0.5, -0.5], atol=1e-12)
    np.testing.assert_allclose(mat.error_mm, [-0.5, 0.5], atol=1e-12)
    right = contour_error(pts, els, convention="material", material_side="right")
    np.testing.assert_allclose(right.error_mm, left.error_mm, atol=0)


def _rigid(els, pts, angle, dx, dy):
    c, s = math.cos(angle), math.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    new_pts = np.asarray(pts) @ rot.T + (dx, dy)
    return [e.rotated(angle).translated(dx, dy) for e in els], new_pts


@SETTINGS
@given(name=st.sampled_from(list(PATHS)), angle=st.floats(-math.pi, math.pi),
       dx=st.floats(-500, 500), dy=st.floats(-500, 500), seed=st.integers(0, 2**16))
def test_rigid_motion_invariance(name, angle, dx, dy, seed):
    rng = np.random.default_rng(seed)
    els = PATHS[name]
    pts = rng.uniform([-5, -30], [45, 25], size=(50, 2))
    base = contour_error(pts, els)
    moved_els, moved_pts = _rigid(els, pts, angle, dx, dy)
    moved = contour_error(moved_pts, moved_els)
    # rounding of the transform: |coordinates| <= ~600 mm -> ~1e-12 mm; 1e-9 is generous
    np.testing.assert_allclose(moved.error_mm, base.error_mm, atol=1e-9)


def test_segment_hint_matches_full_search_and_wraps():
    els = rounded_rectangle()
    rng = np.random.default_rng(1234)
    seg = rng.integers(0, len(els), 300)
    s = rng.uniform(0, 1, 300)
    pts = np.array([els[k].point_at(f * els[k].length_mm) for k, f in zip(seg, s, strict=True)])
    pts += rng.normal(0, 0.05, pts.shape)
    full = contour_error(pts, els)
    hinted = contour_error(pts, els, segment=seg, window=1)
    np.testing.assert_allclose(hinted.error_mm, full.error_mm, atol=0)
    # time-ordered hints take the contiguous-run path; same answer
    order = np.argsort(seg, kind="stable")
    ordered = contour_error(pts[order], els, segment=seg[order], window=1)
    np.testing.assert_allclose(ordered.error_mm, full.error_mm[order], atol=0)
    assert ordered.element.tolist() == full.element[order].tolist()
    open_path = s_path()
    seg3 = np.sort(rng.integers(0, 3, 200))
    p3 = np.array([open_path[k].point_at(0.5 * open_path[k].length_mm) for k in seg3])
    p3 += rng.normal(0, 0.5, p3.shape)
    np.testing.assert_allclose(contour_error(p3, open_path, segment=seg3, window=1).error_mm,
                               contour_error(p3, open_path).error_mm, atol=0)
    # element 7 (last) neighbours element 0 on this closed contour
    near_start = np.array([[5.5, 0.03]])
    res = contour_error(near_start, els, segment=np.array([7]), window=1)
    assert res.element.tolist() == [0] and res.error_mm[0] == pytest.approx(0.03, abs=1e-12)


def test_distance_to_segment_baseline():
    d = distance_to_segment([[0, 1], [5, 0], [-3, -4]], (0, 0), (2, 0))
    np.testing.assert_allclose(d, [1, 3, 5], atol=1e-15)


def test_summary_dict():
    res = contour_error([[29.99, 0.0], [30.002, 0.0]], circle(radius_mm=30))
    d = res.to_dict()
    assert d["max_abs_um"] == pytest.approx(10.0, abs=1e-9)
    assert d["min_um"] == pytest.approx(-2.0, abs=1e-9)
    assert d["n_points"] == 2 and d["convention"] == "left"


def test_rejections():
    c = circle(radius_mm=3)
    with pytest.raises(InputError, match="convention: expected one of left, material"):
        contour_error([[0, 0]], c, convention="outside")
    with pytest.raises(InputError, match="material_side: expected one of left, right"):
        contour_error([[0, 0]], c, convention="material")
    with pytest.raises(InputError, match="only used with convention='material'"):
        contour_error([[0, 0]], c, material_side="left")
    with pytest.raises(InputError, match=r"points: expected an \(N, 2\) array"):
        contour_error([0, 0], c)
    with pytest.raises(InputError, match="points: coordinates must be finite"):
        contour_error([[np.inf, 0]], c)
    els = s_path()
    with pytest.raises(InputError, match="segment: indices must be in 0..2"):
        contour_error([[0, 0]], els, segment=np.array([3]))
    with pytest.raises(InputError, match="segment: expected 1 integer element indices"):
        contour_error([[0, 0]], els, segment=np.array([0.5]))


def test_deviation_map_plot():
    from feeddrive.plot.path import plot_path_deviation

    c = circle(radius_mm=10)
    th = np.linspace(0, 2 * np.pi, 400)
    pts = np.column_stack([9.99 * np.cos(th), 9.99 * np.sin(th)])  # 10 um inside
    err = contour_error(pts, c).error_um
    ax = plot_path_deviation([c], pts, err, magnification=100)
    shown = ax.collections[0].get_offsets()
    # drawn at R - 100 * 10 um = 9.0 mm
    np.testing.assert_allclose(np.hypot(*np.asarray(shown).T), 9.0, atol=1e-3)
    np.testing.assert_allclose(ax.collections[0].get_array(), err)
    assert "x100" in ax.get_title()


@pytest.mark.parametrize("hinted", [False, True])
def test_point_straight_ahead_of_a_corner_takes_the_outside_sign(hinted):
    """(0,0) -> (10,0) -> (10,10) turns left: a point overshooting the corner along +x
    is right of travel (outside the turn), whatever element is tried first. On the first
    segment's extension its side is undecided; the second segment decides (-)."""
    path = [Line(start_mm=(0, 0), end_mm=(10, 0)), Line(start_mm=(10, 0), end_mm=(10, 10))]
    pts = np.array([[10.5, 0.0], [10.0, -0.25], [10.3, -0.4]])
    seg = np.array([0, 0, 1]) if hinted else None
    err = contour_error(pts, path, segment=seg)
    # exact: distances to the vertex (10, 0); all three lie right of both legs
    np.testing.assert_allclose(err.error_mm, [-0.5, -0.25, -0.5], rtol=0, atol=1e-12)
    assert list(err.element) == [1, 0, 1] or err.error_mm[1] == -0.25
    # one lone segment cannot decide: the documented default is +
    lone = contour_error(pts[:1], path[:1])
    assert lone.error_mm[0] == 0.5
