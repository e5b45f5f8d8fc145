"""Tests of feeddrive.cnc.acceldec: filters after interpolation and their radius reduction.

Reference for the radius reduction: a sampled circle is filtered (the CNC filter), then
passed through the servo's first-order lag T2 = 1/Kv discretised exactly for a
piecewise-linear input (scipy ``cont2discrete(..., method="foh")``); the steady radius
is compared with the closed forms 1/2 (T1² + T2²) v²/r and (T1²/24 + T2²/2) v²/r.
"""

import math

import numpy as np
import pytest
from scipy.signal import cont2discrete, lfilter, lfilter_zi

from feeddrive.cnc.acceldec import (
    AccDec,
    exponential_filter,
    filter_after_interpolation,
    linear_filter,
    radius_reduction_exact_mm,
    radius_reduction_mm,
)
from feeddrive.cnc.interpolate import circular_interpolation
from feeddrive.cnc.path import Line
from feeddrive.errors import InputError

TS = 0.001


def servo_lag(x, t2):
    """Exact (first-order-hold) discretisation of 1/(1 + T2 s), starting at rest."""
    num, den, _ = cont2discrete(([1.0], [t2, 1.0]), TS, method="foh")
    num = np.ravel(num)
    zi = lfilter_zi(num, den)
    return np.column_stack(
        [lfilter(num, den, x[:, j], zi=zi * x[0, j])[0] for j in range(x.shape[1])]
    )


def steady_radius_loss_mm(kind, *, radius_mm, feed_mm_min, t1_s, t2_s):
    revs = 2
    ip = circular_interpolation(radius_mm=radius_mm, feed_mm_min=feed_mm_min, ts_s=TS,
                                method="exact",
                                n_steps=round(revs * 2 * math.pi * radius_mm
                                              / (feed_mm_min / 60 * TS)))
    y = filter_after_interpolation(ip.points_mm, kind=kind, time_constant_s=t1_s, ts_s=TS)
    y = servo_lag(y, t2_s)
    settled = ip.t_s > 1.0  # transients decay as exp(-t/0.033 s): gone after 1 s
    return radius_mm - np.hypot(y[settled, 0], y[settled, 1]).mean()


@pytest.mark.parametrize("kind", ["exponential", "linear", "none"])
@pytest.mark.parametrize("radius_mm, feed_mm_min", [(50.0, 3000.0), (10.0, 900.0)])
def test_radius_reduction_matches_closed_form(kind, radius_mm, feed_mm_min):
    t1, t2 = 0.032, 1 / 30  # Fanuc-typical T1 = 32 ms; Kv = 30 1/s
    loss = steady_radius_loss_mm(kind, radius_mm=radius_mm, feed_mm_min=feed_mm_min,
                                 t1_s=t1, t2_s=t2)
    approx = radius_reduction_mm(kind=kind, feed_mm_min=feed_mm_min, radius_mm=radius_mm,
                                 t1_s=t1, t2_s=t2)
    exact = radius_reduction_exact_mm(kind=kind, feed_mm_min=feed_mm_min, radius_mm=radius_mm,
                                      t1_s=t1, t2_s=t2)
    # issue 4: the closed form within 1 % (w T <= 0.05 here, formula error ~ 0.75 (wT)^2)
    assert loss == pytest.approx(approx, rel=0.01)
    # the exact |G(jw)| of the continuous chain within 0.2 %: what is left is the
    # discretisation (moving average over m samples: T1^2 -> T1^2 - Ts^2, 0.1 %)
    assert loss == pytest.approx(exact, rel=0.002)


def test_closed_forms_by_hand():
    # v = 50 mm/s, r = 50 mm: v^2/r = 50 mm/s^2
    assert radius_reduction_mm(kind="exponential", feed_mm_min=3000, radius_mm=50, t1_s=0.1,
                               t2_s=0.02) == pytest.approx(0.5 * (0.01 + 0.0004) * 50, rel=1e-14)
    assert radius_reduction_mm(kind="linear", feed_mm_min=3000, radius_mm=50, t1_s=0.1,
                               t2_s=0.02) == pytest.approx((0.01 / 24 + 0.0002) * 50, rel=1e-14)


