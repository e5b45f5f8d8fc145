"""Robust line fit: exact lines, outliers, invariance, intersections."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.fit.line import fit_line, intersect


def test_exact_line_and_residuals():
    t = np.linspace(-5, 5, 21)
    pts = np.column_stack([2 + 0.6 * t, -1 + 0.8 * t])
    fit = fit_line(pts)
    np.testing.assert_allclose(fit.direction, [0.6, 0.8], atol=1e-12)
    np.testing.assert_allclose(fit.point_mm, [2, -1], atol=1e-12)
    assert fit.rms_um < 1e-9
    np.testing.assert_allclose(fit.residuals_mm([[2 - 0.8, -1 + 0.6]]), [1.0], atol=1e-12)


def test_outliers_do_not_tilt_the_robust_fit():
    rng = np.random.default_rng(1234)
    x = np.linspace(0, 10, 200)
    y = 1e-3 * rng.normal(size=200)
    y[[5, 50, 51, 120]] += [0.2, -0.5, -0.5, 0.3]
    robust = fit_line(np.column_stack([x, y]))
    plain = fit_line(np.column_stack([x, y]), robust=False)
    # the robust slope stays within a few noise/length units; plain least squares does not
    assert abs(robust.direction[1]) < 2e-4 < abs(plain.direction[1])
    assert robust.n_inliers == 196 and plain.method == "tls"


@settings(max_examples=25, deadline=None)
@given(st.floats(-np.pi, np.pi), st.floats(-500, 500), st.floats(-500, 500))
def test_fit_moves_with_the_points(angle, dx, dy):
    rng = np.random.default_rng(3)
    x = np.linspace(0, 20, 50)
    pts = np.column_stack([x, 0.2 * x + 1e-3 * rng.normal(size=50)])
    c, s = np.cos(angle), np.sin(angle)
    rot = np.array([[c, -s], [s, c]])
    a = fit_line(pts)
    b = fit_line(pts @ rot.T + [dx, dy])
    np.testing.assert_allclose(b.direction, rot @ a.direction, atol=1e-9)
    np.testing.assert_allclose(b.point_mm, rot @ a.point_mm + [dx, dy], atol=1e-8)
    assert b.rms_um == pytest.approx(a.rms_um, rel=1e-6)


def test_intersection_and_errors():
    a = fit_line([[0, 1], [1, 1], [2, 1.0]])
    b = fit_line([[3, 0], [3, 2], [3, 5.0]])
    np.testing.assert_allclose(intersect(a, b), [3, 1], atol=1e-12)
    with pytest.raises(InputError, match="parallel"):
        intersect(a, fit_line([[0, 2], [1, 2.0]]))
    with pytest.raises(InputError, match="fewer than 2 points"):
        fit_line([[0, 0]])
    with pytest.raises(InputError, match="coincident"):
        fit_line([[1, 1], [1, 1.0]])
