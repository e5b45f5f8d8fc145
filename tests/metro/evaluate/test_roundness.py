"""Radial profile, RON values, quadrants and the nominal comparison, against closed forms."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from metro.errors import InputError
from metro.evaluate.roundness import (
    compare_nominal,
    parse_nominal,
    quadrant_stats,
    radial_profile,
    roundness_values,
)
from metro.fit.circle import fit_circle


def circle(n=720, *, radius=22.01, center=(5.0, 7.0), lobes=()):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = radius + sum(a * np.cos(k * t - p) for k, a, p in lobes)
    return np.c_[center[0] + r * np.cos(t), center[1] + r * np.sin(t)]


def test_roundness_values_closed_form():
    v = roundness_values([0.002, -0.003, 0.001, 0.0])
    assert (v.ront_um, v.ronp_um, v.ronv_um) == pytest.approx((5.0, 2.0, 3.0), abs=1e-12)
    assert v.ronq_um == pytest.approx(np.sqrt((4 + 9 + 1) / 4), abs=1e-12)
    with pytest.raises(InputError, match="non-empty"):
        roundness_values([])


def test_profile_sorted_and_round_trip():
    rng = np.random.default_rng(1234)
    pts = circle(100, lobes=((3, 0.002, 0.0),))[rng.permutation(100)]
    prof = radial_profile(pts, center_mm=[5, 7], radius_mm=22.01)
    assert np.all(np.diff(prof.angle_rad) >= 0)
    np.testing.assert_allclose(prof.points_mm(), pts[prof.order], atol=1e-12)
    # r = R + A cos 3t exactly: deviation is A cos 3t at each angle
    np.testing.assert_allclose(prof.deviation_mm, 0.002 * np.cos(3 * prof.angle_rad), atol=1e-12)
    assert prof.coverage_deg == pytest.approx(360 - 3.6, abs=1e-9)


def test_quadrants_of_two_lobe():
    # e = A cos 2t: quadrant I runs 0..90: max A at 0, min -A at 90 (exact samples)
    prof = radial_profile(circle(360, lobes=((2, 0.004, 0.0),)), center_mm=[5, 7],
                          radius_mm=22.01)
    q = quadrant_stats(prof)
    assert [x.index for x in q] == [1, 2, 3, 4]
    assert all(x.n_points == 90 for x in q)
    assert q[0].max_um == pytest.approx(4.0, abs=1e-9)
    assert q[0].min_um == pytest.approx(4.0 * np.cos(np.radians(2 * 89)), abs=1e-9)
    assert q[0].mean_um == pytest.approx(np.mean(4 * np.cos(2 * np.radians(np.arange(90)))),
                                         abs=1e-9)


def test_empty_quadrant_is_null():
    t = np.radians(np.arange(0, 180, 2.0))
    prof = radial_profile(np.c_[np.cos(t), np.sin(t)], center_mm=[0, 0], radius_mm=1)
    q = quadrant_stats(prof)
    assert q[2].n_points == 0 and q[2].to_dict()["max_um"] is None


@pytest.mark.parametrize(("text", "d", "c"), [
    ("D44", 44.0, None), ("d44.5", 44.5, None), ("44", 44.0, None),
    ("D44@10,-2.5", 44.0, [10.0, -2.5]), ("Ø30 @ 1e1 , .5", 30.0, [10.0, 0.5]),
])
def test_parse_nominal(text, d, c):
    nom = parse_nominal(text)
    assert nom.diameter_mm == d
    assert (nom.center_mm is None) if c is None else (nom.center_mm.tolist() == c)


@pytest.mark.parametrize("text", ["", "D", "D44@1", "R22", "D-4", "D0"])
def test_parse_nominal_rejects(text):
    with pytest.raises(InputError, match=r"--circle: expected D<diameter>|positive"):
        parse_nominal(text)


def test_compare_nominal_centre_given_and_fitted():
    pts = circle(720, radius=22.01, center=(5.003, 6.996))
    fit = fit_circle(pts)
    fitted = compare_nominal(pts, parse_nominal("D44"), lsci=fit)
    # exact circle of radius 22.01: diameter error 20 µm, no offset, flat profile +10 µm
    assert fitted.diameter_error_um == pytest.approx(20.0, abs=1e-6)
    assert fitted.center_offset_um == 0.0
    np.testing.assert_allclose(fitted.profile.deviation_mm, 0.010, atol=1e-9)
    given_c = compare_nominal(pts, parse_nominal("D44@5,7"), lsci=fit)
    assert given_c.center_offset_um == pytest.approx(5.0, abs=1e-6)
    np.testing.assert_allclose(given_c.center_offset_xy_um, [3.0, -4.0], atol=1e-6)
    # about the nominal centre the profile is 10 µm + the 5 µm offset as 1 UPR (to 1e-3 µm)
    e = given_c.profile.deviation_mm * 1e3
    assert e.max() == pytest.approx(15.0, abs=1e-3) and e.min() == pytest.approx(5.0, abs=1e-3)
    assert len(given_c.to_dict()["quadrants"]) == 4


@settings(max_examples=30, deadline=None)
@given(st.floats(-1e3, 1e3), st.floats(-1e3, 1e3), st.floats(0.5, 500))
def test_profile_of_exact_circle_is_zero(cx, cy, r):
    pts = circle(64, radius=r, center=(cx, cy))
    prof = radial_profile(pts, center_mm=[cx, cy], radius_mm=r)
    assert np.max(np.abs(prof.deviation_mm)) < 1e-9 * max(1.0, abs(cx) + abs(cy) + r)