def test_step_responses():
    x = np.ones(20)
    x[0] = 0.0
    e = exponential_filter(x, time_constant_s=0.005, ts_s=TS)
    p = math.exp(-0.2)
    k = np.arange(1, 20)
    np.testing.assert_allclose(e[1:], 1 - p**k, rtol=1e-12)  # y(k) = 1 - p^k after a step
    lin = linear_filter(x, time_constant_s=0.004, ts_s=TS)
    np.testing.assert_allclose(lin[:6], [0, 0.25, 0.5, 0.75, 1, 1], atol=1e-15)  # ramp of T1


def test_filters_keep_a_path_at_rest_and_shape():
    pts = np.tile([3.0, -2.0], (50, 1))
    for kind in ("exponential", "linear"):
        out = filter_after_interpolation(pts, kind=kind, time_constant_s=0.01, ts_s=TS)
        assert out.shape == pts.shape
        np.testing.assert_allclose(out, pts, atol=1e-12)


def test_rejections():
    with pytest.raises(InputError, match="kind: expected one of none, exponential, linear"):
        filter_after_interpolation(np.zeros((3, 2)), kind="bell", time_constant_s=0.01, ts_s=TS)
    with pytest.raises(InputError, match="whole multiple of ts_s"):
        linear_filter(np.zeros(5), time_constant_s=0.0325, ts_s=TS)
    with pytest.raises(InputError, match="signal: expected"):
        linear_filter(np.zeros((2, 2, 2)), time_constant_s=0.002, ts_s=TS)
    with pytest.raises(InputError, match="before: expected one of constant, trapezoidal, jerk"):
        AccDec(before="s")
    with pytest.raises(InputError, match="t1_s: must be a finite number > 0"):
        AccDec(after="linear")


def test_accdec_apply_both_stages():
    line = Line(start_mm=(0, 0), end_mm=(10, 0))
    acc = AccDec(before="trapezoidal", accel_mm_s2=1000, after="linear", t1_s=0.008)
    ip = acc.apply(line, feed_mm_min=3000, ts_s=TS)
    np.testing.assert_allclose(ip.points_mm[-1], (10, 0), atol=1e-9)  # ends where programmed
    assert np.all(np.diff(ip.points_mm[:, 0]) >= -1e-12)  # no backing up
    assert acc.to_dict()["after"] == "linear"


def test_filter_response_matches_steady_amplitude():
    from feeddrive.cnc.acceldec import filter_response

    w = 20.0  # rad/s
    k = np.arange(4000)
    x = np.sin(w * k * TS)[:, None]
    for kind, t1 in (("exponential", 0.02), ("linear", 0.02)):
        y = filter_after_interpolation(x, kind=kind, time_constant_s=t1, ts_s=TS)[:, 0]
        h = filter_response(kind=kind, time_constant_s=t1, ts_s=TS, omega_rad_s=w)
        steady = k > 2000  # transient exp(-2 s / 0.02 s) is gone
        np.testing.assert_allclose(y[steady], abs(h) * np.sin(w * k[steady] * TS + np.angle(h)),
                                   atol=1e-12)
    assert filter_response(kind="none", time_constant_s=1, ts_s=TS, omega_rad_s=w) == 1


@pytest.mark.parametrize("shape", [(1,), (700,), (300, 2), (50, 3)])
def test_exponential_filter_is_scipys_lfilter_bit_for_bit(shape):
    x = np.random.default_rng(7).normal(size=shape).cumsum(axis=0)
    p = math.exp(-0.001 / 0.03)
    want, _ = lfilter([1.0 - p], [1.0, -p], x, axis=0, zi=p * x[:1])
    got = exponential_filter(x, time_constant_s=0.03, ts_s=0.001)
    assert got.shape == x.shape
    np.testing.assert_array_equal(got, want)
