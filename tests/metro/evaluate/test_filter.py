"""Gaussian UPR filter: transmission 2^-((k/UPR)^2) (ISO 16610-21 weighting on a closed
profile), checked harmonic by harmonic, and against a direct periodic convolution with
the ISO weighting function."""

import numpy as np
import pytest

from metro.errors import InputError
from metro.evaluate.filter import UPR_CHOICES, gaussian_filter_profile, parse_filter, transmission


def test_transmission_values():
    assert transmission(50, 50) == pytest.approx(0.5, abs=1e-15)
    assert transmission(0, 15) == 1.0
    assert transmission(100, 50) == pytest.approx(1 / 16, abs=1e-15)


@pytest.mark.parametrize("upr", [15, 50, 150])
def test_uniform_profile_harmonics_exact(upr):
    t = np.linspace(0, 2 * np.pi, 2048, endpoint=False)
    ks = [1, 7, upr, 2 * upr]
    e = sum(np.cos(k * t + 0.3 * k) for k in ks) * 1e-3
    out = gaussian_filter_profile(t, e, upr=upr)
    expected = sum(2.0 ** -((k / upr) ** 2) * np.cos(k * t + 0.3 * k) for k in ks) * 1e-3
    np.testing.assert_allclose(out, expected, atol=1e-15)


def test_matches_direct_convolution_with_iso_weighting():
    # s(x) = exp(-pi (x / (alpha lc))^2) / (alpha lc), alpha = sqrt(ln2 / pi), lc = 2 pi / UPR,
    # summed periodically: the same filter, to the quadrature error of the sum (1e-12)
    rng = np.random.default_rng(1234)
    n, upr = 1024, 50
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    e = rng.standard_normal(n) * 1e-3
    alpha, lc = np.sqrt(np.log(2) / np.pi), 2 * np.pi / upr
    dx = (t[:, None] - t[None, :] + np.pi) % (2 * np.pi) - np.pi
    w = np.exp(-np.pi * (dx / (alpha * lc)) ** 2) / (alpha * lc) * (2 * np.pi / n)
    np.testing.assert_allclose(gaussian_filter_profile(t, e, upr=upr), w @ e, atol=1e-12)


def test_uneven_spacing_close_to_exact():
    rng = np.random.default_rng(7)
    t = np.sort(rng.uniform(0, 2 * np.pi, 3000))
    e = (np.cos(3 * t) + np.cos(50 * t)) * 1e-3
    out = gaussian_filter_profile(t, e, upr=50)
    expected = (2.0 ** -(0.06**2) * np.cos(3 * t) + 0.5 * np.cos(50 * t)) * 1e-3
    # the filter acts on the polyline through the points: its chord error on the 50 UPR
    # term, (50 h)^2 / 8 for gaps h up to ~5x the mean 2 pi / 3000, is at most 3 %
    assert np.max(np.abs(out - expected)) < 3e-5


def test_close_noisy_points_do_not_overshoot():
    # two points 1e-6 rad apart with different values: the filtered profile stays within
    # the range of the data (an interpolating cubic would overshoot by orders of magnitude)
    rng = np.random.default_rng(3)
    t = np.sort(np.r_[rng.uniform(0, 2 * np.pi, 400), 1.0 + 1e-6])
    e = 5e-4 * rng.standard_normal(t.size)
    out = gaussian_filter_profile(t, e, upr=50)
    assert np.ptp(out) <= np.ptp(e)


def test_parse_and_errors():
    assert parse_filter("50upr") == 50 and parse_filter("15") == 15
    assert parse_filter(None) is None and parse_filter("none") is None
    with pytest.raises(InputError, match="15upr, 50upr, 150upr, 500upr, 1500upr"):
        parse_filter("fast")
    with pytest.raises(InputError, match="15, 50, 150, 500, 1500 UPR, got 40"):
        parse_filter("40upr")
    with pytest.raises(InputError, match="ascending"):
        gaussian_filter_profile([1.0, 0.5, 0.2], [0, 0, 0], upr=50)
    with pytest.raises(InputError, match="matching"):
        gaussian_filter_profile([0.1, 0.2, 0.3], [0, 0], upr=50)
    assert UPR_CHOICES == (15, 50, 150, 500, 1500)
