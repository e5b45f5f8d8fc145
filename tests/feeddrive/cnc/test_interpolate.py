"""Tests of feeddrive.cnc.interpolate, reference_word and chord_error against exact trigonometry
and closed forms."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.arc import Arc
from feeddrive.cnc.chord_error import (
    circle_errors,
    max_ts_for_chord,
    min_radius_for_chord,
    sagitta_mm,
)
from feeddrive.cnc.interpolate import circular_interpolation, interpolate, linear_interpolation
from feeddrive.cnc.path import Line
from feeddrive.cnc.reference_word import (
    METHODS,
    ReferenceWord,
    coefficients,
    recursion,
    recursion_closed_form,
)
from feeddrive.errors import InputError

EPS = np.finfo(float).eps

# A² + B² per method, written out independently of the implementation (module table)
GAIN_SQUARED = {
    "exact": lambda a: 1.0,
    "euler": lambda a: 1.0 + a**2,
    "taylor2": lambda a: 1.0 + a**4 / 4,
    "taylor3": lambda a: 1.0 - a**4 / 12 + a**6 / 36,
    "tustin": lambda a: 1.0,
}


@pytest.mark.parametrize("method", METHODS)
@settings(max_examples=30, deadline=None)
@given(a=st.floats(-0.5, 0.5).filter(lambda v: abs(v) > 1e-6),
       x=st.floats(-100, 100), y=st.floats(-100, 100))
def test_each_step_scales_radius_by_gain(method, a, x, y):
    r0 = math.hypot(x, y)
    if r0 < 1e-3:
        return
    word = ReferenceWord.of(a, method=method)
    p1 = recursion((x, y), (0, 0), [a], method=method)[1]
    # one step: a few roundings (two products, a sum, hypot) -> 8 eps relative
    assert math.hypot(*p1) / r0 == pytest.approx(word.gain, rel=8 * EPS, abs=0)
    # the gain itself against the closed form of A² + B²
    assert word.gain**2 == pytest.approx(GAIN_SQUARED[method](a), rel=4 * EPS, abs=0)


@pytest.mark.parametrize("a", [1e-4, 1.111e-3, 0.05, 0.3])
def test_tustin_holds_radius_over_1e4_steps(a):
    pts = recursion((30.0, 0.0), (0.0, 0.0), np.full(10_000, a), method="tustin")
    r = np.hypot(pts[:, 0], pts[:, 1])
    assert np.max(np.abs(r / 30.0 - 1.0)) < 1e-12  # issue 4: 1e-12 relative over 10^4 steps
    # and it turns by 2 atan(a/2) per step (bilinear map of e^{ja})
    ang = np.unwrap(np.arctan2(pts[:, 1], pts[:, 0]))
    assert ang[-1] == pytest.approx(10_000 * 2 * math.atan(a / 2), rel=1e-12)


def test_exact_recursion_follows_cos_sin():
    a = 2000 / 60 * 1e-3 / 30
    pts = recursion((35.0, -2.0), (5.0, -2.0), np.full(5655, a), method="exact")
    k = np.arange(5656)
    ref = np.column_stack([30 * np.cos(k * a), 30 * np.sin(k * a)]) + (5.0, -2.0)
    # rounding accumulates ~ k * eps * R: 5655 * 2.2e-16 * 30 mm ~ 4e-11 mm
    np.testing.assert_allclose(pts, ref, atol=1e-10)


@pytest.mark.parametrize("method", METHODS)
def test_closed_form_product_equals_loop(method):
    rng = np.random.default_rng(1234)
    steps = rng.uniform(-0.01, 0.02, 10_000)
    loop = recursion((3.0, 4.0), (1.0, 1.0), steps, method=method)
    vec = recursion_closed_form((3.0, 4.0), (1.0, 1.0), steps, method=method)
    # both evaluate prod(A + jB); rounding ~ 1e4 steps * eps * 3.6 mm ~ 1e-11 mm
    np.testing.assert_allclose(vec, loop, rtol=0, atol=1e-10)


@pytest.mark.parametrize("method", METHODS)
def test_circle_errors_closed_forms(method):
    r, f, ts = 30.0, 2000.0, 0.001
    e = circle_errors(radius_mm=r, feed_mm_min=f, ts_s=ts, method=method)
    a = f / 60 * ts / r
    assert e.step_angle_rad == pytest.approx(a, rel=1e-15)
    assert e.n_samples == pytest.approx(2 * math.pi * r / (f / 60 * ts), rel=1e-14)
    assert e.n_steps == round(e.n_samples)
    g = math.sqrt(GAIN_SQUARED[method](a))
    expected_drift_um = r * (g**e.n_steps - 1) * 1000
    # drift simulated by the recursion vs R (g^k - 1); rounding floor ~ k eps R = 4e-8 um
    assert e.radius_drift_um == pytest.approx(expected_drift_um, rel=1e-6, abs=1e-7)
    A, B = coefficients(a, method=method)
    turned = math.atan2(B, A)
    assert e.feed_error_pct == pytest.approx((turned / a - 1) * 100, rel=1e-9, abs=1e-14)
    # sagitta R (1 - cos(a'/2)); direct formula loses ~1e-8 relative to cancellation
    assert e.chord_error_um == pytest.approx(r * (1 - math.cos(turned / 2)) * 1000, rel=1e-6)


def test_known_feed_errors():
    a = 0.01
    # Euler turns atan(a), Tustin 2 atan(a/2): errors -a²/3 and -a²/12 to leading order
    e = circle_errors(radius_mm=1.0, feed_mm_min=60.0 * a / 1e-3, ts_s=1e-3, method="euler")
    assert e.feed_error_pct == pytest.approx(-a**2 / 3 * 100, rel=1e-3)
    t = circle_errors(radius_mm=1.0, feed_mm_min=60.0 * a / 1e-3, ts_s=1e-3, method="tustin")
    assert t.feed_error_pct == pytest.approx(-a**2 / 12 * 100, rel=1e-3)


def test_thesis_circle_numbers():
    e = circle_errors(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="exact")
    # sagitta ~ (F Ts)^2 / (8 R) = (0.0333 mm)^2 / 240 mm = 4.63e-6 mm, far under 1 BLU = 4 um
    assert e.chord_error_um == pytest.approx((2000 / 60e3) ** 2 / 240 * 1e3, rel=1e-6)
    assert e.chord_within_blu


def test_chord_limits_invert_the_sagitta():
    ts = max_ts_for_chord(radius_mm=30, feed_mm_min=2000, blu_mm=0.004)
    a = 2000 / 60 * ts / 30
    assert float(sagitta_mm(30, a)) == pytest.approx(0.004, rel=1e-12)
    r = min_radius_for_chord(feed_mm_min=2000, ts_s=0.001, blu_mm=0.004)
    step = 2000 / 60 * 0.001
    assert float(sagitta_mm(r, step / r)) == pytest.approx(0.004, rel=1e-9)
    # small-angle form L^2 / (8 BLU), valid when the step angle 8 BLU / L is small:
    # L = 20000 mm/min * 10 ms = 3.33 mm, angle 0.0096 rad -> relative error ~ a^2 / 48
    big = min_radius_for_chord(feed_mm_min=20000, ts_s=0.01, blu_mm=0.004)
    assert big == pytest.approx((20000 / 60 * 0.01) ** 2 / (8 * 0.004), rel=1e-5)
    # BLU larger than the radius: any step up to half a turn is fine
    assert max_ts_for_chord(radius_mm=1e-3, feed_mm_min=60, blu_mm=0.004) == pytest.approx(
        math.pi * 1e-3, rel=1e-12)


def test_rejections():
    with pytest.raises(InputError, match=r"method: expected one of exact, euler, taylor2, "
                                         r"taylor3, tustin, got 'rk4'"):
        circle_errors(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="rk4")
    with pytest.raises(InputError, match="radius_mm: must be a finite number > 0"):
        circle_errors(radius_mm=-1, feed_mm_min=2000, ts_s=0.001, method="exact")
    with pytest.raises(InputError, match="lower the feed or Ts"):
        circle_errors(radius_mm=0.01, feed_mm_min=60000, ts_s=0.01, method="exact")
    with pytest.raises(InputError, match="profile: expected one of constant, trapezoidal, jerk"):
        interpolate(Line(start_mm=(0, 0), end_mm=(1, 0)), feed_mm_min=100, ts_s=1e-3,
                    profile="bell")
    with pytest.raises(InputError, match="accel_mm_s2: required"):
        interpolate(Line(start_mm=(0, 0), end_mm=(1, 0)), feed_mm_min=100, ts_s=1e-3,
                    profile="trapezoidal")


def test_linear_interpolation_steps():
    ip = linear_interpolation(start_mm=(0, 0), end_mm=(3, 4), feed_mm_min=600, ts_s=0.01)
    steps = np.hypot(*np.diff(ip.points_mm, axis=0).T)
    np.testing.assert_allclose(steps[:-1], 0.1, rtol=1e-12)  # F Ts = 10 mm/s * 0.01 s
    assert steps[-1] <= 0.1 + 1e-12
    np.testing.assert_allclose(ip.points_mm[-1], (3, 4), atol=1e-12)
    assert ip.t_s[1] == 0.01 and ip.n_samples == 51


def test_path_interpolation_exact_is_on_path_and_feed_constant():
    line = Line(start_mm=(0, 0), end_mm=(10, 0))
    arc = Arc.from_centre(start_mm=(10, 0), end_mm=(10, 10), centre_mm=(10, 5), direction="ccw")
    ip = interpolate([line, arc], feed_mm_min=3000, ts_s=0.002)
    on_arc = ip.segment == 1
    r = np.hypot(ip.points_mm[on_arc, 0] - 10, ip.points_mm[on_arc, 1] - 5)
    np.testing.assert_allclose(r, 5, atol=1e-12)
    np.testing.assert_allclose(ip.points_mm[~on_arc, 1], 0, atol=1e-12)
    np.testing.assert_allclose(np.diff(ip.s_mm)[:-1], 0.1, rtol=1e-12)
    np.testing.assert_allclose(ip.points_mm[-1], (10, 10), atol=1e-12)


def test_path_interpolation_euler_drifts_as_closed_form():
    arc = Arc(centre_mm=(0, 0), radius_mm=2.0, start_angle_rad=0, end_angle_rad=math.pi,
              direction="cw")
    ip = interpolate(arc, feed_mm_min=6000, ts_s=0.001, method="euler")
    a = 0.1 / 2.0
    r = np.hypot(*ip.points_mm.T)
    k = np.arange(r.size - 1)
    # full steps of a: r_k = R (1 + a^2)^(k/2) (the last step is shorter)
    np.testing.assert_allclose(r[:-1], 2.0 * (1 + a * a) ** (k / 2), rtol=1e-12)
    assert np.all(ip.points_mm[1:20, 1] < 0)  # clockwise from (2, 0) goes down


def test_trapezoidal_profile_limits():
    ip = interpolate(Line(start_mm=(0, 0), end_mm=(20, 0)), feed_mm_min=6000, ts_s=0.001,
                     profile="trapezoidal", accel_mm_s2=500)
    v = np.diff(ip.s_mm) / 0.001
    assert v.max() <= 100 * (1 + 1e-9)  # 6000 mm/min
    acc = np.diff(v) / 0.001
    assert np.abs(acc).max() <= 500 * (1 + 1e-6) + 1e-6
    assert ip.s_mm[-1] == 20.0
    jerk = interpolate(Line(start_mm=(0, 0), end_mm=(20, 0)), feed_mm_min=6000, ts_s=0.001,
                       profile="jerk", accel_mm_s2=500, jerk_mm_s3=20000)
    assert jerk.t_s[-1] > ip.t_s[-1]  # the jerk limit lengthens the move
    assert jerk.s_mm[-1] == 20.0


def test_circular_interpolation_full_revolution():
    ip = circular_interpolation(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method="exact",
                                direction="cw", start_angle_rad=math.pi / 2)
    np.testing.assert_allclose(ip.points_mm[0], (0, 30), atol=1e-12)
    assert ip.n_samples == 5656 and ip.points_mm[1, 0] > 0  # cw from the top goes right


def test_drift_plot_data():
    from feeddrive.plot.path import plot_interpolation_drift

    ips = [circular_interpolation(radius_mm=30, feed_mm_min=2000, ts_s=0.001, method=m)
           for m in ("exact", "euler")]
    ax = plot_interpolation_drift(ips)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["exact", "euler"]
    y = ax.lines[1].get_ydata()
    a = 2000 / 60 * 0.001 / 30
    # Euler: R ((1 + a^2)^(k/2) - 1) in um at the last sample
    assert y[-1] == pytest.approx(30e3 * ((1 + a * a) ** ((y.size - 1) / 2) - 1), rel=1e-6)
    assert ax.lines[1].get_xdata()[-1] == pytest.approx(360, abs=0.1)
    assert ax.get_yscale() == "symlog"
