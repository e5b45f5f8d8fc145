"""Smoothing-spline contours: known circles, stated vs cross-validated noise, outliers."""

import numpy as np
import pytest
from scipy.interpolate import splev

from metro.errors import InputError
from metro.points.spline import fit_contour


def _circle(n=300, noise_um=1.0, seed=1234, r=22.0, center=(0.0, 0.0)):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 2 * np.pi, n))
    rr = r + 1e-3 * noise_um * rng.normal(size=n)
    return np.column_stack([center[0] + rr * np.cos(t), center[1] + rr * np.sin(t)]), rng


def test_stated_noise_sets_the_residual_and_keeps_the_circle():
    pts, _ = _circle()
    c = fit_contour(pts, noise_um=1.0)
    assert c.closed and c.smoothing == "stated" and c.outliers.n_outliers == 0
    # FITPACK meets sum |p - s(u)|^2 = s = m sigma^2 to its 1e-3 tolerance; the normal
    # component reported is a part of that: 0.9 sigma < rms <= sigma
    assert 0.9 < c.rms_residual_um <= 1.0 * 1.001
    dense = c.resample(step_mm=0.02)
    r = np.hypot(dense[:, 0], dense[:, 1])
    # the smoothed contour stays near the true circle: < 3 sigma of the raw noise
    assert np.abs(r - 22).max() < 3e-3
    assert c.length_mm == pytest.approx(2 * np.pi * 22, rel=2e-5)


def test_more_smoothing_for_a_larger_stated_noise():
    pts, _ = _circle()
    c = fit_contour(pts, noise_um=2.0)
    assert 1.8 < c.rms_residual_um <= 2.0 * 1.001


def test_periodic_spline_is_smooth_across_the_seam():
    pts, _ = _circle(noise_um=2.0)
    c = fit_contour(pts, noise_um=2.0)
    for der in (0, 1, 2):
        a = np.array(splev(c.u_min, c.tck, der=der))
        b = np.array(splev(c.u_max, c.tck, der=der))
        np.testing.assert_allclose(a, b, atol=1e-9 * 10 ** der)


def test_cross_validated_noise_is_near_the_true_noise():
    pts, _ = _circle(noise_um=1.5, n=400)
    c = fit_contour(pts)
    assert c.smoothing == "cross-validated"
    # the grid of candidates is coarse and CV is noisy: within a factor 2
    assert 0.75 < c.noise_um < 3.0


def test_outliers_are_reported_and_left_out():
    pts, rng = _circle()
    bad = [10, 150, 151, 280]
    r = np.hypot(pts[:, 0], pts[:, 1])
    for i, du in zip(bad, [0.06, -0.04, -0.04, 0.03], strict=True):
        pts[i] *= (r[i] + du) / r[i]
    perm = rng.permutation(len(pts))
    c = fit_contour(pts[perm], noise_um=1.0)
    assert sorted(perm[c.outliers.index].tolist()) == bad
    assert not set(c.outliers.index.tolist()) & set(c.used.tolist())
    kept = fit_contour(pts[perm], noise_um=1.0, outliers="keep")
    assert sorted(perm[kept.outliers.index].tolist()) == bad
    assert len(kept.used) == len(pts)


def test_no_false_outliers_on_clean_noise():
    pts, _ = _circle(n=500, seed=99)
    assert fit_contour(pts, noise_um=1.0).outliers.n_outliers == 0


def test_open_arc_resampled_between_its_ends():
    t = np.linspace(0, np.pi, 120)
    pts = np.column_stack([10 * np.cos(t), 10 * np.sin(t)])
    c = fit_contour(pts, noise_um=0.5)
    assert not c.closed
    dense = c.resample(n_points=1001)
    ends = dense[[0, -1]] if dense[0, 0] > 0 else dense[[-1, 0]]
    np.testing.assert_allclose(ends, pts[[0, -1]], atol=2e-3)
    gaps = np.linalg.norm(np.diff(dense, axis=0), axis=1)
    assert np.ptp(gaps) / gaps.mean() < 1e-3     # equal arc-length steps
    assert c.length_mm == pytest.approx(10 * np.pi, rel=1e-4)   # wiggles within 0.5 um


def test_resample_by_step_counts():
    pts, _ = _circle(noise_um=0.5)
    c = fit_contour(pts, noise_um=0.5)
    dense = c.resample(step_mm=0.1)
    assert len(dense) == round(c.length_mm / 0.1)
    closing = np.linalg.norm(dense[0] - dense[-1])
    assert closing == pytest.approx(c.length_mm / len(dense), rel=1e-3)


def test_errors():
    pts, _ = _circle(n=50)
    with pytest.raises(InputError, match="expected one of drop, keep"):
        fit_contour(pts, outliers="ignore")
    with pytest.raises(InputError, match="noise_um must be > 0"):
        fit_contour(pts, noise_um=0)
    with pytest.raises(InputError, match="fewer than 12 points"):
        fit_contour(pts[:5])
    c = fit_contour(pts, noise_um=1)
    with pytest.raises(InputError, match="exactly one of step_mm or n_points"):
        c.resample()
    with pytest.raises(InputError, match="step_mm must be > 0"):
        c.resample(step_mm=-1)
