"""90-degree corners: exact geometry, the issue's sign conventions, the D4 inscribed circle."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq
from shapely.geometry import LineString, Point

from metro.errors import ComputationError, InputError
from metro.fit.corner import find_corners, measure_corner, parse_corner_spec
from metro.samples import CornerSample

SQRT2 = np.sqrt(2.0)


def _clean(**kw):
    base = dict(noise_um=0.0, overshoot_um=0.0, leg1_offset_um=0.0, step_mm=0.01)
    base.update(kw)
    return CornerSample(**base)


@pytest.mark.parametrize(("d1", "d2"), [(0.0, 90.0), (30.0, 120.0), (200.0, 110.0)])
def test_rounded_corner_exact(d1, d2):
    s = _clean(leg1_direction_deg=d1, leg2_direction_deg=d2, vertex_mm=(5.0, -7.0))
    c = measure_corner(s.points()[:, :2], corner=s.vertex_mm)
    np.testing.assert_allclose(c.vertex_mm, s.vertex_mm, atol=1e-9)
    assert c.angle_deg == pytest.approx(90.0, abs=1e-7)
    # exact: the arc crosses the bisector R (sqrt 2 - 1) into the wedge; the polyline
    # chord of 0.01 mm steps cuts inside the arc by at most step^2 / (8 R) = 0.05 um
    assert -1e-9 <= c.bisector_deviation_um - s.bisector_deviation_um <= 0.06
    assert c.rounding_radius_mm == pytest.approx(0.25, abs=0.06e-3 / (SQRT2 - 1))
    # a rounding smaller than the 4 mm circle cannot touch it; the legs are exact
    assert abs(c.inscribed_d4_deviation_um) < 1e-6
    assert c.legs[0].overshoot_um < 1e-6 and c.legs[1].undercut_um < 1e-6
    b = (np.array([np.cos(np.radians(d1)), np.sin(np.radians(d1))])
         + np.array([np.cos(np.radians(d2)), np.sin(np.radians(d2))])) / SQRT2
    np.testing.assert_allclose(c.bisector, b, atol=1e-9)


def test_bisector_deviation_is_measured_from_the_nominal_vertex_positive_into_the_wedge():
    s = _clean()
    b = np.array([1.0, 1.0]) / SQRT2
    outside = np.asarray(s.vertex_mm) - 0.02 * b      # nominal 20 um outside the wedge
    c = measure_corner(s.points()[:, :2], corner=tuple(outside))
    assert c.bisector_deviation_um == pytest.approx(s.bisector_deviation_um + 20.0, abs=0.06)
    inside = np.asarray(s.vertex_mm) + 0.2 * b        # nominal beyond the contour crossing
    c = measure_corner(s.points()[:, :2], corner=tuple(inside))
    assert c.bisector_deviation_um == pytest.approx(s.bisector_deviation_um - 200.0, abs=0.06)
    # the rounding comes from the fitted vertex: unchanged by the nominal one
    assert c.rounding_radius_mm == pytest.approx(0.25, abs=2e-4)


def _independent_inscribed_um(points, vertex, bisector, angle_deg, r=2.0):
    """Slide a circle along the bisector until shapely says it touches the polyline."""
    line = LineString(points)
    c0 = np.asarray(vertex) + r / np.sin(np.radians(angle_deg) / 2) * np.asarray(bisector)

    def gap(t):
        return Point(*(c0 + t * np.asarray(bisector))).distance(line) - r

    return brentq(gap, -0.05, 0.5, xtol=1e-12) * 1e3


def test_inscribed_circle_against_an_independent_computation():
    # oscillation on leg 2 reaches into the wedge near the circle's tangent point
    s = _clean(overshoot_um=40.0, decay_mm=0.8, period_mm=4.0)
    pts = s.points()[:, :2]
    c = measure_corner(pts, corner=s.vertex_mm)
    ref = _independent_inscribed_um(pts, s.vertex_mm, c.bisector, c.angle_deg)
    # same ideal vertex, bisector and angle; shapely's polyline distance versus the
    # point-based stop: they differ by the chord sagitta between 0.01 mm points
    assert ref > 1.0
    assert c.inscribed_d4_deviation_um == pytest.approx(ref, abs=0.05)


def test_leg_overshoot_and_undercut_against_the_model():
    s = _clean(overshoot_um=8.0, leg1_offset_um=-3.0)
    c = measure_corner(s.points()[:, :2], corner=s.vertex_mm)
    # leg 1 (arriving) lies 3 um beyond its line at the tangent point: overshoot 3 um
    leg1 = next(leg for leg in c.legs if abs(leg.direction_deg) < 1)
    leg2 = next(leg for leg in c.legs if abs(leg.direction_deg - 90) < 1)
    assert leg1.overshoot_um == pytest.approx(3.0, abs=0.1)
    assert leg1.undercut_um < 0.1
    # leg 2: the model's extremes over the zone [R, 3 mm], on a fine grid
    sg = np.linspace(0.25, 3.0, 100001)
    model = 8.0 * np.exp(-(sg - 0.25) / 0.8) * np.sin(2 * np.pi * (sg - 0.25) / 1.5)
    assert leg2.undercut_um == pytest.approx(model.max(), abs=0.3)
    assert leg2.overshoot_um == pytest.approx(-model.min(), abs=0.3)


def test_bundled_like_corner_with_noise_auto_and_nominal():
    s = CornerSample()
    pts = s.points()[:, :2]
    for corner in (None, s.vertex_mm):
        c = measure_corner(pts, corner=corner)
        # 1 um noise; polyline sagitta 1.25 um at 0.05 mm steps: within 5 um
        assert c.bisector_deviation_um == pytest.approx(s.bisector_deviation_um, abs=5.0)
        assert c.rounding_radius_mm == pytest.approx(0.25, abs=0.015)
        assert c.angle_deg == pytest.approx(90.0, abs=0.02)
        np.testing.assert_allclose(c.vertex_mm, s.vertex_mm, atol=3e-3)
        d = c.to_dict()
        for key in ("kind", "vertex_mm", "bisector_deviation_um", "rounding_radius_mm",
                    "inscribed_d4_deviation_um", "angle_deg"):
            assert key in d
        assert d["kind"] == "corner"


def test_outer_corner_and_closed_rectangle():
    s = _clean(kind="outer", leg1_direction_deg=180.0, leg2_direction_deg=270.0)
    c = measure_corner(s.points()[:, :2], corner=parse_corner_spec("30,20:outer"))
    assert c.kind == "outer"
    assert c.bisector_deviation_um == pytest.approx(s.bisector_deviation_um, abs=0.06)
    x = np.r_[np.linspace(0, 20, 400, endpoint=False), np.full(200, 20.0),
              np.linspace(20, 0, 400, endpoint=False), np.zeros(200)]
    y = np.r_[np.zeros(400), np.linspace(0, 10, 200, endpoint=False), np.full(400, 10.0),
              np.linspace(10, 0, 200, endpoint=False)]
    rect = np.column_stack([x, y])
    found = find_corners(rect)
    assert sorted(map(tuple, np.round(found, 9))) == [(0, 0), (0, 10), (20, 0), (20, 10)]
    c = measure_corner(rect, corner=(20.0, 10.0), leg_length_mm=8.0)
    np.testing.assert_allclose(c.vertex_mm, [20, 10], atol=1e-9)
    assert abs(c.bisector_deviation_um) < 1e-6


def test_parse_corner_spec_and_errors():
    assert parse_corner_spec("30,20:inner").kind == "inner"
    assert parse_corner_spec(" -1.5 , 2e1 ").vertex_mm == (-1.5, 20.0)
    with pytest.raises(InputError, match="expected X,Y or X,Y:inner or X,Y:outer"):
        parse_corner_spec("30;20")
    with pytest.raises(InputError, match="expected one of inner, outer"):
        parse_corner_spec("1,2:sideways")
    line = np.column_stack([np.linspace(0, 10, 50), np.zeros(50)])
    with pytest.raises(ComputationError, match="no 90-degree corner found"):
        measure_corner(line)
    with pytest.raises(InputError, match="exclude_mm < leg_length_mm"):
        measure_corner(line, corner=(5, 0), exclude_mm=5, leg_length_mm=4)
    with pytest.raises(InputError, match="fewer than 10 points"):
        measure_corner(line[:5], corner=(0, 0))


@settings(max_examples=15, deadline=None)
@given(st.floats(-180, 180), st.floats(-200, 200), st.floats(-200, 200))
def test_corner_measures_are_invariant_under_rigid_motion(angle, dx, dy):
    s = CornerSample(step_mm=0.05)
    moved = CornerSample(step_mm=0.05, vertex_mm=(30 + dx, 20 + dy),
                         leg1_direction_deg=angle, leg2_direction_deg=angle + 90)
    a = measure_corner(s.points()[:, :2], corner=s.vertex_mm)
    b = measure_corner(moved.points()[:, :2], corner=moved.vertex_mm)
    # same noise draws, same shape: only rounding differs (1e-9 mm coordinates)
    for key in ("bisector_deviation_um", "inscribed_d4_deviation_um", "angle_deg"):
        assert getattr(b, key) == pytest.approx(getattr(a, key), abs=1e-4)
    assert b.rounding_radius_mm == pytest.approx(a.rounding_radius_mm, abs=1e-7)


@pytest.mark.parametrize("value", [1e308, -1e308, float("inf"), float("nan"), 2e6])
def test_extreme_coordinates_are_a_located_input_error(value):
    # issue #18: 1e308 coordinates raised IndexError inside the fit (overflowing norms)
    from metro.fit.corner import find_corners

    t = np.linspace(0, 10, 50)
    p = np.r_[np.c_[t[::-1], np.zeros(50)], np.c_[np.zeros(50), t][1:]]
    p[17, 1] = value
    with pytest.raises(InputError, match=r"point 18: coordinate .* outside ±1e\+06 mm"):
        measure_corner(p)
    with pytest.raises(InputError, match=r"point 18: "):
        measure_corner(p, corner=(0, 0))
    with pytest.raises(InputError, match=r"point 18: "):
        find_corners(p)
    big = np.r_[np.c_[t[::-1], np.zeros(50)], np.c_[np.zeros(50), t][1:]] * 1e307
    with pytest.raises(InputError, match=r"point 1: "):
        measure_corner(big)
    with pytest.raises(InputError, match=r"corner: "):
        measure_corner(p[:17], corner=(1e308, 0))
