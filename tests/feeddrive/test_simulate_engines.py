"""The scalar engine (fast paths + reconstruction after the loop) against the vector engine.

The two engines are separate implementations of the same algorithm (feeddrive.scalar_loop
works channel by channel in Python floats and rebuilds current, acceleration and extremes
with numpy afterwards; feeddrive.simulate/stepper step all channels as numpy arrays). They
perform the same IEEE operations, so they agree to rounding (rtol 1e-9 allows for a
different order of a few additions; in practice they are equal bit for bit).
"""

import math

import numpy as np
import pytest

from feeddrive.plant import DriveArrays
from feeddrive.simulate import Nonlinearities, simulate
from feeddrive.trajectory import trapezoidal

TS = 1e-3
C = dict(ka=8.557, kth_v_s_per_rad=0.007, r_ohm=0.18, kt_nm_per_a=0.6, ke_v_s_per_rad=0.2,
         j_kgm2=53.0884e-4, b_nm_s_per_rad=0.75e-4, kg_m_per_rad=0.01 / (2 * math.pi),
         imax_a=132.0, blu_m=4e-6, dac_bits=16, umax_v=10.0, kp_v_per_m=20480 * 10 / 2**15 * 250,
         coulomb_nm=0.07, preload_nm=0.5)
SIGNALS = ("position_mm", "velocity_mm_s", "current_a", "command_v", "acceleration_m_s2",
           "following_error_um")
METRICS = ("max_following_error_um", "overshoot_um", "settling_time_s",
           "final_positioning_error_um", "peak_current_a", "acceleration_min_m_s2",
           "acceleration_max_m_s2")


def back_and_forth():
    """+-30 mm moves with dwells (stiction, reversals, clamp on the accelerations)."""
    p = trapezoidal(30.0, feed_mm_min=24000, accel_mm_s2=3000, ts_s=TS, dwell_s=0.05)
    pos = np.concatenate([p.position_mm, 30.0 - p.position_mm, p.position_mm])
    t = np.arange(pos.size) * TS
    return np.stack([pos, 2 * np.sin(2 * np.pi * 3 * t)])


def assert_engines_agree(d, ref, **kw):
    a = simulate(d, ref, ts_s=TS, engine="vector", **kw)
    b = simulate(d, ref, ts_s=TS, engine="scalar", **kw)
    for name in SIGNALS:
        np.testing.assert_allclose(getattr(b, name), getattr(a, name), rtol=1e-9, atol=1e-12,
                                   err_msg=name)
    for name in METRICS:
        np.testing.assert_allclose(getattr(b.metrics, name), getattr(a.metrics, name),
                                   rtol=1e-9, atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(b.metrics.current_limit_reached,
                                  a.metrics.current_limit_reached)
    np.testing.assert_array_equal(b.diverged, a.diverged)
    np.testing.assert_array_equal(b.diverged_at_s, a.diverged_at_s)
    return a


@pytest.mark.parametrize("substeps", [1, 3])
@pytest.mark.parametrize("nonlinear", [
    Nonlinearities(),
    Nonlinearities(friction=False),
    Nonlinearities(current_limit=False),
    Nonlinearities(encoder_quantisation=False, dac_quantisation=False),
    Nonlinearities(dac_quantisation=False),
], ids=["all", "no-friction", "no-clamp", "no-quantisation", "saturation-only"])
def test_engines_agree_on_every_path(nonlinear, substeps):
    # a low current limit (the clamp engages on every acceleration) and a strong preload
    # (the shaft sticks at each dwell) exercise every branch of the scalar loop
    d = DriveArrays.from_constants(axes=("x", "y"), **{**C, "imax_a": [[6.0, 20.0]],
                                                       "preload_nm": [[1.5, 0.5]]})
    a = assert_engines_agree(d, back_and_forth(), nonlinear=nonlinear, substeps=substeps)
    assert a.metrics.current_limit_reached[0, 0] == nonlinear.current_limit


def test_engines_agree_with_kd_kff_and_delay():
    d = DriveArrays.from_constants(**{**C, "kd_v_s_per_m": 1.0, "kff_v_s_per_m": 5.0})
    assert_engines_agree(d, back_and_forth()[0], delay_samples=2)


def test_engines_agree_on_a_marked_divergence():
    # set 1 has a negative gain (positive feedback): it diverges, set 0 does not; the
    # scalar engine stops a diverged channel early but reports the same
    kp = C["kp_v_per_m"]
    d = DriveArrays.from_constants(**{**C, "kp_v_per_m": [[kp], [-kp]]})
    a = assert_engines_agree(d, back_and_forth()[0], on_diverge="mark", ideal=True)
    assert a.diverged.tolist() == [[False], [True]]
    assert np.all(a.position_mm[1, 0, a.t_s >= a.diverged_at_s[1, 0]] == 0.0)
