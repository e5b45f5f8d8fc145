"""Tests of feeddrive.cnc.path: line and arc geometry against exact closed forms."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.path import Line, Path, as_elements, circle
from feeddrive.errors import InputError

coord = st.floats(-100.0, 100.0, allow_nan=False)
SETTINGS = settings(max_examples=40, deadline=None)


def test_line_length_points_tangent():
    line = Line(start_mm=(1.0, 2.0), end_mm=(4.0, 6.0))
    assert line.length_mm == 5.0  # 3-4-5 triangle, exact in floating point
    np.testing.assert_allclose(line.point_at([0.0, 2.5, 5.0]), [[1, 2], [2.5, 4], [4, 6]])
    np.testing.assert_allclose(line.tangent_at([1.0]), [[0.6, 0.8]])
    assert line.reversed().start_mm == (4.0, 6.0)


def test_line_rejects_zero_length_and_bad_points():
    with pytest.raises(InputError, match="zero-length"):
        Line(start_mm=(1, 1), end_mm=(1, 1))
    with pytest.raises(InputError, match="expected 2 numbers"):
        Line(start_mm=(1, 1, 1), end_mm=(0, 0))
    with pytest.raises(InputError, match="finite"):
        Line(start_mm=(np.nan, 1), end_mm=(0, 0))


def test_arc_sweep_conventions():
    ccw = Arc(centre_mm=(0, 0), radius_mm=2, start_angle_rad=0, end_angle_rad=math.pi / 2,
              direction="ccw")
    cw = Arc(centre_mm=(0, 0), radius_mm=2, start_angle_rad=0, end_angle_rad=math.pi / 2,
             direction="cw")
    assert ccw.sweep_rad == pytest.approx(math.pi / 2, abs=1e-15)
    assert cw.sweep_rad == pytest.approx(-3 * math.pi / 2, abs=1e-15)
    assert ccw.length_mm == pytest.approx(math.pi, rel=1e-15)
    np.testing.assert_allclose(ccw.end_mm, (0, 2), atol=1e-15)
    np.testing.assert_allclose(cw.point_at([math.pi]), [[0, -2]], atol=1e-15)  # a quarter turn cw
    np.testing.assert_allclose(ccw.tangent_at([0.0]), [[0, 1]], atol=1e-15)
    np.testing.assert_allclose(cw.tangent_at([0.0]), [[0, -1]], atol=1e-15)


def test_full_circle_and_rejections():
    c = circle(radius_mm=5, direction="cw")
    assert c.is_full_circle and c.sweep_rad == -2 * math.pi
    assert c.length_mm == pytest.approx(10 * math.pi, rel=1e-15)
    with pytest.raises(InputError, match=r"direction: expected one of ccw, cw, got 'left'"):
        circle(radius_mm=5, direction="left")
    with pytest.raises(InputError, match="radius_mm: must be > 0"):
        circle(radius_mm=0)


def test_from_centre_ij_form():
    a = Arc.from_centre(start_mm=(10, 0), end_mm=(0, 10), centre_mm=(0, 0), direction="ccw")
    assert a.radius_mm == 10 and a.sweep_rad == pytest.approx(math.pi / 2, rel=1e-15)
    full = Arc.from_centre(start_mm=(10, 0), end_mm=(10, 0), centre_mm=(5, 0), direction="cw")
    assert full.is_full_circle
    with pytest.raises(InputError, match="tolerance"):
        Arc.from_centre(start_mm=(10, 0), end_mm=(0, 10.1), centre_mm=(0, 0), direction="ccw")
    with pytest.raises(InputError, match="coincides with the centre"):
        Arc.from_centre(start_mm=(0, 0), end_mm=(0, 10), centre_mm=(0, 0), direction="ccw")


@SETTINGS
@given(coord, coord, coord, coord, st.floats(0.5, 3.0), st.sampled_from(["ccw", "cw"]),
       st.booleans())
def test_from_radius_form_ends_on_programmed_points(x0, y0, x1, y1, scale, direction, large):
    chord = math.hypot(x1 - x0, y1 - y0)
    if chord < 1e-3:
        return
    r = chord / 2 * (1 + scale)
    a = Arc.from_radius(start_mm=(x0, y0), end_mm=(x1, y1), radius_mm=-r if large else r,
                        direction=direction)
    np.testing.assert_allclose(a.start_mm, (x0, y0), atol=1e-9)
    np.testing.assert_allclose(a.end_mm, (x1, y1), atol=1e-9)
    # R > 0 -> at most half a turn, R < 0 -> more than half a turn (RS274/NGC)
    assert (abs(a.sweep_rad) > math.pi) == large
    assert np.sign(a.sweep_rad) == (1 if direction == "ccw" else -1)


def test_from_radius_rejections():
    with pytest.raises(InputError, match="smaller than half the chord"):
        Arc.from_radius(start_mm=(0, 0), end_mm=(10, 0), radius_mm=4, direction="cw")
    with pytest.raises(InputError, match="full circle"):
        Arc.from_radius(start_mm=(0, 0), end_mm=(0, 0), radius_mm=4, direction="cw")


def test_semicircle_radius_form_exact():
    a = Arc.from_radius(start_mm=(0, 0), end_mm=(10, 0), radius_mm=5, direction="ccw")
    np.testing.assert_allclose(a.centre_mm, (5, 0), atol=1e-12)
    # ccw from the left end to the right end passes below the chord
    np.testing.assert_allclose(a.point_at([a.length_mm / 2]), [[5, -5]], atol=1e-12)


@SETTINGS
@given(st.floats(-math.pi, math.pi), coord, coord)
def test_rotation_preserves_lengths_and_maps_points(angle, ox, oy):
    line = Line(start_mm=(1, 2), end_mm=(7, -3))
    arc = Arc(centre_mm=(3, 3), radius_mm=4, start_angle_rad=0.3, end_angle_rad=2.0,
              direction="cw")
    c, s = math.cos(angle), math.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    for e in (line, arc):
        r = e.rotated(angle, (ox, oy))
        assert r.length_mm == pytest.approx(e.length_mm, rel=1e-12)
        expected = (e.point_at([0.0, 1.5]) - (ox, oy)) @ rot.T + (ox, oy)
        np.testing.assert_allclose(r.point_at([0.0, 1.5]), expected, atol=1e-9)


def test_path_locate_point_and_gaps():
    line = Line(start_mm=(0, 0), end_mm=(10, 0))
    arc = Arc.from_centre(start_mm=(10, 0), end_mm=(10, 10), centre_mm=(10, 5), direction="ccw")
    p = Path(elements=[line, arc])
    assert p.length_mm == pytest.approx(10 + 5 * math.pi, rel=1e-15)
    idx, local = p.locate([5.0, 10.0 + 5 * math.pi / 2, 1e9])
    assert idx.tolist() == [0, 1, 1]
    np.testing.assert_allclose(local, [5.0, 5 * math.pi / 2, 5 * math.pi])
    np.testing.assert_allclose(p.point_at([10 + 5 * math.pi / 2]), [[15, 5]], atol=1e-12)
    np.testing.assert_allclose(p.gaps_mm(), [0.0], atol=1e-12)
    assert p.to_dict()["n_elements"] == 2
    assert as_elements(line) == (line,)
    with pytest.raises(InputError, match="at least one element"):
        Path(elements=[])
    with pytest.raises(InputError, match="expected Line or Arc"):
        as_elements([line, (0, 0)])
