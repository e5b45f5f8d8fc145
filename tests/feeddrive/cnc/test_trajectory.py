"""Reference profiles against their closed-form distances, times and limits."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from feeddrive.cnc.trajectory import s_curve, speed_step, trapezoidal
from feeddrive.errors import InputError

TS = 0.001


def test_thesis_positioning_profile_closed_form():
    # 200 mm at 24 m/min, 1.5 m/s2 (thesis 4.5): t = D/v + v/a exactly.
    p = trapezoidal(200.0, feed_mm_min=24000.0, accel_mm_s2=1500.0, ts_s=TS, dwell_s=0.2)
    assert p.motion_time_s == pytest.approx(200 / 400 + 400 / 1500, rel=1e-12)
    assert p.position_mm[-1] == pytest.approx(200.0, abs=1e-9)
    assert p.peak_velocity_mm_s == 400.0
    # samples never exceed the limits (rounding only)
    assert np.max(np.abs(p.velocity_mm_s)) <= 400.0 + 1e-9
    assert np.max(np.abs(p.acceleration_mm_s2)) <= 1500.0 + 1e-9
    # at t = t_acc/2 the position is a t^2 / 2 (closed form), sample 133 = 0.133 s
    k = 133
    assert p.position_mm[k] == pytest.approx(1500 * (k * TS) ** 2 / 2, rel=1e-12)
    # the samples are consistent: numerical derivative of position ~ velocity (Ts^2 error)
    vnum = np.gradient(p.position_mm, TS)
    assert np.max(np.abs(vnum - p.velocity_mm_s)[2:-2]) < 1500 * TS  # one accel step


def test_triangular_profile():
    # 50 mm cannot reach 400 mm/s at 1.5 m/s2 (needs 106.7 mm): peak sqrt(D a).
    p = trapezoidal(-50.0, feed_mm_min=24000.0, accel_mm_s2=1500.0, ts_s=TS)
    assert p.peak_velocity_mm_s == pytest.approx(math.sqrt(50 * 1500), rel=1e-12)
    assert p.motion_time_s == pytest.approx(2 * math.sqrt(50 / 1500), rel=1e-12)
    assert p.position_mm[-1] == pytest.approx(-50.0, abs=1e-9)
    assert p.distance_mm == pytest.approx(-50.0, abs=1e-9)
    assert np.min(p.velocity_mm_s) >= -p.peak_velocity_mm_s - 1e-9


def test_s_curve_full_profile_closed_form():
    v, a, j = 400.0, 1500.0, 30000.0
    p = s_curve(200.0, feed_mm_min=v * 60, accel_mm_s2=a, jerk_mm_s3=j, ts_s=TS)
    assert p.motion_time_s == pytest.approx(200 / v + v / a + a / j, rel=1e-12)
    assert p.position_mm[-1] == pytest.approx(200.0, abs=1e-9)
    assert np.max(np.abs(np.diff(p.acceleration_mm_s2))) <= j * TS * (1 + 1e-9)
    assert np.max(np.abs(p.acceleration_mm_s2)) == pytest.approx(a, rel=1e-9)
    assert p.peak_accel_mm_s2 == a


def test_s_curve_short_move_does_not_reach_amax():
    # D = 1 mm: the peak velocity (D sqrt(j)/2)^(2/3) keeps v*j < a^2.
    v, a, j, d = 400.0, 1500.0, 30000.0, 1.0
    p = s_curve(d, feed_mm_min=v * 60, accel_mm_s2=a, jerk_mm_s3=j, ts_s=1e-4)
    vp = (d * math.sqrt(j) / 2) ** (2 / 3)
    assert p.peak_velocity_mm_s == pytest.approx(vp, rel=1e-12)
    assert p.motion_time_s == pytest.approx(4 * math.sqrt(vp / j), rel=1e-12)
    assert p.peak_accel_mm_s2 < a
    assert p.position_mm[-1] == pytest.approx(d, abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(d=st.floats(-500, 500).filter(lambda x: abs(x) > 1e-3),
       v=st.floats(10, 1000), a=st.floats(100, 5000), jr=st.floats(2, 200))
def test_profiles_reach_their_distance_within_limits(d, v, a, jr):
    j = a * jr
    for p in (trapezoidal(d, feed_mm_min=v * 60, accel_mm_s2=a, ts_s=TS),
              s_curve(d, feed_mm_min=v * 60, accel_mm_s2=a, jerk_mm_s3=j, ts_s=TS)):
        assert p.distance_mm == pytest.approx(d, abs=1e-9 * max(1, abs(d)))
        assert p.position_mm[-1] == pytest.approx(d, abs=1e-9 * max(1, abs(d)))
        assert np.max(np.abs(p.velocity_mm_s)) <= v * (1 + 1e-9)
        assert np.max(np.abs(p.acceleration_mm_s2)) <= a * (1 + 1e-9)
        # monotone motion: a point-to-point move never goes back
        assert np.all(np.sign(d) * np.diff(p.position_mm) >= -1e-9)
    # the jerk limit costs time, never saves it
    assert p.motion_time_s >= trapezoidal(d, feed_mm_min=v * 60, accel_mm_s2=a,
                                          ts_s=TS).motion_time_s - 1e-12


def test_speed_step_is_a_ramp():
    # thesis 4.38: 1 rad/s at the motor with a 10 mm pitch = 10/(2 pi) mm/s
    v = 10.0 / (2 * math.pi)
    p = speed_step(v, duration_s=0.05, ts_s=TS, step_time_s=0.01)
    assert p.n_samples == 51
    assert np.all(p.position_mm[:11] == 0.0)
    assert p.position_mm[-1] == pytest.approx(v * 0.04, rel=1e-12)
    assert p.velocity_mm_s[9] == 0.0 and p.velocity_mm_s[10] == v


@pytest.mark.parametrize("kwargs, field", [
    ({"feed_mm_min": 0.0, "accel_mm_s2": 1.0, "ts_s": TS}, "feed_mm_min"),
    ({"feed_mm_min": 1.0, "accel_mm_s2": -1.0, "ts_s": TS}, "accel_mm_s2"),
    ({"feed_mm_min": 1.0, "accel_mm_s2": 1.0, "ts_s": float("nan")}, "ts_s"),
    ({"feed_mm_min": 1.0, "accel_mm_s2": 1.0, "ts_s": TS, "dwell_s": -1}, "dwell_s"),
])
def test_bad_limits_name_the_field(kwargs, field):
    with pytest.raises(InputError, match=f"^{field}: expected"):
        trapezoidal(10.0, **kwargs)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, "ten", None])
def test_non_finite_distances_velocities_and_starts_are_refused(bad):
    # #18: trapezoidal(nan, ...) returned a NaN profile; the API checks what the CLI checks
    with pytest.raises(InputError, match="distance_mm: expected a"):
        trapezoidal(bad, feed_mm_min=6000, accel_mm_s2=1500, ts_s=1e-3)
    with pytest.raises(InputError, match="distance_mm: expected a"):
        s_curve(bad, feed_mm_min=6000, accel_mm_s2=1500, jerk_mm_s3=1e5, ts_s=1e-3)
    with pytest.raises(InputError, match="start_mm: expected a"):
        trapezoidal(10.0, feed_mm_min=6000, accel_mm_s2=1500, ts_s=1e-3, start_mm=bad)
    with pytest.raises(InputError, match="velocity_mm_s: expected a"):
        speed_step(bad, duration_s=0.1, ts_s=1e-3)
